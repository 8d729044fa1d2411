"""Bad input raises seahold.InputError naming the key; nothing crashes."""
import pytest

import seahold


def test_bad_value_names_the_key():
    with pytest.raises(seahold.InputError) as e:
        seahold.load_scenario("ch6-run1", set={"control.Ts": -1})
    assert "control.Ts" in str(e.value)
    assert e.value.key == "control.Ts"
    assert isinstance(e.value, ValueError)


def test_unknown_key_and_nan():
    with pytest.raises(seahold.InputError, match="no_such_key"):
        seahold.run("ch6-run1", set={"no_such_key": 1})
    with pytest.raises(seahold.InputError, match="duration"):
        seahold.load_scenario("ch6-run1", set={"duration": float("nan")})


def test_unknown_preset_and_missing_file(tmp_path):
    with pytest.raises(seahold.InputError, match="no-such-preset"):
        seahold.run("no-such-preset")
    with pytest.raises(seahold.InputError, match="missing.yaml"):
        seahold.load_scenario(path=tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("duration: [1, 2\n")
    with pytest.raises(seahold.InputError, match="bad.yaml"):
        seahold.load_scenario(path=bad)


def test_bad_arguments(tmp_path):
    with pytest.raises(seahold.InputError, match="law_input"):
        seahold.run("ch6-run1", law=lambda o: [0, 0, 0, 0], law_input="telepathy")
    with pytest.raises(seahold.InputError, match="law"):
        seahold.run("ch6-run1", law=42)
    with pytest.raises(seahold.InputError, match="scenario"):
        seahold.run(3.5)
    (tmp_path / "used").mkdir()
    (tmp_path / "used" / "summary.json").write_text("{}")
    with pytest.raises(seahold.InputError, match="out"):
        seahold.run("ch6-run1", out=tmp_path / "used")
    with pytest.raises(seahold.InputError, match="p_current"):
        seahold.homography([[0, 0], [1, 0], [0, 1], [1, 1]], [[0, 0], [1, 0]])
    with pytest.raises(seahold.InputError, match="points"):
        seahold.homography([[0, 0], [1, 0], [2, 0], [3, 0]], [[0, 0], [1, 0], [2, 0], [3, 0]])
    with pytest.raises(seahold.InputError, match="grid"):
        seahold.sweep("ch7-gt-pid", grid={"current.0": "0:1:0"})

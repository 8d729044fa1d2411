"""seahold.run against the CLI: the same summary, timeseries and features."""
import csv

import numpy as np
import pytest

import seahold
from conftest import TIMING_KEYS, read_summary


@pytest.fixture(scope="module")
def ch6(tmp_path_factory, cli):
    """ch6-run1 run by the CLI and by Python (the latter also writing a run folder)."""
    base = tmp_path_factory.mktemp("ch6")
    cli("run", "--preset", "ch6-run1", "--out", base / "cli")
    return base, seahold.run("ch6-run1", out=base / "py")


def test_presets_list_the_cli_presets(cli):
    names = [name for name, _ in seahold.presets()]
    printed = [line.split()[0] for line in cli("presets").stdout.splitlines() if line.strip()]
    assert names == printed
    assert "ch6-run1" in names


def test_ch6_run1_is_held_with_the_clis_summary(ch6):
    base, r = ch6
    assert r.summary["status"] == "held"
    cli_summary = read_summary(base / "cli")
    assert r.summary.keys() == cli_summary.keys()
    for key in cli_summary.keys() - TIMING_KEYS:
        assert r.summary[key] == cli_summary[key], key
    # out= writes the same run folder
    assert read_summary(base / "py").keys() == cli_summary.keys()
    assert (base / "py" / "timeseries.csv").read_text() == (base / "cli" / "timeseries.csv").read_text()


def test_timeseries_columns_are_those_of_timeseries_csv(ch6):
    base, r = ch6
    with open(base / "cli" / "timeseries.csv") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    assert list(r.timeseries) == header == seahold.timeseries_columns()
    values = np.array(rows[1:], dtype=float)
    assert len(r.timeseries["t_s"]) == len(values) == r.summary["steps"]
    for k, name in enumerate(header):
        # the file holds %.9g of the same doubles
        np.testing.assert_allclose(r.timeseries[name], values[:, k], rtol=1e-8, atol=1e-12, err_msg=name)


def test_features_are_those_of_features_csv(ch6):
    base, r = ch6
    with open(base / "cli" / "features.csv") as f:
        rows = list(csv.reader(f))
    assert rows[0] == seahold.Result.feature_columns
    np.testing.assert_allclose(r.features, np.array(rows[1:], dtype=float), rtol=1e-8, atol=1e-9)


def test_scenario_object_and_overrides():
    sc = seahold.load_scenario("ch6-run1", set={"duration": 20.0, "current.0": -0.3})
    assert sc.name == "ch6-run1" and sc.duration == 20.0
    assert sc.current[0] == -0.3
    r = seahold.run(sc)
    assert r.summary["status"] == "undecided"  # shorter than the 100 s settle window
    assert r.timeseries["t_s"][-1] == pytest.approx(20.0)
    # run(scenario, set=...) adds to the scenario's own overrides
    r2 = seahold.run(sc, set={"duration": 10.0})
    assert r2.timeseries["t_s"][-1] == pytest.approx(10.0)

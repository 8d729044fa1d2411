"""seahold.sweep equals the CLI sweep's results.csv."""
import csv
import math

import seahold


def test_sweep_equals_the_cli_results_csv(tmp_path, cli):
    grid = "current.0=0:-0.4:-0.2"
    cli("sweep", "--preset", "ch7-gt-pid", "--grid", grid, "--grid", "control.Kp.0=1,2", "--set", "duration=150",
        "-j", "2", "--out", tmp_path / "cli")
    with open(tmp_path / "cli" / "results.csv") as f:
        rows = list(csv.DictReader(f))
    py = seahold.sweep("ch7-gt-pid", grid={"current.0": "0:-0.4:-0.2", "control.Kp.0": [1, 2]},
                       set={"duration": 150}, jobs=2)
    assert list(py) == list(rows[0].keys())
    assert all(len(column) == len(rows) == 6 for column in py.values())
    for i, row in enumerate(rows):
        for key, cell in row.items():
            value = py[key][i]
            if key in ("status", "stop_reason"):
                assert value == cell, (i, key)
            elif key == "on_station":
                assert bool(value) == (cell == "true"), (i, key)
            elif cell == "":
                assert math.isnan(value), (i, key)
            else:
                assert value == float(cell), (i, key)
    assert py["current.0"].tolist() == [0, 0, -0.2, -0.2, -0.4, -0.4]
    assert py["control.Kp.0"].tolist() == [1, 2] * 3

"""Shared fixtures of the seahold pytest suite: the CLI binary built beside the module."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("SEAHOLD_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BUILD_DIR = pathlib.Path(os.environ.get("SEAHOLD_BUILD_DIR", SOURCE_DIR / "build" / "release"))


@pytest.fixture(scope="session")
def cli():
    """A function running `seahold ARGS...` (argument vector, no shell); returns the process."""
    exe = pathlib.Path(os.environ.get("SEAHOLD_CLI", BUILD_DIR / "bin" / "seahold"))
    assert exe.is_file(), f"the seahold CLI is not built at {exe}"

    def run(*args, check=True):
        p = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True, timeout=600)
        if check:
            assert p.returncode == 0, f"seahold {' '.join(map(str, args))} failed: {p.stderr}"
        return p

    return run


def read_summary(folder):
    return json.loads((pathlib.Path(folder) / "summary.json").read_text())


# The figures that measure the machine, not the run.
TIMING_KEYS = {"wall_time_s", "realtime_factor"}

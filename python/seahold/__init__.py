"""seahold: underwater visual station keeping from Python.

The C++ core (closed-loop runs of the ANGUS 003 model under a current, the camera, the
homography and Tsai's decomposition, the 2 1/2 D law) with numpy arrays in and out:

    import seahold
    r = seahold.run('ch6-run1')            # a preset, or seahold.load_scenario(...)
    r.summary['status']                    # the keys of summary.json
    r.timeseries['x_m']                    # the columns of timeseries.csv, numpy arrays

    def law(obs):                          # a Python control law, called each period
        return [-1.0 * obs.t_over_d[0], 0.0, 0.0, 0.0]
    seahold.run('ch6-run1', law=law)

Scenario overrides are a dict {key: value} with the keys of `seahold run --set` (for example
{'current.0': -0.3, 'control.Ts': 0.1}). Bad input raises seahold.InputError naming the key.
"""

from ._seahold import (  # noqa: F401  (re-exported)
    InputError,
    Observation,
    Result,
    Scenario,
    Simulation,
    homography,
    presets,
    render,
    timeseries_columns,
    track,
    tsai,
)
from . import _seahold

__all__ = [
    "InputError", "Observation", "Result", "Scenario", "Simulation", "homography", "load_scenario",
    "presets", "render", "run", "sweep", "timeseries_columns", "track", "tsai",
]


def _yaml_value(value):
    """The YAML text of a Python override value, as `--set key=value` takes it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml_value(v) for v in value) + "]"
    if isinstance(value, str):
        return value
    if hasattr(value, "tolist"):  # numpy scalars and arrays
        return _yaml_value(value.tolist())
    if isinstance(value, (int, float)):
        return repr(value)
    raise InputError(f"set: key value {value!r}: expected a number, bool, string or list")


def _sets(overrides):
    """{key: value} (or an iterable of 'key=value' strings) -> ['key=value', ...]."""
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [f"{k}={_yaml_value(v)}" for k, v in overrides.items()]
    if isinstance(overrides, str):
        return [overrides]
    return [str(s) for s in overrides]


def load_scenario(preset=None, path=None, set=None):
    """Loads a scenario: a built-in preset (see presets()) or a YAML file (path), with overrides
    set={key: value} applied last. Validated exactly as the CLI does: a bad key or value raises
    InputError naming the key and the reason."""
    return _seahold._load_scenario(preset=preset, path=None if path is None else str(path), sets=_sets(set))


def run(scenario="angus-2.5d-images", set=None, out=None, law=None, law_input="decomposed"):
    """Runs one closed-loop simulation to its end and returns a Result (.summary, .timeseries,
    .features). scenario: a Scenario or a preset name; set: overrides {key: value}; out: a new or
    empty folder to write the run folder into (scenario.yaml, timeseries.csv, features.csv,
    summary.json), none is written otherwise.

    law: a callable law(obs) -> command replacing the scenario's control law, called once per
    control period with a seahold.Observation; the command is a thrust demand [u v w r] or a dict
    {'demand': [u v w r], 'e': task function (6), 'integral': (6)} (e and integral are recorded).
    law_input says what the law takes: 'decomposed' (H and Tsai's decomposition: obs.H, obs.R,
    obs.t_over_d, obs.n, obs.det_H, obs.Z_ratio, the features), 'homography' (H and the features)
    or 'state' (obs.position_error and obs.velocity, the true state, no image). A law that raises
    stops the run with status 'error' and the exception's message as stop_reason.

    The GIL is released while C++ runs (a Python law takes it back for its call); Ctrl-C stops
    the run cleanly and raises KeyboardInterrupt."""
    return _seahold._run(scenario, sets=_sets(set), out=None if out is None else str(out), law=law,
                         law_input=law_input)


def sweep(scenario, grid, jobs=2, set=None):
    """Runs every combination of grid over the scenario in parallel (jobs threads, the GIL
    released), as `seahold sweep` does. grid: {key: [values]} or {key: 'start:stop:step'} (stop
    included), first key slowest. Returns a dict of the columns of the CLI's results.csv, one
    entry per run: the varied values, status, on_station, settling_time_s, final errors, ...,
    numpy arrays (NaN for an empty cell), status and stop_reason as lists of str."""
    return _seahold._sweep(scenario, sets=_sets(set), grid=dict(grid), jobs=jobs)

"""Python control laws in the loop: a PID equal to the built-in one, zero thrust, failures."""
import numpy as np
import pytest

import seahold

POSE = ["x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad", "u_mps", "v_mps", "w_mps", "p_radps",
        "q_radps", "r_radps"]


def make_pid(scenario):
    """The ground-truth PID (7.1) with restoring sign (A10), as gt-pid computes it (A13):
    integral_k = sum e_j Ts, demand = -(Kp e + Kd e_dot + Ki integral), e_dot the true velocity."""
    Kp, Kd, Ki, Ts = scenario.Kp[:2], scenario.Kd[:2], scenario.Ki[:2], scenario.Ts
    integral = np.zeros(2)

    def law(obs):
        nonlocal integral
        e = obs.position_error
        integral = integral + e * Ts
        term = Kp * e + Kd * obs.velocity + Ki * integral
        return {"demand": [-term[0], -term[1], 0.0, 0.0], "e": [e[0], e[1], 0, 0, 0, 0]}

    return law


def test_python_pid_reproduces_the_builtin_trajectory():
    sc = seahold.load_scenario("ch7-gt-pid")
    assert sc.scheme == "gt-pid"
    builtin = seahold.run(sc)
    python = seahold.run(sc, law=make_pid(sc), law_input="state")
    assert python.summary["status"] == builtin.summary["status"]
    assert python.summary["steps"] == builtin.summary["steps"] > 100
    for name in POSE + ["port", "starboard", "gamma", "alpha", "e1_x", "e2_y"]:
        np.testing.assert_allclose(python.timeseries[name], builtin.timeseries[name], rtol=0, atol=1e-9,
                                   err_msg=name)
    # and the law mattered: without it the vehicle moves differently
    assert np.ptp(builtin.timeseries["port"]) > 0.1


def test_zero_thrust_under_a_current_is_carried_away():
    calls = []

    def idle(obs):
        calls.append(obs.num_visible)
        assert obs.H.shape == (3, 3) and obs.R.shape == (3, 3) and obs.n.shape == (3,)
        return np.zeros(4)

    r = seahold.run("ch6-run1", law=idle)
    assert r.summary["status"] == "lost"
    assert "hold radius" in r.summary["stop_reason"]
    assert len(calls) == r.summary["steps"] - 1  # the period that crossed the radius recorded its pose
    np.testing.assert_array_equal(r.timeseries["port"], 0.0)
    # drifting with the current (-0.2, -0.1) m/s
    assert r.timeseries["x_m"][-1] < -1.0 and r.timeseries["y_m"][-1] < 0


def test_a_law_that_raises_stops_the_run_with_status_error():
    def broken(obs):
        if len(broken.seen) == 3:
            raise RuntimeError("thruster model unavailable")
        broken.seen.append(1)
        return [0.0, 0.0, 0.0, 0.0]

    broken.seen = []
    r = seahold.run("ch6-run1", law=broken)
    assert r.summary["status"] == "error"
    assert "thruster model unavailable" in r.summary["stop_reason"]
    assert r.summary["settling_time_s"] is None
    assert r.summary["steps"] == 4


@pytest.mark.parametrize("bad, reason", [([1.0, 2.0], "4 values"), ([0, float("nan"), 0, 0], "non-finite"),
                                         ("fast", "4 values"), ({"e": [0] * 6}, "demand")])
def test_a_bad_command_is_an_error_naming_it(bad, reason):
    r = seahold.run("ch6-run1", set={"duration": 5.0}, law=lambda obs: bad)
    assert r.summary["status"] == "error"
    assert reason in r.summary["stop_reason"]


def test_observation_is_only_valid_during_the_call():
    kept = []
    seahold.run("ch6-run1", set={"duration": 1.0}, law=lambda obs: kept.append(obs) or [0, 0, 0, 0])
    with pytest.raises(ValueError, match="during the law's call"):
        kept[0].H
    # the true state is only for a law that asks for it
    r = seahold.run("ch6-run1", set={"duration": 1.0}, law=lambda obs: obs.position_error)
    assert r.summary["status"] == "error" and "law_input='state'" in r.summary["stop_reason"]

"""seahold.Simulation: stepping one period at a time is the same loop as seahold.run."""
import numpy as np
import pytest

import seahold

POSE = ["x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"]
VEL = ["u_mps", "v_mps", "w_mps", "p_radps", "q_radps", "r_radps"]


def test_stepping_with_the_scenarios_law_is_the_run():
    sc = seahold.load_scenario("ch6-run1", set={"duration": 30.0})
    ts = seahold.run(sc).timeseries
    sim = seahold.Simulation(sc)
    for k in range(len(ts["t_s"])):
        assert sim.time == ts["t_s"][k]
        np.testing.assert_array_equal(sim.state["eta"], [ts[c][k] for c in POSE])
        np.testing.assert_array_equal(sim.state["nu"], [ts[c][k] for c in VEL])
        assert len(sim.features()) == ts["n_features"][k]
        if k + 1 < len(ts["t_s"]):
            sim.step()
    with pytest.raises(StopIteration):
        sim.step()
        sim.step()
    assert sim.done and sim.summary["status"] == "undecided"
    sim.reset()
    assert sim.time == 0.0 and not sim.done


def test_a_zero_command_lets_the_current_carry_the_vehicle():
    sim = seahold.Simulation("ch6-run1")
    for _ in range(50):  # 10 s
        sim.step([0.0, 0.0, 0.0, 0.0])
    held = seahold.Simulation("ch6-run1")
    for _ in range(50):
        held.step()
    drift = sim.state["eta"][:2]
    assert drift[0] < -0.5 and drift[1] < -0.2  # towards the current (-0.2, -0.1) m/s
    assert np.linalg.norm(held.state["eta"][:2]) < np.linalg.norm(drift) / 2
    with pytest.raises(seahold.InputError, match="command"):
        sim.step([0.0, float("nan"), 0.0, 0.0])


def test_image_is_the_rendered_frame():
    sim = seahold.Simulation("angus-2.5d-images")
    assert seahold.Simulation("ch6-run1").image() is None
    img = sim.image()
    assert img.dtype == np.uint8 and img.ndim == 2 and img.shape[0] > 100 and img.shape[1] > 100
    assert img.std() > 5
    f = sim.features()
    assert len(f) == 60  # tracker.features of the preset (defaults.yaml)
    assert (f >= 0).all() and (f[:, 0] < img.shape[1]).all() and (f[:, 1] < img.shape[0]).all()
    first = img.copy()
    sim.step()
    sim.step()
    assert not np.array_equal(sim.image(), first)  # the vehicle moved, the view changed
    np.testing.assert_array_equal(img, first)  # an earlier image is not overwritten

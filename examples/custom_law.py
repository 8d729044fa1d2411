"""A custom control law in Python: a ground-truth PID with anti-windup, against the built-in one.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/custom_law.py [OUT.png]
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import seahold  # noqa: E402

scenario = seahold.load_scenario("ch7-gt-pid-unsaturated")  # surge/sway model, current (-0.2, -0.5) m/s
Kp, Kd, Ki, Ts = scenario.Kp[:2], scenario.Kd[:2], scenario.Ki[:2], scenario.Ts
integral = np.zeros(2)


def pid_with_antiwindup(obs):
    """[u v w r] from the true position error and velocity (law_input='state'), (7.1) with the
    integral clamped to +-20 m s."""
    global integral
    e = obs.position_error
    integral = np.clip(integral + e * Ts, -20.0, 20.0)
    u = -(Kp * e + Kd * obs.velocity + Ki * integral)
    return {"demand": [u[0], u[1], 0.0, 0.0], "e": [e[0], e[1], 0, 0, 0, 0]}


custom = seahold.run(scenario, law=pid_with_antiwindup, law_input="state")
builtin = seahold.run(scenario)
fig, ax = plt.subplots(figsize=(7, 4))
for r, label in ((builtin, "built-in gt-pid"), (custom, "Python PID, anti-windup")):
    ts = r.timeseries
    ax.plot(ts["t_s"], np.hypot(ts["x_m"], ts["y_m"]), label=f"{label}: {r.summary['status']}")
ax.set(xlabel="t (s)", ylabel="distance from station (m)", title=scenario.description[:60])
ax.legend()
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "custom_law.png", dpi=100)
print(f"custom: {custom.summary['status']}, built-in: {builtin.summary['status']}")

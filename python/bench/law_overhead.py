"""Cost of a Python control law per control period, against the built-in C++ law, side by side.

    PYTHONPATH=build/release/python /usr/bin/python3 python/bench/law_overhead.py [REPEATS]

Runs ch7-gt-pid-unsaturated (the ground-truth PID on the surge/sway model), 4000 s at
T_s = 0.2 s (20000 periods, so that loading the scenario is negligible), with the built-in C++
law and with the same PID written in Python (plain floats, and numpy), each giving the same
trajectory and so the same number of periods; repeats interleaved, reports the smallest CPU
time of this process (time.process_time: a shared machine's load inflates wall times) of each
per period and the Python laws' overhead over the C++ law in microseconds per period.
"""
import sys
import time

import numpy as np

import seahold


def float_pid(sc):
    kpx, kpy = sc.Kp[:2]
    kdx, kdy = sc.Kd[:2]
    kix, kiy = sc.Ki[:2]
    Ts = sc.Ts
    state = [0.0, 0.0]

    def law(obs):
        ex, ey = obs.position_error
        vx, vy = obs.velocity
        state[0] += ex * Ts
        state[1] += ey * Ts
        return (-(kpx * ex + kdx * vx + kix * state[0]), -(kpy * ey + kdy * vy + kiy * state[1]), 0.0, 0.0)

    return law


def numpy_pid(sc):
    Kp, Kd, Ki, Ts = sc.Kp[:2], sc.Kd[:2], sc.Ki[:2], sc.Ts
    integral = np.zeros(2)

    def law(obs):
        nonlocal integral
        e = obs.position_error
        integral = integral + e * Ts
        u = -(Kp * e + Kd * obs.velocity + Ki * integral)
        return (u[0], u[1], 0.0, 0.0)

    return law


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 7
    sc = seahold.load_scenario("ch7-gt-pid-unsaturated", set={"duration": 4000.0, "control.Ts": 0.2})
    variants = {"C++ gt-pid": None, "Python PID (floats)": float_pid, "Python PID (numpy)": numpy_pid}
    best = {name: float("inf") for name in variants}
    steps = {}
    for _ in range(repeats):
        for name, make in variants.items():
            kwargs = {} if make is None else {"law": make(sc), "law_input": "state"}
            t0 = time.process_time()
            r = seahold.run(sc, **kwargs)
            best[name] = min(best[name], time.process_time() - t0)
            steps[name] = r.summary["steps"]
    assert len(set(steps.values())) == 1, f"the laws gave different runs: {steps}"
    n = steps["C++ gt-pid"]
    base = best["C++ gt-pid"] / n * 1e6
    print(f"{sc.name}, {n} periods, least CPU time of {repeats}")
    print(f"{'law':24s} {'us/period':>10s} {'overhead us':>12s} {'ratio':>6s}")
    for name in variants:
        per = best[name] / n * 1e6
        print(f"{name:24s} {per:10.2f} {per - base:12.2f} {per / base:6.2f}")


if __name__ == "__main__":
    main()

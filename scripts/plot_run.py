#!/usr/bin/python3
"""Figures of one seahold run folder (figs. 6.2-6.8 of the thesis): writes RUN/figures/*.png.

Usage: /usr/bin/python3 scripts/plot_run.py RUN_FOLDER [RUN_FOLDER ...]
Reads timeseries.csv and features.csv; needs python3-matplotlib (scripts/setup.sh installs it).
"""
import csv
import math
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_run.py: matplotlib is missing: install python3-matplotlib and run with /usr/bin/python3")


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def save(fig, folder, name):
    os.makedirs(os.path.join(folder, "figures"), exist_ok=True)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "figures", name), dpi=90)
    plt.close(fig)


def lines(folder, name, title, t, series, ylabel):
    fig, ax = plt.subplots(figsize=(7, 3.6))
    for label, values in series:
        ax.plot(t, values, label=label, lw=1)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, folder, name)


def plot_run(folder):
    ts = read_csv(os.path.join(folder, "timeseries.csv"))
    if not ts:
        print(f"plot_run.py: {folder}: no rows in timeseries.csv")
        return
    t = ts["t_s"]
    x0, y0, z0 = ts["x_m"][0], ts["y_m"][0], ts["z_m"][0]
    title = os.path.basename(os.path.normpath(folder))
    lines(folder, "position_error.png", f"{title}: position error (fig. 6.2)", t,
          [("x", [v - x0 for v in ts["x_m"]]), ("y", [v - y0 for v in ts["y_m"]]),
           ("z", [v - z0 for v in ts["z_m"]])], "m")
    lines(folder, "orientation_error.png", f"{title}: orientation error (fig. 6.3)", t,
          [(k, [math.degrees(v - ts[c][0]) for v in ts[c]])
           for k, c in (("roll", "roll_rad"), ("pitch", "pitch_rad"), ("yaw", "yaw_rad"))], "deg")
    lines(folder, "task_translation.png", f"{title}: task function, translation (fig. 6.4)", t,
          [("x - x*", ts["e1_x"]), ("y - y*", ts["e2_y"]), ("ln Z/Z*", ts["e3_lnZ"])], "")
    lines(folder, "task_rotation.png", f"{title}: task function, rotation (fig. 6.5)", t,
          [("theta u x", ts["e4_thetau_x_rad"]), ("theta u y", ts["e5_thetau_y_rad"]),
           ("theta u z", ts["e6_thetau_z_rad"])], "rad")
    lines(folder, "thrusters.png", f"{title}: thruster values (fig. 6.6)", t,
          [(k, ts[k]) for k in ("port", "starboard", "gamma", "alpha")], "normalised thrust")
    ft_path = os.path.join(folder, "features.csv")
    if os.path.exists(ft_path):
        ft = read_csv(ft_path)
        ids = sorted(set(int(i) for i in ft["id"]))
        fig, ax = plt.subplots(figsize=(7, 3.6))
        fig2, ax2 = plt.subplots(figsize=(5, 5))
        for i in ids:
            idx = [k for k, v in enumerate(ft["id"]) if int(v) == i and ft["visible"][k] > 0]
            tt = [ft["t_s"][k] for k in idx]
            ax.plot(tt, [ft["u_star_px"][k] - ft["u_px"][k] for k in idx], lw=0.8, label=f"u*-u {i + 1}")
            ax.plot(tt, [ft["v_star_px"][k] - ft["v_px"][k] for k in idx], lw=0.8, ls="--", label=f"v*-v {i + 1}")
            ax2.plot([ft["u_px"][k] for k in idx], [ft["v_px"][k] for k in idx], lw=0.8)
            if idx:
                ax2.plot(ft["u_star_px"][idx[0]], ft["v_star_px"][idx[0]], "k+")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("pixels")
        ax.set_title(f"{title}: pixel errors (fig. 6.7)", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, ncol=5)
        save(fig, folder, "pixel_errors.png")
        ax2.add_patch(plt.Rectangle((0, 0), 512, 512, fill=False, ls=":", color="grey"))
        ax2.set_xlim(-50, 562)
        ax2.set_ylim(562, -50)
        ax2.set_aspect("equal")
        ax2.set_title(f"{title}: feature trajectories (fig. 6.8)", fontsize=10)
        save(fig2, folder, "feature_trajectories.png")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for run in sys.argv[1:]:
        plot_run(run)

#!/usr/bin/python3
"""Chapter 3 figures: model vs robot position and velocity for the three thrust tests.

Reads OUT/ch3/{surge,sway,combined}.csv (written by seahold::experiments::reproduceCh3) and
writes OUT/figures/ch3_<test>_position.png and ch3_<test>_velocity.png (X and Y side by side,
as figs. 3.4-3.15 of the thesis).

usage: plot_ch3.py OUT_DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def save(fig, path):
    tmp = path + ".partial.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)


def plot(out_dir, name):
    d = read(os.path.join(out_dir, "ch3", name + ".csv"))
    t = d["t_s"]
    for kind, unit, cols in (
        ("position", "m", (("model_x_m", "robot_x_m", "X"), ("model_y_m", "robot_y_m", "Y"))),
        ("velocity", "m/s", (("model_u_mps", "robot_u_mps", "surge (X)"), ("model_v_mps", "robot_v_mps", "sway (Y)"))),
    ):
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        for ax, (m, r, label) in zip(axes, cols):
            ax.plot(t, d[m], "-", color="tab:red", label="vehicle model")
            ax.plot(t, d[r], "--", color="tab:blue", label="Cartesian robot")
            ax.set_xlabel("t (s)")
            ax.set_ylabel(f"{label} {kind} ({unit})")
            ax.grid(True, alpha=0.3)
            ax.legend(loc="best")
        fig.suptitle(f"Chapter 3, full {name} thrust test: {kind}")
        fig.tight_layout()
        save(fig, os.path.join(out_dir, "figures", f"ch3_{name}_{kind}.png"))


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out_dir = sys.argv[1]
    os.makedirs(os.path.join(out_dir, "figures"), exist_ok=True)
    for name in ("surge", "sway", "combined"):
        plot(out_dir, name)
    return 0


if __name__ == "__main__":
    sys.exit(main())

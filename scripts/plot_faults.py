#!/usr/bin/python3
"""Figures of the fault campaign (`seahold reproduce faults --out DIR`).

Usage: /usr/bin/python3 scripts/plot_faults.py DIR
Reads DIR/faults/results.csv; writes DIR/faults/figures/excursion_<preset>.png (max excursion
after the fault's start, by fault and severity, not-recovered runs hatched) and, with
scripts/plot_run.py, the figures of the worst-case run folders DIR/faults/runs/*/figures/, plus
a fault-window plot of each (position error with the fault and the fresh-measurement flags).
"""
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_run  # noqa: E402  (checks for matplotlib)

import matplotlib.pyplot as plt  # noqa: E402


def main(out):
    base = os.path.join(out, "faults")
    with open(os.path.join(base, "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_faults.py: {base}/results.csv has no rows")
    figdir = os.path.join(base, "figures")
    os.makedirs(figdir, exist_ok=True)
    for preset in sorted(set(r["preset"] for r in rows)):
        rs = [r for r in rows if r["preset"] == preset]
        labels = [r["fault"] + ("" if r["fault"] == "none" else
                               " " + (r["duration_s"] + " s" if r["fault"] in ("dropped_frames", "frozen_camera")
                                      else r["severity"])) for r in rs]
        values = [float(r["max_excursion_after_fault_m"]) for r in rs]
        fig, ax = plt.subplots(figsize=(7, 0.22 * len(rs) + 1.2))
        bars = ax.barh(range(len(rs)), values, color=["tab:blue" if r["recovered"] == "1" else "tab:red" for r in rs])
        for b, r in zip(bars, rs):
            if r["recovered"] != "1":
                b.set_hatch("//")
        ax.set_yticks(range(len(rs)))
        ax.set_yticklabels(labels, fontsize=7)
        ax.invert_yaxis()
        ax.set_xlabel("max excursion from the fault's start on (m); red: not recovered")
        ax.set_title(f"{preset}: faults in the loop", fontsize=10)
        ax.grid(axis="x", alpha=0.3)
        plot_run.save(fig, base, f"excursion_{preset}.png")
    runs = os.path.join(base, "runs")
    for r in rows:
        if not r["figures"]:
            continue
        folder = os.path.join(runs, r["figures"])
        if not os.path.isdir(folder):
            continue
        plot_run.plot_run(folder)
        ts = plot_run.read_csv(os.path.join(folder, "timeseries.csv"))
        if not ts:
            continue
        t = ts["t_s"]
        fig, ax = plt.subplots(figsize=(7, 3.6))
        for k in ("x_m", "y_m", "z_m"):
            ax.plot(t, [v - ts[k][0] for v in ts[k]], lw=1, label=k[0])
        lo, hi = ax.get_ylim()
        ax.fill_between(t, lo, hi, where=[v > 0 for v in ts["fault"]], color="tab:red", alpha=0.12, label="fault")
        ax.fill_between(t, lo, hi, where=[v < 1 for v in ts["fresh_measurement"]], color="k", alpha=0.12,
                        label="no fresh image: command held")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("position error (m)")
        ax.set_title(f"{r['figures']}: {r['status']}", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        plot_run.save(fig, folder, "fault_window.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_faults.py DIR")
    main(sys.argv[1])

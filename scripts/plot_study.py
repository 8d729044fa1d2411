#!/usr/bin/python3
"""Histograms of a Monte-Carlo study (`seahold study ... --out DIR`).

Usage: /usr/bin/python3 scripts/plot_study.py DIR
Reads DIR/results.csv; writes DIR/figures/study_{final_error,excursion,limit_cycle,saturation}.png.
The final error is the norm of (final_x_m, final_y_m, final_z_m), over the runs that have one.
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_run  # noqa: E402,F401  (checks for matplotlib, selects the Agg backend)

import matplotlib.pyplot as plt  # noqa: E402


def numbers(rows, key):
    out = []
    for r in rows:
        try:
            v = float(r[key])
        except (KeyError, ValueError):
            continue
        if math.isfinite(v):
            out.append(v)
    return out


def main(out):
    with open(os.path.join(out, "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_study.py: {out}/results.csv has no rows")
    final = []
    for r in rows:
        try:
            final.append(math.sqrt(sum(float(r[k]) ** 2 for k in ("final_x_m", "final_y_m", "final_z_m"))))
        except ValueError:
            pass  # no steady state (lost, diverged)
    figdir = os.path.join(out, "figures")
    os.makedirs(figdir, exist_ok=True)
    series = [("final_error", "final position error (m)", final),
              ("excursion", "max excursion (m)", numbers(rows, "max_excursion_m")),
              ("limit_cycle", "limit cycle, peak to peak (m)", numbers(rows, "limit_cycle_m")),
              ("saturation", "periods with a saturated thruster (fraction)", numbers(rows, "saturated_fraction"))]
    for name, label, values in series:
        fig, ax = plt.subplots(figsize=(5, 3.2))
        if values:
            ax.hist(values, bins=min(30, max(5, len(values) // 4)), color="#3b6ea8")
        ax.set_xlabel(label)
        ax.set_ylabel("runs")
        ax.set_title(f"{len(values)} of {len(rows)} runs")
        fig.tight_layout()
        fig.savefig(os.path.join(figdir, f"study_{name}.png"), dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])

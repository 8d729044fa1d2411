#!/usr/bin/python3
"""Chapter 6 figures: every run folder under OUT/runs, plus the slope comparison (fig. 6.27).

Usage: /usr/bin/python3 scripts/plot_ch6.py OUT
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import plot_run, read_csv, plt, save  # noqa: E402


def main(out):
    runs = os.path.join(out, "runs")
    if not os.path.isdir(runs):
        sys.exit(f"plot_ch6.py: {runs} not found: run `seahold reproduce ch6 --out {out}` first")
    for name in sorted(os.listdir(runs)):
        if os.path.exists(os.path.join(runs, name, "timeseries.csv")):
            plot_run(os.path.join(runs, name))
    slopes = [s for s in (30, 45, 60, 75, 80) if os.path.exists(os.path.join(runs, f"ch6-slope-{s}", "timeseries.csv"))]
    if slopes:
        fig, axes = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
        for s in slopes:
            ts = read_csv(os.path.join(runs, f"ch6-slope-{s}", "timeseries.csv"))
            for ax, key in zip(axes, ("x_m", "y_m", "z_m")):
                ax.plot(ts["t_s"], ts[key], lw=0.8, label=f"{s} deg")
        for ax, key in zip(axes, ("x", "y", "z")):
            ax.set_ylabel(f"{key} error (m)")
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=7)
        axes[0].set_title("Target orientation: position errors (fig. 6.27)", fontsize=10)
        axes[-1].set_xlabel("time (s)")
        os.makedirs(os.path.join(out, "figures"), exist_ok=True)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "figures", "ch6_slopes.png"), dpi=90)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])

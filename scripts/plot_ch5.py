#!/usr/bin/python3
"""Chapter 5 figures: the feature tracker on rendered underwater scenes.

Reads OUT/ch5/{interframe,window_size,illumination}.csv (written by
seahold::experiments::reproduceCh5) and writes into OUT/figures/:
  ch5_features_vs_time.png  features kept vs time per speed, mean over the directions (fig. 5.8),
                            one panel per number of pyramid levels; a run stopped below 4
                            features keeps its last count
  ch5_window_size.png       per window size at 0.3 and 0.5 cm/s: features kept vs time
                            (figs. 5.9, 5.11), the integral (5.8) normalised by the largest
                            final value (figs. 5.10, 5.12), and the RMS error against the truth
  ch5_illumination.png      mean and s.d. of the interframe displacement vs lamp level on
                            gravel (figs. 5.15, 5.16)

usage: plot_ch5.py OUT_DIR
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def save(fig, path):
    tmp = path + ".partial.png"
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    os.replace(tmp, path)


def features_vs_time(out_dir):
    rows = read(os.path.join(out_dir, "ch5", "interframe.csv"))
    runs = defaultdict(list)  # (levels, speed, angle) -> [(frame, t, n)]
    for r in rows:
        runs[(int(r["levels"]), r["speed_cm_s"], r["angle_deg"])].append((int(r["frame"]), r["t_s"], r["n_tracked"]))
    levels = sorted({k[0] for k in runs})
    speeds = sorted({k[1] for k in runs})
    frames = max(len(v) for v in runs.values())
    dt = max(r["t_s"] for r in rows) / max(frames - 1, 1)
    fig, axes = plt.subplots(1, len(levels), figsize=(6 * len(levels), 4.2), squeeze=False)
    cmap = plt.get_cmap("viridis")
    for ax, lv in zip(axes[0], levels):
        for i, v in enumerate(speeds):
            series = [sorted(runs[k]) for k in runs if k[0] == lv and k[1] == v]
            mean = []
            for f in range(frames):
                mean.append(sum(s[min(f, len(s) - 1)][2] for s in series) / len(series))
            d = v / 100.0 / 5.0 * 801.6 / 1.1
            ax.plot([f * dt for f in range(frames)], mean, color=cmap(i / max(len(speeds) - 1, 1)),
                    label=f"{v:g} cm/s ({d:.1f} px/frame)")
        ax.axhline(4, color="grey", ls=":", lw=1)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("features tracked (mean over directions)")
        ax.set_title(f"{lv} pyramid level{'s' if lv > 1 else ''}, 13 x 13 window")
        ax.set_ylim(0, 21)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="lower left", fontsize=8)
    fig.suptitle("Chapter 5: features tracked vs time for camera speeds (cf. fig. 5.8)")
    fig.tight_layout()
    save(fig, os.path.join(out_dir, "figures", "ch5_features_vs_time.png"))


def window_size(out_dir):
    rows = read(os.path.join(out_dir, "ch5", "window_size.csv"))
    runs = defaultdict(list)
    for r in rows:
        runs[(r["speed_cm_s"], int(r["window_px"]))].append(r)
    speeds = sorted({k[0] for k in runs})
    windows = sorted({k[1] for k in runs})
    fig, axes = plt.subplots(len(speeds), 3, figsize=(15, 4 * len(speeds)), squeeze=False)
    cmap = plt.get_cmap("plasma")
    for row, v in zip(axes, speeds):
        integrals = {}
        for w in windows:
            s = sorted(runs[(v, w)], key=lambda r: r["frame"])
            acc, cum = 0.0, []
            for r in s:
                if r["frame"] >= 1:
                    acc += r["n_tracked"]
                cum.append(acc)
            integrals[w] = (s, cum)
        M = max(c[-1] for _, c in integrals.values()) or 1.0
        for i, w in enumerate(windows):
            s, cum = integrals[w]
            t = [r["t_s"] for r in s]
            c = cmap(i / max(len(windows) - 1, 0.8) * 0.85)
            row[0].plot(t, [r["n_tracked"] for r in s], color=c, label=f"{w} x {w}")
            row[1].plot(t, [x / M for x in cum], color=c, label=f"{w} x {w}")
            row[2].plot(t[1:], [r["rms_error_px"] for r in s][1:], color=c, label=f"{w} x {w}")
        row[0].set_ylabel("features tracked")
        row[1].set_ylabel("N(p), integral (5.8)")
        row[2].set_ylabel("RMS error vs truth (px)")
        row[0].set_title(f"{v:g} cm/s: features tracked (cf. fig. {'5.9' if v < 0.4 else '5.11'})")
        row[1].set_title(f"{v:g} cm/s: normalised integral (cf. fig. {'5.10' if v < 0.4 else '5.12'})")
        row[2].set_title(f"{v:g} cm/s: tracking error against the renderer's truth")
        for ax in row:
            ax.set_xlabel("t (s)")
            ax.grid(True, alpha=0.3)
            ax.legend(loc="best", fontsize=8)
    fig.suptitle("Chapter 5: influence of the window size")
    fig.tight_layout()
    save(fig, os.path.join(out_dir, "figures", "ch5_window_size.png"))


def illumination(out_dir):
    rows = sorted(read(os.path.join(out_dir, "ch5", "illumination.csv")), key=lambda r: r["lamp_percent"])
    lamp = [r["lamp_percent"] for r in rows]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    axes[0].plot(lamp, [r["mean_u_px"] for r in rows], "o-", label="horizontal (u)")
    axes[0].plot(lamp, [r["mean_v_px"] for r in rows], "s--", label="vertical (v)")
    axes[0].set_ylabel("mean interframe displacement (px)")
    axes[0].set_title("mean (cf. fig. 5.15)")
    axes[1].plot(lamp, [r["sd_u_px"] for r in rows], "o-", label="horizontal (u)")
    axes[1].plot(lamp, [r["sd_v_px"] for r in rows], "s--", label="vertical (v)")
    axes[1].set_ylabel("s.d. of interframe displacement (px)")
    axes[1].set_title("standard deviation (cf. fig. 5.16)")
    for ax in axes:
        ax.axvspan(30, 55, color="tab:green", alpha=0.1, label="thesis: tracker ran (30-55 %)")
        ax.set_xlabel("lamp level (%)")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    fig.suptitle("Chapter 5: static camera over gravel, sensitivity to illumination")
    fig.tight_layout()
    save(fig, os.path.join(out_dir, "figures", "ch5_illumination.png"))


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out_dir = sys.argv[1]
    os.makedirs(os.path.join(out_dir, "figures"), exist_ok=True)
    features_vs_time(out_dir)
    window_size(out_dir)
    illumination(out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Error-versus-time plots of quartet-bench's results.csv (log-log, one line per method).

Usage: python3 tools/bench_plots.py OUT/results.csv OUT
Writes OUT/SCENE-METRIC.png for relmse, rmse and mape (and hard_relmse when the scene has a
hard-pixel mask): the line is the median over seeds at each checkpoint, the band the range
over seeds. Needs matplotlib (Debian: python3-matplotlib, installed by tools/setup.sh).
"""
import csv
import os
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # headless: no display is needed to write PNGs
import matplotlib.pyplot as plt  # noqa: E402

METRICS = [("relmse", "relMSE"), ("rmse", "RMSE"), ("mape", "MAPE"), ("hard_relmse", "relMSE (hard pixels)")]


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def curves(rows, scene, metric):
    """method -> sorted list of (median seconds, median, min, max) per checkpoint."""
    by_checkpoint = defaultdict(lambda: defaultdict(list))
    for r in rows:
        if r["scene"] != scene or r[metric] == "":
            continue
        by_checkpoint[r["method"]][int(r["checkpoint"])].append((float(r["seconds"]), float(r[metric])))
    result = {}
    for method, checkpoints in by_checkpoint.items():
        points = []
        for k in sorted(checkpoints):
            seconds = [s for s, _ in checkpoints[k]]
            errors = [e for _, e in checkpoints[k]]
            points.append((statistics.median(seconds), statistics.median(errors), min(errors), max(errors)))
        result[method] = points
    return result


def plot(rows, scene, metric, label, out_dir):
    data = curves(rows, scene, metric)
    if not data:
        return None
    fig, ax = plt.subplots(figsize=(6, 4.5), dpi=120)
    for method, points in data.items():
        t = [p[0] for p in points]
        line = ax.plot(t, [p[1] for p in points], marker="o", markersize=3, label=method)[0]
        ax.fill_between(t, [p[2] for p in points], [p[3] for p in points], color=line.get_color(), alpha=0.2)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("render time (s)")
    ax.set_ylabel(label)
    ax.set_title(f"{scene}: {label} vs time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    path = os.path.join(out_dir, f"{scene}-{metric}.png")
    fig.savefig(path + ".tmp.png")
    plt.close(fig)
    os.replace(path + ".tmp.png", path)  # atomic, like every other Quartet output
    return path


def main(argv):
    if len(argv) != 3:
        print("usage: bench_plots.py RESULTS.csv OUT_DIR", file=sys.stderr)
        return 2
    try:
        rows = read_rows(argv[1])
    except (OSError, csv.Error, KeyError) as e:
        print(f"bench_plots: {argv[1]}: {e}", file=sys.stderr)
        return 2
    os.makedirs(argv[2], exist_ok=True)
    scenes = list(dict.fromkeys(r["scene"] for r in rows))
    for scene in scenes:
        for metric, label in METRICS:
            path = plot(rows, scene, metric, label, argv[2])
            if path:
                print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

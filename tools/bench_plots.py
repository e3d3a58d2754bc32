#!/usr/bin/env python3
"""Error-versus-time plots of quartet-bench's results.csv (log-log, one line per method).

Usage: python3 tools/bench_plots.py OUT/results.csv OUT [--external SCENE=CURVES.csv ...]
--external adds another renderer's measured curves to SCENE's relMSE plots as dashed lines, from
a CSV with columns method, wall_seconds, relmse_eps1e-2, relmse_eps1e-3 (the format of
../shared/peer/door-ajar/seed-code-curves.csv, the seed paper's own code on door-ajar).
Writes OUT/SCENE-METRIC.png for relmse, rmse and mape (and hard_relmse when the scene has a
hard-pixel mask): the line is the median over seeds at each checkpoint, the band the range
over seeds. With OUT/images (written by quartet-bench), also OUT/SCENE-equal-time.png: the
reference and every method's image at the last checkpoint of seed 1, whole, and below them the
same zoomed crop, placed where the methods' images differ most from the reference. Needs matplotlib (Debian: python3-matplotlib, installed by tools/setup.sh).
"""
import csv
import os
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # headless: no display is needed to write PNGs
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402  (ships with python3-matplotlib)

METRICS = [("relmse", "relMSE"), ("relmse_eps1e-3", "relMSE (eps 1e-3)"), ("rmse", "RMSE"), ("mape", "MAPE"),
           ("hard_relmse", "relMSE (hard pixels)"), ("indirect_relmse", "relMSE (photon term vs indirect reference)")]
# results.csv metric -> the external curves' column holding the same quantity
EXTERNAL_COLUMNS = {"relmse": "relmse_eps1e-2", "relmse_eps1e-3": "relmse_eps1e-3"}


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def curves(rows, scene, metric):
    """method -> sorted list of (median seconds, median, min, max) per checkpoint."""
    by_checkpoint = defaultdict(lambda: defaultdict(list))
    for r in rows:
        if r["scene"] != scene or r.get(metric, "") == "":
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


def plot(rows, scene, metric, label, out_dir, external=None):
    data = curves(rows, scene, metric)
    if not data:
        return None
    fig, ax = plt.subplots(figsize=(6, 4.5), dpi=120)
    colours = {}
    for method, points in data.items():
        t = [p[0] for p in points]
        line = ax.plot(t, [p[1] for p in points], marker="o", markersize=3, label=method)[0]
        colours[method] = line.get_color()
        ax.fill_between(t, [p[2] for p in points], [p[3] for p in points], color=line.get_color(), alpha=0.2)
    column = EXTERNAL_COLUMNS.get(metric)
    if external and column:
        by_method = defaultdict(list)
        for r in external:
            by_method[r["method"]].append((float(r["wall_seconds"]), float(r[column])))
        for method, points in by_method.items():
            points.sort()
            ax.plot([p[0] for p in points], [p[1] for p in points], linestyle="--", marker="x", markersize=3,
                    color=colours.get(method), label=f"seed code: {method}")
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


def worst_window(reference, images, size):
    """Top-left corner of the size x size window where the images' mean squared difference to
    the reference (display values, summed over methods) is largest."""
    h, w = reference.shape[:2]
    err = sum(((img[..., :3] - reference[..., :3]) ** 2).sum(axis=2) for img in images)
    # Summed-area table: every window's sum in O(1).
    sat = err.cumsum(0).cumsum(1)
    sat = np.pad(sat, ((1, 0), (1, 0)))
    best, corner = -1.0, (0, 0)
    for y in range(0, h - size + 1):
        for x in range(0, w - size + 1):
            total = sat[y + size, x + size] - sat[y, x + size] - sat[y + size, x] + sat[y, x]
            if total > best:
                best, corner = total, (y, x)
    return corner


def equal_time_figure(rows, scene, out_dir):
    images_dir = os.path.join(out_dir, "images")
    ref_path = os.path.join(images_dir, f"{scene}-reference.png")
    methods = [m for m in dict.fromkeys(r["method"] for r in rows if r["scene"] == scene)
               if os.path.exists(os.path.join(images_dir, f"{scene}-{m}.png"))]
    if not os.path.exists(ref_path) or not methods:
        return None
    reference = plt.imread(ref_path)
    images = [plt.imread(os.path.join(images_dir, f"{scene}-{m}.png")) for m in methods]
    seconds = {}
    for r in rows:
        if r["scene"] == scene and r["seed"] == "1":
            seconds[r["method"]] = max(seconds.get(r["method"], 0.0), float(r["seconds"]))
    size = max(8, min(reference.shape[:2]) // 4)
    y, x = worst_window(reference, images, size)
    columns = 1 + len(methods)
    fig, axes = plt.subplots(2, columns, figsize=(2.2 * columns, 4.6), dpi=120, squeeze=False)
    panels = [("reference", reference)] + [
        (f"{m}, {seconds.get(m, 0):.3g} s", img) for m, img in zip(methods, images)]
    for col, (title, img) in enumerate(panels):
        axes[0][col].imshow(img, interpolation="nearest")
        axes[0][col].add_patch(plt.Rectangle((x - 0.5, y - 0.5), size, size, fill=False, color="yellow", lw=1))
        axes[0][col].set_title(title, fontsize=8)
        axes[1][col].imshow(img[y:y + size, x:x + size], interpolation="nearest")
        for row in (0, 1):
            axes[row][col].set_xticks([])
            axes[row][col].set_yticks([])
    fig.suptitle(f"{scene}: equal time (seed 1); below, the {size}x{size} crop in yellow", fontsize=9)
    fig.tight_layout()
    path = os.path.join(out_dir, f"{scene}-equal-time.png")
    fig.savefig(path + ".tmp.png")
    plt.close(fig)
    os.replace(path + ".tmp.png", path)
    return path


def main(argv):
    args, external_specs = [], []
    i = 1
    while i < len(argv):
        if argv[i] == "--external" and i + 1 < len(argv):
            external_specs.append(argv[i + 1])
            i += 2
        else:
            args.append(argv[i])
            i += 1
    if len(args) != 2 or any("=" not in e for e in external_specs):
        print("usage: bench_plots.py RESULTS.csv OUT_DIR [--external SCENE=CURVES.csv ...]", file=sys.stderr)
        return 2
    try:
        rows = read_rows(args[0])
        external = {}
        for spec in external_specs:
            scene, path = spec.split("=", 1)
            external[scene] = read_rows(path)
    except (OSError, csv.Error, KeyError) as e:
        print(f"bench_plots: {e}", file=sys.stderr)
        return 2
    out_dir = args[1]
    os.makedirs(out_dir, exist_ok=True)
    scenes = list(dict.fromkeys(r["scene"] for r in rows))
    for scene in scenes:
        for metric, label in METRICS:
            path = plot(rows, scene, metric, label, out_dir, external.get(scene))
            if path:
                print(f"wrote {path}")
        path = equal_time_figure(rows, scene, out_dir)
        if path:
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

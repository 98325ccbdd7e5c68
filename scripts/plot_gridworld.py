#!/usr/bin/python3
"""Draws the gridworld advice maps written by ltt_gridworld_advice_map.

Usage: scripts/plot_gridworld.py ADVICE_CSV --out MAP.png [--curves CURVES_CSV --curves-out CURVES.png]

ADVICE_CSV has the columns teacher,row,col,kind,count (kind: open, wall, start, goal, damage).
One panel per teacher, in the file's order: the count of advice given in each cell as colour
(and as a number where it is not zero), walls in grey, the start, goal and damaging cell
marked S, G and X; the panel's title is the teacher spec and its total. With --curves, the
mean learning curves (teacher,trials,episodes,mean_score,sd_over_trials) are drawn too, with
a 95% band for the mean over the trials.
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

MAP_COLUMNS = ["teacher", "row", "col", "kind", "count"]
CURVE_COLUMNS = ["teacher", "trials", "episodes", "mean_score", "sd_over_trials"]
KINDS = {"open", "wall", "start", "goal", "damage"}
MARKS = {"start": "S", "goal": "G", "damage": "X"}


def fail(message):
    print(f"plot_gridworld.py: {message}", file=sys.stderr)
    sys.exit(2)


def read_rows(path, columns):
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames != columns:
                fail(f"{path}: expected the columns {','.join(columns)}, found "
                     f"{','.join(reader.fieldnames or [])}")
            return list(reader)
    except OSError as e:
        fail(f"cannot read {path}: {e.strerror}")


def number(path, line, row, key, kind):
    try:
        return kind(row[key])
    except (TypeError, ValueError):
        fail(f"{path}, line {line}: {key} = {row[key]!r} is not a number")


def read_maps(path):
    """{teacher: (counts array, kinds array)} in the file's order."""
    rows = read_rows(path, MAP_COLUMNS)
    if not rows:
        fail(f"{path}: no cells")
    cells = {}
    for line, r in enumerate(rows, start=2):
        row, col = number(path, line, r, "row", int), number(path, line, r, "col", int)
        count = number(path, line, r, "count", int)
        if r["kind"] not in KINDS:
            fail(f"{path}, line {line}: kind = {r['kind']!r}, expected one of "
                 f"{', '.join(sorted(KINDS))}")
        if row < 0 or col < 0 or count < 0:
            fail(f"{path}, line {line}: row, col and count must not be negative")
        cells.setdefault(r["teacher"], []).append((row, col, r["kind"], count))
    maps = {}
    for teacher, entries in cells.items():
        rows_n = 1 + max(e[0] for e in entries)
        cols_n = 1 + max(e[1] for e in entries)
        if len(entries) != rows_n * cols_n:
            fail(f"{path}: teacher {teacher!r} has {len(entries)} cells, expected "
                 f"{rows_n} x {cols_n}")
        counts = np.zeros((rows_n, cols_n))
        kinds = np.full((rows_n, cols_n), "open", dtype=object)
        for row, col, kind, count in entries:
            counts[row, col] = count
            kinds[row, col] = kind
        maps[teacher] = (counts, kinds)
    return maps


def draw_maps(maps, out):
    n = len(maps)
    ncols = min(n, 4)
    nrows = math.ceil(n / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.2 * ncols, 4.2 * nrows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    for ax, (teacher, (counts, kinds)) in zip(axes.flat, maps.items()):
        shown = np.ma.masked_where(kinds == "wall", counts)
        cmap = plt.get_cmap("YlOrRd").copy()
        cmap.set_bad("0.45")  # walls
        image = ax.imshow(shown, cmap=cmap, vmin=0, vmax=max(1.0, counts.max()))
        fig.colorbar(image, ax=ax, fraction=0.046, pad=0.04)
        top = max(1.0, counts.max())
        for (row, col), kind in np.ndenumerate(kinds):
            if kind == "wall":
                continue
            dark = counts[row, col] > 0.6 * top
            colour = "white" if dark else "black"
            label = MARKS.get(kind, "")
            if counts[row, col] > 0:
                label = f"{label}{int(counts[row, col])}"
            if label:
                ax.text(col, row, label, ha="center", va="center", fontsize=7, color=colour,
                        fontweight="bold" if kind in MARKS else "normal")
        ax.set_xticks(range(counts.shape[1]))
        ax.set_yticks(range(counts.shape[0]))
        ax.tick_params(labelsize=7)
        ax.set_title(f"{teacher}\n{int(counts.sum())} pieces of advice", fontsize=9)
    fig.suptitle("Where the advice was given (summed over the trials; S start, G goal, "
                 "X damage, grey walls)", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def draw_curves(path, out):
    rows = read_rows(path, CURVE_COLUMNS)
    if not rows:
        fail(f"{path}: no points")
    curves = {}
    for line, r in enumerate(rows, start=2):
        curves.setdefault(r["teacher"], []).append(
            (number(path, line, r, "episodes", int), number(path, line, r, "mean_score", float),
             number(path, line, r, "sd_over_trials", float), number(path, line, r, "trials", int)))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for teacher, points in curves.items():
        x = np.array([p[0] for p in points])
        mean = np.array([p[1] for p in points])
        half = np.array([1.96 * p[2] / math.sqrt(max(1, p[3])) for p in points])
        ax.plot(x, mean, label=f"{teacher} ({points[0][3]} trials)")
        ax.fill_between(x, mean - half, mean + half, alpha=0.2)
    ax.set_xlabel("training episodes")
    ax.set_ylabel("mean greedy score")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("advice_csv", help="teacher,row,col,kind,count")
    ap.add_argument("--out", required=True, help="PNG of the advice maps")
    ap.add_argument("--curves", help="curves CSV (teacher,trials,episodes,mean_score,sd_over_trials)")
    ap.add_argument("--curves-out", help="PNG of the learning curves (needs --curves)")
    a = ap.parse_args()
    if bool(a.curves) != bool(a.curves_out):
        ap.error("--curves and --curves-out go together")
    draw_maps(read_maps(a.advice_csv), a.out)
    if a.curves:
        draw_curves(a.curves, a.curves_out)


if __name__ == "__main__":
    main()

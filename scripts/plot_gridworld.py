#!/usr/bin/python3
"""Draws the gridworld advice maps written by ltt_gridworld_advice_map.

Usage: scripts/plot_gridworld.py ADVICE_CSV --out MAP.png [--curves CURVES_CSV --curves-out CURVES.png]

ADVICE_CSV has the columns teacher,row,col,kind,count[,visits] (kind: open, wall, start, goal,
damage). One panel per teacher, in the file's order: the count of advice given in each cell as
colour (and as a number where it is not zero), walls in grey, the start, goal and damaging
cell marked S, G and X; the panel's title is the teacher spec and its total. When the file
has visits (the student's training decisions per cell), a second row of panels shows them on
a logarithmic colour scale. With --curves, the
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
from matplotlib.colors import LogNorm  # noqa: E402
import numpy as np  # noqa: E402

MAP_COLUMNS = ["teacher", "row", "col", "kind", "count"]
MAP_COLUMNS_WITH_VISITS = MAP_COLUMNS + ["visits"]
CURVE_COLUMNS = ["teacher", "trials", "episodes", "mean_score", "sd_over_trials"]
KINDS = {"open", "wall", "start", "goal", "damage"}
MARKS = {"start": "S", "goal": "G", "damage": "X"}


def fail(message):
    print(f"plot_gridworld.py: {message}", file=sys.stderr)
    sys.exit(2)


def read_rows(path, *layouts):
    """The rows of a CSV whose header is one of `layouts`."""
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames not in layouts:
                expected = " or ".join(",".join(c) for c in layouts)
                fail(f"{path}: expected the columns {expected}, found "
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
    """{teacher: (counts, kinds, visits or None)} in the file's order."""
    rows = read_rows(path, MAP_COLUMNS, MAP_COLUMNS_WITH_VISITS)
    if not rows:
        fail(f"{path}: no cells")
    cells = {}
    for line, r in enumerate(rows, start=2):
        row, col = number(path, line, r, "row", int), number(path, line, r, "col", int)
        count = number(path, line, r, "count", int)
        visits = number(path, line, r, "visits", int) if "visits" in r else None
        if r["kind"] not in KINDS:
            fail(f"{path}, line {line}: kind = {r['kind']!r}, expected one of "
                 f"{', '.join(sorted(KINDS))}")
        if row < 0 or col < 0 or count < 0 or (visits is not None and visits < 0):
            fail(f"{path}, line {line}: row, col, count and visits must not be negative")
        cells.setdefault(r["teacher"], []).append((row, col, r["kind"], count, visits))
    maps = {}
    for teacher, entries in cells.items():
        rows_n = 1 + max(e[0] for e in entries)
        cols_n = 1 + max(e[1] for e in entries)
        if len(entries) != rows_n * cols_n:
            fail(f"{path}: teacher {teacher!r} has {len(entries)} cells, expected "
                 f"{rows_n} x {cols_n}")
        if len({(e[0], e[1]) for e in entries}) != len(entries):
            fail(f"{path}: teacher {teacher!r} lists a cell twice")
        counts = np.zeros((rows_n, cols_n))
        visits = np.zeros((rows_n, cols_n)) if entries[0][4] is not None else None
        kinds = np.full((rows_n, cols_n), "open", dtype=object)
        for row, col, kind, count, seen in entries:
            counts[row, col] = count
            kinds[row, col] = kind
            if visits is not None:
                visits[row, col] = seen
        maps[teacher] = (counts, kinds, visits)
    return maps


def mark_cells(ax, kinds, counts, numbers):
    """S, G and X on the special cells; the counts as numbers when `numbers`."""
    top = max(1.0, counts.max())
    for (row, col), kind in np.ndenumerate(kinds):
        if kind == "wall":
            continue
        label = MARKS.get(kind, "")
        if numbers and counts[row, col] > 0:
            label = f"{label}{int(counts[row, col])}"
        if label:
            colour = "white" if counts[row, col] > 0.6 * top else "black"
            ax.text(col, row, label, ha="center", va="center", fontsize=7, color=colour,
                    fontweight="bold" if kind in MARKS else "normal")
    ax.set_xticks(range(counts.shape[1]))
    ax.set_yticks(range(counts.shape[0]))
    ax.tick_params(labelsize=7)


def draw_maps(maps, out):
    n = len(maps)
    with_visits = all(v is not None for _, _, v in maps.values())
    nrows = 2 if with_visits else 1
    fig, axes = plt.subplots(nrows, n, figsize=(4.2 * n, 4.2 * nrows), squeeze=False)
    for i, (teacher, (counts, kinds, visits)) in enumerate(maps.items()):
        ax = axes[0][i]
        cmap = plt.get_cmap("YlOrRd").copy()
        cmap.set_bad("0.45")  # walls
        image = ax.imshow(np.ma.masked_where(kinds == "wall", counts), cmap=cmap, vmin=0,
                          vmax=max(1.0, counts.max()))
        fig.colorbar(image, ax=ax, fraction=0.046, pad=0.04)
        mark_cells(ax, kinds, counts, numbers=True)
        ax.set_title(f"{teacher}\n{int(counts.sum())} pieces of advice", fontsize=9)
        if with_visits:
            ax = axes[1][i]
            cmap = plt.get_cmap("Blues").copy()
            cmap.set_bad("0.45")
            hidden = (kinds == "wall") | (visits <= 0)
            low = visits[~hidden].min() if (~hidden).any() else 1.0
            image = ax.imshow(np.ma.masked_where(hidden, visits), cmap=cmap,
                              norm=LogNorm(vmin=low, vmax=max(2.0 * low, visits.max())))
            fig.colorbar(image, ax=ax, fraction=0.046, pad=0.04)
            mark_cells(ax, kinds, visits, numbers=False)
            ax.set_title(f"{teacher}\nstudent's training decisions (log scale)", fontsize=9)
    fig.suptitle("Where the advice was given, summed over the trials (S start, G goal, "
                 "X damage, grey walls" + ("; below: where the student went" if with_visits
                                           else "") + ")", fontsize=10)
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
    ap.add_argument("advice_csv", help="teacher,row,col,kind,count[,visits]")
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

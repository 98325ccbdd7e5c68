"""Draws the figures of `ltt report` and `ltt plot` from the CSV files they write into
REPORT_DIR/data: the paper's figures (curves.csv, advice_quality.csv, correlation.csv,
budget_use.csv) and the figures any experiment gets (plot_*.csv: learning curves, budget use,
score intervals, IQM, probability of improvement, performance profiles). Every number drawn
was computed by ltt (its stats library); this script only draws. One script serves both
commands; ltt has it compiled in and writes it beside the data. Run with Debian's python3
and matplotlib:
    python3 plot_report.py [--format png,pdf,svg] [--figures DIR] [--keep FILE]... [--] REPORT_DIR
Prints one line per figure file written; exits 1 if matplotlib is missing. Every figure is
written as ltt writes its files: into a new temporary beside it, renamed over it, replacing only
a regular file or a new name (never through a symbolic link, into a FIFO or a device), and never
one of the --keep files (the command's inputs); a refused output exits 2 with one line
"plot_report.py: error: PATH: ..."."""
import argparse
import csv
import os
import stat
import sys
import tempfile

COLOURS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
           "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"]
LINESTYLES = ["-", "--", ":", "-."]
MARKERS = ["o", "s", "^", "D", "v", "x", "*"]
HATCHES = ["", "//", "..", "xx", "\\\\", "oo", "++"]

# Readable names of the advice-quality teachers (the [[acting]] names of the experiments).
TEACHER_NAMES = {
    "q-gamma-0.05": "Q-learning, γ 0.05",
    "q-gamma-0.2": "Q-learning, γ 0.2",
    "q-gamma-0.6": "Q-learning, γ 0.6",
    "q-gamma-0.9": "Q-learning, γ 0.9",
    "q-gamma-0.999": "Q-learning, γ 0.999",
    "r-learning": "R-learning, β 0.0001",
}

# Rows and columns of the correlation figure.
CORRELATION_NAMES = {
    "mean": "teacher mean score",
    "variance": "teacher score variance",
    "cv": "teacher score CV",
    "td": "teacher TD-error %",
    "student": "student average score",
}


def styles(n):
    """n line styles, each a (colour, linestyle, marker) triple, no two alike: the colour
    cycles every 10 lines, the line style every 4 and the marker every 7, so the first 10
    lines differ in colour, and colour and line style together repeat only after 20 lines."""
    return [(COLOURS[i % len(COLOURS)], LINESTYLES[i % len(LINESTYLES)],
             MARKERS[i % len(MARKERS)]) for i in range(n)]


FORMATS = ("png", "pdf", "svg")


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    """A CSV number; ltt leaves a cell empty where a value could not be computed."""
    return float(text) if text not in ("", None) else float("nan")


class Refused(Exception):
    """An output the script must not write; the message names it."""


KINDS = {stat.S_IFDIR: "a directory", stat.S_IFLNK: "a symbolic link", stat.S_IFIFO: "a FIFO",
         stat.S_IFCHR: "a character device", stat.S_IFBLK: "a block device",
         stat.S_IFSOCK: "a socket"}


def check_replaceable(path, keep):
    """Refuses a path that exists and is not a regular file (looked at itself, with os.lstat:
    a symbolic link is refused wherever it points), or that is one of the `keep` files."""
    try:
        st = os.lstat(path)
    except FileNotFoundError:
        return
    if not stat.S_ISREG(st.st_mode):
        kind = KINDS.get(stat.S_IFMT(st.st_mode), "not a regular file")
        raise Refused("%s: cannot write figure: it is %s (only a regular file or a new name is "
                      "written)" % (path, kind))
    for k in keep:
        try:
            if os.path.samestat(st, os.stat(k)):
                raise Refused("%s: cannot write figure: it is the same file as the input %s"
                              % (path, k))
        except OSError:
            pass


def write_atomically(path, write, keep=()):
    """Calls write(f) on a new temporary file beside `path`, then renames it over `path`, so a
    reader sees the old file or the whole new one; checked before the write and again right
    before the rename."""
    check_replaceable(path, keep)
    fd, tmp = tempfile.mkstemp(prefix=os.path.basename(path) + ".tmp-",
                               dir=os.path.dirname(path) or ".")
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
        check_replaceable(path, keep)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def main(out, formats=("png",), figures=None, keep=()):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import matplotlib.ticker
    except ImportError:
        print("matplotlib is not available", file=sys.stderr)
        return 1
    data = os.path.join(out, "data")
    figures = figures or os.path.join(out, "figures")
    os.makedirs(figures, exist_ok=True)

    def save(fig, name, note=None):
        """Writes the figure in every format asked for; `note` (what a band or bar is) goes
        under the axes, so the figure says it even without the report's caption."""
        if note:
            fig.text(0.01, 0.01, note, fontsize=7, ha="left", va="bottom", wrap=True,
                     color="#333333")
            fig.tight_layout(rect=(0, 0.06, 1, 1))
        else:
            fig.tight_layout()
        for fmt in formats:
            path = os.path.join(figures, os.path.splitext(name)[0] + "." + fmt)
            write_atomically(path, lambda f: fig.savefig(f, format=fmt, dpi=110), keep)
            print(path)
        plt.close(fig)

    # learning curves with 95% CI bands, one figure per panel and intention
    curves = os.path.join(data, "curves.csv")
    meta_path = os.path.join(data, "figures.csv")
    meta = {r["figure"]: r for r in read(meta_path)} if os.path.exists(meta_path) else {}
    if os.path.exists(curves):
        rows = read(curves)
        for panel in dict.fromkeys(r["figure"] for r in rows):
            fig, ax = plt.subplots(figsize=(7, 4.5))
            draw_line_panel(ax, [r for r in rows if r["figure"] == panel], "episodes",
                            "ci_low", "ci_high")
            info = meta.get(panel, {})
            ax.set_xlabel(info.get("xlabel", "training episodes"))
            ax.set_ylabel(info.get("ylabel", "average score (points)"))
            ax.set_title(info.get("title", panel))
            ax.legend(fontsize=8)
            save(fig, "curves_" + panel + ".png")

    quality = os.path.join(data, "advice_quality.csv")
    if os.path.exists(quality):
        rows = read(quality)
        students = list(dict.fromkeys(r["student"] for r in rows))
        teachers = list(dict.fromkeys(r["teacher"] for r in rows))
        fig, ax = plt.subplots(figsize=(9, 4.5))
        width = 0.8 / max(1, len(teachers))
        for j, t in enumerate(teachers):
            xs, ys, lo, hi = [], [], [], []
            for i, s in enumerate(students):
                for r in rows:
                    if r["student"] == s and r["teacher"] == t:
                        xs.append(i + j * width)
                        ys.append(float(r["improvement"]))
                        lo.append(float(r["improvement"]) - float(r["ci_low"]))
                        hi.append(float(r["ci_high"]) - float(r["improvement"]))
            ax.bar(xs, ys, width, yerr=[lo, hi], capsize=2, color=COLOURS[j % len(COLOURS)],
                   hatch=HATCHES[j % len(HATCHES)], edgecolor="black", linewidth=0.4,
                   label=TEACHER_NAMES.get(t, t))
        ax.axhline(0, color="black", linewidth=0.8)
        ax.set_xticks([i + 0.4 - width / 2 for i in range(len(students))])
        ax.set_xticklabels(["student γ " + s for s in students])
        ax.set_xlabel("student's discount γ")
        ax.set_ylabel("improvement over no advice (score points)")
        ax.set_title("Advice quality of each teacher (Every-4-Steps)")
        ax.legend(fontsize=8, ncol=3, title="teacher")
        save(fig, "advice_quality.png")

    corr = os.path.join(data, "correlation.csv")
    if os.path.exists(corr):
        rows = read(corr)
        names = [r["name"] for r in rows]
        values = [[float(r[n]) for n in names] for r in rows]
        fig, ax = plt.subplots(figsize=(6.5, 5.5))
        im = ax.imshow(values, vmin=-1, vmax=1, cmap="coolwarm")
        labels = [CORRELATION_NAMES.get(n, n) for n in names]
        ax.set_xticks(range(len(names)))
        ax.set_xticklabels(labels, rotation=45, ha="right")
        ax.set_yticks(range(len(names)))
        ax.set_yticklabels(labels)
        for i in range(len(names)):
            for j in range(len(names)):
                ax.text(j, i, "%.2f" % values[i][j], ha="center", va="center", fontsize=8)
        fig.colorbar(im, label="Spearman r")
        ax.set_title("What predicts a good teacher:\nSpearman correlations")
        save(fig, "correlation.png")

    budget = os.path.join(data, "budget_use.csv")
    if os.path.exists(budget):
        rows = read(budget)
        # the paper's panels (labels "low: ..." and "high: ...") in one figure, any other
        # panels in a second, so that neither has more lines than can be told apart
        paper = [r for r in rows if r["label"].split(":")[0] in ("low", "high")]
        other = [r for r in rows if r["label"].split(":")[0] not in ("low", "high")]
        for part, name, title in ((paper, "budget_use.png", "Budget use"),
                                  (other, "budget_use_other.png", "Budget use, other panels")):
            if not part:
                continue
            fig, ax = plt.subplots(figsize=(8, 7.5))
            labels = list(dict.fromkeys(r["label"] for r in part))
            for label, (colour, linestyle, marker) in zip(labels, styles(len(labels))):
                pts = [r for r in part if r["label"] == label]
                x = [float(p["episode"]) for p in pts]
                ax.plot(x, [float(p["advice_used"]) for p in pts], color=colour,
                        linestyle=linestyle, marker=marker, markevery=0.1, markersize=4,
                        label=label)
            ax.set_xscale("log")
            ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
            ax.set_xlabel("student's training episode (log scale)")
            ax.set_ylabel("advice used so far (pieces of advice, mean over trials)")
            ax.set_title(title)
            # below the axes: with 14 lines a legend inside would hide some of them
            ax.legend(fontsize=7, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.14))
            save(fig, name)

    draw_any_experiment(data, plt, save)
    return 0


def draw_line_panel(ax, rows, xkey, low="low", high="high"):
    """Lines with their bands, one per label in the order ltt wrote them: the paper's
    learning curves and those of any experiment."""
    labels = list(dict.fromkeys(r["label"] for r in rows))
    for i, (label, (colour, linestyle, marker)) in enumerate(
            zip(labels, styles(len(labels)))):
        pts = [r for r in rows if r["label"] == label]
        x = [number(p[xkey]) for p in pts]
        m = [number(p["mean"]) for p in pts]
        # lines that coincide (arms that spend the same budget) must not hide each other:
        # each line is drawn thinner, with smaller markers, than the ones before it, so
        # the earlier ones show around it; markers are spaced along the drawn line (also on
        # a log axis), about ten per line
        width = max(0.8, 2.6 - 1.8 * i / max(1, len(labels) - 1))
        ax.plot(x, m, color=colour, linestyle=linestyle, marker=marker, markevery=0.1,
                markersize=max(3.0, 7.0 - 4.0 * i / max(1, len(labels) - 1)),
                linewidth=width, label=label)
        lo = [number(p[low]) for p in pts]
        hi = [number(p[high]) for p in pts]
        ax.fill_between(x, lo, hi, color=colour, alpha=0.15, linewidth=0)
    return labels


def line_figure_size(rows):
    """Taller when the legend goes below the axes (more than 6 lines), so the axes keep
    their height."""
    n = len(set(r["label"] for r in rows))
    return (7, 4.8 + (0.2 * ((n + 1) // 2) + 0.3 if n > 6 else 0))


def legend(ax, n):
    # with many lines a legend inside the axes hides some of them: put it below
    if n > 6:
        ax.legend(fontsize=7, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.16))
    else:
        ax.legend(fontsize=8)


def draw_intervals(ax, items, xlabel):
    """One horizontal interval per item (label, estimate, low, high), top to bottom, each in
    its own colour and marker."""
    for i, ((label, est, lo, hi), (colour, _, marker)) in enumerate(
            zip(items, styles(len(items)))):
        y = len(items) - 1 - i
        lo = est if lo != lo else lo  # NaN: no interval, just the estimate
        hi = est if hi != hi else hi
        ax.errorbar([est], [y], xerr=[[est - lo], [hi - est]], fmt=marker, color=colour,
                    capsize=3, markersize=6)
    ax.set_yticks(range(len(items)))
    ax.set_yticklabels([it[0] for it in reversed(items)])
    ax.set_ylim(-0.6, len(items) - 0.4)
    ax.set_xlabel(xlabel)
    ax.grid(axis="x", alpha=0.3)


def measures(unit):
    """The per-trial measures and their axis labels, in the panel's score unit."""
    return [("final", "final evaluation score\n(" + unit + ")"),
            ("average", "average score\n(" + unit + ")"),
            ("auc", "AUC: sum of the curve's points\n(" + unit + " x evaluations)")]


def draw_any_experiment(data, plt, save):
    import matplotlib.ticker
    """The figures of data/plot_*.csv, which ltt writes for any experiment's panels (and for
    curve files): figures/KIND_STEM.EXT for each KIND the panel lists."""
    path = os.path.join(data, "plot_panels.csv")
    if not os.path.exists(path):
        return
    panels = read(path)

    def rows_of(name):
        p = os.path.join(data, name)
        return read(p) if os.path.exists(p) else []

    curves, budget = rows_of("plot_curves.csv"), rows_of("plot_budget.csv")
    scores, aggregate = rows_of("plot_scores.csv"), rows_of("plot_aggregate.csv")
    poi, profiles = rows_of("plot_poi.csv"), rows_of("plot_profiles.csv")
    for panel in panels:
        stem, title, band = panel["stem"], panel["title"], panel["band"]
        unit = panel.get("unit") or "score"
        kinds = [k for k in panel["figures"].split(";") if k]
        if "curves" in kinds:
            rows = [r for r in curves if r["stem"] == stem]
            fig, ax = plt.subplots(figsize=line_figure_size(rows))
            n = len(draw_line_panel(ax, rows, "episodes"))
            ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
            ax.set_xlabel("training episodes")
            ax.set_ylabel("score (" + unit + ")")
            ax.set_title("Learning curves: " + title)
            legend(ax, n)
            save(fig, "curves_" + stem,
                 "Score: mean of the greedy evaluation games at each point. Band: " + band + ".")
        if "budget" in kinds:
            rows = [r for r in budget if r["stem"] == stem]
            fig, ax = plt.subplots(figsize=line_figure_size(rows))
            n = len(draw_line_panel(ax, rows, "episode"))
            # advice is mostly spent in the first episodes: a log axis shows them, as in the
            # paper's budget figure, once the run spans more than a decade of episodes
            if max((number(r["episode"]) for r in rows), default=1) >= 20:
                ax.set_xscale("log")
                ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
                ax.set_xlabel("training episode (log scale)")
            else:
                ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
                ax.set_xlabel("training episode")
            ax.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
            ax.set_ylabel("advice used so far (pieces of advice)")
            ax.set_title("Budget use: " + title)
            legend(ax, n)
            save(fig, "budget_" + stem, "Band: " + band + ".")
        if "scores" in kinds:
            rows = [r for r in scores if r["stem"] == stem]
            present = [(m, x) for m, x in measures(unit) if any(r["measure"] == m for r in rows)]
            labels = list(dict.fromkeys(r["label"] for r in rows))
            fig, axes = plt.subplots(1, len(present), sharey=True,
                                     figsize=(3.2 * len(present) + 1.5, 0.45 * len(labels) + 2))
            axes = axes if len(present) > 1 else [axes]
            for ax, (measure, xlabel) in zip(axes, present):
                items = []
                for label in labels:
                    for r in rows:
                        if r["label"] == label and r["measure"] == measure:
                            items.append((label, number(r["mean"]), number(r["low"]),
                                          number(r["high"])))
                draw_intervals(ax, items, xlabel)
            fig.suptitle("Scores per arm: " + title, fontsize=11)
            save(fig, "scores_" + stem,
                 "Marker: mean over the trials; bar: 95% t interval (" + panel["trials"]
                 + " trials).")
        if "aggregate" in kinds:
            rows = [r for r in aggregate if r["stem"] == stem]
            labels = list(dict.fromkeys(r["label"] for r in rows))
            stats = [s for s in ("IQM", "mean") if any(r["statistic"] == s for r in rows)]
            fig, axes = plt.subplots(1, len(stats), sharey=True,
                                     figsize=(3.4 * len(stats) + 1.5, 0.45 * len(labels) + 2))
            axes = axes if len(stats) > 1 else [axes]
            for ax, stat in zip(axes, stats):
                items = [(r["label"], number(r["estimate"]), number(r["low"]), number(r["high"]))
                         for r in rows if r["statistic"] == stat]
                draw_intervals(ax, items, stat + " of the average score\n(" + unit + ")")
            fig.suptitle("Aggregate scores: " + title, fontsize=11)
            save(fig, "aggregate_" + stem,
                 "Bars: 95% stratified-bootstrap intervals over the trials (rliable's method).")
        if "poi" in kinds:
            rows = [r for r in poi if r["stem"] == stem]
            if len(rows) <= 10:
                draw_poi_intervals(plt, rows, title, stem, save)
            else:
                draw_poi_matrix(plt, rows, title, stem, save)
        if "profile" in kinds:
            rows = [r for r in profiles if r["stem"] == stem]
            labels = list(dict.fromkeys(r["label"] for r in rows))
            fig, ax = plt.subplots(figsize=(7, 4.8))
            for label, (colour, linestyle, marker) in zip(labels, styles(len(labels))):
                pts = [r for r in rows if r["label"] == label]
                x = [number(p["threshold"]) for p in pts]
                ax.plot(x, [number(p["fraction"]) for p in pts], color=colour,
                        linestyle=linestyle, marker=marker, markevery=10, markersize=4,
                        label=label, drawstyle="steps-post", zorder=3)
                # faint: the bands of several arms overlap over most of the range
                ax.fill_between(x, [number(p["low"]) for p in pts],
                                [number(p["high"]) for p in pts], color=colour, alpha=0.07,
                                linewidth=0, step="post")
            ax.set_xlabel("score threshold τ (" + unit + ")")
            ax.set_ylabel("fraction of trials with average score > τ")
            ax.set_ylim(-0.02, 1.02)
            ax.set_title("Performance profiles: " + title)
            legend(ax, len(labels))
            save(fig, "profile_" + stem, "Band: 95% stratified-bootstrap interval.")


def draw_poi_intervals(plt, rows, title, stem, save):
    """Each pair's P(X > Y) with its interval, one row per pair (for a few pairs)."""
    items = [("P(%s > %s)" % (r["first"], r["second"]), number(r["poi"]), number(r["low"]),
              number(r["high"])) for r in rows]
    fig, ax = plt.subplots(figsize=(8, 0.45 * len(items) + 2))
    draw_intervals(ax, items, "probability of improvement of the average score")
    ax.axvline(0.5, color="black", linewidth=0.8, linestyle=":")
    ax.set_xlim(0, 1)
    ax.set_title("Probability of improvement: " + title)
    save(fig, "poi_" + stem,
         "P(X > Y): the chance a trial of X scores above a trial of Y; 0.5: no difference; "
         "bars: 95% stratified-bootstrap intervals.")


def draw_poi_matrix(plt, rows, title, stem, save):
    """P(row > column) for every pair as a matrix (for many pairs, where one row per pair
    would make a figure too long to read); the intervals are in the report's table."""
    arms = list(dict.fromkeys([r["first"] for r in rows] + [r["second"] for r in rows]))
    index = {a: i for i, a in enumerate(arms)}
    nan = float("nan")
    values = [[nan] * len(arms) for _ in arms]
    for r in rows:
        p = number(r["poi"])
        values[index[r["first"]]][index[r["second"]]] = p
        values[index[r["second"]]][index[r["first"]]] = 1 - p  # P(Y > X) = 1 - P(X > Y)
    size = 0.55 * len(arms) + 3
    fig, ax = plt.subplots(figsize=(size + 1.5, size))
    im = ax.imshow(values, vmin=0, vmax=1, cmap="coolwarm")
    ax.set_xticks(range(len(arms)))
    ax.set_xticklabels(arms, rotation=45, ha="right")
    ax.set_yticks(range(len(arms)))
    ax.set_yticklabels(arms)
    for i in range(len(arms)):
        for j in range(len(arms)):
            if values[i][j] == values[i][j]:
                ax.text(j, i, "%.2f" % values[i][j], ha="center", va="center", fontsize=7)
    ax.set_xlabel("Y (column)")
    ax.set_ylabel("X (row)")
    fig.colorbar(im, label="P(X > Y) of the average score")
    ax.set_title("Probability of improvement: " + title)
    save(fig, "poi_" + stem,
         "P(X > Y): the chance a trial of the row's arm scores above one of the column's; "
         "0.5: no difference; intervals in the report's table and data/plot_poi.csv.")


def parse_formats(values):
    formats = []
    for value in values or ["png"]:
        for f in value.split(","):
            if f not in FORMATS:
                raise SystemExit("plot_report.py: --format %r: expected png, pdf or svg" % f)
            if f not in formats:
                formats.append(f)
    return formats


if __name__ == "__main__":
    parser = argparse.ArgumentParser(
        description="Draws the figures of an ltt report from the data/*.csv files beside "
                    "its report.md, into REPORT_DIR/figures.")
    parser.add_argument("report_dir", metavar="REPORT_DIR", nargs="?", default=".",
                        help="the folder `ltt report --out` or `ltt plot --out` wrote "
                             "(default: the current one)")
    parser.add_argument("--format", action="append", metavar="png,pdf,svg",
                        help="file formats, repeatable or a comma list (default: png)")
    parser.add_argument("--figures", metavar="DIR",
                        help="where the figures go (default: REPORT_DIR/figures)")
    parser.add_argument("--keep", action="append", default=[], metavar="FILE",
                        help="a file never to write over (an input of the command); repeatable")
    args = parser.parse_args()
    try:
        code = main(args.report_dir, parse_formats(args.format), args.figures, args.keep)
    except Refused as e:
        print("plot_report.py: error: %s" % e, file=sys.stderr)
        code = 2
    except OSError as e:
        # a folder that cannot be made or written: named, as ltt names it
        where = e.filename if e.filename is not None else args.report_dir
        print("plot_report.py: error: %s: cannot write figures: %s" % (where, e.strerror),
              file=sys.stderr)
        code = 2
    sys.exit(code)

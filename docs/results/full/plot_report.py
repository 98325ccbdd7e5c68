"""Draws the figures of an ltt reproduction report from the CSV files that `ltt report`
writes next to report.md (data/*.csv). Run with Debian's python3 and matplotlib:
    python3 plot_report.py REPORT_DIR
Prints one line per figure written; exits 1 if matplotlib is missing."""
import csv
import os
import sys


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not available", file=sys.stderr)
        return 1
    data = os.path.join(out, "data")
    figures = os.path.join(out, "figures")
    os.makedirs(figures, exist_ok=True)

    def save(fig, name):
        path = os.path.join(figures, name)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)
        print(path)

    # learning curves with 95% CI bands, one figure per panel
    curves = os.path.join(data, "curves.csv")
    if os.path.exists(curves):
        rows = read(curves)
        for panel in sorted({r["figure"] for r in rows}):
            fig, ax = plt.subplots(figsize=(7, 4.5))
            for arm in dict.fromkeys(r["arm"] for r in rows if r["figure"] == panel):
                pts = [r for r in rows if r["figure"] == panel and r["arm"] == arm]
                x = [float(p["episodes"]) for p in pts]
                m = [float(p["mean"]) for p in pts]
                lo = [float(p["ci_low"]) for p in pts]
                hi = [float(p["ci_high"]) for p in pts]
                ax.plot(x, m, label=arm)
                ax.fill_between(x, lo, hi, alpha=0.2)
            ax.set_xlabel("training episodes")
            ax.set_ylabel("average score (30-game evaluation)")
            level, intention = panel.split("_")
            ax.set_title("%s-asymptote student, intention %s" % (level.capitalize(), "known" if intention == "known" else "not known"))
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
            xs, ys, errs = [], [], []
            for i, s in enumerate(students):
                for r in rows:
                    if r["student"] == s and r["teacher"] == t:
                        xs.append(i + j * width)
                        ys.append(float(r["improvement"]))
                        errs.append(float(r["ci_high"]) - float(r["improvement"]))
            ax.bar(xs, ys, width, yerr=errs, capsize=2, label=t)
        ax.axhline(0, color="black", linewidth=0.8)
        ax.set_xticks([i + 0.4 - width / 2 for i in range(len(students))])
        ax.set_xticklabels(["student " + s for s in students])
        ax.set_ylabel("improvement over no advice")
        ax.legend(fontsize=8, ncol=3)
        save(fig, "advice_quality.png")

    corr = os.path.join(data, "correlation.csv")
    if os.path.exists(corr):
        rows = read(corr)
        names = [r["name"] for r in rows]
        values = [[float(r[n]) for n in names] for r in rows]
        fig, ax = plt.subplots(figsize=(5.5, 5))
        im = ax.imshow(values, vmin=-1, vmax=1, cmap="coolwarm")
        ax.set_xticks(range(len(names)))
        ax.set_xticklabels(names, rotation=45, ha="right")
        ax.set_yticks(range(len(names)))
        ax.set_yticklabels(names)
        for i in range(len(names)):
            for j in range(len(names)):
                ax.text(j, i, "%.2f" % values[i][j], ha="center", va="center", fontsize=8)
        fig.colorbar(im)
        ax.set_title("Spearman correlations")
        save(fig, "correlation.png")

    budget = os.path.join(data, "budget_use.csv")
    if os.path.exists(budget):
        rows = read(budget)
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for arm in dict.fromkeys(r["arm"] for r in rows):
            pts = [r for r in rows if r["arm"] == arm]
            ax.plot([float(p["episode"]) for p in pts], [float(p["advice_used"]) for p in pts], label=arm)
        ax.set_xscale("log")
        ax.set_xlabel("training episode")
        ax.set_ylabel("advice used so far (mean over trials)")
        ax.legend(fontsize=7, ncol=2)
        save(fig, "budget_use.png")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))

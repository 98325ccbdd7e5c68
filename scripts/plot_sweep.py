#!/usr/bin/env python3
"""Score and budget finish against the advice budget, for a store of a budget sweep.

    plot_sweep.py STORE --out DIR

Reads the resolved experiment of STORE (its manifest) and its trial records, read-only. An
arm's method is its teacher spec (a learned teacher's is its kind, whichever budget it was
trained for), its x value its budget. For every panel it writes, into DIR:

- sweep.md: per method and budget, the mean score with its 95% t interval over trials, the
  paired difference from the panel's no-advice arm (trials paired by index) with its
  interval and p, the mean budget-finish episode; then, per budget, each learned method
  against the best heuristic of that budget (paired, Bonferroni over the panel's learned
  comparisons);
- score_PANEL.png and finish_PANEL.png: the same as curves over a logarithmic budget axis.

Needs Debian's python3 with numpy, scipy and matplotlib. Exits 2 with one line on bad input.
"""

import argparse
import json
import math
import pathlib
import sqlite3
import sys
import tomllib

LEARNED = {"qteach-off", "qteach-on", "zimmer"}


def fail(message):
    print(f"plot_sweep.py: {message}", file=sys.stderr)
    sys.exit(2)


def load(store):
    if not pathlib.Path(store).is_file():
        fail(f"{store}: no such store")
    try:
        db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
        (config_text,) = db.execute("select config_text from manifest order by id limit 1").fetchone()
        rows = db.execute("select arm, trial, failed, summary from trials").fetchall()
    except (sqlite3.Error, TypeError) as e:
        fail(f"{store}: not a results store ({e})")
    config = tomllib.loads(config_text)
    arms = {}
    for a in config.get("arm", []):
        teacher = a.get("teacher", "none")
        arms[a["name"]] = {
            "panel": a.get("panel", "default"),
            "method": teacher,
            "learned": teacher.split(":")[0] in LEARNED,
            "budget": a.get("budget", 1000),
            "acting": a.get("acting", ""),
            "trials": {},
        }
    # arms that differ by their acting policy are different methods
    if len({a["acting"] for a in arms.values() if a["method"] != "none"}) > 1:
        for a in arms.values():
            if a["method"] != "none":
                a["method"] += f" ({a['acting']})"
    for arm, trial, failed, summary in rows:
        if arm not in arms or failed:
            continue
        s = json.loads(summary)
        arms[arm]["trials"][trial] = (s["average_score"], s.get("budget_finish_episode"))
    return config, arms


def mean_ci(values, stats):
    n = len(values)
    m = sum(values) / n
    if n < 2:
        return m, m, m
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    h = stats.t.ppf(0.975, n - 1) * sd / math.sqrt(n)
    return m, m - h, m + h


def paired(a, b, stats):
    """Mean of a - b over the trials both have, its 95% interval and two-sided p."""
    common = sorted(set(a) & set(b))
    d = [a[t][0] - b[t][0] for t in common]
    if len(d) < 2:
        return None
    m, lo, hi = mean_ci(d, stats)
    sd = math.sqrt(sum((x - m) ** 2 for x in d) / (len(d) - 1))
    p = 1.0 if sd == 0 else float(2 * stats.t.sf(abs(m / (sd / math.sqrt(len(d)))), len(d) - 1))
    return m, lo, hi, p, len(d)


def panel_tables(panel, arms, stats):
    none = [a for a in arms.values() if a["method"] == "none"]
    base = none[0]["trials"] if none else None
    methods = sorted({a["method"] for a in arms.values() if a["method"] != "none"})
    budgets = sorted({a["budget"] for a in arms.values() if a["method"] != "none"})
    by = {(a["method"], a["budget"]): a for a in arms.values() if a["method"] != "none"}
    lines = [f"### Panel \"{panel}\"", ""]
    baseline = None
    if base:
        m, lo, hi = mean_ci([v[0] for v in base.values()], stats)
        baseline = m
        lines += [f"No advice: {m:.1f} [{lo:.1f}, {hi:.1f}] over {len(base)} trials.", ""]
    lines += ["| method | budget | n | score | 95% CI | vs no advice | p | budget finish |",
              "|---|---|---|---|---|---|---|---|"]
    curves = {}
    for method in methods:
        for b in budgets:
            a = by.get((method, b))
            if not a or not a["trials"]:
                continue
            scores = [v[0] for v in a["trials"].values()]
            m, lo, hi = mean_ci(scores, stats)
            finishes = [v[1] for v in a["trials"].values() if v[1] is not None]
            finish = sum(finishes) / len(finishes) if finishes else None
            d = paired(a["trials"], base, stats) if base else None
            curves.setdefault(method, []).append((b, m, lo, hi, finish))
            vs = f"{d[0]:+.1f} [{d[1]:+.1f}, {d[2]:+.1f}] | {d[3]:.3g}" if d else "– | –"
            shown = f"{finish:.1f}" if finish is not None else "–"
            lines.append(f"| {method} | {b} | {len(scores)} | {m:.1f} | [{lo:.1f}, {hi:.1f}] | "
                         f"{vs} | {shown} |")
    # each learned method against the best heuristic of its budget
    learned = [m for m in methods if m.split(":")[0] in LEARNED]
    heuristics = [m for m in methods if m.split(":")[0] not in LEARNED]
    comparisons = []
    for b in budgets:
        present = [by[(h, b)] for h in heuristics if (h, b) in by and by[(h, b)]["trials"]]
        if not present:
            continue
        best = max(present, key=lambda a: sum(v[0] for v in a["trials"].values()) / len(a["trials"]))
        for method in learned:
            a = by.get((method, b))
            if a and a["trials"]:
                comparisons.append((b, method, best["method"], paired(a["trials"], best["trials"], stats)))
    if comparisons:
        k = len(comparisons)
        lines += ["", f"Learned methods against the best heuristic of the same budget (paired; "
                      f"Bonferroni over the panel's {k} comparisons):", "",
                  "| budget | learned | best heuristic | difference | 95% CI | p | p (Bonferroni) |",
                  "|---|---|---|---|---|---|---|"]
        for b, method, best, d in comparisons:
            if d is None:
                continue
            lines.append(f"| {b} | {method} | {best} | {d[0]:+.1f} | [{d[1]:+.1f}, {d[2]:+.1f}] | "
                         f"{d[3]:.3g} | {min(1.0, d[3] * k):.3g} |")
    return lines, curves, baseline


def plot(curves, baseline, panel, out, plt):
    safe = "".join(c if c.isalnum() or c in "-_." else "_" for c in panel)
    for what, index, label, name in (("score", 1, "average score", "score"),
                                     ("finish", 4, "budget-finish episode", "finish")):
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        for method, points in curves.items():
            xs = [p[0] for p in points if p[index] is not None]
            ys = [p[index] for p in points if p[index] is not None]
            if not xs:
                continue
            if what == "score":
                lo = [p[1] - p[2] for p in points]
                hi = [p[3] - p[1] for p in points]
                ax.errorbar(xs, ys, yerr=[lo, hi], marker="o", capsize=3, label=method)
            else:
                ax.plot(xs, ys, marker="o", label=method)
        if what == "score" and baseline is not None:
            ax.axhline(baseline, color="black", linestyle=":", label="no advice")
        ax.set_xscale("log")
        ax.set_xlabel("advice budget B")
        ax.set_ylabel(label)
        ax.set_title(f"{panel}: {label} against the budget")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(out / f"{name}_{safe}.png", dpi=110)
        plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("store")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    try:
        from scipy import stats
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        fail(f"needs scipy and matplotlib (Debian: python3-scipy python3-matplotlib): {e}")
    config, arms = load(args.store)
    if not any(a["method"] != "none" for a in arms.values()):
        fail(f"{args.store}: no advised arms to plot")
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    exp = config.get("experiment", {})
    lines = [f"# Budget sweep: {exp.get('name', '?')} (scale {exp.get('scale', 'none')})", "",
             f"Store `{pathlib.Path(args.store).name}`; score = each trial's average score; "
             "intervals are 95% t intervals over trials.", ""]
    for panel in sorted({a["panel"] for a in arms.values()}):
        in_panel = {k: a for k, a in arms.items() if a["panel"] == panel}
        table, curves, baseline = panel_tables(panel, in_panel, stats)
        lines += table + [""]
        plot(curves, baseline, panel, out, plt)
    (out / "sweep.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    print(f"wrote {out / 'sweep.md'} and the figures of {len({a['panel'] for a in arms.values()})} panel(s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Summary of scripts/cohort-study.sh's runs: per cohort size, teacher and budget sharing,
the mean per-student gain over the same students without advice (paired by seed and student
index) with its 95% t interval, the advice the cohort used, and how it was spread over the
students (the mean over runs of the smallest and largest share a student got).

    cohort_summary.py RUNS_JSONL
"""
import collections
import json
import math
import sys

from scipy import stats


def ci(values):
    n = len(values)
    m = sum(values) / n
    sd = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    h = stats.t.ppf(0.975, n - 1) * sd / math.sqrt(n) if n > 1 else 0.0
    return m, m - h, m + h


def main():
    runs = [json.loads(line) for line in open(sys.argv[1], encoding="utf-8") if line.strip()]
    scores = lambda r: [s["average_score"] for s in r.get("per_student", [])] or [r["average_score"]]
    none = {(r.get("students", 1), r["seed"]): scores(r) for r in runs if r["teacher"] == "none"}
    groups = collections.defaultdict(list)
    for r in runs:
        if r["teacher"] != "none":
            groups[(r.get("students", 1), r["teacher"], r.get("budget_sharing", "each"))].append(r)
    print("| students | teacher | budget | gain per student | 95% CI | advice used by the cohort | "
          "smallest / largest student share |")
    print("|---|---|---|---|---|---|---|")
    for (n, teacher, sharing), rs in sorted(groups.items()):
        gains = []
        for r in rs:
            base = none[(n, r["seed"])]
            gains += [a - b for a, b in zip(scores(r), base)]
        m, lo, hi = ci(gains)
        used = sum(r["advice_used"] for r in rs) / len(rs)
        shares = [[s["advice_used"] for s in r.get("per_student", [])] or [r["advice_used"]] for r in rs]
        small = sum(min(s) for s in shares) / len(shares)
        large = sum(max(s) for s in shares) / len(shares)
        budget = f"{rs[0]['budget']} {'shared' if sharing == 'shared' else 'each'}"
        print(f"| {n} | {teacher} | {budget} | {m:+.1f} | [{lo:+.1f}, {hi:+.1f}] | {used:.0f} | "
              f"{small:.1f} / {large:.1f} |")
    for n in sorted({k[0] for k in none}):
        m, lo, hi = ci([s for (k, seed), v in none.items() if k == n for s in v])
        print(f"\nNo advice, cohorts of {n}: {m:.1f} [{lo:.1f}, {hi:.1f}] per student.", end="")
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The table of experiments/one-teacher-many-students.toml: for each student, no advice, the
one learned teacher trained once (qteach-off), each heuristic at its default threshold
(Importance t 200, Mistake t 100) and at the threshold that did best for that student (chosen
after the fact from the sweep), with 95% CIs from `ltt stats`; and whether the claim holds
for the student: the untuned learned teacher's mean is within the best tuned heuristic's CI
or above it.

    ltt stats STORE --json > stats.json
    otms_summary.py stats.json > summary.md

Exits 2 with one line on bad input (a missing file, a store of another experiment).
"""
import json
import sys

DEFAULTS = {"importance": "importance-t200", "mistake": "mistake-t100"}


def fail(message):
    print(f"otms_summary.py: {message}", file=sys.stderr)
    sys.exit(2)


def cell(arm):
    return f"{arm['mean']:.0f} [{arm['ci_low']:.0f}, {arm['ci_high']:.0f}]"


def method_of(arm_name):
    return arm_name.split("/", 1)[1]


def best_tuned(arms, family):
    swept = [a for name, a in arms.items() if name.startswith(family + "-t")]
    if not swept:
        fail(f"no {family} arms: not a store of one-teacher-many-students")
    return max(swept, key=lambda a: a["mean"])


def main():
    if len(sys.argv) != 2:
        fail("usage: otms_summary.py STATS_JSON")
    try:
        with open(sys.argv[1], encoding="utf-8") as f:
            stats = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{sys.argv[1]}: {e}")
    print("| student | no advice | qteach-off (one teacher) | Importance t 200 | best Importance "
          "| Mistake t 100 | best Mistake | claim |")
    print("|---|---|---|---|---|---|---|---|")
    held = 0
    by_name = {a["arm"]: a for a in stats.get("arms", [])}
    panels = stats.get("panels", [])
    for panel in panels:
        arms = {method_of(name): by_name[name] for name in panel["arms"] if name in by_name}
        if "qteach-off" not in arms or "none" not in arms:
            fail(f"panel {panel['panel']}: no qteach-off or none arm")
        learned = arms["qteach-off"]
        tuned = {family: best_tuned(arms, family) for family in DEFAULTS}
        best = max(tuned.values(), key=lambda a: a["mean"])
        holds = learned["mean"] >= best["ci_low"]
        held += holds
        row = [panel["panel"], cell(arms["none"]), cell(learned)]
        for family, default in DEFAULTS.items():
            row.append(cell(arms[default]) if default in arms else "-")
            row.append(f"{method_of(tuned[family]['arm'])}: {cell(tuned[family])}")
        row.append("holds" if holds else f"fails (best {method_of(best['arm'])})")
        print("| " + " | ".join(row) + " |")
    print()
    print(f"The claim holds for {held} of {len(panels)} students.")


if __name__ == "__main__":
    main()

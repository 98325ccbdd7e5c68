#!/usr/bin/env python3
"""For each arm of a Mountain Car store: in how many trials the first training episode
reached the goal (ended before the time-out), and the mean first episode that did.

    first-goal-episode.py EPISODES_CSV [--timeout 500]

EPISODES_CSV is the episodes.csv of `ltt export STORE --csv DIR`. A trial whose student
never reached the goal counts its episode count plus one. Used by docs/results/budget-sweep.md
to test why a budget helps only above a threshold.
"""
import argparse
import collections
import csv
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("episodes_csv")
    parser.add_argument("--timeout", type=int, default=500)
    args = parser.parse_args()
    lengths = collections.defaultdict(dict)
    try:
        with open(args.episodes_csv, newline="", encoding="utf-8") as f:
            for row in csv.DictReader(f):
                if "/" in row["arm"] and row["arm"].split("/")[0] in ("acting", "select", "teacher"):
                    continue
                lengths[(row["arm"], int(row["trial"]))][int(row["episode"])] = int(row["length"])
    except (OSError, KeyError, ValueError) as e:
        print(f"first-goal-episode.py: {args.episodes_csv}: {e}", file=sys.stderr)
        return 2
    arms = collections.defaultdict(list)
    for (arm, _), episodes in lengths.items():
        arms[arm].append(episodes)
    print("| arm | first episode reached the goal | mean first episode that reached it |")
    print("|---|---|---|")
    for arm in sorted(arms):
        trials = arms[arm]
        first_reached = sum(1 for e in trials if e[min(e)] < args.timeout)
        firsts = [next((k for k in sorted(e) if e[k] < args.timeout), len(e) + 1) for e in trials]
        print(f"| {arm} | {first_reached}/{len(trials)} | {sum(firsts) / len(firsts):.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())

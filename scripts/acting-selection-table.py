#!/usr/bin/env python3
"""The tables of docs/results/acting-selection.md from an acting-selection store.

Usage: scripts/acting-selection-table.py STORE LTT OUT_DIR [--seeds 1,2,3,4,5] [--episodes 20]
                                         [--teacher none]

For each policy (the two given files, the selected best of each gamma and the median instance
of each gamma) it prints the acting record's own-games statistics (mean, CV, gap p50 / p90,
share of states with gap > 100 / > 200) and runs `ltt gaps` for a no-advice sarsa:depth
student (advised by --teacher, default none) over its first training episodes, once per seed; the student columns are the means
over the seeds (and the range of the share > 200). The policies are written to OUT_DIR.
"""
import argparse
import json
import os
import sqlite3
import subprocess


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("store")
    ap.add_argument("ltt")
    ap.add_argument("out")
    ap.add_argument("--seeds", default="1,2,3,4,5")
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--teacher", default="none")
    a = ap.parse_args()
    seeds = [int(s) for s in a.seeds.split(",")]
    db = sqlite3.connect(a.store)
    artifacts = dict(db.execute("SELECT name, text FROM artifacts"))
    cols = [r[1] for r in db.execute("PRAGMA table_info(trials)")]
    records = {}
    for row in db.execute("SELECT * FROM trials"):
        r = dict(zip(cols, row))
        records[(r["arm"], r["trial"])] = json.loads(r["summary"])
    os.makedirs(a.out, exist_ok=True)

    rows = []  # (label, artifact name, acting record summary)
    for name in ("paper", "shipped"):
        rows.append((name, f"acting/{name}#0", records[(f"acting/{name}", 0)]))
    for group in ("q-0.9", "q-0.999"):
        sel = records[(f"select/{group}", 0)]
        instances = sorted(
            (records[(f"acting/{group}", i)] for i in range(sel["count"])), key=lambda s: s["mean"]
        )
        chosen = sel["chosen"]
        rows.append((f"best of {sel['count']}, {group} (#{chosen})", f"acting/{group}#best",
                     records[(f"acting/{group}", chosen)]))
        med = instances[(len(instances) - 1) // 2]  # the lower median
        rows.append((f"median of {sel['count']}, {group} (#{med['index']})",
                     f"acting/{group}#{med['index']}", med))
        means = [s["mean"] for s in instances]
        print(f"{group}: instance means min {means[0]:.1f} median {med['mean']:.1f} "
              f"max {means[-1]:.1f}; CV of the best {records[(f'acting/{group}', chosen)]['cv']:.3f}")

    print()
    print("| policy | mean | CV | own games: gap p50 | p90 | > 100 | > 200 "
          "| student: gap p50 | p90 | > 100 | > 200 (range) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for label, artifact, s in rows:
        path = os.path.join(a.out, artifact.replace("/", "_").replace("#", "_") + ".policy")
        with open(path, "w") as f:
            f.write(artifacts[artifact])
        stats = []
        for seed in seeds:
            out = subprocess.run(
                [a.ltt, "gaps", "--acting-policy", path, "--student", "sarsa:depth", "--episodes",
                 str(a.episodes), "--seed", str(seed), "--teacher", a.teacher, "--over", "100,200",
                 "--json"],
                check=True, capture_output=True, text=True).stdout
            stats.append(json.loads(out))
        def avg(f):
            return sum(f(j) for j in stats) / len(stats)
        s200 = [j["over"][1]["share"] for j in stats]
        print(f"| {label} | {s['mean']:.0f} | {s['cv']:.2f} | {s['gap_p50']:.1f} | "
              f"{s['gap_p90']:.1f} | {100 * s['gap_share_100']:.1f} % | "
              f"{100 * s['gap_share_200']:.1f} % | {avg(lambda j: j['p50']):.1f} | "
              f"{avg(lambda j: j['p90']):.1f} | {100 * avg(lambda j: j['over'][0]['share']):.1f} % | "
              f"{100 * avg(lambda j: j['over'][1]['share']):.1f} % "
              f"({100 * min(s200):.1f}–{100 * max(s200):.1f}) |")


if __name__ == "__main__":
    main()

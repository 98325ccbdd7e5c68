#!/usr/bin/env python3
"""The DQN student of examples/dqn_student.py taught by the one learned teacher of
experiments/one-teacher-many-students.toml, unchanged, against Importance Advising at each
threshold of that experiment's sweep. The teacher is read from the experiment's store (the
artifact its [[teacher]] job stored), so it is the very teacher the other seven students had.

    PYTHONPATH=build/python /usr/bin/python3 scripts/otms_dqn.py STORE [--episodes 100]
        [--seeds 3] [--budget 1000] [--jobs 2] [--json rows.json]

Prints one row per teacher: the mean average score with its 95% t interval over the seeds,
the gain over no advice paired by seed, and the advice used. Mistake Correcting is left out:
it needs the student's announced move, which a Python student's trial does not give.
Exits 2 with one line when the store holds no such teacher.
"""
import argparse
import json
import math
import pathlib
import sqlite3
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "examples"))

TEACHER_ARTIFACT = "teacher/shared/qteach-off"
THRESHOLDS = [25, 50, 100, 200, 400]


def fail(message):
    print(f"otms_dqn.py: {message}", file=sys.stderr)
    sys.exit(2)


def teacher_text(store):
    if not pathlib.Path(store).is_file():
        fail(f"{store}: no such store")
    try:
        with sqlite3.connect(f"file:{store}?mode=ro", uri=True) as db:
            row = db.execute("SELECT text FROM artifacts WHERE name = ?",
                             (TEACHER_ARTIFACT,)).fetchone()
    except sqlite3.Error as e:
        fail(f"{store}: {e}")
    if row is None:
        fail(f"{store}: no artifact {TEACHER_ARTIFACT} (run "
             "experiments/one-teacher-many-students.toml into it first)")
    return row[0]


def one_trial(teacher, seed, protocol, budget, options):
    """One DQN trial in a worker process (the acting policy is read there: it does not pickle)."""
    import ltt
    import dqn_student
    acting = ltt.load_policy(str(dqn_student.ACTING_POLICY))
    return dqn_student.run([teacher], [seed], protocol, budget, acting, options)


def interval(values):
    from scipy import stats
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, mean, mean
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    half = stats.t.ppf(0.975, n - 1) * sd / math.sqrt(n)
    return mean, mean - half, mean + half


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("store")
    parser.add_argument("--episodes", type=int, default=100)
    parser.add_argument("--eval-every", type=int, default=10)
    parser.add_argument("--eval-games", type=int, default=5)
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--budget", type=int, default=1000)
    parser.add_argument("--jobs", type=int, default=1,
                        help="trials run side by side in worker processes (each its own seed)")
    parser.add_argument("--json", help="also write the per-trial rows here")
    parser.add_argument("--smoke", action="store_true",
                        help="one seed, two episodes, two teachers: that the pieces fit")
    args = parser.parse_args()
    text = teacher_text(args.store)

    import torch
    import ltt
    import dqn_student

    torch.set_num_threads(1)
    with tempfile.TemporaryDirectory() as work:
        teacher_file = pathlib.Path(work) / "shared-qteach-off.teacher"
        teacher_file.write_text(text)
        learned = f"qteach-off:policy={teacher_file}"
        teachers = ["none", learned] + [f"importance:t={t}" for t in THRESHOLDS]
        protocol = dict(episodes=args.episodes, eval_every=args.eval_every,
                        eval_games=args.eval_games)
        seeds = list(range(1, args.seeds + 1))
        options = {}
        if args.smoke:
            teachers, seeds = ["none", learned], [1]
            protocol = dict(episodes=2, eval_every=1, eval_games=1)
            options = dict(warmup=32, target_every=20)
        acting = ltt.load_policy(str(dqn_student.ACTING_POLICY))
        pairs = [(t, s) for t in teachers for s in seeds]
        if args.jobs > 1:
            # each trial is a pure function of its teacher and seed, so the rows are the same
            # whatever the number of workers; they are put back in the sequential order
            import multiprocessing
            with multiprocessing.get_context("fork").Pool(args.jobs) as pool:
                parts = pool.starmap(one_trial, [(t, s, protocol, args.budget, options)
                                                 for t, s in pairs])
            rows = [row for part in parts for row in part]
        else:
            rows = dqn_student.run(teachers, seeds, protocol, args.budget, acting, options)
    for r in rows:
        if r["teacher"] == learned:
            r["teacher"] = "qteach-off (shared)"
    names = ["qteach-off (shared)" if t == learned else t for t in teachers]
    base = {r["seed"]: r["average_score"] for r in rows if r["teacher"] == "none"}
    print(f"DQN student, {protocol['episodes']} training episodes, budget {args.budget}, "
          f"{len(seeds)} seeds")
    print()
    print("| teacher | average score [95% CI] | gain over no advice [95% CI] | advice used |")
    print("|---|---|---|---|")
    for name in names:
        mine = [r for r in rows if r["teacher"] == name]
        m, lo, hi = interval([r["average_score"] for r in mine])
        gain = "-"
        if name != "none":
            g, glo, ghi = interval([r["average_score"] - base[r["seed"]] for r in mine])
            gain = f"{g:+.0f} [{glo:+.0f}, {ghi:+.0f}]"
        used = sum(r["advice_used"] for r in mine) / len(mine)
        print(f"| {name} | {m:.0f} [{lo:.0f}, {hi:.0f}] | {gain} | {used:.0f} |")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(rows, indent=1) + "\n")


if __name__ == "__main__":
    main()

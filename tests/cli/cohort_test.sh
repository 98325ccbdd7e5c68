#!/usr/bin/env bash
# ltt teach --students N: a cohort taught side by side. With a budget per student Early
# Advising spends N x B, with a shared one B in all; the JSON has one entry per student; a
# cohort of one prints what the single trial prints; --curve is refused with one line.
set -euo pipefail
ltt="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
"$ltt" train --domain gridworld --learner q --features table --episodes 30 --out acting.policy >/dev/null
run() { "$ltt" teach --domain gridworld --acting-policy acting.policy --teacher early --budget 20 \
          --episodes 4 --eval-every 2 --eval-games 2 --seed 5 "$@"; }
field() { /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)$1)"; }
[ "$(run --students 4 --json | field "['advice_used']")" = 80 ] || { echo "FAIL: each"; exit 1; }
[ "$(run --students 4 --budget-sharing shared --json | field "['advice_used']")" = 20 ] ||
  { echo "FAIL: shared"; exit 1; }
[ "$(run --students 3 --json | field "['per_student'].__len__()")" = 3 ] ||
  { echo "FAIL: per-student entries"; exit 1; }
single="$(run --json | field "['average_score']")"
one="$(run --students 1 --json | field "['average_score']")"
[ "$single" = "$one" ] || { echo "FAIL: a cohort of one differs: $single vs $one"; exit 1; }
if run --students 2 --curve c.csv 2>err.txt; then echo "FAIL: --curve accepted"; exit 1; fi
[ "$(wc -l <err.txt)" = 1 ] && grep -q -- '--curve writes one student' err.txt ||
  { echo "FAIL: expected one error line"; cat err.txt; exit 1; }
[ ! -e c.csv ] || { echo "FAIL: a curve file was written"; exit 1; }
echo "ok: cohorts of students"

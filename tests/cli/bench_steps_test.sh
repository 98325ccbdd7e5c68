#!/usr/bin/env bash
# ltt bench --steps: a fixed number of steps (whole games) instead of a time, the same games
# every run, so that instruction counts of two runs can be compared (docs/performance.md);
# the learned-teacher workloads run; a step count below 1 is refused.
set -euo pipefail
ltt="$1"
fail() { echo "FAIL: $*"; exit 1; }
steps_of() { /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["workloads"][0]["steps"])'; }

for w in engine sarsa-depth teach-qteach teach-zimmer; do
  first=$("$ltt" bench "$w" --steps 1500 --json | steps_of)
  second=$("$ltt" bench "$w" --steps 1500 --json | steps_of)
  [ "$first" -ge 1500 ] || fail "$w: $first steps, expected at least 1500"
  [ "$first" -eq "$second" ] || fail "$w: $first steps, then $second: not the same games"
done
# whole games: a longer limit plays the same games and more
more=$("$ltt" bench engine --steps 3000 --json | steps_of)
[ "$more" -ge 3000 ] || fail "engine: $more steps, expected at least 3000"
# the text output names the steps too
"$ltt" bench teach-zimmer --steps 200 | grep -q " steps   (" || fail "no step count in the text output"
if "$ltt" bench engine --steps 0 >/dev/null 2>&1; then fail "--steps 0 was accepted"; fi
echo "ok"

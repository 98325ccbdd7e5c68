#!/usr/bin/env bash
# train --curve and teach --curve write the learning curve: a header and one row per
# evaluation point (before training and every 10 episodes), and leave no probe or
# temporary file behind.
set -euo pipefail
ltt="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
"$ltt" train --episodes 20 --seed 1 --out x.policy --curve train.csv >/dev/null
"$ltt" teach --episodes 20 --seed 1 --curve teach.csv >/dev/null
for f in train.csv teach.csv; do
  [ "$(head -n 1 "$f")" = "episodes,mean_score,sd_score" ] || { echo "$f: bad header"; exit 1; }
  rows=$(($(wc -l <"$f") - 1))
  [ "$rows" -eq 3 ] || { echo "$f: $rows rows, expected 3 (episodes 0, 10, 20)"; exit 1; }
  [ "$(cut -d, -f1 "$f" | tail -n 3 | tr '\n' ' ')" = "0 10 20 " ] || { echo "$f: bad episodes"; exit 1; }
done
leftovers=$(find . -name '*.tmp' -o -name '*.probe')
[ -z "$leftovers" ] || { echo "left behind: $leftovers"; exit 1; }
echo "curve files ok"

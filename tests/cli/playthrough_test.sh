#!/usr/bin/env bash
# The golden playthroughs of tests/golden/ against the engine as built: the same command that
# wrote them (scripts/regenerate-playthroughs.sh) must write them again byte for byte. This is
# fidelity evidence that needs no reference recordings: any change to the rules, the ghosts or
# the random streams changes some state of the game.
set -uo pipefail
ltt="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
golden="$root/tests/golden/pacman-random-legal-seed-3.txt"
"$ltt" simulate --games 1 --pacman random-legal --seed 3 --dump-states "$work/now.txt" >/dev/null ||
  { echo "FAIL: simulate failed"; exit 1; }
if ! cmp -s "$golden" "$work/now.txt"; then
  echo "FAIL: the playthrough differs from $golden (first differences below); if the change"
  echo "      is meant, run scripts/regenerate-playthroughs.sh and review the diff"
  diff "$golden" "$work/now.txt" | head -n 6
  exit 1
fi
echo "ok: $(grep -vc '^#' "$golden") states as recorded"
# the other domains' playthroughs, with the arguments scripts/regenerate-playthroughs.sh uses
for case in "mountain-car 1" "gridworld 3"; do
  set -- $case
  file="$root/tests/golden/$1-random-seed-3.txt"
  "$ltt" playthrough --domain "$1" --seed 3 --episodes "$2" --out "$work/$1.txt" ||
    { echo "FAIL: playthrough --domain $1 failed"; exit 1; }
  if ! cmp -s "$file" "$work/$1.txt"; then
    echo "FAIL: the $1 playthrough differs from $file (first differences below); if the change"
    echo "      is meant, run scripts/regenerate-playthroughs.sh and review the diff"
    diff "$file" "$work/$1.txt" | head -n 6
    exit 1
  fi
  echo "ok: $1, $(grep -vc '^#' "$file") decisions as recorded"
done

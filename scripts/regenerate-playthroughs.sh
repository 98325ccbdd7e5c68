#!/usr/bin/env bash
# Rewrites the golden playthroughs in tests/golden/ with the ltt binary given (default
# build/apps/ltt/ltt). A change to the engine's rules shows up as a readable diff of these
# files in review; tests/cli/playthrough_test.sh fails until they are regenerated.
#   scripts/regenerate-playthroughs.sh [LTT]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
ltt="${1:-$root/build/apps/ltt/ltt}"
# one game of uniformly random legal moves against the standard ghosts, every decision state
"$ltt" simulate --games 1 --pacman random-legal --seed 3 \
  --dump-states "$root/tests/golden/pacman-random-legal-seed-3.txt" >/dev/null
echo "regenerated tests/golden/pacman-random-legal-seed-3.txt"
# the other registered domains: seeded random legal actions, every decision's state and reward
"$ltt" playthrough --domain mountain-car --seed 3 --episodes 1 \
  --out "$root/tests/golden/mountain-car-random-seed-3.txt"
"$ltt" playthrough --domain gridworld --seed 3 --episodes 3 \
  --out "$root/tests/golden/gridworld-random-seed-3.txt"
echo "regenerated tests/golden/mountain-car-random-seed-3.txt, gridworld-random-seed-3.txt"

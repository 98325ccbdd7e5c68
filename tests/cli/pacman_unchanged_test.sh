#!/usr/bin/env bash
# Pac-Man runs are unchanged by refactoring: a small experiment touching every kind of job
# and teacher is run and exported, and its CSVs (without the wall-clock "seconds" column)
# must equal the ones committed in tests/golden/pacman-small, which were made before the
# domain registry replaced the Pac-Man-only code paths. tests/golden/pacman-mixed is run the
# same way, against an export made before the speed work.
# Usage: pacman_unchanged_test.sh LTT GOLDEN_DIR [--regenerate]
set -euo pipefail
ltt="$1"
golden="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$ltt" run "$golden/experiment.toml" --store "$work/small.db" -j 2 >"$work/log" 2>&1 ||
  { cat "$work/log"; exit 1; }
"$ltt" export "$work/small.db" --csv "$work/csv" >/dev/null
for f in trials curves episodes; do
  /usr/bin/python3 - "$work/csv/$f.csv" "$work/$f.csv" <<'PY'
import csv, sys
with open(sys.argv[1], newline="") as src, open(sys.argv[2], "w", newline="") as dst:
    rows = csv.reader(src)
    out = csv.writer(dst, lineterminator="\n")
    header = next(rows)
    keep = [i for i, name in enumerate(header) if name != "seconds"]
    out.writerow([header[i] for i in keep])
    for row in rows:
        out.writerow([row[i] for i in keep])
PY
  if [ "${3:-}" = "--regenerate" ]; then
    cp "$work/$f.csv" "$golden/$f.csv"
  elif ! cmp -s "$work/$f.csv" "$golden/$f.csv"; then
    echo "FAIL: $f.csv differs from the committed export:"
    diff "$golden/$f.csv" "$work/$f.csv" | head -20
    exit 1
  fi
done
echo "$(basename "$golden"): trials, curves and episodes equal the committed export"

#!/usr/bin/env bash
# The shipped experiments written with [[matrix]] blocks make the stores of the hand-written
# files they replaced (tests/data/hand-written): at the tiny scale, the same dry-run plan
# (config hash included), the same exported CSVs (but for the wall-clock seconds), and a
# hand-written file's store resumes under the matrix file with nothing left to run.
set -euo pipefail
ltt="$1"
source_dir="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# both files beside a data/ folder: their relative policy paths are then the same
mkdir "$work/hand" "$work/matrix"
ln -s "$source_dir/data" "$work/data"
# drops the column named "seconds" (a job's wall-clock time, the one field a rerun changes)
without_seconds() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "seconds") s = i }
           { line = ""; for (i = 1; i <= NF; i++) if (i != s) line = line (line == "" ? "" : ",") $i
             print line }' "$1"
}
for name in advice-distribution advice-quality threshold-sensitivity; do
  cp "$source_dir/tests/data/hand-written/$name.toml" "$work/hand/"
  cp "$source_dir/experiments/$name.toml" "$work/matrix/"
  grep -q '^\[\[matrix\]\]' "$work/matrix/$name.toml" || { echo "$name: no [[matrix]]"; exit 1; }
  for kind in hand matrix; do
    "$ltt" run "$work/$kind/$name.toml" --scale tiny --dry-run >"$work/$kind/$name.plan"
    "$ltt" run "$work/$kind/$name.toml" --scale tiny -j 2 --store "$work/$kind/$name.db" >/dev/null
    "$ltt" export "$work/$kind/$name.db" --csv "$work/$kind/$name-csv" >/dev/null
  done
  cmp "$work/hand/$name.plan" "$work/matrix/$name.plan" || { echo "$name: plans differ"; exit 1; }
  for csv in trials curves episodes; do
    cmp <(without_seconds "$work/hand/$name-csv/$csv.csv") \
      <(without_seconds "$work/matrix/$name-csv/$csv.csv") ||
      { echo "$name: $csv.csv differs"; exit 1; }
  done
  "$ltt" run "$work/matrix/$name.toml" --scale tiny -j 2 --store "$work/hand/$name.db" >"$work/resume"
  grep -q " 0 run (0 failed)" "$work/resume" || { echo "$name: resume ran jobs"; cat "$work/resume"; exit 1; }
  echo "ok $name ($(($(wc -l <"$work/hand/$name.plan") - 1)) jobs)"
done

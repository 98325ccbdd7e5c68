#!/usr/bin/env bash
# scripts/plot_sweep.py on a tiny run of the Mountain Car budget sweep: a row for every
# method at every budget, the learned methods compared with the best heuristic of each
# budget, both figures as real PNGs; and one clear error line for a file that is no store.
set -euo pipefail
ltt="$1" script="$2" experiment="$3"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
"$ltt" run "$experiment" --scale tiny --store s.db -j 2 >/dev/null
/usr/bin/python3 "$script" s.db --out out >/dev/null
for method in early importance:t=125 mistake:t=20 qteach-off qteach-on zimmer; do
  for budget in 10 25 50 100 250 500; do
    grep -q "^| $method | $budget | 2 | " out/sweep.md ||
      { echo "FAIL: no row for $method at budget $budget"; cat out/sweep.md; exit 1; }
  done
done
rows="$(grep -c '^| [0-9]* | \(qteach-off\|qteach-on\|zimmer\) | ' out/sweep.md)"
[ "$rows" = 18 ] || { echo "FAIL: $rows learned-against-best rows, expected 18"; exit 1; }
for f in out/score_default.png out/finish_default.png; do
  head -c 8 "$f" | od -An -c | grep -q 'P   N   G' || { echo "FAIL: $f is not a PNG"; exit 1; }
done
echo "not a store" >bad.db
if /usr/bin/python3 "$script" bad.db --out out2 2>err.txt; then
  echo "FAIL: a file that is no store was accepted"; exit 1
fi
[ "$(wc -l <err.txt)" = 1 ] && grep -q 'bad.db: not a results store' err.txt ||
  { echo "FAIL: expected one error line naming the file"; cat err.txt; exit 1; }
echo "ok: budget-sweep tables and figures"

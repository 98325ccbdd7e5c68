#!/usr/bin/env bash
# End-to-end: a miniature reproduction runs and its report has every section and figure.
set -euo pipefail
ltt="$1"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$ltt" reproduce --scale tiny --out "$out" -j 2 >"$out/log" 2>&1 || { cat "$out/log"; exit 1; }
report="$out/report.md"
for section in 'Table "teacherperf"' 'Figure "RLearning"' 'Figure "RLearningCor"' 'Table "perf"' '## Claims' '## Figures'; do
  grep -q "$section" "$report" || { echo "report lacks section: $section"; exit 1; }
done
for figure in curves_low_known curves_low_unknown curves_high_known curves_high_unknown advice_quality correlation budget_use; do
  [ -s "$out/figures/$figure.png" ] || { echo "missing figure $figure.png"; cat "$out/figures.log"; exit 1; }
done
# a tiny run is not the paper's: the report says so and counts no claim
grep -q "Not comparable with the paper" "$report" || { echo "no 'not comparable' note"; exit 1; }
grep -q "not tested at this scale" "$report" || { echo "claims not marked 'not tested at this scale'"; exit 1; }
grep -q "No claim was counted" "$report" || { echo "the summary line counts claims"; exit 1; }
if grep -Eq '\*\*(held|not held|underpowered)\*\*|claims tested at the paper' "$report"; then
  echo "a tiny run judged claims"; exit 1
fi
grep -q "No claim was counted" "$out/log" || { echo "ltt reproduce counted claims"; exit 1; }
# the advice-quality experiment trains the very teachers of table "teacherperf"
grep -q "store's teachers are the same teachers" "$report" || { echo "advice-quality teachers differ from table teacherperf's"; exit 1; }
# every figure has a caption (the line after its image)
awk '/^!\[/ { img = $0; getline; getline; if ($0 !~ /^\*.+\*$/) { print "no caption: " img; bad = 1 } }
     END { exit bad }' "$report"
# resuming does no work again
"$ltt" reproduce --scale tiny --out "$out" -j 2 >"$out/log2" 2>&1
grep -q "0 failed" "$out/log2"
if grep -E "jobs \(0 already stored" "$out/log2"; then echo "resume redid work"; exit 1; fi
# without matplotlib the tables stay and the report says figures were skipped
"$ltt" report "$out"/stores/*.db --out "$out/nofig" --python /nonexistent/python3 >"$out/log3"
grep -q "figures were skipped" "$out/nofig/report.md"
grep -q 'Table "perf"' "$out/nofig/report.md"
echo "tiny reproduction: report and 7 figures present"

#!/usr/bin/env bash
# The experiments of the paper's open questions run end to end at tiny scale (seconds), and
# the Pac-Man budget sweep's tables have both students' panels with every method at every
# budget (learned teachers trained per budget, by its [[teacher_matrix]]); the one-teacher
# summary has a row per student and a verdict.
set -euo pipefail
ltt="$1" root="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
for f in budget-sweep one-teacher-many-students advice-quality-conditions budget-sweep-mountain-car; do
  "$ltt" run "$root/experiments/$f.toml" --scale tiny --store "$f.db" -j 2 >/dev/null ||
    { echo "FAIL: $f at tiny scale"; exit 1; }
  echo "ok $f"
done
/usr/bin/python3 "$root/scripts/plot_sweep.py" budget-sweep.db --out sweep >/dev/null
for panel in low high; do
  grep -q "^### Panel \"$panel\"" sweep/sweep.md || { echo "FAIL: no panel $panel"; exit 1; }
  [ -s "sweep/score_$panel.png" ] || { echo "FAIL: no figure for $panel"; exit 1; }
done
rows="$(grep -c '^| \(early\|importance:t=200\|mistake:t=100\|mistake:t=200\|qteach-off\|qteach-on\|zimmer\) | ' sweep/sweep.md)"
[ "$rows" = 96 ] || { echo "FAIL: $rows method-budget rows, expected 2 x 6 x 8 = 96"; exit 1; }
# one teacher for many students: a row for each of the seven students, and the verdict
"$ltt" stats one-teacher-many-students.db --json >otms.json
/usr/bin/python3 "$root/scripts/otms_summary.py" otms.json >otms.md
students="$(grep -c '^| \(depth\|custom\|custom-gamma-[0-9.]*\) | ' otms.md)"
[ "$students" = 7 ] || { echo "FAIL: $students student rows in the summary, expected 7"; exit 1; }
grep -q '^The claim holds for [0-7] of 7 students\.$' otms.md || { echo "FAIL: no verdict line"; exit 1; }
echo "ok: the open questions' experiments at tiny scale"

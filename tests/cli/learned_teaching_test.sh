#!/usr/bin/env bash
# The learned-teaching commands as a user runs them: ltt gaps --write a gap file, ltt
# optimal-teacher over it (JSON keys, a hand-checkable case, a bad line named), ltt
# teaching-task on it, and ltt train-teacher's defaults (the afterstate value, five
# candidates chosen by validation) read back from the teacher file it writes, then used by
# ltt teach.
set -euo pipefail
ltt="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
paper="$root/data/policies/paper-acting-custom-q.policy"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
json_value() { sed -n "s/^  \"$2\": \\(.*\\),\$/\\1/p; s/^  \"$2\": \\(.*\\)\$/\\1/p" <<<"$1" | head -n 1; }

# gaps --write: one gap per line, as many as the states counted
json=$("$ltt" gaps --acting-policy "$paper" --episodes 3 --seed 5 --write g.gaps --json)
count=$(json_value "$json" count)
[ "$(grep -vc '^#' g.gaps)" -eq "$count" ] || fail "g.gaps has not $count gaps"

# optimal-teacher: every documented key, the optimum above Early Advising
json=$("$ltt" optimal-teacher --gaps g.gaps --budget 100 --teacher-gamma 0.999 \
  --decisions-per-episode 376 --json)
for key in optimal_return early_return early_share finish_decisions finish_episodes thresholds \
  best_constant_threshold best_constant_share; do
  grep -q "\"$key\"" <<<"$json" || fail "optimal-teacher JSON has no $key: $json"
done
/usr/bin/python3 - "$json" <<'PY' || fail "optimal-teacher's numbers do not hold together"
import json, sys
d = json.loads(sys.argv[1])
assert d["optimal_return"] >= d["early_return"] > 0
assert 0 < d["early_share"] <= 1 and 0 < d["best_constant_share"] <= 1 + 1e-12
assert len(d["thresholds"]) == 100 and d["thresholds"][0] <= d["thresholds"][-1]
assert d["finish_decisions"] >= 100
PY

# a case solved by hand: gaps {0, 10}, gamma 1/2, B = 1: V = 20/3, c_1 = 10/3, finish 2
printf '0\n10\n' >two.gaps
json=$("$ltt" optimal-teacher --gaps two.gaps --budget 1 --teacher-gamma 0.5 --json)
/usr/bin/python3 - "$json" <<'PY' || fail "gaps {0, 10}: $json"
import json, sys
d = json.loads(sys.argv[1])
assert abs(d["optimal_return"] - 20 / 3) < 1e-12 and abs(d["thresholds"][0] - 10 / 3) < 1e-12
assert abs(d["finish_decisions"] - 2) < 1e-12 and abs(d["early_share"] - 0.75) < 1e-12
PY

# a bad line is named, exit 2
printf '1\nfive\n' >bad.gaps
set +e
err=$("$ltt" optimal-teacher --gaps bad.gaps 2>&1 >/dev/null)
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "bad gap file: exit $rc"
grep -q "bad.gaps:2" <<<"$err" || fail "bad gap file: the line is not named: $err"

# teaching-task: the defaults reach most of the optimum on a shipped gap file
json=$("$ltt" teaching-task --gaps "$root/data/gaps/paper-acting-importance200-depth.gaps" \
  --budget 200 --teacher-gamma 0.99 --sessions 200 --seeds 2 --json)
/usr/bin/python3 - "$json" <<'PY' || fail "teaching-task: $json"
import json, sys
d = json.loads(sys.argv[1])
assert d["value_form"] == "afterstate" and len(d["share"]) == 2
assert min(d["share"]) >= 0.9, d["share"]
assert all(abs(f - 1) <= 0.3 for f in d["finish_ratio"]), d["finish_ratio"]
PY

# train-teacher's defaults: the afterstate value, 16 tiles, a measured gap scale, 5 candidates
"$ltt" train-teacher --acting-policy "$paper" --sessions 2 --horizon 2 --budget 20 \
  --validation-episodes 2 --out t.teacher >/dev/null
grep -q "^value-form afterstate$" t.teacher || fail "teacher file: not the afterstate form"
grep -q "^budget-tiles 16$" t.teacher || fail "teacher file: not 16 budget tiles"
grep -q "^gap-feature [0-9]" t.teacher || fail "teacher file: no measured gap scale"
[ "$(grep '^validation ' t.teacher | wc -w)" -eq 6 ] || fail "teacher file: not 5 candidates"
grep -q "^chosen [0-4]$" t.teacher || fail "teacher file: no chosen candidate"
grep -q "^command .*--value-form afterstate .*--teachers 5" t.teacher ||
  fail "teacher file: its command does not say how it was trained"
json=$("$ltt" teach --teacher qteach-off:policy=t.teacher --acting-policy "$paper" --budget 20 \
  --episodes 2 --eval-every 0 --json)
[ -n "$(json_value "$json" advice_used)" ] || fail "teach with the trained teacher: $json"

# Zimmer's teacher is Zimmer's own by default: the tiled form, its parameters, the best kept
"$ltt" train-teacher --teacher zimmer --intention known --acting-policy "$paper" --sessions 2 \
  --span 2 --budget 5 --teachers 1 --out z.teacher >/dev/null
grep -qx "value-form tiled" z.teacher || fail "Zimmer's teacher is not the tiled form by default"
grep -qx "lambda 0.999" z.teacher || fail "Zimmer's teacher does not take lambda 0.999"
grep -qx "epsilon 0.0001" z.teacher || fail "Zimmer's teacher does not explore at 0.0001"
grep -qx "keep-best yes" z.teacher || fail "Zimmer's teacher does not keep its best"
"$ltt" teach --teacher zimmer:policy=z.teacher --intention known --acting-policy "$paper" \
  --episodes 2 --budget 5 >/dev/null || fail "the tiled Zimmer teacher does not teach"
# the paper's linear reading stays an option, and its files keep their old form
"$ltt" train-teacher --teacher zimmer --intention known --acting-policy "$paper" --sessions 1 \
  --span 1 --budget 5 --teachers 1 --value-form separate --out zl.teacher >/dev/null
! grep -q "^value-form" zl.teacher || fail "the linear Zimmer teacher file names a value form"
echo "learned teaching commands ok"

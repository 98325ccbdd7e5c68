#!/usr/bin/env bash
# The bad-input catalogue: the real ltt binary ($1) given bad flags, state strings, policy
# files, teacher files, experiment files, stores and output paths. For every case:
#   - the exit code is 2 for a bad input (ltt's own errors) and 1 for a usage error;
#   - stdout is empty and stderr is exactly one line "ltt: error: ..." naming the file, key or
#     value involved (a fragment is grepped), or, for a usage error (an unknown command or
#     option, a bad flag value CLI11 checks itself), its message on the first line, then
#     "Run 'ltt [COMMAND] --help' for more information.";
#   - no output file (nor its .tmp, .probe or unique .tmp-XXXXXXXX temporary) is left behind;
#   - a store given to the failing command is byte-identical afterwards.
# Maze files have no CLI flag: their errors are covered by tests/domains/pacman/engine/maze_text_test.cc.
set -uo pipefail
ltt="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

count=0
failures=0

# bad DESCRIPTION KIND FRAGMENT [--absent PATH]... [--same FILE]... [--stdout FILE] -- ARGS...
#   KIND: error (ltt's one-line error) or usage (CLI11's usage message)
#   --stdout: where ltt's stdout goes (e.g. /dev/full) instead of a file checked to be empty
bad() {
  local what="$1" kind="$2" fragment="$3"
  shift 3
  local absent=() same=() sums=() problems=() stdout="$work/.stdout"
  : >"$work/.stdout"
  while [ "$1" != "--" ]; do
    case "$1" in
      --absent) absent+=("$2") ;;
      --same) same+=("$2") ;;
      --stdout) stdout="$2" ;;
      *) echo "bad: unknown option $1"; exit 2 ;;
    esac
    shift 2
  done
  shift
  local f
  for f in "${same[@]}"; do sums+=("$(sha256sum <"$f")"); done
  count=$((count + 1))
  # a bounded wait: a command that hangs (on a FIFO, say) fails its case instead of the test
  timeout 300 "$ltt" "$@" >"$stdout" 2>"$work/.stderr" </dev/null
  local rc=$?
  local lines
  lines=$(awk 'END { print NR }' "$work/.stderr")
  local first
  first=$(head -n 1 "$work/.stderr")
  [ "$rc" -ne 0 ] || problems+=("exit code 0")
  [ -s "$work/.stdout" ] && problems+=("stdout not empty")
  if [ "$kind" = error ]; then
    [ "$rc" -eq 2 ] || problems+=("exit code $rc, expected 2")
    [ "$lines" -eq 1 ] || problems+=("stderr has $lines lines, expected 1")
    [[ "$first" == "ltt: error: "* ]] || problems+=("stderr does not start with 'ltt: error: '")
  else
    [ "$rc" -eq 1 ] || problems+=("exit code $rc, expected 1")
    [ "$lines" -eq 2 ] || problems+=("stderr has $lines lines, expected 2")
    grep -q '^ltt: ' "$work/.stderr" && problems+=("a usage error printed as an ltt error")
    [[ "$(tail -n 1 "$work/.stderr")" =~ ^Run\ \'ltt\ ([a-z-]+\ )?--help\'\ for\ more\ information\.$ ]] ||
      problems+=("no 'Run 'ltt ... --help' for more information.' line")
  fi
  grep -qF -- "$fragment" <<<"$first" || problems+=("first stderr line lacks '$fragment'")
  for f in "${absent[@]}"; do
    local p
    for p in "$f" "$f.tmp" "$f.probe" "$f".tmp-*; do
      [ -e "$p" ] && problems+=("left $p behind")
    done
  done
  local i
  for i in "${!same[@]}"; do
    [ "$(sha256sum <"${same[$i]}")" = "${sums[$i]}" ] || problems+=("${same[$i]} changed")
  done
  if [ "${#problems[@]}" -eq 0 ]; then
    echo "ok $count  $what"
  else
    failures=$((failures + 1))
    echo "FAIL $count  $what: $(IFS=';'; echo "${problems[*]}")"
    echo "    ltt $*  (exit $rc)"
    sed 's/^/    stderr: /' "$work/.stderr" | head -n 5
    sed 's/^/    stdout: /' "$work/.stdout" | head -n 3
  fi
}

# --- fixtures -------------------------------------------------------------------------------
P="$root/data/policies/acting-custom-q.policy"
initial="0,0,0,0,0,978,LEFT,1,false,1292,0,40,NEUTRAL,1292,0,60,NEUTRAL,1292,0,80,NEUTRAL,1292,0,100,NEUTRAL,$(printf '1%.0s' $(seq 220)),1111,-1"
"$ltt" inspect --state "$initial" >/dev/null || { echo "fixture: the initial state does not parse"; exit 1; }
head -n 10 "$P" >truncated.policy
sed 's/^74.170623960915663$/nan/' "$P" >nan.policy
sed -e 's/^weights 7$/weights 6/' -e '/^74.170623960915663$/d' "$P" >six-weights.policy
sed 's/^features custom$/features depth/' "$P" >depth-claimed.policy
sed 's/^alpha /colour blue\nalpha /' "$P" >unknown-key.policy
sed 's/^ltt-policy 1$/ltt-policy 2/' "$P" >newer.policy
sed 's/^episodes 1000$/episodes 1e300/' "$P" >huge-episodes.policy
printf '%s\n' 1508.9 74.1 36.0 27.9 33.4 147.5 57.0 144.1 1.5 >plain-8-weights.policy  # bias + 8
"$ltt" train --learner sarsa --features depth --episodes 1 --out depth.policy >/dev/null
"$ltt" train-teacher --teacher qteach-off --acting-policy "$P" --sessions 2 --horizon 2 --budget 10 \
  --out good.teacher >/dev/null
head -n 20 good.teacher >truncated.teacher
awk 'f == 0 && /^weights / { print; getline; print; getline; print "inf"; f = 1; next } { print }' \
  good.teacher >inf.teacher
sed 's/^budget 10$/budget 0/' good.teacher >budget-zero.teacher
sed 's/^acting-features custom$/acting-features depth/' good.teacher >mismatched.teacher
sed 's/^acting-size 7$/acting-size 5000/' good.teacher >size5000.teacher
grep -q '^inf$' inf.teacher || { echo "fixture: inf.teacher has no inf weight"; exit 1; }

cat >exp.toml <<'EOF'
[experiment]
name = "bad-inputs"
seed = 1
trials = 1

[protocol]
episodes = 2
eval_every = 1
eval_games = 1

[[arm]]
name = "none"
student = "sarsa:custom"
teacher = "none"
EOF
sed 's/^seed = 1$/seed = 2/' exp.toml >other.toml
"$ltt" run exp.toml --store s.db -j 1 >/dev/null || { echo "fixture: run failed"; exit 1; }
"$ltt" run other.toml --store other.db -j 1 >/dev/null || { echo "fixture: run failed"; exit 1; }
cp s.db s-copy.db
"$ltt" train --domain gridworld --episodes 5 --out gw.policy >/dev/null || { echo "fixture: gridworld train failed"; exit 1; }
head -c 8192 s.db >truncated.db
: >regular-file
mkdir -p csv-blocked/episodes.csv  # a folder where export must write a file
# outputs that are not regular files: the atomic writer must not rename over them
mkfifo out.fifo
echo "notes" >link-target
ln -s link-target out.link
mkdir -p report-link csv-link
ln -s ../link-target report-link/report.md
ln -s ../link-target csv-link/trials.csv
echo "notes" >k.db.tmp  # an unrelated file named like merge's old temporary
ln s.db s-hardlink.db

toml() { cat >"$1"; }
toml trials-string.toml <<'EOF'
[experiment]
name = "bad"
trials = "three"
[[arm]]
name = "a"
EOF
head -c 60 exp.toml >truncated.toml
toml nan-acting.toml <<'EOF'
[experiment]
name = "bad"
[[acting]]
name = "given"
file = "nan.policy"
[[arm]]
name = "a"
teacher = "early"
acting = "given"
EOF
sed 's/nan.policy/missing.policy/' nan-acting.toml >missing-acting.toml
sed -e 's/"early"/"oracle"/' -e "s|nan.policy|$P|" nan-acting.toml >unknown-teacher.toml
sed -e 's/"early"/"importance:t=200,window=3"/' -e "s|nan.policy|$P|" nan-acting.toml \
  >unknown-teacher-key.toml
toml teacher-budget-zero.toml <<'EOF'
[experiment]
name = "bad"
[[acting]]
name = "q"
episodes = 2
[[teacher]]
name = "t"
acting = "q"
budget = 0
EOF
sed 's/budget = 0/budget = -5/' teacher-budget-zero.toml >teacher-budget-negative.toml
toml arm-budget-negative.toml <<'EOF'
[experiment]
name = "bad"
[[arm]]
name = "a"
budget = -1
EOF
sed 's/budget = -1/tacher = "early"/' arm-budget-negative.toml >unknown-key.toml
sed 's/budget = -1/student = "sarsa:depth:alpha=nan"/' arm-budget-negative.toml >student-nan.toml
sed 's/budget = -1/budget = "lots"/' arm-budget-negative.toml >budget-string.toml
sed 's/budget = -1/intention = "maybe"/' arm-budget-negative.toml >intention-bad.toml
toml episodes-float.toml <<'EOF'
[experiment]
name = "bad"
[protocol]
episodes = 2.5
[[arm]]
name = "a"
EOF
toml acting-alpha-nan.toml <<'EOF'
[experiment]
name = "bad"
[[acting]]
name = "q"
alpha = nan
[[arm]]
name = "a"
EOF
toml duplicate-arm.toml <<'EOF'
[experiment]
name = "bad"
[[arm]]
name = "a"
[[arm]]
name = "a"
EOF
toml unknown-acting.toml <<'EOF'
[experiment]
name = "bad"
[[arm]]
name = "a"
teacher = "early"
acting = "nobody"
EOF
toml unknown-section.toml <<'EOF'
[experiment]
name = "bad"
[results]
x = 1
EOF
toml nothing.toml <<'EOF'
[experiment]
name = "bad"
EOF
toml matrix-unknown-key.toml <<'EOF'
[experiment]
name = "bad"
[[matrix]]
name = "{teacher}"
teacher = ["none"]
budgt = 5
EOF
sed 's/^teacher = \["none"\]$/teacher = []/' matrix-unknown-key.toml >matrix-empty-list.toml
sed 's/^name = "{teacher}"$/name = "{studnt}-{teacher}"/' matrix-unknown-key.toml |
  grep -v budgt >matrix-pattern-key.toml
sed 's/^name = "{teacher}"$/name = "same"/; s/^teacher = \["none"\]$/budget = [1, 2]/' \
  matrix-unknown-key.toml | grep -v budgt >matrix-duplicate-name.toml
toml rules-chess.toml <<'EOF'
[experiment]
name = "bad"
rules = "chess"
[[arm]]
name = "a"
EOF
toml select-top.toml <<'EOF'
[experiment]
name = "bad"
[[acting]]
name = "q"
select = "top"
EOF
toml select-per-trial.toml <<'EOF'
[experiment]
name = "bad"
[[acting]]
name = "q"
count = 3
select = "best"
[[arm]]
name = "every"
teacher = "every"
acting = "q"
acting_per_trial = true
EOF
toml no-name.toml <<'EOF'
[experiment]
trials = 2
[[arm]]
name = "a"
EOF
toml empty-experiment-name.toml <<'EOF'
[experiment]
name = ""
[[arm]]
name = "a"
EOF
toml empty-arm-name.toml <<'EOF'
[experiment]
name = "bad"
[[arm]]
name = ""
EOF
sed 's|^name = ""$|name = "../a"|' empty-arm-name.toml >dotdot-arm-name.toml
sed 's|^name = ""$|name = "/a"|' empty-arm-name.toml >absolute-arm-name.toml
sed 's|^name = ""$|name = "low//early"|' empty-arm-name.toml >empty-part-arm-name.toml
sed 's|^name = ""$|name = "low/"|' empty-arm-name.toml >trailing-slash-arm-name.toml
printf '[experiment]\nname = "bad"\n[[arm]]\nname = "a\\tb"\n' >control-arm-name.toml
sed 's|^name = "bad-inputs"$|name = "runs/../x"|' exp.toml >dotdot-experiment-name.toml
toml empty-acting-name.toml <<'EOF'
[experiment]
name = "bad"
[[acting]]
name = ""
episodes = 2
[[arm]]
name = "a"
teacher = "early"
acting = ""
EOF
toml empty-teacher-name.toml <<'EOF'
[experiment]
name = "bad"
[[acting]]
name = "q"
episodes = 2
[[teacher]]
name = ""
acting = "q"
EOF
sed 's|^name = ""$|name = "t/../u"|' empty-teacher-name.toml >dotdot-teacher-name.toml

# --- command-line flags (CLI11 checks these itself) -------------------------------------------
bad "zero games" usage "--games" -- simulate --games 0
bad "negative budget for teach" usage "--budget" -- teach --budget -5
bad "zero budget for train-teacher" usage "--budget" --absent x.teacher -- \
  train-teacher --acting-policy "$P" --budget 0 --out x.teacher
bad "unknown learner" usage "--learner" --absent x.policy -- train --learner x --out x.policy
bad "alpha not a number" usage "--alpha" --absent x.policy -- train --alpha abc --out x.policy
bad "unknown intention" usage "--intention" -- teach --intention maybe
bad "zero worker threads" usage "--jobs" --absent s2.db -- run exp.toml -j 0 --store s2.db
bad "missing policy file" usage "missing.policy" -- evaluate --policy missing.policy
bad "unknown flag" usage "--bogus" -- simulate --bogus
bad "missing acting policy for gaps" usage "missing.policy" -- gaps --acting-policy missing.policy
bad "gaps without an acting policy" usage "--acting-policy" -- gaps --episodes 1

# --- the command line as typed: unknown commands and options name the nearest known one --------
bad "mistyped command" usage "Unknown command 'simulte'. Did you mean 'simulate'?" -- simulte
bad "unknown command, nothing near" usage "Unknown command 'xyzzy'." -- xyzzy
bad "no command" usage "No command given." --
bad "mistyped flag" usage "Unknown option '--gams' for 'simulate'. Did you mean '--games'?" -- \
  simulate --gams 3
bad "mistyped flag with a value" usage "Unknown option '--budjet' for 'teach'. Did you mean '--budget'?" -- \
  teach --budjet=3
bad "stray argument" usage "Unexpected argument 'extra' for 'simulate'." -- simulate extra
# strtoull would take these as other seeds without a word (the largest seed, or 16)
bad "negative seed" usage "a seed is a whole number" -- simulate --games 1 --seed -1
bad "seed past 64 bits" usage "a seed is a whole number" -- simulate --games 1 --seed 18446744073709551616
bad "hexadecimal seed" usage "a seed is a whole number" -- train --episodes 1 --seed 0x10 --out x.policy
bad "seed of the bootstrap" usage "a seed is a whole number" --same s.db -- stats s.db --seed 1e3
bad "too many games to dump" error "at most 100 games" --absent st.txt -- \
  simulate --games 101 --dump-states st.txt
bad "states dumped into a folder that does not exist" error "no-such-dir/st.txt" \
  --absent no-such-dir -- simulate --games 1 --dump-states no-such-dir/st.txt

# --- flag values ltt checks --------------------------------------------------------------------
bad "alpha out of range" error "alpha = 5" --absent x.policy -- train --alpha 5 --episodes 1 --out x.policy
bad "unknown metric" error "bogus" --same s.db -- stats s.db --metric bogus
bad "unknown baseline arm" error "nosuch" --same s.db -- stats s.db --baseline nosuch
bad "zero resamples" error "--resamples" --same s.db -- stats s.db --resamples 0
bad "shard out of range" error "3/2" --absent s2.db -- run exp.toml --shard 3/2 --store s2.db
bad "unknown scale" error "huge" --absent s2.db -- run exp.toml --scale huge --store s2.db
bad "override out of range" error "experiment.trials" --absent s2.db -- \
  run exp.toml experiment.trials=0 --store s2.db
bad "override of an unknown key" error "experiment.nosuch" --absent s2.db -- \
  run exp.toml experiment.nosuch=3 --store s2.db
bad "override without a section" error "nodots" --absent s2.db -- run exp.toml nodots=3 --store s2.db
bad "unknown teacher" error "unknown teacher 'nosuch'" -- teach --teacher nosuch --episodes 1
bad "unknown teacher parameter" error "unknown parameter 'q'" -- \
  teach --teacher importance:q=3 --acting-policy "$P" --episodes 1
bad "teacher parameter of the wrong type" error "t=abc" -- \
  teach --teacher importance:t=abc --acting-policy "$P" --episodes 1
bad "teacher without an acting policy" error "--acting-policy" -- teach --teacher early --episodes 1
bad "unknown student feature set" error "bogus" -- teach --student sarsa:bogus --episodes 1
bad "student parameter out of range" error "gamma" -- teach --student sarsa:custom:gamma=2 --episodes 1
bad "unknown student parameter" error "zeta" -- teach --student sarsa:custom:zeta=1 --episodes 1
bad "teacher needing the intention" error "mistake" -- \
  teach --teacher mistake:t=100 --acting-policy "$P" --episodes 1
bad "unknown bench workload" error "nosuch" -- bench nosuch
bad "gaps threshold not a number" error "--over '25,x': 'x' is not a number" -- \
  gaps --acting-policy "$P" --over 25,x --episodes 1
bad "gaps with an empty threshold" error "--over '25,,50'" -- \
  gaps --acting-policy "$P" --over 25,,50 --episodes 1
bad "gaps with a trailing comma" error "--over '25,'" -- gaps --acting-policy "$P" --over 25, --episodes 1
bad "gaps of an unknown student" error "student 'sarsa:bogus'" -- \
  gaps --acting-policy "$P" --student sarsa:bogus --episodes 1
bad "gaps of a student without features" error "'itself': expected ALGORITHM:FEATURES" -- \
  gaps --acting-policy "$P" --student itself --episodes 1
bad "gaps of its own games with a teacher" error "--teacher early" -- \
  gaps --acting-policy "$P" --student self --teacher early --episodes 1
bad "gaps with a NaN acting policy" error "nan.policy:15" -- gaps --acting-policy nan.policy --episodes 1

# --- state strings ------------------------------------------------------------------------------
bad "state with 3 fields" error "3 comma-separated fields" -- inspect --state 0,0,0
bad "empty state" error "1 comma-separated fields" -- inspect --state ""
bad "unknown move" error "'SIDEWAYS'" -- inspect --state "${initial/978,LEFT/978,SIDEWAYS}"
bad "Pac-Man in the lair" error "'1292'" -- inspect --state "${initial/978,LEFT/1292,LEFT}"
bad "node not an integer" error "'97x'" -- inspect --state "${initial/978,LEFT/97x,LEFT}"
bad "node out of range" error "'5000'" -- inspect --state "${initial/978,LEFT/5000,LEFT}"
bad "ghost out of the lair while in lair time" error "'500'" -- \
  inspect --state "${initial/1292,0,40/500,0,40}"
bad "power pills of the wrong length" error "'111'" -- inspect --state "${initial/,1111,-1/,111,-1}"
bad "pills with a 2" error "only the characters 0 and 1" -- inspect --state "${initial/,111/,211}"
bad "extra-life flag not a boolean" error "'maybe'" -- inspect --state "${initial/false/maybe}"
bad "last reversal time below -1" error "'-5'" -- inspect --state "${initial/%,-1/,-5}"

# --- policy files -------------------------------------------------------------------------------
bad "truncated policy" error "truncated.policy" -- evaluate --policy truncated.policy --episodes 1
bad "NaN weight" error "nan.policy:15: weight 1 'nan' is not finite" -- \
  evaluate --policy nan.policy --episodes 1
bad "wrong weight count" error "six-weights.policy" -- evaluate --policy six-weights.policy --episodes 1
bad "wrong feature set" error "depth-claimed.policy" -- \
  teach --teacher early --acting-policy depth-claimed.policy --episodes 1
bad "unknown policy key" error "unknown key 'colour'" -- evaluate --policy unknown-key.policy --episodes 1
bad "policy of a newer version" error "ltt-policy 2" -- evaluate --policy newer.policy --episodes 1
bad "absurd episode count" error "episodes '1e300'" -- evaluate --policy huge-episodes.policy --episodes 1
bad "plain policy with 8 weights" error "8 weights after the bias" -- \
  evaluate --policy plain-8-weights.policy --episodes 1
bad "a store given as a policy" error "not a policy file" --same s.db -- evaluate --policy s.db
bad "an experiment given as a policy" error "exp.toml:1: not a policy file" -- evaluate --policy exp.toml
bad "NaN policy for inspect" error "nan.policy" -- inspect --state "$initial" --policy nan.policy
bad "truncated policy for watch" error "truncated.policy" -- watch --policy truncated.policy --max-steps 1
bad "watch with a teacher but no acting policy" error "--teacher every needs --acting-policy FILE" -- \
  watch --policy "$P" --max-steps 1 --teacher every
bad "watch with an unknown teacher" error "oracle" -- watch --policy "$P" --max-steps 1 --teacher oracle \
  --acting-policy "$P"
bad "watch with a teacher needing the intention" error "use --intention known" -- \
  watch --policy "$P" --max-steps 1 --teacher mistake --acting-policy "$P"
bad "NaN acting policy for train-teacher" error "nan.policy" --absent x.teacher -- \
  train-teacher --acting-policy nan.policy --sessions 1 --out x.teacher

# --- teacher files ------------------------------------------------------------------------------
bad "truncated teacher file" error "truncated.teacher" -- \
  teach --teacher qteach-off:policy=truncated.teacher --acting-policy "$P" --episodes 1
bad "missing teacher file" error "missing.teacher: cannot open teacher file" -- \
  teach --teacher qteach-off:policy=missing.teacher --acting-policy "$P" --episodes 1
bad "a policy given as a teacher file" error "expected 'ltt-teacher 1'" -- \
  teach --teacher "qteach-off:policy=$P" --acting-policy "$P" --episodes 1
bad "teacher file of another kind" error "holds a qteach-off teacher" -- \
  teach --teacher qteach-on:policy=good.teacher --acting-policy "$P" --intention known --episodes 1
bad "learned teacher without a file" error "policy=FILE" -- \
  teach --teacher qteach-off --acting-policy "$P" --episodes 1
bad "teacher for another acting feature set" error "view custom (7 features), the acting policy has view depth (16" -- \
  teach --teacher qteach-off:policy=good.teacher --acting-policy depth.policy --episodes 1
bad "infinite teacher weight" error "inf.teacher" -- \
  teach --teacher qteach-off:policy=inf.teacher --acting-policy "$P" --episodes 1
bad "teacher file with budget 0" error "budget '0'" -- \
  teach --teacher qteach-off:policy=budget-zero.teacher --acting-policy "$P" --episodes 1
bad "acting-size against acting-features" error "does not match acting-features depth" -- \
  teach --teacher qteach-off:policy=mismatched.teacher --acting-policy "$P" --episodes 1
bad "acting-size too large" error "acting features 5000: expected 1..4096" -- \
  teach --teacher qteach-off:policy=size5000.teacher --acting-policy "$P" --episodes 1

# --- experiment files ---------------------------------------------------------------------------
bad "missing experiment" error "missing.toml: no such experiment file" -- run missing.toml --dry-run
bad "trials of the wrong type" error "experiment.trials" --absent e.db -- run trials-string.toml --store e.db
bad "truncated experiment" error "truncated.toml:" --absent e.db -- run truncated.toml --store e.db
bad "acting file with a NaN weight" error "nan.policy:15" --absent e.db -- run nan-acting.toml --store e.db
bad "NaN acting file, dry run" error "nan.policy:15" -- run nan-acting.toml --dry-run
bad "missing acting file" error "missing.policy" --absent e.db -- run missing-acting.toml --store e.db
bad "unknown teacher in an arm" error "oracle" --absent e.db -- run unknown-teacher.toml --store e.db
bad "unknown teacher parameter in an arm" error "window" --absent e.db -- \
  run unknown-teacher-key.toml --store e.db
bad "learned teacher budget 0" error "teacher[0].budget" --absent e.db -- \
  run teacher-budget-zero.toml --store e.db
bad "learned teacher budget negative" error "-5" --absent e.db -- run teacher-budget-negative.toml --store e.db
bad "arm budget negative" error "arm[0].budget" --absent e.db -- run arm-budget-negative.toml --store e.db
bad "arm budget a string" error "arm[0].budget" --absent e.db -- run budget-string.toml --store e.db
bad "unknown arm key" error "tacher" --absent e.db -- run unknown-key.toml --store e.db
bad "NaN student parameter" error "alpha=nan" --absent e.db -- run student-nan.toml --store e.db
bad "unknown intention" error "maybe" --absent e.db -- run intention-bad.toml --store e.db
bad "fractional episodes" error "protocol.episodes" --absent e.db -- run episodes-float.toml --store e.db
bad "NaN acting alpha" error "acting[0].alpha" --absent e.db -- run acting-alpha-nan.toml --store e.db
bad "arm name used twice" error "'a' is used twice" --absent e.db -- run duplicate-arm.toml --store e.db
bad "unknown acting policy name" error "'nobody'" --absent e.db -- run unknown-acting.toml --store e.db
bad "unknown section" error "results" --absent e.db -- run unknown-section.toml --store e.db
bad "nothing to run" error "nothing to run" --absent e.db -- run nothing.toml --store e.db
bad "unknown matrix key" error "matrix-unknown-key.toml:6: matrix[0].budgt: unknown key" \
  --absent e.db -- run matrix-unknown-key.toml --store e.db
bad "empty matrix list" error "matrix-empty-list.toml:5: matrix[0].teacher: an empty list" \
  --absent e.db -- run matrix-empty-list.toml --store e.db
bad "matrix pattern of an absent key" \
  error "matrix-pattern-key.toml:4: matrix[0].name: '{studnt}-{teacher}' names studnt" \
  -- run matrix-pattern-key.toml --dry-run
bad "matrix making a name twice" \
  error "matrix-duplicate-name.toml:4: matrix[0].name: 'same' is made twice by this block" \
  --absent e.db -- run matrix-duplicate-name.toml --store e.db
bad "unknown rules" error "chess" --absent e.db -- run rules-chess.toml --store e.db
bad "experiment without a name" error "experiment.name" --absent e.db -- run no-name.toml --store e.db
bad "empty experiment name" error "empty-experiment-name.toml:2: experiment.name: '': a name may not be empty" \
  --absent e.db -- run empty-experiment-name.toml --store e.db
bad "experiment name with .." error "experiment.name: 'runs/../x'" --absent e.db -- \
  run dotdot-experiment-name.toml --store e.db
bad "empty arm name" error "empty-arm-name.toml:4: arm[0].name: '': a name may not be empty" \
  --absent e.db -- run empty-arm-name.toml --store e.db
bad "arm name with .." error "arm[0].name: '../a': a name may not have a part '..'" --absent e.db -- \
  run dotdot-arm-name.toml --store e.db
bad "arm name with a leading /" error "arm[0].name: '/a': a name may not start with '/'" \
  --absent e.db -- run absolute-arm-name.toml --store e.db
bad "arm name with an empty part" error "arm[0].name: 'low//early': a name may not have an empty part" \
  --absent e.db -- run empty-part-arm-name.toml --store e.db
bad "arm name with a trailing /" error "arm[0].name: 'low/': a name may not have an empty part" \
  --absent e.db -- run trailing-slash-arm-name.toml --store e.db
bad "arm name with a control character" error "arm[0].name: a name may not hold control characters" \
  --absent e.db -- run control-arm-name.toml --store e.db
bad "empty acting name" error "acting[0].name: '': a name may not be empty" --absent e.db -- \
  run empty-acting-name.toml --store e.db
bad "empty teacher name" error "teacher[0].name: '': a name may not be empty" --absent e.db -- \
  run empty-teacher-name.toml --store e.db
bad "teacher name with .." error "teacher[0].name: 't/../u'" --absent e.db -- \
  run dotdot-teacher-name.toml --store e.db
bad "unknown acting selection" error "acting[0].select: 'top': expected one of best, each" \
  --absent e.db -- run select-top.toml --store e.db
bad "best instance per trial" error "arm[0].acting_per_trial: true: [[acting]] 'q' has select" \
  --absent e.db -- run select-per-trial.toml --store e.db

# --- stores -------------------------------------------------------------------------------------
bad "store of another config" error "s.db: store was made by a different config" --same s.db -- \
  run other.toml --store s.db
bad "an experiment given as a store to run" error \
  "exp.toml: cannot write store: it is the same file as the experiment file exp.toml" \
  --same exp.toml -- run exp.toml --store ./exp.toml
bad "another experiment given as a store to run" error "not an ltt result store" --same other.toml -- \
  run exp.toml --store other.toml
bad "store under a regular file" error "regular-file" --absent regular-file/s.db -- \
  run exp.toml --store regular-file/s.db
bad "store in a missing folder" error "no-such-dir" --absent no-such-dir -- \
  run exp.toml --store no-such-dir/s.db
bad "a folder given as a store" error "it is a directory" -- run exp.toml --store csv-blocked
bad "stats of a non-store" error "not an ltt result store" -- stats exp.toml
bad "stats of a missing store" error "missing.db: no such store" -- stats missing.db
bad "stats of a truncated store" error "truncated.db" --same truncated.db -- stats truncated.db
bad "report of a non-store" error "not an ltt result store" --absent report-out -- \
  report exp.toml --out report-out --no-figures
bad "report of a missing store" error "missing.db: no such results store" --absent report-out -- \
  report missing.db --out report-out --no-figures
bad "report of a truncated store" error "truncated.db" --absent report-out --same truncated.db -- \
  report truncated.db --out report-out --no-figures
bad "report under a regular file" error "regular-file/report" --absent regular-file/report \
  --same s.db -- report s.db --out regular-file/report --no-figures
bad "export of a non-store" error "not an ltt result store" --absent csv-out -- export exp.toml --csv csv-out
bad "export under a regular file" error "regular-file/csv" --absent regular-file/csv --same s.db -- \
  export s.db --csv regular-file/csv
bad "export where a file is a folder" error "episodes.csv" --absent csv-blocked/curves.csv \
  --absent csv-blocked/trials.csv --same s.db -- export s.db --csv csv-blocked
bad "merge with a non-store input" error "exp.toml: not an ltt result store" --absent m.db --same s.db -- \
  merge m.db s.db exp.toml
bad "merge onto an existing store" error "the output already exists" --same s.db --same s-copy.db -- \
  merge s.db s-copy.db
bad "merge of a missing store" error "missing.db: no such store" --absent m.db -- merge m.db missing.db
bad "merge of stores of two configs" error "different config" --absent m.db --same s.db --same other.db -- \
  merge m.db s.db other.db
bad "merge under a regular file" error "'regular-file' is not a directory" --absent regular-file/m.db \
  --same s.db -- merge regular-file/m.db s.db
bad "merge onto an input by another path" error "it is the same file as the input s.db" --same s.db -- \
  merge s-hardlink.db s.db s-copy.db
bad "report of one store twice" error "./s.db: the same store as s.db" --absent report-out \
  --same s.db -- report s.db ./s.db --out report-out --no-figures
bad "report of two stores of one experiment" error "a second store of experiment 'bad-inputs'" \
  --absent report-out --same s.db --same s-copy.db -- report s.db s-copy.db --out report-out --no-figures
bad "report over a symbolic link" error "report-link/report.md: cannot write report: it is a symbolic link" \
  --same link-target --same s.db -- report s.db --out report-link --no-figures
bad "report with a failing figure script" error "the figure script failed: /bin/false exited with status 1" \
  --absent pwned --same s.db -- report s.db --out 'r;touch pwned;#' --python /bin/false
printf 'episodes,mean_score,sd_score\n0,1.5,2\n10,abc,2\n' >bad-curve.csv
bad "plot of a missing file" error "missing.db: no such file" --absent plot-out -- \
  plot missing.db --out plot-out
bad "plot of a file that is neither store nor curve" error "exp.toml: neither a results store" \
  --absent plot-out -- plot exp.toml --out plot-out
bad "plot of a truncated store" error "truncated.db" --absent plot-out --same truncated.db -- \
  plot truncated.db --out plot-out
bad "plot of a folder" error "csv-blocked: not a regular file" --absent plot-out -- \
  plot csv-blocked --out plot-out
bad "plot of a curve with a bad number" error "bad-curve.csv:3: mean_score 'abc' is not a number" \
  --absent plot-out -- plot bad-curve.csv --out plot-out
bad "plot under a regular file" error "regular-file/plots" --absent regular-file/plots --same s.db -- \
  plot s.db --out regular-file/plots
bad "plot in an unknown format" usage "'gif' is not a figure format: expected png, pdf or svg" \
  --absent plot-out --same s.db -- plot s.db --format png,gif --out plot-out
bad "plot in an empty format" usage "an empty figure format" --absent plot-out --same s.db -- \
  plot s.db --format png, --out plot-out
bad "plot with a failing figure script" error "no figures: /bin/false exited with status 1" \
  --absent pwned --same s.db -- plot s.db --out 'p;touch pwned;#' --python /bin/false
bad "stats to a full stdout" error "cannot write the output to stdout" --stdout /dev/full --same s.db -- \
  stats s.db --json
bad "export over a symbolic link" error "csv-link/trials.csv: cannot write CSV file: it is a symbolic link" \
  --same link-target --same s.db -- export s.db --csv csv-link

# --- input hardening: deep TOML keys, invalid game states, sizes and ranges, long values -------
# (one block, kept before the last section so additions at the end of the file merge cleanly)
deep="$(printf 'a.%.0s' $(seq 49999))a"  # 50,000 parts
printf '[experiment]\nname = "deep"\n%s = 1\n[[arm]]\nname = "a"\n' "$deep" >deep-key.toml
printf '[experiment]\nname = "deep"\n[%s]\nx = 1\n' "$deep" >deep-header.toml
truncate -s 17M huge.toml
printf '%s\n' '[experiment]' 'name = "scaled"' '[[arm]]' 'name = "a"' '[scale.tiny]' \
  '"experiment.trials" = 1' >scaled.toml
huge_number="$(printf '9%.0s' $(seq 300))"
lair0="${initial/1292,0,40,NEUTRAL/1292,0,0,NEUTRAL}"  # BLINKY on the lair with lair time 0
printf 'TRAJECTORY lair time 0\nSTART %s\nSTEP LEFT -;-;-;- %s 0\nEND\n' "$lair0" "$initial" \
  >lair0.trajectory
printf '# alg=sarsa features=custom\nEPISODE 0 START %s\nSTEP 0 choice=LEFT taken=LEFT score=1x pac=977\nEPISODE 0 END\n' \
  "$initial" >atoi.learner
bad "a dotted key of 50,000 parts" error "deep-key.toml:3: a key with more than 64 parts" \
  --absent e.db -- run deep-key.toml --store e.db
bad "a table header of 50,000 parts" error "deep-header.toml:3: a key with more than 64 parts" \
  -- run deep-header.toml --dry-run
bad "an override value holding a deep key" error "a key with more than 64 parts" --absent e.db -- \
  run exp.toml "experiment.trials=1
$deep=2" --store e.db
bad "a device as the experiment" error "/dev/zero: not an experiment file: not a regular file" -- \
  run /dev/zero --dry-run
bad "an experiment file of 17 MiB" error "huge.toml: the experiment file is larger than 16 MiB" \
  -- run huge.toml --dry-run
bad "an override of a key inside a scale" error "scales cannot be overridden" -- \
  run scaled.toml scale.tiny.experiment.trials=1 --dry-run
bad "a ghost on the lair with lair time 0" error "field 12 (BLINKY lair time): '0'" -- \
  inspect --state "$lair0"
bad "a ghost on the lair with lair time 0, replayed" error "field 12 (BLINKY lair time): '0'" -- \
  replay --engine lair0.trajectory
bad "an edible ghost in the lair" error "field 15 (PINKY edible time): '5'" -- \
  inspect --state "${initial/1292,0,60,/1292,5,60,}"
bad "a ghost in the lair with a last move" error "field 21 (INKY last move): 'UP'" -- \
  inspect --state "${initial/1292,0,80,NEUTRAL/1292,0,80,UP}"
bad "a ghost off the lair and its start with no last move" error "field 25 (SUE last move)" -- \
  inspect --state "${initial/1292,0,100,NEUTRAL/978,0,0,NEUTRAL}"
bad "a ghost that cannot have arrived by its last move" error "field 13 (BLINKY last move): 'DOWN'" \
  -- inspect --state "${initial/1292,0,40,NEUTRAL/978,0,0,DOWN}"
bad "a state string of 100,000 characters" error "state string: 100000 characters" -- \
  inspect --state "$(printf ',%.0s' $(seq 100000))"
bad "a 200-digit node, shortened in the error" error "'9999999999999999999999999999999999999999…'" \
  -- inspect --state "${initial/978,LEFT/${huge_number:0:200},LEFT}"
bad "a 300-digit teacher parameter, shortened in the error" error \
  "'importance:t=9999999999999999999999999999999999999999…'" -- \
  teach --teacher "importance:t=$huge_number" --acting-policy "$P" --episodes 1
bad "a 300-digit flag value, shortened in CLI11's message" usage "9999999999999999999999999999999999999999…" \
  -- simulate --games "$huge_number"
bad "a device as the policy" error "/dev/zero: the policy file is larger than 16 MiB" -- \
  evaluate --policy /dev/zero
bad "a device as the teacher file" error "/dev/zero: the teacher file is larger than 16 MiB" -- \
  teach --teacher qteach-off:policy=/dev/zero --acting-policy "$P" --episodes 1
bad "a device as the engine trajectory" error "/dev/zero: the trajectory file is larger than 64 MiB" \
  -- replay --engine /dev/zero
bad "a learner trajectory field that is not an integer" error "atoi.learner:3: score '1x' is not an integer" \
  -- replay --learner atoi.learner
bad "2^31 - 1 bootstrap resamples" error "--resamples is 2147483647, expected at most 1000000" \
  --same s.db -- stats s.db --resamples 2147483647
bad "ten million and one simulated games" usage "--games" -- simulate --games 10000001
bad "more games for evaluate than it keeps" usage "--episodes" -- evaluate --policy "$P" --episodes 10000001
bad "more episodes for gaps than it keeps" usage "--episodes" -- gaps --acting-policy "$P" --episodes 20001
# not errors, but said plainly: a step limit is not a game over, and a run too short to time
# gets no speed
"$ltt" watch --policy "$P" --max-steps 3 --speed 0 >watch.out 2>&1
if grep -q "game over" watch.out || ! grep -q "stopped at the step limit" watch.out; then
  failures=$((failures + 1)); echo "FAIL  watch --max-steps 3 does not say it stopped at the limit"
  tail -n 1 watch.out | sed 's/^/    /'
fi
# a learner recording that goes on after the game ended (BLINKY catches Pac-Man on step 0) is
# stopped there, not stepped on
caught="${initial/1292,0,40,NEUTRAL/977,0,0,RIGHT}"
printf '# alg=sarsa features=custom\nEPISODE 0 START %s\n%s\n%s\nEPISODE 0 END\n' "$caught" \
  'STEP 0 choice=LEFT taken=LEFT score=0 pac=977' 'STEP 1 choice=LEFT taken=LEFT score=0 pac=976' \
  >after-end.learner
"$ltt" replay --learner after-end.learner >replay.out 2>&1
rc=$?
if [ "$rc" -ne 4 ] || ! grep -q "after-end.learner:4: the recording goes on after the game ended" replay.out; then
  failures=$((failures + 1)); echo "FAIL  replay --learner steps on after the game ended (exit $rc)"
  head -n 3 replay.out | sed 's/^/    /'
fi
"$ltt" simulate --games 1 >simulate.out 2>&1
if ! grep -q "too short to time" simulate.out; then
  failures=$((failures + 1)); echo "FAIL  simulate --games 1 claims a speed"
  grep speed simulate.out | sed 's/^/    /'
fi

# --- one number grammar, strict files, files against their domain --------------------------
sed 's/^74.170623960915663$/0x1p3/' "$P" >hex-weight.policy
sed 's/^rho 0$/rho 0\nalpha 0.5/' "$P" >dup-key.policy
sed 's/^74.170623960915663$/1e308/' "$P" >huge-weight.policy
sed 's/^horizon 2$/horizon 2\nbudget 5/' good.teacher >dup-key.teacher
sed 's/^bias .*$/bias 1e308/' good.teacher >huge-bias.teacher
"$ltt" train --domain mountain-car --episodes 1 --out mc.policy >/dev/null ||
  { echo "fixture: mountain-car train failed"; exit 1; }
"$ltt" train-teacher --domain gridworld --teacher qteach-off --acting-policy gw.policy --sessions 1 \
  --horizon 2 --budget 10 --out gw.teacher >/dev/null || { echo "fixture: gridworld teacher failed"; exit 1; }
sed -e "s|nan.policy|gw.policy|" nan-acting.toml >gw-acting.toml
sed -e "s|nan.policy|mc.policy|" -e 's/"early"/"none"/' nan-acting.toml >mc-acting.toml
bad "a hex policy weight" error "hex-weight.policy:15: weight 1 '0x1p3' is not a number" -- \
  evaluate --policy hex-weight.policy --episodes 1
bad "a teacher spec with a trailing comma" error "teacher 'importance:t=1,': an empty parameter" -- \
  teach --teacher importance:t=1, --acting-policy "$P" --episodes 1
bad "a teacher spec with nothing after ':'" error "teacher 'importance:': nothing after ':'" -- \
  teach --teacher importance: --acting-policy "$P" --episodes 1
bad "a hex teacher parameter" error "t=0x1p3: expected a number in" -- \
  teach --teacher importance:t=0x1p3 --acting-policy "$P" --episodes 1
bad "a teacher parameter with a space" error "t= 5: expected a number in" -- \
  teach --teacher "importance:t= 5" --acting-policy "$P" --episodes 1
bad "a teacher parameter of inf" error "t=inf: expected a number in" -- \
  teach --teacher importance:t=inf --acting-policy "$P" --episodes 1
bad "a domain spec with nothing after ':'" usage "domain 'gridworld:': nothing after ':'" --absent x.policy -- \
  train --domain gridworld: --episodes 1 --out x.policy
bad "a hex student parameter" error "alpha=0x1p-3: expected a decimal number" -- \
  teach --student sarsa:custom:alpha=0x1p-3 --episodes 1
bad "a student spec with a trailing comma" error "an empty parameter" -- \
  teach --student sarsa:custom:alpha=0.1, --episodes 1
bad "a hex gaps threshold" error "--over '0x10': '0x10' is not a number" -- \
  gaps --acting-policy "$P" --over 0x10 --episodes 1
bad "a policy key given twice" error "dup-key.policy:10: 'alpha' given twice (first on line 4)" -- \
  evaluate --policy dup-key.policy --episodes 1
bad "a policy weight of 1e308" error "huge-weight.policy:15: weight 1 '1e308' is out of range" -- \
  evaluate --policy huge-weight.policy --episodes 1
bad "a policy weight of 1e308 for inspect" error "huge-weight.policy:15" -- \
  inspect --state "$initial" --policy huge-weight.policy
bad "a teacher file key given twice" error "dup-key.teacher:" -- \
  teach --teacher qteach-off:policy=dup-key.teacher --acting-policy "$P" --episodes 1
bad "a teacher file bias of 1e308" error "huge-bias.teacher:" -- \
  teach --teacher qteach-off:policy=huge-bias.teacher --acting-policy "$P" --episodes 1
bad "a hex flag value" usage "'0x10': expected a whole number" -- teach --budget 0x10 --episodes 1
bad "a count in exponent form" usage "1e3" -- simulate --games 1e3
bad "a hex number of games" usage "'0x10': expected a whole number" -- simulate --games 0x10
bad "a flag value of nan" usage "'nan' is not finite" -- watch --policy "$P" --speed nan --max-steps 1
bad "a mountain-car policy for inspect" error "mc.policy: a policy for mountain-car" -- \
  inspect --state "$initial" --policy mc.policy
bad "a gridworld policy for inspect" error "gw.policy: a policy for gridworld" -- \
  inspect --state "$initial" --policy gw.policy
bad "a gridworld policy for watch" error "gw.policy: a policy for gridworld" -- \
  watch --policy gw.policy --max-steps 1
bad "a gridworld acting policy for watch" error "gw.policy: a policy for gridworld" -- \
  watch --policy "$P" --teacher early --acting-policy gw.policy --max-steps 1
bad "a gridworld teacher for watch" error "gw.teacher: a teacher trained on gridworld" -- \
  watch --policy "$P" --teacher qteach-off:policy=gw.teacher --acting-policy "$P" --max-steps 1
bad "a gridworld acting policy for gaps of its own games" error "gw.policy: a policy for gridworld" -- \
  gaps --acting-policy gw.policy --student self --episodes 1
bad "a gridworld teacher with a Pac-Man acting policy" error "gw.teacher: a teacher trained on gridworld" -- \
  teach --teacher qteach-off:policy=gw.teacher --acting-policy "$P" --episodes 1
bad "a gridworld agent for play" error "gw.policy: a policy for gridworld" -- \
  play --policy gw.policy --port 0
bad "a mountain-car acting policy for play" error "mc.policy: a policy for mountain-car" -- \
  play --teacher early --acting-policy mc.policy --port 0
bad "a gridworld teacher for play" error "gw.teacher: a teacher trained on gridworld" -- \
  play --teacher qteach-off:policy=gw.teacher --acting-policy "$P" --port 0
bad "an [[acting]] file of another domain, dry run" error "gw-acting.toml:5: acting[0].file: gw.policy: a policy for gridworld" -- \
  run gw-acting.toml --dry-run
bad "an [[acting]] file of another domain" error "gw.policy: a policy for gridworld" --absent e.db -- \
  run gw-acting.toml --store e.db
bad "an [[acting]] file of another domain, unused by any teacher" error "mc.policy: a policy for mountain-car" \
  -- run mc-acting.toml --dry-run

# --- output paths -------------------------------------------------------------------------------
bad "policy under a regular file" error "regular-file/x.policy" --absent regular-file/x.policy -- \
  train --episodes 1 --out regular-file/x.policy
bad "policy in a missing folder" error "no-such-dir/x.policy" --absent no-such-dir -- \
  train --episodes 1 --out no-such-dir/x.policy
bad "curve under a regular file" error "regular-file/curve.csv" --absent x.policy \
  --absent regular-file/curve.csv -- train --episodes 1 --out x.policy --curve regular-file/curve.csv
bad "teacher under a regular file" error "regular-file/x.teacher" --absent regular-file/x.teacher -- \
  train-teacher --acting-policy "$P" --sessions 1 --out regular-file/x.teacher
bad "teach curve under a regular file" error "regular-file/curve.csv" --absent regular-file/curve.csv -- \
  teach --episodes 1 --curve regular-file/curve.csv
bad "policy over a FIFO" error "out.fifo: cannot write policy file: it is a FIFO" -- \
  train --episodes 1 --out out.fifo
bad "policy over a symbolic link" error "out.link: cannot write policy file: it is a symbolic link" \
  --same link-target -- train --episodes 1 --out out.link
bad "curve over a FIFO" error "out.fifo: cannot write curve file: it is a FIFO" --absent x.policy -- \
  train --episodes 1 --out x.policy --curve out.fifo
bad "teacher over a FIFO" error "out.fifo: cannot write teacher file: it is a FIFO" -- \
  train-teacher --acting-policy "$P" --sessions 1 --out out.fifo
bad "teacher over a symbolic link" error "out.link: cannot write teacher file: it is a symbolic link" \
  --same link-target -- train-teacher --acting-policy "$P" --sessions 1 --out out.link
bad "teach curve over a symbolic link" error "out.link: cannot write curve file: it is a symbolic link" \
  --same link-target -- teach --episodes 1 --curve out.link
bad "help to a full stdout" error "cannot write the output to stdout" --stdout /dev/full -- --help

# outputs that were refused are still what they were
[ -p out.fifo ] || { failures=$((failures + 1)); echo "FAIL  out.fifo is no longer a FIFO"; }
for l in out.link report-link/report.md csv-link/trials.csv; do
  [ -L "$l" ] || { failures=$((failures + 1)); echo "FAIL  $l is no longer a symbolic link"; }
done
# and a merge that succeeds leaves a file named like its old temporary alone
"$ltt" merge k.db s.db >/dev/null || { failures=$((failures + 1)); echo "FAIL  merge k.db s.db failed"; }
[ "$(cat k.db.tmp 2>/dev/null)" = notes ] ||
  { failures=$((failures + 1)); echo "FAIL  merge removed or changed k.db.tmp"; }

# --- stores in use, corrupt stores, read-only stores (store hardening) ---------------------------
store_fail() { failures=$((failures + 1)); echo "FAIL  $*"; }
# A process holding the store locks, as a running `ltt run` does: the lock file beside the store,
# flock'ed and holding the holder's pid. The holder is SIGKILLed later, leaving its lock file.
cp s.db held.db
( exec 8>m-held.db.lock 9>held.db.lock; flock -n 8 && flock -n 9 || exit 1
  echo "$BASHPID" >&8; echo "$BASHPID" >&9; exec sleep 600 ) &
holder=$!
for _ in $(seq 50); do [ -s held.db.lock ] && [ -s m-held.db.lock ] && break; sleep 0.1; done
bad "run of a store another process writes" error "held.db: store is in use by another ltt process (pid $holder)" \
  --same held.db -- run exp.toml --store held.db -j 1
bad "merge to an output another process writes" error "m-held.db: store is in use by another ltt process" \
  --absent m-held.db -- merge m-held.db s.db
"$ltt" stats held.db >/dev/null 2>&1 || store_fail "stats of a store another process writes"
"$ltt" export held.db --csv held-csv >/dev/null 2>&1 || store_fail "export of a store another process writes"
{ kill -KILL "$holder"; wait "$holder"; } 2>/dev/null
[ -e held.db.lock ] || store_fail "fixture: the killed holder's lock file is gone"
"$ltt" run exp.toml --store held.db -j 1 2>&1 | grep -q "1 already stored, 0 run" ||
  store_fail "run after the holder was killed: its lock was not released"
[ -e held.db.lock ] && store_fail "run left held.db.lock behind"
# A bit flipped in the page type of the episodes table's root page (page 6: the tables are made
# in one fixed order), which a resumed run, asking only which trials are stored, never reads.
cp s.db corrupt.db
page_type=$(od -An -tx1 -j $((5 * 4096)) -N1 corrupt.db | tr -d ' ')
case "$page_type" in 02 | 05 | 0a | 0d) ;; *) store_fail "fixture: page 6 of corrupt.db is no b-tree page ($page_type)" ;; esac
printf "\\x$(printf %02x $((0x$page_type ^ 0x40)))" | dd of=corrupt.db bs=1 seek=$((5 * 4096)) conv=notrunc 2>/dev/null
bad "run of a corrupt store" error "corrupt.db: corrupt store" --same corrupt.db -- \
  run exp.toml --store corrupt.db -j 1
bad "stats of a corrupt store" error "corrupt.db: corrupt store" --same corrupt.db -- stats corrupt.db
# Domains: names, parameters and views are the registry's; the error names the allowed ones
bad "an unknown --domain, with the nearest name" usage "did you mean 'mountain-car'?" -- \
  train --domain mountian-car --out never.policy
bad "a domain parameter out of range" usage "tiling_seed=-3: expected a whole number in 0..1e+15" -- \
  train --domain mountain-car:tiling_seed=-3 --out never.policy
bad "an unknown domain parameter" usage "unknown parameter 'slipp' (expected slip); did you mean 'slip'?" -- \
  teach --domain gridworld:slipp=0.2
bad "a view the domain does not have" error "--features custom: mountain-car has no such view" \
  --absent never.policy -- train --domain mountain-car --features custom --out never.policy
bad "a student view the domain does not have" error "features 'depth': expected table or coords (the views of gridworld)" -- \
  teach --domain gridworld --student sarsa:depth --episodes 1
bad "a Pac-Man policy taught on Mountain Car" error "a policy for pacman, not for --domain mountain-car" -- \
  teach --domain mountain-car --teacher early --acting-policy "$P" --episodes 1
sed 's/^seed = 1$/seed = 1\ndomain = "chess"/' exp.toml >domain-chess.toml
bad "an experiment on an unknown domain" error "domain-chess.toml:4: experiment.domain: domain 'chess': unknown domain 'chess' (expected one of pacman, mountain-car or gridworld)" \
  --absent domain-chess.db -- run domain-chess.toml --store domain-chess.db
sed 's/^seed = 1$/seed = 1\ndomain = "gridworld"\nrules = "paper"/' exp.toml >domain-rules.toml
bad "Pac-Man's rules on another domain" error "experiment.rules: game rules are Pac-Man's; domain 'gridworld' has none" \
  --absent domain-rules.db -- run domain-rules.toml --store domain-rules.db
bad "an unknown teacher, with the nearest name" error "did you mean 'ask-uncertain'?" -- \
  teach --teacher ask-uncertian --episodes 1

# Readers leave nothing beside a store they read, and read one in a folder they cannot write to
# (as root, for whom permissions do not count, as "nobody" through setpriv when it is there).
cp s.db rest.db
"$ltt" stats rest.db >/dev/null && "$ltt" export rest.db --csv rest-csv >/dev/null &&
  "$ltt" report rest.db --out rest-report --no-figures >/dev/null || store_fail "reading rest.db failed"
for f in rest.db-wal rest.db-shm rest.db.lock; do [ -e "$f" ] && store_fail "reading rest.db left $f"; done
reader=()
if [ "$(id -u)" -eq 0 ]; then
  command -v setpriv >/dev/null && reader=(setpriv --reuid=65534 --regid=65534 --clear-groups)
fi
if [ "$(id -u)" -ne 0 ] || [ "${#reader[@]}" -gt 0 ]; then
  mkdir ro && cp s.db ro/s.db && mkdir -p ro-out && chmod 777 ro-out && chmod 555 ro && chmod 755 "$work"
  "${reader[@]}" "$ltt" stats ro/s.db >/dev/null 2>"$work/.ro-stderr" ||
    store_fail "stats of a store in a read-only folder: $(head -n 1 "$work/.ro-stderr")"
  "${reader[@]}" "$ltt" export ro/s.db --csv ro-out/csv >/dev/null 2>"$work/.ro-stderr" ||
    store_fail "export of a store in a read-only folder: $(head -n 1 "$work/.ro-stderr")"
  "${reader[@]}" "$ltt" report ro/s.db --out ro-out/report --no-figures >/dev/null 2>"$work/.ro-stderr" ||
    store_fail "report of a store in a read-only folder: $(head -n 1 "$work/.ro-stderr")"
  # a report into a folder it may not write: a bad input naming the folder, not an internal error
  "${reader[@]}" "$ltt" report ro/s.db --out ro --no-figures >/dev/null 2>"$work/.ro-stderr"
  rc=$?
  { [ "$rc" -eq 2 ] && grep -q "^ltt: error: ro/data: cannot create the folder" "$work/.ro-stderr"; } ||
    store_fail "report into a read-only folder: exit $rc, $(head -n 1 "$work/.ro-stderr")"
  chmod 755 ro
else
  echo "skip  read-only folder: running as root without setpriv to become another user"
fi

# --- reliability: outputs that are inputs, non-regular inputs, locks, damaged stores, leftovers --
# (the defects these cases caught each exited 0, hung, or exited 3 before)
rel_fail() { failures=$((failures + 1)); echo "FAIL  $*"; }
have_matplotlib=false
/usr/bin/python3 -c 'import matplotlib' 2>/dev/null && have_matplotlib=true
echo "victim" >victim
mkdir -p plot-through-link report-through-link/figures
ln -s ../victim plot-through-link/curves_bad-inputs_default.png
ln -s ../../victim report-through-link/figures/curves_bad-inputs_default.png
if $have_matplotlib; then
  bad "plot of a figure over a symbolic link" error \
    "plot-through-link/curves_bad-inputs_default.png: cannot write figure: it is a symbolic link" \
    --same victim --same s.db -- plot s.db --out plot-through-link
  bad "report of a figure over a symbolic link" error \
    "figures/curves_bad-inputs_default.png: cannot write figure: it is a symbolic link" \
    --same victim --same s.db -- report s.db --out report-through-link
  [ -L plot-through-link/curves_bad-inputs_default.png ] || rel_fail "plot replaced its symbolic link"
else
  echo "skip  figures over symbolic links: no matplotlib"
fi
mkdir -p export-into-store report-into-store plot-into-store
cp s.db export-into-store/trials.csv
cp s.db report-into-store/report.md
cp s.db plot-into-store/figures.md
bad "export over its own store" error \
  "export-into-store/trials.csv: cannot write CSV file: it is the same file as the store" \
  --same export-into-store/trials.csv --absent export-into-store/curves.csv -- \
  export export-into-store/trials.csv --csv export-into-store
bad "report over its own store" error \
  "report-into-store/report.md: cannot write report: it is the same file as the store" \
  --same report-into-store/report.md -- report report-into-store/report.md --out report-into-store \
  --no-figures
bad "plot over its own store" error \
  "plot-into-store/figures.md: cannot write figure index: it is the same file as the input" \
  --same plot-into-store/figures.md -- plot plot-into-store/figures.md --out plot-into-store
[ -e report-into-store/plot_report.py ] && rel_fail "the refused report wrote plot_report.py"
bad "train with the curve over the policy" error \
  "same.policy: cannot write curve file: it is the same file as the policy file same.policy" \
  --absent same.policy -- train --episodes 1 --out same.policy --curve ./same.policy
cp "$P" acting-copy.policy
cp good.teacher teacher-copy.teacher
bad "train-teacher over its acting policy" error \
  "cannot write teacher file: it is the same file as the acting policy acting-copy.policy" \
  --same acting-copy.policy -- train-teacher --acting-policy acting-copy.policy --sessions 1 \
  --out ./acting-copy.policy
bad "teach with the curve over the acting policy" error \
  "cannot write curve file: it is the same file as the acting policy acting-copy.policy" \
  --same acting-copy.policy -- teach --teacher early --acting-policy acting-copy.policy \
  --episodes 1 --curve acting-copy.policy
bad "teach with the curve over the teacher file" error \
  "cannot write curve file: it is the same file as the teacher file teacher-copy.teacher" \
  --same teacher-copy.teacher -- teach --teacher qteach-off:policy=teacher-copy.teacher \
  --acting-policy "$P" --episodes 1 --curve teacher-copy.teacher
mkfifo in.fifo
bad "stats of a FIFO" error "in.fifo: cannot read store: it is a FIFO" -- stats in.fifo
bad "export of a FIFO" error "in.fifo: cannot read store: it is a FIFO" --absent fifo-csv -- \
  export in.fifo --csv fifo-csv
bad "merge of a FIFO" error "in.fifo: cannot read store: it is a FIFO" --absent fifo-m.db \
  --absent fifo-m.db.lock --same s.db -- merge fifo-m.db s.db in.fifo
bad "report of a FIFO" error "in.fifo: cannot read store: it is a FIFO" --absent fifo-report -- \
  report in.fifo --out fifo-report --no-figures
bad "a FIFO as the policy" error "in.fifo" -- evaluate --policy in.fifo --episodes 1
bad "run into /dev/null" error "/dev/null: cannot open store: it is a character device" \
  --absent /dev/null-journal -- run exp.toml --store /dev/null -j 1
# the lock is the store file's: through a symbolic link or a hard link it is the same store
cp s.db held2.db
ln -s held2.db held2-link.db
ln held2.db held2-hard.db
( exec 9<held2.db; flock -n 9 || exit 1; : >held2.ready; exec sleep 600 ) &
holder2=$!
for _ in $(seq 50); do [ -e held2.ready ] && break; sleep 0.1; done
bad "run of a held store through a symbolic link" error \
  "held2-link.db: store is in use by another ltt process" --same held2.db -- \
  run exp.toml --store held2-link.db -j 1
bad "run of a held store through a hard link" error \
  "held2-hard.db: store is in use by another ltt process" --same held2.db -- \
  run exp.toml --store held2-hard.db -j 1
bad "merge onto a held output" error "held2.db: store is in use by another ltt process" \
  --same held2.db -- merge held2.db s.db
{ kill -KILL "$holder2"; wait "$holder2"; } 2>/dev/null
# a user's file named like the old lock file is never written or removed
cp s.db notes.db
echo "my notes" >notes.db.lock
"$ltt" run exp.toml --store notes.db -j 1 >/dev/null 2>&1 || rel_fail "run of notes.db failed"
[ "$(cat notes.db.lock 2>/dev/null)" = "my notes" ] || rel_fail "run changed or removed notes.db.lock"
# stores cut short by one byte, or with a byte flipped in a trial's JSON, are refused by all
head -c -1 s.db >cut.db
for cmd in "stats cut.db" "export cut.db --csv cut-csv" "merge cut-m.db cut.db" \
  "run exp.toml --store cut.db -j 1"; do
  # shellcheck disable=SC2086
  bad "$cmd: a store cut short by a byte" error "cut.db: corrupt store" --same cut.db \
    --absent cut-csv --absent cut-m.db -- $cmd
done
/usr/bin/python3 - s.db flipped.db <<'PY'
import sys
data = bytearray(open(sys.argv[1], "rb").read())
at = data.find(b'{"')  # the first trial's summary: a JSON object
assert at >= 0
colon = data.index(b":", at)
data[colon] ^= 0x01  # ':' becomes ';'
open(sys.argv[2], "wb").write(bytes(data))
PY
for cmd in "stats flipped.db" "export flipped.db --csv flip-csv" "merge flip-m.db flipped.db" \
  "run exp.toml --store flipped.db -j 1"; do
  # shellcheck disable=SC2086
  bad "$cmd: a store with a byte flipped in a trial's JSON" error "flipped.db: corrupt store" \
    --same flipped.db --absent flip-csv --absent flip-m.db -- $cmd
done
# leftovers: a new store that could not be written goes again; a read-only command creates nothing
(
  ulimit -f 0
  exec "$ltt" run exp.toml --store full.db -j 1
) >full.out 2>&1
rc=$?
[ "$rc" -eq 2 ] || rel_fail "run on a full disk: exit $rc, expected 2 ($(head -n 1 full.out))"
for f in full.db full.db-journal full.db-wal full.db-shm; do
  [ -e "$f" ] && rel_fail "run on a full disk left $f"
done
cp s.db wal.db
/usr/bin/python3 -c 'import sqlite3, sys; c = sqlite3.connect(sys.argv[1]); c.execute("PRAGMA journal_mode=WAL"); c.close()' wal.db
[ -e wal.db-wal ] && rel_fail "fixture: wal.db-wal is there"
"$ltt" stats wal.db >/dev/null 2>&1 || rel_fail "stats of a WAL store without its -wal failed"
"$ltt" export wal.db --csv wal-csv >/dev/null 2>&1 || rel_fail "export of a WAL store without its -wal failed"
for f in wal.db-wal wal.db-shm; do [ -e "$f" ] && rel_fail "reading wal.db left $f"; done
# overlapping shards of separate runs differ in `seconds` only: they merge
"$ltt" run exp.toml --store again.db -j 1 >/dev/null 2>&1 || rel_fail "run of again.db failed"
"$ltt" merge overlap.db s.db again.db >/dev/null 2>&1 || rel_fail "merge of overlapping runs failed"
# names: a panel of 300 characters still gives figure files whose names fit
long_panel="$(printf 'p%.0s' $(seq 300))"
sed "s/^teacher = \"none\"$/teacher = \"none\"\npanel = \"$long_panel\"/" exp.toml >long-panel.toml
"$ltt" run long-panel.toml --store long-panel.db -j 1 >/dev/null 2>&1 || rel_fail "run of long-panel.toml failed"
if $have_matplotlib; then
  "$ltt" plot long-panel.db --out long-plot >long-plot.out 2>&1 ||
    rel_fail "plot of a 300-character panel: $(tail -n 1 long-plot.out)"
  "$ltt" report long-panel.db --out long-report >long-report.out 2>&1 ||
    rel_fail "report of a 300-character panel: $(tail -n 1 long-report.out)"
fi
# the environment's errors are bad inputs, not internal errors
bad "report where a file is the folder" error "regular-file" --same regular-file --same s.db -- \
  report s.db --out regular-file --no-figures
mkdir -p data-file-report && : >data-file-report/data
bad "report whose data folder is a file" error "data-file-report/data: cannot create the folder" \
  --same s.db -- report s.db --out data-file-report --no-figures
mkdir -p data-file-plot && : >data-file-plot/data
bad "plot whose data folder is a file" error "data-file-plot/data: cannot create the folder" \
  --same s.db -- plot s.db --out data-file-plot
if $have_matplotlib; then
  mkdir -p figures-file-report && : >figures-file-report/figures
  bad "report whose figures folder is a file" error "figures-file-report/figures" \
    --same s.db -- report s.db --out figures-file-report
fi
{
  printf '[experiment]\nname = "huge"\ntrials = 100000\n'
  for a in $(seq 300); do printf '[[arm]]\nname = "a%s"\n' "$a"; done
} >huge-plan.toml
bad "an experiment of 30 million jobs" error "huge-plan.toml: 30000000 jobs" -- \
  run huge-plan.toml --dry-run

if [ "$failures" -gt 0 ]; then
  echo "$failures of $count bad inputs handled badly"
  exit 1
fi
echo "$count bad inputs checked"

#!/usr/bin/env bash
# ltt plot on a tiny experiment of two panels (a few trials of a few episodes) and on a
# train --curve file: every figure exists in every format asked for and is a real PNG, PDF
# or SVG; and ltt report on that store (not one of the paper's) is titled by the
# experiment's name, has a section per panel, no paper claims, and links figures that exist.
set -euo pipefail
ltt="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
cat >tiny.toml <<'TOML'
[experiment]
name = "tiny-plot"
seed = 3
trials = 3

[protocol]
episodes = 4
eval_every = 2
eval_games = 2

[[acting]]
name = "q"
episodes = 3
eval_games = 2

[[arm]]
name = "none"
student = "sarsa:custom"

[[arm]]
name = "early"
student = "sarsa:custom"
teacher = "early"
acting = "q"
budget = 30

[[arm]]
name = "other/none"
panel = "other"
student = "sarsa:depth"

[[arm]]
name = "other/every"
panel = "other"
student = "sarsa:depth"
teacher = "every:n=2"
acting = "q"
budget = 30
TOML
"$ltt" run tiny.toml --store tiny.db -j 2 >run.log 2>&1 || { cat run.log; exit 1; }

fail() { echo "$*"; cat plots/data/figures.log 2>/dev/null || true; exit 1; }
check_signature() {  # FILE: non-empty and starting as its extension says
  local f="$1"
  [ -s "$f" ] || fail "missing or empty: $f"
  case "$f" in
    *.png) [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$f: not a PNG" ;;
    *.pdf) [ "$(head -c 4 "$f")" = "%PDF" ] || fail "$f: not a PDF" ;;
    *.svg) head -c 100 "$f" | grep -Eq '^(<\?xml|<svg)' || fail "$f: not an SVG" ;;
  esac
}

"$ltt" plot tiny.db --format png,pdf,svg --out plots >plot.log 2>&1 || { cat plot.log; fail "plot failed"; }
for stem in tiny-plot_default tiny-plot_other; do
  for kind in curves budget scores aggregate poi profile; do
    for ext in png pdf svg; do check_signature "plots/${kind}_${stem}.${ext}"; done
  done
done
grep -q "band: 95% CI of the mean over 3 trials" plots/figures.md || fail "figures.md: no band in the captions"
# --format repeated: just those formats
"$ltt" plot tiny.db --format svg --format pdf --out plots2 >/dev/null 2>&1 || fail "repeated --format failed"
check_signature plots2/curves_tiny-plot_default.svg
check_signature plots2/curves_tiny-plot_default.pdf
[ ! -e plots2/curves_tiny-plot_default.png ] || fail "a PNG that was not asked for"

# a learning curve of ltt train
"$ltt" train --episodes 20 --seed 1 --out x.policy --curve train.csv >/dev/null
"$ltt" plot train.csv --out curveplots >curve.log 2>&1 || { cat curve.log; fail "plot of a curve file failed"; }
check_signature curveplots/curves_curves.png
grep -q "one SD" curveplots/figures.md || fail "curve figure caption does not say what the band is"

# the report of an experiment that is not the paper's
"$ltt" report tiny.db --out rep >report.log 2>&1 || { cat report.log; fail "report failed"; }
md=rep/report.md
[ "$(head -n 1 "$md")" = '# Experiment "tiny-plot"' ] || fail "report title: $(head -n 1 "$md")"
grep -q '^### Panel "default"' "$md" || fail "no section for panel default"
grep -q '^### Panel "other"' "$md" || fail "no section for panel other"
grep -q '| arm | panel | n | failed | mean | sd | cv | 95% CI | IQM | IQM 95% CI | AUC |' "$md" ||
  fail "no ltt stats table"
grep -q '| first | second | pairs | diff |' "$md" || fail "no comparison table"
if grep -Eqi 'paper claims|claims tested|reproduction of|## Claims' "$md" report.log; then
  fail "a report of another experiment speaks of the paper's claims"
fi
links=$(grep -o '](figures/[^)]*)' "$md" | sed 's/^](//; s/)$//')
[ "$(echo "$links" | wc -l)" -ge 12 ] || fail "fewer than 12 figures linked: $links"
for f in $links; do check_signature "rep/$f"; done
# an experiment without evaluation games (scored on its training episodes) has no curves:
# its report says so instead of failing on the missing AUC
sed -e 's/^name = "tiny-plot"/name = "tiny-no-eval"/' -e 's/^eval_every = 2/eval_every = 0/' \
  tiny.toml >no-eval.toml
"$ltt" run no-eval.toml --store no-eval.db -j 2 >/dev/null 2>&1 || fail "run without evaluation"
"$ltt" report no-eval.db --out rep2 >report2.log 2>&1 ||
  { cat report2.log; fail "report of a store without curves failed"; }
grep -q "no evaluation games: the mean score of its 4 training episodes" rep2/report.md ||
  fail "the report of a store without curves does not say what its score is"
echo "plot and report of a tiny experiment: ok"

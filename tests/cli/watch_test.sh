#!/usr/bin/env bash
# ltt watch shows each legal move's Q at every step; with a teacher it marks the advised steps
# and counts the budget down; colour only on a terminal (through script(1)) without NO_COLOR.
set -euo pipefail
ltt="$1"
policy="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "$*"; exit 1; }
watch=(watch --policy "$policy" --max-steps 6 --speed 0)
"$ltt" "${watch[@]}" >plain.txt
[ "$(grep -c '^Q  ' plain.txt)" -eq 6 ] || fail "not one Q line per step"
grep -q '^Q  [A-Z]* -\?[0-9.]*' plain.txt || fail "Q line without move and value"
grep -q 'budget left' plain.txt && fail "budget shown without a teacher"
"$ltt" "${watch[@]}" --teacher every:n=2 --acting-policy "$policy" --budget 2 >taught.txt
[ "$(grep -c 'ADVISED' taught.txt)" -eq 2 ] || fail "expected 2 advised steps of a budget of 2"
grep -q 'step 0 .*ADVISED.*budget left 1 of 2' taught.txt || fail "step 0 not advised"
grep -q 'step 5 .*budget left 0 of 2' taught.txt || fail "the budget did not run out"
grep -q '2 steps advised, budget left 0 of 2' taught.txt || fail "no advice summary"
if grep -q $'\033' plain.txt taught.txt; then fail "escape codes in a file"; fi
if command -v script >/dev/null; then
  cmd="$(printf '%q ' "$ltt" "${watch[@]}" --teacher every:n=2 --acting-policy "$policy" --budget 2)"
  env -u NO_COLOR script -qec "$cmd" /dev/null >tty.txt
  grep -q $'\033\\[1;33mADVISED' tty.txt || fail "no colour on a terminal"
  NO_COLOR=1 script -qec "$cmd" /dev/null >nocolor.txt
  grep -q 'ADVISED' nocolor.txt || fail "no advice on a terminal with NO_COLOR"
  if grep -q $'\033\\[1;3' nocolor.txt; then fail "colour despite NO_COLOR"; fi
else
  echo "skip  colour on a terminal: no script(1)"
fi
echo "watch: Q per move, advised steps and budget ok"

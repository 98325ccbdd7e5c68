#!/usr/bin/env bash
# The golden-playthrough check itself (scripts/playthroughs.sh) on a copy of tests/golden/:
# a registered domain without a golden file fails and names the command that writes it, a
# changed line fails, a file of a domain that is not registered fails, and `write` makes a
# missing file that `check` then accepts.
set -uo pipefail
ltt="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
check="$root/scripts/playthroughs.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
fresh() { rm -rf "$work/golden" && mkdir "$work/golden" && cp "$root"/tests/golden/*.txt "$work/golden/"; }
# edit NAME SED_SCRIPT: changes the copy of NAME, and stops the test if the edit changed nothing
edit() {
  sed -i "$2" "$work/golden/$1"
  if cmp -s "$work/golden/$1" "$root/tests/golden/$1"; then
    echo "FAIL: the edit '$2' did not change $1"
    exit 1
  fi
}

fresh
"$check" check "$ltt" "$work/golden" >"$work/out" 2>&1 || fail "the unchanged copy fails: $(cat "$work/out")"

fresh
rm "$work/golden/gridworld-random-seed-3.txt"
if "$check" check "$ltt" "$work/golden" >"$work/out" 2>&1; then
  fail "a missing gridworld file passes"
elif ! grep -qF "ltt playthrough --domain gridworld --seed 3 --episodes 1 --out tests/golden/gridworld-random-seed-3.txt" "$work/out"; then
  fail "the missing file's failure does not name the command that writes it: $(cat "$work/out")"
fi
"$check" write "$ltt" "$work/golden" >/dev/null 2>&1 || fail "write fails"
[ -f "$work/golden/gridworld-random-seed-3.txt" ] || fail "write does not make the missing file"
"$check" check "$ltt" "$work/golden" >"$work/out" 2>&1 || fail "check fails after write: $(cat "$work/out")"

fresh
edit mountain-car-random-seed-3.txt '5s/ -1$/ -2/'
if "$check" check "$ltt" "$work/golden" >"$work/out" 2>&1; then
  fail "a changed mountain-car reward passes"
elif ! grep -qF "the mountain-car playthrough (1 episode(s)) differs" "$work/out"; then
  fail "the changed file's failure does not name it: $(cat "$work/out")"
fi

fresh
edit pacman-random-legal-seed-3.txt '2s/^0 0 /0 7 /'
"$check" check "$ltt" "$work/golden" >"$work/out" 2>&1 && fail "a changed Pac-Man state dump passes"

fresh
edit pacman-random-seed-3.txt '3s/ | 1,3 | 1 0$/ | 1,3 | 3 0/'
"$check" check "$ltt" "$work/golden" >"$work/out" 2>&1 && fail "a changed Pac-Man playthrough action passes"

fresh
cp "$work/golden/gridworld-random-seed-3.txt" "$work/golden/cliffworld-random-seed-3.txt"
if "$check" check "$ltt" "$work/golden" >"$work/out" 2>&1; then
  fail "the playthrough of an unregistered domain passes"
elif ! grep -q "cliffworld, which is not registered" "$work/out"; then
  fail "the stale file's failure does not name it: $(cat "$work/out")"
fi

[ "$failures" -eq 0 ] || exit 1
echo "ok: the playthrough check fails on a missing, changed or stale golden file"

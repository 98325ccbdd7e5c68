#!/usr/bin/env bash
# `cmake --install` into a fresh prefix gives an ltt callable by name, with the shipped data
# beside it: CMAKE ($1), the build folder ($2), the project version ($3).
set -uo pipefail
cmake="$1" build="$2" version="$3"
prefix="$(mktemp -d)"
trap 'rm -rf "$prefix"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$cmake" --install "$build" --prefix "$prefix" >"$prefix/install.log" 2>&1 ||
  { cat "$prefix/install.log"; fail "cmake --install failed"; }
[ -x "$prefix/bin/ltt" ] || fail "no bin/ltt in the prefix"
[ -s "$prefix/share/ltt/policies/paper-acting-custom-q.policy" ] || fail "no shipped acting policy"
[ -s "$prefix/share/ltt/policies/acting-custom-q.policy" ] || fail "no trained acting policy"
out="$(PATH="$prefix/bin:$PATH" ltt --version)" || fail "ltt --version failed"
[[ "$out" == "ltt $version (commit "*")" ]] || fail "ltt --version printed '$out'"
PATH="$prefix/bin:$PATH" ltt evaluate --policy "$prefix/share/ltt/policies/paper-acting-custom-q.policy" \
  --episodes 1 >/dev/null || fail "the installed ltt cannot play with the installed policy"
# the figure script is compiled in: the installed ltt draws away from any source or build tree
(cd "$prefix" && PATH="$prefix/bin:$PATH" ltt train --episodes 10 --seed 1 --out p.policy \
  --curve c.csv >/dev/null && PATH="$prefix/bin:$PATH" ltt plot c.csv --out figs >/dev/null) ||
  fail "the installed ltt cannot plot a curve"
[ -s "$prefix/figs/curves_curves.png" ] || fail "the installed ltt plot wrote no figure"
echo "installed: $out"

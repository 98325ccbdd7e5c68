#!/usr/bin/env bash
# ltt list --domains: the registered domains' names, one a line and nothing else, as many as
# LTT_DOMAINS lists; each is a name the --domain option takes and that `ltt list` describes.
set -uo pipefail
ltt="$1"
expected_count="$2"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
names="$("$ltt" list --domains)" || { echo "FAIL: ltt list --domains failed"; exit 1; }
table="$("$ltt" list)" || { echo "FAIL: ltt list failed"; exit 1; }
count="$(grep -c . <<<"$names")"
[ "$count" -eq "$expected_count" ] ||
  fail "ltt list --domains printed $count names, LTT_DOMAINS has $expected_count: $names"
for required in pacman mountain-car gridworld; do
  grep -qxF "$required" <<<"$names" || fail "$required is not listed"
done
while read -r name; do
  [[ "$name" =~ ^[a-z][a-z0-9-]*$ ]] || fail "'$name' is not a bare domain name"
  grep -qF "$name" <<<"$table" || fail "ltt list does not describe $name"
  "$ltt" playthrough --domain "$name" --seed 1 >/dev/null ||
    fail "--domain does not take the listed name $name"
done <<<"$names"
[ "$(sort -u <<<"$names" | grep -c .)" -eq "$count" ] || fail "a name is listed twice"
[ "$failures" -eq 0 ] || exit 1
echo "ok: $count domains, one a line"

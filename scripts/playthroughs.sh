#!/usr/bin/env bash
# The golden playthroughs of tests/golden/: one file per registered domain (the domains
# `ltt list --domains` prints), written by `ltt playthrough`, plus Pac-Man's richer
# `simulate --dump-states` game. Any change to a domain's rules or random streams changes
# some line of its file.
#   scripts/playthroughs.sh check LTT [GOLDEN_DIR]   every file as LTT writes it now, byte for byte
#   scripts/playthroughs.sh write LTT [GOLDEN_DIR]   rewrites them (scripts/regenerate-playthroughs.sh)
# A domain's file is GOLDEN_DIR/DOMAIN-random-seed-3.txt. The number of episodes it holds is
# read from the file itself (its "# episode K ended" lines), so a domain can record more than
# one short episode; a new domain's file is written with one.
set -uo pipefail
mode="${1:-}"
ltt="${2:-}"
root="$(cd "$(dirname "$0")/.." && pwd)"
golden="${3:-$root/tests/golden}"
if [ "$mode" != check ] && [ "$mode" != write ] || [ -z "$ltt" ]; then
  echo "usage: scripts/playthroughs.sh check|write LTT [GOLDEN_DIR]" >&2
  exit 2
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# compare NAME NEW: the golden file NAME against the freshly written NEW, or replace it
settle() {
  local name="$1" new="$2" what="$3"
  if [ "$mode" = write ]; then
    cp "$new" "$golden/$name" && echo "wrote tests/golden/$name ($what)"
  elif ! cmp -s "$golden/$name" "$new"; then
    fail "$what differs from tests/golden/$name (first differences below); if the change is"
    echo "      meant, run scripts/regenerate-playthroughs.sh and review the diff"
    diff "$golden/$name" "$new" | head -n 6
  else
    echo "ok: $what, $(grep -vc '^#' "$new") decisions as recorded"
  fi
}

# Pac-Man's game of uniformly random legal moves, every decision's full state string
pacman_dump=pacman-random-legal-seed-3.txt
if "$ltt" simulate --games 1 --pacman random-legal --seed 3 --dump-states "$work/$pacman_dump" \
  >/dev/null; then
  settle "$pacman_dump" "$work/$pacman_dump" "pacman simulate --dump-states"
else
  fail "ltt simulate --games 1 --pacman random-legal --seed 3 --dump-states failed"
fi

if ! domains="$("$ltt" list --domains)" || [ -z "$domains" ]; then
  fail "ltt list --domains printed no domains"
  exit 1
fi
while read -r domain; do
  name="$domain-random-seed-3.txt"
  episodes=1
  if [ -f "$golden/$name" ]; then
    episodes="$(grep -Ec '^# episode [0-9]+ ended' "$golden/$name")"
  elif [ "$mode" = check ]; then
    fail "domain $domain has no golden playthrough; write it with"
    echo "      ltt playthrough --domain $domain --seed 3 --episodes 1 --out tests/golden/$name"
    echo "      (or scripts/regenerate-playthroughs.sh) and review it"
    continue
  fi
  if [ "$episodes" -lt 1 ]; then
    fail "tests/golden/$name records no finished episode (no '# episode K ended' line)"
    continue
  fi
  if "$ltt" playthrough --domain "$domain" --seed 3 --episodes "$episodes" --out "$work/$name"; then
    settle "$name" "$work/$name" "the $domain playthrough ($episodes episode(s))"
  else
    fail "ltt playthrough --domain $domain --seed 3 --episodes $episodes failed"
  fi
done <<<"$domains"

# a golden playthrough of a domain that is no longer registered is stale
for file in "$golden"/*-random-seed-3.txt; do
  [ -e "$file" ] || continue
  domain="$(basename "$file" -random-seed-3.txt)"
  grep -qxF "$domain" <<<"$domains" ||
    fail "tests/golden/$(basename "$file") is the playthrough of $domain, which is not registered"
done

if [ "$failures" -gt 0 ]; then
  echo "$failures playthrough check(s) failed"
  exit 1
fi

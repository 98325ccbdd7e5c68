#!/usr/bin/env bash
# Every shipped experiment file validates at every scale it defines (and at full scale).
set -euo pipefail
ltt="$1"
dir="$2"
for f in "$dir"/*.toml; do
  "$ltt" run "$f" --dry-run >/dev/null
  for scale in $(grep -oE '^\[scale\.[a-z]+\]' "$f" | sed -E 's/\[scale\.([a-z]+)\]/\1/'); do
    "$ltt" run "$f" --scale "$scale" --dry-run >/dev/null
  done
  echo "ok $f"
done

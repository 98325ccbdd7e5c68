#!/usr/bin/env bash
# Compares two ltt binaries on `ltt bench` workloads, alternating them so that a change in the
# machine's load falls on both alike, and prints a Markdown table of the medians.
#   scripts/bench-compare.sh BASELINE NEW [--runs N] [--seconds S] [WORKLOAD...]
# Defaults: 3 runs of each binary per workload, 2 seconds each, the Pac-Man workloads of
# docs/performance.md. Both binaries must print JSON with cpu_ns_per_step (ltt bench --json).
set -euo pipefail
if [ "$#" -lt 2 ]; then
  echo "usage: scripts/bench-compare.sh BASELINE NEW [--runs N] [--seconds S] [WORKLOAD...]" >&2
  exit 1
fi
base="$1" new="$2"
shift 2
runs=3 seconds=2 workloads=()
while [ "$#" -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    *) workloads+=("$1"); shift ;;
  esac
done
[ "${#workloads[@]}" -gt 0 ] || workloads=(engine sarsa-depth sarsa-custom eval-custom teach-custom)
results="$(mktemp)"
trap 'rm -f "$results"' EXIT
for w in "${workloads[@]}"; do
  for ((i = 0; i < runs; ++i)); do
    for which in base new; do
      bin="$base"
      [ "$which" = new ] && bin="$new"
      echo "$which $("$bin" bench "$w" --seconds "$seconds" --json | tr -d '\n')" >>"$results"
    done
  done
done
/usr/bin/python3 - "$results" "$runs" <<'PY'
import json, statistics, sys
rows = {}
for line in open(sys.argv[1]):
    which, text = line.split(" ", 1)
    w = json.loads(text)["workloads"][0]
    rows.setdefault(w["name"], {"base": [], "new": []})[which].append(w)
print(f"Medians of {sys.argv[2]} alternating runs per binary.\n")
print("| workload | baseline steps/s | baseline ns/step | new steps/s | new ns/step "
      "| speed-up | baseline CPU ns/step | new CPU ns/step | CPU speed-up |")
print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
for name, r in rows.items():
    med = lambda which, key: statistics.median(x[key] for x in r[which])
    bs, ns = med("base", "steps_per_second"), med("new", "steps_per_second")
    bc, nc = med("base", "cpu_ns_per_step"), med("new", "cpu_ns_per_step")
    print(f"| {name} | {bs / 1e6:.2f} M | {1e9 / bs:.0f} | {ns / 1e6:.2f} M | {1e9 / ns:.0f} "
          f"| {ns / bs:.2f}x | {bc:.0f} | {nc:.0f} | {bc / nc:.2f}x |")
PY

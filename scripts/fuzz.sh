#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, address + undefined sanitizers) in build-fuzz and runs
# each for SECONDS_PER_TARGET seconds (default 60), one after the other, starting from the
# seed corpora in fuzz/corpus/. Prints per target the executions and whether it crashed;
# exits non-zero when any did. Crashing inputs are kept in build-fuzz/fuzz-work/TARGET/.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]      e.g. scripts/fuzz.sh 120
set -uo pipefail
seconds="${1:-60}"
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-fuzz"
targets=(fuzz_maze_text fuzz_state_string fuzz_policy_file fuzz_teacher_file fuzz_specs
         fuzz_experiment_toml)

CC="${CC:-clang-14}" CXX="${CXX:-clang++-14}" cmake -S "$root" -B "$build" -G Ninja -DLTT_FUZZ=ON \
  -DLTT_BUILD_TESTS=OFF -DLTT_WITH_MPI=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null || exit 1
ninja -C "$build" "${targets[@]}" >/dev/null || { ninja -C "$build" "${targets[@]}"; exit 1; }

failed=0
printf '%-22s %12s  %s\n' target executions result
for t in "${targets[@]}"; do
  work="$build/fuzz-work/$t"
  mkdir -p "$work/corpus"
  # the generated corpus grows in build-fuzz, never in the repository's seed folder
  "$build/fuzz/$t" "$work/corpus" "$root/fuzz/corpus/$t" -max_total_time="$seconds" -timeout=5 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$work/" >"$work/log" 2>&1
  rc=$?
  execs="$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$work/log" | grep -oE '[0-9]+$' | tail -1)"
  if [ -z "$execs" ]; then  # crashed before the final statistics: the last progress line
    execs="$(grep -oE '^#[0-9]+' "$work/log" | tail -1 | tr -d '#')"
  fi
  if [ "$rc" -eq 0 ]; then
    result="ok"
  else
    result="CRASHED (exit $rc): $(grep -m1 -E '^(SUMMARY|==[0-9]+== ?ERROR): ' "$work/log" | cut -c1-100); log $work/log"
    failed=1
  fi
  printf '%-22s %12s  %s\n' "$t" "${execs:-?}" "$result"
done
exit "$failed"

#!/usr/bin/env bash
# The checks CI runs after the test suite: the unit tests under AddressSanitizer and
# UndefinedBehaviorSanitizer (the end-to-end suites, cli, play and python, and the two unit
# tests that drive the real ltt binary, the crash test and ltt stats' command test, run in
# Release only: at -O0 under ASan they cost more than the rest of CI together, and leaving
# them out means the sanitizer stages need not build the program), the runner's and the
# vector environment's tests under ThreadSanitizer, the formatting check, clang-tidy over src/
# (a compile database only, nothing compiled) and a brief run of every fuzzer. Each stage
# builds in its own folder.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

stage() { echo; echo "=== $* ($(date +%T))"; }
source scripts/compiler-cache.sh

stage "AddressSanitizer + UndefinedBehaviorSanitizer: the unit tests"
# -g1: line tables only, enough for the sanitizers' reports to name file and line, and much
# less for the compiler and linker to write than full debug information
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O0 -g1" \
  -DLTT_SANITIZE=address,undefined "${cache_flags[@]}" \
  -DLTT_WITH_MPI=OFF -DLTT_BUILD_PYTHON=OFF >/dev/null
cmake --build build-asan -j "$jobs" --target ltt_unit_tests
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure --no-tests=error -j "$jobs" -L unit

stage "ThreadSanitizer: the runner's and the vector environment's tests"
cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DLTT_SANITIZE=thread "${cache_flags[@]}" \
  -DLTT_WITH_MPI=OFF >/dev/null
cmake --build build-tsan -j "$jobs" --target ltt_run_test ltt_vec_test
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 build-tsan/tests/run/ltt_run_test
# the vector environment's worker threads hand rounds over through atomics (round_sync.h)
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 build-tsan/tests/vec/ltt_vec_test

stage "clang-format"
dirs=(src apps tests)
[ -d fuzz ] && dirs+=(fuzz)
[ -d examples ] && dirs+=(examples)
[ -d python ] && dirs+=(python)
find "${dirs[@]}" \( -name '*.cc' -o -name '*.h' \) -print0 | xargs -0 clang-format --dry-run --Werror
echo "formatting ok"

stage "clang-tidy: naming and bug-prone patterns in src/ (scripts/tidy.sh)"
scripts/tidy.sh build-tidy -j 2

if command -v clang++-14 >/dev/null && [ -x scripts/fuzz.sh ]; then
  stage "fuzzing (briefly)"
  scripts/fuzz.sh 8
fi

#!/usr/bin/env bash
# Installs, builds and runs the tests; fails when none ran.
#   scripts/test.sh          every test (what CI runs first)
#   scripts/test.sh quick    the unit tests, the formatting check and clang-tidy, for iteration
# The build is always configured with the tests on, whatever an earlier main job left in
# the CMake cache.
set -euo pipefail
cd "$(dirname "$0")/.."
tier="${1:-all}"
case "$tier" in
  all | quick) ;;
  *) echo "usage: scripts/test.sh [quick]" >&2; exit 1 ;;
esac
scripts/install.sh
scripts/build.sh -DLTT_BUILD_TESTS=ON
if [ "$tier" = quick ]; then
  ctest --test-dir build --output-on-failure --no-tests=error -j "$(nproc)" -L unit
  find src apps tests fuzz examples python \( -name '*.cc' -o -name '*.h' \) -print0 |
    xargs -0 clang-format --dry-run --Werror
  echo "formatting ok"
  scripts/tidy.sh build-tidy -j 2
else
  ctest --test-dir build --output-on-failure --no-tests=error -j "$(nproc)"
fi

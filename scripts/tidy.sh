#!/usr/bin/env bash
# clang-tidy over src/ with the repository's .clang-tidy (naming and bug-prone patterns).
# Usage: scripts/tidy.sh [BUILD_DIR] [-j N]. Configures BUILD_DIR (default build-tidy) for a
# compile database only: nothing is compiled. Exits non-zero on the first finding.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build-tidy}"
jobs="${3:-2}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLTT_BUILD_TESTS=OFF \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
# g++'s -Wno-restrict is unknown to clang: it is told to ignore options it does not know
mapfile -t files < <(cd "$root" && git ls-files 'src/*.cc')
printf '%s\n' "${files[@]/#/$root/}" |
  xargs -P "$jobs" -n 4 clang-tidy -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option
echo "clang-tidy: ${#files[@]} files clean"

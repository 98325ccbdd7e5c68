#!/usr/bin/env bash
# clang-tidy over src/ with the repository's .clang-tidy (naming and bug-prone patterns).
#   scripts/tidy.sh [BUILD_DIR] [-j N] [--exclude FOLDER]... [--all]
# Configures BUILD_DIR (default build-tidy) for a compile database only: nothing is compiled.
# Checks every src/**/*.cc (and the src/ headers they include) except those under an
# excluded folder (a path such as src/ltt/domains/pacman/features); exits non-zero when any
# file has a finding, after printing every finding. CI runs it (scripts/ci-checks.sh, and
# scripts/test.sh quick).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-tidy"
jobs=2
# every folder of src/ is checked unless --exclude names it
excluded=()
while [ $# -gt 0 ]; do
  case "$1" in
    -j) jobs="$2"; shift 2 ;;
    -j*) jobs="${1#-j}"; shift ;;
    --exclude) excluded+=("${2%/}/"); shift 2 ;;
    --all) excluded=(); shift ;;
    -*) echo "usage: scripts/tidy.sh [BUILD_DIR] [-j N] [--exclude FOLDER]... [--all]" >&2; exit 2 ;;
    *) build="$1"; shift ;;
  esac
done
command -v clang-tidy >/dev/null || { echo "clang-tidy is not installed (Debian: clang-tidy)" >&2; exit 1; }
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLTT_BUILD_TESTS=OFF \
  -DLTT_UNITY_BUILD=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
files=()
skipped=0
while read -r file; do
  keep=1
  for folder in "${excluded[@]}"; do
    [[ "$file" == "$folder"* ]] && keep=0
  done
  if [ "$keep" = 1 ]; then files+=("$file"); else skipped=$((skipped + 1)); fi
done < <(cd "$root" && git ls-files 'src/*.cc')
[ "${#files[@]}" -gt 0 ] || { echo "clang-tidy: no files to check" >&2; exit 1; }
# g++'s -Wno-restrict is unknown to clang: it is told to ignore options it does not know.
# xargs exits non-zero when any clang-tidy does, after all of them ran.
start=$SECONDS
if ! printf '%s\n' "${files[@]/#/$root/}" |
  xargs -P "$jobs" -n 2 clang-tidy -p "$build" --quiet --extra-arg=-Wno-unknown-warning-option \
    2> >(grep -v ' warnings\? generated\.$' >&2); then
  echo "clang-tidy: findings above (${#files[@]} files checked)" >&2
  exit 1
fi
echo "clang-tidy: ${#files[@]} files clean in $((SECONDS - start)) s ($skipped excluded)"

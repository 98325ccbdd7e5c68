#!/usr/bin/env bash
# Configures and builds ltt in ./build (Release, with tests). Extra arguments go to cmake,
# except "--target NAME", which limits the build to that target.
set -euo pipefail
cd "$(dirname "$0")/.."
# "--target NAME" builds only that target; every other argument goes to cmake
configure=() targets=()
while [ "$#" -gt 0 ]; do
  if [ "$1" = "--target" ] && [ "$#" -ge 2 ]; then
    targets+=(--target "$2")
    shift 2
  else
    configure+=("$1")
    shift
  fi
done
source scripts/compiler-cache.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${cache_flags[@]}" "${configure[@]}"
cmake --build build -j "$(nproc)" "${targets[@]}"

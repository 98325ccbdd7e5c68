#!/usr/bin/env bash
# Installs, builds and runs ltt's main job: a reproduction of the paper with its report.
#   scripts/main-job.sh            the quick reproduction (minutes on 2 cores)
#   scripts/main-job.sh tiny       a smoke-sized one (what CI runs)
set -euo pipefail
cd "$(dirname "$0")/.."
scale="${1:-quick}"
case "$scale" in
  tiny | quick | full) ;;
  *) echo "usage: scripts/main-job.sh [tiny|quick|full]" >&2; exit 1 ;;
esac
scripts/install.sh
# only what the main job runs: the ltt binary (not ltt-mpi, the tests or the fuzzers)
scripts/build.sh -DLTT_BUILD_TESTS=OFF --target ltt
build/apps/ltt/ltt reproduce --scale "$scale" --out "reproduction-$scale"
echo "report: reproduction-$scale/report.md"

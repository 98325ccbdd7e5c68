#!/usr/bin/env bash
# Installs, builds and runs ltt's main job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install.sh
scripts/build.sh -DLTT_BUILD_TESTS=OFF
build/apps/ltt/ltt simulate --pacman first-legal --games 2000 --seed 1
build/apps/ltt/ltt bench

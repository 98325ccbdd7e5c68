#!/usr/bin/env bash
# Installs, builds and runs every test (what CI runs).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"

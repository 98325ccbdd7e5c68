#!/usr/bin/env bash
# The golden playthroughs of tests/golden/ against the domains as built: every domain that
# `ltt list --domains` prints, and Pac-Man's simulate --dump-states game, must be written
# again byte for byte (scripts/playthroughs.sh). This is fidelity evidence that needs no
# reference recordings: any change to the rules or the random streams changes some line.
set -uo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
exec "$root/scripts/playthroughs.sh" check "$1"

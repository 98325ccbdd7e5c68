#!/usr/bin/env bash
# Rewrites the golden playthroughs in tests/golden/ with the ltt binary given (default
# build/apps/ltt/ltt): one per domain `ltt list --domains` prints, and Pac-Man's
# simulate --dump-states game (scripts/playthroughs.sh). A change to a domain's rules shows
# up as a readable diff of these files in review; the test cli.playthrough fails until they
# are regenerated.
#   scripts/regenerate-playthroughs.sh [LTT]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exec "$root/scripts/playthroughs.sh" write "${1:-$root/build/apps/ltt/ltt}"

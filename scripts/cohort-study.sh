#!/usr/bin/env bash
# Several students taught at once (docs/results/several-students.md): Mountain Car with the
# time-out terminal, an acting policy trained here from a fixed seed, Early Advising and
# Mistake Correcting (t = 20) at B = 250, cohorts of N in {1, 4, 16} students with a budget
# per student or one shared, 30 seeds, against the same cohorts without advice. Student i
# of seed s learns from the same seeds in every arm, so every comparison is paired.
#   scripts/cohort-study.sh LTT OUT_DIR [SEEDS]
# writes OUT_DIR/runs.jsonl (one ltt teach --json object per run) and OUT_DIR/summary.md.
set -euo pipefail
ltt="$1" out="$2" seeds="${3:-30}"
here="$(cd "$(dirname "$0")" && pwd)"
mkdir -p "$out"
domain="mountain-car:timeout=terminal"
"$ltt" train --domain "$domain" --learner sarsa --features tiles --episodes 2000 --seed 7 \
  --out "$out/acting.policy" >/dev/null
runs="$out/runs.jsonl.partial"
: >"$runs"
for n in 1 4 16; do
  for seed in $(seq 1 "$seeds"); do
    "$ltt" teach --domain "$domain" --students "$n" --episodes 100 --eval-every 0 --seed "$seed" \
      --json | tr -d '\n' >>"$runs"
    echo >>"$runs"
    for teacher in early "mistake:t=20"; do
      intention=unknown
      [ "$teacher" = early ] || intention=known
      for sharing in each shared; do
        "$ltt" teach --domain "$domain" --acting-policy "$out/acting.policy" --teacher "$teacher" \
          --intention "$intention" --budget 250 --students "$n" --budget-sharing "$sharing" \
          --episodes 100 --eval-every 0 --seed "$seed" --json | tr -d '\n' >>"$runs"
        echo >>"$runs"
      done
    done
  done
done
mv "$runs" "$out/runs.jsonl"
/usr/bin/python3 "$here/cohort_summary.py" "$out/runs.jsonl" >"$out/summary.md"
echo "wrote $out/runs.jsonl and $out/summary.md"

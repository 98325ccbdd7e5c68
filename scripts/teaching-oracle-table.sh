#!/usr/bin/env bash
# The teaching-only benchmark: each design of off-student Q-Teaching trained on i.i.d. gaps
# (ltt teaching-task, 5 teacher seeds, 500 sessions), against the exact optimum of the
# teaching objective (ltt optimal-teacher), on both shipped gap files and at two teacher
# discounts. Prints a Markdown table: share of the optimal return and finish (decisions
# until the budget is spent) over the optimum's, mean and range over the seeds.
#   scripts/teaching-oracle-table.sh [LTT_BINARY]
set -euo pipefail
cd "$(dirname "$0")/.."
ltt="${1:-build/apps/ltt/ltt}"
designs=(
  "the paper's reading: a linear block per action, linear b, no gap|--value-form separate --budget-tiles 0 --gap-feature 0 --teacher-alpha 0.002"
  "a linear block per action, linear b, + gap|--value-form separate --budget-tiles 0 --teacher-alpha 0.002"
  "a linear block per action, 16 hats over b, + gap|--value-form separate --budget-tiles 16 --teacher-alpha 0.002"
  "shared V + advantage A, 16 hats over b, + gap|--value-form shared --budget-tiles 16 --teacher-alpha 0.002"
  "afterstate value, 16 tiles over b, + gap (the default)|"
)
files=("paper-acting-importance200-depth 376" "ltt-acting-none-custom 962")
echo "| design | gap file | γ_T | Early Advising's share % | share of the optimum % (min–max) | finish / optimum's (min–max) |"
echo "|---|---|---|---|---|---|"
for design in "${designs[@]}"; do
  name="${design%%|*}"
  read -r -a args <<<"${design#*|}"
  for f in "${files[@]}"; do
    read -r gaps per_episode <<<"$f"
    for gamma in 0.999 0.9999; do
      "$ltt" teaching-task --gaps "data/gaps/$gaps.gaps" --decisions-per-episode "$per_episode" \
        --teacher-gamma "$gamma" --seeds 5 "${args[@]}" --json |
        /usr/bin/python3 -c '
import json, sys
d = json.load(sys.stdin)
name, gaps, gamma = sys.argv[1:4]
lasted = any(x > 0 for x in d["lasted"])
finish = "%.2f (%.2f–%.2f)%s" % (d["mean_finish_ratio"], min(d["finish_ratio"]), max(d["finish_ratio"]),
                               ", budget lasted in some sessions" if lasted else "")
print("| %s | %s | %s | %.1f | %.1f (%.1f–%.1f) | %s |" % (name, gaps, gamma, 100 * d["early_share"],
      100 * d["mean_share"], 100 * min(d["share"]), 100 * max(d["share"]), finish))
' "$name" "$gaps" "$gamma"
    done
  done
done

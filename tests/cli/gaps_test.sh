#!/usr/bin/env bash
# ltt gaps on both shipped acting policies: the text and JSON output have their shape (count,
# mean, min, p10 ... p99, max, one share per --over threshold), and over the states a
# no-advice depth-feature student visits, the paper's acting policy has a larger share of
# states with gap > 200 than the project's trained one (docs/decisions.md: the shared acting
# policy).
set -euo pipefail
ltt="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
paper="$root/data/policies/paper-acting-custom-q.policy"
trained="$root/data/policies/acting-custom-q.policy"
fail() { echo "FAIL: $*"; exit 1; }

# the value of a top-level "key": number line of ltt's JSON (printed with 2-space indents)
json_value() { sed -n "s/^  \"$2\": \\(.*\\),\$/\\1/p; s/^  \"$2\": \\(.*\\)\$/\\1/p" <<<"$1" | head -n 1; }
# the share of the "over" entry for threshold $2 (keys come sorted: share, then threshold)
json_share() {
  awk -v t="$2" '/"share":/ { gsub(/[ ,]/, ""); split($0, a, ":"); share = a[2] }
                 /"threshold":/ { gsub(/[ ,]/, ""); split($0, a, ":"); if (a[2] + 0 == t + 0) print share }' <<<"$1"
}

declare -A share200
for name in paper trained; do
  policy=${!name}
  text=$("$ltt" gaps --acting-policy "$policy" --student sarsa:depth --episodes 10 --seed 3)
  [ "$(wc -l <<<"$text")" -eq 4 ] || fail "$name: expected 4 lines of text, got: $text"
  grep -q "^gap over [0-9]* states  mean [0-9.]*  min [0-9.]*  max [0-9.]*$" <<<"$text" ||
    fail "$name: no count/mean/min/max line: $text"
  grep -q "^quantiles  p10 [0-9.]*  p25 [0-9.]*  p50 [0-9.]*  p75 [0-9.]*  p90 [0-9.]*  p99 [0-9.]*$" \
    <<<"$text" || fail "$name: no quantile line: $text"
  grep -q "^share of states with gap >  25: [0-9.]*  50: [0-9.]*  100: [0-9.]*  200: [0-9.]*$" \
    <<<"$text" || fail "$name: no share line: $text"

  json=$("$ltt" gaps --acting-policy "$policy" --student sarsa:depth --episodes 10 --seed 3 --json)
  for key in count mean min p10 p25 p50 p75 p90 p99 max; do
    [ -n "$(json_value "$json" "$key")" ] || fail "$name: JSON has no $key: $json"
  done
  [ "$(grep -c '"threshold":' <<<"$json")" -eq 4 ] || fail "$name: JSON has not 4 thresholds"
  count=$(json_value "$json" count)
  [ "$count" -gt 100 ] || fail "$name: only $count states"
  # the quantiles are ordered, the shares fall with the threshold
  awk -v a="$(json_value "$json" min)" -v b="$(json_value "$json" p10)" \
      -v c="$(json_value "$json" p50)" -v d="$(json_value "$json" p90)" \
      -v e="$(json_value "$json" p99)" -v f="$(json_value "$json" max)" \
      'BEGIN { exit !(a <= b && b <= c && c <= d && d <= e && e <= f) }' ||
    fail "$name: quantiles out of order: $json"
  s25=$(json_share "$json" 25)
  s200=$(json_share "$json" 200)
  awk -v a="$s25" -v b="$s200" 'BEGIN { exit !(a >= b && b >= 0 && a <= 1) }' ||
    fail "$name: shares $s25 (> 25) and $s200 (> 200)"
  share200[$name]=$s200
  echo "$name: $count states, share > 200 $s200"
done
awk -v p="${share200[paper]}" -v t="${share200[trained]}" 'BEGIN { exit !(p > t) }' ||
  fail "the paper's policy's share above 200 (${share200[paper]}) is not above the trained one's (${share200[trained]})"

# its own greedy games, and other thresholds
self=$("$ltt" gaps --acting-policy "$paper" --student self --episodes 2 --over 10,1e9 --json)
[ "$(json_value "$self" student)" = '"self"' ] || fail "self: $self"
[ "$(grep -c '"threshold":' <<<"$self")" -eq 2 ] || fail "self: not 2 thresholds: $self"
[ "$(json_share "$self" 1e9)" = 0.0 ] || fail "self: a share above 1e9: $self"
"$ltt" gaps --acting-policy "$trained" --student sarsa:depth --teacher importance:t=100 \
  --budget 50 --episodes 2 | grep -q "advice used 50" || fail "an advised student"
echo "gaps ok"

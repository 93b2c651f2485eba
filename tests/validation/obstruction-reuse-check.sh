#!/usr/bin/env bash
# The obstruction-reuse table on a small swarm: the exact row must show no
# error at all (the delivered power is the exact chain's, bit for bit), and a
# 0.1 m reuse distance must actually reuse (most lookups hit) and stay
# approximate (some delivery differs from the exact power).
set -euo pipefail
table=$("$1" --vehicles=8 --duration=2 --runs=1 --reuse=0,0.1)
echo "$table"
exact=$(grep '^| 0 (exact) |' <<<"$table")
reuse=$(grep '^| 0.1 m |' <<<"$table")
# columns: 2 label, 3 deliveries, 4 hits, 5 median, 6 p95, 7 p99, 8 max
field() { awk -F'|' -v c="$2" '{ gsub(/[ %dB]/, "", $c); print $c }' <<<"$1"; }
for c in 5 6 7 8; do
  [ "$(field "$exact" $c)" = "0.000" ] || [ "$(field "$exact" $c)" = "0.00" ] ||
    { echo "exact row: column $c is $(field "$exact" $c), not 0" >&2; exit 1; }
done
[ "$(field "$exact" 3)" -gt 0 ] || { echo "no deliveries" >&2; exit 1; }
awk -v h="$(field "$reuse" 4)" 'BEGIN { exit !(h > 50) }' ||
  { echo "0.1 m: cache hits $(field "$reuse" 4) %, expected > 50 %" >&2; exit 1; }
awk -v m="$(field "$reuse" 8)" 'BEGIN { exit !(m > 0) }' ||
  { echo "0.1 m: max error 0: nothing was reused" >&2; exit 1; }
echo "obstruction-reuse-check: ok"

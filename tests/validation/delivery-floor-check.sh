#!/usr/bin/env bash
# scripts/delivery-floor-table on a tiny sweep: one row per floor, the -120
# row with no paired change, the other paired over both run numbers, and a
# higher floor hands fewer signals to the PHYs (deliveries/tx) than -120.
# Usage: delivery-floor-check.sh SOURCE_DIR SWARMNET WORK_DIR
set -euo pipefail
src=$1 swarmnet=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
table=$(python3 "$src/scripts/delivery-floor-table" --swarmnet "$swarmnet" --db-dir "$work" \
  --sweep tests/validation/delivery-floor-tiny.toml)
echo "$table"
low=$(grep '^| 8 | -120 | 2 |' <<<"$table") || { echo "no -120 row of 2 runs" >&2; exit 1; }
high=$(grep '^| 8 | -95 | 2 |' <<<"$table") || { echo "no -95 row of 2 runs" >&2; exit 1; }
grep -q '(2 pairs)' <<<"$high" || { echo "-95 row: not paired over 2 runs" >&2; exit 1; }
grep -q 'pairs' <<<"$low" && { echo "-120 row: has a paired change" >&2; exit 1; }
# field 6 of a row split at "|" is deliveries/tx, "mean ± half-width"
dl=$(awk -F'|' '{ split($6, a, " "); print a[1] }' <<<"$low")
dh=$(awk -F'|' '{ split($6, a, " "); print a[1] }' <<<"$high")
awk -v l="$dl" -v h="$dh" 'BEGIN { exit !(h < l) }' ||
  { echo "deliveries/tx: -95 dBm $dh, not below -120 dBm $dl" >&2; exit 1; }
# Bad input: a missing sweep file is an error naming it.
if out=$(python3 "$src/scripts/delivery-floor-table" --swarmnet "$swarmnet" --db-dir "$work" \
  --sweep no/such.toml 2>&1); then
  echo "a missing sweep file did not fail" >&2; exit 1
fi
grep -q 'no/such.toml: no such sweep file' <<<"$out" || { echo "unexpected error: $out" >&2; exit 1; }
echo "delivery-floor-check: ok"

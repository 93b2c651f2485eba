#!/bin/sh
# kill -9 in the middle of `swarmnet sweep`, then resume (docs/RESULTS.md,
# "Resume"). For ctest:
#   add_test(NAME sweep-kill-resume COMMAND sh kill-resume.sh $<TARGET_FILE:swarmnet> SWEEP.toml)
#   set_tests_properties(sweep-kill-resume PROPERTIES SKIP_RETURN_CODE 77)
# SWEEP.toml must expand to >= 6 runs of a scenario that takes a noticeable
# time (>= ~0.2 s a run) so the kill lands mid-sweep. Needs the sqlite3 CLI.
#
# Expectations checked:
#  1. after kill -9 of the parent, the database passes integrity_check, holds
#     fewer runs than the sweep and no partial run (every run has its params
#     rows: a run's rows are written in one transaction), and no worker
#     process of the killed sweep survives it;
#  2. running the same command again exits 0 and completes the sweep: every
#     run_key exactly once, as many runs as an uninterrupted reference sweep;
#  3. the resumed database holds the same results as the reference (flows
#     rows per run_key are equal: runs are deterministic in seed and run);
#  4. a third invocation runs nothing and changes nothing.
# Exit 0 pass, 1 fail, 77 skipped (the sweep finished before it was killed).
set -u
SWARMNET=${1:?usage: kill-resume.sh SWARMNET_BINARY SWEEP_FILE}
SWEEP=${2:?usage: kill-resume.sh SWARMNET_BINARY SWEEP_FILE}
command -v sqlite3 >/dev/null || { echo "kill-resume: sqlite3 CLI not found"; exit 77; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
DB=$TMP/resumed.db
REF=$TMP/reference.db
fail() { echo "kill-resume: FAIL: $*"; exit 1; }
q() { sqlite3 -batch -noheader "$1" "$2"; }

"$SWARMNET" sweep "$SWEEP" --db "$REF" -j 2 >"$TMP/ref.log" 2>&1 || fail "reference sweep failed: $(tail -3 "$TMP/ref.log")"
TOTAL=$(q "$REF" "SELECT count(*) FROM runs")
[ "$TOTAL" -ge 6 ] || fail "the sweep has $TOTAL runs; it needs at least 6"

"$SWARMNET" sweep "$SWEEP" --db "$DB" -j 2 >"$TMP/first.log" 2>&1 &
PID=$!
i=0
while :; do
  n=$(q "$DB" "SELECT count(*) FROM runs" 2>/dev/null || echo 0)
  [ "${n:-0}" -ge 2 ] && break
  kill -0 "$PID" 2>/dev/null || break
  i=$((i + 1)); [ $i -gt 6000 ] && fail "no run recorded within 300 s"
  sleep 0.05
done
if ! kill -9 "$PID" 2>/dev/null; then
  wait "$PID"; echo "kill-resume: SKIP: the sweep finished before it could be killed"; exit 77
fi
wait "$PID" 2>/dev/null
sleep 1
# Workers are forks of the parent (same command line, naming $DB).
ps -eo pid=,args= | grep -F -- "$DB" | grep -v grep >/dev/null && fail "worker processes survived the kill"

[ "$(q "$DB" "PRAGMA integrity_check")" = ok ] || fail "integrity_check after kill -9"
PARTIAL=$(q "$DB" "SELECT count(*) FROM runs")
[ "$PARTIAL" -lt "$TOTAL" ] || { echo "kill-resume: SKIP: all $TOTAL runs were done at the kill"; exit 77; }
[ "$(q "$DB" "SELECT count(*) FROM runs WHERE run_id NOT IN (SELECT run_id FROM params)")" = 0 ] || fail "a run without its params rows"

"$SWARMNET" sweep "$SWEEP" --db "$DB" -j 2 >"$TMP/second.log" 2>&1 || fail "resume exited non-zero: $(tail -3 "$TMP/second.log")"
[ "$(q "$DB" "SELECT count(*) FROM runs")" = "$TOTAL" ] || fail "resumed sweep has $(q "$DB" "SELECT count(*) FROM runs") runs, reference $TOTAL"
[ "$(q "$DB" "SELECT count(DISTINCT run_key) FROM runs")" = "$TOTAL" ] || fail "duplicate run_key after resume"

DIFF=$(q "$DB" "ATTACH '$REF' AS ref;
  SELECT count(*) FROM (
    SELECT r.run_key, f.flow_id, f.src_node, f.dst_node, f.tx_packets, f.rx_packets, f.rx_bytes
      FROM runs r JOIN flows f USING (run_id)
    EXCEPT
    SELECT r.run_key, f.flow_id, f.src_node, f.dst_node, f.tx_packets, f.rx_packets, f.rx_bytes
      FROM ref.runs r JOIN ref.flows f USING (run_id));")
[ "$DIFF" = 0 ] || fail "$DIFF flow rows differ from the uninterrupted reference"
[ "$(q "$DB" "SELECT count(*) FROM flows")" = "$(q "$REF" "SELECT count(*) FROM flows")" ] || fail "flow row counts differ from the reference"

BEFORE=$(q "$DB" "SELECT max(run_id) FROM runs")
"$SWARMNET" sweep "$SWEEP" --db "$DB" -j 2 >"$TMP/third.log" 2>&1 || fail "third invocation exited non-zero"
[ "$(q "$DB" "SELECT max(run_id) FROM runs")" = "$BEFORE" ] || fail "a completed sweep ran again"
echo "kill-resume: PASS ($PARTIAL of $TOTAL runs done at the kill)"

#!/bin/sh
# SIGKILL `swarmnet run` and `swarmnet sweep` at many random points, then
# check the results database (docs/RESULTS.md, "Crash safety"):
#   kill-random.sh SWARMNET_BINARY SWEEP_FILE KILLS SEED
# The delays come from an LCG seeded with SEED (the same SEED gives the same
# delays); each is drawn over the measured lifetime of an uninterrupted
# command (0 .. 1.1 x its wall time), half of them within its last 15 %,
# where the results are written (for the sweep: over what is left of it, as
# resumed sweeps skip stored runs). KILLS kills of `swarmnet run` (each run a
# new row in one database) and KILLS kills of the sweep (resumed into the
# same database again and again). After every kill:
#  1. PRAGMA integrity_check is ok and PRAGMA foreign_key_check is empty;
#  2. no run is half-written: every stored run has, table by table (params,
#     flows, flow_snapshots, trajectories, vehicle_events, node_stats,
#     world), exactly as many rows as the same run in an uninterrupted
#     reference database (runs are deterministic in seed and run);
#  3. no run_key of the sweep is stored twice; no worker survives its parent.
# At the end the sweep is resumed to completion: exactly the reference's set
# of run_keys, each once, with the reference's flow results.
# Exit 0 pass, 1 fail, 77 skipped (no sqlite3 CLI).
set -u
SWARMNET=${1:?usage: kill-random.sh SWARMNET SWEEP_FILE KILLS SEED}
SWEEP=${2:?usage: kill-random.sh SWARMNET SWEEP_FILE KILLS SEED}
KILLS=${3:?usage: kill-random.sh SWARMNET SWEEP_FILE KILLS SEED}
SEED=${4:?usage: kill-random.sh SWARMNET SWEEP_FILE KILLS SEED}
command -v sqlite3 >/dev/null || { echo "kill-random: sqlite3 CLI not found"; exit 77; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "kill-random: FAIL: $*"; exit 1; }
q() { sqlite3 -batch -noheader "$1" "$2"; }
RUN_ARGS="run fig2 --set run.duration=20 --no-progress"

# Wall time of a command in milliseconds.
now_ms() { date +%s%3N; }
timed() {
  t0=$(now_ms)
  "$@" >"$TMP/timed.log" 2>&1 || fail "reference $* failed: $(tail -3 "$TMP/timed.log")"
  echo $(($(now_ms) - t0))
}
# Per run (keyed by run_key, or by run number for plain runs), the number of
# rows in every child table.
SHAPE="SELECT coalesce(r.run_key, r.run), r.status,
  (SELECT count(*) FROM params x WHERE x.run_id = r.run_id),
  (SELECT count(*) FROM flows x WHERE x.run_id = r.run_id),
  (SELECT count(*) FROM flow_snapshots x WHERE x.run_id = r.run_id),
  (SELECT count(*) FROM trajectories x WHERE x.run_id = r.run_id),
  (SELECT count(*) FROM vehicle_events x WHERE x.run_id = r.run_id),
  (SELECT count(*) FROM node_stats x WHERE x.run_id = r.run_id),
  (SELECT count(*) FROM world x WHERE x.run_id = r.run_id)
  FROM runs r"

T_RUN=$(timed "$SWARMNET" $RUN_ARGS --db "$TMP/ref-run.db")
T_SWEEP=$(timed "$SWARMNET" sweep "$SWEEP" --db "$TMP/ref-sweep.db" -j 2)
TOTAL=$(q "$TMP/ref-sweep.db" "SELECT count(*) FROM runs")
[ "$TOTAL" -ge 6 ] || fail "the sweep has $TOTAL runs; it needs at least 6"
q "$TMP/ref-run.db" "$SHAPE" >"$TMP/ref-run.shape"
q "$TMP/ref-sweep.db" "$SHAPE" | sort >"$TMP/ref-sweep.shape"
echo "kill-random: reference run ${T_RUN} ms, sweep of $TOTAL runs ${T_SWEEP} ms"

X=$SEED
# Next delay in ms for a command of T ms: i odd uniform over 0 .. 1.1 T,
# i even within 0.85 T .. T (where the results are written). Sets D rather
# than printing it: $(delay ...) would run in a subshell and lose X.
delay() {
  X=$(((X * 1103515245 + 12345) % 2147483648))
  r=$((X / 65536 % 10000))
  if [ $(($1 % 2)) = 1 ]; then D=$(($2 * 11 * r / 100000)); else D=$(($2 * 85 / 100 + $2 * 15 * r / 1000000)); fi
}
sleep_ms() { sleep "$(($1 / 1000)).$(printf %03d $(($1 % 1000)))"; }

check() {  # DB WHAT REF_SHAPE
  [ -e "$1" ] || return 0
  [ "$(q "$1" "PRAGMA integrity_check")" = ok ] || fail "$2: integrity_check: $(q "$1" "PRAGMA integrity_check" | head -3)"
  [ -z "$(q "$1" "PRAGMA foreign_key_check")" ] || fail "$2: foreign_key_check"
  [ "$(q "$1" "SELECT count(*) FROM runs")" = 0 ] && return 0
  q "$1" "$SHAPE" | sort -u >"$TMP/shape.u"
  # Every stored run looks exactly like a reference run (a plain run's key
  # is its run number, all equal to the reference's).
  BAD=$(sort -u "$3" | comm -23 "$TMP/shape.u" - | head -3)
  [ -z "$BAD" ] || fail "$2: half-written or wrong runs (key|status|params|flows|snapshots|trajectories|events|node_stats|world): $BAD; reference: $(head -1 "$3")"
  [ "$(q "$1" "SELECT count(*) - count(DISTINCT run_key) FROM runs WHERE run_key IS NOT NULL")" = 0 ] || fail "$2: a run_key stored twice"
}

# --- swarmnet run ----------------------------------------------------------
i=0; completed=0
while [ $i -lt "$KILLS" ]; do
  i=$((i + 1))
  delay $i "$T_RUN"; d=$D
  before=$([ -e "$TMP/run.db" ] && q "$TMP/run.db" "SELECT count(*) FROM runs" || echo 0)
  "$SWARMNET" $RUN_ARGS --db "$TMP/run.db" >/dev/null 2>&1 &
  pid=$!
  sleep_ms "$d"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  check "$TMP/run.db" "run kill $i at $d ms" "$TMP/ref-run.shape"
  after=$([ -e "$TMP/run.db" ] && q "$TMP/run.db" "SELECT count(*) FROM runs" || echo 0)
  [ "$after" -le $((before + 1)) ] || fail "run kill $i: $((after - before)) runs added by one run"
  completed=$((completed + after - before))
done
echo "kill-random: $KILLS kills of swarmnet run: $completed finished before the kill, every database consistent"

# --- swarmnet sweep, killed and resumed into one database ---------------
i=0; rounds=0
DB=$TMP/sweep.db
while [ $i -lt "$KILLS" ]; do
  i=$((i + 1))
  # The delay is drawn over what is left of the sweep (a resumed sweep
  # skips the stored runs), plus the start-up a plain run measures.
  left=$([ -e "$DB" ] && q "$DB" "SELECT $TOTAL - count(*) FROM runs" || echo "$TOTAL")
  [ "$left" = 0 ] && left=$TOTAL
  delay $i $((T_SWEEP * left / TOTAL + T_RUN / 2)); d=$D
  # A database the sweep has completed starts over, so that every kill
  # lands in a sweep with work left to do.
  if [ -e "$DB" ] && [ "$(q "$DB" "SELECT count(*) FROM runs")" = "$TOTAL" ]; then
    rm -f "$DB" "$DB-wal" "$DB-shm"
    rounds=$((rounds + 1))
  fi
  "$SWARMNET" sweep "$SWEEP" --db "$DB" -j 2 >"$TMP/sweep.log" 2>&1 &
  pid=$!
  sleep_ms "$d"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  # Workers notice their parent's death; give them a moment.
  n=0
  while ps -eo args= | grep -F -- "$DB" | grep -v grep >/dev/null; do
    n=$((n + 1)); [ $n -gt 100 ] && fail "sweep kill $i: worker processes survived the kill"
    sleep 0.05
  done
  check "$DB" "sweep kill $i at $d ms" "$TMP/ref-sweep.shape"
done
DONE=$([ -e "$DB" ] && q "$DB" "SELECT count(*) FROM runs" || echo 0)
"$SWARMNET" sweep "$SWEEP" --db "$DB" -j 2 >"$TMP/final.log" 2>&1 || fail "final resume exited non-zero: $(tail -3 "$TMP/final.log")"
check "$DB" "after the final resume" "$TMP/ref-sweep.shape"
q "$DB" "$SHAPE" | sort >"$TMP/final.shape"
cmp -s "$TMP/final.shape" "$TMP/ref-sweep.shape" || fail "the resumed sweep differs from the reference: $(diff "$TMP/final.shape" "$TMP/ref-sweep.shape" | head -5)"
DIFF=$(q "$DB" "ATTACH '$TMP/ref-sweep.db' AS ref;
  SELECT count(*) FROM (
    SELECT r.run_key, f.flow_id, f.tx_packets, f.rx_packets, f.rx_bytes FROM runs r JOIN flows f USING (run_id)
    EXCEPT
    SELECT r.run_key, f.flow_id, f.tx_packets, f.rx_packets, f.rx_bytes FROM ref.runs r JOIN ref.flows f USING (run_id));")
[ "$DIFF" = 0 ] || fail "$DIFF flow rows differ from the reference"
echo "kill-random: $KILLS kills of swarmnet sweep ($rounds sweeps completed under the kills, $DONE of $TOTAL runs stored before the final resume); resumed: $TOTAL runs, each once, as the reference"
echo "kill-random: PASS"

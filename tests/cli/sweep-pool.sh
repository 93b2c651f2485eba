#!/bin/sh
# The worker pool of `swarmnet sweep -j N` end to end (docs/RESULTS.md,
# "Execution"), every table compared row by row, runs matched by run_key
# (run_id is the order runs finished in) and the measured columns
# (wall_time_s, started_at) left out:
#  1. -j 1, -j 2 and -j 3 give the same database (the one worker of -j 1
#     runs every run after the one before it; with -j 2 and -j 3 each worker
#     runs another subset, in another order);
#  2. SIGKILL of the coordinator mid-sweep, then the same command again:
#     the same database as an uninterrupted sweep, and no worker survives
#     the kill;
#  3. SIGKILL of one worker mid-sweep: the sweep goes on with a new worker,
#     exits 0, the run that worker had is recorded failed ("worker died:
#     signal 9"), every other run is ok, and --retry-failed then gives the
#     same database as an uninterrupted sweep.
#   sweep-pool.sh SWARMNET_BINARY KILL_SWEEP.toml
# KILL_SWEEP.toml: >= 6 runs of ~0.3 s (tests/cli/kill-resume-sweep.toml).
# Exit 0 pass, 1 fail, 77 skipped (no sqlite3 CLI, or a sweep finished
# before it could be killed).
set -u
SWARMNET=${1:?usage: sweep-pool.sh SWARMNET KILL_SWEEP.toml}
KILL_SWEEP=${2:?usage: sweep-pool.sh SWARMNET KILL_SWEEP.toml}
command -v sqlite3 >/dev/null || { echo "sweep-pool: sqlite3 CLI not found"; exit 77; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "sweep-pool: FAIL: $*"; exit 1; }
q() { sqlite3 -batch -noheader "$1" "$2"; }

# Every table; child rows carry their run's run_key instead of run_id.
dump() {
  for t in $(q "$1" "SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name"); do
    cols=$(q "$1" "SELECT group_concat('x.' || name, ', ') FROM pragma_table_info('$t')
      WHERE name NOT IN ('run_id', 'wall_time_s', 'started_at')")
    echo "== $t"
    case $t in
      meta) q "$1" "SELECT key, value FROM meta WHERE key <> 'created_at' ORDER BY 1, 2" ;;
      runs) q "$1" "SELECT $cols FROM runs x ORDER BY x.run_key" ;;
      *) q "$1" "SELECT r.run_key, $cols FROM \"$t\" x JOIN runs r ON r.run_id = x.run_id" | sort ;;
    esac
  done
}
same() {  # A.db B.db WHAT
  dump "$1" >"$1.txt"
  dump "$2" >"$2.txt"
  cmp -s "$1.txt" "$2.txt" || fail "$3: $(diff "$1.txt" "$2.txt" | head -6)"
}

# --- 1. -j 1 = -j 2 = -j 3 ---------------------------------------------------
cat >"$TMP/mix.toml" <<'EOF'
base = "fig2"
name = "pool"
replications = 3
[parameters]
"controller.algorithm" = [1, 2]
"connectivity.enabled" = [false, true]
"run.duration" = [5]
EOF
for j in 1 2 3; do
  "$SWARMNET" sweep "$TMP/mix.toml" --db "$TMP/j$j.db" -j $j >"$TMP/j$j.log" 2>&1 || fail "-j $j: $(tail -3 "$TMP/j$j.log")"
done
[ "$(q "$TMP/j1.db" "SELECT count(*) FROM runs WHERE status = 'ok'")" = 12 ] || fail "-j 1 did not record 12 ok runs"
[ "$(q "$TMP/j1.db" "SELECT count(*) FROM connectivity")" -gt 0 ] || fail "no connectivity rows: the comparison would miss those tables"
same "$TMP/j1.db" "$TMP/j2.db" "-j 2 differs from -j 1"
same "$TMP/j1.db" "$TMP/j3.db" "-j 3 differs from -j 1"
echo "sweep-pool: -j 1, -j 2 and -j 3 give the same database ($(wc -l <"$TMP/j1.db.txt") lines)"

# --- 2. SIGKILL of the coordinator, then resume -----------------------------
"$SWARMNET" sweep "$KILL_SWEEP" --db "$TMP/ref.db" -j 1 >"$TMP/ref.log" 2>&1 || fail "reference: $(tail -3 "$TMP/ref.log")"
TOTAL=$(q "$TMP/ref.db" "SELECT count(*) FROM runs")
# Waits until DB holds at least N runs; 1 if the command PID ended first.
wait_runs() {  # DB N PID
  i=0
  while :; do
    n=$(q "$1" "SELECT count(*) FROM runs" 2>/dev/null || echo 0)
    [ "${n:-0}" -ge "$2" ] && return 0
    kill -0 "$3" 2>/dev/null || return 1
    i=$((i + 1)); [ $i -gt 6000 ] && fail "no run recorded within 300 s"
    sleep 0.05
  done
}
DB=$TMP/killed.db
"$SWARMNET" sweep "$KILL_SWEEP" --db "$DB" -j 2 >"$TMP/k1.log" 2>&1 &
PID=$!
wait_runs "$DB" 2 "$PID" || { wait "$PID"; echo "sweep-pool: SKIP: the sweep finished before it could be killed"; exit 77; }
WORKERS=$(pgrep -P "$PID" | tr '\n' ' ')
[ -n "$WORKERS" ] || fail "the coordinator has no worker processes"
kill -9 "$PID" 2>/dev/null || { wait "$PID"; echo "sweep-pool: SKIP: finished before the kill"; exit 77; }
wait "$PID" 2>/dev/null
sleep 1
# Gone, or a zombie its new parent has not reaped yet.
for w in $WORKERS; do
  st=$(ps -o stat= -p "$w" 2>/dev/null)
  case $st in "" | Z*) ;; *) fail "worker $w survived the coordinator's SIGKILL (state $st)" ;; esac
done
PARTIAL=$(q "$DB" "SELECT count(*) FROM runs")
[ "$PARTIAL" -lt "$TOTAL" ] || { echo "sweep-pool: SKIP: all runs were done at the kill"; exit 77; }
"$SWARMNET" sweep "$KILL_SWEEP" --db "$DB" -j 2 >"$TMP/k2.log" 2>&1 || fail "resume: $(tail -3 "$TMP/k2.log")"
same "$TMP/ref.db" "$DB" "killed and resumed sweep differs from the uninterrupted one"
echo "sweep-pool: coordinator SIGKILL after $PARTIAL of $TOTAL runs, resumed: same database"

# --- 3. SIGKILL of one worker -------------------------------------------------
DB=$TMP/worker-killed.db
"$SWARMNET" sweep "$KILL_SWEEP" --db "$DB" -j 2 >"$TMP/w1.log" 2>&1 &
PID=$!
wait_runs "$DB" 1 "$PID" || { wait "$PID"; echo "sweep-pool: SKIP: the sweep finished before a worker could be killed"; exit 77; }
VICTIM=$(pgrep -P "$PID" | head -1)
[ -n "$VICTIM" ] || fail "no worker to kill"
kill -9 "$VICTIM"
wait "$PID" || fail "the sweep exited non-zero after a worker was killed: $(tail -3 "$TMP/w1.log")"
[ "$(q "$DB" "SELECT count(*) FROM runs")" = "$TOTAL" ] || fail "$(q "$DB" "SELECT count(*) FROM runs") runs recorded, expected $TOTAL"
FAILED=$(q "$DB" "SELECT count(*) FROM runs WHERE status = 'failed' AND error LIKE 'worker died: signal 9%'")
[ "$FAILED" = 1 ] || fail "expected 1 run failed with signal 9, got $FAILED: $(q "$DB" "SELECT error FROM runs WHERE status <> 'ok'")"
[ "$(q "$DB" "SELECT count(*) FROM runs WHERE status = 'ok'")" = $((TOTAL - 1)) ] || fail "not every other run is ok"
"$SWARMNET" sweep "$KILL_SWEEP" --db "$DB" -j 2 --retry-failed >"$TMP/w2.log" 2>&1 || fail "--retry-failed: $(tail -3 "$TMP/w2.log")"
same "$TMP/ref.db" "$DB" "sweep with a killed worker, retried, differs from the uninterrupted one"
echo "sweep-pool: a killed worker cost one run, recorded failed; the sweep went on; --retry-failed completes it"
echo "sweep-pool: PASS"

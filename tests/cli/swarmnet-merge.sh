#!/bin/sh
# `swarmnet merge` end to end (docs/CLI.md, "swarmnet merge"):
#  1. a sweep run in two parts (overlapping: one run number in both) into two
#     databases, merged, holds exactly the runs of the whole sweep run into
#     one database, with the same rows in every table (tables listed from
#     the schema, so tables added later are compared too) and the same flow
#     and trajectory values; merging again adds nothing;
#  2. bad inputs are exit 2, name the file, and leave OUT byte for byte as it
#     was: a missing file, a text file, a newer schema, a completed run with
#     different results under the same key;
#  3. SIGKILL at KILLS seeded random points of a merge into a new OUT and into
#     an existing one: OUT is either as it was (absent, or its old runs) or
#     complete, and passes integrity_check and foreign_key_check.
#   swarmnet-merge.sh SWARMNET_BINARY KILLS SEED
# Exit 0 pass, 1 fail, 77 skipped (no sqlite3 CLI).
set -u
SWARMNET=${1:?usage: swarmnet-merge.sh SWARMNET KILLS SEED}
KILLS=${2:?usage: swarmnet-merge.sh SWARMNET KILLS SEED}
SEED=${3:?usage: swarmnet-merge.sh SWARMNET KILLS SEED}
command -v sqlite3 >/dev/null || { echo "swarmnet-merge: sqlite3 CLI not found"; exit 77; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cd "$TMP" || exit 1
fail() { echo "swarmnet-merge: FAIL: $*"; exit 1; }
q() { sqlite3 -batch -noheader "$1" "$2"; }

sweep_file() {  # NAME RUNS
  printf 'base = "fig2"\nname = "m"\nruns = [%s]\n[parameters]\n"controller.algorithm" = [1, 2]\n"run.duration" = [4, 6]\n' "$2" >"$1"
}
sweep_file a.toml "1, 2"
sweep_file b.toml "2, 3"
sweep_file full.toml "1, 2, 3"
for s in a b full; do
  "$SWARMNET" sweep $s.toml --db $s.db -j 2 >$s.log 2>&1 || fail "sweep $s: $(tail -3 $s.log)"
done
# An ad-hoc run in both parts (the same run: kept once) and one only in b.
"$SWARMNET" run fig2 --set run.duration=3 --db a.db --no-progress >/dev/null || fail "run a"
"$SWARMNET" run fig2 --set run.duration=3 --db b.db --no-progress >/dev/null || fail "run b"
"$SWARMNET" run fig2 --set run.duration=3 --db full.db --no-progress >/dev/null || fail "run full"

# Per run: key, status and the row count of every table with a run_id.
CHILDREN=$(q full.db "SELECT m.name FROM sqlite_schema m WHERE m.type = 'table' AND m.name <> 'runs'
  AND EXISTS (SELECT 1 FROM pragma_table_info(m.name) WHERE name = 'run_id') ORDER BY m.name")
[ -n "$CHILDREN" ] || fail "no child tables found"
SHAPE="SELECT r.sweep, coalesce(r.run_key, 'ad-hoc ' || r.scenario), r.status"
for t in $CHILDREN; do SHAPE="$SHAPE, (SELECT count(*) FROM \"$t\" x WHERE x.run_id = r.run_id)"; done
SHAPE="$SHAPE FROM runs r"
shape() { q "$1" "$SHAPE" | sort; }

# --- 1. split sweep merged = whole sweep ------------------------------------
"$SWARMNET" merge out.db a.db b.db >merge.log 2>&1 || fail "merge: $(cat merge.log)"
grep -q "^merge: 18 runs in 2 inputs: 13 added, 5 already in out.db (identical)" merge.log || fail "summary: $(cat merge.log)"
shape out.db >out.shape
shape full.db >full.shape
cmp -s out.shape full.shape || fail "merged runs differ from the whole sweep: $(diff out.shape full.shape | head -5)"
for t in flows trajectories; do
  case $t in
    flows) COLS="f.flow_id, f.tx_packets, f.rx_packets, f.rx_bytes, f.mean_delay_s" ;;
    *) COLS="f.node, f.snapshot, f.t_s, f.x, f.y, f.alive" ;;
  esac
  DIFF=$(q out.db "ATTACH 'full.db' AS w; SELECT count(*) FROM (
    SELECT coalesce(r.run_key, ''), $COLS FROM runs r JOIN $t f USING (run_id)
    EXCEPT SELECT coalesce(r.run_key, ''), $COLS FROM w.runs r JOIN w.$t f USING (run_id))")
  [ "$DIFF" = 0 ] || fail "$DIFF $t rows differ from the whole sweep"
done
[ "$(q out.db "PRAGMA integrity_check")" = ok ] || fail "integrity_check"
[ -z "$(q out.db "PRAGMA foreign_key_check")" ] || fail "foreign_key_check"
# run_ids are renumbered 1..N in OUT.
[ "$(q out.db "SELECT min(run_id) || ' ' || max(run_id) FROM runs")" = "1 13" ] || fail "run_ids: $(q out.db "SELECT group_concat(run_id) FROM runs")"
# The merged database resumes the sweep: nothing left to run.
"$SWARMNET" sweep full.toml --db out.db >resume.log 2>&1 || fail "resume: $(tail -3 resume.log)"
grep -q "12 already done, 0 ran now" resume.log || fail "resume ran runs: $(tail -1 resume.log)"
DUMP=$(q out.db .dump | sha256sum)
"$SWARMNET" merge out.db a.db b.db full.db >again.log 2>&1 || fail "second merge: $(cat again.log)"
grep -q ": 0 added, 31 already in out.db" again.log || fail "second merge added runs: $(cat again.log)"
[ "$(q out.db .dump | sha256sum)" = "$DUMP" ] || fail "the second merge changed out.db"
echo "swarmnet-merge: split sweep merged equals the whole sweep; merging again adds nothing"

# --- 2. bad input: exit 2, nothing written ---------------------------------
expect2() {  # WHAT MESSAGE-FRAGMENT ARGS...
  what=$1; frag=$2; shift 2
  "$SWARMNET" merge "$@" >bad.out 2>bad.err
  rc=$?
  [ $rc = 2 ] || fail "$what: exit $rc, not 2: $(cat bad.err)"
  grep -qF -- "$frag" bad.err || fail "$what: message lacks '$frag': $(cat bad.err)"
  [ "$(q out.db .dump | sha256sum)" = "$DUMP" ] || fail "$what changed out.db"
}
printf 'not a database\n' >text.db
cp a.db newer.db
q newer.db "UPDATE meta SET value = '99' WHERE key = 'schema_version'; PRAGMA user_version = 99" >/dev/null
cp b.db other.db
q other.db "UPDATE flows SET rx_packets = rx_packets + 1 WHERE run_id = (SELECT min(run_id) FROM runs WHERE run_key LIKE '%|run=2|%')" >/dev/null
expect2 "missing input" "nope.db: no such file" out.db a.db nope.db
expect2 "text file" "text.db" out.db a.db text.db
expect2 "newer schema" "newer.db: results schema version 99 was written by a newer swarmnet" out.db newer.db
expect2 "different results" "with different results (table 'flows')" out.db a.db other.db
expect2 "OUT as input" "is the output database too" out.db a.db out.db
expect2 "no input" "inputs is required" out.db
"$SWARMNET" merge new.db a.db other.db >/dev/null 2>&1 && fail "conflict into a new OUT exited 0"
[ ! -e new.db ] && [ ! -e new.db.partial ] || fail "a failed merge left new.db or new.db.partial"
echo "swarmnet-merge: bad inputs exit 2 with out.db unchanged"

# --- 3. SIGKILL during a merge -----------------------------------------------
now_ms() { date +%s%3N; }
t0=$(now_ms)
"$SWARMNET" merge ref.db a.db b.db >/dev/null 2>&1 || fail "reference merge"
T=$(($(now_ms) - t0))
X=$SEED
# Sets d uniform over 0 .. 1.1 T, from an LCG seeded with SEED (not in a
# $(...) subshell, which would lose the LCG's state).
next_delay() {
  X=$(((X * 1103515245 + 12345) % 2147483648))
  d=$((T * 11 * (X / 65536 % 10000) / 100000))
}
sleep_ms() { sleep "$(($1 / 1000)).$(printf %03d $(($1 % 1000)))"; }
shape a.db >a.shape
unchanged=0; complete=0; i=0
while [ $i -lt "$KILLS" ]; do
  i=$((i + 1))
  # Odd kills: into a new OUT; even kills: into an OUT holding a.db's runs.
  rm -f k.db k.db-wal k.db-shm
  if [ $((i % 2)) = 0 ]; then
    "$SWARMNET" merge k.db a.db >/dev/null 2>&1 || fail "kill $i: preparing k.db"
    BEFORE=$(q k.db .dump | sha256sum)
  fi
  next_delay
  "$SWARMNET" merge k.db a.db b.db >/dev/null 2>&1 &
  pid=$!
  sleep_ms "$d"
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  if [ ! -e k.db ]; then
    [ $((i % 2)) = 1 ] || fail "kill $i at $d ms: the existing OUT vanished"
    unchanged=$((unchanged + 1))
    continue
  fi
  [ "$(q k.db "PRAGMA integrity_check")" = ok ] || fail "kill $i at $d ms: integrity_check"
  [ -z "$(q k.db "PRAGMA foreign_key_check")" ] || fail "kill $i at $d ms: foreign_key_check"
  if [ "$(shape k.db)" = "$(cat out.shape)" ]; then
    complete=$((complete + 1))
  elif [ $((i % 2)) = 0 ] && [ "$(q k.db .dump | sha256sum)" = "$BEFORE" ]; then
    unchanged=$((unchanged + 1))
  else
    fail "kill $i at $d ms: k.db is neither as it was nor complete: $(shape k.db | diff - out.shape | head -3)"
  fi
done
echo "swarmnet-merge: $KILLS kills within 0..1.1 x $T ms: $unchanged left OUT as it was, $complete after the merge completed"
echo "swarmnet-merge: PASS"

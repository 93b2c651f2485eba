#!/usr/bin/env bash
# swarm-scenario.sh SWARMNET: the `swarm` built-in end to end at N = 8 for a
# few simulated seconds: it runs and records the generated world, two runs
# give byte-identical databases (wall time and start time masked), another
# run.seed gives another world, and --show prints a scenario that runs the
# same world.
set -euo pipefail
swarmnet=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
args=(--set swarm.vehicles=8 --set run.duration=4 --no-progress)
dump() {  # the database as text, without the measured times
  sqlite3 "$1" "UPDATE runs SET wall_time_s = NULL, started_at = NULL;" \
    "UPDATE meta SET value = '' WHERE key = 'created_at';" ".dump"
}
"$swarmnet" run swarm "${args[@]}" --db a.db > a.txt
"$swarmnet" run swarm "${args[@]}" --db b.db > b.txt
q() { sqlite3 "$1" "$2"; }
[ "$(q a.db "SELECT scenario || ' ' || algorithm || ' ' || status FROM runs")" = "swarm alg2-inband ok" ] ||
  { echo "runs row: $(q a.db 'SELECT * FROM runs')"; exit 1; }
# 8 vehicles: 2 groups, 18 obstacles, 2 threats, 6 flows, the server.
[ "$(q a.db "SELECT count(*) FROM world WHERE kind = 'start'")" = 8 ] || { echo "starts"; exit 1; }
[ "$(q a.db "SELECT count(*) FROM world WHERE kind = 'obstacle'")" = 18 ] || { echo "obstacles"; exit 1; }
[ "$(q a.db "SELECT count(*) FROM world WHERE kind = 'threat_orbit'")" = 2 ] || { echo "threats"; exit 1; }
[ "$(q a.db "SELECT count(*) FROM flows")" = 6 ] || { echo "flows"; exit 1; }
[ "$(q a.db "SELECT value FROM params WHERE name = 'swarm.vehicles'")" = 8 ] || { echo "params"; exit 1; }
rx=$(q a.db "SELECT sum(rx_packets) FROM flows")
[ "$rx" -gt 0 ] || { echo "no flow delivered a packet"; exit 1; }
tx=$(q a.db "SELECT value FROM node_stats WHERE layer = 'channel' AND name = 'transmissions'")
del=$(q a.db "SELECT value FROM node_stats WHERE layer = 'channel' AND name = 'deliveries'")
python3 -c "import sys; t, d = float('$tx'), float('$del'); sys.exit(0 if t > 0 and d >= t else 1)" ||
  { echo "channel counters: transmissions $tx, deliveries $del"; exit 1; }
dump a.db > a.sql
dump b.db > b.sql
cmp -s a.sql b.sql || { echo "two runs of the same scenario differ:"; diff a.sql b.sql | head -20; exit 1; }
# The summaries, but for the wall time and the database's name.
strip() { sed -E -e 's/wall [0-9.]+ s/wall X s/' -e 's/ in [ab][.]db$//' "$1"; }
[ "$(strip a.txt)" = "$(strip b.txt)" ] || { echo "the summaries differ"; diff a.txt b.txt; exit 1; }
# Another seed: another world (the obstacles move).
"$swarmnet" run swarm "${args[@]}" --seed 2 --db c.db > /dev/null
w() { q "$1" "SELECT group_concat(x || ',' || y, ' ') FROM world WHERE kind = 'obstacle'"; }
[ "$(w a.db)" != "$(w c.db)" ] || { echo "run.seed does not change the generated world"; exit 1; }
# --show prints a file that makes the same world.
"$swarmnet" scenarios --show swarm --set swarm.vehicles=8 --set run.duration=4 > s.toml
"$swarmnet" run s.toml --no-progress --db d.db > /dev/null
[ "$(w a.db)" = "$(w d.db)" ] || { echo "--show output builds another world"; exit 1; }
# Above 253 nodes the addresses leave 10.0.0.0/24: the connectivity
# monitor's address map must use the same (shorter) prefix as the stack.
"$swarmnet" run swarm --set swarm.vehicles=300 --set swarm.flows_per_group=0 \
  --set controller.algorithm=1 --set run.duration=1 --set connectivity.enabled=true \
  --set connectivity.max_eigen_nodes=100 --no-progress --db big.db > big.txt ||
  { echo "swarm N=300 with connectivity.enabled failed:"; cat big.txt; exit 1; }
[ "$(q big.db "SELECT count(*) FROM connectivity WHERE lambda2 IS NULL AND links > 0")" = 2 ] ||
  { echo "N=300: expected 2 connectivity rows with links and lambda2 NULL"; exit 1; }
echo "swarm N=8: recorded, identical across two runs, seed-dependent, round trip through --show; N=300 with connectivity"

#!/usr/bin/env bash
# The replay viewer end to end in headless Chromium (docs/VIEWER.md):
#
#   run-replay-test.sh SWARMNET SOURCE_DIR WORK_DIR fig2|relays|swarm1000
#
# fig2: records the Fig. 2 run, replays it as recorded (the link, route and
#   connectivity layers must show as absent), records it again with the link
#   graph on (connectivity.enabled, record_links) and replays that with those
#   layers; replay-test.mjs checks both pages (console
#   clean, vehicles/obstacles/threats drawn, play, slider, step, keys, hover)
#   and saves WORK_DIR/replay-fig2.png; the relay layer must show as absent.
# relays: a 20 s run of examples/scenarios/fig3-relays.toml (an AV is
#   dispatched at 3 s) replayed: the AVs drawn (as many as relay_nodes
#   rows, not counted as vehicles), request marks, a dispatch, AV hover
#   details; saves WORK_DIR/replay-relays.png.
# swarm1000: a real 1 000-vehicle, 21-snapshot run of the swarm scenario
#   (no flows, Algorithm 1, 20 s, connectivity.enabled with lambda2
#   skipped) replayed and played for 300 frames; prints the page's size and
#   the frame times, and fails if a frame takes 250 ms or more to draw on
#   average (a bound meant to catch a regression to per-vehicle DOM or
#   unbatched drawing, not a performance claim).
#
# Exit 0 pass, 1 fail, 77 skipped: /usr/bin/chromium, node or playwright-core
# (tests/browser/node_modules, from scripts/install-deps) is missing. With
# SWARMNET_BROWSER_TEST_REQUIRED=1 (scripts/test sets it) a missing tool is a
# failure instead.
set -euo pipefail
SWARMNET=$1 SRC=$2 WORK=$3 MODE=$4
HERE="$SRC/tests/browser"
skip() {
  if [ "${SWARMNET_BROWSER_TEST_REQUIRED:-0}" = 1 ]; then
    echo "FAIL: $1 (SWARMNET_BROWSER_TEST_REQUIRED=1)" >&2
    exit 1
  fi
  echo "SKIP: $1"
  exit 77
}
[ -x /usr/bin/chromium ] || skip "no /usr/bin/chromium (Debian package chromium; scripts/install-deps installs it)"
command -v node >/dev/null || skip "no node (Debian package nodejs; scripts/install-deps installs it)"
[ -f "$HERE/node_modules/playwright-core/package.json" ] ||
  skip "no playwright-core in $HERE/node_modules (scripts/install-deps runs npm ci there)"
command -v sqlite3 >/dev/null || skip "no sqlite3"

rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK"
count() { sqlite3 "$1" "$2"; }
case "$MODE" in
  fig2)
    "$SWARMNET" run fig2 --db fig2.db --no-progress >run.txt
    V=$(count fig2.db "SELECT count(DISTINCT node) FROM trajectories WHERE run_id = 1")
    O=$(count fig2.db "SELECT count(*) FROM world WHERE run_id = 1 AND kind = 'obstacle'")
    T=$(count fig2.db "SELECT count(DISTINCT threat) FROM threat_snapshots WHERE run_id = 1")
    "$SWARMNET" replay fig2.db --out plain.html
    node "$HERE/replay-test.mjs" plain.html --vehicles "$V" --obstacles "$O" --threats "$T" --links no \
      --relays 0
    # The same run with the link graph recorded (connectivity.*): the link,
    # route and connectivity layers from the simulator's own tables.
    "$SWARMNET" run fig2 --set connectivity.enabled=true --set connectivity.record_links=true \
      --db links.db --no-progress >run-links.txt
    [ "$(count links.db "SELECT count(*) FROM connectivity")" -gt 0 ] || { echo "FAIL: no connectivity rows" >&2; exit 1; }
    "$SWARMNET" replay links.db --run 1 --out links.html
    node "$HERE/replay-test.mjs" links.html --vehicles "$V" --obstacles "$O" --threats "$T" \
      --links yes --screenshot "$WORK/replay-fig2.png"
    ;;
  relays)
    # Fig. 3 with event-triggered aerial relays, 20 s: the first dispatch is
    # at 3 s, requests (with retransmissions) and acks follow.
    "$SWARMNET" run "$SRC/examples/scenarios/fig3-relays.toml" --set run.duration=20 \
      --db relays.db --no-progress >run.txt
    A=$(count relays.db "SELECT count(*) FROM relay_nodes WHERE run_id = 1")
    V=$(count relays.db "SELECT count(DISTINCT node) FROM trajectories WHERE run_id = 1
      AND node NOT IN (SELECT node FROM relay_nodes WHERE run_id = 1)")
    O=$(count relays.db "SELECT count(*) FROM world WHERE run_id = 1 AND kind = 'obstacle'")
    T=$(count relays.db "SELECT count(DISTINCT threat) FROM threat_snapshots WHERE run_id = 1")
    [ "$A" -gt 0 ] || { echo "FAIL: no relay_nodes rows" >&2; exit 1; }
    [ "$(count relays.db "SELECT count(*) FROM relay_events WHERE run_id = 1 AND kind = 'dispatch'")" -gt 0 ] ||
      { echo "FAIL: no dispatch in relay_events" >&2; exit 1; }
    "$SWARMNET" replay relays.db --out relays.html
    node "$HERE/replay-test.mjs" relays.html --vehicles "$V" --obstacles "$O" --threats "$T" \
      --links no --relays "$A" --screenshot "$WORK/replay-relays.png"
    ;;
  swarm1000)
    # A real 1 000-vehicle run of the swarm scenario, kept cheap: no flows,
    # Algorithm 1 (no knowledge exchange), 20 s (21 snapshots), the link
    # graph measured every snapshot (links only; lambda2 is skipped above
    # 500 nodes, so NULL).
    "$SWARMNET" run swarm --set swarm.vehicles=1000 --set swarm.flows_per_group=0 \
      --set controller.algorithm=1 --set run.duration=20 --set connectivity.enabled=true \
      --set connectivity.max_eigen_nodes=500 --db swarm.db --no-progress >run.txt
    V=$(count swarm.db "SELECT count(DISTINCT node) FROM trajectories WHERE run_id = 1")
    O=$(count swarm.db "SELECT count(*) FROM world WHERE run_id = 1 AND kind = 'obstacle'")
    T=$(count swarm.db "SELECT count(DISTINCT threat) FROM threat_snapshots WHERE run_id = 1")
    [ "$V" = 1000 ] || { echo "FAIL: $V vehicles in the run, expected 1000" >&2; exit 1; }
    [ "$(count swarm.db "SELECT count(*) FROM connectivity WHERE run_id = 1 AND lambda2 IS NULL")" -gt 0 ] ||
      { echo "FAIL: lambda2 should be NULL above connectivity.max_eigen_nodes" >&2; exit 1; }
    "$SWARMNET" replay swarm.db --run 1 --out swarm1000.html
    echo "page size: $(stat -c %s swarm1000.html) bytes"
    node "$HERE/replay-test.mjs" swarm1000.html --vehicles "$V" --obstacles "$O" --threats "$T" \
      --links yes --routes no --relays 0 --measure 300 | tee browser.txt
    python3 - browser.txt <<'PY'
import json, sys
line = [l for l in open(sys.argv[1]) if l.startswith("frame-times ")][0]
m = json.loads(line.split(" ", 1)[1])
print(f"mean draw {m['mean_draw_ms']:.1f} ms, worst {m['max_draw_ms']:.1f} ms, "
      f"mean requestAnimationFrame interval {m['mean_interval_ms']:.1f} ms over {m['frames']} frames")
sys.exit(0 if m["mean_draw_ms"] < 250 else 1)
PY
    ;;
  *)
    echo "run-replay-test.sh: unknown mode '$MODE' (allowed: fig2, relays, swarm1000)" >&2
    exit 2
    ;;
esac

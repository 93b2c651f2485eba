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
#   details, the panel's relay chart (requests per snapshot adding up to
#   the database's); saves WORK_DIR/replay-relays.png.
# swarm1000: a real 1 000-vehicle, 21-snapshot run of the swarm scenario
#   (no flows, Algorithm 1, 20 s, connectivity.enabled with lambda2
#   skipped) replayed (with a sample of its link rows checked against the
#   page's decoded links) and played for 150 frames, then profiled layer by
#   layer (frame-profile.mjs, WORK_DIR/frame-profile.json); prints the page's
#   size and the frame times, and fails if the mean draw time or the median
#   interval between frames reaches 250 ms or the renderer's CPU time per
#   frame 100 ms (bounds meant to catch a regression to per-vehicle DOM,
#   unbatched or wide-line drawing, not performance claims).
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
# link_snapshots rows of run 1 (every EVERY-th, and the first and last) for
# replay-test.mjs --link-rows.
link_rows() {
  sqlite3 "$1" "SELECT snapshot, a, b, success_ab, success_ba, snr_ab_db, snr_ba_db, path_loss_db,
    obstruction_db, linked, bridge FROM (SELECT *, row_number() OVER (ORDER BY snapshot, a, b) AS n,
    count(*) OVER () AS total FROM link_snapshots WHERE run_id = 1)
    WHERE n % $2 = 0 OR n = 1 OR n = total"
}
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
    link_rows links.db 1 >link-rows.txt
    node "$HERE/replay-test.mjs" links.html --vehicles "$V" --obstacles "$O" --threats "$T" \
      --links yes --link-rows link-rows.txt --screenshot "$WORK/replay-fig2.png"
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
    R=$(count relays.db "SELECT count(*) FROM relay_events WHERE run_id = 1 AND kind = 'request'
      AND t_s <= (SELECT max(t_s) FROM trajectories WHERE run_id = 1)")
    node "$HERE/replay-test.mjs" relays.html --vehicles "$V" --obstacles "$O" --threats "$T" \
      --links no --relays "$A" --relay-requests "$R" --screenshot "$WORK/replay-relays.png"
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
    link_rows swarm.db 997 >link-rows.txt
    node "$HERE/replay-test.mjs" swarm1000.html --vehicles "$V" --obstacles "$O" --threats "$T" \
      --links yes --routes no --link-rows link-rows.txt --relays 0 --measure 150 | tee browser.txt
    # Layer by layer (docs/VIEWER.md, "Frame times"); scripts/viewer-frame-table
    # renders frame-profile.json into the docs.
    node "$HERE/frame-profile.mjs" swarm1000.html --frames 100 --json frame-profile.json \
      --label "browser.replay-swarm1000" >/dev/null
    python3 - browser.txt frame-profile.json <<'PY'
import json, sys
line = [l for l in open(sys.argv[1]) if l.startswith("frame-times ")][0]
m = json.loads(line.split(" ", 1)[1])
p = json.load(open(sys.argv[2]))
allc = [c for c in p["configs"] if c["name"].startswith("all layers")]
cpu = min(c["played"]["renderer_cpu_ms_per_frame"] for c in allc)
print(f"mean draw {m['mean_draw_ms']:.1f} ms, worst {m['max_draw_ms']:.1f} ms, "
      f"median requestAnimationFrame interval {m['median_interval_ms']:.1f} ms "
      f"(mean {m['mean_interval_ms']:.1f}) over {m['frames']} frames; renderer CPU {cpu:.1f} ms per frame, "
      f"load average {p['load_average_1min'][0]:.1f}")
# Regression guards, not performance claims: the script's own time, the
# median interval, and the renderer's CPU time per frame (which the
# machine's load does not inflate; 180-260 ms before the frame was made
# cheap, 26-39 ms after: docs/VIEWER.md, "Frame times").
ok = m["mean_draw_ms"] < 250 and m["median_interval_ms"] < 250 and cpu < 100
sys.exit(0 if ok else 1)
PY
    ;;
  *)
    echo "run-replay-test.sh: unknown mode '$MODE' (allowed: fig2, relays, swarm1000)" >&2
    exit 2
    ;;
esac

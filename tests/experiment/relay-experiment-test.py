#!/usr/bin/env python3
"""ctest validation.relay-experiment: scripts/relay-experiment on a short
version of the shadowing experiment (docs/EXPERIMENT-SHADOWING.md), then
end-to-end checks of each remedy's runs in the database it made.

Usage: relay-experiment-test.py SOURCE_DIR SWARMNET SCRATCH_DIR

1. The script, with --runs 2 --duration 20 --json, exits 0 and reports every
   quantity for every remedy and loss level: a finite mean, and a finite
   interval where it has two runs. A delivery in shadowed snapshots may have
   fewer runs only where the reference run has no shadowed snapshot for that
   flow (and then exactly that many fewer).
2. Each remedy did what its keys say, in a way that fails if the key were
   ignored: (a) no AV node anywhere; (b) every AV that flies is dispatched at
   t = 0, is a vertex of the link graph from the first snapshot and its links
   are judged line of sight (no obstruction loss); (c) no AV flies before the
   first request, and requests were sent; (d) the trajectories differ from
   (a)'s of the same run number; the loss runs lost receptions to the rule
   and, at p = 0.5, their vehicles received fewer knowledge messages than
   (a)'s and moved otherwise than in the loss-free run of the same run
   number, under (a) and under (d).
3. shadowing-lossy.toml is shadowing.toml plus its fault rule (the two print
   the same apart from the name and the [[faults]] table).
"""
import json
import math
import os
import sqlite3
import subprocess
import sys


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def main():
    src, swarmnet, scratch = sys.argv[1:4]
    os.makedirs(scratch, exist_ok=True)
    db_path = os.path.join(scratch, "shadowing-short.db")
    js_path = os.path.join(scratch, "shadowing-short.json")
    for p in (db_path, db_path + "-wal", db_path + "-shm", js_path):
        if os.path.exists(p):
            os.remove(p)
    env = dict(os.environ, SWARMNET=swarmnet)
    script = os.path.join(src, "scripts", "relay-experiment")
    done = subprocess.run([script, "--runs", "2", "--duration", "20", "--jobs", "2", "--json", js_path,
                           db_path], env=env, capture_output=True, text=True)
    if done.returncode != 0:
        print(done.stdout, done.stderr)
        fail(f"relay-experiment exited {done.returncode}")
    out = done.stdout
    res = json.load(open(js_path))

    # 1. every row and column, with finite values.
    for label in ("(a) no relays", "(b) always-on relays", "(c) event-triggered relays",
                  "(d) communication-aware control", "(e) connectivity maintenance",
                  "(f) event-triggered relays, all criteria", "p = 0 ", "p = 0.2 ", "p = 0.5 "):
        if label not in out:
            fail(f"no row {label!r} in the script's tables")
    if set(res["remedies"]) != {"none", "always", "event", "link", "connectivity", "event-all"}:
        fail(f"remedies {sorted(res['remedies'])}")
    if set(res["loss"]) != {f"{k}:{p}" for k in ("none", "link") for p in ("0", "0.2", "0.5")}:
        fail(f"loss levels {sorted(res['loss'])}")
    ref = res["remedies"]["none"]
    for f in res["flows"]:
        if ref[f"n_shadow_{f}"]["n"] != 2:
            fail(f"flow {f}: shadowed-snapshot counts of {ref[f'n_shadow_{f}']['n']} reference runs")
    with_shadow = {}
    con = sqlite3.connect(db_path)

    def check(group, name, metrics, q):
        for m in metrics:
            st = q.get(m)
            if st is None:
                fail(f"{group} {name}: no {m}")
            n_expected = q["runs"]
            if m.startswith("deliv_shadow_"):
                n_expected = with_shadow[int(m.rsplit("_", 1)[1])]
            if st["n"] != n_expected:
                fail(f"{group} {name}: {m} over {st['n']} runs, expected {n_expected}")
            if n_expected == 0:
                continue
            if not math.isfinite(st["mean"]):
                fail(f"{group} {name}: {m} mean {st['mean']}")
            if n_expected >= 2 and not math.isfinite(st["half"]):
                fail(f"{group} {name}: {m} interval {st['half']}")

    # Reference runs with at least one shadowed snapshot of each flow.
    for f in res["flows"]:
        with_shadow[f] = sum(1 for x in ref[f"n_shadow_{f}"]["values"] if x > 0)
    if with_shadow[1] != 2 or with_shadow[2] != 2:
        fail(f"flows 1 and 2 (across the obstacles) should be shadowed in both runs: {with_shadow}")
    for key, q in res["remedies"].items():
        check("remedy", key, res["metrics"], q)
    for level, q in res["loss"].items():
        check("loss level", level, res["loss_metrics"], q)

    # 2. each remedy end to end, in the database.
    def run_ids(sweep):
        return dict(con.execute("SELECT run, run_id FROM runs WHERE sweep = ? AND status = 'ok'",
                                (sweep,)).fetchall())
    n = 4  # vehicles; the center is node 4, AVs 5, 6
    none, always, event, link = (run_ids(f"shadowing-{k}-2-runs-20s") for k in ("none", "always", "event", "link"))
    for r, rid in none.items():
        for table in ("relay_nodes", "relay_events"):
            if con.execute(f"SELECT COUNT(*) FROM {table} WHERE run_id = ?", (rid,)).fetchone()[0]:
                fail(f"none run {r}: rows in {table}")
        if con.execute("SELECT COUNT(*) FROM trajectories WHERE run_id = ? AND node > ?", (rid, n)).fetchone()[0]:
            fail(f"none run {r}: an AV trajectory")
        snaps = con.execute("SELECT COUNT(DISTINCT snapshot) FROM trajectories WHERE run_id = ?", (rid,)).fetchone()[0]
        if con.execute("SELECT COUNT(*) FROM connectivity WHERE run_id = ?", (rid,)).fetchone()[0] != snaps:
            fail(f"none run {r}: not one connectivity row per snapshot")
    for r, rid in always.items():
        disp = con.execute("SELECT node, t_s FROM relay_events WHERE run_id = ? AND kind = 'dispatch'",
                           (rid,)).fetchall()
        if not disp or any(t != 0 for _, t in disp):
            fail(f"always run {r}: dispatches {disp}, expected all at t = 0")
        av = disp[0][0]
        first = con.execute("SELECT nodes FROM connectivity WHERE run_id = ? AND snapshot = 1", (rid,)).fetchone()[0]
        if first != n + 1 + len(disp):
            fail(f"always run {r}: {first} vertices at snapshot 1, expected {n + 1 + len(disp)} (AVs counted)")
        rows = con.execute("SELECT obstruction_db FROM link_snapshots WHERE run_id = ? AND (a = ? OR b = ?)",
                           (rid, av, av)).fetchall()
        if not rows or any(o != 0 for (o,) in rows):
            fail(f"always run {r}: AV {av} links {rows[:5]}: expected line of sight (0 dB obstruction)")
        if con.execute("SELECT COUNT(*) FROM relay_events WHERE run_id = ? AND kind = 'request'",
                       (rid,)).fetchone()[0]:
            fail(f"always run {r}: requests sent (always-on needs none)")
    for r, rid in event.items():
        ev = con.execute("SELECT t_s, kind FROM relay_events WHERE run_id = ? ORDER BY t_s, rowid",
                         (rid,)).fetchall()
        req = [t for t, k in ev if k == "request"]
        disp = [t for t, k in ev if k == "dispatch"]
        if not req:
            fail(f"event run {r}: no request")
        if disp and min(disp) < min(req):
            fail(f"event run {r}: dispatch at {min(disp)} before the first request at {min(req)}")
        if con.execute("SELECT value FROM node_stats WHERE run_id = ? AND node = ? AND layer = 'relay' "
                       "AND name = 'relay_requests_sent'", (rid, n)).fetchone()[0] <= 0:
            fail(f"event run {r}: relay_requests_sent is 0")

    # (f): the requests carry the new reason bits' criteria in their params.
    for r, rid in run_ids("shadowing-event-all-2-runs-20s").items():
        crit = con.execute("SELECT value FROM params WHERE run_id = ? AND name = 'relays.criteria'",
                           (rid,)).fetchone()
        if crit is None or crit[0] != "loss,discovery,articulation,snr_margin":
            fail(f"event-all run {r}: relays.criteria {crit}")
        if not con.execute("SELECT COUNT(*) FROM relay_events WHERE run_id = ? AND kind = 'request'",
                           (rid,)).fetchone()[0]:
            fail(f"event-all run {r}: no request")

    def path(rid):
        return con.execute("SELECT node, snapshot, x, y FROM trajectories WHERE run_id = ? AND node < ? "
                           "ORDER BY node, snapshot", (rid, n)).fetchall()
    for r, rid in link.items():
        if con.execute("SELECT value FROM params WHERE run_id = ? AND name = 'controller.weights.link'",
                       (rid,)).fetchone()[0] != "1":
            fail(f"link run {r}: controller.weights.link is not 1")
        a, b = path(rid), path(none[r])
        if a == b:
            fail(f"link run {r}: trajectories equal to the no-relay run's: the link term did nothing")
    for r, rid in run_ids("shadowing-connectivity-2-runs-20s").items():
        if con.execute("SELECT value FROM params WHERE run_id = ? AND name = "
                       "'controller.weights.connectivity'", (rid,)).fetchone()[0] != "1000":
            fail(f"connectivity run {r}: controller.weights.connectivity is not 1000")
        if path(rid) == path(none[r]):
            fail(f"connectivity run {r}: trajectories equal to the no-relay run's: the term did nothing")
    for rid, r, p in con.execute("SELECT r.run_id, r.run, p.value FROM runs r JOIN params p ON "
                                 "p.run_id = r.run_id AND p.name = 'faults.0.probability' WHERE "
                                 "r.sweep = 'shadowing-loss-2-runs-20s'").fetchall():
        dropped = con.execute("SELECT dropped FROM faults WHERE run_id = ?", (rid,)).fetchone()[0]
        if dropped <= 0:
            fail(f"loss run {r} p = {p}: the rule dropped nothing")

        def received(i):
            return con.execute("SELECT value FROM node_stats WHERE run_id = ? AND node = ? AND "
                               "layer = 'control' AND name = 'messages_received'", (i, n)).fetchone()[0]
        # At p = 0.2 the count can even rise (dropped data frames leave more
        # air to the broadcasts); at p = 0.5 every reception is halved.
        if p == "0.5" and not received(rid) < received(none[r]):
            fail(f"loss run {r} p = {p}: {received(rid)} knowledge messages received, "
                 f"not fewer than the loss-free run's {received(none[r])}")

    # The loss changes where the vehicles go: at p = 0.5 each loss run's
    # trajectories differ from its loss-free reference (a)/(d) of the same
    # run number (equal ones would mean the lost knowledge changed nothing).
    for sweep, ref_runs in (("shadowing-loss-2-runs-20s", none), ("shadowing-link-loss-2-runs-20s", link)):
        for rid, r in con.execute("SELECT r.run_id, r.run FROM runs r JOIN params p ON p.run_id = r.run_id "
                                  "AND p.name = 'faults.0.probability' AND p.value = '0.5' WHERE r.sweep = ?",
                                  (sweep,)).fetchall():
            if path(rid) == path(ref_runs[r]):
                fail(f"{sweep} run {r} p = 0.5: trajectories equal to the loss-free run's")

    # 3. the lossy base is the base plus the rule.
    def show(name):
        return subprocess.run([swarmnet, "scenarios", "--show", os.path.join(src, "examples", "scenarios", name)],
                              capture_output=True, text=True, check=True).stdout
    base, lossy = show("shadowing.toml"), show("shadowing-lossy.toml")
    cut = lossy.find("\n[[faults]]")
    if cut < 0:
        fail("shadowing-lossy.toml prints no [[faults]] table")
    strip = lambda t: "\n".join(l for l in t.splitlines() if not l.startswith("name = "))  # noqa: E731
    if strip(lossy[:cut]) != strip(base):
        fail("shadowing-lossy.toml differs from shadowing.toml in more than its name and fault rule")
    print("ok: relay-experiment short run, every remedy and loss level checked")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Test fixtures for the replay viewer (tests/browser/, docs/VIEWER.md).

  make-fixture.py links DB RUN_ID
      Adds the connectivity tables of results schema 3 (link_snapshots,
      connectivity, articulation_points, route_snapshots; the columns agreed
      in docs/RESULTS.md) to DB if it lacks them, and fills them for run
      RUN_ID from its recorded trajectories. The values come from a SIMPLE
      STAND-IN MODEL, not from swarmnet's radio: a frame success rate that
      falls off with distance, 8 dB of obstruction loss per obstacle the
      segment crosses, the largest-component graph's lambda2, bridges and
      articulation points, and each flow's shortest path over the links that
      are up as its "route". It exists so the viewer's link, route and
      connectivity layers are exercised before the simulator records these
      tables itself; the test switches to real rows once it does.

  make-fixture.py swarm DB VEHICLES SNAPSHOTS
      Appends a synthetic run (scenario "synthetic-swarm") of VEHICLES
      vehicles over SNAPSHOTS snapshots to DB, a database swarmnet created:
      vehicles on a 6 m grid drift towards a target on a 400 m x 400 m
      area past obstacles, two threats orbit, three flows carry made-up throughput,
      and links (the same stand-in model) join vehicles closer than 8 m.
      For the frame-time measurement of 1 000 vehicles. Prints the run_id.

Deterministic: the same arguments give the same rows.
"""
import math
import sqlite3
import sys

SCHEMA3_CONNECTIVITY = """
CREATE TABLE IF NOT EXISTS link_snapshots (
  run_id INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  snapshot INTEGER NOT NULL, a INTEGER NOT NULL, b INTEGER NOT NULL,
  success_ab REAL, success_ba REAL, snr_ab_db REAL, snr_ba_db REAL,
  path_loss_db REAL, obstruction_db REAL,
  linked INTEGER NOT NULL CHECK (linked IN (0, 1)),
  bridge INTEGER NOT NULL CHECK (bridge IN (0, 1)),
  UNIQUE (run_id, snapshot, a, b));
CREATE TABLE IF NOT EXISTS connectivity (
  run_id INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  snapshot INTEGER NOT NULL, t_s REAL, nodes INTEGER, links INTEGER, components INTEGER,
  largest_component INTEGER, lambda2 REAL, lambda2_weighted REAL, bridges INTEGER,
  articulation_points INTEGER, UNIQUE (run_id, snapshot));
CREATE TABLE IF NOT EXISTS articulation_points (
  run_id INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  snapshot INTEGER NOT NULL, node INTEGER NOT NULL, UNIQUE (run_id, snapshot, node));
CREATE TABLE IF NOT EXISTS route_snapshots (
  run_id INTEGER NOT NULL REFERENCES runs (run_id) ON DELETE CASCADE,
  flow_id INTEGER NOT NULL, snapshot INTEGER NOT NULL, hops INTEGER, path TEXT,
  UNIQUE (run_id, flow_id, snapshot));
"""

LINK_THRESHOLD = 0.5  # "linked": success above this both ways


def success_of(distance, obstruction_db, range_m):
    """Stand-in frame success rate: 1 well inside range_m, 0 well beyond."""
    margin = (range_m - distance) / (0.08 * range_m) - obstruction_db / 4.0
    return 1.0 / (1.0 + math.exp(-margin))


def crosses_circle(ax, ay, bx, by, cx, cy, r):
    dx, dy = bx - ax, by - ay
    l2 = dx * dx + dy * dy
    t = 0.0 if l2 == 0 else max(0.0, min(1.0, ((cx - ax) * dx + (cy - ay) * dy) / l2))
    qx, qy = ax + t * dx - cx, ay + t * dy - cy
    return qx * qx + qy * qy < r * r


def components_of(nodes, adj):
    seen, comps = set(), []
    for n in nodes:
        if n in seen:
            continue
        stack, comp = [n], []
        seen.add(n)
        while stack:
            u = stack.pop()
            comp.append(u)
            for v in adj[u]:
                if v not in seen:
                    seen.add(v)
                    stack.append(v)
        comps.append(comp)
    return comps


def bridges_and_cut_vertices(nodes, adj):
    """Tarjan's low-link, iterative."""
    disc, low, parent = {}, {}, {}
    bridges, cuts = set(), set()
    timer = 0
    for root in nodes:
        if root in disc:
            continue
        disc[root] = low[root] = timer
        timer += 1
        parent[root] = None
        children = 0
        stack = [(root, iter(sorted(adj[root])))]
        while stack:
            u, it = stack[-1]
            advanced = False
            for v in it:
                if v not in disc:
                    parent[v] = u
                    disc[v] = low[v] = timer
                    timer += 1
                    if u == root:
                        children += 1
                    stack.append((v, iter(sorted(adj[v]))))
                    advanced = True
                    break
                if v != parent[u]:
                    low[u] = min(low[u], disc[v])
            if advanced:
                continue
            stack.pop()
            p = parent[u]
            if p is not None:
                low[p] = min(low[p], low[u])
                if low[u] > disc[p]:
                    bridges.add((min(p, u), max(p, u)))
                if parent[p] is not None and low[u] >= disc[p]:
                    cuts.add(p)
        if children > 1:
            cuts.add(root)
    return bridges, cuts


def lambda2_of(comp, weight):
    """Second-smallest Laplacian eigenvalue of the component (Jacobi; small graphs only)."""
    n = len(comp)
    if n < 2:
        return 0.0
    index = {u: i for i, u in enumerate(comp)}
    a = [[0.0] * n for _ in range(n)]
    for (u, v), w in weight.items():
        if u in index and v in index:
            i, j = index[u], index[v]
            a[i][j] -= w
            a[j][i] -= w
            a[i][i] += w
            a[j][j] += w
    for _ in range(100):
        off = max((abs(a[i][j]), i, j) for i in range(n) for j in range(n) if i != j)
        if off[0] < 1e-12:
            break
        _, p, q = off
        theta = 0.5 * math.atan2(2 * a[p][q], a[q][q] - a[p][p])
        c, s = math.cos(theta), math.sin(theta)
        for k in range(n):
            akp, akq = a[k][p], a[k][q]
            a[k][p], a[k][q] = c * akp - s * akq, s * akp + c * akq
        for k in range(n):
            apk, aqk = a[p][k], a[q][k]
            a[p][k], a[q][k] = c * apk - s * aqk, s * apk + c * aqk
    return sorted(a[i][i] for i in range(n))[1]


def shortest_path(adj, src, dst):
    prev, frontier = {src: None}, [src]
    while frontier:
        nxt = []
        for u in frontier:
            for v in sorted(adj[u]):
                if v not in prev:
                    prev[v] = u
                    nxt.append(v)
        frontier = nxt
    if dst not in prev:
        return []
    path, u = [], dst
    while u is not None:
        path.append(u)
        u = prev[u]
    return path[::-1]


def fill_links(db, run_id, range_m, with_lambda2=True, neighbour_cell=None):
    db.executescript(SCHEMA3_CONNECTIVITY)
    for table in ("link_snapshots", "connectivity", "articulation_points", "route_snapshots"):
        db.execute(f"DELETE FROM {table} WHERE run_id = ?", (run_id,))
    obstacles = db.execute(
        "SELECT x, y, radius FROM world WHERE run_id = ? AND kind = 'obstacle'", (run_id,)).fetchall()
    server = db.execute(
        "SELECT id, x, y FROM world WHERE run_id = ? AND kind = 'server'", (run_id,)).fetchone()
    flows = db.execute("SELECT flow_id, src_node, dst_node FROM flows WHERE run_id = ?",
                       (run_id,)).fetchall()
    snaps = {}
    for node, k, t, x, y, alive in db.execute(
            "SELECT node, snapshot, t_s, x, y, alive FROM trajectories WHERE run_id = ?",
            (run_id,)):
        s = snaps.setdefault(k, {"t": t, "pos": {}})
        if alive and x is not None:
            s["pos"][node] = (x, y)
    for k in sorted(snaps):
        pos = dict(snaps[k]["pos"])
        if server:
            pos[server[0]] = (server[1], server[2])
        nodes = sorted(pos)
        pairs = []
        if neighbour_cell:
            grid = {}
            for n in nodes:
                grid.setdefault((int(pos[n][0] // neighbour_cell), int(pos[n][1] // neighbour_cell)), []).append(n)
            for (gx, gy), members in grid.items():
                for dx in (-1, 0, 1):
                    for dy in (-1, 0, 1):
                        for a in members:
                            for b in grid.get((gx + dx, gy + dy), ()):
                                if a < b:
                                    pairs.append((a, b))
        else:
            pairs = [(a, b) for i, a in enumerate(nodes) for b in nodes[i + 1:]]
        rows, adj, weight = [], {n: set() for n in nodes}, {}
        for a, b in sorted(pairs):
            (ax, ay), (bx, by) = pos[a], pos[b]
            d = math.hypot(bx - ax, by - ay)
            if neighbour_cell and d > range_m:
                continue
            obstruction = 8.0 * sum(crosses_circle(ax, ay, bx, by, *o) for o in obstacles)
            s_ab = success_of(d, obstruction, range_m)
            s_ba = success_of(d * 1.02, obstruction, range_m)  # a slightly asymmetric pair
            if max(s_ab, s_ba) < 1e-3:
                continue
            path_loss = 46.7 + 30.0 * math.log10(max(d, 1.0))
            snr = 20.0 - 96.0 + 101.0 - path_loss - obstruction
            linked = s_ab > LINK_THRESHOLD and s_ba > LINK_THRESHOLD
            rows.append([k, a, b, s_ab, s_ba, snr, snr - 0.2, path_loss, obstruction, int(linked), 0])
            if linked:
                adj[a].add(b)
                adj[b].add(a)
                weight[(a, b)] = min(s_ab, s_ba)
        # Connectivity of the vehicles (the server's links are drawn, not counted).
        vnodes = [n for n in nodes if not server or n != server[0]]
        vadj = {n: {m for m in adj[n] if m in vadj_keys} for n in vnodes} if (vadj_keys := set(vnodes)) else {}
        bridges, cuts = bridges_and_cut_vertices(vnodes, vadj)
        for r in rows:
            r[10] = int((r[1], r[2]) in bridges)
        db.executemany("INSERT INTO link_snapshots (run_id, snapshot, a, b, success_ab, success_ba, "
                       "snr_ab_db, snr_ba_db, path_loss_db, obstruction_db, linked, bridge) VALUES "
                       "(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)", [[run_id] + r for r in rows])
        comps = components_of(vnodes, vadj)
        largest = max(comps, key=len) if comps else []
        lam = lam_w = None
        if with_lambda2:
            vweight = {e: w for e, w in weight.items() if e[0] in vadj and e[1] in vadj}
            lam = lambda2_of(largest, {e: 1.0 for e in vweight}) if len(comps) == 1 else 0.0
            lam_w = lambda2_of(largest, vweight) if len(comps) == 1 else 0.0
        db.execute("INSERT INTO connectivity VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                   (run_id, k, snaps[k]["t"], len(vnodes), sum(len(v) for v in vadj.values()) // 2,
                    len(comps), len(largest),
                    lam, lam_w, len(bridges), len(cuts)))
        db.executemany("INSERT INTO articulation_points VALUES (?, ?, ?)",
                       [(run_id, k, n) for n in sorted(cuts)])
        for flow_id, src, dst in flows:
            path = shortest_path(adj, src, dst) if src in adj and dst in adj else []
            db.execute("INSERT INTO route_snapshots VALUES (?, ?, ?, ?, ?)",
                       (run_id, flow_id, k, max(len(path) - 1, 0) if path else None,
                        " ".join(map(str, path))))


def synthetic_swarm(db, vehicles, snapshots):
    cur = db.execute("INSERT INTO runs (sweep, scenario, seed, run, algorithm, status, sim_time_s, "
                     "wall_time_s, events, swarmnet_version) VALUES "
                     "('', 'synthetic-swarm', 1, 1, 'alg2', 'ok', ?, 0, 0, 'fixture')",
                     (float(snapshots - 1),))
    run_id = cur.lastrowid
    params = [("run.snapshot", "1"), ("world.area.min", "[0, 0]"), ("world.area.max", "[400, 400]"),
              ("world.kill_radius", "2"), ("controller.knowledge_max_age", "3"),
              ("run.duration", str(snapshots - 1))]
    db.executemany("INSERT INTO params (run_id, name, value) VALUES (?, ?, ?)",
                   [(run_id, n, v) for n, v in params])
    world = [("obstacle", 0, 120.0, 160.0, 25.0), ("obstacle", 1, 260.0, 220.0, 30.0),
             ("obstacle", 2, 200.0, 90.0, 20.0), ("threat_orbit", 0, 300.0, 300.0, 40.0),
             ("threat_orbit", 1, 100.0, 300.0, 30.0), ("target", 0, 340.0, 340.0, 15.0),
             ("server", vehicles, 200.0, 200.0, 0.0)]
    db.executemany("INSERT INTO world (run_id, kind, id, x, y, radius) VALUES (?, ?, ?, ?, ?, ?)",
                   [(run_id,) + w for w in world])
    traj, know, threats = [], [], []
    for k in range(snapshots):
        f = k / max(snapshots - 1, 1)
        for i in range(vehicles):
            # A 6 m grid in the lower-left that drifts 140 m towards the target,
            # each vehicle wobbling on its own small circle.
            gx, gy = (i % 32) * 6.0 + 10.0, (i // 32) * 6.0 + 10.0
            ang = 0.15 * k + i * 0.7
            x = gx + 140.0 * f + 1.5 * math.sin(ang)
            y = gy + 140.0 * f + 1.5 * math.cos(ang)
            alive = 0 if (i % 97 == 0 and k > snapshots // 2) else 1
            traj.append((run_id, i, k, float(k), x, y, alive))
            know.append((run_id, i, k, 5 + (i * 7 + k) % 40, 0.5 + (i % 5) * 0.5, 0.2 + (i % 3) * 0.3))
        for j, (cx, cy, r, w) in enumerate(((300.0, 300.0, 40.0, 0.2), (100.0, 300.0, 30.0, -0.3))):
            threats.append((run_id, j, k, float(k), cx + r * math.cos(w * k), cy + r * math.sin(w * k)))
    db.executemany("INSERT INTO trajectories VALUES (?, ?, ?, ?, ?, ?, ?)", traj)
    db.executemany("INSERT INTO knowledge_snapshots VALUES (?, ?, ?, ?, ?, ?)", know)
    db.executemany("INSERT INTO threat_snapshots VALUES (?, ?, ?, ?, ?, ?)", threats)
    db.executemany("INSERT INTO vehicle_events VALUES (?, ?, ?, 'destroyed')",
                   [(run_id, i, float(snapshots // 2) + 0.5) for i in range(0, vehicles, 97)])
    flows = [(1, 0, vehicles - 1), (2, vehicles // 2, vehicles), (3, 31, vehicles - 32)]
    db.executemany("INSERT INTO flows VALUES (?, ?, ?, ?, 1000, 900, 460800, 0.01)",
                   [(run_id,) + f for f in flows])
    db.executemany("INSERT INTO flow_snapshots VALUES (?, ?, ?, ?, ?, ?, ?)",
                   [(run_id, fid, k, float(k), float(k + 1), 4000 + 100 * ((k * fid) % 7),
                     8.0 * (4000 + 100 * ((k * fid) % 7))) for fid, _, _ in flows
                    for k in range(snapshots)])
    fill_links(db, run_id, 8.0, with_lambda2=False, neighbour_cell=8.0)
    return run_id


def main(argv):
    if len(argv) == 4 and argv[1] == "links":
        db = sqlite3.connect(argv[2])
        fill_links(db, int(argv[3]), range_m=12.0)
        db.commit()
    elif len(argv) == 5 and argv[1] == "swarm":
        db = sqlite3.connect(argv[2])
        print(synthetic_swarm(db, int(argv[3]), int(argv[4])))
        db.commit()
    else:
        sys.stderr.write(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

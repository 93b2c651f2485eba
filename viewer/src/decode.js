// decode.js: the page's data (the JSON `swarmnet replay` inlines) into typed
// arrays and plain lookups the drawing code reads per frame. Bulky arrays
// arrive as base64 of little-endian typed arrays: positions in integer
// centimetres, absent ones as the smallest Int32.
"use strict";
const SN = {};

SN.NO_POSITION = -2147483648;

SN.bytesOf = function (b64) {
  const bin = atob(b64 || "");
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
};
SN.int32Of = (b64) => new Int32Array(SN.bytesOf(b64).buffer);
SN.float32Of = (b64) => new Float32Array(SN.bytesOf(b64).buffer);

// The model: everything per snapshot k (0..S-1) and node i (0..N-1).
SN.decode = function (d) {
  const S = d.times.length, N = d.vehicles;
  const m = {
    raw: d, S, N, times: d.times.map((t, k) => (t === null ? k * (d.snapshot_s || 1) : t)),
    pos: SN.int32Of(d.positions_cm), alive: SN.bytesOf(d.alive),
    obstacles: d.obstacles || [], orbits: d.orbits || [], targets: d.targets || [],
    starts: d.starts || [], server: d.server || null, flows: d.flows || [],
    events: (d.events || []).map(([node, t, kind]) => ({ node, t, kind })),
    targetChange: d.target_change_s === undefined ? null : d.target_change_s,
  };
  if (m.pos.length !== S * N * 2) throw new Error(`positions: ${m.pos.length} values, expected ${S * N * 2}`);
  if (m.alive.length !== S * N) throw new Error(`alive: ${m.alive.length} values, expected ${S * N}`);
  // Per vehicle: when it was destroyed or reached the target (first time).
  m.destroyedAt = new Float64Array(N).fill(Infinity);
  m.arrivedAt = new Float64Array(N).fill(Infinity);
  m.otherEvents = [];  // kinds the viewer has no layer for (distress requests, ...): marked and listed
  for (const e of m.events) {
    if (e.node < 0 || e.node >= N) { m.otherEvents.push(e); continue; }
    if (e.kind === "destroyed") m.destroyedAt[e.node] = Math.min(m.destroyedAt[e.node], e.t);
    else if (e.kind === "reached_target") m.arrivedAt[e.node] = Math.min(m.arrivedAt[e.node], e.t);
    else if (e.kind !== "target_updated") m.otherEvents.push(e);
  }
  if (d.threats) {
    m.threats = d.threats;
    m.threatPos = SN.int32Of(d.threat_positions_cm);
  } else {
    m.threats = 0;
  }
  if (d.knowledge_known) {
    m.known = SN.int32Of(d.knowledge_known);
    m.ages = SN.float32Of(d.knowledge_age_s);
  }
  if (d.links) m.links = SN.decodeLinks(d.links);
  m.connectivity = d.connectivity || null;
  m.articulation = d.articulation_points || null;
  if (d.routes) {
    m.routes = {};
    for (const [flow, paths] of Object.entries(d.routes)) {
      m.routes[flow] = paths.map((p) => (p ? p.trim().split(/\s+/).map(Number) : []));
    }
  } else {
    m.routes = null;
  }
  m.orbitById = {};
  for (const o of m.orbits) m.orbitById[o.id] = o;
  m.params = Object.fromEntries(d.params || []);
  SN.decodeRelays(m, d);
  m.bounds = SN.boundsOf(m);
  return m;
};

// The area to fit: world.area when recorded, grown to hold everything drawn.
SN.boundsOf = function (m) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  const add = (x, y, r = 0) => {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    x0 = Math.min(x0, x - r); y0 = Math.min(y0, y - r);
    x1 = Math.max(x1, x + r); y1 = Math.max(y1, y + r);
  };
  if (m.raw.area) { add(m.raw.area[0], m.raw.area[1]); add(m.raw.area[2], m.raw.area[3]); }
  for (let j = 0; j < m.pos.length; j += 2) {
    if (m.pos[j] !== SN.NO_POSITION) add(m.pos[j] / 100, m.pos[j + 1] / 100);
  }
  for (const o of m.obstacles) add(o.x, o.y, o.r || 0);
  for (const o of m.orbits) add(o.x, o.y, o.r || 0);
  for (const t of m.targets) add(t.x, t.y, t.r || 0);
  if (m.server) add(m.server.x, m.server.y);
  if (!Number.isFinite(x0)) { x0 = 0; y0 = 0; x1 = 1; y1 = 1; }
  return { x0, y0, x1, y1 };
};

// Vehicle i at fractional snapshot c (linear between snapshots); null if absent.
SN.positionAt = function (m, i, c, out) {
  const k = Math.max(0, Math.min(m.S - 1, Math.floor(c)));
  const f = Math.min(1, Math.max(0, c - k));
  const a = (k * m.N + i) * 2;
  if (m.pos[a] === SN.NO_POSITION) return null;
  let x = m.pos[a], y = m.pos[a + 1];
  if (f > 0 && k + 1 < m.S) {
    const b = ((k + 1) * m.N + i) * 2;
    if (m.pos[b] !== SN.NO_POSITION) { x += (m.pos[b] - x) * f; y += (m.pos[b + 1] - y) * f; }
  }
  out.x = x / 100; out.y = y / 100;
  return out;
};

SN.threatAt = function (m, j, c, out) {
  const k = Math.max(0, Math.min(m.S - 1, Math.floor(c)));
  const f = Math.min(1, Math.max(0, c - k));
  const a = (k * m.threats + j) * 2;
  if (m.threatPos[a] === SN.NO_POSITION) return null;
  let x = m.threatPos[a], y = m.threatPos[a + 1];
  if (f > 0 && k + 1 < m.S) {
    const b = ((k + 1) * m.threats + j) * 2;
    if (m.threatPos[b] !== SN.NO_POSITION) {
      // Along the orbit, not across its chord: interpolate the angle.
      const o = m.orbitById[j];
      if (o && o.r > 0) {
        const a0 = Math.atan2(y / 100 - o.y, x / 100 - o.x);
        let d = Math.atan2(m.threatPos[b + 1] / 100 - o.y, m.threatPos[b] / 100 - o.x) - a0;
        d = Math.atan2(Math.sin(d), Math.cos(d));
        out.x = o.x + o.r * Math.cos(a0 + d * f); out.y = o.y + o.r * Math.sin(a0 + d * f);
        return out;
      }
      x += (m.threatPos[b] - x) * f; y += (m.threatPos[b + 1] - y) * f;
    }
  }
  out.x = x / 100; out.y = y / 100;
  return out;
};

// One link row of snapshot k: index l in [offsets[k], offsets[k+1]).
SN.linkAt = function (m, l) {
  const L = m.links, v = l * 6;
  return {
    a: L.ab[2 * l], b: L.ab[2 * l + 1],
    success_ab: L.values[v], success_ba: L.values[v + 1], snr_ab_db: L.values[v + 2],
    snr_ba_db: L.values[v + 3], path_loss_db: L.values[v + 4], obstruction_db: L.values[v + 5],
    linked: (L.flags[l] & 1) !== 0, bridge: (L.flags[l] & 2) !== 0,
  };
};

// A link is drawn dashed red when the Fresnel obstruction term is at least
// this many dB (docs/VIEWER.md: "obstruction-dominated").
SN.OBSTRUCTION_DOMINATES_DB = 6;

// The links' byte stream (apps/swarmnet/replay-command.cc, EncodeLinks;
// docs/VIEWER.md) into per-row arrays: ab (node ids a, b), values (6 per
// row: success a->b, b->a, SNR a->b, b->a, path loss, obstruction; NaN =
// NULL; each within half its column's step of the stored value), flags
// (bit 0 linked, bit 1 bridge).
SN.decodeLinks = function (L) {
  const bytes = SN.bytesOf(L.stream), offsets = SN.int32Of(L.offsets), n = L.count, base = L.id_base;
  const ab = base <= 65536 ? new Uint16Array(2 * n) : new Int32Array(2 * n);
  const values = new Float32Array(6 * n), flags = new Uint8Array(n);
  const value = (c, q) => (q === 255 ? NaN : L.min[c] + q * L.step[c]);
  let at = 0, k = 0, id = -1, j = 0, jEnd = 0;
  for (let l = 0; l < n; l++) {
    // A new snapshot: ids restart; the previous snapshot's rows are j..jEnd-1.
    while (k < offsets.length - 1 && l === offsets[k]) { id = -1; j = k > 0 ? offsets[k - 1] : 0; jEnd = l; k++; }
    let delta = 0, scale = 1, byte;
    do { byte = bytes[at++]; delta += (byte & 127) * scale; scale *= 128; } while (byte & 128);
    id += delta;
    const b = id % base;
    ab[2 * l] = (id - b) / base; ab[2 * l + 1] = b;
    const f = bytes[at++], v = 6 * l;
    if (f & 32) {  // as the same pair one snapshot earlier
      while (j < jEnd && ab[2 * j] * base + ab[2 * j + 1] < id) j++;
      if (j >= jEnd || ab[2 * j] * base + ab[2 * j + 1] !== id) throw new Error(`links: row ${l} refers to a pair the snapshot before lacks`);
      flags[l] = flags[j];
      for (let c = 0; c < 6; c++) values[v + c] = values[6 * j + c];
      continue;
    }
    flags[l] = f & 3;
    values[v] = value(0, bytes[at++]);
    values[v + 1] = f & 4 ? values[v] : value(1, bytes[at++]);
    values[v + 2] = value(2, bytes[at++]);
    values[v + 3] = f & 8 ? values[v + 2] : value(3, bytes[at++]);
    values[v + 4] = value(4, bytes[at++]);
    values[v + 5] = f & 16 ? value(5, 0) : value(5, bytes[at++]);
  }
  if (at !== bytes.length) throw new Error(`links: ${bytes.length} bytes, ${at} read for ${n} rows`);
  return { count: n, offsets, ab, values, flags, step: L.step };
};

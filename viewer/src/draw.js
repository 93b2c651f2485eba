// draw.js: one frame of the map on a 2D canvas. Everything is drawn in a few
// batched paths (one per colour), never one element per vehicle, so a
// 1 000-vehicle run stays interactive. Returns what it drew (the browser
// test and the "Now" panel read it).
"use strict";

SN.FLOW_COLOURS = ["#1f77b4", "#ff7f0e", "#9467bd", "#17becf", "#e377c2", "#8c564b", "#bcbd22", "#7f7f7f"];
SN.VEHICLE_HUES = 12;
SN.vehicleColour = (i, alpha = 1) => `hsla(${(i % SN.VEHICLE_HUES) * (360 / SN.VEHICLE_HUES)}, 70%, 42%, ${alpha})`;
// Link quality (the worse direction's frame success rate) -> red..amber..green.
SN.qualityColour = function (q, alpha) {
  const h = Math.max(0, Math.min(1, q)) * 120;
  return `hsla(${h}, 80%, 40%, ${alpha})`;
};
// Knowledge age (mean age of the vehicle and threat items it holds) -> colour.
SN.ageColour = function (age, maxAge) {
  if (!Number.isFinite(age)) return "#999";
  const f = Math.max(0, Math.min(1, age / Math.max(maxAge, 1e-9)));
  return `hsl(${220 - 220 * f}, 75%, 45%)`;
};

SN.drawFrame = function (ctx, m, view, c, layers, focus) {
  const k = Math.max(0, Math.min(m.S - 1, Math.floor(c)));
  const t = m.times[k] + (Math.min(c, m.S - 1) - k) * ((m.times[k + 1] ?? m.times[k]) - m.times[k]);
  const stats = { snapshot: k, t, vehicles: 0, alive: 0, destroyed: 0, arrived: 0, obstacles: 0,
    threats: 0, links: 0, linked: 0, obstructed: 0, routes: 0, trails: 0, articulation: 0,
    relays: 0, requests: 0, acks: 0, lost: 0, dispatched: 0, relayRequests: 0 };
  ctx.save();
  // --- the static layer (background, area, obstacles, threat orbits):
  // drawn once per view into an offscreen canvas and copied each frame ---
  const layer = SN.staticLayer(ctx, m, view, layers);
  ctx.drawImage(layer.canvas, 0, 0, view.w, view.h);
  stats.obstacles = layer.obstacles;
  const X = (x) => view.sx(x), Y = (y) => view.sy(y), R = (r) => r * view.scale;
  const p = { x: 0, y: 0 }, q = { x: 0, y: 0 };
  const dpr = ctx.getTransform().a || 1;

  // --- target (the old one until the change) ---
  if (layers.target) {
    const changed = m.targetChange !== null && t >= m.targetChange;
    for (const tg of m.targets) {
      const current = tg.kind === "target" ? (m.targetChange === null || changed) : !changed;
      ctx.beginPath();
      ctx.arc(X(tg.x), Y(tg.y), Math.max(R(tg.r), 4), 0, 2 * Math.PI);
      ctx.strokeStyle = "#2ca02c"; ctx.lineWidth = current ? 2.5 : 1.2;
      ctx.setLineDash(current ? [] : [4, 4]);
      ctx.stroke();
      if (current) { ctx.fillStyle = "rgba(44,160,44,0.12)"; ctx.fill(); }
    }
    ctx.setLineDash([]);
    if (m.server) {
      ctx.fillStyle = "#333";
      ctx.fillRect(X(m.server.x) - 5, Y(m.server.y) - 5, 10, 10);
    }
  }
  // --- threats: the threat a red triangle with its kill disc (the orbits
  // are in the static layer); one path for all triangles, one for all discs ---
  if (layers.threats) {
    const kill = Number(m.params["world.kill_radius"] || 0);
    const tri = new Path2D(), discs = new Path2D();
    for (let j = 0; j < m.threats; j++) {
      if (!SN.threatAt(m, j, c, p)) continue;
      const x = X(p.x), y = Y(p.y);
      tri.moveTo(x, y - 7); tri.lineTo(x + 6, y + 5); tri.lineTo(x - 6, y + 5); tri.closePath();
      if (kill > 0) { discs.moveTo(x + R(kill), y); discs.arc(x, y, R(kill), 0, 2 * Math.PI); }
      stats.threats++;
    }
    ctx.fillStyle = "#d62728"; ctx.fill(tri);
    if (kill > 0) { ctx.strokeStyle = "rgba(214,39,40,0.35)"; ctx.lineWidth = 1; ctx.stroke(discs); }
  }
  // --- trails: the recorded part (snapshots k0..k) from a bitmap made once
  // per snapshot and view, then each vehicle's last leg to where it is now ---
  if (layers.trails) {
    const trail = SN.trailLayer(ctx, m, view, k);
    ctx.drawImage(trail.canvas, 0, 0, view.w, view.h);
    stats.trails = trail.trails;
    ctx.lineWidth = m.N > 100 ? 0.8 : 1.6;
    for (let h = 0; h < SN.VEHICLE_HUES; h++) {
      ctx.strokeStyle = SN.vehicleColour(h, m.N > 100 ? 0.35 : 0.7);
      ctx.beginPath();
      for (let i = h; i < m.N; i += SN.VEHICLE_HUES) {
        const a = (k * m.N + i) * 2;
        if (m.isRelay[i] || m.pos[a] === SN.NO_POSITION || !SN.positionAt(m, i, c, p)) continue;
        ctx.moveTo(X(m.pos[a] / 100), Y(m.pos[a + 1] / 100)); ctx.lineTo(X(p.x), Y(p.y));
      }
      ctx.stroke();
    }
  }
  // --- links of snapshot k, coloured by the worse direction's success;
  // batched: one path per style (quality in tenths, up/down, bridge, obstructed) ---
  let hoveredLink = null;
  if (layers.links && m.links) {
    const L = m.links, l0 = L.offsets[k], l1 = L.offsets[k + 1];
    const thin = l1 - l0 > SN.THIN_LINKS_ABOVE;
    // Style bucket: quality in tenths x up x bridge (0..43), obstructed x
    // up x bridge (44..47); one Path2D per bucket, node positions computed
    // once per frame.
    const at = SN.screenPositions(m, view, c), paths = new Array(48);
    for (let l = l0; l < l1; l++) {
      const na = L.ab[2 * l], nb = L.ab[2 * l + 1];
      if (!at.ok[na] || !at.ok[nb]) continue;
      const v = l * 6, f = L.flags[l], linked = f & 1;
      const obstructed = L.values[v + 5] >= SN.OBSTRUCTION_DOMINATES_DB;
      const qual = Math.min(L.values[v], L.values[v + 1]);
      const b = (obstructed ? 44 : Math.round(Math.max(0, Math.min(1, qual || 0)) * 10) * 4) + (linked << 1) + ((f >> 1) & 1);
      const path = paths[b] || (paths[b] = new Path2D());
      if (obstructed) SN.dashedLine(path, at.x[na], at.y[na], at.x[nb], at.y[nb]);
      else { path.moveTo(at.x[na], at.y[na]); path.lineTo(at.x[nb], at.y[nb]); }
      stats.links++;
      if (linked) stats.linked++;
      if (obstructed) stats.obstructed++;
      if (focus && focus.link === l) hoveredLink = l;
    }
    for (let b = 0; b < 48; b++) {
      if (!paths[b]) continue;
      const linked = (b >> 1) & 1, bridge = b & 1;
      if (b >= 44) {
        ctx.strokeStyle = linked ? "rgba(214,39,40,0.9)" : "rgba(214,39,40,0.45)";
      } else {
        ctx.strokeStyle = SN.qualityColour((b >> 2) / 10, linked ? (thin ? 1 : 0.85) : thin ? 0.35 : 0.25);
      }
      // Many links: 1 device pixel wide whether up or not (up ones opaque,
      // down ones faint), bridges 2 px wider; the software renderer strokes
      // a line of at most one device pixel as a hairline, some 15 times
      // faster than a 1.6 px one (docs/VIEWER.md, "Frame times").
      ctx.lineWidth = thin ? 1 / dpr + (bridge ? 2 : 0) : (linked ? 1.6 : 0.7) + (bridge ? 1.6 : 0);
      ctx.stroke(paths[b]);
    }
    if (hoveredLink !== null) {
      const pa = SN.nodePosition(m, L.ab[2 * hoveredLink], c, p), pb = SN.nodePosition(m, L.ab[2 * hoveredLink + 1], c, q);
      ctx.strokeStyle = "rgba(31,95,191,0.8)"; ctx.lineWidth = 4;
      ctx.beginPath(); ctx.moveTo(X(pa.x), Y(pa.y)); ctx.lineTo(X(pb.x), Y(pb.y)); ctx.stroke();
    }
  }
  // --- DSR routes in use, one colour per flow ---
  if (layers.routes && m.routes) {
    ctx.lineWidth = 4; ctx.lineJoin = "round";
    m.flows.forEach((f, n) => {
      const paths = m.routes[String(f.id)];
      const path = paths && paths[k];
      if (!path || path.length < 2) return;
      ctx.strokeStyle = SN.FLOW_COLOURS[n % SN.FLOW_COLOURS.length];
      ctx.globalAlpha = 0.55;
      ctx.beginPath();
      let started = false;
      for (const node of path) {
        const pn = SN.nodePosition(m, node, c, p);
        if (!pn) continue;
        const off = (n - (m.flows.length - 1) / 2) * 3;  // side by side when flows share hops
        if (started) ctx.lineTo(X(pn.x) + off, Y(pn.y) + off); else { ctx.moveTo(X(pn.x) + off, Y(pn.y) + off); started = true; }
      }
      ctx.stroke();
      ctx.globalAlpha = 1;
      stats.routes++;
    });
  }
  // --- vehicles: batched by colour; destroyed ones as a red X ---
  const r = m.N > 200 ? 2.5 : 5;
  const ageMax = Number(m.params["controller.knowledge_max_age"] || 3);
  const byColour = new Map();
  const destroyed = [];
  for (let i = 0; i < m.N; i++) {
    if (m.isRelay[i] || !SN.positionAt(m, i, c, p)) continue;
    stats.vehicles++;
    if (!m.alive[k * m.N + i] || m.destroyedAt[i] <= t) { destroyed.push(X(p.x), Y(p.y)); stats.destroyed++; continue; }
    stats.alive++;
    let colour;
    if (layers.knowledge && m.known) colour = SN.ageColour(m.ages[(k * m.N + i) * 2 + 1], ageMax);
    else colour = SN.vehicleColour(i);
    let list = byColour.get(colour);
    if (!list) byColour.set(colour, (list = []));
    list.push(X(p.x), Y(p.y), m.arrivedAt[i] <= t ? 1 : 0);
  }
  for (const [colour, list] of byColour) {
    ctx.fillStyle = colour;
    ctx.beginPath();
    for (let j = 0; j < list.length; j += 3) { ctx.moveTo(list[j] + r, list[j + 1]); ctx.arc(list[j], list[j + 1], r, 0, 2 * Math.PI); }
    ctx.fill();
    ctx.strokeStyle = "#2ca02c"; ctx.lineWidth = 2;
    ctx.beginPath();
    let any = false;
    for (let j = 0; j < list.length; j += 3) {
      if (list[j + 2]) { ctx.moveTo(list[j] + r + 3, list[j + 1]); ctx.arc(list[j], list[j + 1], r + 3, 0, 2 * Math.PI); any = true; stats.arrived++; }
    }
    if (any) ctx.stroke();
  }
  if (destroyed.length) {
    ctx.strokeStyle = "#d62728"; ctx.lineWidth = 2.5;
    ctx.beginPath();
    const s = r + 2;
    for (let j = 0; j < destroyed.length; j += 2) {
      const x = destroyed[j], y = destroyed[j + 1];
      ctx.moveTo(x - s, y - s); ctx.lineTo(x + s, y + s); ctx.moveTo(x + s, y - s); ctx.lineTo(x - s, y + s);
    }
    ctx.stroke();
  }
  // --- articulation points: a black ring ---
  if (layers.articulation && m.articulation && m.articulation[k]) {
    ctx.strokeStyle = "#000"; ctx.lineWidth = 1.5;
    ctx.beginPath();
    for (const node of m.articulation[k]) {
      if (!SN.nodePosition(m, node, c, p)) continue;
      ctx.moveTo(X(p.x) + r + 5, Y(p.y)); ctx.arc(X(p.x), Y(p.y), r + 5, 0, 2 * Math.PI);
      stats.articulation++;
    }
    ctx.stroke();
  }
  // --- other events (distress requests, ...): a pulse for 2 snapshots ---
  if (m.otherEvents.length) {
    ctx.strokeStyle = "#e6a800"; ctx.lineWidth = 2;
    const pulse = 2 * (m.raw.snapshot_s || 1);
    for (const e of m.otherEvents) {
      if (e.t > t || t - e.t > pulse || !SN.nodePosition(m, e.node, c, p)) continue;
      ctx.beginPath(); ctx.arc(X(p.x), Y(p.y), r + 8 + 6 * ((t - e.t) / pulse), 0, 2 * Math.PI); ctx.stroke();
    }
  }
  // --- aerial relays: AVs, their flights, dispatch/recall, requests ---
  if (layers.relays && m.relays) SN.drawRelays(ctx, m, view, c, t, stats);
  // --- ids ---
  if (layers.ids && (m.N <= 80 || view.scale > 8)) {
    ctx.fillStyle = "#111"; ctx.font = "11px sans-serif"; ctx.textBaseline = "bottom";
    for (let i = 0; i < m.N; i++) {
      if (m.isRelay[i] || !SN.positionAt(m, i, c, p)) continue;
      const x = X(p.x), y = Y(p.y);
      if (x < -20 || y < -20 || x > view.w + 20 || y > view.h + 20) continue;
      ctx.fillText(String(i), x + r + 1, y - r);
    }
    if (m.server) ctx.fillText("server " + m.server.id, X(m.server.x) + 7, Y(m.server.y) - 5);
  }
  // --- focus ring (hovered or keyboard-selected vehicle) ---
  if (focus && focus.node !== undefined && focus.node !== null && SN.nodePosition(m, focus.node, c, p)) {
    ctx.strokeStyle = "#1f5fbf"; ctx.lineWidth = 2;
    ctx.beginPath(); ctx.arc(X(p.x), Y(p.y), r + 7, 0, 2 * Math.PI); ctx.stroke();
  }
  ctx.restore();
  stats.hoveredLink = hoveredLink;
  return stats;
};

// A node's position: a vehicle from the trajectories, the server where it stands.
SN.nodePosition = function (m, node, c, out) {
  // (With relays the server's id is below N: it has no trajectory rows.)
  if (node >= 0 && node < m.N && SN.positionAt(m, node, c, out)) return out;
  if (m.server && node === m.server.id) { out.x = m.server.x; out.y = m.server.y; return out; }
  return null;
};

// Above this many links in a snapshot they are drawn 1 device pixel wide.
SN.THIN_LINKS_ABOVE = 2000;

// The layers that do not change while the view stays: background, area,
// obstacles and threat orbits, drawn into an offscreen canvas of the map's
// size in device pixels, redrawn when the view (size, pan, zoom) or the
// obstacle/threat layer switches change. Returns {canvas, obstacles}.
SN.staticLayer = function (ctx, m, view, layers) {
  const W = ctx.canvas.width, H = ctx.canvas.height, dpr = ctx.getTransform().a || 1;
  const key = [W, H, dpr, view.w, view.h, view.scale, view.cx, view.cy, layers.obstacles, layers.threats].join(" ");
  if (m.staticLayer && m.staticLayer.key === key) return m.staticLayer;
  const canvas = m.staticLayer ? m.staticLayer.canvas : document.createElement("canvas");
  canvas.width = W; canvas.height = H;
  const g = canvas.getContext("2d");
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.fillStyle = "#fff";
  g.fillRect(0, 0, view.w, view.h);
  const X = (x) => view.sx(x), Y = (y) => view.sy(y), R = (r) => r * view.scale;
  if (m.raw.area) {
    const [x0, y0, x1, y1] = m.raw.area;
    g.strokeStyle = "#c8c8c8"; g.lineWidth = 1;
    g.strokeRect(X(x0), Y(y1), R(x1 - x0), R(y1 - y0));
  }
  let obstacles = 0;
  if (layers.obstacles) {
    const path = new Path2D();
    for (const o of m.obstacles) {
      if (o.polygon && o.polygon.length > 2) {
        o.polygon.forEach(([x, y], n) => (n ? path.lineTo(X(x), Y(y)) : path.moveTo(X(x), Y(y))));
        path.closePath();
      } else {
        const r = Math.max(R(o.r), 1);
        path.moveTo(X(o.x) + r, Y(o.y)); path.arc(X(o.x), Y(o.y), r, 0, 2 * Math.PI);
      }
      obstacles++;
    }
    // Overlapping obstacles: "nonzero" fills their union once (no darker overlap).
    g.fillStyle = "rgba(120,120,120,0.55)"; g.fill(path);
    g.strokeStyle = "#505050"; g.lineWidth = 1; g.stroke(path);
  }
  if (layers.threats && m.orbits.length) {
    g.strokeStyle = "rgba(214,39,40,0.6)"; g.lineWidth = 1.2; g.setLineDash([6, 4]);
    g.beginPath();
    for (const o of m.orbits) { g.moveTo(X(o.x) + R(o.r), Y(o.y)); g.arc(X(o.x), Y(o.y), R(o.r), 0, 2 * Math.PI); }
    g.stroke();
  }
  m.staticLayer = { key, canvas, obstacles };
  return m.staticLayer;
};

// Every node's position on the canvas at fractional snapshot c, computed
// once per frame for the layers that join nodes: {x, y, ok} indexed by node
// id (vehicles and AVs 0..N-1, and the server's id).
SN.screenPositions = function (m, view, c) {
  const n = Math.max(m.N, m.server ? m.server.id + 1 : 0);
  if (!m.screen || m.screen.x.length !== n) m.screen = { x: new Float64Array(n), y: new Float64Array(n), ok: new Uint8Array(n) };
  const out = m.screen, p = { x: 0, y: 0 };
  for (let i = 0; i < n; i++) {
    const ok = SN.nodePosition(m, i, c, p) !== null;
    out.ok[i] = ok ? 1 : 0;
    if (ok) { out.x[i] = view.sx(p.x); out.y[i] = view.sy(p.y); }
  }
  return out;
};

// Every vehicle's trail up to snapshot k (the last 20 snapshots above 100
// vehicles), one path per hue, into an offscreen canvas kept until the
// snapshot or the view changes. Returns {canvas, trails}.
SN.trailLayer = function (ctx, m, view, k) {
  const W = ctx.canvas.width, H = ctx.canvas.height, dpr = ctx.getTransform().a || 1;
  const key = [k, W, H, dpr, view.w, view.h, view.scale, view.cx, view.cy].join(" ");
  if (m.trailLayer && m.trailLayer.key === key) return m.trailLayer;
  const canvas = m.trailLayer ? m.trailLayer.canvas : document.createElement("canvas");
  canvas.width = W; canvas.height = H;
  const g = canvas.getContext("2d");
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, view.w, view.h);
  const X = (x) => view.sx(x), Y = (y) => view.sy(y);
  const span = m.N > 100 ? 20 : m.S, k0 = Math.max(0, k - span);
  let trails = 0;
  g.lineWidth = m.N > 100 ? 0.8 : 1.6;
  for (let h = 0; h < SN.VEHICLE_HUES; h++) {
    g.strokeStyle = SN.vehicleColour(h, m.N > 100 ? 0.35 : 0.7);
    g.beginPath();
    for (let i = h; i < m.N; i += SN.VEHICLE_HUES) {
      if (m.isRelay[i]) continue;  // the relay layer draws the AVs' flights
      let open = false;
      for (let s = k0; s <= k; s++) {
        const a = (s * m.N + i) * 2;
        if (m.pos[a] === SN.NO_POSITION || (s > k0 && !m.alive[s * m.N + i] && !m.alive[(s - 1) * m.N + i])) { open = false; continue; }
        const x = X(m.pos[a] / 100), y = Y(m.pos[a + 1] / 100);
        if (open) g.lineTo(x, y); else { g.moveTo(x, y); open = true; }
      }
      trails++;
    }
    g.stroke();
  }
  m.trailLayer = { key, canvas, trails };
  return m.trailLayer;
};

// A dashed line (5 px on, 4 px off, from a) as separate segments of `path`:
// the software renderer strokes these 2-3 times faster than setLineDash.
SN.dashedLine = function (path, ax, ay, bx, by) {
  const dx = bx - ax, dy = by - ay, len = Math.hypot(dx, dy);
  if (!(len > 0)) return;
  const ux = dx / len, uy = dy / len;
  for (let s = 0; s < len; s += 9) {
    const e = Math.min(len, s + 5);
    path.moveTo(ax + ux * s, ay + uy * s); path.lineTo(ax + ux * e, ay + uy * e);
  }
};

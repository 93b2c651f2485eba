// relays.js: the aerial-relay layer (docs/models/aerial-relays.md). The AVs
// are ordinary trajectory nodes (ids after the server's); the page marks
// them, draws them as triangles with their whole flight trail, and draws
// the command center's dispatches/recalls and the vehicles' distress
// requests, acks and losses (`relay_events`) as time-stamped marks.
"use strict";

// How long (simulated s, in snapshots) an event's mark stays visible.
SN.RELAY_MARK_SNAPSHOTS = 2;

// Adds m.relays (or null) and m.isRelay to the decoded model.
SN.decodeRelays = function (m, d) {
  m.isRelay = new Uint8Array(m.N);
  m.vehicleCount = m.N;
  if (!d.relays || !d.relays.nodes || !d.relays.nodes.length) { m.relays = null; return; }
  const nodes = d.relays.nodes.map(([node, altitude_m, flight_distance_m, airtime_s, frames], av) =>
    ({ node, av, altitude_m, flight_distance_m, airtime_s, frames }));
  const byNode = new Map(nodes.map((a) => [a.node, a]));
  for (const a of nodes) if (a.node >= 0 && a.node < m.N) { m.isRelay[a.node] = 1; m.vehicleCount--; }
  if (m.server && m.server.id >= 0 && m.server.id < m.N) m.vehicleCount--;  // a slot without trajectory rows
  // A request is a retransmission when the same vehicle sent one before
  // without an ack or a loss in between.
  const open = new Map();
  const events = (d.relays.events || []).map(([t, kind, node, x, y]) => {
    const e = { t, kind, node, x, y, retransmission: false };
    if (kind === "request") { e.retransmission = open.get(node) === true; open.set(node, true); }
    else if (kind === "ack" || kind === "lost") open.set(node, false);
    return e;
  });
  // Per AV and snapshot: flight distance so far (along the recorded
  // snapshots; the AV keeps its altitude, so the horizontal path is it).
  for (const a of nodes) {
    a.flown = new Float64Array(m.S);
    let prev = null, sum = 0;
    for (let k = 0; k < m.S; k++) {
      const j = (k * m.N + a.node) * 2;
      if (a.node < m.N && m.pos[j] !== SN.NO_POSITION) {
        const x = m.pos[j] / 100, y = m.pos[j + 1] / 100;
        if (prev) sum += Math.hypot(x - prev.x, y - prev.y);
        prev = { x, y };
      }
      a.flown[k] = sum;
    }
  }
  m.relays = { nodes, byNode, events, requests: events.filter((e) => e.kind === "request").length };
};

// The AVs' state at time t: per AV its last dispatch/recall (or null), and
// the counts the "Now" panel shows.
SN.relayState = function (m, t) {
  const last = new Map();
  let requests = 0, retransmissions = 0, acks = 0, lost = 0;
  for (const e of m.relays.events) {
    if (e.t > t) break;
    if (e.kind === "dispatch" || e.kind === "recall") last.set(e.node, e);
    else if (e.kind === "request") { requests++; if (e.retransmission) retransmissions++; }
    else if (e.kind === "ack") acks++;
    else if (e.kind === "lost") lost++;
  }
  let dispatched = 0;
  for (const e of last.values()) if (e.kind === "dispatch") dispatched++;
  return { last, dispatched, requests, retransmissions, acks, lost };
};

SN.drawRelays = function (ctx, m, view, c, t, stats) {
  const X = (x) => view.sx(x), Y = (y) => view.sy(y), p = { x: 0, y: 0 };
  const k = Math.max(0, Math.min(m.S - 1, Math.floor(c)));
  const st = SN.relayState(m, t);
  // Flight trails: the whole history up to now.
  ctx.strokeStyle = "rgba(106,61,154,0.55)"; ctx.lineWidth = 1.4; ctx.setLineDash([2, 3]);
  ctx.beginPath();
  for (const a of m.relays.nodes) {
    let open = false;
    for (let s = 0; s <= k; s++) {
      const j = (s * m.N + a.node) * 2;
      if (m.pos[j] === SN.NO_POSITION) { open = false; continue; }
      if (open) ctx.lineTo(X(m.pos[j] / 100), Y(m.pos[j + 1] / 100));
      else { ctx.moveTo(X(m.pos[j] / 100), Y(m.pos[j + 1] / 100)); open = true; }
    }
    if (open && SN.positionAt(m, a.node, c, p)) ctx.lineTo(X(p.x), Y(p.y));
  }
  ctx.stroke();
  // Dispatch (purple) / recall (grey): a line from the AV to its target,
  // for a couple of snapshots (a dispatched AV follows the center's plan
  // of every slot after that, which relay_events does not record).
  const span = SN.RELAY_MARK_SNAPSHOTS * (m.raw.snapshot_s || 1);
  for (const e of st.last.values()) {
    if (t - e.t > span || !SN.positionAt(m, e.node, c, p) || e.x === null || e.y === null) continue;
    ctx.strokeStyle = e.kind === "dispatch" ? "rgba(106,61,154,0.9)" : "rgba(90,90,90,0.7)";
    ctx.setLineDash(e.kind === "dispatch" ? [6, 3] : [2, 4]); ctx.lineWidth = 1.5;
    ctx.beginPath(); ctx.moveTo(X(p.x), Y(p.y)); ctx.lineTo(X(e.x), Y(e.y)); ctx.stroke();
    ctx.setLineDash([]);
    ctx.beginPath(); ctx.arc(X(e.x), Y(e.y), 4, 0, 2 * Math.PI); ctx.stroke();
  }
  ctx.setLineDash([]);
  // Request / ack / lost marks at the vehicle, for a couple of snapshots.
  for (const e of m.relays.events) {
    if (e.t > t) break;
    if (t - e.t > span || e.kind === "dispatch" || e.kind === "recall") continue;
    let x = e.x, y = e.y;
    if ((x === null || y === null) && SN.nodePosition(m, e.node, c, p)) { x = p.x; y = p.y; }
    if (x === null || y === null) continue;
    const f = (t - e.t) / span, cx = X(x), cy = Y(y);
    ctx.lineWidth = 2;
    if (e.kind === "request") {
      // First copy: a solid orange pulse; retransmission: dashed, red-orange.
      ctx.strokeStyle = e.retransmission ? "rgba(230,85,13,0.9)" : "rgba(230,168,0,0.95)";
      ctx.setLineDash(e.retransmission ? [3, 3] : []);
      ctx.beginPath(); ctx.arc(cx, cy, 8 + 14 * f, 0, 2 * Math.PI); ctx.stroke();
      stats.requests++;
    } else if (e.kind === "ack") {
      ctx.strokeStyle = "#2ca02c"; ctx.setLineDash([]);
      ctx.beginPath(); ctx.moveTo(cx - 6, cy - 9); ctx.lineTo(cx - 2, cy - 5); ctx.lineTo(cx + 6, cy - 13); ctx.stroke();
      stats.acks++;
    } else if (e.kind === "lost") {
      ctx.strokeStyle = "#d62728"; ctx.setLineDash([]);
      ctx.beginPath(); ctx.moveTo(cx - 5, cy - 14); ctx.lineTo(cx + 5, cy - 4); ctx.moveTo(cx + 5, cy - 14); ctx.lineTo(cx - 5, cy - 4); ctx.stroke();
      stats.lost++;
    }
  }
  ctx.setLineDash([]);
  // The AVs: purple triangles with an "AV k" label.
  ctx.fillStyle = "#6a3d9a"; ctx.strokeStyle = "#fff"; ctx.lineWidth = 1;
  ctx.font = "11px sans-serif"; ctx.textBaseline = "bottom";
  for (const a of m.relays.nodes) {
    if (!SN.positionAt(m, a.node, c, p)) continue;
    const x = X(p.x), y = Y(p.y);
    ctx.beginPath(); ctx.moveTo(x, y - 9); ctx.lineTo(x + 8, y + 6); ctx.lineTo(x - 8, y + 6); ctx.closePath();
    ctx.fill(); ctx.stroke();
    ctx.fillText(`AV ${a.av}`, x + 9, y - 4);
    stats.relays++;
  }
  stats.dispatched = st.dispatched;
  stats.relayRequests = st.requests;
  return st;
};

// The hover text of AV node `node` at snapshot k.
SN.relayDetails = function (m, node, k, p) {
  const a = m.relays.byNode.get(node);
  const t = m.times[k], st = SN.relayState(m, t), e = st.last.get(node);
  return `AV ${a.av} (node ${node}), ` + (e ? `${e.kind === "dispatch" ? "dispatched" : "recalled"} at ${e.t.toFixed(1)} s` : "at the command center") +
    `\nposition (${p.x.toFixed(2)}, ${p.y.toFixed(2)}) m, altitude ${SN.fixed(a.altitude_m, 1)} m` +
    `\nflown so far ${a.flown[k].toFixed(1)} m (between snapshots), in the run ${SN.fixed(a.flight_distance_m, 1)} m` +
    `\nrun totals: airtime ${SN.fixed(a.airtime_s, 3)} s, ${a.frames ?? "-"} frames sent`;
};

// The "Now" panel's line.
SN.relayLine = function (m, t) {
  const st = SN.relayState(m, t);
  return `relays: ${st.dispatched} of ${m.relays.nodes.length} AVs dispatched; ${st.requests} requests so far ` +
    `(${st.retransmissions} retransmissions), ${st.acks} acked, ${st.lost} lost`;
};

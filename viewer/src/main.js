// main.js: the viewer's state (current time, playing, speed, layers, focus),
// the animation loop, hover details, and `window.swarmnetViewer`, the small
// interface the browser test (tests/browser/) drives.
"use strict";

SN.App = class {
  constructor(data) {
    const m = (this.model = SN.decode(data));
    this.cursor = 0; this.playing = false; this.layers = {}; this.focus = null; this.stats = null;
    this.speed = m.N > 200 ? 5 : 2;
    this.frameTimes = [];
    this.canvas = document.getElementById("map");
    this.ctx = this.canvas.getContext("2d");
    this.view = new SN.View(m.bounds);
    this.controls = new SN.Controls(this);
    this.charts();
    this.header();
    new ResizeObserver(() => this.resize()).observe(this.canvas);
    this.resize();
    this.last = null;
    requestAnimationFrame((ts) => this.tick(ts));
  }
  header() {
    const r = this.model.raw.run, m = this.model;
    document.getElementById("title").textContent = `${r.scenario} \u2014 run_id ${r.run_id}`;
    document.getElementById("run-info").textContent =
      `${r.algorithm}, seed ${r.seed} run ${r.run}; ${m.vehicleCount} vehicles` +
      (m.relays ? ` and ${m.relays.nodes.length} AVs` : "") + `, ${m.S} snapshots ` +
      `of ${m.raw.snapshot_s} s; swarmnet ${r.swarmnet_version}`;
    const key = document.getElementById("link-key");
    key.innerHTML = m.links
      ? `Links: colour = worse direction's frame success (red 0 \u2026 green 1), thick = up, ` +
        `thicker = bridge, <span style="color:#d62728">dashed red</span> = Fresnel obstruction \u2265 ${SN.OBSTRUCTION_DOMINATES_DB} dB` +
        (Array.from({ length: m.S }, (_, k) => m.links.offsets[k + 1] - m.links.offsets[k]).some((n) => n > SN.THIN_LINKS_ABOVE)
          ? `; in a snapshot of more than ${SN.THIN_LINKS_ABOVE} links all are 1 px wide (up ones opaque, down ones faint; bridges thick).` : ".")
      : "This run has no link_snapshots rows: the link, route and connectivity layers are off.";
  }
  charts() {
    const m = this.model;
    const thr = m.flows.map((f, n) => ({ label: `flow ${f.id} (${f.src}\u2192${f.dst})`, colour: SN.FLOW_COLOURS[n % SN.FLOW_COLOURS.length],
      values: f.throughput_bps.map((v) => (v === null ? null : v / 1e3)), axis: 0 }));
    this.throughput = new SN.Chart(document.getElementById("chart-throughput"), m.times, thr, ["kbit/s"]);
    SN.legend(document.getElementById("legend-throughput"), thr);
    const conn = [];
    if (m.connectivity) {
      conn.push({ label: "\u03bb2", colour: "#1f77b4", values: m.connectivity.lambda2, axis: 0 });
      conn.push({ label: "components", colour: "#d62728", values: m.connectivity.components, axis: 1, step: true, dash: [4, 3] });
    }
    const connCanvas = document.getElementById("chart-connectivity");
    this.connectivity = new SN.Chart(connCanvas, m.times, conn, ["", ""]);
    SN.legend(document.getElementById("legend-connectivity"), conn);
    if (!m.connectivity) document.getElementById("legend-connectivity").textContent = "This run has no connectivity rows.";
    // Aerial relays (relay_events): requests in each snapshot's interval
    // (t_{k-1}, t_k], and how many AVs are dispatched at t_k.
    const rel = [];
    if (m.relays) {
      rel.push({ label: "requests in the snapshot", colour: "#e6a800", axis: 0, step: true,
        values: m.times.map((t, k) => m.relays.events.filter((e) => e.kind === "request" && e.t <= t && (k === 0 || e.t > m.times[k - 1])).length) });
      rel.push({ label: "AVs dispatched", colour: "#6a3d9a", axis: 1, step: true, dash: [4, 3],
        values: m.times.map((t) => SN.relayState(m, t).dispatched) });
    }
    this.relayChart = new SN.Chart(document.getElementById("chart-relays"), m.times, rel, ["", ""]);
    SN.legend(document.getElementById("legend-relays"), rel);
    if (!m.relays) document.getElementById("legend-relays").textContent = "This run has no relay_nodes rows.";
    for (const chart of [this.throughput, this.connectivity, this.relayChart]) {
      const seek = (e) => { this.pause(); this.seek(chart.snapshotAt(e.offsetX)); };
      chart.canvas.addEventListener("pointerdown", (e) => { seek(e); chart.canvas.setPointerCapture(e.pointerId); });
      chart.canvas.addEventListener("pointermove", (e) => { if (e.buttons) seek(e); });
    }
  }
  resize() {
    const dpr = window.devicePixelRatio || 1, r = this.canvas.getBoundingClientRect();
    this.canvas.width = Math.max(1, Math.round(r.width * dpr));
    this.canvas.height = Math.max(1, Math.round(r.height * dpr));
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.view.resize(r.width, r.height);
    this.throughput.resize(); this.connectivity.resize(); this.relayChart.resize();
    this.requestDraw();
  }
  play() { if (this.cursor >= this.model.S - 1) this.cursor = 0; this.playing = true; this.requestDraw(); }
  pause() { this.playing = false; this.requestDraw(); }
  toggle() { if (this.playing) this.pause(); else this.play(); }
  seek(c) { this.cursor = Math.max(0, Math.min(this.model.S - 1, c)); this.requestDraw(); }
  step(d) { this.pause(); this.seek(Math.round(this.cursor) + d); }
  // Keyboard selection: the next/previous vehicle gets the details.
  select(d) {
    const N = this.model.N;
    const cur = this.focus && this.focus.node !== undefined && this.focus.node !== null ? this.focus.node : d > 0 ? -1 : 0;
    let node = (cur + d + N) % N;
    // With AVs the server's id is below N, a slot without trajectory rows.
    if (this.model.server && node === this.model.server.id && N > 1) node = (node + d + N) % N;
    this.focus = { node, link: null, keyboard: true };
    this.requestDraw();
  }
  requestDraw() { this.dirty = true; }
  tick(ts) {
    if (this.last !== null && this.playing) {
      const dt = Math.min(0.25, (ts - this.last) / 1000);
      const period = this.model.raw.snapshot_s || 1;
      this.cursor += (dt * this.speed) / period;
      if (this.cursor >= this.model.S - 1) { this.cursor = this.model.S - 1; this.playing = false; }
      this.dirty = true;
    }
    this.last = ts;
    if (this.dirty) this.draw();
    requestAnimationFrame((t) => this.tick(t));
  }
  draw() {
    this.dirty = false;
    const t0 = performance.now();
    this.stats = SN.drawFrame(this.ctx, this.model, this.view, this.cursor, this.layers, this.focus);
    this.throughput.draw(this.cursor);
    this.connectivity.draw(this.cursor);
    this.relayChart.draw(this.cursor);
    this.controls.update(this.cursor, this.stats.t);
    this.now();
    if (this.focus && this.focus.keyboard) this.details(this.focus, 20, 20);
    this.frameTimes.push(performance.now() - t0);
    if (this.frameTimes.length > 600) this.frameTimes.shift();
    this.drawCount = (this.drawCount || 0) + 1;
  }
  now() {
    const s = this.stats, m = this.model, k = s.snapshot;
    const lines = [`t = ${s.t.toFixed(2)} s, snapshot ${k}`,
      `vehicles: ${s.alive} alive, ${s.destroyed} destroyed, ${s.arrived} at the target`];
    for (const f of m.flows) {
      const v = f.throughput_bps[k];
      const path = m.routes && m.routes[String(f.id)] ? m.routes[String(f.id)][k] : null;
      lines.push(`flow ${f.id}: ${v === null ? "-" : (v / 1e3).toFixed(1) + " kbit/s"}` +
        (path ? `, route ${path.length ? path.join(" ") : "none"}` : ""));
    }
    if (m.relays) lines.push(SN.relayLine(m, s.t));
    if (m.connectivity) {
      const c = m.connectivity;
      lines.push(`\u03bb2 = ${SN.fixed(c.lambda2[k], 3)}, components ${c.components[k] ?? "-"}, ` +
        `largest ${c.largest_component[k] ?? "-"}, links ${c.links[k] ?? "-"}, bridges ${c.bridges[k] ?? "-"}`);
    }
    document.getElementById("now").innerText = lines.join("\n");
  }
  hover(x, y) {
    if (x === null) { if (!this.focus || !this.focus.keyboard) { this.focus = null; this.controls.showTip(null); this.requestDraw(); } return; }
    const m = this.model, v = this.view, p = { x: 0, y: 0 }, q = { x: 0, y: 0 };
    let best = null, bestD = 81;  // 9 px
    for (let i = 0; i < m.N; i++) {
      if (!SN.positionAt(m, i, this.cursor, p)) continue;
      const dx = v.sx(p.x) - x, dy = v.sy(p.y) - y, d = dx * dx + dy * dy;
      if (d < bestD) { bestD = d; best = i; }
    }
    let link = null;
    if (best === null && this.layers.links && m.links) {
      const k = Math.floor(this.cursor), L = m.links;
      let ld = 25;  // 5 px
      for (let l = L.offsets[k]; l < L.offsets[k + 1]; l++) {
        const pa = SN.nodePosition(m, L.ab[2 * l], this.cursor, p), pb = SN.nodePosition(m, L.ab[2 * l + 1], this.cursor, q);
        if (!pa || !pb) continue;
        const d = SN.segmentDistance2(x, y, v.sx(pa.x), v.sy(pa.y), v.sx(pb.x), v.sy(pb.y));
        if (d < ld) { ld = d; link = l; }
      }
    }
    this.focus = best === null && link === null ? null : { node: best, link };
    this.details(this.focus, x, y);
    this.requestDraw();
  }
  details(focus, x, y) {
    if (!focus) { this.controls.showTip(null); return; }
    const m = this.model, k = Math.floor(this.cursor), p = { x: 0, y: 0 };
    let text;
    if (focus.node !== null && focus.node !== undefined) {
      const i = focus.node, t = m.times[k];
      SN.positionAt(m, i, this.cursor, p);
      if (m.isRelay[i]) { this.controls.showTip(SN.relayDetails(m, i, k, p), x, y); return; }
      const state = m.destroyedAt[i] <= t || !m.alive[k * m.N + i] ? "destroyed" + (Number.isFinite(m.destroyedAt[i]) ? ` at ${m.destroyedAt[i].toFixed(1)} s` : "")
        : m.arrivedAt[i] <= t ? `at the target since ${m.arrivedAt[i].toFixed(1)} s` : "alive";
      text = `vehicle ${i} (${state})\nposition (${p.x.toFixed(2)}, ${p.y.toFixed(2)}) m`;
      if (m.known) {
        const a = (k * m.N + i) * 2;
        text += `\nknowledge (Algorithm 2): ${m.known[k * m.N + i]} items` +
          `\n  age of vehicle/threat items: max ${SN.fixed(m.ages[a], 2)} s, mean ${SN.fixed(m.ages[a + 1], 2)} s`;
      }
      if (m.articulation && m.articulation[k] && m.articulation[k].includes(i)) text += "\narticulation point";
    } else {
      const L = SN.linkAt(m, focus.link);
      text = `link ${L.a} \u2013 ${L.b}${L.linked ? " (up)" : " (down)"}${L.bridge ? ", bridge" : ""}` +
        `\nframe success ${L.a}\u2192${L.b} ${SN.fixed(L.success_ab, 3)}, ${L.b}\u2192${L.a} ${SN.fixed(L.success_ba, 3)}` +
        `\nSNR ${SN.fixed(L.snr_ab_db, 1)} / ${SN.fixed(L.snr_ba_db, 1)} dB` +
        `\npath loss ${SN.fixed(L.path_loss_db, 1)} dB, obstruction ${SN.fixed(L.obstruction_db, 1)} dB`;
    }
    this.controls.showTip(text, x, y);
  }
  // Frame-time measurement for the browser test: plays for `frames`
  // animation frames and reports the mean and worst draw time and the mean
  // interval between requestAnimationFrame callbacks.
  measure(frames) {
    return new Promise((resolve) => {
      const draws0 = this.drawCount || 0;
      const stamps = [];
      this.seek(0); this.play();
      const loop = (ts) => {
        stamps.push(ts);
        if (!this.playing) this.play();
        if (stamps.length <= frames) { requestAnimationFrame(loop); return; }
        this.pause();
        // The draws since the start (frameTimes keeps the last 600).
        const draws = this.frameTimes.slice(-Math.min(this.frameTimes.length, this.drawCount - draws0));
        const gaps = stamps.slice(1).map((s, n) => s - stamps[n]);
        const q = (v, f) => { const s = [...v].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(f * s.length))]; };
        resolve({ frames: gaps.length, mean_interval_ms: gaps.reduce((a, b) => a + b, 0) / gaps.length,
          median_interval_ms: q(gaps, 0.5), p90_interval_ms: q(gaps, 0.9),
          mean_draw_ms: draws.reduce((a, b) => a + b, 0) / Math.max(1, draws.length),
          median_draw_ms: q(draws, 0.5), max_draw_ms: Math.max(...draws), draws: draws.length });
      };
      requestAnimationFrame(loop);
    });
  }
};

SN.fixed = (v, n) => (v === null || v === undefined || !Number.isFinite(v) ? "-" : Number(v).toFixed(n));

(function start() {
  let app = null;
  try {
    const data = JSON.parse(document.getElementById("replay-data").textContent);
    app = new SN.App(data);
  } catch (e) {
    document.getElementById("run-info").textContent = "cannot show this replay: " + e.message;
    throw e;
  }
  window.swarmnetViewer = {
    app,
    get model() { return app.model; },
    get stats() { return app.stats; },
    get cursor() { return app.cursor; },
    get playing() { return app.playing; },
    seek: (k) => { app.seek(k); app.draw(); return app.stats; },
    play: () => app.play(),
    pause: () => app.pause(),
    measure: (frames) => app.measure(frames),
  };
})();

// charts.js: the panel's time series (each flow's throughput per snapshot;
// algebraic connectivity and components) with a cursor at the current time.
// Clicking or dragging on a chart seeks.
"use strict";

SN.Chart = class {
  // series: [{label, colour, values (one per snapshot, null = none), axis: 0 left | 1 right, step}]
  constructor(canvas, times, series, units) {
    this.canvas = canvas; this.times = times; this.series = series; this.units = units;
    this.ctx = canvas.getContext("2d");
    this.resize();
  }
  resize() {
    const dpr = window.devicePixelRatio || 1, r = this.canvas.getBoundingClientRect();
    this.w = Math.max(50, r.width); this.h = Math.max(40, r.height);
    this.canvas.width = Math.round(this.w * dpr); this.canvas.height = Math.round(this.h * dpr);
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    this.pad = { l: 44, r: this.series.some((s) => s.axis === 1) ? 34 : 8, t: 6, b: 18 };
    this.max = [0, 0];
    for (const s of this.series) for (const v of s.values) if (v !== null && Number.isFinite(v)) this.max[s.axis] = Math.max(this.max[s.axis], v);
    this.max = this.max.map((v) => (v > 0 ? v * 1.08 : 1));
  }
  px(k) {
    const t0 = this.times[0], t1 = this.times[this.times.length - 1];
    return this.pad.l + (t1 > t0 ? (this.times[k] - t0) / (t1 - t0) : 0) * (this.w - this.pad.l - this.pad.r);
  }
  // The snapshot under pixel x.
  snapshotAt(x) {
    let best = 0;
    for (let k = 0; k < this.times.length; k++) if (Math.abs(this.px(k) - x) < Math.abs(this.px(best) - x)) best = k;
    return best;
  }
  draw(cursor) {
    const { ctx, w, h, pad } = this;
    ctx.clearRect(0, 0, w, h);
    ctx.strokeStyle = "#ccc"; ctx.lineWidth = 1;
    ctx.strokeRect(pad.l, pad.t, w - pad.l - pad.r, h - pad.t - pad.b);
    ctx.fillStyle = "#666"; ctx.font = "10px sans-serif";
    ctx.textAlign = "right"; ctx.textBaseline = "top";
    ctx.fillText(SN.shortNumber(this.max[0] / 1.08) + " " + this.units[0], pad.l - 2, pad.t);
    ctx.textBaseline = "bottom"; ctx.fillText("0", pad.l - 2, h - pad.b);
    if (pad.r > 8) {
      ctx.textAlign = "left"; ctx.textBaseline = "top";
      ctx.fillText(SN.shortNumber(this.max[1] / 1.08) + (this.units[1] ? " " + this.units[1] : ""), w - pad.r + 2, pad.t);
    }
    ctx.textAlign = "center"; ctx.textBaseline = "top";
    const tl = this.times[this.times.length - 1];
    ctx.fillText("0", pad.l, h - pad.b + 3); ctx.fillText(SN.shortNumber(tl) + " s", w - pad.r - 12, h - pad.b + 3);
    const y = (v, axis) => h - pad.b - (v / this.max[axis]) * (h - pad.t - pad.b);
    for (const s of this.series) {
      ctx.strokeStyle = s.colour; ctx.lineWidth = 1.5; ctx.setLineDash(s.dash || []);
      ctx.beginPath();
      let open = false;
      s.values.forEach((v, k) => {
        if (v === null || !Number.isFinite(v)) { open = false; return; }
        const x = this.px(k), yy = y(v, s.axis);
        if (!open) { ctx.moveTo(x, yy); open = true; } else if (s.step) { ctx.lineTo(x, y(s.values[k - 1], s.axis)); ctx.lineTo(x, yy); } else ctx.lineTo(x, yy);
      });
      ctx.stroke();
    }
    ctx.setLineDash([]);
    // The cursor.
    const k = Math.floor(cursor), f = cursor - k;
    const x = k + 1 < this.times.length ? this.px(k) + (this.px(k + 1) - this.px(k)) * f : this.px(Math.min(k, this.times.length - 1));
    ctx.strokeStyle = "#1f5fbf"; ctx.lineWidth = 1.5;
    ctx.beginPath(); ctx.moveTo(x, pad.t); ctx.lineTo(x, h - pad.b); ctx.stroke();
  }
};

SN.shortNumber = function (v) {
  if (!Number.isFinite(v)) return "-";
  const a = Math.abs(v);
  if (a >= 1e6) return (v / 1e6).toFixed(a >= 1e7 ? 0 : 1) + "M";
  if (a >= 1e3) return (v / 1e3).toFixed(a >= 1e4 ? 0 : 1) + "k";
  if (a >= 10 || a === 0) return v.toFixed(0);
  return v.toPrecision(2);
};

SN.legend = function (el, series) {
  el.innerHTML = "";
  for (const s of series) {
    const sw = document.createElement("span");
    sw.className = "swatch"; sw.style.background = s.colour;
    el.append(sw, document.createTextNode(s.label));
  }
};

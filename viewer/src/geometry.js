// geometry.js: the map's view (world metres <-> canvas pixels, y up), pan and
// zoom, and hit tests for hovering.
"use strict";

SN.View = class {
  constructor(bounds) { this.bounds = bounds; this.w = 1; this.h = 1; this.fit(); }
  resize(w, h) { this.w = w; this.h = h; this.fit(); }
  fit() {
    const b = this.bounds, pad = 24;
    const bw = Math.max(b.x1 - b.x0, 1e-6), bh = Math.max(b.y1 - b.y0, 1e-6);
    this.scale = Math.max(1e-6, Math.min((this.w - 2 * pad) / bw, (this.h - 2 * pad) / bh));
    this.cx = (b.x0 + b.x1) / 2; this.cy = (b.y0 + b.y1) / 2;
  }
  sx(x) { return this.w / 2 + (x - this.cx) * this.scale; }
  sy(y) { return this.h / 2 - (y - this.cy) * this.scale; }
  wx(px) { return this.cx + (px - this.w / 2) / this.scale; }
  wy(py) { return this.cy - (py - this.h / 2) / this.scale; }
  pan(dx, dy) { this.cx -= dx / this.scale; this.cy += dy / this.scale; }
  zoom(factor, px, py) {
    const x = this.wx(px), y = this.wy(py);
    this.scale *= factor;
    this.cx = x - (px - this.w / 2) / this.scale; this.cy = y + (py - this.h / 2) / this.scale;
  }
};

// Squared pixel distance from p to the segment a-b.
SN.segmentDistance2 = function (px, py, ax, ay, bx, by) {
  const dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  let t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0;
  t = Math.max(0, Math.min(1, t));
  const qx = ax + t * dx - px, qy = ay + t * dy - py;
  return qx * qx + qy * qy;
};

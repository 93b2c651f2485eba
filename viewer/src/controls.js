// controls.js: play/pause, speed, the time slider, stepping, layer toggles,
// keyboard, pan/zoom and the hover/selection details.
"use strict";

SN.SPEEDS = [0.5, 1, 2, 5, 10, 20, 50];  // simulated seconds per second

SN.LAYERS = [
  // [key, label, on by default, needs]
  ["obstacles", "obstacles", true, null],
  ["threats", "threats and orbits", true, null],
  ["target", "target and server", true, null],
  ["trails", "trails", true, null],
  ["ids", "vehicle ids", true, null],
  ["links", "links", true, "links"],
  ["routes", "DSR routes", true, "routes"],
  ["articulation", "articulation points", true, "articulation"],
  ["relays", "aerial relays", true, "relays"],
  ["knowledge", "colour by knowledge age", false, "known"],
];

SN.Controls = class {
  constructor(app) {
    this.app = app;
    const $ = (id) => document.getElementById(id);
    this.el = { play: $("play"), back: $("step-back"), fwd: $("step-forward"), speed: $("speed"),
      slider: $("slider"), clock: $("clock"), layers: $("layers"), map: $("map"), tip: $("tooltip"),
      help: $("help"), helpButton: $("help-button") };
    const { el } = this, m = app.model;
    el.slider.max = String(m.S - 1);
    for (const s of SN.SPEEDS) {
      const o = document.createElement("option");
      o.value = String(s); o.textContent = s + "\u00d7";
      if (s === app.speed) o.selected = true;
      el.speed.append(o);
    }
    el.play.addEventListener("click", () => app.toggle());
    el.back.addEventListener("click", () => app.step(-1));
    el.fwd.addEventListener("click", () => app.step(1));
    el.speed.addEventListener("change", () => { app.speed = Number(el.speed.value); });
    el.slider.addEventListener("input", () => { app.pause(); app.seek(Number(el.slider.value)); });
    el.helpButton.addEventListener("click", () => this.toggleHelp());
    SN.LAYERS.forEach(([key, label, on, needs], n) => {
      const present = !needs || Boolean(m[needs]);
      app.layers[key] = on && present;
      const lab = document.createElement("label");
      const box = document.createElement("input");
      box.type = "checkbox"; box.checked = app.layers[key]; box.disabled = !present; box.id = "layer-" + key;
      box.addEventListener("change", () => { app.layers[key] = box.checked; app.requestDraw(); });
      lab.append(box, document.createTextNode(` ${n + 1} ${label}` + (present ? "" : " (not in this run)")));
      if (!present) lab.className = "absent";
      el.layers.append(lab);
    });
    document.addEventListener("keydown", (e) => this.key(e));
    this.pointer();
  }
  toggleHelp() {
    this.el.help.hidden = !this.el.help.hidden;
    this.el.helpButton.setAttribute("aria-expanded", String(!this.el.help.hidden));
  }
  key(e) {
    const app = this.app;
    if (e.target && (e.target.tagName === "SELECT" || (e.target.tagName === "INPUT" && e.target.type === "range"))) {
      if (e.key !== " ") return;  // the slider and the speed menu keep their own arrow keys
    }
    const n = e.key === "0" ? 10 : Number(e.key);  // 0 toggles the tenth layer
    if (e.key === " ") app.toggle();
    else if (e.key === "ArrowRight") app.step(e.shiftKey ? 10 : 1);
    else if (e.key === "ArrowLeft") app.step(e.shiftKey ? -10 : -1);
    else if (e.key === "Home") { app.pause(); app.seek(0); }
    else if (e.key === "End") { app.pause(); app.seek(app.model.S - 1); }
    else if (e.key === "+" || e.key === "=") this.speedBy(1);
    else if (e.key === "-") this.speedBy(-1);
    else if (e.key === "?") this.toggleHelp();
    else if (e.key === "n" || e.key === "p") app.select(e.key === "n" ? 1 : -1);
    else if (e.key === "Escape") { app.focus = null; this.el.tip.hidden = true; app.requestDraw(); }
    else if (n >= 1 && n <= SN.LAYERS.length) {
      const box = document.getElementById("layer-" + SN.LAYERS[n - 1][0]);
      if (box.disabled) return;
      box.checked = !box.checked; box.dispatchEvent(new Event("change"));
    } else return;
    e.preventDefault();
  }
  speedBy(d) {
    const i = Math.max(0, Math.min(SN.SPEEDS.length - 1, SN.SPEEDS.indexOf(this.app.speed) + d));
    this.app.speed = SN.SPEEDS[i];
    this.el.speed.value = String(this.app.speed);
  }
  pointer() {
    const { map } = this.el, app = this.app;
    let drag = null;
    map.addEventListener("pointerdown", (e) => { drag = { x: e.offsetX, y: e.offsetY }; map.setPointerCapture(e.pointerId); });
    map.addEventListener("pointerup", () => { drag = null; });
    map.addEventListener("pointermove", (e) => {
      if (drag) {
        app.view.pan(e.offsetX - drag.x, e.offsetY - drag.y);
        drag = { x: e.offsetX, y: e.offsetY };
        app.requestDraw();
        return;
      }
      app.hover(e.offsetX, e.offsetY);
    });
    map.addEventListener("pointerleave", () => { if (!drag) app.hover(null, null); });
    map.addEventListener("wheel", (e) => { e.preventDefault(); app.view.zoom(Math.exp(-e.deltaY * 0.0015), e.offsetX, e.offsetY); app.requestDraw(); }, { passive: false });
    map.addEventListener("dblclick", () => { app.view.fit(); app.requestDraw(); });
  }
  showTip(text, x, y) {
    const tip = this.el.tip;
    if (!text) { tip.hidden = true; return; }
    tip.textContent = text; tip.hidden = false;
    const w = this.el.map.clientWidth;
    tip.style.left = Math.min(x + 14, w - 330) + "px"; tip.style.top = (y + 14) + "px";
  }
  update(c, t) {
    this.el.slider.value = String(Math.floor(c));
    this.el.clock.textContent = `t = ${t.toFixed(1)} s  (snapshot ${Math.floor(c)} / ${this.app.model.S - 1})`;
    this.el.play.innerHTML = this.app.playing ? "&#10074;&#10074;" : "&#9654;";
    this.el.play.setAttribute("aria-label", this.app.playing ? "pause" : "play");
  }
};

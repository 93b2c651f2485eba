// Where a frame of a `swarmnet replay` page goes, in headless Chromium with
// the software canvas (docs/VIEWER.md, "Frame times"):
//
//   node frame-profile.mjs PAGE.html [--frames N] [--label TEXT] [--json OUT.json]
//
// For each layer configuration (all layers; without links; without trails;
// without obstacles; no optional layer at all; all layers again, since the
// first configuration played tends to be slower) it plays the page for N
// animation frames (default 120) and records the interval between
// requestAnimationFrame callbacks (what a viewer sees) and the page's own
// script time per frame; then it draws 20 frames with the canvas flushed
// after each (a 1-pixel getImageData makes the software renderer rasterize
// the frame before the call returns), which times script plus raster. The
// difference between configurations says which layer costs what. It also
// reads Chrome's Performance.getMetrics over the played frames, after 30
// warm-up frames: TaskDuration and ScriptDuration (busy fractions of the main
// thread) and ProcessTime and ThreadTime, CPU time of the renderer process
// and its main thread, which the machine's load does not inflate. Prints one JSON document (and writes it to --json).
import { chromium } from "playwright-core";
import { pathToFileURL } from "node:url";
import { writeFileSync, statSync } from "node:fs";
import os from "node:os";
import path from "node:path";

const args = process.argv.slice(2);
const page_file = args[0];
const opt = (name, dflt) => { const i = args.indexOf("--" + name); return i < 0 ? dflt : args[i + 1]; };
const frames = Number(opt("frames", "120"));

// In the page: play from the start for n animation frames, timing each
// draw (script only) and the intervals between requestAnimationFrame
// callbacks. Self-contained (it wraps the app's draw), so it measures a page
// of any version of the viewer the same way.
const playFrames = (n) => new Promise((resolve) => {
  const a = window.swarmnetViewer.app, draw = a.draw, draws = [], stamps = [];
  a.draw = function () { const t0 = performance.now(); draw.call(a); draws.push(performance.now() - t0); };
  a.seek(0); a.play();
  const loop = (ts) => {
    stamps.push(ts);
    if (!a.playing) a.play();
    if (stamps.length <= n) { requestAnimationFrame(loop); return; }
    a.pause(); a.draw = draw;
    const gaps = stamps.slice(1).map((s, j) => s - stamps[j]);
    const q = (v, f) => { const s = [...v].sort((x, y) => x - y); return s[Math.min(s.length - 1, Math.floor(f * s.length))]; };
    const mean = (v) => v.reduce((x, y) => x + y, 0) / Math.max(1, v.length);
    resolve({ frames: gaps.length, draws: draws.length, mean_interval_ms: mean(gaps), median_interval_ms: q(gaps, 0.5),
      p90_interval_ms: q(gaps, 0.9), mean_draw_ms: mean(draws), median_draw_ms: q(draws, 0.5), max_draw_ms: Math.max(...draws) });
  };
  requestAnimationFrame(loop);
});

const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"],
});
const configs = [
  ["all layers", {}],
  ["without links", { links: false }],
  ["without trails", { trails: false }],
  ["without obstacles", { obstacles: false }],
  ["vehicles only", { obstacles: false, threats: false, target: false, trails: false, ids: false, links: false,
    routes: false, articulation: false, relays: false }],
  ["all layers again", {}],
];
const out = { page: path.basename(page_file), page_bytes: statSync(page_file).size, frames,
  label: opt("label", ""), measured_at: new Date().toISOString(),
  machine: `${os.cpus()[0].model}, ${os.cpus().length} cores, ${os.hostname()}`,
  viewport: "1280 x 800", load_average_1min: [], chromium: browser.version(), configs: [] };
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send("Performance.enable");
  await page.goto(pathToFileURL(path.resolve(page_file)).href);
  await page.waitForFunction(() => window.swarmnetViewer && window.swarmnetViewer.stats, null, { timeout: 60000 });
  // Warm-up (the first frames compile the script and build the static layer).
  await page.evaluate(playFrames, 30);
  const metrics = async () => Object.fromEntries((await cdp.send("Performance.getMetrics")).metrics.map((m) => [m.name, m.value]));
  for (const [name, off] of configs) {
    out.load_average_1min.push(os.loadavg()[0]);
    await page.evaluate((o) => {
      const a = window.swarmnetViewer.app;
      a.savedLayers = a.savedLayers || { ...a.layers };
      Object.assign(a.layers, a.savedLayers, o);
    }, off);
    const m0 = await metrics();
    const played = await page.evaluate(playFrames, frames);
    const m1 = await metrics();
    const m2 = await metrics();
    const flushed = await page.evaluate(() => {
      const a = window.swarmnetViewer.app, times = [];
      for (let j = 0; j < 20; j++) {
        a.cursor = (j * (a.model.S - 1)) / 20;
        const t0 = performance.now();
        a.draw();
        a.ctx.getImageData(0, 0, 1, 1);
        times.push(performance.now() - t0);
      }
      times.sort((x, y) => x - y);
      return { median_ms: times[10], mean_ms: times.reduce((x, y) => x + y, 0) / times.length };
    });
    const m3 = await metrics();
    const seconds = m1.Timestamp - m0.Timestamp;
    // CPU time, which the machine's load does not inflate: the renderer
    // process (main thread, raster and compositor threads) per played frame,
    // and the main thread per flushed frame.
    played.renderer_cpu_ms_per_frame = (1e3 * (m1.ProcessTime - m0.ProcessTime)) / played.frames;
    played.main_thread_cpu_ms_per_frame = (1e3 * (m1.ThreadTime - m0.ThreadTime)) / played.frames;
    flushed.main_thread_cpu_ms = (1e3 * (m3.ThreadTime - m2.ThreadTime)) / 20;
    out.configs.push({ name, played, flushed,
      main_thread_busy: (m1.TaskDuration - m0.TaskDuration) / seconds,
      script_busy: (m1.ScriptDuration - m0.ScriptDuration) / seconds, stats: await page.evaluate(() => window.swarmnetViewer.stats) });
  }
} finally {
  await browser.close();
}
const text = JSON.stringify(out, null, 1);
if (opt("json")) writeFileSync(opt("json"), text + "\n");
console.log(text);

// End-to-end test of a `swarmnet replay` page in headless Chromium (Debian's
// chromium package) driven by playwright-core (docs/VIEWER.md):
//
//   node replay-test.mjs PAGE.html --vehicles N --obstacles N --threats N
//        [--links yes|no [--routes no] [--link-rows FILE]] [--relays N] [--screenshot FILE.png]
//        [--relay-requests N] [--measure FRAMES]
//
// Checks that the page loads with no console errors, draws the expected
// numbers of vehicles, obstacles and threats, that play advances time, the
// slider seeks, the step button and the arrow keys step one snapshot,
// hovering a vehicle shows its details, and that the link/route layers are
// drawn (--links yes; with --link-rows, that the page decodes those
// link_snapshots rows within the quantisation) or shown as absent (--links no); --relays N that N
// AVs, request marks and a dispatch are drawn and the panel's relay chart
// counts --relay-requests requests (0: the layer and the chart are absent). --measure plays
// FRAMES animation frames and prints the frame times as JSON. Exit 0 when
// every check passes, 1 otherwise (each failure printed).
import { chromium } from "playwright-core";
import { pathToFileURL } from "node:url";
import path from "node:path";
import { readFileSync } from "node:fs";

const args = process.argv.slice(2);
const page_file = args[0];
const opt = (name, dflt) => { const i = args.indexOf("--" + name); return i < 0 ? dflt : args[i + 1]; };
const expected = { vehicles: Number(opt("vehicles")), obstacles: Number(opt("obstacles")), threats: Number(opt("threats", "0")) };
const links = opt("links", "no") === "yes";
const routes = opt("routes", "yes") === "yes";  // with --links yes: --routes no for a run without flows
const failures = [];
const check = (ok, what) => { console.log(`${ok ? "ok  " : "FAIL"} ${what}`); if (!ok) failures.push(what); };

const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"],
});
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  // Self-contained: any request other than the file itself fails the test.
  const requests = [];
  context.on("request", (r) => { if (!r.url().startsWith("file:")) requests.push(r.url()); });
  const page = await context.newPage();
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error" || m.type() === "warning") errors.push(`${m.type()}: ${m.text()}`); });
  page.on("pageerror", (e) => errors.push("pageerror: " + e.message));
  await page.goto(pathToFileURL(path.resolve(page_file)).href);
  await page.waitForFunction(() => window.swarmnetViewer && window.swarmnetViewer.stats, null, { timeout: 30000 });
  const S = await page.evaluate(() => window.swarmnetViewer.model.S);
  check(S > 2, `the run has snapshots (${S})`);

  // Counts drawn at a mid-run snapshot, before anything is destroyed or not.
  let st = await page.evaluate(() => window.swarmnetViewer.seek(0));
  check(st.vehicles === expected.vehicles, `vehicles drawn: ${st.vehicles}, expected ${expected.vehicles}`);
  check(st.obstacles === expected.obstacles, `obstacles drawn: ${st.obstacles}, expected ${expected.obstacles}`);
  check(st.threats === expected.threats, `threats drawn: ${st.threats}, expected ${expected.threats}`);

  // Play advances time.
  await page.click("#play");
  await page.waitForTimeout(800);
  const after = await page.evaluate(() => ({ c: window.swarmnetViewer.cursor, playing: window.swarmnetViewer.playing }));
  check(after.c > 0, `play advances time (cursor ${after.c.toFixed(3)} after 0.8 s)`);
  await page.click("#play");  // pause
  check(!(await page.evaluate(() => window.swarmnetViewer.playing)), "the play button pauses again");

  // The slider seeks.
  const target = Math.floor((S - 1) / 2);
  await page.locator("#slider").fill(String(target));
  let c = await page.evaluate(() => window.swarmnetViewer.cursor);
  check(c === target, `slider seeks to snapshot ${target} (cursor ${c})`);
  // The clock is redrawn on the next animation frame: wait for it (bounded).
  await page
    .waitForFunction((t) => document.querySelector("#clock").textContent.includes(`snapshot ${t} `),
                     target, {timeout: 5000})
    .catch(() => {});
  const clock = await page.textContent("#clock");
  check(clock.includes(`snapshot ${target} `), `the clock shows snapshot ${target}: "${clock}"`);

  // Step button and keyboard.
  await page.click("#step-forward");
  c = await page.evaluate(() => window.swarmnetViewer.cursor);
  check(c === target + 1, `step forward: cursor ${c}, expected ${target + 1}`);
  await page.focus("#map");
  await page.keyboard.press("ArrowLeft");
  c = await page.evaluate(() => window.swarmnetViewer.cursor);
  check(c === target, `ArrowLeft steps back: cursor ${c}, expected ${target}`);
  await page.keyboard.press("End");
  c = await page.evaluate(() => window.swarmnetViewer.cursor);
  check(c === S - 1, `End goes to the last snapshot: cursor ${c}`);
  await page.keyboard.press("Home");

  // Hover over vehicle 0 shows its details.
  await page.evaluate((k) => window.swarmnetViewer.seek(k), target);
  const at = await page.evaluate(() => {
    const a = window.swarmnetViewer.app, p = { x: 0, y: 0 };
    for (let i = 0; i < a.model.N; i++) {
      if (SN.positionAt(a.model, i, a.cursor, p)) {
        const r = a.canvas.getBoundingClientRect();
        return { i, x: r.left + a.view.sx(p.x), y: r.top + a.view.sy(p.y) };
      }
    }
    return null;
  });
  await page.mouse.move(at.x, at.y);
  await page.waitForTimeout(100);
  const tip = await page.evaluate(() => { const t = document.getElementById("tooltip"); return t.hidden ? "" : t.textContent; });
  check(/^vehicle \d+/.test(tip) && tip.includes("position"), `hovering a vehicle shows its details: "${tip.split("\n")[0]}"`);
  await page.mouse.move(5, 5);

  // Link, route and connectivity layers.
  st = await page.evaluate(() => window.swarmnetViewer.stats);
  const boxes = await page.evaluate(() => ({ links: document.getElementById("layer-links").disabled, routes: document.getElementById("layer-routes").disabled }));
  if (links) {
    check(!boxes.links && boxes.routes !== routes, `the link${routes ? " and route layers are" : " layer is"} available`);
    let drawn = { links: 0, routes: 0 };
    for (let k = 0; k < S; k++) {
      const s = await page.evaluate((kk) => window.swarmnetViewer.seek(kk), k);
      drawn.links = Math.max(drawn.links, s.links); drawn.routes = Math.max(drawn.routes, s.routes);
      if (drawn.links && drawn.routes) break;
    }
    check(drawn.links > 0, `links drawn (up to ${drawn.links} in a snapshot)`);
    if (routes) check(drawn.routes > 0, `routes drawn (up to ${drawn.routes} in a snapshot)`);
    else check(boxes.routes, "a run without flows has the route layer marked absent");
    // --link-rows FILE: link_snapshots rows (sqlite3's "|"-separated
    // snapshot, a, b, the six values, linked, bridge; NULL empty) the page's
    // decoded links must hold, each value within half its column's
    // quantisation step (docs/VIEWER.md, "The page's data").
    if (opt("link-rows")) {
      const rows = readFileSync(opt("link-rows"), "utf8").trim().split("\n").map((l) => l.split("|"));
      const bad = await page.evaluate((rows) => {
        const m = window.swarmnetViewer.model, L = m.links, out = [];
        for (const r of rows) {
          const [k, a, b] = r.slice(0, 3).map(Number);
          let l = L.offsets[k];
          while (l < L.offsets[k + 1] && !(L.ab[2 * l] === a && L.ab[2 * l + 1] === b)) l++;
          if (l >= L.offsets[k + 1]) { out.push(`snapshot ${k} link ${a}-${b} missing`); continue; }
          for (let c = 0; c < 6; c++) {
            const want = r[3 + c] === "" ? NaN : Number(r[3 + c]), got = L.values[6 * l + c];
            const ok = Number.isNaN(want) ? Number.isNaN(got) : Math.abs(got - want) <= L.step[c] / 2 + 1e-4;
            if (!ok) out.push(`snapshot ${k} link ${a}-${b} column ${c}: ${got}, stored ${want} (step ${L.step[c]})`);
          }
          const flags = (r[9] === "1" ? 1 : 0) | (r[10] === "1" ? 2 : 0);
          if (L.flags[l] !== flags) out.push(`snapshot ${k} link ${a}-${b}: flags ${L.flags[l]}, stored ${flags}`);
        }
        return out;
      }, rows);
      check(rows.length > 0 && bad.length === 0,
        `${rows.length} link rows decode within half a step of the database${bad.length ? ": " + bad.slice(0, 5).join("; ") : ""}`);
    }
  } else {
    check(boxes.links && boxes.routes, "without link_snapshots the link and route layers are marked absent");
  }
  // The aerial-relay layer (--relays N: the run's relay_nodes rows; 0: the
  // layer must be marked absent).
  const relays = opt("relays");
  if (relays !== undefined) {
    const absent = await page.evaluate(() => document.getElementById("layer-relays").disabled);
    const chart = await page.evaluate(() => ({ series: window.swarmnetViewer.app.relayChart.series.map((x) => x.values),
      legend: document.getElementById("legend-relays").textContent }));
    if (Number(relays) === 0) {
      check(absent, "without relay_nodes the relay layer is marked absent");
      check(chart.series.length === 0 && chart.legend.includes("no relay_nodes"), `without relay_nodes the relay chart says so: "${chart.legend}"`);
    } else {
      check(!absent, "the relay layer is available");
      // The panel's chart: requests per snapshot add up to the database's
      // (--relay-requests: relay_events requests up to the last snapshot),
      // and some AV is dispatched at some snapshot.
      const want = Number(opt("relay-requests", "-1"));
      const sum = chart.series.length === 2 ? chart.series[0].reduce((a, b) => a + b, 0) : -1;
      const most = chart.series.length === 2 ? Math.max(...chart.series[1]) : -1;
      check(sum === want && want > 0, `the relay chart's requests per snapshot add up to ${sum}, expected ${want}`);
      check(most >= 1 && most <= Number(relays), `the relay chart shows up to ${most} AVs dispatched (of ${relays})`);
      const seen = { relays: 0, requests: 0, retransmissions: 0, dispatched: 0, at: -1 };
      for (let k = 0; k < S; k++) {
        const s = await page.evaluate((kk) => window.swarmnetViewer.seek(kk), k);
        seen.relays = Math.max(seen.relays, s.relays); seen.requests = Math.max(seen.requests, s.requests);
        if (s.dispatched > 0 && seen.at < 0) seen.at = k;
        seen.dispatched = Math.max(seen.dispatched, s.dispatched);
      }
      st = await page.evaluate(() => window.swarmnetViewer.seek(0));
      check(st.relays === Number(relays), `AVs drawn: ${st.relays}, expected ${relays}`);
      check(st.vehicles === expected.vehicles, `AVs are not counted as vehicles (${st.vehicles} vehicles)`);
      check(seen.requests > 0, `request marks drawn (up to ${seen.requests} in a snapshot)`);
      check(seen.dispatched > 0, `an AV is shown dispatched (first at snapshot ${seen.at})`);
      // Hover the first AV where it is dispatched: its details.
      await page.evaluate((k) => window.swarmnetViewer.seek(k), Math.max(0, seen.at));
      const av = await page.evaluate(() => {
        const a = window.swarmnetViewer.app, m = a.model, p = { x: 0, y: 0 }, node = m.relays.nodes[0].node;
        SN.positionAt(m, node, a.cursor, p);
        const r = a.canvas.getBoundingClientRect();
        return { x: r.left + a.view.sx(p.x), y: r.top + a.view.sy(p.y) };
      });
      await page.mouse.move(av.x, av.y);
      await page.waitForTimeout(100);
      const avTip = await page.evaluate(() => { const t = document.getElementById("tooltip"); return t.hidden ? "" : t.textContent; });
      check(/^AV \d+ \(node \d+\)/.test(avTip) && avTip.includes("altitude") && avTip.includes("airtime"),
        `hovering an AV shows its details: "${avTip.replace(/\n/g, " | ")}"`);
      await page.mouse.move(5, 5);
      const now = await page.textContent("#now");
      check(now.includes("relays: "), "the Now panel has the relay line");
      // N steps through vehicles and AVs, never the server's id (below N here).
      const picked = await page.evaluate(() => {
        const a = window.swarmnetViewer.app, out = [];
        a.focus = null;
        for (let j = 0; j < a.model.N; j++) { a.select(1); out.push(a.focus.node); }
        a.focus = null;
        return { out, server: a.model.server ? a.model.server.id : -1 };
      });
      check(!picked.out.includes(picked.server), `N/P selection skips the server's id ${picked.server} (${picked.out.join(" ")})`);
      // Key 9 toggles the ninth layer: the relays.
      await page.focus("#map");
      await page.keyboard.press("9");
      st = await page.evaluate(() => { window.swarmnetViewer.app.draw(); return window.swarmnetViewer.stats; });
      check(st.relays === 0, `key 9 hides the relay layer (${st.relays} AVs drawn)`);
      await page.keyboard.press("9");
    }
  }
  // Toggling a layer by key: 1 = obstacles.
  await page.focus("#map");
  await page.keyboard.press("1");
  st = await page.evaluate(() => { window.swarmnetViewer.app.draw(); return window.swarmnetViewer.stats; });
  check(st.obstacles === 0, `key 1 hides the obstacles (${st.obstacles} drawn)`);
  await page.keyboard.press("1");

  if (opt("screenshot")) {
    await page.evaluate((k) => window.swarmnetViewer.seek(k), Math.floor((S - 1) * 0.6));
    await page.mouse.move(5, 5);
    await page.screenshot({ path: opt("screenshot") });
    console.log(`screenshot: ${opt("screenshot")}`);
  }
  if (opt("measure")) {
    const m = await page.evaluate((n) => window.swarmnetViewer.measure(n), Number(opt("measure")));
    console.log("frame-times " + JSON.stringify(m));
  }
  check(errors.length === 0, `no console errors or warnings${errors.length ? ": " + errors.join(" | ") : ""}`);
  check(requests.length === 0, `no network requests${requests.length ? ": " + requests.join(" ") : ""}`);
} finally {
  await browser.close();
}
if (failures.length) {
  console.log(`${failures.length} check(s) failed`);
  process.exit(1);
}
console.log("all checks passed");

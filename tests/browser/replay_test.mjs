// Opens a `corca replay` page in headless chromium (Debian's, driven by puppeteer-core), plays it
// and checks what a user would see: frames change, the readout at a given step matches the
// record, the page draws at least --min-fps frames per second, and the console stays clean.
//
// usage: node replay_test.mjs --html run.html --step K --arrived A --agents N [--min-fps 30]
import { existsSync } from "node:fs";
import { pathToFileURL } from "node:url";
import puppeteer from "puppeteer-core";

function args() {
  const out = { minFps: 30, seconds: 2 };
  const argv = process.argv.slice(2);
  for (let i = 0; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, "").replace(/-(.)/g, (_, c) => c.toUpperCase());
    out[key] = argv[i + 1];
  }
  for (const k of ["html", "step", "arrived", "agents"])
    if (out[k] === undefined) throw new Error(`missing --${k}`);
  return out;
}

const failures = [];
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures.push(what);
}

const opt = args();
const browserPath = process.env.CHROMIUM || "/usr/bin/chromium";
if (!existsSync(browserPath)) {
  // Not a skip: CI installs chromium through scripts/setup.sh, so its absence is a failure.
  console.error(`replay_test: no browser at ${browserPath} (apt-get install chromium, or set CHROMIUM)`);
  process.exit(1);
}

const browser = await puppeteer.launch({
  executablePath: browserPath,
  headless: true,
  // Root in a container has no user namespace sandbox; the page is our own file.
  args: ["--no-sandbox", "--disable-dev-shm-usage", "--window-size=1280,900"],
  defaultViewport: { width: 1280, height: 900 },
});
try {
  const page = await browser.newPage();
  const consoleErrors = [];
  page.on("console", (m) => { if (m.type() === "error") consoleErrors.push(m.text()); });
  page.on("pageerror", (e) => consoleErrors.push(String(e)));
  page.on("requestfailed", (r) => consoleErrors.push(`request failed: ${r.url()}`));
  const requests = [];
  page.on("request", (r) => requests.push(r.url()));

  const t0 = Date.now();
  await page.goto(pathToFileURL(opt.html).href, { waitUntil: "load" });
  await page.waitForFunction(() => window.corcaReplay !== undefined, { timeout: 20000 });
  console.log(`page ready in ${Date.now() - t0} ms`);
  check(requests.every((u) => u.startsWith("file:") || u.startsWith("data:")),
        `the page loads nothing but itself (${requests.length} requests)`);

  const canvasImage = () => page.evaluate(() => document.getElementById("view").toDataURL());
  const before = await canvasImage();

  // Play with the page's own button, then count the frames it draws over a few seconds.
  await page.select("#speed", "10");
  await page.click("#play");
  const measured = await page.evaluate(async (seconds) => {
    const s = window.corcaReplay.stats;
    await new Promise((r) => setTimeout(r, 300));  // past the first, slower frames
    const d0 = s.drawn, ms0 = s.drawMs, t0 = performance.now(), step0 = window.corcaReplay.shownStep();
    await new Promise((r) => setTimeout(r, seconds * 1000));
    return { fps: (s.drawn - d0) / ((performance.now() - t0) / 1000), step0,
             step1: window.corcaReplay.shownStep(), drawMs: (s.drawMs - ms0) / Math.max(1, s.drawn - d0) };
  }, Number(opt.seconds));
  console.log(`drawn frames per second while playing: ${measured.fps.toFixed(1)}, ` +
              `${measured.drawMs.toFixed(2)} ms drawing each`);
  check(measured.fps >= Number(opt.minFps), `frame rate ${measured.fps.toFixed(1)} >= ${opt.minFps}`);
  check(measured.step1 > measured.step0, `playing advances (step ${measured.step0} -> ${measured.step1})`);
  await page.click("#play");  // pause
  const after = await canvasImage();
  check(after !== before, "the picture changed while playing");

  // Seek with the timeline slider, as a user drags it.
  const step = Number(opt.step);
  const index = await page.evaluate((s) => Array.from(window.corcaReplay.steps).indexOf(s), step);
  check(index >= 0, `step ${step} is a shown frame`);
  await page.evaluate((i) => {
    const slider = document.getElementById("slider");
    slider.value = String(i);
    slider.dispatchEvent(new Event("input"));
  }, index);
  const readout = await page.$eval("#readout", (e) => e.textContent);
  console.log(`readout at step ${step}: ${readout}`);
  const m = readout.match(/step (\d+) \/ \d+\s+time ([\d.]+) s\s+arrived (\d+) \/ (\d+)/);
  check(m !== null, "the readout shows step, time and arrivals");
  if (m) {
    check(Number(m[1]) === step, `readout step ${m[1]} == ${step}`);
    check(Math.abs(Number(m[2]) - step * 0.1) < 0.051, `readout time ${m[2]} s == ${step} * dt`);
    check(Number(m[3]) === Number(opt.arrived), `readout arrived ${m[3]} == ${opt.arrived} (corca inspect)`);
    check(Number(m[4]) === Number(opt.agents), `readout agents ${m[4]} == ${opt.agents}`);
  }

  // Step forward and back by one frame.
  const steps = await page.evaluate(() => Array.from(window.corcaReplay.steps));
  await page.click("#fwd");
  const fwd = await page.evaluate(() => window.corcaReplay.shownStep());
  check(fwd === steps[Math.min(index + 1, steps.length - 1)], `step forward shows step ${fwd}`);
  await page.click("#back");
  await page.click("#back");
  const back = await page.evaluate(() => window.corcaReplay.shownStep());
  check(back === steps[Math.max(index - 1, 0)], `step back shows step ${back}`);

  // The on-demand layers draw without errors.
  for (const id of ["showWaypoints", "showGuidance", "showCorridors", "showContacts"]) await page.click("#" + id);
  await page.click("#play");
  await new Promise((r) => setTimeout(r, 300));
  await page.click("#play");

  check(consoleErrors.length === 0, `no console errors${consoleErrors.length ? ": " + consoleErrors.join(" | ") : ""}`);
} finally {
  await browser.close();
}
if (failures.length) {
  console.error(`replay_test: ${failures.length} check(s) failed`);
  process.exit(1);
}
console.log("replay_test: all checks passed");

// The page in headless Chromium (Debian's, via playwright-core): loads
// without console errors; the golden digests computed by the browser's
// WASM engine equal the committed ones (kernel/src/golden.rs) for every
// scalar, in both modules; beads move between two screenshots; a bad
// control value is reported on the page while the previous world runs on;
// (each of the bad fields below is refused, marked and put back; the
// prediction, the speed readout and three layout widths are checked);
// over a fixed number of periods a p < 1 intruder ends closer to the CM
// and a p > 1 one farther. Exit status 0 only if all hold.
// Usage: node test/browser.mjs [--screenshot PATH [--screenshot-time S]]   (after build.sh)
import fs from "node:fs";
import { start } from "./chromium.mjs";

const root = new URL("../../../", import.meta.url);
const arg = (name) => (process.argv.includes(name) ? process.argv[process.argv.indexOf(name) + 1] : null);
const shotAt = arg("--screenshot");
const shotTime = Number(arg("--screenshot-time") ?? 1.5); // simulated s of Fig. 1 before the screenshot

// The committed digests, read from the kernel's source, not from the module.
const golden = Object.fromEntries(
  [...fs.readFileSync(new URL("kernel/src/golden.rs", root), "utf8").matchAll(/\("(\w+)", 0x([0-9a-f_]+)\)/g)]
    .map(([, name, hex]) => [name, "0x" + hex.replaceAll("_", "")]));

let failed = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failed++;
}

const t0 = performance.now();
const s = await start();
const page = await s.browser.newPage({ viewport: { width: 1040, height: 1040 } });
const errors = [];
page.on("console", (m) => { if (m.type() === "error" || m.type() === "warning") errors.push(`console.${m.type()}: ${m.text()}`); });
page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
page.on("requestfailed", (r) => errors.push(`request failed: ${r.url()}`));
await page.goto(s.url);
const state = () => page.evaluate(() => ({
  created: swirlPage.created, error: swirlPage.error, frames: swirlPage.frames,
  time: swirlPage.frame?.obs.time ?? 0, positions: Array.from(swirlPage.frame?.positions ?? []),
}));
await page.waitForFunction(() => swirlPage.created >= 1 && swirlPage.frames > 10, null, { timeout: 30000 });

// Golden digests in the browser's engine, both modules.
for (const module of ["swirl.wasm", "swirl-f32.wasm"]) {
  const runs = await page.evaluate(async (m) => {
    const { load } = await import("/pkg/swirl.js");
    return (await load(new URL(`/pkg/${m}`, location.href))).golden();
  }, module);
  const want = module === "swirl.wasm" ? Object.keys(golden) : ["f32"];
  check(runs.map((r) => r.scalar).join() === want.join(), `${module}: scalars ${want.join(", ")}`);
  for (const r of runs) {
    check(r.digest === golden[r.scalar], `${module}: golden ${r.scalar} ${r.digest} (committed ${golden[r.scalar]}, ${r.ms.toFixed(0)} ms)`);
  }
}

// Beads move between two screenshots.
const plate = page.locator("#plate");
const a = await plate.screenshot();
const sa = await state();
await page.waitForTimeout(1000);
const b = await plate.screenshot();
const sb = await state();
const moved = sa.positions.filter((v, i) => i % 2 === 0 && (v !== sb.positions[i] || sa.positions[i + 1] !== sb.positions[i + 1])).length;
check(!a.equals(b), "the plate's pixels change between two screenshots 1 s apart");
check(sb.time > sa.time && moved > 0, `simulated time ${sa.time.toFixed(3)} -> ${sb.time.toFixed(3)} s, ${moved} beads moved`);
// Reported, not asserted (headless frame pacing is the browser's own).
console.log(`     the page drew ${sb.frames - sa.frames} frames in that second`);

// Bad fields: each is refused where it is typed and applied, the field is
// marked, the message names it, the field goes back to the running value,
// and the running world (same creation, time advancing) goes on.
await page.click("[data-preset=fig1]");
await page.waitForFunction(() => swirlPage.info?.intruders === 1 && swirlPage.frame?.obs.time > 0.01, null, { timeout: 20000 });
const bad = [
  ["N", "", "N is empty"],
  ["seed", "", "seed is empty"],
  ["f", "1000000", "f = 1000000 Hz is above the page's limit of 10"],
  ["N", "1e", "N is not a number"],
  ["N", "0", "N = 0: the plate needs at least 1 background bead"],
  ["N", "12.5", "N = 12.5 must be a whole number"],
  ["N", "5000", "exceed the world's capacity of 1024"],
  ["N", "600", "do not fit in the plate"],
  ["eps", "0", "eps = 0 is outside (0, 1]"],
  ["mu_b", "-1", "mu_b = -1 must not be negative"],
  ["D", "1.17", "r0 + D = 7.17 cm exceeds R = 6.9 cm"],
  ["M", "0", "M = 0 g must be positive"],
  ["R", "0.2", "A = 1.8 cm exceeds R = 0.2 cm"],
];
for (const [name, value, says] of bad) {
  const before = await state();
  const old = await page.inputValue(`[name=${name}]`);
  const refused = await page.evaluate(() => swirlPage.refused);
  await page.fill(`[name=${name}]`, "");
  if (value) await page.type(`[name=${name}]`, value);
  const typed = await page.evaluate((n) => document.querySelector(`[name=${n}]`).classList.contains("invalid"), name);
  await page.dispatchEvent(`[name=${name}]`, "change");
  await page.waitForFunction((r) => swirlPage.refused > r, refused, { timeout: 10000 });
  await page.waitForTimeout(300);
  const after = await state();
  const shown = await page.textContent("#error");
  const field = await page.evaluate((n) => {
    const el = document.querySelector(`[name=${n}]`);
    return { invalid: el.classList.contains("invalid") && el.getAttribute("aria-invalid") === "true", value: el.value };
  }, name);
  check(typed && field.invalid && (await page.isVisible("#error")) && shown.includes(says) && shown.startsWith(`Not applied. ${name}`),
    `${name} = "${value}": marked as typed and on change, "${shown}"`);
  check(field.value === old, `${name} = "${value}": the field is put back to the running value ${old} (shows "${field.value}")`);
  check(after.created === before.created && after.time > before.time,
    `${name} = "${value}": the running world is unchanged and runs on (t ${before.time.toFixed(3)} -> ${after.time.toFixed(3)} s)`);
}
// After a refusal a valid change applies, and the mark and message go.
{
  const before = await state();
  await page.fill("[name=seed]", "2");
  await page.dispatchEvent("[name=seed]", "change");
  await page.waitForFunction((n) => swirlPage.created > n, before.created, { timeout: 10000 });
  const marked = await page.evaluate(() => document.querySelectorAll(".invalid").length);
  check(!(await page.isVisible("#error")) && marked === 0, "a valid value after refusals applies; no mark or message remains");
}
// The world control: "plain" makes a new world stepped by the plain world,
// which runs on; back to "pairs" likewise. In the browser's engine both
// worlds give the same digest for Fig. 1 after the same steps.
{
  const options = await page.evaluate(() => [...document.querySelector("[name=world]").options].map((o) => o.value).join());
  check(options === "pairs,plain" && (await page.inputValue("[name=world]")) === "pairs", `world control: ${options}, pairs first and chosen`);
  for (const kind of ["plain", "pairs"]) {
    const before = await state();
    await page.selectOption("[name=world]", kind);
    await page.waitForFunction((n) => swirlPage.created > n, before.created, { timeout: 10000 });
    const t1 = (await state()).time;
    await page.waitForTimeout(500);
    const after = await state();
    const info = await page.evaluate(() => swirlPage.info);
    check(info.world === kind && after.time > t1 && !(await page.isVisible("#error")), `world = ${kind}: a new world stepped by ${info.world} runs (t ${t1.toFixed(3)} -> ${after.time.toFixed(3)} s)`);
  }
  const digests = await page.evaluate(async () => {
    const { load } = await import("/pkg/swirl.js");
    const swirl = await load(new URL("/pkg/swirl.wasm", location.href));
    return swirl.worlds.map((world) => {
      const w = swirl.create(swirl.presets.fig1, { seed: 3, world }).step(2000);
      const d = w.digest();
      w.free();
      return d;
    });
  });
  check(digests.length === 2 && digests[0] === digests[1], `Chromium: pairs and plain give the same Fig. 1 digest after 2000 steps (${digests.join(", ")})`);
}
// The prediction names the running world, and the pending one while typed.
{
  await page.fill("[name=M]", "0.39");
  const text = await page.textContent("#prediction");
  check(/running.*p = \(1 \+ D\/d\)\/\(1 \+ M\/m\) = 0\.121.*inward/s.test(text) && /pending.*= 1\.617.*outward/s.test(text),
    `prediction while M = 0.39 is typed: "${text}"`);
  await page.fill("[name=M]", "10.04");
  await page.dispatchEvent("[name=M]", "input");
}

// The speed readout: achieved never above max, and the page says when the
// requested speed is not reached (5.01 simulated s per s here).
{
  await page.fill("[name=speed]", "0.7");
  await page.dispatchEvent("[name=speed]", "input");
  const seen = [];
  for (let i = 0; i < 6; i++) {
    await page.waitForTimeout(700);
    seen.push(await page.evaluate(() => ({ ...swirlPage.speed, slow: !document.getElementById("r-slow").hidden,
      text: document.getElementById("r-slow").textContent })));
  }
  const measured = seen.filter((v) => Number.isFinite(v.achieved) && Number.isFinite(v.max));
  check(measured.length > 0 && measured.every((v) => v.achieved <= v.max * (1 + 1e-9)),
    `achieved <= max in every reading: ${measured.map((v) => `${v.achieved.toFixed(2)}/${v.max.toFixed(2)}`).join(", ")}`);
  check(measured.every((v) => v.slow === (v.achieved < 0.95 * v.requested)) && measured.some((v) => v.slow && v.text.startsWith("Requested 5.01")),
    `the page says when ${seen[0].requested.toFixed(2)} is not reached: "${seen.at(-1).text}"`);
  await page.fill("[name=speed]", "0");
  await page.dispatchEvent("[name=speed]", "input");
}

// Layout at three widths: no horizontal scroll, titles whole, readout
// values inside their boxes, the readout no wider than the page.
for (const width of [1280, 1920, 390]) {
  await page.setViewportSize({ width, height: width === 390 ? 844 : 1000 });
  await page.waitForTimeout(400);
  const l = await page.evaluate(() => {
    const boxes = [...document.querySelectorAll(".readout div")];
    const doc = document.documentElement;
    return {
      scroll: doc.scrollWidth, inner: window.innerWidth,
      titles: Object.values(swirlPage.plots).every((p) => p.titleFits),
      boxes: boxes.every((b) => b.scrollWidth <= b.clientWidth && b.getBoundingClientRect().right <= doc.clientWidth),
      plate: document.getElementById("plate").clientWidth,
      used: Math.max(...[...document.querySelectorAll("main > *")].map((e) => e.getBoundingClientRect().right)),
    };
  });
  check(l.scroll <= l.inner && l.titles && l.boxes,
    `${width} px: page ${l.scroll} px wide, plot titles whole ${l.titles}, readout values inside ${l.boxes}; plate ${l.plate} px, content to ${Math.round(l.used)} px`);
}
// A long readout value ("no intruder") stays in its box at 390 px.
await page.click("[name=intruder]");
await page.waitForFunction(() => swirlPage.info?.intruders === 0, null, { timeout: 10000 });
await page.waitForTimeout(300);
{
  const r = await page.evaluate(() => {
    const dd = document.getElementById("r-dist");
    return { text: dd.textContent, fits: dd.parentElement.scrollWidth <= dd.parentElement.clientWidth, scroll: document.documentElement.scrollWidth <= innerWidth };
  });
  check(r.text === "no intruder" && r.fits && r.scroll, `390 px, no intruder: "${r.text}" inside its box, no horizontal scroll`);
}
await page.setViewportSize({ width: 1040, height: 1040 });

// Migration, on the module in the page: mean intruder-CM distance over the
// last simulated period against the distance at the start. Fig. 7's set-up
// (N = 185, R = 5.1 cm, A = 1 cm, 1 Hz); outward: Fig. 7's intruder
// (D = 2 d, M = m, p = 1.5) from the centre over 6 periods; inward: a heavy
// one (D = 2 d, M = 10 m, p = 0.27) from r0 = 3.9 cm over 4 periods.
// Across seeds 1-8 the smallest margins are 0.27 cm (out) and 0.92 cm (in);
// docs/web.md has the table.
const runs = [
  { name: "p = 1.5 > 1", D: 0.6, M: 0.39, r0: 0.3, periods: 6, outward: true },
  { name: "p = 0.27 < 1", D: 0.6, M: 3.9, r0: 3.9, periods: 4, outward: false },
];
for (const run of runs) {
  for (const seed of [1, 2]) {
    const r = await page.evaluate(async ({ run, seed }) => {
      const { load } = await import("/pkg/swirl.js");
      const swirl = await load();
      const w = swirl.create({ N: 185, R: 5.1, A: 1.0, f: 1.0, intruders: [{ D: run.D, M: run.M, r0: run.r0 }] }, { seed });
      const start = w.observe().intruderDistances[0];
      w.advance(run.periods - 1);
      let sum = 0;
      for (let i = 0; i < 20; i++) { w.advance(1 / 20); sum += w.observe().intruderDistances[0]; }
      w.free();
      return { start, end: sum / 20 };
    }, { run, seed });
    const ok = run.outward ? r.end > r.start : r.end < r.start;
    check(ok, `${run.name}, seed ${seed}: intruder-CM ${r.start.toFixed(2)} -> ${r.end.toFixed(2)} cm over ${run.periods} periods (${run.outward ? "farther" : "closer"} expected)`);
  }
}

if (shotAt) {
  // A fresh page (Fig. 1 by default), so that the readout is not that of
  // a page whose thread just ran the migrations.
  await page.close(); // its worker would share the core
  const fresh = await s.browser.newPage({ viewport: { width: 1040, height: 1040 } });
  fresh.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
  await fresh.goto(s.url);
  await fresh.waitForFunction((t) => swirlPage.frame?.obs.time > t, shotTime, { timeout: 600000 });
  await fresh.screenshot({ path: shotAt });
  console.log(`screenshot ${shotAt}`);
}

check(errors.length === 0, `no console errors${errors.length ? ": " + errors.join("; ") : ""}`);
await s.close();
console.log(`${failed ? `${failed} FAILED` : "all browser checks passed"} (${((performance.now() - t0) / 1000).toFixed(0)} s)`);
process.exit(failed ? 1 : 0);

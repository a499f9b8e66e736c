// The page in headless Chromium (Debian's, via playwright-core): loads
// without console errors; the golden digests computed by the browser's
// WASM engine equal the committed ones (kernel/src/golden.rs) for every
// scalar, in both modules; beads move between two screenshots; a bad
// control value is reported on the page while the previous world runs on;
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

// A bad control value: reported, the previous world keeps running.
for (const [name, value, says] of [["N", "5000", "capacity"], ["eps", "0", "eps = 0"]]) {
  const before = await state();
  const old = await page.inputValue(`[name=${name}]`);
  await page.fill(`[name=${name}]`, value);
  await page.dispatchEvent(`[name=${name}]`, "change");
  await page.waitForFunction(() => swirlPage.error, null, { timeout: 10000 });
  await page.waitForTimeout(500);
  const after = await state();
  const shown = await page.textContent("#error");
  check(await page.isVisible("#error") && shown.includes(says), `${name} = ${value}: the page shows "${shown}"`);
  check(after.created === before.created && after.time > before.time,
    `${name} = ${value}: the previous world runs on (t ${before.time.toFixed(3)} -> ${after.time.toFixed(3)} s)`);
  await page.fill(`[name=${name}]`, old);
  await page.dispatchEvent(`[name=${name}]`, "change");
  await page.waitForFunction((n) => swirlPage.created > n && !swirlPage.error, before.created, { timeout: 10000 });
}
check(!(await page.isVisible("#error")), "the error goes once a valid value is applied");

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

// Speed of the WASM kernel in Node.js and in headless Chromium: ns per
// bead-step and the real-time factor (simulated s per s on one core) for
// Fig. 1 (375 beads + the steel intruder) and swirl375, the native
// harness's case (cargo run --release -p swirl-bench -- --cases swirl375).
// Time on the CPU (this process's cpuUsage; in Chromium the schedstat run
// time of the Web Worker's thread that runs the kernel), so that other load on
// the machine does not count; wall-clock figures beside. Median of --runs.
// Usage: node bench.mjs [--runs 5] [--steps 20000] [--warmup 20000]
//        [--module swirl.wasm] [--scalars f32,I16F48] [--no-browser]
//        [--json docs/data/web-bench.json]   (also writes the rows as JSON)
import fs from "node:fs";
import { load } from "./pkg/swirl.js";

const arg = (name, dflt) => (process.argv.includes(`--${name}`) ? process.argv[process.argv.indexOf(`--${name}`) + 1] : dflt);
const runs = Number(arg("runs", 5));
const steps = Number(arg("steps", 20000));
const warmup = Number(arg("warmup", 20000));
const module = arg("module", "swirl.wasm");
const scalars = arg("scalars", "f32").split(",");

/** CPU time (ns) of each thread named `name` in the processes below this one. */
function threadNs(name) {
  const out = new Map();
  for (const pid of descendants()) {
    let tasks = [];
    try { tasks = fs.readdirSync(`/proc/${pid}/task`); } catch { continue; }
    for (const t of tasks) {
      try {
        if (fs.readFileSync(`/proc/${pid}/task/${t}/comm`, "utf8").trim() !== name) continue;
        out.set(`${pid}/${t}`, Number(fs.readFileSync(`/proc/${pid}/task/${t}/schedstat`, "utf8").split(" ")[0]));
      } catch {}
    }
  }
  return out;
}

/** Processes below this one (Chromium's and the server's). */
function descendants() {
  const parent = new Map();
  for (const p of fs.readdirSync("/proc").filter((d) => /^\d+$/.test(d))) {
    try { parent.set(p, fs.readFileSync(`/proc/${p}/stat`, "utf8").split(") ")[1].split(" ")[1]); } catch {}
  }
  const out = new Set([String(process.pid)]);
  for (let grew = true; grew; ) {
    grew = false;
    for (const [p, pp] of parent) if (out.has(pp) && !out.has(p)) { out.add(p); grew = true; }
  }
  out.delete(String(process.pid));
  return [...out];
}

const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
const rows = [];
function report(where, name, scalar, beads, dt, cpuNs, wallNs) {
  const bs = beads * steps;
  const row = {
    where, name, scalar, beads,
    cpu: median(cpuNs) / bs, wall: median(wallNs) / bs,
    rtf: (steps * dt) / (median(cpuNs) / 1e9), rtfWall: (steps * dt) / (median(wallNs) / 1e9),
    all: cpuNs.map((n) => (n / bs).toFixed(1)).join(", "),
  };
  rows.push(row);
  console.error(`${where} ${name} ${scalar}: ${row.cpu.toFixed(1)} ns/bead-step CPU (${row.all}), ${row.wall.toFixed(1)} wall; ${row.rtf.toFixed(2)}x real time`);
}

// Node.js.
const swirl = await load(fs.readFileSync(new URL(`pkg/${module}`, import.meta.url)));
// The cases: the module's presets (the kernel's scenes), by name.
const CASES = { fig1: swirl.presets.fig1, swirl375: swirl.presets.swirl375 };
for (const [name, sc] of Object.entries(CASES)) {
  for (const scalar of scalars) {
    const cpu = [], wall = [];
    let beads = 0, dt = 0;
    for (let r = 0; r < runs; r++) {
      const w = swirl.create(sc, { seed: 1, scalar }).step(warmup);
      [beads, dt] = [w.length, w.dt];
      const c0 = process.cpuUsage(), t0 = performance.now();
      w.step(steps);
      const t1 = performance.now(), c1 = process.cpuUsage(c0);
      cpu.push((c1.user + c1.system) * 1e3);
      wall.push((t1 - t0) * 1e6);
      w.free();
    }
    report(`Node ${process.version}`, name, scalar, beads, dt, cpu, wall);
  }
}

// Chromium: in a Web Worker, as the page runs the kernel, timing the CPU
// time of that worker's thread alone (the "DedicatedWorker" thread whose
// run time grew the most over the timed steps).
if (!process.argv.includes("--no-browser")) {
  const { start } = await import("./test/chromium.mjs");
  const s = await start();
  const page = await s.browser.newPage();
  await page.goto(s.url);
  await page.waitForFunction(() => window.swirlPage?.created >= 1);
  await page.click("#play"); // pause the page's own worker
  await page.evaluate((m) => {
    const code = `import { load } from "${location.origin}/pkg/swirl.js";
      const swirl = await load(new URL("/pkg/${m}", "${location.origin}"));
      let w = null;
      onmessage = ({ data }) => {
        if (data.warm) { w = swirl.create(data.sc, { seed: 1, scalar: data.scalar }).step(data.warm); postMessage({ beads: w.length, dt: w.dt }); }
        else { const t0 = performance.now(); w.step(data.steps); const ms = performance.now() - t0; w.free(); postMessage({ ms }); }
      };
      postMessage("ready");`;
    window.benchWorker = new Worker(URL.createObjectURL(new Blob([code], { type: "text/javascript" })), { type: "module" });
    window.ask = (msg) => new Promise((r) => { benchWorker.onmessage = ({ data }) => r(data); if (msg) benchWorker.postMessage(msg); });
    return window.ask(null);
  }, module);
  const version = s.browser.version();
  for (const [name, sc] of Object.entries(CASES)) {
    for (const scalar of scalars) {
      const cpu = [], wall = [];
      let beads = 0, dt = 0;
      for (let r = 0; r < runs; r++) {
        ({ beads, dt } = await page.evaluate((msg) => ask(msg), { sc, scalar, warm: warmup }));
        const c0 = threadNs("DedicatedWorker");
        const { ms } = await page.evaluate((n) => ask({ steps: n }), steps);
        const c1 = threadNs("DedicatedWorker");
        cpu.push(Math.max(...[...c1].map(([k, v]) => v - (c0.get(k) ?? v))));
        wall.push(ms * 1e6);
      }
      report(`Chromium ${version}, worker`, name, scalar, beads, dt, cpu, wall);
    }
  }
  await s.close();
}

console.log(`Median of ${runs} runs of ${steps} steps after ${warmup} warm-up steps, seed 1, module ${module}.\n`);
console.log("| where | case | scalar | beads | CPU ns/bead-step | real-time factor (CPU) | wall ns/bead-step | real-time factor (wall) |");
console.log("| --- | --- | --- | --- | --- | --- | --- | --- |");
for (const r of rows) {
  console.log(`| ${r.where} | ${r.name} | ${r.scalar} | ${r.beads} | ${r.cpu.toFixed(1)} | ${r.rtf.toFixed(2)}× | ${r.wall.toFixed(1)} | ${r.rtfWall.toFixed(2)}× |`);
}

const json = arg("json", null);
if (json) {
  const out = { command: `node ports/wasm/bench.mjs ${process.argv.slice(2).join(" ")}`, runs, steps, warmup, module, rows };
  fs.writeFileSync(json, JSON.stringify(out, null, 2) + "\n");
  console.log(`\nwrote ${json}`);
}

// The JavaScript API under Node.js: views are views (they change in place
// on step), errors are SwirlError exceptions with the kernel's message (set-up,
// capacity, a failed step) and never traps, slots are released by free(), the
// f32-only module refuses the other scalars. Exit status 0 only if all hold.
// Usage: node test/api.mjs   (after build.sh)
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { load, SwirlError, migrationParameter } from "../pkg/swirl.js";

const bytes = (m) => fs.readFileSync(new URL(`../pkg/${m}`, import.meta.url));
const swirl = await load(bytes("swirl.wasm"));
const f32only = await load(bytes("swirl-f32.wasm"));
let failed = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failed++;
}
function throws(f, kind, says, key) {
  try {
    f();
  } catch (e) {
    const ok = e instanceof SwirlError && e.kind === kind && e.message.includes(says) && (key === undefined || e.key === key);
    return ok ? `${e.message}" at key "${e.key}` : `wrong error: ${e} (${e.kind}, key "${e.key}")`;
  }
  return "no error";
}

const fig1 = { intruders: [{ D: 0.67, M: 10.04, r0: 6.0 }] };
const w = swirl.create(fig1, { seed: 7 });
const view = w.positions;
const x0 = view[2];
w.step(100);
check(w.positions === view && view[2] !== x0, `positions is a live view (bead 1 x ${x0} -> ${view[2]} after step(100))`);
check(w.length === 376 && view.length === 752 && w.radii[0] === Math.fround(0.67) && w.species[0] === 1 && w.species[1] === 0,
  "376 beads, intruder first: radius 0.67 cm, species 1, then background beads");
const o = w.observe();
check(o.steps === 100 && Math.abs(o.time - 100 * w.dt) < 1e-12 && o.intruderDistances.length === 1, `observe(): t = ${o.time.toExponential(3)} s after 100 steps`);
check(Math.abs(migrationParameter(0.67, 10.04, 0.3, 0.39) - 0.1209) < 1e-4, "migrationParameter(0.67, 10.04, 0.3, 0.39) = 0.121 (Fig. 1)");

// Defaults and presets come from the module (the kernel's scenes), by name.
const d = swirl.defaults, fig1p = swirl.presets.fig1;
check(d.N === 375 && d.R === 6.9 && d.f === 1.2 && d.mu_b === 0 && !("w" in d) && d.intruders.length === 0,
  `defaults from the module: N ${d.N}, R ${d.R} cm, f ${d.f} Hz, mu_b ${d.mu_b} /s, no intruder`);
check(Object.keys(swirl.presets).join() === "fig1,swirl375,fig45,fig7" && fig1p.intruders[0].M === 10.04 && swirl.presets.fig45.w === 7.54 && !("f" in swirl.presets.fig45),
  `presets from the module: ${Object.keys(swirl.presets).join(", ")}; fig1's intruder M = ${fig1p.intruders[0].M} g; fig45 given as w`);
check(swirl.keys.includes("mu_b") && swirl.intruderKeys.join() === "D,M,r0,angle_deg", `keys by name: ${swirl.keys.join(" ")}`);
// mu_b reaches the kernel: the same world with bottom friction ends elsewhere.
const still = swirl.create({ ...fig1, mu_b: 5 }, { seed: 7 }).step(100);
check(still.digest() !== w.digest() && still.scenario.mu_b === 5, `mu_b = 5 /s changes the world (${still.digest()})`);
still.free();
// w instead of f: the same world as f = w / (2 pi).
const byW = swirl.create({ N: 50, R: 3, w: 2 * Math.PI * 1.2 }, { seed: 2 }).step(50);
const byF = swirl.create({ N: 50, R: 3 }, { seed: 2 }).step(50);
check(byW.digest() === byF.digest(), "w = 2 pi 1.2 rad/s gives the world of f = 1.2 Hz");
byW.free(); byF.free();
const t = swirl.trial({ N: 100 });
check(t.length === 100 && t.dt === w.dt, `trial(): the world's size and dt without keeping it (${t.length} beads, dt ${t.dt.toExponential(3)} s)`);

// Same scenario and seed, same bits; another seed, another world.
const twin = swirl.create(fig1, { seed: 7 }).step(100);
check(twin.digest() === w.digest(), `same seed, same digest (${w.digest()})`);
twin.free();

for (const [what, f, kind, says, key] of [
  ["eps = 0", () => swirl.create({ eps: 0 }), "setup", "eps = 0 is outside (0, 1]"],
  ["N above capacity", () => swirl.create({ N: 5000 }), "setup", "exceed the world's capacity of 1024"],
  ["N = 2^32 + 10 (not wrapped to 10)", () => swirl.create({ N: 2 ** 32 + 10 }), "setup", "exceed the world's capacity of 1024"],
  ["N that does not fit", () => swirl.create({ N: 500 }), "setup", "do not fit in the plate"],
  ["R = NaN", () => swirl.create({ R: NaN }), "setup", "is not finite"],
  ["intruder outside the plate", () => swirl.create({ intruders: [{ D: 1, M: 1, r0: 6.5 }] }), "setup", "r0 + D = 7.5 cm exceeds R = 6.9 cm", "intruders[0].r0"],
  ["N = 0", () => swirl.create({ N: 0 }), "setup", "N = 0: the plate needs at least 1 background bead", "N"],
  ["f = 0", () => swirl.create({ f: 0 }), "setup", "f = 0 Hz must be positive", "f"],
  ["f and w", () => swirl.create({ f: 1, w: 6 }), "usage", "give f or w, not both", "f"],
  ["N given as text", () => swirl.create({ N: "375" }), "usage", "N must be a number, not string", "N"],
  ["mu_b negative", () => swirl.create({ mu_b: -1 }), "setup", "mu_b = -1 must not be negative", "mu_b"],
  ["a light intruder", () => swirl.create({ intruders: [{ D: 0.3, M: 0.001, r0: 2 }] }), "setup", "is so light that dt", "intruders[0].M"],
  ["an unknown key", () => swirl.create({ n: 3 }), "usage", 'unknown key "n"'],
  ["a fixed-point world in the f32-only module", () => f32only.create({}, { scalar: "I16F48" }), "usage", "not in this build"],
  ["a spring so soft that beads pass through each other", () => swirl.create({ max_overlap: 3, mu_k: 1 }).step(200000), "step", "overlaps a neighbour or the wall by more than a radius"],
]) {
  const r = throws(f, kind, says, key);
  check(r.includes(says), `${what}: SwirlError(${kind}) "${r}"`);
}

// Slots: the failed world above still holds one; free() releases.
const held = [];
let full = "";
try {
  for (;;) held.push(swirl.create({ N: 10 }));
} catch (e) {
  full = e.message;
}
check(full.includes("slot"), `${held.length} more worlds, then "${full}"`);
held.forEach((h) => h.free());
check(swirl.create({ N: 10 }).length === 10, "free() releases slots");
check(throws(() => { w.free(); w.step(1); }, "usage", "freed").includes("freed"), "a freed world refuses to step");

// The world key: "pairs" (the default) and "plain" step to the same bits,
// by name, in every scalar; another name is a usage error at key "world".
check(swirl.worlds.join() === "pairs,plain" && w.world === "pairs", `worlds from the module: ${swirl.worlds.join(", ")}; default ${w.world}`);
for (const scalar of swirl.scalars) {
  // Fig. 1's dense plate (many contacts, the list rebuilt as beads drift).
  const steps = scalar === "f32" || scalar === "f64" ? 3000 : 600;
  const [pairs, plain] = swirl.worlds.map((world) => swirl.create(fig1, { seed: 5, scalar, world }));
  check(pairs.digest() === plain.digest(), `${scalar}: pairs and plain place the same beads (${pairs.digest()})`);
  pairs.step(steps);
  plain.step(steps);
  check(pairs.world === "pairs" && plain.world === "plain" && pairs.digest() === plain.digest() && pairs.observe().steps === steps,
    `${scalar}: pairs and plain give the same digest after ${steps} steps of Fig. 1 (${plain.digest()})`);
  pairs.free();
  plain.free();
}
// Checkpoints: a state saved by one world restores in either, bit for bit,
// and both continue to the digest of the world never saved.
for (const scalar of swirl.scalars) {
  const steps = scalar === "f32" || scalar === "f64" ? 800 : 300;
  for (const [from, to] of [["pairs", "plain"], ["plain", "pairs"]]) {
    const whole = swirl.create(fig1, { seed: 6, scalar, world: from }).step(steps);
    const saved = whole.save();
    const back = swirl.restore(saved, { world: to });
    const same = back.digest() === whole.digest() && back.world === to && back.observe().steps === steps;
    whole.step(steps);
    back.step(steps);
    check(same && back.digest() === whole.digest() && saved.state.length > 0,
      `${scalar}: a checkpoint of ${from} (${saved.state.length} B) restores in ${to} and continues to the same digest (${back.digest()})`);
    whole.free();
    back.free();
  }
}
{
  const small = swirl.create({ N: 50, R: 3 }).step(10);
  const saved = small.save();
  small.free();
  const cut = { ...saved, state: saved.state.slice(0, saved.state.length - 1) };
  const r = throws(() => swirl.restore(cut), "setup", "");
  check(r.includes("at key"), `a cut checkpoint: SwirlError(setup) "${r}"`);
  const other = throws(() => swirl.restore({ ...saved, scalar: "f64" }), "setup", "");
  check(other.includes("at key"), `an f32 checkpoint restored as f64: SwirlError(setup) "${other}"`);
}
for (const [what, world] of [["a misspelt world", "pair"], ["the host's threads world", "threads"], ["a world given as a code", 1]]) {
  const r = throws(() => swirl.create({}, { world }), "usage", "is not one of pairs, plain", "world");
  check(r.includes("is not one of"), `${what}: SwirlError(usage) "${r}"`);
}
check(throws(() => swirl.trial({}, { world: "" }), "usage", 'world "" is not one of pairs, plain', "world").startsWith("world"), "trial() refuses a bad world too");

// Every scalar gives its own deterministic world.
for (const scalar of swirl.scalars) {
  const a = swirl.create({ N: 50, R: 3 }, { scalar, seed: 3 }).step(500);
  const b = swirl.create({ N: 50, R: 3 }, { scalar, seed: 3 }).step(500);
  check(a.digest() === b.digest(), `${scalar}: reproducible (${a.digest()})`);
  a.free();
  b.free();
}
// load() in Node.js: a string path relative to the working directory, a
// missing file is a SwirlError ("usage"), not a TypeError.
const rel = path.relative(process.cwd(), fileURLToPath(new URL("../pkg/swirl.wasm", import.meta.url)));
check((await load(rel)).create({}, { seed: 1 }).length === 375, `load("${rel}") reads the file relative to the working directory`);
let missing = "no error";
try {
  await load("no/such/swirl.wasm");
} catch (e) {
  missing = e instanceof SwirlError && e.kind === "usage" && e.message.includes("no/such/swirl.wasm") ? "ok" : `wrong error: ${e}`;
}
check(missing === "ok", `load("no/such/swirl.wasm") throws SwirlError (usage): ${missing}`);
console.log(failed ? `${failed} FAILED` : "all API checks passed");
process.exit(failed ? 1 : 0);

// The kernel's thread: owns the world, steps it at the requested speed
// (simulated seconds per wall second) and posts frames to the page.
//
// Speed, measured here over windows of at least a second (docs/web.md):
// - achieved: simulated time advanced / wall time of the window;
// - max: simulated time advanced / wall time spent stepping in the window,
//   what the kernel reaches flat out on this thread.
// Stepping time is part of the window's time, so achieved <= max.
import { load } from "../pkg/swirl.js";

const swirl = await load();
let world = null;
let playing = true;
let speed = 1;
let simBehind = 0; // simulated seconds still owed to the clock
let last = performance.now();
let lastPost = 0;
let meter = null; // { since, sim, stepping } of the current window
let measured = { achieved: NaN, max: NaN };

const BUDGET_MS = 12; // stepping per tick, so frames keep coming
const CHUNK = 200; // steps between clock checks
const WINDOW_MS = 1000;

function info(w) {
  return {
    length: w.length, radii: w.radii.slice(), species: w.species.slice(),
    dt: w.dt, scenario: w.scenario, scalar: w.scalar, world: w.world, seed: w.seed, intruders: w.intruders,
  };
}

function frame() {
  return { type: "frame", positions: world.positions.slice(), obs: world.observe(), speed: measured, requested: speed, playing };
}

function restartMeter() {
  meter = { since: performance.now(), sim: 0, stepping: 0 };
  measured = { achieved: NaN, max: NaN };
}

function create({ scenario, seed, scalar, world: kind }) {
  let next;
  try {
    next = swirl.create(scenario, { seed, scalar, world: kind });
  } catch (e) {
    postMessage({ type: "error", during: "create", message: e.message, key: e.key ?? "" });
    return;
  }
  world?.free();
  world = next;
  simBehind = 0;
  restartMeter();
  postMessage({ type: "created", info: info(world) });
  postMessage(frame());
}

function tick() {
  const now = performance.now();
  const elapsed = (now - last) / 1000;
  last = now;
  if (world && playing) {
    // Owe at most a quarter second: a slow kernel runs slower, not in bursts.
    simBehind = Math.min(simBehind + speed * elapsed, Math.max(0.25 * speed, 2 * world.dt));
    const t0 = performance.now();
    let stepped = 0;
    try {
      while (simBehind >= world.dt && performance.now() - t0 < BUDGET_MS) {
        const n = Math.min(CHUNK, Math.floor(simBehind / world.dt));
        world.step(n);
        simBehind -= n * world.dt;
        stepped += n;
      }
    } catch (e) {
      playing = false;
      postMessage({ type: "error", during: "step", message: e.message });
    }
    const t1 = performance.now();
    meter.sim += stepped * world.dt;
    meter.stepping += (t1 - t0) / 1000;
    const span = (t1 - meter.since) / 1000;
    if (span * 1000 >= WINDOW_MS) {
      measured = {
        achieved: meter.sim / span,
        max: meter.stepping > 0 ? meter.sim / meter.stepping : NaN,
      };
      meter = { since: t1, sim: 0, stepping: 0 };
    }
  }
  if (world && now - lastPost > 15) {
    lastPost = now;
    postMessage(frame());
  }
  if (world && playing) wake.postMessage(null); // no 4 ms timer clamp
  else setTimeout(tick, 16);
}
const channel = new MessageChannel();
channel.port1.onmessage = tick;
const wake = channel.port2;

onmessage = ({ data }) => {
  switch (data.type) {
    case "create": create(data); break;
    case "play": playing = true; last = performance.now(); restartMeter(); break;
    case "pause": playing = false; measured = { achieved: 0, max: measured.max }; break;
    case "speed": speed = data.value; restartMeter(); break;
  }
};

postMessage({ type: "ready" });
tick();

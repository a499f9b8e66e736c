// The kernel's thread: owns the world, steps it at the requested speed
// (simulated seconds per wall second) and posts frames to the page.
import { load } from "../pkg/swirl.js";

const swirl = await load();
let world = null;
let playing = true;
let speed = 1;
let simBehind = 0; // simulated seconds still owed to the clock
let last = performance.now();
let lastPost = 0;
// Kernel speed: simulated time per wall time spent stepping, over ~1 s.
let meter = { sim: 0, wall: 0 };
let kernelSpeed = NaN;

const BUDGET_MS = 12; // stepping per tick, so frames keep coming
const CHUNK = 200; // steps between clock checks

function info(w) {
  return {
    length: w.length, radii: w.radii.slice(), species: w.species.slice(),
    dt: w.dt, R: w.scenario.R, d: w.scenario.d, m: w.scenario.m,
    scalar: w.scalar, seed: w.seed, intruders: w.intruders,
  };
}

function frame() {
  return { type: "frame", positions: world.positions.slice(), obs: world.observe(), kernelSpeed, playing };
}

function create({ scenario, seed, scalar }) {
  let next;
  try {
    next = swirl.create(scenario, { seed, scalar });
  } catch (e) {
    postMessage({ type: "error", during: "create", message: e.message });
    return;
  }
  world?.free();
  world = next;
  simBehind = 0;
  meter = { sim: 0, wall: 0 };
  kernelSpeed = NaN;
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
    const wall = (performance.now() - t0) / 1000;
    if (stepped > 0) {
      meter.sim += stepped * world.dt;
      meter.wall += wall;
      if (meter.wall > 0.5) {
        kernelSpeed = meter.sim / meter.wall;
        meter = { sim: 0, wall: 0 };
      }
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
    case "play": playing = true; last = performance.now(); break;
    case "pause": playing = false; break;
    case "speed": speed = data.value; break;
  }
};

postMessage({ type: "ready", scalars: swirl.scalars, capacity: swirl.capacity });
tick();

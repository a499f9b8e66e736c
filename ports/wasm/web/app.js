// The page: controls, the plate canvas, readout and plots. The kernel runs
// in worker.js; this thread only draws the latest frame it posted.
import { migrationParameter } from "../pkg/swirl.js";
import { Plot } from "./plot.js";

// The presets of `swirl presets --show NAME` (host-cli/src/presets.rs).
const PRESETS = {
  fig1: { N: 375, R: 6.9, A: 1.8, f: 1.2, eps: 0.96, intruder: { D: 0.67, M: 10.04, r0: 6.0 } },
  fig7: { N: 185, R: 5.1, A: 1.0, f: 1.0, eps: 0.96, intruder: { D: 0.6, M: 0.39, r0: 0.3 } },
  swirl375: { N: 375, R: 6.9, A: 1.8, f: 1.2, eps: 0.96, intruder: null },
};
const BEAD = { d: 0.3, m: 0.39 };
const TRAIL_SECONDS = 2.5;

const $ = (id) => document.getElementById(id);
const form = $("controls");
const canvas = $("plate");
const page = (window.swirlPage = { frames: 0, created: 0, error: null, info: null, frame: null, preset: null });

const plots = {
  dist: new Plot($("plot-dist"), { label: "intruder distance to CM", unit: "cm", color: "#f08a4b", empty: "no intruder" }),
  ws: new Plot($("plot-ws"), { label: "cluster spin w_s", unit: "rad/s", color: "#5fb3f3" }),
};
let trail = [];
let playing = true;
let achieved = { t: NaN, wall: 0, value: NaN };

const worker = new Worker(new URL("./worker.js", import.meta.url), { type: "module" });
worker.onerror = (e) => showError(`the worker failed: ${e.message}`);
worker.onmessage = ({ data }) => {
  switch (data.type) {
    case "ready":
      form.scalar.replaceChildren(...data.scalars.map((s) => new Option(s, s)));
      applyPreset("fig1");
      break;
    case "created":
      page.info = data.info;
      page.created += 1;
      showError(null);
      trail = [];
      plots.dist.clear();
      plots.ws.clear();
      achieved = { t: NaN, wall: 0, value: NaN };
      break;
    case "frame":
      page.frame = data;
      break;
    case "error":
      if (data.during === "create") showError(`Not applied: ${data.message}. The previous world keeps running.`);
      else { showError(`The kernel stopped: ${data.message}.`); setPlaying(false); }
      break;
  }
};

function showError(message) {
  page.error = message;
  $("error").hidden = !message;
  $("error").textContent = message ?? "";
}

function value(name) {
  return Number(form[name].value);
}

function scenario() {
  const s = { N: value("N"), R: value("R"), A: value("A"), f: value("f"), eps: value("eps"), ...BEAD };
  if (form.intruder.checked) s.intruders = [{ D: value("D"), M: value("M"), r0: value("r0") }];
  return s;
}

function create() {
  const seed = value("seed");
  worker.postMessage({ type: "create", scenario: scenario(), seed: Number.isFinite(seed) ? seed : -1, scalar: form.scalar.value });
}

function applyPreset(name) {
  const p = PRESETS[name];
  page.preset = name;
  for (const k of ["N", "R", "A", "f", "eps"]) form[k].value = p[k];
  form.intruder.checked = !!p.intruder;
  if (p.intruder) for (const k of ["D", "M", "r0"]) form[k].value = p.intruder[k];
  if (!form.seed.value) form.seed.value = 1;
  for (const b of form.querySelectorAll("[data-preset]")) b.classList.toggle("active", b.dataset.preset === name);
  syncIntruder();
  create();
}

function syncIntruder() {
  const on = form.intruder.checked;
  for (const k of ["D", "M", "r0"]) form[k].disabled = !on;
  const p = migrationParameter(value("D"), value("M"), BEAD.d, BEAD.m);
  $("prediction").innerHTML = !on
    ? "No intruder: the background cluster alone."
    : !Number.isFinite(p)
      ? "p needs D and M."
      : `p = (1 + D/d)/(1 + M/m) = <b>${p.toFixed(3)}</b>: ${
          p < 1 ? "<b>p &lt; 1</b>, predicted to migrate <b>inward</b> to the CM" :
          p > 1 ? "<b>p &gt; 1</b>, predicted to migrate <b>outward</b> to the rim" : "p = 1: no migration predicted"}.`;
}

function setPlaying(on) {
  playing = on;
  $("play").textContent = on ? "Pause" : "Play";
  worker.postMessage({ type: on ? "play" : "pause" });
}

function speed() {
  return 10 ** value("speed");
}

function syncSpeed() {
  $("speed-out").textContent = `${speed() < 0.1 ? speed().toFixed(3) : speed().toFixed(2)} simulated s per s`;
  worker.postMessage({ type: "speed", value: speed() });
}

form.addEventListener("change", (e) => {
  const name = e.target.name;
  if (name === "speed") return;
  if (["intruder", "D", "M"].includes(name)) syncIntruder();
  for (const b of form.querySelectorAll("[data-preset]")) b.classList.remove("active");
  create();
});
form.addEventListener("submit", (e) => e.preventDefault());
form.speed.addEventListener("input", syncSpeed);
form.addEventListener("input", (e) => { if (["D", "M"].includes(e.target.name)) syncIntruder(); });
for (const b of form.querySelectorAll("[data-preset]")) b.addEventListener("click", () => applyPreset(b.dataset.preset));
$("play").addEventListener("click", () => setPlaying(!playing));
$("reset").addEventListener("click", create);
syncSpeed();

// Drawing.

function draw() {
  requestAnimationFrame(draw);
  const f = page.frame, info = page.info;
  const dpr = window.devicePixelRatio || 1;
  const size = canvas.clientWidth;
  if (canvas.width !== Math.round(size * dpr)) canvas.width = canvas.height = Math.round(size * dpr);
  const g = canvas.getContext("2d");
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, size, size);
  if (!f || !info || f.positions.length !== 2 * info.length) return;
  page.frames += 1;
  const R = info.R;
  const s = (size / 2 - 18) / R;
  const cx = size / 2, cy = size / 2;
  const X = (x) => cx + x * s, Y = (y) => cy - y * s;

  // Plate and rim.
  g.beginPath();
  g.arc(cx, cy, R * s, 0, 2 * Math.PI);
  g.fillStyle = "#1a2230";
  g.fill();
  g.lineWidth = 3;
  g.strokeStyle = "#56647c";
  g.stroke();
  // Drive direction: where the plate centre is heading off its orbit centre.
  const [ux, uy] = f.obs.drive;
  const ang = Math.atan2(-uy, ux);
  g.save();
  g.translate(cx, cy);
  g.rotate(ang);
  g.beginPath();
  g.moveTo(R * s + 15, 0);
  g.lineTo(R * s + 5, -6);
  g.lineTo(R * s + 5, 6);
  g.closePath();
  g.fillStyle = "#5fb3f3";
  g.fill();
  g.restore();

  // Background beads in one path, then intruders on top.
  const p = f.positions, r = info.radii, sp = info.species;
  g.beginPath();
  for (let i = 0; i < info.length; i++) {
    if (sp[i]) continue;
    const x = X(p[2 * i]), y = Y(p[2 * i + 1]), rr = r[i] * s;
    g.moveTo(x + rr, y);
    g.arc(x, y, rr, 0, 2 * Math.PI);
  }
  g.fillStyle = "#8fb8de";
  g.fill();
  g.lineWidth = 0.8;
  g.strokeStyle = "#2d4a66";
  g.stroke();
  for (let i = 0; i < info.length; i++) {
    if (!sp[i]) continue;
    const x = X(p[2 * i]), y = Y(p[2 * i + 1]), rr = r[i] * s;
    const grad = g.createRadialGradient(x - rr / 3, y - rr / 3, rr / 6, x, y, rr);
    grad.addColorStop(0, "#ffd0a8");
    grad.addColorStop(1, "#e0692a");
    g.beginPath();
    g.arc(x, y, rr, 0, 2 * Math.PI);
    g.fillStyle = grad;
    g.fill();
    g.lineWidth = 1.2;
    g.strokeStyle = "#7a3010";
    g.stroke();
  }

  // The CM and its trail.
  const o = f.obs;
  if (!trail.length || o.time > trail.at(-1)[0]) trail.push([o.time, o.cm[0], o.cm[1]]);
  while (trail.length && trail[0][0] < o.time - TRAIL_SECONDS) trail.shift();
  g.lineWidth = 2;
  for (let i = 1; i < trail.length; i++) {
    const a = 1 - (o.time - trail[i][0]) / TRAIL_SECONDS;
    g.strokeStyle = `rgba(255, 236, 140, ${(0.85 * a).toFixed(3)})`;
    g.beginPath();
    g.moveTo(X(trail[i - 1][1]), Y(trail[i - 1][2]));
    g.lineTo(X(trail[i][1]), Y(trail[i][2]));
    g.stroke();
  }
  const mx = X(o.cm[0]), my = Y(o.cm[1]);
  g.beginPath();
  g.arc(mx, my, 5, 0, 2 * Math.PI);
  g.fillStyle = "#ffec8c";
  g.fill();
  g.lineWidth = 1.5;
  g.strokeStyle = "#11151d";
  g.stroke();

  // Plots and readout.
  const d = o.intruderDistances[0];
  plots.dist.push(o.time, d);
  plots.ws.push(o.time, o.w_s);
  plots.dist.draw();
  plots.ws.draw();
  readout(f, d);
}

let lastReadout = 0;
function readout(f, d) {
  const now = performance.now();
  const o = f.obs;
  if (Number.isFinite(achieved.t) && now - achieved.wall > 1000) {
    achieved.value = (o.time - achieved.t) / ((now - achieved.wall) / 1000);
    achieved = { t: o.time, wall: now, value: achieved.value };
  } else if (!Number.isFinite(achieved.t)) achieved = { t: o.time, wall: now, value: NaN };
  if (now - lastReadout < 100) return;
  lastReadout = now;
  const fix = (v, n) => (Number.isFinite(v) ? v.toFixed(n) : "–");
  $("r-time").textContent = `${fix(o.time, 2)} s`;
  $("r-rcm").textContent = `${fix(o.r_cm, 3)} cm`;
  $("r-theta").textContent = `${fix(o.theta_deg, 1)}°`;
  $("r-ws").textContent = `${fix(o.w_s, 3)} /s`;
  $("r-dist").textContent = Number.isFinite(d) ? `${fix(d, 2)} cm` : "no intruder";
  const k = f.kernelSpeed, a = f.playing ? achieved.value : 0;
  $("r-rtf").textContent = `${fix(a, 2)}× · max ${fix(k, 2)}×`;
  $("r-rtf").title = "achieved simulated s per wall s · what the kernel reaches flat out";
}
requestAnimationFrame(draw);

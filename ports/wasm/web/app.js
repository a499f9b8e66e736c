// The page: controls, the plate canvas, readout and plots. The kernel runs
// in worker.js; this thread draws the latest frame it posted and checks
// every field as it is typed, with a module of its own (swirl.trial: the
// kernel's rules and the placement, without keeping a world).
import { load, migrationParameter } from "../pkg/swirl.js";
import { Plot } from "./plot.js";

const TRAIL_SECONDS = 2.5;
/** The page's fields: scenario keys (intruder keys under the checkbox) and the seed. */
const PLATE = ["N", "R", "A", "f", "eps", "mu_b"];
const INTRUDER = ["D", "M", "r0"];
const WHOLE = new Set(["N", "seed"]);
/** The page's sanity ranges (beyond the kernel's rules): values that
 * would freeze the animation (a time step so short that a simulated second
 * takes minutes) or draw nothing visible. The API has no such limits. */
const LIMITS = {
  f: [10, "Hz", "a drive this fast needs a time step (about 1/(A f)) that freezes the page"],
  A: [10, "cm", "impacts at A w this fast need a time step that freezes the page"],
  R: [40, "cm", "a plate wider than 1024 beads can fill"],
  mu_b: [1000, "1/s", "bottom friction this strong stops every bead within a step"],
  seed: [2 ** 53 - 1, "", "the page takes seeds up to 2^53 - 1"],
};
/** Shortest time step the page runs (s): Fig. 1's is 9.8e-6 s. */
const MIN_DT = 1e-6;

const $ = (id) => document.getElementById(id);
const form = $("controls");
const canvas = $("plate");
const page = (window.swirlPage = { frames: 0, created: 0, error: null, info: null, frame: null, preset: null, refused: 0 });
const swirl = await load();
const { d, m } = swirl.defaults;

const plots = (page.plots = {
  dist: new Plot($("plot-dist"), { label: "intruder to CM", unit: "cm", color: "#f08a4b", empty: "no intruder" }),
  ws: new Plot($("plot-ws"), { label: "cluster spin w_s", unit: "rad/s", color: "#5fb3f3" }),
});
let trail = [];
let playing = true;
/** What runs: the form's values of the running world (put back on a refusal). */
let running = null;
/** The values last sent to the worker, until it answers. */
let sent = null;

const worker = new Worker(new URL("./worker.js", import.meta.url), { type: "module" });
worker.onerror = (e) => showError(`the worker failed: ${e.message}`);
worker.onmessage = ({ data }) => {
  switch (data.type) {
    case "ready":
      form.scalar.replaceChildren(...swirl.scalars.map((s) => new Option(s, s)));
      form.world.replaceChildren(...swirl.worlds.map((w) => new Option(w === "pairs" ? "pairs (faster)" : w, w)));
      applyPreset("fig1");
      break;
    case "created":
      page.info = data.info;
      page.created += 1;
      running = sent;
      trail = [];
      plots.dist.clear();
      plots.ws.clear();
      syncPrediction();
      break;
    case "frame":
      page.frame = data;
      break;
    case "error":
      if (data.during === "create") refuse(fieldOf(data.key), data.message);
      else { showError(`The kernel stopped: ${data.message}.`); setPlaying(false); }
      break;
  }
};

// Presets: the kernel's scenes, through the module.
const PRESET_LABELS = { fig1: "Fig. 1", swirl375: "swirl375", fig45: "Figs. 4/5", fig7: "Fig. 7" };
$("presets").replaceChildren(...Object.keys(swirl.presets).map((name) => {
  const b = document.createElement("button");
  b.type = "button";
  b.dataset.preset = name;
  b.textContent = PRESET_LABELS[name] ?? name;
  b.addEventListener("click", () => applyPreset(name));
  return b;
}));

/** The form field a SwirlError key names ("intruders[0].r0" -> r0). */
function fieldOf(key) {
  const k = (key ?? "").replace(/^intruders\[\d+\]\./, "");
  if (k === "w") return form.f;
  return form.elements[k] instanceof HTMLElement ? form.elements[k] : null;
}

function showError(message, field = null) {
  page.error = message;
  const box = $("error");
  box.hidden = !message;
  box.textContent = message ?? "";
  if (field) field.closest("label").after(box);
}

function mark(field, on) {
  field.classList.toggle("invalid", on);
  field.setAttribute("aria-invalid", String(on));
}

function clearMarks() {
  for (const f of form.querySelectorAll(".invalid")) mark(f, false);
}

/** The number in `name`'s field, or an error naming the field. */
function read(name) {
  const el = form[name];
  if (el.validity.badInput) return { error: `${name} is not a number` };
  if (el.value.trim() === "") return { error: `${name} is empty: give a value` };
  const v = Number(el.value);
  if (!Number.isFinite(v)) return { error: `${name} = ${el.value} is not a number` };
  if (WHOLE.has(name) && !Number.isInteger(v)) return { error: `${name} = ${v} must be a whole number` };
  const lim = LIMITS[name];
  if (lim && v > lim[0]) {
    return { error: `${name} = ${v}${lim[1] ? " " + lim[1] : ""} is above the page's limit of ${lim[0]}: ${lim[2]}` };
  }
  return { value: v };
}

/** The form as { scenario, seed, scalar, world } or { error, field }. */
function pending() {
  const s = {};
  const names = [...PLATE, ...(form.intruder.checked ? INTRUDER : []), "seed"];
  for (const k of names) {
    const r = read(k);
    if (r.error) return { error: r.error, field: form[k] };
    s[k] = r.value;
  }
  const seed = s.seed;
  delete s.seed;
  s.intruders = form.intruder.checked ? [{ D: s.D, M: s.M, r0: s.r0 }] : [];
  for (const k of INTRUDER) delete s[k];
  if (s.A > s.R) return { error: `A = ${s.A} cm exceeds R = ${s.R} cm: the page keeps the drive circle inside the plate`, field: form.A };
  const want = { scenario: s, seed, scalar: form.scalar.value, world: form.world.value };
  try {
    const t = swirl.trial(s, { seed, scalar: want.scalar, world: want.world });
    if (t.dt < MIN_DT) {
      return { error: `this drive needs dt = ${t.dt.toExponential(2)} s, below the page's ${MIN_DT.toExponential(0)} s: a simulated second would take ${Math.round(1 / t.dt).toLocaleString("en")} steps`, field: form.f };
    }
  } catch (e) {
    return { error: e.message, field: fieldOf(e.key) ?? form.N };
  }
  return want;
}

/** Puts the running world's values back into every field but those kept. */
function putBack() {
  if (!running) return;
  const s = running.scenario;
  for (const k of PLATE) form[k].value = s[k];
  form.intruder.checked = s.intruders.length > 0;
  if (s.intruders.length) for (const k of INTRUDER) form[k].value = s.intruders[0][k];
  form.seed.value = running.seed;
  form.scalar.value = running.scalar;
  form.world.value = running.world;
  syncIntruder();
}

/** The field being edited, and the one a message is about: both marked,
 * the edited one named (D edited, the kernel's check is about r0 + D). */
function blame(field) {
  const edited = form.elements[lastEdited] instanceof HTMLInputElement ? form.elements[lastEdited] : null;
  return { marked: [...new Set([field, edited].filter(Boolean))], named: edited ?? field };
}

/** `message`, led by the field's name unless it already starts with it. */
function said(name, message) {
  return message.startsWith(`${name} `) ? message : `${name}: ${message}`;
}

/** A refusal: mark the fields, say why, put the running values back. */
function refuse(field, message) {
  const { marked, named } = blame(field);
  clearMarks();
  for (const f of marked) mark(f, true);
  page.refused += 1;
  const shown = named ? `${said(named.name, message)}` : message;
  putBack();
  showError(`Not applied. ${shown}. The field is back to the running value; the world runs on.`, named);
  syncPrediction();
}

/** The name of the field the user last typed in or changed. */
let lastEdited = null;

function apply() {
  const p = pending();
  if (p.error) return refuse(p.field, p.error);
  clearMarks();
  showError(null);
  sent = p;
  worker.postMessage({ type: "create", ...p });
}

function applyPreset(name) {
  const p = swirl.presets[name];
  lastEdited = null;
  page.preset = name;
  for (const k of PLATE) form[k].value = k === "f" && !("f" in p) ? +(p.w / (2 * Math.PI)).toPrecision(6) : p[k];
  form.intruder.checked = p.intruders.length > 0;
  if (p.intruders.length) for (const k of INTRUDER) form[k].value = p.intruders[0][k];
  if (!form.seed.value) form.seed.value = 1;
  for (const b of form.querySelectorAll("[data-preset]")) b.classList.toggle("active", b.dataset.preset === name);
  syncIntruder();
  apply();
}

function syncIntruder() {
  for (const k of INTRUDER) form[k].disabled = !form.intruder.checked;
}

function describe(intruder) {
  if (!intruder) return "no intruder, the background cluster alone";
  const p = migrationParameter(intruder.D, intruder.M, d, m);
  const way = p < 1 ? "p &lt; 1: predicted to migrate <b>inward</b> to the CM"
    : p > 1 ? "p &gt; 1: predicted to migrate <b>outward</b> to the rim" : "p = 1: no migration predicted";
  return `p = (1 + D/d)/(1 + M/m) = <b>${p.toFixed(3)}</b>, ${way}`;
}

/** The prediction of the running world, and of the pending one while the
 * form differs from it. */
function syncPrediction() {
  const now = running ? running.scenario.intruders[0] : undefined;
  let html = running ? `<span class="tag">running</span> ${describe(now)}.` : "";
  const p = pending();
  const next = p.error ? undefined : p.scenario.intruders[0];
  const same = !p.error && running && JSON.stringify(p) === JSON.stringify(running);
  if (p.error) html += `<br><span class="tag pending">pending</span> not valid yet.`;
  else if (!same) html += `<br><span class="tag pending">pending</span> ${describe(next)} (applies when you leave the field).`;
  $("prediction").innerHTML = html;
}

function setPlaying(on) {
  playing = on;
  $("play").textContent = on ? "Pause" : "Play";
  worker.postMessage({ type: on ? "play" : "pause" });
}

function speed() {
  return 10 ** Number(form.speed.value);
}

const speedText = (v) => (v < 0.1 ? v.toFixed(3) : v.toFixed(2));

function syncSpeed() {
  $("speed-out").textContent = `${speedText(speed())} simulated s per s`;
  worker.postMessage({ type: "speed", value: speed() });
}

form.addEventListener("change", (e) => {
  const name = e.target.name;
  if (name === "speed") return;
  lastEdited = name;
  if (name === "intruder") syncIntruder();
  for (const b of form.querySelectorAll("[data-preset]")) b.classList.remove("active");
  apply();
});
form.addEventListener("submit", (e) => e.preventDefault());
form.speed.addEventListener("input", syncSpeed);
// As typed: mark the field and say why, without applying.
form.addEventListener("input", (e) => {
  if (e.target.name === "speed") return;
  lastEdited = e.target.name;
  const p = pending();
  clearMarks();
  if (p.error) {
    const { marked, named } = blame(p.field);
    for (const f of marked) mark(f, true);
    showError(`${named ? said(named.name, p.error) : p.error}. Not applied yet: the running world goes on.`, named);
  } else showError(null);
  syncPrediction();
});
$("play").addEventListener("click", () => setPlaying(!playing));
$("reset").addEventListener("click", () => { if (running) { putBack(); apply(); } });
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
  const R = info.scenario.R;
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
  const dist = o.intruderDistances[0];
  plots.dist.push(o.time, dist);
  plots.ws.push(o.time, o.w_s);
  plots.dist.draw();
  plots.ws.draw();
  readout(f, dist);
}

let lastReadout = 0;
function readout(f, dist) {
  const now = performance.now();
  if (now - lastReadout < 100) return;
  lastReadout = now;
  const o = f.obs;
  const fix = (v, n) => (Number.isFinite(v) ? v.toFixed(n) : "–");
  $("r-time").textContent = `${fix(o.time, 2)} s`;
  $("r-rcm").textContent = `${fix(o.r_cm, 3)} cm`;
  $("r-theta").textContent = `${fix(o.theta_deg, 1)}°`;
  $("r-ws").textContent = `${fix(o.w_s, 3)} /s`;
  $("r-dist").textContent = Number.isFinite(dist) ? `${fix(dist, 2)} cm` : "no intruder";
  const { achieved, max } = f.speed;
  page.speed = { achieved, max, requested: f.requested, playing: f.playing };
  $("r-rtf").textContent = `${fix(achieved, 2)}× · max ${fix(max, 2)}×`;
  $("r-rtf").title = "achieved: simulated s per wall s over the last second; max: simulated s per s of stepping (docs/web.md)";
  const slow = f.playing && Number.isFinite(achieved) && achieved < 0.95 * f.requested;
  $("r-slow").hidden = !slow;
  if (slow) {
    $("r-slow").textContent = `Requested ${speedText(f.requested)} simulated s per s, reached ${speedText(achieved)}: ` +
      (Number.isFinite(max) && max < f.requested ? `the kernel manages at most ${speedText(max)} on this machine.` : "the browser gives the worker too little time.");
  }
}
requestAnimationFrame(draw);

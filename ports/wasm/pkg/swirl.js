// swirl: the horizontal Brazil nut effect kernel in WebAssembly.
// An ES module over swirl.wasm's plain exports (src/exports.rs); see
// swirl.d.ts for the types and docs/web.md for a guide.

/** Scalar names by the code the module takes. */
export const SCALARS = ["f32", "f64", "I16F48", "I32F32"];

/** Status codes of src/exports.rs. */
const STATUS = { 1: "setup", 2: "step", 3: "usage" };

/** The paper's set-up (Fig. 1) without an intruder, CGS like the scenario files. */
export const DEFAULTS = Object.freeze({
  N: 375, d: 0.3, m: 0.39, R: 6.9, A: 1.8, f: 1.2,
  eps: 0.96, mu_k: 1e4, mu_c: 0.5, max_overlap: 0.01, steps_per_contact: 50,
});

/** An error of the kernel (its one-line message) or of the call. */
export class SwirlError extends Error {
  constructor(message, kind) {
    super(message);
    this.name = "SwirlError";
    /** "setup" (parameters, capacity, placement), "step" (runaway...), "usage". */
    this.kind = kind;
  }
}

const KEYS = new Set([...Object.keys(DEFAULTS), "w", "intruders"]);
const INTRUDER_KEYS = new Set(["D", "M", "r0", "angle_deg"]);

function number(key, v) {
  if (typeof v !== "number") throw new SwirlError(`${key} must be a number, not ${typeof v}`, "usage");
  return v;
}

/** Loads the module: `source` a URL (default: swirl.wasm beside this file),
 * a Response, or the module's bytes (e.g. fs.readFileSync in Node). */
export async function load(source = new URL("./swirl.wasm", import.meta.url)) {
  let instance;
  if (source instanceof URL || typeof source === "string") source = fetch(source);
  if (source instanceof Promise) source = await source;
  if (typeof Response !== "undefined" && source instanceof Response) {
    ({ instance } = await WebAssembly.instantiateStreaming(source));
  } else {
    ({ instance } = await WebAssembly.instantiate(source));
  }
  return new Swirl(instance.exports);
}

/** A loaded module: makes worlds, runs the golden scene. */
export class Swirl {
  #x;
  #free;
  constructor(exports) {
    this.#x = exports;
    /** Beads per world, intruders included. */
    this.capacity = exports.swirl_capacity();
    /** Intruders per world. */
    this.maxIntruders = exports.swirl_max_intruders();
    /** Scalars this build has ("f32" always). */
    this.scalars = SCALARS.filter((_, i) => exports.swirl_has_scalar(i));
    this.#free = Array.from({ length: exports.swirl_slots() }, (_, i) => i).reverse();
  }

  /** The module's last error message. */
  message() {
    const x = this.#x;
    return new TextDecoder().decode(new Uint8Array(x.memory.buffer, x.swirl_message_ptr(), x.swirl_message_len()));
  }

  /** Throws a SwirlError for a non-zero status. */
  check(status) {
    if (status !== 0) throw new SwirlError(this.message(), STATUS[status] ?? "usage");
  }

  /** A world from scenario keys (missing ones from DEFAULTS), its beads
   * placed from `seed` as `swirl run --seed` places them. */
  create(scenario = {}, { seed = 1, scalar = "f32" } = {}) {
    const s = { ...DEFAULTS, ...scenario };
    for (const k of Object.keys(s)) if (!KEYS.has(k)) throw new SwirlError(`unknown key "${k}"`, "usage");
    if ("w" in scenario) {
      if ("f" in scenario) throw new SwirlError("give f or w, not both", "usage");
      s.f = number("w", s.w) / (2 * Math.PI);
    }
    const code = SCALARS.indexOf(scalar);
    if (code < 0 || !this.#x.swirl_has_scalar(code)) {
      throw new SwirlError(`scalar "${scalar}" is not in this build (${this.scalars.join(", ")})`, "usage");
    }
    if (!Number.isInteger(s.N) || s.N < 0) throw new SwirlError(`N = ${s.N} must be a non-negative integer`, "usage");
    if (!(Number.isInteger(seed) || typeof seed === "bigint") || seed < 0 || BigInt(seed) >= 2n ** 63n) {
      throw new SwirlError(`seed = ${seed} must be an integer in 0 ..= 2^63 - 1`, "usage");
    }
    const intruders = s.intruders ?? [];
    if (intruders.length > this.maxIntruders) {
      throw new SwirlError(`${intruders.length} intruders: the module holds at most ${this.maxIntruders}`, "usage");
    }
    if (s.N > 0xffffffff) {
      // The export takes a u32; say what the kernel says of any N too large.
      throw new SwirlError(`${s.N + intruders.length} beads exceed the world's capacity of ${this.capacity}`, "setup");
    }
    const x = this.#x;
    const input = new Float64Array(x.memory.buffer, x.swirl_input_ptr(), x.swirl_input_len());
    const head = ["d", "m", "R", "A", "f", "eps", "mu_k", "mu_c", "max_overlap", "steps_per_contact"];
    head.forEach((k, i) => (input[i] = number(k, s[k])));
    intruders.forEach((b, j) => {
      for (const k of Object.keys(b)) if (!INTRUDER_KEYS.has(k)) throw new SwirlError(`unknown intruder key "${k}"`, "usage");
      const v = [b.D, b.M, b.r0, b.angle_deg ?? 0];
      v.forEach((y, i) => (input[head.length + 4 * j + i] = number(`intruders[${j}].${["D", "M", "r0", "angle_deg"][i]}`, y)));
    });
    const slot = this.#free.pop();
    if (slot === undefined) throw new SwirlError("every world slot is in use: free() a world first", "usage");
    try {
      this.check(x.swirl_create(slot, code, s.N, intruders.length, BigInt(seed)));
    } catch (e) {
      this.#free.push(slot);
      throw e;
    }
    return new World(this, x, slot, { scenario: s, seed, scalar }, () => this.#free.push(slot));
  }

  /** The golden-digest scene in every scalar of this build:
   * `{ scalar, digest, expected, ok, ms }` each, digests as 0x-hex strings. */
  golden() {
    const x = this.#x;
    const hex = (v) => "0x" + BigInt.asUintN(64, v).toString(16).padStart(16, "0");
    const out = [];
    for (let i = 0; i < x.swirl_golden_count(); i++) {
      const scalar = new TextDecoder().decode(
        new Uint8Array(x.memory.buffer, x.swirl_golden_name_ptr(i), x.swirl_golden_name_len(i)));
      const t0 = performance.now();
      const got = BigInt.asUintN(64, x.swirl_golden_digest(i));
      const ms = performance.now() - t0;
      const want = BigInt.asUintN(64, x.swirl_golden_expected(i));
      out.push({ scalar, digest: hex(got), expected: hex(want), ok: got === want && want !== 0n, ms });
    }
    return out;
  }
}

const OBS = 17;

/** One world in a slot of the module. Views stay valid until free(). */
export class World {
  #swirl; #x; #slot; #release; #obs;
  constructor(swirl, x, slot, info, release) {
    this.#swirl = swirl;
    this.#x = x;
    this.#slot = slot;
    this.#release = release;
    Object.assign(this, info);
    const n = x.swirl_len(slot);
    const buf = x.memory.buffer;
    /** Beads, intruders first. */
    this.length = n;
    /** x, y per bead (cm, plate frame), a view of the module's memory. */
    this.positions = new Float32Array(buf, x.swirl_positions_ptr(slot), 2 * n);
    /** Contact radius per bead (cm), a view. */
    this.radii = new Float32Array(buf, x.swirl_radii_ptr(slot), n);
    /** 1 for an intruder, 0 for a background bead, a view. */
    this.species = new Uint8Array(buf, x.swirl_species_ptr(slot), n);
    this.#obs = new Float64Array(buf, x.swirl_observables_ptr(slot), x.swirl_observables_len());
    /** Time step dt (s), normal stiffness k and contact time t_c. */
    [this.dt, this.stiffness, this.contactTime] = this.#obs.subarray(14, 17);
    this.intruders = this.scenario.intruders?.length ?? 0;
  }

  #live() {
    if (this.#slot < 0) throw new SwirlError("this world was freed", "usage");
  }

  /** Steps n times (views and observables updated). Throws a SwirlError
   * with the kernel's message if a step fails; the state is then the one
   * the kernel stopped in. */
  step(n = 1) {
    this.#live();
    if (!Number.isInteger(n) || n < 0) throw new SwirlError(`step(${n}): n must be a non-negative integer`, "usage");
    for (let left = n; left > 0; ) {
      const k = Math.min(left, 0x7fffffff);
      this.#swirl.check(this.#x.swirl_step(this.#slot, k));
      left -= k;
    }
    return this;
  }

  /** Steps for `seconds` of simulated time (rounded to whole steps). */
  advance(seconds) {
    return this.step(Math.max(0, Math.round(seconds / this.dt)));
  }

  /** The observables (plate frame, CGS; PHYSICS §4 of docs/physics.md). */
  observe() {
    this.#live();
    const o = this.#obs;
    return {
      time: o[0], steps: o[13],
      cm: [o[1], o[2]], cmVelocity: [o[3], o[4]],
      r_cm: o[5], theta_deg: o[6], w_s: o[7],
      e_cm: o[8], v_r_mean: o[9], kinetic_energy: o[10],
      drive: [o[11], o[12]],
      intruderDistances: Array.from(o.subarray(OBS, OBS + this.intruders)),
    };
  }

  /** The kernel's state digest, as a 0x-hex string. */
  digest() {
    this.#live();
    return "0x" + BigInt.asUintN(64, this.#x.swirl_digest(this.#slot)).toString(16).padStart(16, "0");
  }

  /** Releases the slot; the views then show whatever the slot holds next. */
  free() {
    if (this.#slot < 0) return;
    this.#x.swirl_free(this.#slot);
    this.#slot = -1;
    this.#release();
  }
}

/** p = (1 + D/d) / (1 + M/m): below 1 an intruder migrates inward, above 1 outward. */
export function migrationParameter(D, M, d = DEFAULTS.d, m = DEFAULTS.m) {
  return (1 + D / d) / (1 + M / m);
}

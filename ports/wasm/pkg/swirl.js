// swirl: the horizontal Brazil nut effect kernel in WebAssembly.
// An ES module over swirl.wasm's plain exports (src/exports.rs); see
// swirl.d.ts for the types and docs/web.md for a guide. Scenario keys are
// written into the module's parameter input by name: the module lists
// each key's name, type and offset (src/input.rs), and its defaults and
// presets come from the kernel's scenes.

/** Scalar names by the code the module takes. */
export const SCALARS = ["f32", "f64", "I16F48", "I32F32"];

/** The input layout this file writes (src/input.rs VERSION). */
const INPUT_VERSION = 2;

/** Status codes of src/exports.rs. */
const STATUS = { 1: "setup", 2: "step", 3: "usage" };

/** Keys of a pair of which a scenario gives one: the other is cleared. */
const ALTERNATIVE = { f: "w", w: "f", k: "max_overlap", max_overlap: "k", dt: "steps_per_contact", steps_per_contact: "dt" };

/** Keys that are the module's bookkeeping or create()'s options, not
 * scenario keys. */
const INTERNAL = new Set(["version", "intruders", "seed", "world"]);

/** An error of the kernel (its one-line message) or of the call. */
export class SwirlError extends Error {
  constructor(message, kind, key = "") {
    super(message);
    this.name = "SwirlError";
    /** "setup" (parameters, capacity, placement), "step" (runaway...), "usage". */
    this.kind = kind;
    /** The scenario key the error is about ("N", "intruders[0].r0"), or "". */
    this.key = key;
  }
}

/** Loads the module: `source` a URL (default: swirl.wasm beside this
 * file), a Response (or a promise of one), the module's bytes (e.g.
 * fs.readFileSync in Node, or bytes a bundler inlined), or a compiled
 * WebAssembly.Module. */
export async function load(source = new URL("./swirl.wasm", import.meta.url)) {
  source = await source;
  if (typeof source === "string") {
    // In a page, relative to the page; outside one (Node.js), a string that
    // is not a URL is a file path, relative to the working directory.
    if (globalThis.location) source = new URL(source, globalThis.location.href);
    else source = asUrl(source) ?? (await readFile(source));
  }
  if (source instanceof URL) {
    source = source.protocol === "file:" ? await readFile(source) : await fetch(source);
  }
  let instance;
  if (source instanceof WebAssembly.Module) {
    instance = await WebAssembly.instantiate(source);
  } else if (typeof Response !== "undefined" && source instanceof Response) {
    if (!source.ok) throw new SwirlError(`fetching ${source.url}: HTTP ${source.status}`, "usage");
    ({ instance } = await WebAssembly.instantiate(await source.arrayBuffer()));
  } else {
    ({ instance } = await WebAssembly.instantiate(source));
  }
  return new Swirl(instance.exports);
}

/** `text` as a URL if it is one of a scheme load() can read, else null
 * (so that `C:\\swirl.wasm` stays a path). */
function asUrl(text) {
  try {
    const url = new URL(text);
    return ["file:", "http:", "https:", "data:", "blob:"].includes(url.protocol) ? url : null;
  } catch {
    return null;
  }
}

/** Node.js: the bytes of a file (path or file: URL); fetch() has no file: URLs. */
async function readFile(path) {
  // The specifier is a variable so that bundlers for the browser leave it alone.
  const fs = "node:fs/promises";
  try {
    return await (await import(/* @vite-ignore */ fs)).readFile(path);
  } catch (e) {
    throw new SwirlError(`reading ${path}: ${e.message}`, "usage");
  }
}

/** A loaded module: makes worlds, lists defaults and presets, runs the golden scene. */
export class Swirl {
  #x;
  #free;
  #keys;
  #obs;
  constructor(exports) {
    const x = (this.#x = exports);
    const version = x.swirl_input_version?.() ?? 0;
    if (version !== INPUT_VERSION) {
      throw new SwirlError(`swirl.wasm reads input layout ${version}, this swirl.js writes ${INPUT_VERSION}: use the two from one build`, "usage");
    }
    /** Beads per world, intruders included. */
    this.capacity = x.swirl_capacity();
    /** Intruders per world. */
    this.maxIntruders = x.swirl_max_intruders();
    /** Scalars this build has ("f32" always). */
    this.scalars = SCALARS.filter((_, i) => x.swirl_has_scalar(i));
    this.#free = Array.from({ length: x.swirl_slots() }, (_, i) => i).reverse();
    const names = (t) => Array.from({ length: x.swirl_name_count(t) }, (_, i) => this.#text(x.swirl_name_ptr(t, i), x.swirl_name_len(t, i)));
    this.#keys = new Map(names(0).map((name, i) => {
      const k = x.swirl_key(i);
      return [name, { offset: k & 0xffff, kind: ["f64", "u32", "u64", "name"][(k >> 16) & 3], intruder: !!(k & (1 << 18)) }];
    }));
    this.#obs = new Map(names(1).map((name, i) => [name, i]));
    /** Scenario keys the module takes (intruder keys under `intruders`). */
    this.keys = [...this.#keys].filter(([k, v]) => !INTERNAL.has(k) && !v.intruder).map(([k]) => k);
    /** Keys of each intruder. */
    this.intruderKeys = [...this.#keys].filter(([, v]) => v.intruder).map(([k]) => k);
    /** The kernel worlds create() steps with, by name; the first is the
     * default ("pairs": the pair-list world, the faster; "plain": the cell
     * list alone). Both give the same bits. */
    this.worlds = Object.freeze(names(3));
    this.check(x.swirl_input_defaults());
    /** The defaults: the paper's Fig. 1 plate without its intruder (kernel scenes). */
    this.defaults = Object.freeze(this.#read());
    /** The paper's set-ups (kernel scenes): name -> scenario with its intruders. */
    this.presets = Object.freeze(Object.fromEntries(names(2).map((name, i) => {
      this.check(x.swirl_input_scene(i));
      return [name, Object.freeze(this.#read())];
    })));
  }

  #text(ptr, len) {
    return new TextDecoder().decode(new Uint8Array(this.#x.memory.buffer, ptr, len));
  }

  #view() {
    return new DataView(this.#x.memory.buffer, this.#x.swirl_input_ptr());
  }

  #at(name, j) {
    const k = this.#keys.get(name);
    return k.intruder ? { ...k, offset: this.#x.swirl_intruder_offset() + j * this.#x.swirl_intruder_stride() + k.offset } : k;
  }

  #get(name, j) {
    const { offset, kind } = this.#at(name, j);
    const v = this.#view();
    if (kind === "f64") return v.getFloat64(offset, true);
    return kind === "u64" ? v.getBigUint64(offset, true) : v.getUint32(offset, true);
  }

  #set(name, value, j) {
    const { offset, kind } = this.#at(name, j);
    const v = this.#view();
    if (kind === "f64") v.setFloat64(offset, value, true);
    else if (kind === "u32" || kind === "name") v.setUint32(offset, value, true);
    else v.setBigUint64(offset, BigInt(value), true);
  }

  /** The input as a scenario: every key that holds a number (of each
   * alternative pair the one given), intruders as a list. */
  #read() {
    const s = {};
    for (const k of this.keys) {
      const v = this.#get(k);
      if (!Number.isNaN(v)) s[k] = v;
    }
    s.intruders = Array.from({ length: this.#get("intruders") }, (_, j) =>
      Object.fromEntries(this.intruderKeys.map((k) => [k, this.#get(k, j)])));
    return s;
  }

  /** The module's last error message. */
  message() {
    return this.#text(this.#x.swirl_message_ptr(), this.#x.swirl_message_len());
  }

  /** Throws a SwirlError for a non-zero status. */
  check(status) {
    if (status !== 0) {
      const key = this.#text(this.#x.swirl_error_key_ptr(), this.#x.swirl_error_key_len());
      throw new SwirlError(this.message(), STATUS[status] ?? "usage", key);
    }
  }

  /** Writes `scenario` (missing keys from the defaults), the seed and the
   * world's code into the input by name. */
  #write(scenario, seed, world) {
    const x = this.#x;
    const number = (key, v) => {
      if (typeof v !== "number") throw new SwirlError(`${key} must be a number, not ${v === "" ? "empty" : typeof v}`, "usage", key);
      return v;
    };
    for (const k of Object.keys(scenario)) {
      if (k !== "intruders" && !this.keys.includes(k)) throw new SwirlError(`unknown key "${k}"`, "usage", k);
    }
    for (const [k, other] of Object.entries(ALTERNATIVE)) {
      if (k in scenario && other in scenario && k < other) throw new SwirlError(`give ${k} or ${other}, not both`, "usage", k);
    }
    if (!(Number.isInteger(seed) || typeof seed === "bigint") || seed < 0 || BigInt(seed) >= 2n ** 63n) {
      throw new SwirlError(`seed = ${seed} must be an integer in 0 ..= 2^63 - 1`, "usage", "seed");
    }
    const intruders = scenario.intruders ?? [];
    if (!Array.isArray(intruders)) throw new SwirlError("intruders must be an array", "usage", "intruders");
    if (intruders.length > this.maxIntruders) {
      throw new SwirlError(`${intruders.length} intruders: a world holds at most ${this.maxIntruders}`, "usage", "intruders");
    }
    if ("N" in scenario) {
      const n = number("N", scenario.N);
      if (!Number.isInteger(n) || n < 0) throw new SwirlError(`N = ${n} must be a whole number of beads`, "usage", "N");
      if (n > this.capacity) {
        // The input holds a u32; say what the module says of any N too large.
        throw new SwirlError(`N = ${n + intruders.length} beads with the intruders exceed the world's capacity of ${this.capacity}`, "setup", "N");
      }
    }
    this.check(x.swirl_input_defaults());
    for (const [k, v] of Object.entries(scenario)) {
      if (k === "intruders") continue;
      this.#set(k, number(k, v));
      if (k in ALTERNATIVE) this.#set(ALTERNATIVE[k], NaN);
    }
    this.#set("seed", seed);
    this.#set("world", world);
    this.#set("intruders", intruders.length);
    intruders.forEach((b, j) => {
      for (const k of Object.keys(b)) {
        if (!this.intruderKeys.includes(k)) throw new SwirlError(`unknown intruder key "${k}"`, "usage", `intruders[${j}].${k}`);
      }
      for (const k of this.intruderKeys) {
        if (k in b) this.#set(k, number(`intruders[${j}].${k}`, b[k]), j);
        else if (k === "angle_deg") this.#set(k, 0, j);
        else throw new SwirlError(`intruders[${j}].${k} is missing`, "usage", `intruders[${j}].${k}`);
      }
    });
  }

  #scalar(scalar) {
    const code = SCALARS.indexOf(scalar);
    if (code < 0 || !this.#x.swirl_has_scalar(code)) {
      throw new SwirlError(`scalar "${scalar}" is not in this build (${this.scalars.join(", ")})`, "usage", "scalar");
    }
    return code;
  }

  #world(world) {
    const code = this.worlds.indexOf(world);
    if (code < 0) {
      const shown = typeof world === "string" ? `"${world}"` : String(world);
      throw new SwirlError(`world ${shown} is not one of ${this.worlds.join(", ")}`, "usage", "world");
    }
    return code;
  }

  /** A world from scenario keys (missing ones from `defaults`), its beads
   * placed from `seed` as `swirl run --seed` places them, stepped in
   * `scalar` by the kernel world `world` (one of `worlds`: "pairs", the
   * default and the faster, or "plain"; the same bits either way). */
  create(scenario = {}, { seed = 1, scalar = "f32", world = this.worlds[0] } = {}) {
    const code = this.#scalar(scalar);
    const kind = this.#world(world);
    this.#write(scenario, seed, kind);
    const s = this.#read();
    const slot = this.#free.pop();
    if (slot === undefined) throw new SwirlError("every world slot is in use: free() a world first", "usage");
    try {
      this.check(this.#x.swirl_create(slot, code));
    } catch (e) {
      this.#free.push(slot);
      throw e;
    }
    return new World(this, this.#x, slot, this.#obs, { scenario: s, seed, scalar, world }, () => this.#free.push(slot));
  }

  /** The world of a checkpoint that World.save() returned, bit for bit,
   * stepped by the kernel world `world` (any of `worlds`, whichever saved
   * it: the state is the same bytes). Throws SwirlError ("setup") for a
   * damaged state. */
  restore(checkpoint, { world = this.worlds[0] } = {}) {
    const { state, scenario, seed, scalar } = checkpoint ?? {};
    if (!(state instanceof Uint8Array)) throw new SwirlError("restore: give the object World.save() returned", "usage");
    const code = this.#scalar(scalar);
    const kind = this.#world(world);
    const x = this.#x;
    if (state.length > x.swirl_state_capacity()) throw new SwirlError(`restore: a state of ${state.length} bytes exceeds the module's ${x.swirl_state_capacity()}`, "setup");
    new Uint8Array(x.memory.buffer, x.swirl_state_ptr(), state.length).set(state);
    const slot = this.#free.pop();
    if (slot === undefined) throw new SwirlError("every world slot is in use: free() a world first", "usage");
    try {
      this.check(x.swirl_restore(slot, code, kind, state.length));
    } catch (e) {
      this.#free.push(slot);
      throw e;
    }
    return new World(this, x, slot, this.#obs, { scenario, seed, scalar, world }, () => this.#free.push(slot));
  }

  /** Checks a scenario as create() would (every key, the kernel's rules,
   * the placement) without keeping a world: `{ length, dt, stiffness,
   * contactTime }` of the world it would make, or a SwirlError. Needs a
   * free slot. */
  trial(scenario = {}, options = {}) {
    const w = this.create(scenario, options);
    const out = { length: w.length, dt: w.dt, stiffness: w.stiffness, contactTime: w.contactTime };
    w.free();
    return out;
  }

  /** The golden-digest scene in every scalar of this build:
   * `{ scalar, digest, expected, ok, ms }` each, digests as 0x-hex strings. */
  golden() {
    const x = this.#x;
    const hex = (v) => "0x" + BigInt.asUintN(64, v).toString(16).padStart(16, "0");
    const out = [];
    for (let i = 0; i < x.swirl_golden_count(); i++) {
      const scalar = this.#text(x.swirl_golden_name_ptr(i), x.swirl_golden_name_len(i));
      const t0 = performance.now();
      const got = BigInt.asUintN(64, x.swirl_golden_digest(i));
      const ms = performance.now() - t0;
      const want = BigInt.asUintN(64, x.swirl_golden_expected(i));
      out.push({ scalar, digest: hex(got), expected: hex(want), ok: got === want && want !== 0n, ms });
    }
    return out;
  }
}

/** One world in a slot of the module. Views stay valid until free(). */
export class World {
  #swirl; #x; #slot; #release; #obs; #at;
  constructor(swirl, x, slot, names, info, release) {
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
    this.#at = names;
    const o = (k) => this.#obs[names.get(k)];
    /** Time step dt (s), normal stiffness k (g/s²) and contact time t_c (s). */
    [this.dt, this.stiffness, this.contactTime] = [o("dt"), o("k"), o("t_c")];
    this.intruders = this.scenario.intruders.length;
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
    const o = this.#obs, at = this.#at;
    const g = (k) => o[at.get(k)];
    const first = at.get("intruder_distance");
    return {
      time: g("time"), steps: g("steps"),
      cm: [g("cm_x"), g("cm_y")], cmVelocity: [g("cm_vx"), g("cm_vy")],
      r_cm: g("r_cm"), theta_deg: g("theta_deg"), w_s: g("w_s"),
      e_cm: g("e_cm"), v_r_mean: g("v_r_mean"), kinetic_energy: g("kinetic_energy"),
      drive: [g("drive_x"), g("drive_y")],
      intruderDistances: Array.from(o.subarray(first, first + this.intruders)),
    };
  }

  /** A checkpoint: `{ state, scenario, seed, scalar }`, the kernel state
   * as bytes (a copy; the same bytes whichever world steps it) with what
   * the world was made from. Swirl.restore() continues it bit for bit. */
  save() {
    this.#live();
    const x = this.#x;
    const n = x.swirl_save(this.#slot);
    if (n === 0) throw new SwirlError(this.#swirl.message(), "step");
    const state = new Uint8Array(x.memory.buffer, x.swirl_state_ptr(), n).slice();
    return { state, scenario: this.scenario, seed: this.seed, scalar: this.scalar };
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
export function migrationParameter(D, M, d, m) {
  return (1 + D / d) / (1 + M / m);
}

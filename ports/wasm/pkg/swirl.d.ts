// Types of swirl.js: the swirl kernel (horizontal Brazil nut effect) in
// WebAssembly. Units are CGS (cm, g, s) like the scenario files.

/** Scalar types; a build may have only "f32" (swirl-f32.wasm). */
export type Scalar = "f32" | "f64" | "I16F48" | "I32F32";

export declare const SCALARS: readonly Scalar[];

/** The kernel world that steps a world: "pairs" (the pair-list world, the
 * default and the faster) or "plain" (the cell list alone). Both give the
 * same bits: the same digest for the same scenario, seed and steps. */
export type WorldKind = "pairs" | "plain";

/** Options of create() and trial(). */
export interface CreateOptions {
  /** Placement seed, 0 ..= 2^63 - 1 (default 1). */
  seed?: number | bigint;
  /** Default "f32". */
  scalar?: Scalar;
  /** Default "pairs"; another name throws SwirlError("usage") at key "world". */
  world?: WorldKind;
}

/** An intruder: radius D (cm), mass M (g), starting distance r0 from the
 * plate centre (cm) and direction angle_deg (degrees from +x, default 0). */
export interface Intruder {
  D: number;
  M: number;
  r0: number;
  angle_deg?: number;
}

/** The scenario files' keys; missing ones come from Swirl.defaults. Of
 * f/w, k/max_overlap and dt/steps_per_contact give one. */
export interface Scenario {
  /** Background beads. */
  N?: number;
  /** Background bead radius (cm). */
  d?: number;
  /** Background bead mass (g). */
  m?: number;
  /** Plate radius (cm). */
  R?: number;
  /** Drive amplitude: radius of the plate centre's circle (cm). */
  A?: number;
  /** Drive frequency (Hz). */
  f?: number;
  /** Drive angular frequency (1/s), instead of f. */
  w?: number;
  /** Normal restitution coefficient, in (0, 1]. */
  eps?: number;
  /** Viscous wall friction (1/s). */
  mu_k?: number;
  /** Coulomb wall friction coefficient. */
  mu_c?: number;
  /** Bottom friction (1/s; 0, the paper's, for none). */
  mu_b?: number;
  /** Normal stiffness (g/s²), instead of max_overlap. */
  k?: number;
  /** Stiffness as the max overlap, fraction of d, of a bead hitting the wall at A w. */
  max_overlap?: number;
  /** Time step (s), instead of steps_per_contact. */
  dt?: number;
  /** Time step as steps per bead-bead contact. */
  steps_per_contact?: number;
  /** At most Swirl.maxIntruders (4); placed first, at bead indices 0..k. */
  intruders?: Intruder[];
}

/** A kernel error (its one-line message) or a call the module cannot serve. */
export declare class SwirlError extends Error {
  name: "SwirlError";
  /** "setup": parameters, capacity or placement refused; "step": a step
   * failed (runaway, non-finite, beads passing through); "usage": a bad call. */
  kind: "setup" | "step" | "usage";
  /** The scenario key it is about, as the caller wrote it ("N", "f",
   * "intruders[0].r0"), or "" when it names none (a failed step). */
  key: string;
}

/** Collective quantities of the background beads (plate frame). */
export interface Observables {
  /** Simulated time (s) and steps taken. */
  time: number;
  steps: number;
  /** Centre of mass (cm) and its velocity (cm/s). */
  cm: [number, number];
  cmVelocity: [number, number];
  /** |cm|: distance of the CM from the plate centre (cm). */
  r_cm: number;
  /** Phase lag of the CM behind the drive (degrees, in (-180, 180]). */
  theta_deg: number;
  /** Cluster spin L / I about the CM (rad/s, counter-clockwise positive). */
  w_s: number;
  /** Kinetic energy of the CM motion, mean radial velocity, total kinetic energy. */
  e_cm: number;
  v_r_mean: number;
  kinetic_energy: number;
  /** Unit vector of the drive: where the plate centre is off its orbit centre. */
  drive: [number, number];
  /** Each intruder's distance from the CM (cm), in bead order. */
  intruderDistances: number[];
}

/** A world in one of the module's slots. */
export declare class World {
  /** Every key the world was made with (defaults filled in). */
  readonly scenario: Scenario & { intruders: Intruder[] };
  readonly seed: number | bigint;
  readonly scalar: Scalar;
  /** The kernel world that steps it. */
  readonly world: WorldKind;
  /** Beads, intruders first. */
  readonly length: number;
  readonly intruders: number;
  /** Time step (s), normal stiffness (g/s²), bead-bead contact time (s). */
  readonly dt: number;
  readonly stiffness: number;
  readonly contactTime: number;
  /** x, y per bead (cm, plate frame): a view of the module's memory,
   * updated in place by step(). Valid until free(). */
  readonly positions: Float32Array;
  /** Contact radius per bead (cm), a view. */
  readonly radii: Float32Array;
  /** 1 for an intruder, 0 for a background bead, a view. */
  readonly species: Uint8Array;
  /** Steps n times; throws SwirlError("step") with the kernel's message. */
  step(n?: number): this;
  /** Steps for `seconds` of simulated time, rounded to whole steps. */
  advance(seconds: number): this;
  observe(): Observables;
  /** A checkpoint of this world: the kernel state (a copy, the same bytes
   * whichever world steps it) and what the world was made from. */
  save(): Checkpoint;
  /** The kernel's state digest ("0x" and 16 hex digits): equal states, equal digests. */
  digest(): string;
  /** Releases the slot. */
  free(): void;
}

/** What World.save() returns and Swirl.restore() takes. */
export interface Checkpoint {
  state: Uint8Array;
  scenario: Scenario & { intruders: Intruder[] };
  seed: number | bigint;
  scalar: Scalar;
}

export interface GoldenRun {
  scalar: Scalar;
  digest: string;
  expected: string;
  ok: boolean;
  ms: number;
}

/** A loaded module. */
export declare class Swirl {
  /** Beads per world (1024) and intruders per world (4). */
  readonly capacity: number;
  readonly maxIntruders: number;
  /** Scalars this build has. */
  readonly scalars: Scalar[];
  /** The kernel worlds, from the module: ["pairs", "plain"], the default first. */
  readonly worlds: readonly WorldKind[];
  /** Scenario keys the module takes, and each intruder's keys (from the module). */
  readonly keys: string[];
  readonly intruderKeys: string[];
  /** The defaults, read from the module: the paper's Fig. 1 plate without its intruder. */
  readonly defaults: Readonly<Scenario & { intruders: Intruder[] }>;
  /** The paper's set-ups, read from the module (the kernel's scenes):
   * fig1, swirl375, fig45, fig7. */
  readonly presets: Readonly<Record<string, Readonly<Scenario & { intruders: Intruder[] }>>>;
  /** Checks a scenario as create() would (keys, the kernel's rules, the
   * placement) without keeping a world; throws SwirlError with its key. */
  trial(scenario?: Scenario, options?: CreateOptions): { length: number; dt: number; stiffness: number; contactTime: number };
  /** A world; its beads placed from `seed` (0 ..= 2^63 - 1) as `swirl run
   * --seed` places them, stepped in `scalar` by the kernel world `world`.
   * Throws SwirlError; at most 4 worlds at once. */
  create(scenario?: Scenario, options?: CreateOptions): World;
  /** The world of a checkpoint, bit for bit, stepped by `world` (default
   * "pairs"; any world restores any world's checkpoint). Throws
   * SwirlError ("setup") for a damaged state. */
  restore(checkpoint: Checkpoint, options?: { world?: WorldKind }): World;
  /** The golden-digest scene in every scalar of this build. */
  golden(): GoldenRun[];
  /** The module's last error message. */
  message(): string;
}

/** Loads swirl.wasm (default: beside swirl.js, by `new URL(..., import.meta.url)`;
 * a file: URL in Node.js), from a URL, a Response, bytes or a compiled module. */
export declare function load(source?: URL | string | Response | Promise<Response> | BufferSource | WebAssembly.Module): Promise<Swirl>;

/** p = (1 + D/d) / (1 + M/m): below 1 an intruder migrates inward, above 1 outward. */
export declare function migrationParameter(D: number, M: number, d: number, m: number): number;

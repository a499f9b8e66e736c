// Types of swirl-sim/f32: the API of swirl-sim over the f32-only module.
export * from "./swirl.js";
import type { Swirl } from "./swirl.js";
/** Loads swirl-f32.wasm (default: beside f32.js), from a URL, a Response or bytes. */
export declare function load(source?: URL | string | Response | Promise<Response> | BufferSource | WebAssembly.Module): Promise<Swirl>;

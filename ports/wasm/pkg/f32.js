// swirl-sim/f32: the same API over swirl-f32.wasm, the f32-only module
// (about a third of the all-scalar module's size).
import { load as loadModule } from "./swirl.js";
export * from "./swirl.js";

/** Loads swirl-f32.wasm (default: beside this file), from a URL, a Response or bytes. */
export function load(source = new URL("./swirl-f32.wasm", import.meta.url)) {
  return loadModule(source);
}

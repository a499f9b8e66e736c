// Loads the swirl WASM module under Node.js, runs the golden scene in every
// scalar and compares with the committed digests. Exit status 0 only if all
// match. Usage: node run.mjs [path/to/swirl_wasm.wasm]
import fs from "node:fs";

const path =
  process.argv[2] ??
  new URL("target/wasm32-unknown-unknown/release/swirl_wasm.wasm", import.meta.url);
const bytes = fs.readFileSync(path);
const { instance } = await WebAssembly.instantiate(bytes);
const x = instance.exports;
const hex = (v) => "0x" + BigInt.asUintN(64, v).toString(16).padStart(16, "0");

console.log(`swirl golden scene on wasm32 (Node ${process.version}), ${bytes.length} bytes`);
let ok = true;
const n = x.swirl_golden_count();
for (let i = 0; i < n; i++) {
  const name = new TextDecoder().decode(
    new Uint8Array(x.memory.buffer, x.swirl_golden_name_ptr(i), x.swirl_golden_name_len(i)),
  );
  const t0 = performance.now();
  const got = BigInt.asUintN(64, x.swirl_golden_digest(i));
  const ms = performance.now() - t0;
  const want = BigInt.asUintN(64, x.swirl_golden_expected(i));
  const same = got === want && want !== 0n;
  ok &&= same;
  console.log(`digest ${name} ${hex(got)} ${same ? "ok" : "MISMATCH"} (${ms.toFixed(0)} ms)`);
  console.log(`ram ${name} 64 ${x.swirl_world_bytes(i, 64)} 375 ${x.swirl_world_bytes(i, 375)}`);
}
if (n === 0) ok = false;
console.log(ok ? "all digests match" : "DIGEST MISMATCH");
process.exit(ok ? 0 : 1);

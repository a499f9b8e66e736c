// The npm package as a user gets it: `npm pack` in pkg/ lists exactly the
// package's files; the tarball installs into a fresh temporary project
// (with esbuild from npm) and steps a world from Node.js (both builds);
// an esbuild bundle of a page that imports it, with the .wasm beside the
// bundle and as bytes inlined by esbuild's binary loader, runs in headless
// Chromium. Exit status 0 only if all hold.
// Usage: node test/npm.mjs   (after build.sh; needs network for esbuild)
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import http from "node:http";
import os from "node:os";
import path from "node:path";
import { chromium } from "playwright-core";

const pkg = new URL("../pkg/", import.meta.url).pathname;
const ESBUILD = "0.25.10";
let failed = 0;
function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failed++;
}
const run = (cmd, args, cwd) => execFileSync(cmd, args, { cwd, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), "swirl-npm-"));
try {
  const [packed] = JSON.parse(run("npm", ["pack", "--json", "--pack-destination", tmp], pkg));
  const files = packed.files.map((f) => f.path).sort();
  const want = ["README.md", "f32.d.ts", "f32.js", "package.json", "swirl-f32.wasm", "swirl.d.ts", "swirl.js", "swirl.wasm"];
  check(files.join() === want.join(), `npm pack: ${packed.filename}, ${(packed.size / 1024).toFixed(0)} KiB, exactly ${files.join(", ")}`);
  const manifest = JSON.parse(fs.readFileSync(path.join(pkg, "package.json"), "utf8"));
  check(manifest.exports["."].types === "./swirl.d.ts" && manifest.types && manifest.sideEffects === false && manifest.files.length > 0,
    "package.json has exports (with types), types, files and sideEffects");

  const app = path.join(tmp, "app");
  fs.mkdirSync(app);
  fs.writeFileSync(path.join(app, "package.json"), JSON.stringify({ name: "app", private: true, type: "module" }));
  run("npm", ["install", "--no-audit", "--no-fund", "--loglevel=error", path.join(tmp, packed.filename), `esbuild@${ESBUILD}`], app);

  // Node.js: the package's own default load (a file: URL) and the f32 entry.
  fs.writeFileSync(path.join(app, "node.mjs"), `
import { load, SwirlError } from "swirl-sim";
import { load as loadF32 } from "swirl-sim/f32";
const out = {};
for (const [name, l] of [["all", load], ["f32", loadF32]]) {
  const swirl = await l();
  const w = swirl.create(swirl.presets.fig1, { seed: 1 });
  const r0 = w.observe().intruderDistances[0];
  w.advance(0.5);
  const o = w.observe();
  let refused = "";
  try { swirl.create({ N: 0 }); } catch (e) { refused = e instanceof SwirlError ? e.key + ": " + e.message : String(e); }
  out[name] = { scalars: swirl.scalars, time: o.time, r0, r: o.intruderDistances[0], digest: w.digest(), golden: swirl.golden().every((g) => g.ok), refused };
}
console.log(JSON.stringify(out));
`);
  const node = JSON.parse(run(process.execPath, ["node.mjs"], app));
  for (const [name, r] of Object.entries(node)) {
    check(r.time > 0.49 && Number.isFinite(r.r) && r.r !== r.r0 && r.golden && r.refused.startsWith("N: N = 0"),
      `Node, ${name === "all" ? "swirl-sim" : "swirl-sim/f32"} (${r.scalars.join(", ")}): Fig. 1 stepped to t = ${r.time.toFixed(3)} s, intruder ${r.r0.toFixed(2)} -> ${r.r.toFixed(2)} cm, golden digests ok, "${r.refused}"`);
  }
  check(node.all.digest === node.f32.digest, `both builds step f32 to the same bits (${node.all.digest})`);

  // An esbuild bundle in Chromium: the .wasm beside the bundle, and inlined bytes.
  const www = path.join(tmp, "www");
  fs.mkdirSync(www);
  fs.writeFileSync(path.join(app, "page.js"), `
import { load } from "swirl-sim";
import bytes from "swirl-sim/swirl-f32.wasm";
async function use(swirl) {
  const w = swirl.create(swirl.presets.fig7, { seed: 2 });
  w.advance(0.2);
  return { scalars: swirl.scalars, time: w.observe().time, digest: w.digest(), golden: swirl.golden().every((g) => g.ok) };
}
window.result = Promise.all([load().then(use), load(bytes).then(use)]);
`);
  run(path.join(app, "node_modules/.bin/esbuild"),
    ["page.js", "--bundle", "--format=esm", "--loader:.wasm=binary", `--outfile=${path.join(www, "page.js")}`, "--log-level=error"], app);
  fs.copyFileSync(path.join(app, "node_modules/swirl-sim/swirl.wasm"), path.join(www, "swirl.wasm"));
  fs.writeFileSync(path.join(www, "index.html"), '<!doctype html><meta charset="utf-8"><script type="module" src="page.js"></script>');
  const bundle = fs.readFileSync(path.join(www, "page.js"), "utf8");
  const types = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm" };
  const server = http.createServer((req, res) => {
    const file = path.join(www, path.normalize(new URL(req.url, "http://x").pathname).replace(/^\/$/, "/index.html"));
    fs.readFile(file, (err, body) => err ? res.writeHead(404).end() : res.writeHead(200, { "content-type": types[path.extname(file)] }).end(body));
  });
  await new Promise((r) => server.listen(0, "127.0.0.1", r));
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium", args: ["--no-sandbox", "--disable-gpu"] });
  try {
    const page = await browser.newPage();
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    await page.goto(`http://127.0.0.1:${server.address().port}/`);
    const [byUrl, byBytes] = await page.evaluate(() => window.result);
    check(byUrl.scalars.length === 4 && byUrl.time > 0.19 && byUrl.golden, `Chromium, esbuild bundle, swirl.wasm beside it: ${byUrl.scalars.join(", ")}, Fig. 7 to t = ${byUrl.time.toFixed(3)} s, golden digests ok`);
    check(byBytes.scalars.join() === "f32" && byBytes.digest === byUrl.digest && byBytes.golden, `Chromium, swirl-f32.wasm inlined as bytes: the same world (${byBytes.digest})`);
    check(errors.length === 0, `no page errors${errors.length ? ": " + errors.join("; ") : ""}`);
  } finally {
    await browser.close();
    server.close();
  }
} finally {
  fs.rmSync(tmp, { recursive: true, force: true });
}
console.log(failed ? `${failed} FAILED` : "all npm package checks passed");
process.exit(failed ? 1 : 0);

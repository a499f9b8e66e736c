// Shared by the browser test and benchmark: serve ports/wasm/ on a free
// local port and start Debian's headless Chromium through playwright-core.
import { spawn } from "node:child_process";
import net from "node:net";
import { chromium } from "playwright-core";

const here = new URL("..", import.meta.url).pathname;

async function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer().listen(0, "127.0.0.1", () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
    s.on("error", reject);
  });
}

/** Starts serve.mjs and Chromium; returns { browser, url, close }. */
export async function start() {
  const port = await freePort();
  const server = spawn(process.execPath, [`${here}serve.mjs`, String(port)], { stdio: ["ignore", "pipe", "inherit"] });
  await new Promise((resolve, reject) => {
    server.stdout.once("data", resolve);
    server.once("exit", (code) => reject(new Error(`serve.mjs exited with ${code}`)));
  });
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
      "--disable-component-update", "--disable-sync"],
  });
  return {
    browser,
    url: `http://127.0.0.1:${port}/web/`,
    origin: `http://127.0.0.1:${port}`,
    async close() {
      await browser.close();
      server.kill();
    },
  };
}

// A tiny static server for the page: serves ports/wasm/ on 127.0.0.1
// (`/` redirects to `/web/`). Usage: node serve.mjs [port] (default 8000).
import http from "node:http";
import fs from "node:fs";
import path from "node:path";

const root = path.dirname(new URL(import.meta.url).pathname);
const port = Number(process.argv[2] ?? 8000);
const TYPES = {
  ".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8", ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8", ".wasm": "application/wasm", ".ts": "text/plain; charset=utf-8", ".png": "image/png",
  ".json": "application/json",
};

const server = http.createServer((req, res) => {
  const url = new URL(req.url, "http://localhost");
  if (url.pathname === "/") {
    res.writeHead(302, { location: "/web/" }).end();
    return;
  }
  let file = path.normalize(path.join(root, decodeURIComponent(url.pathname)));
  if (!file.startsWith(root + path.sep) || !/^\/(web|pkg)\//.test(url.pathname)) {
    res.writeHead(404).end("not found");
    return;
  }
  if (file.endsWith(path.sep)) file = path.join(file, "index.html");
  fs.readFile(file, (err, body) => {
    if (err) return res.writeHead(404).end("not found");
    res.writeHead(200, { "content-type": TYPES[path.extname(file)] ?? "application/octet-stream", "cache-control": "no-store" });
    res.end(body);
  });
});
server.listen(port, "127.0.0.1", () => console.log(`swirl page on http://127.0.0.1:${port}/ (Ctrl-C stops)`));

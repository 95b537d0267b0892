#!/usr/bin/env node
// serve.mjs — a tiny dependency-free static file server for the repository root, used by
// `npm start` (scripts/start.sh) and the browser tests (e2e-tests/). Binds 127.0.0.1 only.
// Port: $PORT, else 8080; when that port is taken it falls back to a free port chosen by the OS
// (PORT=0 always picks a free one). Prints one line, "serve: http://127.0.0.1:<port>/web/demo/",
// the URL to open, once listening. The root URL redirects there (the demo links the examples). Browsers refuse WebAssembly.instantiateStreaming without application/wasm,
// hence the explicit MIME table.
import { createServer } from 'node:http';
import { createReadStream } from 'node:fs';
import { stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = resolve(fileURLToPath(new URL('..', import.meta.url)));
const host = '127.0.0.1';
const DEMO_PATH = '/web/demo/';

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.htm': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/plain; charset=utf-8',
  '.ts': 'text/plain; charset=utf-8',
};

function send(res, code, text) {
  res.writeHead(code, { 'Content-Type': 'text/plain; charset=utf-8', 'Cache-Control': 'no-store' });
  res.end(text);
}

async function handle(req, res) {
  if (req.method !== 'GET' && req.method !== 'HEAD') return send(res, 405, 'method not allowed\n');
  let pathname;
  try {
    pathname = decodeURIComponent(new URL(req.url, 'http://localhost').pathname);
  } catch {
    return send(res, 400, 'bad request\n');
  }
  if (pathname === '/') {
    res.writeHead(302, { Location: DEMO_PATH, 'Cache-Control': 'no-store' });
    return res.end();
  }
  // Resolve inside the root only: normalize() collapses "..", and the prefix test rejects escapes.
  let file = resolve(join(root, normalize(pathname)));
  if (file !== root && !file.startsWith(root + sep)) return send(res, 403, 'forbidden\n');
  let info;
  try {
    info = await stat(file);
    if (info.isDirectory()) {
      if (!pathname.endsWith('/')) {
        res.writeHead(301, { Location: `${pathname}/` });
        return res.end();
      }
      file = join(file, 'index.html');
      info = await stat(file);
    }
  } catch {
    return send(res, 404, `not found: ${pathname}\n`);
  }
  res.writeHead(200, {
    'Content-Type': MIME[extname(file).toLowerCase()] ?? 'application/octet-stream',
    'Content-Length': info.size,
    'Cache-Control': 'no-cache',
    // Cross-origin isolation (harmless: everything is same-origin) gives performance.now() its
    // fine resolution, so the demo's solve times are not rounded to 0.1 ms.
    'Cross-Origin-Opener-Policy': 'same-origin',
    'Cross-Origin-Embedder-Policy': 'require-corp',
  });
  if (req.method === 'HEAD') return res.end();
  createReadStream(file).on('error', () => res.destroy()).pipe(res);
}

function listen(port) {
  return new Promise((ok, fail) => {
    const server = createServer((req, res) => {
      handle(req, res).catch(() => send(res, 500, 'internal error\n'));
    });
    server.once('error', fail);
    server.listen(port, host, () => ok(server));
  });
}

const requested = process.env.PORT === undefined || process.env.PORT === '' ? 8080 : Number(process.env.PORT);
if (!Number.isInteger(requested) || requested < 0 || requested > 65535) {
  console.error(`serve: PORT must be an integer in [0, 65535] (got ${process.env.PORT})`);
  process.exit(2);
}
let server;
try {
  server = await listen(requested);
} catch (e) {
  if (e.code !== 'EADDRINUSE' && e.code !== 'EACCES') throw e;
  console.error(`serve: port ${requested} is not available (${e.code}); using a free port`);
  server = await listen(0);
}
const { port } = server.address();
console.log(`serve: http://${host}:${port}${DEMO_PATH}`);
for (const signal of ['SIGINT', 'SIGTERM']) process.on(signal, () => server.close(() => process.exit(0)));

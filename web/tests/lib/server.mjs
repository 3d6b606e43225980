// A tiny static server for web/ (tests and benchmarks): 127.0.0.1 on a free port, the right media
// types (application/wasm for instantiateStreaming) and cross-origin isolation headers, so the
// browser tests see today's web/ without rebuilding the Rust server. `/api/` answers 404 (the
// page then reads web/scenes/); the tests of server rendering use the real server.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8', '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm', '.json': 'application/json', '.toml': 'application/toml',
  '.png': 'image/png', '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.svg': 'image/svg+xml',
  '.obj': 'text/plain; charset=utf-8', '.txt': 'text/plain; charset=utf-8',
};

const ISOLATION = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
  'Cross-Origin-Resource-Policy': 'same-origin',
};

/** Serves `root`; resolves with { url, close() }. */
export function serve(root) {
  const top = resolve(root);
  const server = createServer(async (req, res) => {
    const url = new URL(req.url, 'http://x');
    try {
      if (url.pathname.startsWith('/api/')) {
        res.writeHead(404, { 'Content-Type': 'application/json', ...ISOLATION });
        return res.end(JSON.stringify({ error: { message: `no API at ${url.pathname}` } }));
      }
      let path = normalize(join(top, decodeURIComponent(url.pathname)));
      if (!path.startsWith(top)) throw Object.assign(new Error('outside'), { code: 'ENOENT' });
      if ((await stat(path)).isDirectory()) path = join(path, 'index.html');
      const body = await readFile(path);
      res.writeHead(200, {
        'Content-Type': TYPES[extname(path).toLowerCase()] || 'application/octet-stream',
        'Cache-Control': 'no-cache', ...ISOLATION,
      });
      res.end(body);
    } catch (e) {
      res.writeHead(e.code === 'ENOENT' || e.code === 'ENOTDIR' ? 404 : 500, { 'Content-Type': 'text/plain', ...ISOLATION });
      res.end(String(e.message));
    }
  });
  return new Promise((ok) => {
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      ok({ url: `http://127.0.0.1:${port}/`, close: () => new Promise((c) => { server.closeAllConnections(); server.close(c); }) });
    });
  });
}

// A stand-in for the render server's `POST /api/render` (same contract: query width, height,
// samples; body TOML or JSON by Content-Type; answer image/png, or 400 with
// {"error": {"message", "text"}}), backed by the CLI, for the "render on the server" test.
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { cli } from './helpers.mjs';
import { ISOLATION } from './server.mjs';

export function fakeRenderApi() {
  return {
    'POST /api/render': async (req, res, url) => {
      const chunks = [];
      for await (const c of req) chunks.push(c);
      const type = (req.headers['content-type'] || '').split(';')[0].trim();
      const ext = type === 'application/json' ? 'json' : 'toml';
      const dir = mkdtempSync(join(tmpdir(), 'sahne-api-'));
      writeFileSync(join(dir, `scene.${ext}`), Buffer.concat(chunks));
      const args = ['render', `scene.${ext}`, '-o', 'out.png', '-q'];
      for (const k of ['width', 'height', 'samples']) if (url.searchParams.get(k)) args.push(`--${k}`, url.searchParams.get(k));
      const r = await cli(args, dir);
      if (r.code !== 0) {
        const text = r.stderr.replace(/^error: /gm, '').trim();
        res.writeHead(400, { 'Content-Type': 'application/json', ...ISOLATION });
        return res.end(JSON.stringify({ error: { message: text, text } }));
      }
      res.writeHead(200, { 'Content-Type': 'image/png', ...ISOLATION });
      res.end(readFileSync(join(dir, 'out.png')));
    },
  };
}

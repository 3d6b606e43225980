// A stand-in for the render server's `POST /api/render` (same contract: query width, height,
// samples; body TOML or JSON by Content-Type, or multipart/form-data with a part `scene` and one
// part per asset named by its path; answer image/png, or 400 with
// {"error": {"message", "text"}}), backed by the CLI, for the "render on the server" tests.
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, normalize } from 'node:path';
import { cli } from './helpers.mjs';
import { ISOLATION } from './server.mjs';

export function fakeRenderApi() {
  return {
    'POST /api/render': async (req, res, url) => {
      const chunks = [];
      for await (const c of req) chunks.push(c);
      const type = (req.headers['content-type'] || '').split(';')[0].trim();
      const dir = mkdtempSync(join(tmpdir(), 'sahne-api-'));
      let ext = type === 'application/json' ? 'json' : 'toml';
      if (type === 'multipart/form-data') {
        ext = await writeParts(Buffer.concat(chunks), req.headers['content-type'], dir);
      } else {
        writeFileSync(join(dir, `scene.${ext}`), Buffer.concat(chunks));
      }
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

/** Writes a multipart form's parts into `dir`: `scene` as scene.json or scene.toml (by its
 * type or file name), every other part at the path it is named by. Returns the scene's
 * extension. */
async function writeParts(body, contentType, dir) {
  const form = await new Response(body, { headers: { 'content-type': contentType } }).formData();
  let ext = 'toml';
  for (const [name, value] of form) {
    const bytes = Buffer.from(await value.arrayBuffer());
    if (name === 'scene') {
      ext = value.type === 'application/json' || /\.json$/i.test(value.name || '') ? 'json' : 'toml';
      writeFileSync(join(dir, `scene.${ext}`), bytes);
      continue;
    }
    const path = normalize(join(dir, name));
    if (!path.startsWith(dir)) continue;
    mkdirSync(dirname(path), { recursive: true });
    writeFileSync(path, bytes);
  }
  return ext;
}

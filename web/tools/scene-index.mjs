// Writes DIR/index.json for the example scenes copied into DIR, in the shape of the server's
// `GET /api/scenes` (without the texts): { scenes: [{ name, file, title, format, url }],
// assets: [{ path, url, bytes }] }. Usage: node web/tools/scene-index.mjs web/scenes
import { readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { join, relative, sep } from 'node:path';

const dir = process.argv[2];
if (!dir) {
  console.error('usage: node scene-index.mjs DIR');
  process.exit(2);
}

function walk(d, out = []) {
  for (const name of readdirSync(d).sort()) {
    if (name.startsWith('.') || name === 'index.json') continue;
    const p = join(d, name);
    if (statSync(p).isDirectory()) walk(p, out);
    else out.push(relative(dir, p).split(sep).join('/'));
  }
  return out;
}

// the first comment line, `# Title: A room` or `# A room`, as the server reads it
function title(text) {
  const first = text.split('\n').map((l) => l.trim()).find((l) => l);
  if (!first || !first.startsWith('#')) return null;
  const c = first.slice(1).trim();
  const t = /^title:/i.test(c) ? c.slice(6).trim() : c;
  return t || null;
}

const scenes = [];
const assets = [];
for (const path of walk(dir)) {
  const url = `scenes/${path.split('/').map(encodeURIComponent).join('/')}`;
  if (/\.(toml|json)$/i.test(path)) {
    const text = readFileSync(join(dir, path), 'utf8');
    const format = /\.json$/i.test(path) ? 'json' : 'toml';
    scenes.push({ name: path.replace(/\.[^.]+$/, ''), file: path, title: title(text), format, url });
  } else {
    assets.push({ path, url, bytes: statSync(join(dir, path)).size });
  }
}
writeFileSync(join(dir, 'index.json'), JSON.stringify({ scenes, assets }, null, 1) + '\n');
console.error(`${dir}/index.json: ${scenes.length} scenes, ${assets.length} other files`);

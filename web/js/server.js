// "Render on the server": the scene goes to the render server's `POST /api/render` (JSON body,
// or multipart/form-data with a part `scene` and one part per asset, named by its path); the
// answer is a PNG, or a JSON error `{ error: { message, text, line, column, path } }`.

import { toJsonText } from './scene-doc.js';

export async function renderOnServer(doc, assets, name, dims) {
  const q = new URLSearchParams({ width: dims.width, height: dims.height, samples: dims.samples });
  const text = toJsonText(doc);
  const file = (name || 'scene').replace(/\.(toml|json)$/i, '') + '.json';
  let body, headers = {};
  if (assets && assets.size) {
    body = new FormData();
    body.append('scene', new Blob([text], { type: 'application/json' }), file);
    for (const [path, bytes] of assets) body.append(path, new Blob([bytes]), path.split('/').pop());
  } else {
    body = text;
    headers = { 'Content-Type': 'application/json' };
  }
  let res;
  try {
    res = await fetch(`/api/render?${q}`, { method: 'POST', body, headers });
  } catch (err) {
    return { error: `no render server answered (${err.message})` };
  }
  const type = res.headers.get('Content-Type') || '';
  if (!res.ok || !type.startsWith('image/')) {
    let msg = `${res.status} ${res.statusText}`;
    try {
      const j = await res.json();
      if (j && j.error) msg = j.error.text || j.error.message || msg;
    } catch {
      // not JSON: keep the status line
    }
    return { error: msg };
  }
  const bitmap = await createImageBitmap(await res.blob(), { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
  return { bitmap, rays: Number(res.headers.get('x-sahne-rays')) || 0 };
}

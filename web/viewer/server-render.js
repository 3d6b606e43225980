// <sahne-viewer server>: the studio scene goes to the render server's `POST /api/render`
// (docs/api.md) as multipart/form-data, with a part `scene` (JSON) and one part per file of the
// model, named by the path the scene uses for it; the answer is a PNG, or a JSON error whose
// `error.text` is the CLI's message.

/** Renders `doc` on the server at `endpoint` (a URL of `/api/render`) with the model `files`
 * ({ file, bytes, assets }) and the `extra` files the scene names ({ name: bytes }: the images
 * of setTexture). Resolves with { bitmap } or { error }. */
export async function renderOnServer(endpoint, doc, files, { signal, extra = {} } = {}) {
  const r = doc.render;
  const url = new URL(endpoint);
  url.search = new URLSearchParams({ width: r.width, height: r.height, samples: r.samples });
  const body = new FormData();
  body.append('scene', new Blob([JSON.stringify(doc)], { type: 'application/json' }), 'scene.json');
  body.append(files.file, new Blob([files.bytes]), files.file.split('/').pop());
  for (const [path, bytes] of files.assets) body.append(path, new Blob([bytes]), path.split('/').pop());
  for (const [name, bytes] of Object.entries(extra)) body.append(name, new Blob([bytes]), name);
  let res;
  try {
    res = await fetch(url, { method: 'POST', body, signal });
  } catch (err) {
    if (signal && signal.aborted) throw err;
    return { error: `no render server answered at ${url.origin}${url.pathname} (${err.message})` };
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
  const blob = await res.blob();
  return { bitmap: await createImageBitmap(blob, { colorSpaceConversion: 'none', premultiplyAlpha: 'none' }) };
}

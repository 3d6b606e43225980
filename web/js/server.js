// "Render on the server": the scene goes to the render server's progressive stream
// `POST /api/render/stream` (JSON body, or multipart/form-data with a part `scene` and one part
// per asset, named by its path). The answer is server-sent events (read from the fetch body:
// EventSource cannot POST): `start`, one `tile` per tile per pass, then `done` or `error`. A
// scene the server refuses is answered before the stream, as JSON `{ error: { text, message } }`.

import { toJsonText } from './scene-doc.js';

/** Streams `doc` rendered at `dims` on the server. `on.start(data)` and `on.tile(data, image)`
 * (an ImageData of the tile) are called as events arrive. Resolves with `{ done }` (the `done`
 * event's data) or `{ error }` (text for people); rejects with an AbortError when `signal`
 * aborts. */
export async function streamOnServer(doc, assets, name, dims, signal, on) {
  const q = new URLSearchParams({ width: dims.width, height: dims.height, samples: dims.samples });
  let res;
  try {
    res = await fetch(`/api/render/stream?${q}`, { method: 'POST', signal, ...sceneBody(doc, assets, name) });
  } catch (err) {
    if (signal.aborted) throw err;
    return { error: `no render server answered (${err.message})` };
  }
  if (!res.ok || !(res.headers.get('Content-Type') || '').startsWith('text/event-stream')) {
    let body = null;
    try {
      body = await res.json();
    } catch {
      // not JSON: the status line says it
    }
    return { error: errorText(body, `${res.status} ${res.statusText}`) };
  }
  // `done` and `error` are the last events: the server then ends the stream, which is read to
  // its end (cancelling it would count as a failed request)
  let result = { error: 'the stream ended before the render was done' };
  try {
    for await (const { event, data } of events(res.body)) {
      if (event === 'start') on.start(data);
      else if (event === 'tile') on.tile(data, tileImage(data));
      else if (event === 'done') result = { done: data };
      else if (event === 'error') result = { error: errorText(data, `${data.status} error`) };
    }
  } catch (err) {
    if (signal.aborted) throw err;
    return { error: `the stream broke off (${err.message})` };
  }
  return result;
}

function sceneBody(doc, assets, name) {
  const text = toJsonText(doc);
  if (!assets || !assets.size) return { body: text, headers: { 'Content-Type': 'application/json' } };
  const body = new FormData();
  const file = (name || 'scene').replace(/\.(toml|json)$/i, '') + '.json';
  body.append('scene', new Blob([text], { type: 'application/json' }), file);
  for (const [path, bytes] of assets) body.append(path, new Blob([bytes]), path.split('/').pop());
  return { body };
}

const errorText = (body, fallback) => (body && body.error && (body.error.text || body.error.message)) || fallback;

/** The events of a `text/event-stream` body as `{ event, data }` (data parsed as JSON); comment
 * lines (keep-alives) are skipped. Aborting the fetch makes the next read throw. */
async function* events(body) {
  const reader = body.pipeThrough(new TextDecoderStream()).getReader();
  let buf = '', ended = false;
  try {
    for (;;) {
      const { value, done } = await reader.read();
      if ((ended = done)) return;
      // the server ends lines with LF; a blank line ends an event
      buf += value;
      let end;
      while ((end = buf.indexOf('\n\n')) >= 0) {
        const block = buf.slice(0, end);
        buf = buf.slice(end + 2);
        let event = 'message', data = '';
        for (const line of block.split('\n')) {
          if (line.startsWith('event:')) event = line.slice(6).trim();
          else if (line.startsWith('data:')) data += line.slice(5).trim();
        }
        if (data) yield { event, data: JSON.parse(data) };
      }
    }
  } finally {
    // the caller stopped early (a tile it could not draw): close the connection
    if (!ended) reader.cancel().catch(() => {});
  }
}

/** A tile event's `rgba` (base64 of 8-bit sRGB RGBA, row by row) as ImageData. */
function tileImage(t) {
  const bin = atob(t.rgba);
  const px = new Uint8ClampedArray(bin.length);
  for (let i = 0; i < bin.length; i++) px[i] = bin.charCodeAt(i);
  return new ImageData(px, t.x1 - t.x0, t.y1 - t.y0);
}

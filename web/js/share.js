// Share links: the whole scene in the URL fragment, `#scene=z.` + base64url(deflate-raw(JSON))
// (or `j.` + base64url(JSON) where CompressionStream is missing), plus `&base=` for the folder
// its meshes and textures come from.

function toBase64Url(bytes) {
  let s = '';
  for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text) {
  const b = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  const out = new Uint8Array(b.length);
  for (let i = 0; i < b.length; i++) out[i] = b.charCodeAt(i);
  return out;
}

async function pipe(bytes, stream) {
  const s = new Blob([bytes]).stream().pipeThrough(stream);
  return new Uint8Array(await new Response(s).arrayBuffer());
}

/** The fragment (without `#`) that carries `jsonText`. */
export async function encodeScene(jsonText, base) {
  const raw = new TextEncoder().encode(jsonText);
  let frag;
  if (typeof CompressionStream === 'function') {
    frag = 'scene=z.' + toBase64Url(await pipe(raw, new CompressionStream('deflate-raw')));
  } else {
    frag = 'scene=j.' + toBase64Url(raw);
  }
  if (base) frag += '&base=' + encodeURIComponent(base);
  return frag;
}

/** `{ text, base }` from a location hash, or null when it carries no scene. */
export async function decodeScene(hash) {
  const params = new URLSearchParams(hash.replace(/^#/, ''));
  const v = params.get('scene');
  if (!v) return null;
  const base = params.get('base') || null;
  const [kind, data] = v.includes('.') ? v.split('.', 2) : ['j', v];
  const bytes = fromBase64Url(data);
  const raw = kind === 'z' ? await pipe(bytes, new DecompressionStream('deflate-raw')) : bytes;
  return { text: new TextDecoder().decode(raw), base };
}

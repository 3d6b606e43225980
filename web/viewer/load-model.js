// Fetching a glTF model for <sahne-viewer>: the `.glb` or `.gltf` file, and the files its JSON
// names (buffers and images, relative to it; `data:` URIs stay inside the file). Only the
// list of files and of the images its materials use is read here; the model itself is
// imported in the workers.

/** `rel` relative to the folder of `file`, `.` and `..` resolved: the importer's own rule
 * (sahne-io `gltf::data::join`), so the keys are the paths it asks for. */
export function joinPath(file, rel) {
  const parts = file.split('/');
  parts.pop();
  for (const seg of rel.split('/')) {
    if (seg === '' || seg === '.') continue;
    if (seg === '..' && parts.length && parts[parts.length - 1] !== '..' && parts[parts.length - 1] !== '') parts.pop();
    else parts.push(seg);
  }
  return parts.filter((p) => p !== '').join('/');
}

/** The glTF JSON of a `.gltf` or `.glb` file and a GLB's binary chunk, or { doc: null } when it
 * cannot be read (the importer then says what is wrong, as the CLI does). */
function gltfParts(bytes) {
  try {
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    if (bytes.length >= 20 && view.getUint32(0, true) === 0x46546c67) {
      // GLB: a 12-byte header, the JSON chunk (length, type, data), then the BIN chunk
      const len = view.getUint32(12, true);
      const doc = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + len)));
      const at = 20 + len;
      const bin = bytes.length >= at + 8 ? bytes.subarray(at + 8, at + 8 + view.getUint32(at, true)) : null;
      return { doc, bin };
    }
    return { doc: JSON.parse(new TextDecoder().decode(bytes)), bin: null };
  } catch {
    return { doc: null, bin: null };
  }
}

/** The images the materials read (as sahne-io decodes them: base colour, metallic-roughness,
 * emissive, transmission), by glTF image index. */
function usedImages(doc) {
  const used = new Set();
  const source = (t) => {
    const tex = t && Number.isInteger(t.index) && (doc.textures || [])[t.index];
    if (tex && Number.isInteger(tex.source)) used.add(tex.source);
  };
  for (const m of doc.materials || []) {
    const p = m.pbrMetallicRoughness || {};
    const tr = (m.extensions || {}).KHR_materials_transmission || {};
    [p.baseColorTexture, p.metallicRoughnessTexture, m.emissiveTexture, tr.transmissionTexture].forEach(source);
  }
  return [...used];
}

/** True for JPEG files and for 8-bit PNGs without alpha: the browser's decoder gives their
 * texels exactly as stored (others are left to the importer). */
function browserDecodable(b) {
  if (b.length > 3 && b[0] === 0xff && b[1] === 0xd8) return true;
  return b.length > 26 && b[0] === 0x89 && b[1] === 0x50 && b[24] === 8 && b[25] !== 4 && b[25] !== 6;
}

/** The encoded bytes of the used images the browser can decode, by image index. */
function imageFiles(doc, bin, file, assets) {
  const buffer = (i) => {
    const b = (doc.buffers || [])[i];
    if (!b) return null;
    if (b.uri === undefined) return i === 0 ? bin : null;
    return assets.get(joinPath(file, decode(b.uri))) || null;
  };
  const out = new Map();
  for (const i of usedImages(doc)) {
    const img = (doc.images || [])[i] || {};
    let bytes = null;
    if (typeof img.uri === 'string') {
      bytes = assets.get(joinPath(file, decode(img.uri))) || null;
    } else if (Number.isInteger(img.bufferView)) {
      const v = (doc.bufferViews || [])[img.bufferView];
      const b = v && buffer(v.buffer);
      if (b) bytes = b.subarray(v.byteOffset || 0, (v.byteOffset || 0) + v.byteLength);
    }
    if (bytes && browserDecodable(bytes)) out.set(i, bytes);
  }
  return out;
}

/** The relative URIs of a glTF document's buffers and images (not `data:` URIs or URLs), or
 * of its buffers alone. */
export function externalUris(doc, { images = true } = {}) {
  if (!doc || typeof doc !== 'object') return [];
  const uris = [...(doc.buffers || []), ...(images ? doc.images || [] : [])]
    .map((x) => x && x.uri)
    .filter((u) => typeof u === 'string' && !u.startsWith('data:') && !u.includes('://'));
  return [...new Set(uris)];
}

const decode = (s) => {
  try {
    return decodeURIComponent(s);
  } catch {
    return s;
  }
};

/** Fetches the model at `src` (resolved against `base`) and its files. Resolves with
 * { url, file, bytes, assets: Map(path -> Uint8Array), buffers: the assets that are buffers
 * (all that an import without textures reads), images: Map(image index -> encoded
 * bytes that the workers decode with the browser's decoder), fetchMs }; a file that cannot be
 * fetched is left out, so the importer names it. Rejects when the model itself cannot be
 * fetched. */
export async function fetchModel(src, base, { signal } = {}) {
  const t0 = performance.now();
  const url = new URL(src, base);
  const file = decode(url.pathname.split('/').pop()) || 'model.glb';
  let res;
  try {
    res = await fetch(url, { signal });
  } catch (err) {
    if (signal && signal.aborted) throw err;
    throw new Error(`${file}: cannot fetch the model: ${err.message}`);
  }
  if (!res.ok) throw new Error(`${file}: cannot fetch the model: ${res.status} ${res.statusText}`);
  const bytes = new Uint8Array(await res.arrayBuffer());
  const assets = new Map();
  const { doc, bin } = gltfParts(bytes);
  await Promise.all(externalUris(doc).map(async (uri) => {
    try {
      const r = await fetch(new URL(uri, url), { signal });
      if (r.ok) assets.set(joinPath(file, decode(uri)), new Uint8Array(await r.arrayBuffer()));
    } catch (err) {
      if (signal && signal.aborted) throw err;
      // left out: the importer reports the missing file by name
    }
  }));
  const images = doc ? imageFiles(doc, bin, file, assets) : new Map();
  const buffers = new Map();
  for (const uri of externalUris(doc, { images: false })) {
    const path = joinPath(file, decode(uri));
    if (assets.has(path)) buffers.set(path, assets.get(path));
  }
  return { url, file, bytes, assets, buffers, images, fetchMs: performance.now() - t0 };
}

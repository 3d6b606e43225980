// A small glTF model made here, for the workers to import, build and render once while the real
// model is still downloading: the engine compiles the import, the BVH build and the triangle
// shading then (a wasm function is compiled on its first call, and optimized once it is hot), not
// while the first preview waits for them.

/** A GLB file (Uint8Array) holding a bumpy sphere of `rings` x `segments` quads with normals and
 * texture coordinates, one material, and the KHR_materials_variants extension (as a product
 * model has). */
export function warmUpModel(rings = 24, segments = 48) {
  const pos = [], nrm = [], uv = [], idx = [];
  for (let i = 0; i <= rings; i++) {
    const v = i / rings, th = v * Math.PI;
    for (let j = 0; j <= segments; j++) {
      const u = j / segments, ph = u * 2 * Math.PI;
      const r = 1 + 0.05 * Math.sin(5 * th) * Math.cos(7 * ph);
      const n = [Math.sin(th) * Math.cos(ph), Math.cos(th), Math.sin(th) * Math.sin(ph)];
      pos.push(n[0] * r, n[1] * r + 1, n[2] * r);
      nrm.push(...n);
      uv.push(u, v);
    }
  }
  for (let i = 0; i < rings; i++) {
    for (let j = 0; j < segments; j++) {
      const a = i * (segments + 1) + j, b = a + segments + 1;
      idx.push(a, b, a + 1, a + 1, b, b + 1);
    }
  }
  const vertices = pos.length / 3;
  const parts = [new Float32Array(pos), new Float32Array(nrm), new Float32Array(uv), new Uint32Array(idx)];
  const views = [];
  let offset = 0;
  for (const p of parts) {
    views.push({ buffer: 0, byteOffset: offset, byteLength: p.byteLength });
    offset += p.byteLength;
  }
  const bin = new Uint8Array(offset);
  parts.forEach((p, i) => bin.set(new Uint8Array(p.buffer), views[i].byteOffset));
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < pos.length; i++) {
    min[i % 3] = Math.min(min[i % 3], pos[i]);
    max[i % 3] = Math.max(max[i % 3], pos[i]);
  }
  const doc = {
    asset: { version: '2.0' },
    extensionsUsed: ['KHR_materials_variants'],
    extensions: { KHR_materials_variants: { variants: [{ name: 'a' }, { name: 'b' }] } },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0, NORMAL: 1, TEXCOORD_0: 2 }, indices: 3, material: 0,
      extensions: { KHR_materials_variants: { mappings: [{ material: 0, variants: [0] }, { material: 1, variants: [1] }] } } }] }],
    materials: [
      { pbrMetallicRoughness: { baseColorFactor: [0.8, 0.3, 0.2, 1], metallicFactor: 0, roughnessFactor: 0.5 } },
      { pbrMetallicRoughness: { baseColorFactor: [0.9, 0.9, 0.9, 1], metallicFactor: 1, roughnessFactor: 0.2 } },
    ],
    buffers: [{ byteLength: bin.byteLength }],
    bufferViews: views,
    accessors: [
      { bufferView: 0, componentType: 5126, count: vertices, type: 'VEC3', min, max },
      { bufferView: 1, componentType: 5126, count: vertices, type: 'VEC3' },
      { bufferView: 2, componentType: 5126, count: vertices, type: 'VEC2' },
      { bufferView: 3, componentType: 5125, count: idx.length, type: 'SCALAR' },
    ],
  };
  const json = new TextEncoder().encode(JSON.stringify(doc));
  const pad = (n) => (4 - (n % 4)) % 4;
  const jsonLen = json.length + pad(json.length);
  const out = new Uint8Array(12 + 8 + jsonLen + 8 + bin.length);
  const dv = new DataView(out.buffer);
  dv.setUint32(0, 0x46546c67, true);
  dv.setUint32(4, 2, true);
  dv.setUint32(8, out.length, true);
  dv.setUint32(12, jsonLen, true);
  dv.setUint32(16, 0x4e4f534a, true);
  out.set(json, 20);
  out.fill(0x20, 20 + json.length, 20 + jsonLen);
  const at = 20 + jsonLen;
  dv.setUint32(at, bin.length, true);
  dv.setUint32(at + 4, 0x004e4942, true);
  out.set(bin, at + 8);
  return out;
}

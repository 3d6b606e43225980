// A small glTF 2.0 writer for the models the repository builds (web/tools/make-models.mjs):
// meshes of indexed triangles with normals and UVs, named nodes, PBR materials with their
// extensions, PNG textures and KHR_materials_variants. Writes a .glb, or a .gltf beside its
// .bin and images.
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const FLOAT = 5126;
const UINT32 = 5125;
const ARRAY_BUFFER = 34962;
const ELEMENT_ARRAY_BUFFER = 34963;

export class Gltf {
  constructor(generator) {
    this.json = { asset: { version: '2.0', generator }, scene: 0, scenes: [{ nodes: [] }], nodes: [],
      meshes: [], materials: [], accessors: [], bufferViews: [], buffers: [] };
    this.chunks = [];
    this.length = 0;
    this.images = []; // { name, png }
    this.used = new Set();
    this.variantNames = [];
  }

  /** Appends `bytes` to the binary buffer (4-byte aligned); its buffer view's index. */
  view(bytes, target) {
    const pad = (4 - (this.length % 4)) % 4;
    if (pad) { this.chunks.push(new Uint8Array(pad)); this.length += pad; }
    const b = new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    this.chunks.push(b);
    const v = { buffer: 0, byteOffset: this.length, byteLength: b.byteLength };
    if (target) v.target = target;
    this.length += b.byteLength;
    this.json.bufferViews.push(v);
    return this.json.bufferViews.length - 1;
  }

  accessor(array, type, target) {
    const n = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 }[type];
    const a = { bufferView: this.view(array, target), componentType: array instanceof Uint32Array ? UINT32 : FLOAT,
      count: array.length / n, type };
    if (type === 'VEC3' && !(array instanceof Uint32Array)) {
      // glTF requires the bounds of POSITION
      a.min = [Infinity, Infinity, Infinity];
      a.max = [-Infinity, -Infinity, -Infinity];
      for (let i = 0; i < array.length; i++) {
        a.min[i % 3] = Math.min(a.min[i % 3], array[i]);
        a.max[i % 3] = Math.max(a.max[i % 3], array[i]);
      }
    }
    this.json.accessors.push(a);
    return this.json.accessors.length - 1;
  }

  /** Declares the material variants (KHR_materials_variants), by name. */
  variants(names) {
    this.variantNames = names;
    this.used.add('KHR_materials_variants');
  }

  /** A material (glTF's `materials[i]` object); its index. Extensions it names are declared. */
  material(m) {
    for (const e of Object.keys(m.extensions || {})) this.used.add(e);
    this.json.materials.push(m);
    return this.json.materials.length - 1;
  }

  /** A PNG image as a texture; the texture's index. */
  texture(name, png) {
    this.json.images ??= [];
    this.json.textures ??= [];
    this.json.samplers ??= [{ magFilter: 9729, minFilter: 9987, wrapS: 10497, wrapT: 10497 }];
    this.images.push({ name, png });
    this.json.images.push({ name });
    this.json.textures.push({ sampler: 0, source: this.json.images.length - 1 });
    return this.json.textures.length - 1;
  }

  /** A mesh of primitives `{ shape: { positions, normals, uvs, indices }, material, variants }`
   * (`variants`: `{ variantName: materialIndex }`); its index. */
  mesh(name, primitives) {
    const prims = primitives.map(({ shape, material, variants }) => {
      const p = { attributes: { POSITION: this.accessor(new Float32Array(shape.positions), 'VEC3', ARRAY_BUFFER),
        NORMAL: this.accessor(new Float32Array(shape.normals), 'VEC3', ARRAY_BUFFER),
        TEXCOORD_0: this.accessor(new Float32Array(shape.uvs), 'VEC2', ARRAY_BUFFER) },
      indices: this.accessor(new Uint32Array(shape.indices), 'SCALAR', ELEMENT_ARRAY_BUFFER), material };
      if (variants) {
        const byMaterial = new Map();
        for (const [v, m] of Object.entries(variants)) {
          const i = this.variantNames.indexOf(v);
          if (i < 0) throw new Error(`no variant ${v}`);
          if (!byMaterial.has(m)) byMaterial.set(m, []);
          byMaterial.get(m).push(i);
        }
        p.extensions = { KHR_materials_variants: { mappings: [...byMaterial].map(([m, vs]) => ({ material: m, variants: vs })) } };
      }
      return p;
    });
    this.json.meshes.push({ name, primitives: prims });
    return this.json.meshes.length - 1;
  }

  /** A node (`{ name, mesh, translation, rotation, scale, children }`); its index. With `root`
   * it is one of the scene's nodes. */
  node(n, root = true) {
    this.json.nodes.push(n);
    const i = this.json.nodes.length - 1;
    if (root) this.json.scenes[0].nodes.push(i);
    return i;
  }

  finish(imageUri) {
    const json = structuredClone(this.json);
    if (this.variantNames.length) json.extensions = { KHR_materials_variants: { variants: this.variantNames.map((name) => ({ name })) } };
    if (this.used.size) json.extensionsUsed = [...this.used].sort();
    (json.images || []).forEach((img, i) => Object.assign(img, imageUri(i, this.images[i])));
    return json;
  }

  /** Writes `dir/name.glb`: everything in one file. */
  writeGlb(dir, name) {
    // the images go into the binary buffer as buffer views
    const fields = this.images.map((img) => ({ mimeType: 'image/png', bufferView: this.view(img.png) }));
    const json0 = this.finish((i) => fields[i]);
    const pad4 = (n) => (4 - (n % 4)) % 4;
    const tail = pad4(this.length);
    const bin = Buffer.concat([...this.chunks.map((c) => Buffer.from(c.buffer, c.byteOffset, c.byteLength)), Buffer.alloc(tail)]);
    json0.buffers = [{ byteLength: bin.length }];
    let text = JSON.stringify(json0);
    text += ' '.repeat(pad4(text.length));
    const jsonBytes = Buffer.from(text, 'utf8');
    const header = Buffer.alloc(12);
    header.write('glTF', 0, 'latin1');
    header.writeUInt32LE(2, 4);
    header.writeUInt32LE(12 + 8 + jsonBytes.length + 8 + bin.length, 8);
    const ch = (type, data) => { const h = Buffer.alloc(8); h.writeUInt32LE(data.length, 0); h.write(type, 4, 'latin1'); return Buffer.concat([h, data]); };
    mkdirSync(dir, { recursive: true });
    writeFileSync(join(dir, `${name}.glb`), Buffer.concat([header, ch('JSON', jsonBytes), ch('BIN\0', bin)]));
  }

  /** Writes `dir/name.gltf`, `dir/name.bin` and each image as `dir/IMAGE.png`. */
  writeGltf(dir, name) {
    mkdirSync(dir, { recursive: true });
    const json = this.finish((i, img) => ({ uri: `${img.name}.png` }));
    for (const img of this.images) writeFileSync(join(dir, `${img.name}.png`), img.png);
    const bin = Buffer.concat(this.chunks.map((c) => Buffer.from(c.buffer, c.byteOffset, c.byteLength)));
    json.buffers = [{ uri: `${name}.bin`, byteLength: bin.length }];
    writeFileSync(join(dir, `${name}.bin`), bin);
    writeFileSync(join(dir, `${name}.gltf`), `${JSON.stringify(json, null, 1)}\n`);
  }
}

// What a page changes on the parts and materials of a <sahne-viewer>'s model (its JS API:
// setMaterial, setEmissive, setVisible, setTexture), kept as the studio options that show it:
// the scene format's `part_materials`, `part_emission`, `hidden_parts` and
// `material_textures` (docs/scene-format.md), so the scene the viewer renders is one the CLI
// renders too. A part is named by its node's name or `#index` (the model's `parts`), a
// material by its name or `#index`.

/** model-viewer's and the format's names of the texture slots, as the format's. */
const SLOTS = new Map([
  ['baseColor', 'base_color'], ['baseColorTexture', 'base_color'], ['base_color', 'base_color'],
  ['emissive', 'emissive'], ['emissiveTexture', 'emissive'],
  ['metallicRoughness', 'metallic_roughness'], ['metallicRoughnessTexture', 'metallic_roughness'],
  ['metallic_roughness', 'metallic_roughness'],
  ['normal', 'normal'], ['normalTexture', 'normal'],
]);

/** The format's name of texture slot `slot`; throws for one it does not have. */
export function slotName(slot) {
  const s = SLOTS.get(slot);
  if (!s) throw new TypeError(`setTexture: no texture slot \`${slot}\`; the slots are baseColor, emissive, metallicRoughness, normal`);
  return s;
}

/** A colour as the format takes it: "#rrggbb" (sRGB) as is, [r, g, b] (linear) as numbers. */
function colorOf(c, what) {
  if (typeof c === 'string' && /^#[0-9a-f]{6}$/i.test(c.trim())) return c.trim();
  if (Array.isArray(c) && c.length === 3 && c.every((x) => Number.isFinite(x) && x >= 0)) return c.map(Number);
  throw new TypeError(`${what}: a colour is "#rrggbb" or [r, g, b] (linear, not negative), found ${JSON.stringify(c)}`);
}

/** The bytes of a PNG (or the JPEG or PNG file itself) of `image`: an <img>, a canvas, an
 * OffscreenCanvas, an ImageBitmap, ImageData, a Blob or a URL; [bytes, extension]. */
export async function imageFile(image) {
  if (typeof image === 'string' || image instanceof URL) {
    const r = await fetch(new URL(String(image), document.baseURI));
    if (!r.ok) throw new Error(`${image}: cannot fetch the image: ${r.status} ${r.statusText}`);
    image = await r.blob();
  }
  if (image instanceof Blob) {
    if (image.type === 'image/png') return [new Uint8Array(await image.arrayBuffer()), 'png'];
    if (image.type === 'image/jpeg') return [new Uint8Array(await image.arrayBuffer()), 'jpg'];
    image = await createImageBitmap(image);
  }
  if (typeof HTMLImageElement !== 'undefined' && image instanceof HTMLImageElement) await image.decode();
  const w = image.naturalWidth || image.width, h = image.naturalHeight || image.height;
  if (!(w > 0 && h > 0)) throw new TypeError('setTexture: the image has no pixels');
  const canvas = new OffscreenCanvas(w, h);
  const ctx = canvas.getContext('2d');
  if (typeof ImageData !== 'undefined' && image instanceof ImageData) ctx.putImageData(image, 0, 0);
  else ctx.drawImage(image, 0, 0);
  const blob = await canvas.convertToBlob({ type: 'image/png' });
  return [new Uint8Array(await blob.arrayBuffer()), 'png'];
}

let nextFile = 0;

export class Looks {
  constructor() { this.clear(); }

  /** Forgets every change (a new model). */
  clear() {
    this.materials = {};
    this.emission = {};
    this.hidden = new Set();
    this.textures = {}; // material key -> slot -> file name
    this.files = new Map(); // file name -> bytes
    this.sent = { key: null, names: new Set() };
  }

  /** Part `part` shows glTF material `material` (null: its own again). */
  setMaterial(part, material) {
    if (material === null || material === undefined) delete this.materials[part];
    else this.materials[part] = String(material);
  }

  /** The emissive factor of part `part`'s material ("#rrggbb", [r, g, b]; null: the file's). */
  setEmissive(part, color) {
    if (color === null || color === undefined) delete this.emission[part];
    else this.emission[part] = colorOf(color, 'setEmissive');
  }

  /** Shows or hides part `part`. */
  setVisible(part, visible) {
    if (visible) this.hidden.delete(part); else this.hidden.add(part);
  }

  /** Texture `slot` of material `material` becomes `image` (see imageFile; null: the file's). */
  async setTexture(material, slot, image) {
    const s = slotName(slot);
    const textures = this.textures[material] || {};
    if (image === null || image === undefined) {
      delete textures[s];
    } else {
      const [bytes, ext] = await imageFile(image);
      const name = `texture-${++nextFile}.${ext}`;
      this.files.set(name, bytes);
      textures[s] = name;
    }
    this.textures[material] = textures;
    // files no slot shows any more are not kept
    const used = new Set(Object.values(this.textures).flatMap((t) => Object.values(t)));
    for (const n of this.files.keys()) if (!used.has(n)) this.files.delete(n);
  }

  /** The studio options (wasm ModelOptions) of the changes. */
  options() {
    const o = {};
    if (Object.keys(this.materials).length) o.part_materials = { ...this.materials };
    if (Object.keys(this.emission).length) o.part_emission = { ...this.emission };
    if (this.hidden.size) o.hidden_parts = [...this.hidden];
    const textures = Object.entries(this.textures).filter(([, t]) => Object.keys(t).length);
    if (textures.length) o.material_textures = Object.fromEntries(textures.map(([m, t]) => [m, { ...t }]));
    return o;
  }

  /** The image files the workers' model `key` has not had yet (all of them after an import,
   * which makes a new model in each worker): `[{ name, bytes }]`. */
  filesFor(key, imported) {
    if (imported || this.sent.key !== key) this.sent = { key, names: new Set() };
    const out = [];
    for (const [name, bytes] of this.files) {
      if (!this.sent.names.has(name)) { out.push({ name, bytes }); this.sent.names.add(name); }
    }
    return out;
  }

  /** The image files the scene names ({ name: Uint8Array }), for a scene() rendered elsewhere. */
  fileMap() { return Object.fromEntries(this.files); }
}

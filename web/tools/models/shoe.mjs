// A sneaker (web/viewer/models/shoe/shoe.gltf, with its .bin and PNG textures beside it): a
// sole, a textured upper and laces, in three variants (KHR_materials_variants) that change the
// upper's texture, the laces and, for one, the sole.
import { Gltf } from './gltf.mjs';
import { paint } from './png.mjs';
import { blob, merge, roundedBox, translate } from './shapes.mjs';

export const SHOE_VARIANTS = ['midnight', 'beach', 'street'];

const L = 0.14; // half its length, metres (heel at -z, toe at +z)
const smooth = (a, b, x) => { const t = Math.max(0, Math.min(1, (x - a) / (b - a))); return t * t * (3 - 2 * t); };
const along = (z) => (z / L + 1) / 2; // 0 at the heel, 1 at the toe
const halfWidth = (s) => 0.032 + 0.016 * smooth(0.1, 0.7, s);
const spring = (s) => 0.016 * Math.max(0, (s - 0.72) / 0.28) ** 2; // the toe turns up
const SOLE = 0.024; // its thickness
const height = (s) => 0.04 + 0.052 * (1 - smooth(0.15, 0.9, s)); // the upper's, above the sole

/** The upper's pictures, one per variant (u around the shoe, v up). */
const uppers = {
  midnight: (u, v) => {
    const stripe = Math.abs(((v * 14) % 1) - 0.5) < 0.06;
    return stripe ? [150, 160, 200, 255] : [22, 28, 60, 255];
  },
  beach: (u, v) => {
    const wave = Math.sin(u * 40 * Math.PI + Math.sin(v * 9) * 3) > 0.6;
    return wave ? [40, 180, 190, 255] : [236, 214, 170, 255];
  },
  street: (u, v) => {
    const a = Math.sin(u * 31 + Math.sin(v * 17) * 2) + Math.sin(v * 23 + Math.cos(u * 13) * 2);
    return a > 0.8 ? [40, 40, 42, 255] : a > -0.3 ? [110, 112, 108, 255] : [170, 168, 160, 255];
  },
};

export function shoe() {
  const g = new Gltf('Sahne web/tools/make-models.mjs');
  g.variants(SHOE_VARIANTS);
  const plain = (name, color, roughness) => g.material({ name,
    pbrMetallicRoughness: { baseColorFactor: [...color, 1], metallicFactor: 0, roughnessFactor: roughness } });
  const upper = {}, laces = {};
  for (const v of SHOE_VARIANTS) {
    const tex = g.texture(`upper-${v}`, paint(256, 128, uppers[v]));
    upper[v] = g.material({ name: `upper-${v}`,
      pbrMetallicRoughness: { baseColorTexture: { index: tex }, metallicFactor: 0, roughnessFactor: 0.7 } });
  }
  laces.midnight = plain('laces-white', [0.85, 0.85, 0.85], 0.8);
  laces.beach = plain('laces-coral', [0.9, 0.35, 0.3], 0.8);
  laces.street = plain('laces-black', [0.03, 0.03, 0.03], 0.8);
  const sole = plain('sole', [0.9, 0.9, 0.88], 0.6);
  const gum = plain('sole-gum', [0.45, 0.28, 0.15], 0.55);
  const part = (name, shape, prim) => g.node({ name, mesh: g.mesh(name, [{ shape, ...prim }]) });

  part('sole', blob([1, SOLE / 2, L], { e: 0.55, f: 0.35, warp: ([x, y, z]) => {
    const s = along(z);
    return [x * halfWidth(s), y + SOLE / 2 + spring(s), z];
  } }), { material: sole, variants: { midnight: sole, beach: sole, street: gum } });
  const c = L * 0.95;
  part('upper', blob([1, 1, c], { e: 0.9, from: 0.5, warp: ([x, y, z]) => {
    const s = along(z);
    return [x * halfWidth(s) * 0.94, SOLE * 0.8 + y * height(s) + spring(s), z];
  } }), { material: upper.midnight, variants: upper });
  // five laces across the instep, on the upper's top line
  const bars = [];
  for (let i = 0; i < 5; i++) {
    const z = 0.0 + i * 0.018;
    const s = along(z);
    const y = SOLE * 0.8 + height(s) * Math.sqrt(Math.max(0, 1 - (z / c) ** 2)) + spring(s);
    bars.push(translate(roundedBox([0.045, 0.004, 0.006], 0.0019, 3), [0, y + 0.0005, z]));
  }
  part('laces', merge(...bars), { material: laces.midnight, variants: laces });
  return g;
}

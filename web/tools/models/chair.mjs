// A fabric chair (web/viewer/models/chair/chair.glb): cushions of a woven fabric with sheen
// (KHR_materials_sheen), a metal frame, the fabric's colours as material variants.
import { Gltf } from './gltf.mjs';
import { paint } from './png.mjs';
import { cylinder, roundedBox, rotateX, translate, merge } from './shapes.mjs';

export const CHAIR_VARIANTS = ['sand', 'moss', 'slate'];

/** A grey weave (a basket weave of threads with a little noise) for the fabric's base colour,
 * tinted by each variant's base colour factor. */
function weave(n = 256) {
  let seed = 7;
  const rand = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
  const noise = Array.from({ length: n * n }, rand);
  return paint(n, n, (u, v) => {
    const threads = 32;
    const a = (u * threads) % 1, b = (v * threads) % 1;
    const over = (Math.floor(u * threads) + Math.floor(v * threads)) % 2 === 0;
    const t = over ? Math.sin(Math.PI * a) : Math.sin(Math.PI * b);
    const k = 170 + 70 * t + 20 * (noise[Math.floor(v * n) * n + Math.floor(u * n)] - 0.5);
    return [k, k, k, 255];
  });
}

export function chair() {
  const g = new Gltf('Sahne web/tools/make-models.mjs');
  g.variants(CHAIR_VARIANTS);
  const cloth = g.texture('fabric-weave', weave());
  const fabric = (name, color, sheen) => g.material({ name,
    pbrMetallicRoughness: { baseColorFactor: [...color, 1], baseColorTexture: { index: cloth }, metallicFactor: 0, roughnessFactor: 0.85 },
    extensions: { KHR_materials_sheen: { sheenColorFactor: sheen, sheenRoughnessFactor: 0.45 } } });
  const sand = fabric('sand', [0.72, 0.62, 0.48], [0.9, 0.82, 0.7]);
  const moss = fabric('moss', [0.28, 0.4, 0.22], [0.55, 0.7, 0.45]);
  const slate = fabric('slate', [0.25, 0.28, 0.33], [0.5, 0.55, 0.62]);
  const metal = g.material({ name: 'metal', pbrMetallicRoughness: { baseColorFactor: [0.12, 0.12, 0.13, 1],
    metallicFactor: 1, roughnessFactor: 0.3 } });
  const cushion = { material: sand, variants: { sand, moss, slate } };
  const part = (name, shape, prim) => g.node({ name, mesh: g.mesh(name, [{ shape, ...prim }]) });

  part('seat', translate(roundedBox([0.52, 0.1, 0.5], 0.045, 10), [0, 0.47, 0.01]), cushion);
  part('back', translate(rotateX(roundedBox([0.52, 0.42, 0.09], 0.04, 10), -0.16), [0, 0.78, -0.22]), cushion);
  const legs = [];
  for (const [x, z] of [[-0.23, -0.21], [0.23, -0.21], [-0.23, 0.22], [0.23, 0.22]]) {
    legs.push(translate(cylinder(0.016, 0, 0.42, 24), [x, 0, z]));
  }
  // the back's posts lean with the back cushion
  for (const x of [-0.23, 0.23]) legs.push(translate(rotateX(cylinder(0.014, 0, 0.5, 24), -0.16), [x, 0.42, -0.21]));
  part('frame', merge(...legs, translate(roundedBox([0.5, 0.025, 0.47], 0.008, 4), [0, 0.41, 0.005])), { material: metal });
  return g;
}

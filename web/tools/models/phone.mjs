// The demo's phone (web/viewer/models/phone/phone.glb): named parts a page can press (three
// side buttons), a screen whose picture is the `screen` material's emissive texture (a page
// replaces it with setTexture to show another menu), and its colours as material variants.
import { Gltf } from './gltf.mjs';
import { paint } from './png.mjs';
import { cylinder, quad, roundedBox, rotateX, translate } from './shapes.mjs';

// metres: the size of a phone
const W = 0.072, H = 0.15, D = 0.008;

export const PHONE_VARIANTS = ['graphite', 'silver', 'coral'];

/** How far `(x, y)` is inside the rounded rectangle `[x0, y0, x1, y1]` of corner radius `r`
 * (positive inside), in the picture's units. */
function inRoundRect(x, y, [x0, y0, x1, y1], r) {
  const cx = Math.max(x0 + r, Math.min(x1 - r, x)), cy = Math.max(y0 + r, Math.min(y1 - r, y));
  return r - Math.hypot(x - cx, y - cy);
}

/** The home screen: a dark gradient, a status bar and a grid of app tiles (the picture the
 * demo page redraws with its own menus). */
export function homeScreen(w = 256, h = 512) {
  const tiles = [[66, 133, 244], [52, 168, 83], [251, 188, 5], [234, 67, 53], [155, 81, 224], [0, 172, 193],
    [255, 112, 67], [124, 179, 66], [3, 155, 229], [236, 64, 122], [141, 110, 99], [96, 125, 139]];
  return paint(w, h, (u, v) => {
    const x = u * w, y = v * h;
    let c = [18 + 30 * v, 24 + 20 * v, 48 + 50 * (1 - v), 255];
    if (y < 24) c = [10, 12, 20, 255];
    if (y > 6 && y < 16 && x > 12 && x < 52) c = [230, 230, 235, 255]; // the clock
    for (let i = 0; i < 12; i++) {
      const col = i % 3, row = Math.floor(i / 3);
      const box = [32 + col * 72, 64 + row * 84, 32 + col * 72 + 48, 64 + row * 84 + 48];
      if (inRoundRect(x, y, box, 12) > 0) c = [...tiles[i], 255];
    }
    if (inRoundRect(x, y, [24, h - 80, w - 24, h - 24], 20) > 0) c = [60, 66, 90, 255]; // the dock
    return c;
  });
}

export function phone() {
  const g = new Gltf('Sahne web/tools/make-models.mjs');
  g.variants(PHONE_VARIANTS);
  const paintMetal = (name, color, roughness) => g.material({ name,
    pbrMetallicRoughness: { baseColorFactor: [...color, 1], metallicFactor: 1, roughnessFactor: roughness } });
  const graphite = paintMetal('graphite', [0.09, 0.09, 0.1], 0.35);
  const silver = paintMetal('silver', [0.86, 0.86, 0.88], 0.25);
  const coral = g.material({ name: 'coral', pbrMetallicRoughness: { baseColorFactor: [0.92, 0.36, 0.3, 1],
    metallicFactor: 0, roughnessFactor: 0.45 }, extensions: { KHR_materials_clearcoat: { clearcoatFactor: 1, clearcoatRoughnessFactor: 0.05 } } });
  const body = { graphite, silver, coral };
  const glass = g.material({ name: 'glass', pbrMetallicRoughness: { baseColorFactor: [0.01, 0.01, 0.012, 1],
    metallicFactor: 0, roughnessFactor: 0.05 } });
  const home = g.texture('screen-home', homeScreen());
  const screen = g.material({ name: 'screen', emissiveTexture: { index: home }, emissiveFactor: [1, 1, 1],
    pbrMetallicRoughness: { baseColorFactor: [0, 0, 0, 1], metallicFactor: 0, roughnessFactor: 0.05 } });
  const lens = g.material({ name: 'lens', pbrMetallicRoughness: { baseColorFactor: [0.02, 0.02, 0.03, 1],
    metallicFactor: 0, roughnessFactor: 0.08 } });
  const ring = paintMetal('ring', [0.7, 0.7, 0.72], 0.2);

  const colored = { material: graphite, variants: body };
  const part = (name, shape, prim, translation) => {
    const n = { name, mesh: g.mesh(name, [{ shape, ...prim }]) };
    if (translation) n.translation = translation;
    return g.node(n);
  };
  part('body', roundedBox([W, H, D], D * 0.49, 10), colored);
  part('glass', translate(quad(W - 0.008, H - 0.009), [0, 0, D / 2 + 0.00005]), { material: glass });
  part('screen', translate(quad(W - 0.012, H - 0.022), [0, 0, D / 2 + 0.0001]), { material: screen });
  const button = (len) => roundedBox([0.0022, len, 0.0042], 0.001, 4);
  part('button-volume-up', button(0.012), colored, [-W / 2 - 0.0004, 0.04, 0]);
  part('button-volume-down', button(0.012), colored, [-W / 2 - 0.0004, 0.024, 0]);
  part('button-power', button(0.018), colored, [W / 2 + 0.0004, 0.034, 0]);
  // the camera on the back, facing -z
  const back = (s) => rotateX(s, Math.PI / 2);
  part('camera-ring', back(cylinder(0.0062, 0, 0.0012, 40)), { material: ring }, [-0.022, 0.058, -D / 2]);
  part('camera-lens', back(cylinder(0.0045, 0.0012, 0.0016, 40)), { material: lens }, [-0.022, 0.058, -D / 2]);
  return g;
}

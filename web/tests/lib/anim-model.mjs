// A tiny animated glTF written by the tests (and web/tools/viewer-anim-bench.mjs): a grey slab
// (x, z in [-1, 1], y in [0, 0.2]) with a red bar on it (node "bar": x in [-0.8, 0.8], z in
// [-0.2, 0.2], y in [0.2, 0.8]) and an orange tab at the bar's +x end, so that every turn
// shows. Two animations of the bar:
//   "turn"   LINEAR rotation about +y: 0 at t = 0, 90 degrees at t = 1, 180 at t = 2 (2 s);
//   "wiggle" LINEAR rotation about +y: 0 at t = 0, 30 degrees at t = 0.5 (0.5 s).
// The bar stays inside the slab's footprint at every angle (its corners are 0.82 m from the
// axis), so the model's bounds, and with them the studio's framing and floor, are the same at
// every time: a pose at any time frames as the rest pose does.

const FLOAT = 5126, USHORT = 5123;

/** The 24 vertices (4 a face, each face's normal) and 36 indices of the box [lo, hi]. */
function box(lo, hi, base) {
  const pos = [], nor = [], idx = [];
  // each face: its normal axis and sign; the corners in counter-clockwise order seen from outside
  const faces = [
    [0, 1], [0, -1], [1, 1], [1, -1], [2, 1], [2, -1],
  ];
  for (const [axis, sign] of faces) {
    const [u, v] = [(axis + 1) % 3, (axis + 2) % 3];
    const n = [0, 0, 0];
    n[axis] = sign;
    const corner = (a, b) => {
      const p = [0, 0, 0];
      p[axis] = sign > 0 ? hi[axis] : lo[axis];
      p[u] = a ? hi[u] : lo[u];
      p[v] = b ? hi[v] : lo[v];
      return p;
    };
    // (u, v, n) is right-handed: u x v = n for sign +1; reverse the winding for sign -1
    const quad = sign > 0 ? [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)]
      : [corner(0, 0), corner(0, 1), corner(1, 1), corner(1, 0)];
    const first = base + pos.length;
    for (const p of quad) { pos.push(p); nor.push(n); }
    idx.push(first, first + 1, first + 2, first, first + 2, first + 3);
  }
  return { pos, nor, idx };
}

/** The glTF file (JSON text, its buffer inline) described at the top; with `lifted`, the bar's
 * rest pose floats 1 m higher (bounds the animations never have: "turn" holds it on the slab by
 * a translation channel too). */
export function animatedModelText({ lifted = false } = {}) {
  const chunks = [];
  const views = [], accessors = [];
  let length = 0;
  const add = (array, type, count, component, minmax) => {
    const bytes = new Uint8Array(array.buffer);
    while (length % 4) { chunks.push(new Uint8Array(1)); length++; }
    views.push({ buffer: 0, byteOffset: length, byteLength: bytes.length });
    chunks.push(bytes);
    length += bytes.length;
    accessors.push({ bufferView: views.length - 1, componentType: component, count, type, ...minmax });
    return accessors.length - 1;
  };
  const mesh = (parts) => {
    const primitives = parts.map(({ lo, hi, material }) => {
      const b = box(lo, hi, 0);
      const p = add(Float32Array.from(b.pos.flat()), 'VEC3', 24, FLOAT, { min: lo, max: hi });
      const n = add(Float32Array.from(b.nor.flat()), 'VEC3', 24, FLOAT, {});
      const i = add(Uint16Array.from(b.idx), 'SCALAR', 36, USHORT, {});
      return { attributes: { POSITION: p, NORMAL: n }, indices: i, material };
    });
    return { primitives };
  };
  const meshes = [
    mesh([{ lo: [-1, 0, -1], hi: [1, 0.2, 1], material: 0 }]),
    // in the bar node's space (it stands at y = 0.2)
    mesh([{ lo: [-0.8, 0, -0.2], hi: [0.6, 0.6, 0.2], material: 1 }, { lo: [0.6, 0, -0.2], hi: [0.8, 0.6, 0.2], material: 2 }]),
  ];
  const yaw = (deg) => {
    const h = (deg * Math.PI) / 360;
    return [0, Math.sin(h), 0, Math.cos(h)];
  };
  const turnT = add(Float32Array.from([0, 1, 2]), 'SCALAR', 3, FLOAT, { min: [0], max: [2] });
  const turnQ = add(Float32Array.from([...yaw(0), ...yaw(90), ...yaw(180)]), 'VEC4', 3, FLOAT, {});
  const wigT = add(Float32Array.from([0, 0.5]), 'SCALAR', 2, FLOAT, { min: [0], max: [0.5] });
  const wigQ = add(Float32Array.from([...yaw(0), ...yaw(30)]), 'VEC4', 2, FLOAT, {});
  const onSlab = add(Float32Array.from([0, 0.2, 0, 0, 0.2, 0, 0, 0.2, 0]), 'VEC3', 3, FLOAT, {});
  const animation = (name, input, output) => ({
    name,
    channels: [{ sampler: 0, target: { node: 1, path: 'rotation' } }],
    samplers: [{ input, output, interpolation: 'LINEAR' }],
  });
  const turn = animation('turn', turnT, turnQ);
  if (lifted) {
    turn.channels.push({ sampler: 1, target: { node: 1, path: 'translation' } });
    turn.samplers.push({ input: turnT, output: onSlab, interpolation: 'LINEAR' });
  }
  const buffer = new Uint8Array(length);
  let at = 0;
  for (const c of chunks) { buffer.set(c, at); at += c.length; }
  const pbr = (name, c) => ({ name, pbrMetallicRoughness: { baseColorFactor: [...c, 1], metallicFactor: 0, roughnessFactor: 0.6 } });
  const doc = {
    asset: { version: '2.0', generator: 'sahne web/tests/lib/anim-model.mjs' },
    scene: 0,
    scenes: [{ nodes: [0, 1] }],
    nodes: [{ name: 'slab', mesh: 0 }, { name: 'bar', mesh: 1, translation: [0, lifted ? 1.2 : 0.2, 0] }],
    meshes,
    materials: [pbr('slab', [0.5, 0.5, 0.5]), pbr('bar', [0.8, 0.05, 0.05]), pbr('tab', [0.9, 0.5, 0.05])],
    animations: [turn, animation('wiggle', wigT, wigQ)],
    buffers: [{ byteLength: length, uri: `data:application/octet-stream;base64,${Buffer.from(buffer).toString('base64')}` }],
    bufferViews: views,
    accessors,
  };
  return JSON.stringify(doc);
}

/** The animations of animatedModelText(): names and durations (s). */
export const ANIMATIONS = [{ name: 'turn', duration: 2 }, { name: 'wiggle', duration: 0.5 }];

// Shapes for the models the repository builds: indexed triangle meshes with smooth normals and
// UVs ({ positions, normals, uvs, indices }, flat arrays), made from parametric grids.

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => { const l = Math.hypot(...a) || 1; return [a[0] / l, a[1] / l, a[2] / l]; };

/** A grid of `nu x nv` quads over (u, v) in [0, 1]^2: `at(u, v)` gives the point; normals are
 * `normalAt(u, v)` if given, else the grid's finite differences (turned over with `flip`).
 * Triangles wind counter-clockwise seen from the normals' side. */
export function grid(nu, nv, at, { normalAt = null, flip = false, uv = (u, v) => [u, v] } = {}) {
  const positions = [], normals = [], uvs = [], indices = [];
  const h = 1e-4;
  for (let j = 0; j <= nv; j++) {
    for (let i = 0; i <= nu; i++) {
      const u = i / nu, v = j / nv;
      const p = at(u, v);
      let n;
      if (normalAt) n = normalAt(u, v);
      else {
        const du = sub(at(Math.min(1, u + h), v), at(Math.max(0, u - h), v));
        const dv = sub(at(u, Math.min(1, v + h)), at(u, Math.max(0, v - h)));
        let c = cross(du, dv);
        // at a pole one direction has no length: the normal of the ring next to it
        if (Math.hypot(...c) < 1e-16) {
          const w = v < 0.5 ? Math.min(1, v + 0.02) : Math.max(0, v - 0.02);
          c = cross(sub(at(Math.min(1, u + h), w), at(Math.max(0, u - h), w)), v < 0.5 ? sub(at(u, w), p) : sub(p, at(u, w)));
        }
        n = norm(c);
        if (flip) n = n.map((x) => -x);
      }
      positions.push(...p);
      normals.push(...n);
      uvs.push(...uv(u, v));
    }
  }
  const row = nu + 1;
  const P = (k) => positions.slice(3 * k, 3 * k + 3);
  const N = (k) => normals.slice(3 * k, 3 * k + 3);
  // each triangle wound counter-clockwise seen from the side its normals face
  const tri = (a, b, c) => {
    const g = cross(sub(P(b), P(a)), sub(P(c), P(a)));
    if (Math.hypot(...g) < 1e-14) return; // a pole or a seam of zero area
    const n = [0, 1, 2].map((k) => N(a)[k] + N(b)[k] + N(c)[k]);
    if (g[0] * n[0] + g[1] * n[1] + g[2] * n[2] >= 0) indices.push(a, b, c); else indices.push(a, c, b);
  };
  for (let j = 0; j < nv; j++) {
    for (let i = 0; i < nu; i++) {
      const a = j * row + i, b = a + 1, c = a + row, d = c + 1;
      tri(a, b, c);
      tri(b, d, c);
    }
  }
  return { positions, normals, uvs, indices };
}

/** One mesh of several shapes. */
export function merge(...shapes) {
  const out = { positions: [], normals: [], uvs: [], indices: [] };
  for (const s of shapes) {
    const base = out.positions.length / 3;
    out.positions.push(...s.positions);
    out.normals.push(...s.normals);
    out.uvs.push(...s.uvs);
    out.indices.push(...s.indices.map((i) => i + base));
  }
  return out;
}

/** The shape moved: each point through `f(p) -> p`, normals through `g(n) -> n` (default:
 * unchanged). */
export function transform(s, f, g = (n) => n) {
  const positions = [], normals = [];
  for (let i = 0; i < s.positions.length; i += 3) {
    positions.push(...f(s.positions.slice(i, i + 3)));
    normals.push(...norm(g(s.normals.slice(i, i + 3))));
  }
  return { ...s, positions, normals };
}

/** Moved by `[x, y, z]`. */
export const translate = (s, [x, y, z]) => transform(s, (p) => [p[0] + x, p[1] + y, p[2] + z]);

/** Turned by `angle` radians about the x axis. */
export function rotateX(s, angle) {
  const c = Math.cos(angle), n = Math.sin(angle);
  const r = (p) => [p[0], c * p[1] - n * p[2], n * p[1] + c * p[2]];
  return transform(s, r, r);
}

/** A box of size `[w, h, d]` centred on the origin with edges rounded to `radius`: each face a
 * grid, each point pushed out from the inner box by the radius (so the normals are exact). */
export function roundedBox([w, h, d], radius, steps = 8) {
  const half = [w / 2, h / 2, d / 2];
  const inner = half.map((x) => Math.max(0, x - radius));
  const faces = [];
  // each face: the axis it faces along and its sign; u, v the other two axes
  for (const [axis, sign] of [[0, 1], [0, -1], [1, 1], [1, -1], [2, 1], [2, -1]]) {
    const [ua, va] = [[1, 2], [2, 0], [0, 1]][axis];
    const s = grid(steps, steps, (u, v) => {
      const q = [0, 0, 0];
      q[axis] = sign * half[axis];
      q[ua] = (u * 2 - 1) * half[ua] * (sign > 0 ? 1 : -1);
      q[va] = (v * 2 - 1) * half[va];
      const c = q.map((x, k) => Math.max(-inner[k], Math.min(inner[k], x)));
      const n = norm(sub(q, c));
      return c.map((x, k) => x + n[k] * radius);
    }, { normalAt: (u, v) => {
      const q = [0, 0, 0];
      q[axis] = sign * half[axis];
      q[ua] = (u * 2 - 1) * half[ua] * (sign > 0 ? 1 : -1);
      q[va] = (v * 2 - 1) * half[va];
      const c = q.map((x, k) => Math.max(-inner[k], Math.min(inner[k], x)));
      return norm(sub(q, c));
    } });
    faces.push(s);
  }
  return merge(...faces);
}

/** A surface of revolution about +y: `profile` is `[[r, y], ...]` (one smooth curve; sharp
 * edges are separate profiles); `sides` steps around. Normals from the profile's slope. */
export function lathe(profile, sides = 32) {
  const n = profile.length - 1;
  const slope = (i) => {
    const a = profile[Math.max(0, i - 1)], b = profile[Math.min(n, i + 1)];
    // the profile's tangent (dr, dy) turned a quarter: outward for a curve that rises
    return norm([b[1] - a[1], -(b[0] - a[0]), 0]);
  };
  const ring = (u, v) => [Math.round(v * n), u * 2 * Math.PI];
  return grid(sides, n, (u, v) => {
    const [i, a] = ring(u, v);
    const [r, y] = profile[i];
    return [r * Math.sin(a), y, r * Math.cos(a)];
  }, { normalAt: (u, v) => {
    const [i, a] = ring(u, v);
    const [nr, ny] = slope(i);
    return [nr * Math.sin(a), ny, nr * Math.cos(a)];
  } });
}

/** A closed cylinder about +y of `radius` from `y0` to `y1`, its caps flat. */
export function cylinder(radius, y0, y1, sides = 32) {
  return merge(lathe([[0, y0], [radius, y0]], sides), lathe([[radius, y0], [radius, y1]], sides),
    lathe([[radius, y1], [0, y1]], sides));
}

/** A flat rectangle `w x h` in the xy plane at z = 0, facing +z, UVs across it (v down). */
export function quad(w, h) {
  return grid(1, 1, (u, v) => [(u - 0.5) * w, (0.5 - v) * h, 0], { normalAt: () => [0, 0, 1], uv: (u, v) => [u, v] });
}

/** `sign(x) |x|^e`: a superellipse's power. */
const spow = (x, e) => Math.sign(x) * Math.abs(x) ** e;

/** A closed superellipsoid of half sizes `[a, b, c]` (x, y, z), squareness `e` around y and `f`
 * along it (1: an ellipsoid; towards 0: a box), each point then moved by `warp(p) -> p`. UVs:
 * u around (from -z), v from bottom to top. */
export function blob([a, b, c], { e = 1, f = 1, warp = (p) => p, nu = 48, nv = 24, from = 0 } = {}) {
  return grid(nu, nv, (u, v) => {
    const t = (from + (1 - from) * v - 0.5) * Math.PI;
    const az = u * 2 * Math.PI;
    const r = spow(Math.cos(t), f);
    return warp([a * r * spow(Math.sin(az), e), b * spow(Math.sin(t), f), -c * r * spow(Math.cos(az), e)]);
  }, { flip: true });
}

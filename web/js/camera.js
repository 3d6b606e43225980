// The view: the format's camera keys, the same math as sahne-core's Camera (so the page can
// project points, orbit, zoom and pan without asking the workers).

export const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
export const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const length = (a) => Math.sqrt(dot(a, a));
export const normalize = (a) => { const l = length(a); return l > 0 ? scale(a, 1 / l) : [0, 0, 0]; };

const vec = (v, d) => (Array.isArray(v) && v.length === 3 && v.every(Number.isFinite) ? v.slice() : d);
const num = (v, d) => (Number.isFinite(v) ? v : d);

/** The view of a scene document's `camera` table, with the format's defaults. */
export function viewFromDoc(doc) {
  const c = (doc && doc.camera) || {};
  const position = vec(c.position, [0, 0, 0]);
  const lookAt = vec(c.look_at, [0, 0, -1]);
  return {
    position, lookAt, up: vec(c.up, [0, 1, 0]), fov: num(c.fov, 60), aperture: num(c.aperture, 0),
    focus: num(c.focus_distance, length(sub(lookAt, position))),
  };
}

/** The 12 numbers `Renderer.setView` takes. */
export const viewToArray = (v) => [...v.position, ...v.lookAt, ...v.up, v.fov, v.aperture, v.focus];
export const viewFromArray = (a) => ({
  position: [a[0], a[1], a[2]], lookAt: [a[3], a[4], a[5]], up: [a[6], a[7], a[8]],
  fov: a[9], aperture: a[10], focus: a[11],
});
export const cloneView = (v) => viewFromArray(viewToArray(v));

/** Camera frame for a `w x h` image: forward, right, up (unit) and the half extents at depth 1. */
export function frame(v, w, h) {
  const forward = normalize(sub(v.lookAt, v.position));
  const right = normalize(cross(forward, v.up));
  const up = cross(right, forward);
  const halfH = Math.tan((v.fov * Math.PI) / 360);
  return { forward, right, up, halfH, halfW: (halfH * w) / h };
}

/** Film position (pixels, top left origin) of world point `p`, or null behind the camera. */
export function project(v, w, h, p) {
  const f = frame(v, w, h);
  const d = sub(p, v.position);
  const z = dot(d, f.forward);
  if (z <= 1e-6) return null;
  const sx = dot(d, f.right) / z / f.halfW;
  const sy = dot(d, f.up) / z / f.halfH;
  return [((sx + 1) / 2) * w, ((1 - sy) / 2) * h, z];
}

/** World-space length of one pixel at depth `z` (distance along the view direction). */
export const pixelSize = (v, w, h, z) => (2 * frame(v, w, h).halfH * z) / h;

function rotate(p, axis, angle) {
  // Rodrigues' rotation formula, right-hand rule about the unit `axis`
  const c = Math.cos(angle), s = Math.sin(angle);
  return add(add(scale(p, c), scale(cross(axis, p), s)), scale(axis, dot(axis, p) * (1 - c)));
}

/** Turns the eye about `lookAt`: `yaw` about the up axis, `pitch` towards it (radians). */
export function orbit(v, yaw, pitch) {
  const up = normalize(v.up);
  let off = sub(v.position, v.lookAt);
  off = rotate(off, up, yaw);
  const r = length(off);
  const elev = Math.acos(Math.max(-1, Math.min(1, dot(off, up) / r)));
  const lim = (4 * Math.PI) / 180;
  const target = Math.max(lim, Math.min(Math.PI - lim, elev - pitch));
  const right = normalize(cross(off, up));
  if (length(right) > 0) off = rotate(off, right, elev - target);
  return { ...v, position: add(v.lookAt, off) };
}

/** Moves the eye towards `lookAt` (factor < 1) or away from it; focus follows. */
export function dolly(v, factor) {
  const off = sub(v.position, v.lookAt);
  const r = length(off);
  const nr = Math.max(1e-3, r * factor);
  return { ...v, position: add(v.lookAt, scale(off, nr / r)), focus: v.focus * (nr / r) };
}

/** Slides eye and target across the view by a drag of (dx, dy) pixels. */
export function pan(v, w, h, dx, dy) {
  const f = frame(v, w, h);
  const px = pixelSize(v, w, h, length(sub(v.lookAt, v.position)));
  const d = add(scale(f.right, -dx * px), scale(f.up, dy * px));
  return { ...v, position: add(v.position, d), lookAt: add(v.lookAt, d) };
}

// The gestures of the editor and of <sahne-viewer>, on a `w x h` image.

/** The orbit of a drag of (dx, dy) pixels: a drag across the image turns a full circle. */
export function dragOrbit(v, w, h, dx, dy) {
  const k = (2 * Math.PI) / Math.max(w, h);
  return orbit(v, -dx * k, dy * k);
}

/** Two touch points as a pinch: their distance and midpoint. */
export function pinchOf(a, b) {
  return { dist: Math.hypot(a[0] - b[0], a[1] - b[1]), mid: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2] };
}

/** The view after a pinch went from `start` to `now` (as `pinchOf` gives): spreading the
 * fingers zooms in, moving them together pans. */
export function pinchView(v, w, h, start, now) {
  const z = dolly(v, start.dist / Math.max(1, now.dist));
  return pan(z, w, h, now.mid[0] - start.mid[0], now.mid[1] - start.mid[1]);
}

/** The dolly factor of a wheel step (`deltaY` pixels), at most e either way. */
export function wheelFactor(deltaY) {
  return Math.exp(Math.max(-1, Math.min(1, deltaY * 0.0015)));
}

/** The world translation that follows a drag of (dx, dy) pixels at depth `z`. */
export function dragDelta(v, w, h, z, dx, dy) {
  const f = frame(v, w, h);
  const px = pixelSize(v, w, h, z);
  return add(scale(f.right, dx * px), scale(f.up, -dy * px));
}

export const sameView = (a, b) => {
  const x = viewToArray(a), y = viewToArray(b);
  return x.every((n, i) => n === y[i]);
};

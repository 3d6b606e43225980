// The view: the format's camera keys as 12 numbers, and the gestures that move it (orbit,
// zoom, pan). Its frame and projection are the core camera's, asked of the wasm module on the
// main thread (no worker round trip; the page restates none of the camera's math).

import { cameraFrame, projectPoints, viewOfScene } from '../pkg/sahne_wasm.js';

export const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
export const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const length = (a) => Math.sqrt(dot(a, a));
export const normalize = (a) => { const l = length(a); return l > 0 ? scale(a, 1 / l) : [0, 0, 0]; };

/** The 12 numbers `Renderer.setView` takes. */
export const viewToArray = (v) => [...v.position, ...v.lookAt, ...v.up, v.fov, v.aperture, v.focus];
export const viewFromArray = (a) => ({
  position: [a[0], a[1], a[2]], lookAt: [a[3], a[4], a[5]], up: [a[6], a[7], a[8]],
  fov: a[9], aperture: a[10], focus: a[11],
});
export const cloneView = (v) => viewFromArray(viewToArray(v));

/** The view of a scene's camera, as the renderer makes it (wasm `viewOfScene`): `text` in
 * `format` ('toml', 'json' or a file name). Throws the CLI's message. */
export const viewOfSceneText = (text, format) => viewFromArray(viewOfScene(text, format));

/** The core camera's frame for a `w x h` image (wasm `cameraFrame`): forward, right, up (unit,
 * world space) and `pixel`, the world length of one pixel at depth 1. */
export function frame(v, w, h) {
  const f = cameraFrame(viewToArray(v), w, h);
  return { forward: [f[0], f[1], f[2]], right: [f[3], f[4], f[5]], up: [f[6], f[7], f[8]], pixel: f[9] };
}

/** Film positions `[x, y, depth]` (pixels, top left origin; depth along the view direction) of
 * world points `ps` by the core camera (wasm `projectPoints`), null for a point behind it. */
export function projectAll(v, w, h, ps) {
  let q;
  try {
    q = projectPoints(viewToArray(v), w, h, Float32Array.from(ps.flat()));
  } catch {
    return ps.map(() => null); // a degenerate view sees nothing
  }
  return ps.map((_, i) => (Number.isNaN(q[3 * i]) ? null : [q[3 * i], q[3 * i + 1], q[3 * i + 2]]));
}

/** Film position `[x, y, depth]` of world point `p`, or null behind the camera. */
export const project = (v, w, h, p) => projectAll(v, w, h, [p])[0];

/** World-space length of one pixel at depth `z` (distance along the view direction). */
export const pixelSize = (v, w, h, z) => frame(v, w, h).pixel * z;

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
  const px = f.pixel * length(sub(v.lookAt, v.position));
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
  const px = f.pixel * z;
  return add(scale(f.right, dx * px), scale(f.up, -dy * px));
}

export const sameView = (a, b) => {
  const x = viewToArray(a), y = viewToArray(b);
  return x.every((n, i) => n === y[i]);
};

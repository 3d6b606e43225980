// model-viewer's camera attributes as <sahne-viewer> reads them: `camera-orbit` ("θ φ r"),
// `camera-target` ("x y z"), `field-of-view`, their min-/max- forms, `rotation-per-second` and
// the millisecond numbers. Pure functions (no DOM, no wasm), so Node's test runner checks them
// (web/tests/unit/camera-attrs.test.mjs).
//
// Conventions (model-viewer's, https://modelviewer.dev/docs/#entrydocs-stagingandcameras):
// θ is the azimuth about +y, 0 looking from +z, growing towards +x; φ the polar angle from +y
// (0 straight above); r the distance from the target. The camera sits at
//   target + r (sin φ sin θ, cos φ, sin φ cos θ),
// which is sahne_scene::studio::orbit_direction(θ, 90° - φ) (azimuth θ, elevation 90° - φ).
// Angles take `deg` or `rad`, lengths `m`, `cm` or `mm`, a radius also `%` (of the studio's
// framing distance); a bare number is in the SI unit (rad, m), as model-viewer reads it.
// `auto` leaves a component to the default. A string that cannot be read gives a console
// warning and the default (every component `auto`); nothing here throws.

/** Radians per degree. */
export const DEG = Math.PI / 180;

const NUMBER = /^([+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?)([a-z%]*)$/i;
const ANGLE_UNITS = { '': 1, rad: 1, deg: DEG };
const LENGTH_UNITS = { '': 1, m: 1, cm: 0.01, mm: 0.001 };

/** `console.warn` of a value that cannot be read (one line, naming the attribute). */
function warnBad(attr, value, why) {
  // eslint-disable-next-line no-console
  console.warn(`<sahne-viewer> ${attr}="${value}": ${why}; using the default`);
}

/** One token as { value, unit } (unit lower case, '' for none); null for `auto`; undefined
 * when it is no number. */
function token(t) {
  if (/^auto$/i.test(t)) return null;
  const m = NUMBER.exec(t);
  if (!m) return undefined;
  const value = Number(m[1]);
  return Number.isFinite(value) ? { value, unit: m[2].toLowerCase() } : undefined;
}

/** An angle token in radians; null for `auto`; undefined when unreadable. */
export function parseAngle(t) {
  const k = token(t);
  if (k === null || k === undefined) return k;
  return k.unit in ANGLE_UNITS ? k.value * ANGLE_UNITS[k.unit] : undefined;
}

/** A length token in metres; null for `auto`; undefined when unreadable. */
export function parseLength(t) {
  const k = token(t);
  if (k === null || k === undefined) return k;
  return k.unit in LENGTH_UNITS ? k.value * LENGTH_UNITS[k.unit] : undefined;
}

/** A radius token: { metres } or { percent } (of the framing distance); null for `auto`;
 * undefined when unreadable or not positive. */
export function parseRadius(t) {
  const k = token(t);
  if (k === null || k === undefined) return k;
  if (!(k.value > 0)) return undefined;
  if (k.unit === '%') return { percent: k.value };
  return k.unit in LENGTH_UNITS ? { metres: k.value * LENGTH_UNITS[k.unit] } : undefined;
}

/** The whitespace-separated tokens of an attribute value (none for null or blank). */
function tokens(value) {
  const s = value === null || value === undefined ? '' : String(value).trim();
  return s === '' ? [] : s.split(/\s+/);
}

/** `camera-orbit` (and `min-`/`max-camera-orbit`): { theta, phi (radians), radius
 * ({ metres } | { percent }) }, each null for `auto` or left out. At most three tokens;
 * anything unreadable gives a warning (naming `attr`) and all three null. (As in
 * model-viewer, `Infinity` is no value: `auto` gives a limit's default.) */
export function parseOrbit(value, attr = 'camera-orbit') {
  const auto = { theta: null, phi: null, radius: null };
  const ts = tokens(value);
  if (ts.length > 3) {
    warnBad(attr, value, 'expected "θ φ r" (three values at most)');
    return auto;
  }
  const [t, p, r] = [ts[0] ?? 'auto', ts[1] ?? 'auto', ts[2] ?? 'auto'];
  const theta = parseAngle(t), phi = parseAngle(p), radius = parseRadius(r);
  if (theta === undefined || phi === undefined || radius === undefined) {
    warnBad(attr, value, 'angles take deg or rad, the radius m, cm, mm or % (above 0), or auto');
    return auto;
  }
  return { theta, phi, radius };
}

/** model-viewer's `orientation` ("roll pitch yaw", angles in deg or rad; a bare number is
 * radians): [roll, pitch, yaw] in degrees, or null for none (blank, or with a warning,
 * unreadable). Yaw turns the model about +y first, then pitch about its x axis, then roll. */
export function parseOrientation(value, attr = 'orientation') {
  const ts = tokens(value);
  if (ts.length === 0) return null;
  const a = ts.length === 3 ? ts.map(parseAngle) : [];
  if (a.length !== 3 || a.some((x) => x === undefined || x === null)) {
    warnBad(attr, value, 'expected "roll pitch yaw" (three angles, deg or rad)');
    return null;
  }
  return a.map((r) => r / DEG);
}

/** model-viewer's `scale` ("x y z" factors): [x, y, z], or null for none (blank, or with a
 * warning, unreadable, zero or not three numbers). */
export function parseScale(value, attr = 'scale') {
  const ts = tokens(value);
  if (ts.length === 0) return null;
  const k = ts.map(Number);
  if (k.length !== 3 || k.some((x) => !Number.isFinite(x) || x === 0)) {
    warnBad(attr, value, 'expected "x y z" (three factors, not zero)');
    return null;
  }
  return k;
}

/** `camera-target`: [x, y, z] in metres, each null for `auto` or left out; a warning and
 * all null when unreadable. */
export function parseTarget(value, attr = 'camera-target') {
  const ts = tokens(value);
  const auto = [null, null, null];
  if (ts.length > 3) {
    warnBad(attr, value, 'expected "x y z" (three values at most)');
    return auto;
  }
  const xyz = [0, 1, 2].map((i) => parseLength(ts[i] ?? 'auto'));
  if (xyz.includes(undefined)) {
    warnBad(attr, value, 'lengths take m, cm or mm, or auto');
    return auto;
  }
  return xyz;
}

/** `field-of-view` (and its min-/max- forms): the vertical field of view in degrees, above 0
 * and below 180; null for `auto`, blank, or (with a warning) anything else. */
export function parseFieldOfView(value, attr = 'field-of-view') {
  const ts = tokens(value);
  if (ts.length === 0) return null;
  const k = ts.length === 1 ? token(ts[0]) : undefined;
  if (k === null) return null;
  // degrees as written (no trip through radians), radians converted
  const deg = k && k.unit === 'deg' ? k.value : k && k.unit in ANGLE_UNITS ? k.value / DEG : NaN;
  if (!(deg > 0 && deg < 180)) {
    warnBad(attr, value, 'expected one angle (deg or rad) between 0 and 180deg, or auto');
    return null;
  }
  return deg;
}

/** model-viewer's default `rotation-per-second`: π/32 radians a second. */
export const DEFAULT_ROTATION_PER_SECOND = Math.PI / 32;

/** `rotation-per-second`: radians a second (negative turns the other way); the default for
 * `auto`, blank, or (with a warning) anything unreadable. */
export function parseRotationRate(value, attr = 'rotation-per-second') {
  const ts = tokens(value);
  if (ts.length === 0) return DEFAULT_ROTATION_PER_SECOND;
  const a = ts.length === 1 ? parseAngle(ts[0]) : undefined;
  if (a === null) return DEFAULT_ROTATION_PER_SECOND;
  if (a === undefined) {
    warnBad(attr, value, 'expected an angle a second (deg or rad)');
    return DEFAULT_ROTATION_PER_SECOND;
  }
  return a;
}

/** A non-negative number of milliseconds (`auto-rotate-delay`, `interaction-prompt-threshold`,
 * `interpolation-decay`); `fallback` for blank, or (with a warning) anything else. */
export function parseMilliseconds(value, fallback, attr) {
  const ts = tokens(value);
  if (ts.length === 0) return fallback;
  const k = ts.length === 1 ? token(ts[0]) : undefined;
  if (k && (k.unit === '' || k.unit === 'ms') && k.value >= 0) return k.value;
  if (k && k.unit === 's' && k.value >= 0) return k.value * 1000;
  warnBad(attr, value, 'expected a number of milliseconds, 0 or more');
  return fallback;
}

/** The orbit `o` ({ theta, phi, radius }, null components allowed, radius as parseOrbit gives
 * it) with every null component taken from `defaults` ({ theta, phi, radius } in radians and
 * metres) and a `{ percent }` radius as that percentage of `frame` metres. */
export function resolveOrbit(o, defaults, frame) {
  const r = o.radius;
  let radius = defaults.radius;
  if (r && 'metres' in r) radius = r.metres;
  else if (r && 'percent' in r) radius = (frame * r.percent) / 100;
  return { theta: o.theta ?? defaults.theta, phi: o.phi ?? defaults.phi, radius };
}

/** `[x, y, z]` with null components taken from `defaults`. */
export const resolveTarget = (t, defaults) => t.map((v, i) => v ?? defaults[i]);

/** The default limits of the orbit: θ free, φ at least 1° from the poles (the studio's own
 * limit: straight above, +y would be the view direction), r above 0. Wider than model-viewer's
 * (22.5° to 157.5°), so that every view the CLI's `--orbit` takes is allowed. */
export const ORBIT_LIMITS = {
  min: { theta: -Infinity, phi: DEG, radius: 0 },
  max: { theta: Infinity, phi: 179 * DEG, radius: Infinity },
};

/** The limits of `min-camera-orbit` and `max-camera-orbit` (strings), resolved: auto parts
 * are [`ORBIT_LIMITS`]'s, `%` radii are of `frame` metres. φ limits are kept inside the
 * defaults' (the studio's poles). */
export function orbitLimits(minAttr, maxAttr, frame) {
  const lo = resolveOrbit(parseOrbit(minAttr, 'min-camera-orbit'), ORBIT_LIMITS.min, frame);
  const hi = resolveOrbit(parseOrbit(maxAttr, 'max-camera-orbit'), ORBIT_LIMITS.max, frame);
  lo.phi = clamp(lo.phi, ORBIT_LIMITS.min.phi, ORBIT_LIMITS.max.phi);
  hi.phi = clamp(hi.phi, ORBIT_LIMITS.min.phi, ORBIT_LIMITS.max.phi);
  return { min: lo, max: hi };
}

const clamp = (x, lo, hi) => Math.max(lo, Math.min(hi, x));

/** The orbit `o` (radians, metres) inside `limits` (as orbitLimits gives); where a minimum
 * exceeds its maximum, the minimum wins, as model-viewer does. */
export function clampOrbit(o, limits) {
  const c = (x, k) => Math.max(limits.min[k], Math.min(limits.max[k], x));
  return { theta: c(o.theta, 'theta'), phi: c(o.phi, 'phi'), radius: c(o.radius, 'radius') };
}

/** The field of view `fov` (degrees) inside [min, max]; the minimum wins a conflict. */
export const clampFieldOfView = (fov, min, max) => Math.max(min, Math.min(max, fov));

/** model-viewer's `min-field-of-view` default, degrees. */
export const DEFAULT_MIN_FOV = 25;

/** `min-field-of-view` and `max-field-of-view` in degrees: `auto` is 25° and the studio's
 * field of view `auto` (`studioFov`, degrees), as model-viewer's defaults are. */
export function fovLimits(minAttr, maxAttr, studioFov) {
  const min = parseFieldOfView(minAttr, 'min-field-of-view') ?? Math.min(DEFAULT_MIN_FOV, studioFov);
  const max = parseFieldOfView(maxAttr, 'max-field-of-view') ?? studioFov;
  return { min, max };
}

/** An orbit as model-viewer's getCameraOrbit() gives it: { theta, phi, radius } (radians,
 * metres) and toString() "θrad φrad rm", which camera-orbit reads back. */
export function orbitValue({ theta, phi, radius }) {
  return { theta, phi, radius, toString: () => `${theta}rad ${phi}rad ${radius}m` };
}

/** A point as model-viewer's getCameraTarget() gives it: { x, y, z } and toString()
 * "xm ym zm". */
export function targetValue([x, y, z]) {
  return { x, y, z, toString: () => `${x}m ${y}m ${z}m` };
}

/** The orbit (θ, φ radians; r metres) of a camera at `position` looking at `target`; θ in
 * (-π, π]. A camera on the target has r 0 and θ = φ = 0. */
export function orbitOf(position, target) {
  const d = [0, 1, 2].map((i) => position[i] - target[i]);
  const r = Math.hypot(d[0], d[1], d[2]);
  if (!(r > 0)) return { theta: 0, phi: 0, radius: 0 };
  return { theta: Math.atan2(d[0], d[2]), phi: Math.acos(clamp(d[1] / r, -1, 1)), radius: r };
}

/** The camera position of orbit `o` about `target`: target + r (sin φ sin θ, cos φ, sin φ cos θ). */
export function positionOf(o, target) {
  const s = Math.sin(o.phi);
  return [target[0] + o.radius * s * Math.sin(o.theta), target[1] + o.radius * Math.cos(o.phi),
    target[2] + o.radius * s * Math.cos(o.theta)];
}

/** The studio's default orbit, degrees of azimuth and elevation (sahne_scene's DEFAULT_ORBIT). */
export const STUDIO_ORBIT = [30, 20];

/** The studio options (`orbit` [azimuth, elevation] degrees, `zoom`) that frame the model as
 * `camera-orbit` asks before the model is shown: its angles as `--orbit θ,90°-φ` and a `%`
 * radius as `--zoom 100/percent` (a radius in metres is set on the camera afterwards).
 * `legacy` is { orbit, zoom } of the element's own `orbit`/`zoom` attributes, used where
 * camera-orbit says `auto`. A camera-orbit with any part not `auto` always gives an orbit (the
 * file's own camera is not used: model-viewer has none, and `%` is of the fitted distance). */
export function studioFraming(o, legacy = {}) {
  const out = {};
  const base = legacy.orbit || STUDIO_ORBIT;
  if (o.theta !== null || o.phi !== null || o.radius !== null) {
    out.orbit = [o.theta !== null ? o.theta / DEG : base[0], o.phi !== null ? 90 - o.phi / DEG : base[1]];
  } else if (legacy.orbit) {
    out.orbit = legacy.orbit;
  }
  if (o.radius && 'percent' in o.radius) out.zoom = 100 / o.radius.percent;
  else if (legacy.zoom) out.zoom = legacy.zoom;
  return out;
}

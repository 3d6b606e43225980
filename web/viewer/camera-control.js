// The camera of <sahne-viewer> as model-viewer's attributes and methods drive it: a goal
// (camera-orbit, camera-target, field-of-view, keys) that the one camera state, the element's
// `view` (js/camera.js), approaches smoothly (interpolation-decay), inside the limits
// (min-/max-camera-orbit, min-/max-field-of-view). Gestures set the view directly, through
// `constrain`. The element owns the view; this module only computes views and asks the element
// to show them (`el.showView(view, source)`).

import {
  clampFieldOfView, clampOrbit, fovLimits, orbitLimits, orbitOf, parseFieldOfView, parseOrbit, parseTarget,
  positionOf, resolveOrbit, resolveTarget,
} from './camera-attrs.js';

/** model-viewer's default `interpolation-decay`, milliseconds. */
export const DEFAULT_DECAY_MS = 50;
/** The orbit of one arrow key press, radians. */
export const KEY_ORBIT_STEP = Math.PI / 8;
/** The radius factor of one zoom key press (in: divided by it; out: multiplied). */
export const KEY_ZOOM_FACTOR = 1.25;

const KEYS = ['theta', 'phi', 'radius', 'x', 'y', 'z', 'fov'];

/** The state { theta, phi, radius, x, y, z, fov } of a view (fov in degrees, as the view's). */
export function stateOf(v) {
  const o = orbitOf(v.position, v.lookAt);
  return { ...o, x: v.lookAt[0], y: v.lookAt[1], z: v.lookAt[2], fov: v.fov };
}

/** The view of state `s`, keeping `base`'s up, aperture and focus (the focus follows the
 * radius, as js/camera.js dolly does). */
export function viewOfState(s, base) {
  const target = [s.x, s.y, s.z];
  const r0 = Math.hypot(base.position[0] - base.lookAt[0], base.position[1] - base.lookAt[1], base.position[2] - base.lookAt[2]);
  return { ...base, position: positionOf(s, target), lookAt: target, fov: s.fov,
    focus: r0 > 0 ? base.focus * (s.radius / r0) : base.focus };
}

/** True when two states differ by less than `rel` (of the radius for lengths; radians and
 * degrees for the angles). */
export function sameState(a, b, rel) {
  const len = rel * Math.max(a.radius, b.radius, 1e-9);
  return Math.abs(a.theta - b.theta) <= rel && Math.abs(a.phi - b.phi) <= rel && Math.abs(a.fov - b.fov) <= rel
    && ['radius', 'x', 'y', 'z'].every((k) => Math.abs(a[k] - b[k]) <= len);
}

/** One step of `dt` ms of a critically damped spring (natural frequency `w` per ms) from the
 * offset `e` to the goal and velocity `v`: the exact solution e(t) = (e0 + (v0 + w e0) t)
 * exp(-w t), e'(t) = (v0 - w (v0 + w e0) t) exp(-w t) of e'' + 2w e' + w^2 e = 0 (any
 * mechanics text, e.g. Thornton & Marion, "Classical Dynamics", ch. 3, damped oscillations),
 * so one long frame moves as many short ones do (no step size to keep stable). */
export function springStep(e, v, w, dt) {
  const k = Math.exp(-w * dt);
  const c = v + w * e;
  return { e: (e + c * dt) * k, v: (v - w * c * dt) * k };
}

export class CameraControl {
  /** `el`: the element, with `view`, `getAttribute`, `hasAttribute` and `showView(v, source)`. */
  constructor(el) {
    this.el = el;
    this.frame = null; // the studio's framing: { state, radius100 }
    this.goal = null; // the state the view approaches, or null when it is there
    this.velocity = null;
    this.state = null; // where the approach is (the view shows it)
    this.source = 'none';
    this.raf = 0;
  }

  /** Remembers the studio's framing (`fileView`, a view, fitted at `zoom`): the default of
   * every `auto` and the 100% of a `%` radius. */
  reframe(fileView, zoom = 1) {
    const state = stateOf(fileView);
    this.frame = { state, radius100: state.radius * zoom };
  }

  /** The limits now: { orbit: { min, max } (radians, metres), fov: { min, max } (degrees) }. */
  limits() {
    const f = this.frame;
    return {
      orbit: orbitLimits(this.el.getAttribute('min-camera-orbit'), this.el.getAttribute('max-camera-orbit'), f.radius100),
      fov: fovLimits(this.el.getAttribute('min-field-of-view'), this.el.getAttribute('max-field-of-view'), f.state.fov),
    };
  }

  /** State `s` inside the limits (a new object). */
  clamp(s, limits = this.limits()) {
    const o = clampOrbit(s, limits.orbit);
    return { ...s, ...o, fov: clampFieldOfView(s.fov, limits.fov.min, limits.fov.max) };
  }

  /** The state camera-orbit, camera-target and field-of-view ask for, `auto` parts the
   * studio's framing, inside the limits. With `only` (one of those attribute names), the
   * other two attributes' parts stay where the camera is (or is heading), as model-viewer
   * syncs each attribute on its own: a new camera-orbit keeps a target the user panned to. */
  attributeGoal(only = null) {
    const d = this.frame.state;
    const now = this.goal || this.current() || d;
    const g = { ...now };
    if (!only || only === 'camera-orbit') {
      Object.assign(g, resolveOrbit(this.el.parsed('camera-orbit', parseOrbit), d, this.frame.radius100));
    }
    if (!only || only === 'camera-target') {
      [g.x, g.y, g.z] = resolveTarget(this.el.parsed('camera-target', parseTarget), [d.x, d.y, d.z]);
    }
    if (!only || only === 'field-of-view') g.fov = this.el.parsed('field-of-view', parseFieldOfView) ?? d.fov;
    return this.clamp(g);
  }

  /** The current state, or null before a model is shown. */
  current() {
    return this.el.view ? stateOf(this.el.view) : null;
  }

  /** Heads for state `goal` (clamped): at once with `jump` or a decay of 0, else smoothly.
   * `source` is the camera-change events' detail.source; `quiet` (with `jump`) only sets the
   * view, for the caller to render. A goal where the view already is leaves the view untouched
   * (the studio's own framing stays exactly the CLI's). */
  setGoal(goal, source, { jump = false, quiet = false } = {}) {
    // in flight, from where the approach is (its θ may be past ±π; the view's is not)
    const cur = this.goal ? this.state : this.current();
    if (!cur || !this.frame) return;
    goal = this.clamp(goal);
    // θ by the short way round when it is free (the view's θ is in (-π, π])
    const lim = this.limits().orbit;
    if (lim.min.theta === -Infinity && lim.max.theta === Infinity) {
      const turns = Math.round((goal.theta - cur.theta) / (2 * Math.PI));
      goal.theta -= turns * 2 * Math.PI;
    }
    this.source = source;
    if (sameState(goal, cur, 1e-9)) {
      this.stop();
      return;
    }
    if (jump || this.decay() <= 0) {
      this.stop();
      const v = viewOfState(goal, this.el.view);
      if (quiet) this.el.view = v;
      else this.el.showView(v, source);
      return;
    }
    this.goal = goal;
    this.state = cur;
    if (!this.velocity) this.velocity = Object.fromEntries(KEYS.map((k) => [k, 0]));
    if (!this.raf) {
      this.last = performance.now();
      this.raf = requestAnimationFrame((t) => this.tick(t));
    }
  }

  /** The view moves to where the attributes say (smoothly, or at once with `jump`; `quiet`:
   * as setGoal; `only`: as attributeGoal). */
  applyAttributes({ jump = false, quiet = false, only = null } = {}) {
    if (!this.frame || !this.el.view) return;
    this.setGoal(this.attributeGoal(only), 'none', { jump, quiet });
  }

  /** The decay time, milliseconds (`interpolation-decay`, or the `interpolationDecay`
   * property); 0 (a jump) when a server renders the pictures: each frame of a smooth move
   * would be a request. */
  decay() {
    if (this.el.hasAttribute && this.el.hasAttribute('server')) return 0;
    return this.el.interpolationDecay;
  }

  /** One frame of the approach: every component a spring step nearer its goal; at the goal
   * (within 1e-6), exactly there. */
  tick(now) {
    this.raf = 0;
    const goal = this.goal;
    const cur = this.state;
    if (!goal || !cur || !this.el.view) return;
    const dt = Math.min(100, Math.max(0, now - this.last));
    this.last = now;
    const w = 1 / Math.max(1e-3, this.decay());
    const next = {};
    for (const k of KEYS) {
      const s = springStep(cur[k] - goal[k], this.velocity[k], w, dt);
      next[k] = goal[k] + s.e;
      this.velocity[k] = s.v;
    }
    if (sameState(next, goal, 1e-6)) {
      this.stop();
      this.el.showView(viewOfState(goal, this.el.view), this.source);
      return;
    }
    this.state = next;
    this.el.showView(viewOfState(next, this.el.view), this.source);
    this.raf = requestAnimationFrame((t) => this.tick(t));
  }

  /** True while the view approaches a goal. */
  get moving() {
    return this.goal !== null;
  }

  /** The view goes to the goal now (model-viewer's jumpCameraToGoal). */
  jump() {
    const g = this.goal;
    if (!g || !this.el.view) return;
    this.stop();
    this.el.showView(viewOfState(g, this.el.view), this.source);
  }

  /** Forgets the goal (a gesture took over, or the goal is reached). */
  stop() {
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
    this.goal = null;
    this.state = null;
    this.velocity = null;
  }

  /** A view a gesture made, inside the limits: the same object when it is inside them. */
  constrain(v) {
    if (!this.frame) return v;
    const s = stateOf(v);
    const c = this.clamp(s);
    return sameState(s, c, 0) ? v : viewOfState(c, v);
  }

  /** The goal of a key press (`key`, a KeyboardEvent.key) from the current goal or view, or
   * null for a key that is no camera key (or zooms while zoom is off). Arrows orbit as a drag
   * that way does; +, = and PageUp zoom in, - and PageDown out. */
  keyGoal(key, { zoom = true } = {}) {
    const base = this.goal || this.current();
    if (!base) return null;
    const g = { ...base };
    if (key === 'ArrowLeft') g.theta += KEY_ORBIT_STEP;
    else if (key === 'ArrowRight') g.theta -= KEY_ORBIT_STEP;
    else if (key === 'ArrowUp') g.phi += KEY_ORBIT_STEP;
    else if (key === 'ArrowDown') g.phi -= KEY_ORBIT_STEP;
    else if (zoom && (key === '+' || key === '=' || key === 'PageUp')) g.radius /= KEY_ZOOM_FACTOR;
    else if (zoom && (key === '-' || key === '_' || key === 'PageDown')) g.radius *= KEY_ZOOM_FACTOR;
    else return null;
    return g;
  }
}


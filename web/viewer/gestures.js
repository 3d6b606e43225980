// Mouse, wheel and touch on <sahne-viewer>'s canvas: drag orbits about the model, the wheel or
// a pinch zooms, right-drag, shift-drag or two fingers pan. The view math is the editor's
// (js/camera.js); `target` has `view` (or null before a model is shown), `userView(v, kind)`
// (kind 'orbit', 'zoom' or 'pan'; it may refuse one), `disableZoom`, `disablePan` and
// `onGesture(active)`.

import { dolly, pan, dragOrbit, pinchOf, wheelFactor } from '../js/camera.js';

export class Gestures {
  constructor(canvas, target) {
    this.canvas = canvas;
    this.target = target;
    this.pointers = new Map();
    this.gesture = null;
    canvas.addEventListener('pointerdown', (e) => this.down(e));
    canvas.addEventListener('pointermove', (e) => this.move(e));
    canvas.addEventListener('pointerup', (e) => this.up(e));
    canvas.addEventListener('pointercancel', (e) => this.up(e));
    canvas.addEventListener('wheel', (e) => this.wheel(e), { passive: false });
    canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  }

  /** Canvas pixel position of a pointer event. */
  pos(e) {
    const r = this.canvas.getBoundingClientRect();
    return [((e.clientX - r.left) * this.canvas.width) / (r.width || 1),
      ((e.clientY - r.top) * this.canvas.height) / (r.height || 1)];
  }

  down(e) {
    // as model-viewer: the user moves the camera only with `camera-controls`
    if (!this.target.cameraControls) return;
    const view = this.target.view;
    if (!view) return;
    try {
      this.canvas.setPointerCapture(e.pointerId);
    } catch {
      // a pointer the browser no longer tracks: the gesture works without capture
    }
    const p = this.pos(e);
    this.pointers.set(e.pointerId, p);
    if (this.pointers.size === 2) {
      this.gesture = { mode: 'pinch', pinch: pinchOf(...this.pointers.values()), view };
    } else if (this.pointers.size === 1) {
      const panning = e.button === 2 || e.button === 1 || e.shiftKey;
      this.gesture = { mode: panning ? 'pan' : 'orbit', last: p };
    }
    this.target.onGesture(true);
  }

  move(e) {
    if (!this.pointers.has(e.pointerId)) return;
    const p = this.pos(e);
    this.pointers.set(e.pointerId, p);
    const g = this.gesture;
    if (!g) return;
    const w = this.canvas.width, h = this.canvas.height;
    if (g.mode === 'pinch') {
      if (this.pointers.size < 2) return;
      // spreading the fingers zooms, moving them together pans (each unless it is off)
      const now = pinchOf(...this.pointers.values());
      const z = this.target.disableZoom ? g.view : dolly(g.view, g.pinch.dist / Math.max(1, now.dist));
      const v = this.target.disablePan ? z : pan(z, w, h, now.mid[0] - g.pinch.mid[0], now.mid[1] - g.pinch.mid[1]);
      this.target.userView(v, 'orbit');
      return;
    }
    // step by step from the view now: each step stays small (its azimuth reads unambiguously
    // in (-π, π]), and a limit holds the camera where it stops
    const dx = p[0] - g.last[0], dy = p[1] - g.last[1];
    g.last = p;
    const view = this.target.view;
    if (!view) return;
    if (g.mode === 'orbit') {
      this.target.userView(dragOrbit(view, w, h, dx, dy), 'orbit');
    } else {
      this.target.userView(pan(view, w, h, dx, dy), 'pan');
    }
  }

  up(e) {
    if (!this.pointers.has(e.pointerId)) return;
    this.pointers.delete(e.pointerId);
    if (this.pointers.size === 1 && this.gesture && this.gesture.mode === 'pinch') {
      // one finger of a pinch left: go on orbiting from here
      this.gesture = { mode: 'orbit', last: [...this.pointers.values()][0] };
      return;
    }
    if (this.pointers.size > 0) return;
    this.gesture = null;
    this.target.onGesture(false);
  }

  wheel(e) {
    const view = this.target.view;
    if (!view || !this.target.cameraControls) return; // the page scrolls
    if (this.target.disableZoom) return; // the page scrolls
    e.preventDefault();
    this.target.userView(dolly(view, wheelFactor(e.deltaY)), 'zoom');
  }
}

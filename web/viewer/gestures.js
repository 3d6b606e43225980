// Mouse, wheel and touch on <sahne-viewer>'s canvas: drag orbits about the model, the wheel or
// a pinch zooms, right-drag, shift-drag or two fingers pan. The view math is the editor's
// (js/camera.js); `target` has `view` (or null before a model is shown), `setView(v)` and
// `onGesture(active)`.

import { dolly, pan, dragOrbit, pinchOf, pinchView, wheelFactor } from '../js/camera.js';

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
      this.gesture = { mode: panning ? 'pan' : 'orbit', start: p, view };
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
      this.target.setView(pinchView(g.view, w, h, g.pinch, pinchOf(...this.pointers.values())));
      return;
    }
    const dx = p[0] - g.start[0], dy = p[1] - g.start[1];
    if (g.mode === 'orbit') {
      this.target.setView(dragOrbit(g.view, w, h, dx, dy));
    } else {
      this.target.setView(pan(g.view, w, h, dx, dy));
    }
  }

  up(e) {
    if (!this.pointers.has(e.pointerId)) return;
    this.pointers.delete(e.pointerId);
    if (this.pointers.size === 1 && this.gesture && this.gesture.mode === 'pinch') {
      // one finger of a pinch left: go on orbiting from here
      this.gesture = { mode: 'orbit', start: [...this.pointers.values()][0], view: this.target.view };
      return;
    }
    if (this.pointers.size > 0) return;
    this.gesture = null;
    this.target.onGesture(false);
  }

  wheel(e) {
    const view = this.target.view;
    if (!view) return;
    e.preventDefault();
    this.target.setView(dolly(view, wheelFactor(e.deltaY)));
  }
}

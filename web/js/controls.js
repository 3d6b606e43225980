// Mouse, wheel, touch and keys on the image: orbit, zoom, pan, click to select, drag the
// selected object or a light to move it, Shift+wheel to resize. The overlay marks the selection
// and the lights (which camera rays do not see).

import {
  dolly, pan, project, projectAll, dragDelta, frame, pixelSize, sub, dot, dragOrbit, pinchOf, pinchView, wheelFactor,
} from './camera.js';
import { objectAnchor, lightAnchor, translateObject, translateLight, resizeObject } from './scene-doc.js';

const CLICK_PX = 4;
const LIGHT_GRAB_PX = 12;

export class Controls {
  constructor(app, canvas, overlay) {
    this.app = app;
    this.canvas = canvas;
    this.overlay = overlay;
    this.pointers = new Map();
    this.gesture = null;
    canvas.addEventListener('pointerdown', (e) => this.down(e));
    canvas.addEventListener('pointermove', (e) => this.move(e));
    canvas.addEventListener('pointerup', (e) => this.up(e));
    canvas.addEventListener('pointercancel', (e) => this.up(e, true));
    canvas.addEventListener('wheel', (e) => this.wheel(e), { passive: false });
    canvas.addEventListener('contextmenu', (e) => e.preventDefault());
    window.addEventListener('keydown', (e) => this.key(e));
    new ResizeObserver(() => this.draw()).observe(canvas);
  }

  /** Canvas pixel position of a pointer event. */
  pos(e) {
    const r = this.canvas.getBoundingClientRect();
    return [((e.clientX - r.left) * this.canvas.width) / r.width, ((e.clientY - r.top) * this.canvas.height) / r.height];
  }

  size() {
    return [this.canvas.width, this.canvas.height];
  }

  lightAt(p) {
    const { app } = this;
    const v = app.currentView;
    if (!v || !app.doc || !app.doc.lights) return -1;
    const [w, h] = this.size();
    let best = -1, bestD = LIGHT_GRAB_PX * (w / this.canvas.getBoundingClientRect().width || 1);
    app.doc.lights.forEach((l, i) => {
      const a = lightAnchor(l);
      const q = a && project(v, w, h, a);
      if (!q) return;
      const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
      if (d < bestD) { best = i; bestD = d; }
    });
    return best;
  }

  down(e) {
    if (!this.app.currentView) return;
    this.canvas.focus({ preventScroll: true });
    try {
      this.canvas.setPointerCapture(e.pointerId);
    } catch {
      // a pointer the browser no longer tracks: the gesture still works without capture
    }
    const p = this.pos(e);
    this.pointers.set(e.pointerId, p);
    if (this.pointers.size === 2) {
      // a second finger: pinch and pan, whatever the first one was doing
      this.gesture = { mode: 'pinch', pinch: pinchOf(...this.pointers.values()), view: this.app.currentView, moved: true };
      return;
    }
    if (this.pointers.size > 2) return;
    const g = { start: p, last: p, t0: performance.now(), moved: false, view: this.app.currentView, pending: [] };
    this.gesture = g;
    const panning = e.button === 2 || e.button === 1 || e.shiftKey;
    if (panning) { g.mode = 'pan'; return; }
    const light = this.lightAt(p);
    if (light >= 0) {
      g.mode = 'light';
      g.index = light;
      this.app.select({ kind: 'light', index: light });
      return;
    }
    const sel = this.app.selection;
    if (sel && sel.kind === 'object') {
      // dragging starts on the selected object: move it; elsewhere: orbit
      g.mode = 'pending';
      this.app.pick(p[0], p[1]).then((hit) => {
        if (this.gesture !== g) return;
        if (hit && hit[3] === sel.index && this.app.doc.objects[sel.index].type !== 'plane') {
          g.mode = 'object';
          g.index = sel.index;
          const f = frame(g.view, ...this.size());
          g.depth = dot(sub([hit[0], hit[1], hit[2]], g.view.position), f.forward);
        } else {
          g.mode = 'orbit';
        }
        const moves = g.pending;
        g.pending = [];
        for (const m of moves) this.apply(g, m);
      });
    } else {
      g.mode = 'orbit';
    }
  }

  move(e) {
    if (!this.pointers.has(e.pointerId)) return;
    const p = this.pos(e);
    this.pointers.set(e.pointerId, p);
    const g = this.gesture;
    if (!g) return;
    if (g.mode === 'pinch') {
      if (this.pointers.size < 2) return;
      this.app.setView(pinchView(g.view, ...this.size(), g.pinch, pinchOf(...this.pointers.values())));
      return;
    }
    if (!g.moved && Math.hypot(p[0] - g.start[0], p[1] - g.start[1]) < CLICK_PX) return;
    g.moved = true;
    this.canvas.classList.add('dragging');
    if (g.mode === 'pending') g.pending.push(p);
    else this.apply(g, p);
  }

  apply(g, p) {
    const [w, h] = this.size();
    const dx = p[0] - g.start[0], dy = p[1] - g.start[1];
    if (g.mode === 'orbit') {
      this.app.setView(dragOrbit(g.view, w, h, dx, dy));
    } else if (g.mode === 'pan') {
      this.app.setView(pan(g.view, w, h, dx, dy));
    } else if (g.mode === 'object' || g.mode === 'light') {
      const step = [p[0] - g.last[0], p[1] - g.last[1]];
      g.last = p;
      const v = this.app.currentView;
      if (g.mode === 'object') {
        const d = dragDelta(v, w, h, g.depth, step[0], step[1]);
        this.app.edit((doc) => translateObject(doc.objects[g.index], d));
      } else {
        const l = this.app.doc.lights[g.index];
        const a = lightAnchor(l);
        if (!a) return;
        const z = Math.max(0.1, dot(sub(a, v.position), frame(v, w, h).forward));
        const d = dragDelta(v, w, h, z, step[0], step[1]);
        this.app.edit((doc) => translateLight(doc.lights[g.index], d));
      }
    }
  }

  up(e, cancelled = false) {
    if (!this.pointers.has(e.pointerId)) return;
    this.pointers.delete(e.pointerId);
    const g = this.gesture;
    if (this.pointers.size > 0) {
      // one finger of a pinch left: go on orbiting from here
      if (g && g.mode === 'pinch') {
        const p = [...this.pointers.values()][0];
        this.gesture = { mode: 'orbit', start: p, last: p, moved: true, view: this.app.currentView, pending: [] };
      }
      return;
    }
    this.gesture = null;
    this.canvas.classList.remove('dragging');
    if (!g || cancelled) return;
    if (!g.moved && (g.mode === 'orbit' || g.mode === 'pending')) this.click(g.start);
  }

  async click(p) {
    if (this.inspector && this.inspector.enabled) {
      await this.inspector.inspect(p);
      return;
    }
    const hit = await this.app.pick(p[0], p[1]);
    this.app.select(hit ? { kind: 'object', index: hit[3] } : null);
  }

  wheel(e) {
    if (!this.app.currentView) return;
    e.preventDefault();
    const sel = this.app.selection;
    const f = wheelFactor(e.deltaY);
    if (e.shiftKey && sel && sel.kind === 'object') {
      this.app.edit((doc) => resizeObject(doc.objects[sel.index], 1 / f));
      return;
    }
    this.app.setView(dolly(this.app.currentView, f));
  }

  key(e) {
    const t = e.target;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA')) return;
    const sel = this.app.selection;
    if ((e.key === 'Delete' || e.key === 'Backspace') && sel) {
      this.app.deleteSelection();
    } else if ((e.key === '+' || e.key === '=') && sel && sel.kind === 'object') {
      this.app.edit((doc) => resizeObject(doc.objects[sel.index], 1.1));
    } else if (e.key === '-' && sel && sel.kind === 'object') {
      this.app.edit((doc) => resizeObject(doc.objects[sel.index], 1 / 1.1));
    } else if (e.key === 'r' || e.key === 'R') {
      this.app.resetView();
    } else if (e.key === 'Escape') {
      this.app.select(null);
    } else {
      return;
    }
    e.preventDefault();
  }

  /** Draws the overlay at the next animation frame, once however often it is asked for: its
   * size and place read the layout, which drawn at once after a change of the page would
   * be laid out again for it, and then again for the frame. */
  drawSoon() {
    if (this.drawFrame) return;
    this.drawFrame = requestAnimationFrame(() => {
      this.drawFrame = 0;
      this.draw();
    });
  }

  /** Lights as small suns, the selection as a ring or a box outline. */
  draw() {
    const o = this.overlay, c = this.canvas;
    // the canvas's place and size, all read before anything is written: a read after a write
    // lays the page out again
    const left = c.offsetLeft, top = c.offsetTop, cw = c.offsetWidth, ch = c.offsetHeight;
    const shown = c.getBoundingClientRect().width;
    if (o.width !== c.width || o.height !== c.height) { o.width = c.width; o.height = c.height; }
    o.style.left = `${left}px`;
    o.style.top = `${top}px`;
    o.style.width = `${cw}px`;
    o.style.height = `${ch}px`;
    const ctx = o.getContext('2d');
    ctx.clearRect(0, 0, o.width, o.height);
    const { app } = this;
    const v = app.currentView;
    if (!v || !app.doc) return;
    const [w, h] = this.size();
    const px = w / (shown || w);
    const sel = app.selection;
    if (this.inspector) this.inspector.draw(ctx, px);
    ctx.lineWidth = 1.5 * px;
    (app.doc.lights || []).forEach((l, i) => {
      const a = lightAnchor(l);
      const q = a && project(v, w, h, a);
      if (!q) return;
      const on = sel && sel.kind === 'light' && sel.index === i;
      ctx.strokeStyle = on ? '#f0a33a' : '#ffe9a8';
      ctx.fillStyle = on ? '#f0a33acc' : '#ffe9a866';
      const r = 5 * px;
      ctx.beginPath(); ctx.arc(q[0], q[1], r, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      for (let k = 0; k < 8; k++) {
        const an = (k * Math.PI) / 4;
        ctx.beginPath();
        ctx.moveTo(q[0] + Math.cos(an) * r * 1.5, q[1] + Math.sin(an) * r * 1.5);
        ctx.lineTo(q[0] + Math.cos(an) * r * 2.2, q[1] + Math.sin(an) * r * 2.2);
        ctx.stroke();
      }
    });
    if (!sel || sel.kind !== 'object') return;
    const obj = (app.doc.objects || [])[sel.index];
    if (!obj) return;
    ctx.strokeStyle = '#f0a33a';
    ctx.setLineDash([5 * px, 4 * px]);
    if (obj.type === 'box' && !obj.transform) {
      const [a, b] = [obj.min, obj.max];
      const corners = [];
      for (let k = 0; k < 8; k++) corners.push([k & 1 ? b[0] : a[0], k & 2 ? b[1] : a[1], k & 4 ? b[2] : a[2]]);
      const q = projectAll(v, w, h, corners);
      if (q.every(Boolean)) {
        for (const [i, j] of [[0, 1], [2, 3], [4, 5], [6, 7], [0, 2], [1, 3], [4, 6], [5, 7], [0, 4], [1, 5], [2, 6], [3, 7]]) {
          ctx.beginPath(); ctx.moveTo(q[i][0], q[i][1]); ctx.lineTo(q[j][0], q[j][1]); ctx.stroke();
        }
        return;
      }
    }
    const a = objectAnchor(obj);
    const q = a && project(v, w, h, a);
    if (!q) return;
    let r = 10 * px;
    if ((obj.type === 'sphere' || obj.type === 'disc') && obj.radius && !obj.transform) {
      // the radius in pixels at the centre's depth
      r = Math.max(r, obj.radius / pixelSize(v, w, h, q[2]) + 3 * px);
    }
    ctx.beginPath(); ctx.arc(q[0], q[1], r, 0, 2 * Math.PI); ctx.stroke();
  }
}

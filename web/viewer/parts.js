// Parts you can press on <sahne-viewer>: a click or tap that is not a drag fires `part-click`
// with the glTF part under the pointer, moving the pointer fires `part-hover` when that part
// changes, and with `highlight-parts` the hovered part is tinted. The answers come from one
// worker (worker.js `partPick`, `partIds`): a ray through the pointer, and an id buffer (the
// part under every pixel of a small image of the view, once per view) that the tint is drawn
// from. Neither restarts the render.

import { viewToArray } from '../js/camera.js';

// A press that moves less than this (CSS pixels) is a click, not a drag.
const CLICK_SLOP = 5;
// part-hover asks at most this often (ms) while the pointer moves.
const HOVER_MS = 50;
// After a camera move, the id buffer waits this long (ms) for the camera to rest.
const REST_MS = 150;
// The id buffer is at most this many pixels wide (the view's film scaled down).
const IDS_WIDTH = 320;
// The tint over the hovered part: sRGB 8-bit RGBA.
const TINT = [255, 176, 0, 110];

export const PARTS_STYLE = `
.highlight { position: absolute; inset: 0; width: 100%; height: 100%; pointer-events: none; }`;

export class Parts {
  /** Parts of `viewer` (a SahneViewer: pool, sceneId, view, size(), dragging), whose picture
   * is `canvas`; the tint canvas goes into `root` (its shadow root). */
  constructor(viewer, canvas, root) {
    this.viewer = viewer;
    this.canvas = canvas;
    this.overlay = document.createElement('canvas');
    this.overlay.className = 'highlight';
    this.overlay.setAttribute('part', 'highlight');
    this.overlay.hidden = true;
    canvas.after(this.overlay);
    this.press = null; // { id, x, y, moved }
    this.hovered = null; // the part index under the pointer, or null
    this.hoverGen = 0;
    this.ids = null; // { key, width, height, ids }
    this.idsWanted = null; // a promise of the id buffer for a key
    canvas.addEventListener('pointerdown', (e) => this.down(e));
    canvas.addEventListener('pointermove', (e) => this.move(e));
    canvas.addEventListener('pointerup', (e) => this.up(e));
    canvas.addEventListener('pointercancel', () => { this.press = null; });
    canvas.addEventListener('pointerleave', () => this.leave());
    viewer.addEventListener('camera-change', () => this.cameraMoved());
    new MutationObserver(() => this.drawTint()).observe(viewer, { attributes: true, attributeFilter: ['highlight-parts'] });
  }

  /** The film the view is traced at and the film point of client position (x, y). */
  filmPoint(clientX, clientY) {
    const [w, h] = this.viewer.size();
    const r = this.canvas.getBoundingClientRect();
    if (!(r.width > 0 && r.height > 0)) return null;
    return { w, h, x: ((clientX - r.left) * w) / r.width, y: ((clientY - r.top) * h) / r.height };
  }

  /** The key of what the picture shows now: the studio and the view (null before a model). */
  key() {
    const v = this.viewer;
    if (!v.sceneId || !v.view || !v.pool) return null;
    return `${v.sceneId}|${viewToArray(v.view).join(',')}|${v.size().join('x')}`;
  }

  /** The part under client position (x, y): wasm `pickPart`'s object, or null on the
   * background, the floor or before a model shows. */
  async pickAt(clientX, clientY) {
    const v = this.viewer;
    const f = this.filmPoint(clientX, clientY);
    if (!f || !v.sceneId || !v.view || !v.pool) return null;
    return v.pool.pickPart(v.sceneId, viewToArray(v.view), f.w, f.h, f.x, f.y);
  }

  down(e) {
    if (e.button !== 0 || this.press) {
      // a second finger: a pinch, not a tap
      if (this.press) this.press.moved = true;
      return;
    }
    this.press = { id: e.pointerId, x: e.clientX, y: e.clientY, moved: false };
  }

  move(e) {
    const p = this.press;
    if (p && p.id === e.pointerId && Math.hypot(e.clientX - p.x, e.clientY - p.y) > CLICK_SLOP) p.moved = true;
    // no hover while a button is down (a drag orbits)
    if (e.buttons || this.viewer.dragging) return;
    this.hoverAt = [e.clientX, e.clientY];
    if (this.hoverTimer) return;
    this.hoverTimer = setTimeout(() => {
      this.hoverTimer = null;
      if (this.hoverAt) this.hover(...this.hoverAt);
    }, HOVER_MS);
  }

  async up(e) {
    const p = this.press;
    if (!p || p.id !== e.pointerId) return;
    this.press = null;
    if (p.moved || Math.hypot(e.clientX - p.x, e.clientY - p.y) > CLICK_SLOP) return;
    const hit = await this.pickAt(e.clientX, e.clientY);
    // as model-viewer: nothing fires on the background
    if (!hit) return;
    this.viewer.dispatchEvent(new CustomEvent('part-click', { detail: { ...hit, clientX: e.clientX, clientY: e.clientY },
      bubbles: true, composed: true }));
  }

  leave() {
    this.hoverAt = null;
    this.hoverGen++;
    this.setHovered(null, null);
  }

  async hover(clientX, clientY) {
    const gen = ++this.hoverGen;
    const hit = await this.pickAt(clientX, clientY);
    if (gen !== this.hoverGen) return; // a later move (or leave) answers
    this.setHovered(hit ? hit.part : null, hit && { ...hit, clientX, clientY });
  }

  /** Part `part` is under the pointer now (`detail`: its pick): part-hover when it changed. */
  setHovered(part, detail) {
    if (part === this.hovered) return;
    this.hovered = part;
    this.viewer.dispatchEvent(new CustomEvent('part-hover', { detail, bubbles: true, composed: true }));
    this.drawTint();
  }

  cameraMoved() {
    // the tint is of the view before: drawn again once the camera rests
    this.overlay.hidden = true;
    clearTimeout(this.restTimer);
    this.restTimer = setTimeout(() => {
      // another part may lie under a pointer that stayed where it was
      if (this.hoverAt) this.hover(...this.hoverAt);
      this.drawTint();
    }, REST_MS);
  }

  /** The id buffer of the view now, from one worker once per view. */
  idBuffer() {
    const key = this.key();
    if (!key) return Promise.resolve(null);
    if (this.ids && this.ids.key === key) return Promise.resolve(this.ids);
    if (this.idsWanted && this.idsWanted.key === key) return this.idsWanted.promise;
    const v = this.viewer;
    const [w, h] = v.size();
    const s = Math.max(1, Math.ceil(w / IDS_WIDTH));
    const [iw, ih] = [Math.max(1, Math.round(w / s)), Math.max(1, Math.round(h / s))];
    const promise = v.pool.partIds(v.sceneId, viewToArray(v.view), w, h, iw, ih).then((r) => {
      if (r && r.ids) this.ids = { key, ...r };
      // a failed answer (the studio replaced meanwhile) is asked again next time
      else if (this.idsWanted && this.idsWanted.key === key) this.idsWanted = null;
      return this.ids && this.ids.key === key ? this.ids : null;
    });
    this.idsWanted = { key, promise };
    return promise;
  }

  /** Tints the hovered part's pixels (with `highlight-parts`), from the id buffer of the
   * view now; hides the tint while the view has none. */
  async drawTint() {
    const part = this.hovered;
    if (!this.viewer.hasAttribute('highlight-parts') || part === null) {
      this.overlay.hidden = true;
      return;
    }
    const key = this.key();
    const ids = await this.idBuffer();
    // the camera moved or another part is hovered meanwhile: that call draws
    if (!ids || ids.key !== key || this.key() !== key || this.hovered !== part) return;
    const c = this.overlay;
    if (c.width !== ids.width || c.height !== ids.height) [c.width, c.height] = [ids.width, ids.height];
    const ctx = c.getContext('2d');
    const img = ctx.createImageData(ids.width, ids.height);
    for (let i = 0; i < ids.ids.length; i++) {
      if (ids.ids[i] === part) img.data.set(TINT, 4 * i);
    }
    ctx.putImageData(img, 0, 0);
    c.hidden = false;
  }
}

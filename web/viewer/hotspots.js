// Hotspots on <sahne-viewer>, as model-viewer's: children `<button slot="hotspot-NAME"
// data-position="x y z" data-normal="x y z">` are placed over the model where their position
// projects with the current camera (following every camera move), and carry `data-visible` while
// the camera sees the point: a real ray from the camera to it hits nothing first and the normal
// faces the camera (worker.js `visible`), asked once the camera rests and a few times a second
// while it moves. Also model-viewer's positionAndNormalFromPoint and surfaceFromPoint.

import { projectAll, viewToArray } from '../js/camera.js';
import { parsePosition, positionText } from './hotspot-position.js';

// While the camera moves, visibility is asked at most this often (ms); and once it rests.
const VISIBLE_MS = 200;
const REST_MS = 100;

export const HOTSPOT_STYLE = `
.hotspots { position: absolute; inset: 0; pointer-events: none; overflow: hidden; }
.hotspot { position: absolute; left: 0; top: 0; display: flex; pointer-events: auto; transition: opacity 0.3s; }
.hotspot.hide { opacity: 0; pointer-events: none; }
.hotspot.off { display: none; }`;

export class Hotspots {
  /** Hotspots of `viewer` (a SahneViewer), whose picture is `canvas`; their slots go into a
   * layer added to `root` (its shadow root). */
  constructor(viewer, canvas, root) {
    this.viewer = viewer;
    this.canvas = canvas;
    this.layer = document.createElement('div');
    this.layer.className = 'hotspots';
    this.layer.setAttribute('part', 'hotspots');
    root.append(this.layer);
    this.spots = new Map(); // slot name -> { el, wrap, position, normal }
    this.askedAt = 0;
    this.visibleGen = 0;
    new MutationObserver(() => this.scan()).observe(viewer, { childList: true });
    // each hotspot's own attributes
    this.childObserver = new MutationObserver(() => this.scan());
    viewer.addEventListener('camera-change', () => this.cameraMoved());
    new ResizeObserver(() => this.cameraMoved()).observe(viewer);
    this.scan();
  }

  /** Finds the hotspot children again: a slot for each new one, none for those gone. */
  scan() {
    const seen = new Set();
    this.childObserver.disconnect();
    for (const el of this.viewer.children) {
      const name = el.getAttribute('slot') || '';
      if (!name.startsWith('hotspot')) continue;
      this.childObserver.observe(el, { attributes: true, attributeFilter: ['slot', 'data-position', 'data-normal'] });
      seen.add(name);
      let s = this.spots.get(name);
      if (!s) {
        const wrap = document.createElement('div');
        wrap.className = 'hotspot hide';
        const slot = document.createElement('slot');
        slot.name = name;
        wrap.append(slot);
        this.layer.append(wrap);
        s = { wrap };
        this.spots.set(name, s);
      }
      s.el = el;
      const pos = el.getAttribute('data-position');
      const nrm = el.getAttribute('data-normal');
      if (pos !== s.posText) {
        s.posText = pos;
        s.position = parsePosition(pos);
        if (!s.position) console.warn(`<sahne-viewer>: hotspot ${name}: data-position "${pos}" is not "x y z" (numbers, m, cm or mm)`);
      }
      if (nrm !== s.nrmText) {
        s.nrmText = nrm;
        s.normal = nrm === null ? null : parsePosition(nrm);
        if (nrm !== null && !s.normal) console.warn(`<sahne-viewer>: hotspot ${name}: data-normal "${nrm}" is not "x y z"`);
      }
    }
    for (const [name, s] of this.spots) {
      if (!seen.has(name)) {
        s.wrap.remove();
        this.spots.delete(name);
      }
    }
    this.place();
    this.askVisible();
  }

  /** model-viewer's updateHotspot: moves hotspot `name` to `position` and `normal` (strings
   * as data-position, [x, y, z] or {x, y, z} metres; either may be left out). */
  update({ name, position, normal }) {
    const s = this.spots.get(name);
    if (!s) return;
    if (position !== undefined) s.el.setAttribute('data-position', positionText(position));
    if (normal !== undefined) s.el.setAttribute('data-normal', positionText(normal));
    this.scan();
  }

  cameraMoved() {
    this.place();
    // while moving, a few times a second; once it rests, once more
    clearTimeout(this.restTimer);
    this.restTimer = setTimeout(() => this.askVisible(), REST_MS);
    if (performance.now() - this.askedAt >= VISIBLE_MS) this.askVisible();
  }

  /** Places every hotspot where its position projects with the view now. */
  place() {
    const v = this.viewer.view;
    const list = [...this.spots.values()];
    if (!list.length) return;
    const [w, h] = this.viewer.size();
    const r = this.canvas.getBoundingClientRect();
    const host = this.layer.getBoundingClientRect();
    const ps = v ? projectAll(v, w, h, list.map((s) => s.position || [0, 0, 0])) : list.map(() => null);
    list.forEach((s, i) => {
      const q = s.position && ps[i];
      s.wrap.classList.toggle('off', !q);
      if (!q) return;
      const x = r.left - host.left + (q[0] * r.width) / w;
      const y = r.top - host.top + (q[1] * r.height) / h;
      // the hotspot's centre on the point, as model-viewer's
      s.wrap.style.transform = `translate(${x}px, ${y}px) translate(-50%, -50%)`;
    });
  }

  /** Asks one worker which hotspots the camera sees, and marks them (data-visible). */
  async askVisible() {
    const v = this.viewer;
    const list = [...this.spots.entries()].filter(([, s]) => s.position);
    if (!list.length || !v.sceneId || !v.view || !v.pool) return;
    this.askedAt = performance.now();
    const gen = ++this.visibleGen;
    const [w, h] = v.size();
    const points = list.flatMap(([, s]) => [...s.position, ...(s.normal || [0, 0, 0])]);
    const seen = await v.pool.pointsVisible(v.sceneId, viewToArray(v.view), w, h, points);
    if (gen !== this.visibleGen || !seen) return;
    list.forEach(([name, s], i) => {
      if (this.spots.get(name) !== s) return;
      const on = seen[i] === 1;
      s.el.toggleAttribute('data-visible', on);
      s.wrap.classList.toggle('hide', !on);
    });
    v.dispatchEvent(new CustomEvent('hotspots-visible', { detail: { names: list.filter((_, i) => seen[i] === 1).map(([n]) => n) } }));
  }

  /** model-viewer's positionAndNormalFromPoint answer for pick `hit` (parts.js `pickAt`):
   * `{ position, normal, uv }` ({x, y, z} model space, metres; the shading normal facing the
   * camera; TEXCOORD_0 {u, v} or null), or null for no hit. */
  static surfaceOf(hit) {
    if (!hit) return null;
    const xyz = (a) => ({ x: a[0], y: a[1], z: a[2] });
    return { position: xyz(hit.position), normal: xyz(hit.normal), uv: hit.uv ? { u: hit.uv[0], v: hit.uv[1] } : null };
  }
}

// Inspect mode: click a pixel to see the ray tree the Whitted integrator traced for it, drawn
// over the picture (each ray projected with the camera, coloured by kind) and as a tree of
// nodes with each one's contribution (weight x colour). Hovering a node highlights its ray.

import { el } from './inspector.js';
import { encode } from './srgb.js';
import { viewToArray } from './camera.js';

/** Line colours of the ray kinds (the overlay and the legend). */
export const KIND_COLORS = {
  primary: '#ffffff',
  shadow: '#ffd84a',
  reflected: '#4aa3ff',
  refracted: '#4ade80',
  total_internal_reflection: '#e879f9',
};

const KIND_NAMES = {
  primary: 'primary', shadow: 'shadow', reflected: 'reflected', refracted: 'refracted',
  total_internal_reflection: 'total internal reflection',
};

const srgb8 = (c) => c.map(encode);
const css = (c) => `rgb(${srgb8(c).join(',')})`;
const mul = (a, b) => a.map((v, i) => Math.fround(v * b[i]));
const num = (x, d = 3) => (Number.isFinite(x) ? x.toFixed(d) : '–');
const triple = (c, d = 3) => `(${c.map((v) => num(v, d)).join(', ')})`;

/** Every node of a tree, depth first, with a path id (`0`, `0.1`, `0.1.0`, ...). */
export function walk(node, f, id = '0', parent = null) {
  f(node, id, parent);
  node.children.forEach((c, i) => walk(c, f, `${id}.${i}`, node));
}

export class RayInspector {
  constructor(app, pool, panel) {
    this.app = app;
    this.pool = pool;
    this.panel = panel;
    this.enabled = false;
    this.tree = null; // { pixel: [x, y], sample, samples, root }
    this.highlight = null; // path id of the hovered node
    this.onDraw = () => {};
    this.seq = 0;
  }

  setEnabled(on) {
    this.enabled = on;
    this.panel.hidden = !on;
    document.body.classList.toggle('inspecting', on);
    if (!on) this.clear();
    else if (!this.tree) this.showHint();
  }

  clear() {
    this.tree = null;
    this.highlight = null;
    this.panel.dataset.state = 'empty';
    this.showHint();
    this.onDraw();
  }

  showHint() {
    const path = this.app.committed && this.app.committed.integrator === 'path';
    this.panel.dataset.integrator = path ? 'path' : 'whitted';
    this.panel.replaceChildren(el('p', { class: 'muted' }, path
      ? 'This scene is path traced: the ray inspector shows the Whitted integrator\'s ray trees only. Set render → integrator to whitted to inspect its rays.'
      : 'Click a pixel of the picture to see the rays traced for it.'));
  }

  /** Traces and shows the tree of the pixel under canvas position `p` (sample `sample`). */
  async inspect(p, sample = 0) {
    const { app } = this;
    if (!app.committed) return null;
    const x = Math.floor(p[0]), y = Math.floor(p[1]);
    const w = app.dims.width, h = app.dims.height;
    if (x < 0 || y < 0 || x >= w || y >= h) return null;
    const seq = ++this.seq;
    this.panel.dataset.state = 'tracing';
    const r = await this.pool.rayTree(app.renderId, app.view ? viewToArray(app.view) : null, x, y, sample);
    if (seq !== this.seq) return null;
    if (!r || r.error) {
      this.panel.dataset.state = 'error';
      this.panel.replaceChildren(el('p', { class: 'muted' }, r ? r.error : 'no tree'));
      return null;
    }
    this.tree = { pixel: [x, y], sample, samples: app.dims.samples, root: r.tree };
    this.highlight = null;
    this.showTree();
    this.onDraw();
    return this.tree;
  }

  showTree() {
    const t = this.tree;
    const root = t.root;
    let count = 0;
    walk(root, () => { count++; });
    const legend = el('div', { class: 'ray-legend' }, ...Object.entries(KIND_COLORS).map(([k, c]) =>
      el('span', {}, el('i', { style: `background:${c}` }), KIND_NAMES[k])));
    const head = el('div', { class: 'ray-head' },
      el('b', {}, `Pixel (${t.pixel[0]}, ${t.pixel[1]})`),
      ` · sample ${t.sample + 1} of ${t.samples} · ${count} rays · colour `,
      el('span', { class: 'swatch', style: `background:${css(root.color)}` }),
      ` ${triple(root.color)} = sRGB ${srgb8(root.color).join(', ')} · right: each ray's contribution to its parent (weight × colour)`);
    const ul = el('ul', { class: 'ray-tree' }, this.nodeItem(root, '0', null));
    this.panel.replaceChildren(head, legend, ul);
    this.panel.dataset.state = 'ready';
    this.panel.dataset.pixel = t.pixel.join(',');
    this.panel.dataset.rootSrgb = srgb8(root.color).join(',');
  }

  nodeItem(n, id, parent) {
    const contribution = parent ? mul(n.color, n.weight) : n.color;
    let what;
    if (n.kind === 'shadow' && n.shadow) {
      const s = n.shadow;
      const state = s.blocked ? `blocked by ${s.blocked_by || 'an object'}`
        : s.transmittance < 1 ? `through ${n.hit ? n.hit.name : 'glass'}, S = ${num(s.transmittance)}` : 'unblocked';
      what = `to light ${s.light}${s.sample ? ` (sample ${s.sample})` : ''}: ${state}`;
    } else if (n.hit) {
      what = `hit ${n.hit.name} at t = ${num(n.hit.t)}${n.hit.inside ? ' (from inside)' : ''}`;
    } else {
      what = 'missed: background';
    }
    const weight = parent ? ` × ${n.kind === 'shadow' ? 'S' : n.kind === 'reflected' ? 'k_r' : 'k_t'} ${num(n.weight[0], 2)}` : '';
    const row = el('div', {
      class: 'ray-node', 'data-kind': n.kind, 'data-id': id, 'data-depth': n.depth,
      'data-srgb': srgb8(contribution).join(','),
      title: `colour ${triple(n.color, 4)}, weight ${triple(n.weight, 4)}, own part ${triple(n.local, 4)}`,
      onmouseenter: () => { this.highlight = id; row.classList.add('hover'); this.onDraw(); },
      onmouseleave: () => { if (this.highlight === id) this.highlight = null; row.classList.remove('hover'); this.onDraw(); },
    },
    el('i', { class: 'kind', style: `background:${KIND_COLORS[n.kind] || '#999'}` }),
    el('span', { class: 'swatch', style: `background:${css(contribution)}` }),
    el('span', { class: 'ray-kind' }, `${KIND_NAMES[n.kind] || n.kind}`),
    el('span', { class: 'muted' }, ` d${n.depth}${weight} · ${what}${n.kind !== 'shadow' && n.local.some((v) => v > 0)
      ? ` · own ${n.hit ? 'ambient + emission' : 'background'} ${triple(n.local)}` : ''}`),
    el('span', { class: 'ray-contrib' }, parent ? `+ ${triple(contribution)}` : `= ${triple(contribution)}`));
    const li = el('li', {}, row);
    if (n.children.length) {
      li.append(el('ul', {}, ...n.children.map((c, i) => this.nodeItem(c, `${id}.${i}`, n))));
    }
    return li;
  }

  /** Draws the rays on the overlay's context (pixel units of the image; `px`: one CSS pixel). */
  draw(ctx, px) {
    const t = this.tree;
    if (!this.enabled || !t) return;
    const segs = [];
    walk(t.root, (n, id) => { if (n.seg) segs.push([n, id]); });
    ctx.save();
    ctx.lineCap = 'round';
    // under each line a dark halo so it reads on any picture
    for (const pass of ['halo', 'line']) {
      for (const [n, id] of segs) {
        const on = this.highlight === id;
        const dim = this.highlight && !on;
        const [x0, y0, x1, y1] = n.seg;
        ctx.beginPath();
        ctx.moveTo(x0, y0);
        ctx.lineTo(x1, y1);
        if (pass === 'halo') {
          ctx.strokeStyle = '#000a';
          ctx.lineWidth = (on ? 6 : 3.5) * px;
          ctx.setLineDash([]);
        } else {
          ctx.strokeStyle = KIND_COLORS[n.kind] || '#999';
          ctx.globalAlpha = dim ? 0.35 : 1;
          ctx.lineWidth = (on ? 3.5 : 1.6) * px;
          ctx.setLineDash(n.kind === 'shadow' && n.shadow && n.shadow.blocked ? [4 * px, 3 * px] : []);
        }
        ctx.stroke();
        ctx.globalAlpha = 1;
        if (pass === 'line' && n.hit && n.kind !== 'shadow') {
          ctx.fillStyle = KIND_COLORS[n.kind] || '#999';
          ctx.beginPath(); ctx.arc(x1, y1, (on ? 4 : 2.5) * px, 0, 2 * Math.PI); ctx.fill();
        }
      }
    }
    // the pixel itself
    const [x, y] = t.pixel;
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 1.5 * px;
    ctx.strokeRect(x - 3 * px, y - 3 * px, 1 + 6 * px, 1 + 6 * px);
    ctx.restore();
  }
}

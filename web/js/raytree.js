// Inspect mode: click a pixel to see the ray tree the Whitted integrator traced for it, drawn
// over the picture (each ray projected with the camera, coloured by kind) and as a tree of
// nodes with each one's contribution (weight x colour). Hovering a node highlights its ray.
// In a path traced scene it shows the path the path tracer sampled for the pixel instead (the
// film's own sample): each vertex with its light sample and BSDF sample, their MIS weights
// and what each brought back, and the path's segments over the picture.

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

/** Line colours of a sampled path's segments (the overlay and the legend). */
export const PATH_COLORS = {
  camera: '#ffffff',
  light: '#ffd84a',
  reflection: '#4aa3ff',
  transmission: '#4ade80',
  escape: '#e879f9',
};

const PATH_NAMES = {
  camera: 'camera ray', light: 'light sample', reflection: 'BSDF ray (reflection)',
  transmission: 'BSDF ray (transmission)', escape: 'last ray',
};

const END_TEXT = {
  environment: 'escaped to the environment',
  background: 'escaped to the background',
  light: 'met a light',
  unlit: 'an unlit surface',
  max_depth: 'max_depth reached: the last vertex gathered direct light',
  roulette: 'stopped by Russian roulette',
  absorbed: 'absorbed: no direction to go on in',
  pass_through_limit: 'too many partly covered surfaces crossed',
};

const LIGHT_TEXT = {
  no_sample: 'no sample', skipped: 'left to BSDF sampling', bsdf_zero: 'the BSDF is zero there',
  shadowed: 'shadowed', lit: 'lit',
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
      ? 'This scene is path traced: click a pixel of the picture to see a path the path tracer sampled for it, with its light and BSDF samples.'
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
    if (r.tree.integrator === 'path') this.showPath(); else this.showTree();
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

  /** The sampled path: a head with the pixel's sample, a legend, and one item per vertex with
   * its emission, light sample and BSDF sample, then the end; every `+` is a part of the
   * sample's radiance. */
  showPath() {
    const t = this.tree;
    const p = t.root;
    const vs = p.vertices;
    const x = t.pixel[0], y = t.pixel[1];
    const other = (d) => () => this.inspect([x + 0.5, y + 0.5], (t.sample + d + t.samples) % t.samples);
    const head = el('div', { class: 'ray-head' },
      el('b', {}, `Pixel (${x}, ${y})`),
      ` · sample ${t.sample + 1} of ${t.samples} · a path of ${vs.length} vertex${vs.length === 1 ? '' : 'es'} · radiance `,
      el('span', { class: 'swatch', style: `background:${css(p.radiance)}` }),
      ` ${triple(p.radiance)} (linear, before exposure) · right: what each part adds (throughput × …)`,
      el('span', { class: 'path-samples' },
        el('button', { id: 'path-prev', title: 'the previous sample of this pixel', onclick: other(-1) }, '◀ sample'),
        el('button', { id: 'path-next', title: 'another sampled path of this pixel', onclick: other(1) }, 'next sample ▶')));
    const legend = el('div', { class: 'ray-legend' }, ...Object.entries(PATH_COLORS).map(([k, c]) =>
      el('span', {}, el('i', { style: `background:${c}` }), PATH_NAMES[k])));
    const part = (cls, id, kind, text, add) => {
      const row = el('div', {
        class: `path-part ${cls}`, 'data-id': id,
        onmouseenter: () => { this.highlight = id; row.classList.add('hover'); this.onDraw(); },
        onmouseleave: () => { if (this.highlight === id) this.highlight = null; row.classList.remove('hover'); this.onDraw(); },
      },
      el('i', { class: 'kind', style: `background:${PATH_COLORS[kind] || '#999'}` }),
      el('span', { class: 'muted' }, text));
      if (add) {
        row.dataset.srgb = srgb8(add).join(',');
        row.append(el('span', { class: 'swatch', style: `background:${css(add)}` }), el('span', { class: 'ray-contrib' }, `+ ${triple(add)}`));
      }
      return row;
    };
    const items = vs.map((v, i) => {
      const id = `v${i}`;
      const rows = [part('path-vertex', id, i === 0 ? 'camera' : vs[i - 1].bsdf && vs[i - 1].bsdf.transmitted ? 'transmission' : 'reflection',
        `${i + 1}. hit ${v.name} (depth ${v.depth})${v.front_face ? '' : ' from inside'} at ${triple(v.point, 2)} · throughput ${triple(v.throughput)}`)];
      rows[0].dataset.depth = v.depth;
      if (v.emission) {
        rows.push(part('path-emission', id, 'camera', `emission ${triple(v.emission.le)} × MIS ${num(v.emission.weight)}`, v.emission.contribution));
      }
      if (v.light) {
        const l = v.light;
        const pdfs = l.delta ? 'a delta light (no MIS)' : `pdf ${num(l.pdf)}, BSDF pdf ${num(l.bsdf_pdf)}, MIS ${num(l.weight)}`;
        const state = l.outcome === 'lit' && l.visibility < 1 ? `lit, visibility ${num(l.visibility)}` : LIGHT_TEXT[l.outcome] || l.outcome;
        const row = part('path-light', `${id}.light`, 'light',
          `light sample: ${l.name} (chosen with p ${num(l.pmf)}) · ${pdfs} · ${state} · Li ${triple(l.li)}`, l.contribution);
        row.dataset.mis = String(l.weight);
        row.dataset.outcome = l.outcome;
        rows.push(row);
      }
      if (v.bsdf) {
        const b = v.bsdf;
        rows.push(part('path-bsdf', `${id}.bsdf`, b.transmitted ? 'transmission' : 'reflection',
          `BSDF sample: ${b.lobe}, pdf ${b.delta ? `${num(b.pdf)} (delta lobe)` : num(b.pdf)} · f·cos/pdf ${triple(b.weight)}`));
      }
      if (v.roulette) {
        rows.push(part('path-roulette', id, 'escape', `Russian roulette: q = ${num(v.roulette.q)}, ${v.roulette.survived ? 'survived (throughput ÷ q)' : 'stopped'}`));
      }
      return el('li', { class: 'path-item' }, ...rows);
    });
    const e = p.end;
    const endRow = part('path-end', 'end', e.emission ? 'escape' : 'camera',
      `end: ${END_TEXT[e.reason] || e.reason}${e.emission ? ` · ${triple(e.emission.le)} × MIS ${num(e.emission.weight)}` : ''}`,
      e.emission ? e.emission.contribution : null);
    const sum = el('div', { class: 'path-sum' }, `= radiance ${triple(p.radiance)}`);
    this.panel.replaceChildren(head, legend, el('ol', { class: 'path-vertices' }, ...items), endRow, sum);
    this.panel.dataset.state = 'ready';
    this.panel.dataset.integrator = 'path';
    this.panel.dataset.pixel = t.pixel.join(',');
    this.panel.dataset.sample = String(t.sample);
    this.panel.dataset.end = e.reason;
  }

  /** The segments of the sampled path: `[seg, kind, ids, dashed]`, `ids` the rows of the list
   * that highlight it (a vertex: the ray that arrived there and its light sample). */
  pathSegments() {
    const p = this.tree.root;
    const out = [];
    const vs = p.vertices;
    if (p.seg) out.push([p.seg, 'camera', [vs.length ? 'v0' : 'end'], false]);
    vs.forEach((v, i) => {
      if (v.light && v.light.seg) out.push([v.light.seg, 'light', [`v${i}.light`, `v${i}`], v.light.outcome !== 'lit']);
      if (v.bsdf && v.bsdf.seg) out.push([v.bsdf.seg, v.bsdf.transmitted ? 'transmission' : 'reflection', [`v${i}.bsdf`, `v${i + 1}`], false]);
    });
    if (p.end.seg) out.push([p.end.seg, 'escape', ['end'], false]);
    return out;
  }

  /** The path's segments on the overlay (as `draw`): highlight by vertex or by part. */
  drawPath(ctx, px) {
    const segs = this.pathSegments();
    const h = this.highlight;
    ctx.save();
    ctx.lineCap = 'round';
    for (const pass of ['halo', 'line']) {
      for (const [[x0, y0, x1, y1], kind, ids, dashed] of segs) {
        const on = Boolean(h) && ids.includes(h);
        ctx.beginPath();
        ctx.moveTo(x0, y0);
        ctx.lineTo(x1, y1);
        if (pass === 'halo') {
          ctx.strokeStyle = '#000a';
          ctx.lineWidth = (on ? 6 : 3.5) * px;
          ctx.setLineDash([]);
        } else {
          ctx.strokeStyle = PATH_COLORS[kind] || '#999';
          ctx.globalAlpha = h && !on ? 0.35 : 1;
          ctx.lineWidth = (on ? 3.5 : 1.6) * px;
          ctx.setLineDash(dashed ? [4 * px, 3 * px] : []);
        }
        ctx.stroke();
        ctx.globalAlpha = 1;
        if (pass === 'line' && kind !== 'light' && kind !== 'escape') {
          ctx.fillStyle = PATH_COLORS[kind] || '#999';
          ctx.beginPath(); ctx.arc(x1, y1, (on ? 4 : 2.5) * px, 0, 2 * Math.PI); ctx.fill();
        }
      }
    }
    ctx.restore();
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
    if (t.root.integrator === 'path') {
      this.drawPath(ctx, px);
      this.drawPixel(ctx, px);
      return;
    }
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
    ctx.restore();
    this.drawPixel(ctx, px);
  }

  /** A square around the inspected pixel. */
  drawPixel(ctx, px) {
    const [x, y] = this.tree.pixel;
    ctx.save();
    ctx.strokeStyle = '#fff';
    ctx.lineWidth = 1.5 * px;
    ctx.strokeRect(x - 3 * px, y - 3 * px, 1 + 6 * px, 1 + 6 * px);
    ctx.restore();
  }
}

// The inspector: a form for the selected object, light, material, the render settings or the
// camera, built from the format's keys. Every input edits the document at once; the fields
// refresh in place when the document changes elsewhere (dragging in the image).

import {
  objectKeys, lightKeys, lightCommonKeys, materialKeys, materialModels, modelOf, environmentKeys,
  renderKeys, cameraKeys, textureKeys, textureTypes, numberTextureKeys, transformKeys, label, resizeObject,
} from './scene-doc.js';

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (v !== undefined && v !== null) e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

// ------------------------------------------------------------------------- colours ----

const srgbToLinear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
const linearToSrgb = (c) => {
  const x = Math.min(1, Math.max(0, c));
  return x <= 0.0031308 ? x * 12.92 : 1.055 * x ** (1 / 2.4) - 0.055;
};

/** A format colour (linear `[r, g, b]` or sRGB `"#rrggbb"`) as the `#rrggbb` a colour input shows. */
export function colorToHex(c) {
  if (typeof c === 'string' && /^#[0-9a-f]{6}$/i.test(c)) return c.toLowerCase();
  if (!Array.isArray(c)) return '#ffffff';
  return '#' + c.map((x) => Math.round(linearToSrgb(x) * 255).toString(16).padStart(2, '0')).join('');
}

export const hexToLinear = (h) => [1, 3, 5].map((i) => Math.round(srgbToLinear(parseInt(h.slice(i, i + 2), 16) / 255) * 1e4) / 1e4);

// -------------------------------------------------------------------------- fields ----

/**
 * One labelled input bound to `obj()[key]`. `kind` (the schema's, see scene-doc.js): 'num' |
 * 'pos' | 'int' | 'unit' (a number in [0, 1] with a slider) | 'bool' | 'vec3' | 'dir' | 'int2' |
 * 'color' | 'text' | an array of choices; any other kind (a table such as 'colors') is edited
 * as JSON text. `fallback` (the format's default; null for none) shows when the key is absent.
 */
function field(ctx, name, kind, obj, key, fallback) {
  const get = () => { const o = obj(); return o ? o[key] : undefined; };
  const set = (v) => ctx.edit(() => {
    const o = obj();
    if (!o) return;
    if (v === undefined) delete o[key]; else o[key] = v;
  });
  const inputs = el('span', { class: 'inputs' });
  const row = el('div', { class: 'field' }, el('label', { title: key }, name), inputs);
  let update;
  const numInput = (step, value, onChange, extra = {}) => {
    const i = el('input', { type: 'number', step, ...extra });
    i.value = value ?? '';
    i.addEventListener('input', () => {
      if (i.value.trim() === '') return onChange(undefined);
      const n = Number(i.value);
      if (Number.isFinite(n)) onChange(n);
    });
    return i;
  };
  if (Array.isArray(kind)) {
    const s = el('select', {}, ...kind.map((c) => el('option', { value: c }, c)));
    s.addEventListener('change', () => set(s.value));
    inputs.append(s);
    // a key without a default (an environment's `type`) shows no choice until it has one
    update = () => { s.value = get() ?? fallback ?? ''; };
  } else if (kind === 'vec3' || kind === 'dir' || kind === 'int2') {
    const n = kind === 'int2' ? 2 : 3;
    const boxes = [];
    const shown = () => (Array.isArray(get()) ? get() : Array.isArray(fallback) ? fallback : new Array(n).fill(0));
    for (let c = 0; c < n; c++) {
      const b = numInput(kind === 'int2' ? 1 : 0.1, null, (v) => {
        const cur = shown().slice();
        cur[c] = v ?? 0;
        set(cur);
      }, { 'aria-label': `${key} ${'xyz'[c]}` });
      boxes.push(b);
      inputs.append(b);
    }
    update = () => {
      const v = shown();
      boxes.forEach((b, c) => { if (document.activeElement !== b) b.value = v[c]; });
    };
  } else if (kind === 'color') {
    const c = el('input', { type: 'color', 'aria-label': key });
    const txt = el('input', { type: 'text', 'aria-label': `${key} value`, spellcheck: 'false' });
    c.addEventListener('input', () => set(c.value));
    txt.addEventListener('change', () => {
      const t = txt.value.trim();
      if (/^#[0-9a-f]{6}$/i.test(t)) return set(t);
      const parts = t.replace(/[[\]]/g, '').split(/[\s,]+/).filter(Boolean).map(Number);
      if (parts.length === 3 && parts.every(Number.isFinite)) set(parts);
    });
    inputs.append(c, txt);
    update = () => {
      const v = get() ?? fallback;
      c.value = colorToHex(v);
      if (document.activeElement !== txt) txt.value = Array.isArray(v) ? `[${v.join(', ')}]` : String(v ?? '');
    };
  } else if (kind === 'bool') {
    const b = el('input', { type: 'checkbox', 'aria-label': key });
    b.addEventListener('change', () => set(b.checked));
    inputs.append(b);
    update = () => { b.checked = Boolean(get() ?? fallback); };
  } else if (kind === 'text') {
    const t = el('input', { type: 'text', spellcheck: 'false' });
    t.addEventListener('change', () => set(t.value === '' ? undefined : t.value));
    inputs.append(t);
    update = () => { if (document.activeElement !== t) t.value = get() ?? ''; };
  } else if (!['num', 'pos', 'int', 'unit'].includes(kind)) {
    // a table (colours by name, ...): its JSON text; empty removes the key
    const t = el('input', { type: 'text', spellcheck: 'false', 'aria-label': key });
    t.addEventListener('change', () => {
      if (t.value.trim() === '') return set(undefined);
      try { set(JSON.parse(t.value)); } catch { t.setCustomValidity('not JSON'); t.reportValidity(); }
    });
    inputs.append(t);
    update = () => {
      t.setCustomValidity('');
      const v = get() ?? fallback;
      if (document.activeElement !== t) t.value = v == null ? '' : JSON.stringify(v);
    };
  } else {
    const unit = kind === 'unit';
    const step = kind === 'int' ? 1 : unit ? 0.05 : 0.1;
    const extra = kind === 'int' || kind === 'pos' || unit ? { min: 0 } : {};
    if (kind === 'unit') extra.max = 1;
    const b = numInput(step, null, (v) => set(v), { 'aria-label': key, ...extra });
    inputs.append(b);
    let range = null;
    if (unit) {
      range = el('input', { type: 'range', min: 0, max: 1, step: 0.01, 'aria-label': `${key} slider` });
      range.addEventListener('input', () => set(Number(range.value)));
      inputs.append(range);
    }
    update = () => {
      const v = get() ?? fallback;
      if (document.activeElement !== b) b.value = v ?? '';
      if (range) range.value = v ?? 0;
    };
  }
  row.dataset.key = key;
  update();
  ctx.updaters.push(update);
  return row;
}

function group(title, ...rows) {
  return el('div', { class: 'group' }, el('h3', {}, title), ...rows);
}

/** The colour key of a material (`color`, or `base_color` of a pbr one): a colour, or a
 * checker or image texture. */
function textureFields(ctx, mat, rebuild, key, colourDefault) {
  const cur = () => (mat() || {})[key];
  const kindOf = (c) => (c && typeof c === 'object' && !Array.isArray(c) ? c.type : 'colour');
  const s = el('select', { 'aria-label': key === 'color' ? 'colour kind' : `${key} kind` },
    ...['colour', ...textureTypes()].map((k) => el('option', { value: k }, k)));
  s.value = kindOf(cur());
  s.addEventListener('change', () => {
    ctx.edit(() => {
      const m = mat();
      if (s.value === 'colour') m[key] = [0.8, 0.8, 0.8];
      else if (s.value === 'checker') m[key] = { type: 'checker', even: [0.9, 0.9, 0.9], odd: [0.1, 0.1, 0.1], scale: 1 };
      else m[key] = { type: 'image', file: '', scale: [1, 1] };
    });
    rebuild();
  });
  const title = key === 'color' ? 'colour' : key.replace('_', ' ');
  const rows = [el('div', { class: 'field' }, el('label', {}, title), el('span', { class: 'inputs' }, s))];
  const tex = () => cur();
  const t = kindOf(cur());
  if (t === 'colour') {
    rows.push(field(ctx, '', 'color', mat, key, colourDefault));
    return rows;
  }
  // a checker's `scale` is the side of its cubes
  const title2 = (k) => (t === 'checker' && k === 'scale' ? 'cube side' : k.replace(/_/g, ' '));
  for (const [k, kind, d] of textureKeys(t)) rows.push(field(ctx, title2(k), kind, tex, k, d));
  return rows;
}

/** A Whitted material's colour, as the base colour of the pbr material it becomes. */
const pbrFrom = (m) => {
  const out = { model: 'pbr' };
  if (m.color !== undefined) out.base_color = m.color;
  if (m.emission !== undefined) out.emission = m.emission;
  return out;
};

/** An image channel standing for a number (`{ type = "image", file, channel, ... }`): its keys
 * but `type`. */
function numberTextureFields(ctx, mat, key) {
  const tex = () => (mat() || {})[key];
  const rows = [el('div', { class: 'field' }, el('label', { title: key }, key.replace(/_/g, ' ')),
    el('span', { class: 'inputs muted' }, 'image channel'))];
  for (const [k, kind, d] of numberTextureKeys()) if (k !== 'type') rows.push(field(ctx, k, kind, tex, k, d));
  return rows;
}

/** The material's model (whitted | pbr) and the keys of that model, in the format's order.
 * Switching the model keeps the colour (and emission) and drops the keys the other model does
 * not have. */
function materialFields(ctx, mat, rebuild) {
  const m = mat() || {};
  const model = modelOf(m);
  const s = el('select', { 'aria-label': 'material model' },
    ...materialModels().map((k) => el('option', { value: k }, k)));
  s.value = model;
  s.addEventListener('change', () => {
    ctx.edit(() => {
      const cur = mat();
      if (!cur) return;
      const next = s.value === 'pbr' ? pbrFrom(cur)
        : { color: cur.base_color ?? [0.8, 0.8, 0.8], ...(cur.emission ? { emission: cur.emission } : {}) };
      for (const k of Object.keys(cur)) delete cur[k];
      Object.assign(cur, next);
    });
    rebuild();
  });
  const rows = [el('div', { class: 'field', 'data-key': 'model' }, el('label', { title: 'model' }, 'model'),
    el('span', { class: 'inputs' }, s))];
  for (const [k, kind, d, entry] of materialKeys(m)) {
    const v = m[k];
    if (k === 'model') continue;
    if (kind === 'texture') rows.push(...textureFields(ctx, mat, rebuild, k, d));
    else if (entry.image && v && typeof v === 'object') rows.push(...numberTextureFields(ctx, mat, k));
    else rows.push(field(ctx, k.replace(/_/g, ' '), kind, mat, k, d));
  }
  return rows;
}

const SOURCES = ['file', 'color', 'type'];

/** The `[environment]`: none, the built-in studio, a colour or a file (.hdr/.exr), with its
 * intensity, rotation and visibility. `pickFile` (optional) opens a file picker for it. */
function environmentFields(ctx, doc, rebuild, pickFile) {
  const env = () => doc.environment;
  const e = env();
  const kindOf = (x) => (!x ? 'none' : x.file !== undefined ? 'file' : x.color !== undefined ? 'colour' : 'studio');
  const s = el('select', { 'aria-label': 'environment' },
    ...['none', 'studio', 'colour', 'file'].map((k) => el('option', { value: k }, k)));
  s.value = kindOf(e);
  s.addEventListener('change', () => {
    ctx.edit(() => {
      const keep = {};
      for (const k of ['intensity', 'rotate', 'visible']) if (doc.environment && doc.environment[k] !== undefined) keep[k] = doc.environment[k];
      if (s.value === 'none') delete doc.environment;
      else if (s.value === 'studio') doc.environment = { type: 'studio', ...keep };
      else if (s.value === 'colour') doc.environment = { color: [0.5, 0.5, 0.5], ...keep };
      else doc.environment = { file: (doc.environment && doc.environment.file) || '', ...keep };
    });
    rebuild();
  });
  const rows = [el('div', { class: 'field', 'data-key': 'environment' }, el('label', {}, 'light'), el('span', { class: 'inputs' }, s))];
  if (!e) return rows;
  if (e.file !== undefined) {
    rows.push(field(ctx, 'file', 'text', env, 'file', ''));
    if (pickFile) rows.push(el('div', { class: 'actions' }, el('button', { onclick: () => pickFile() }, 'Pick an .hdr/.exr…')));
  } else if (e.color !== undefined) rows.push(field(ctx, 'colour', 'color', env, 'color', null));
  // after the three sources (`file`, `color`, `type`, chosen above): intensity, rotation, ...
  for (const [k, kind, d] of environmentKeys()) {
    if (!SOURCES.includes(k)) rows.push(field(ctx, k, kind, env, k, d));
  }
  return rows;
}

// ----------------------------------------------------------------------- inspector ----

export class Inspector {
  constructor(app, root, title) {
    this.app = app;
    this.root = root;
    this.title = title;
    this.updaters = [];
  }

  edit(fn) {
    this.app.edit(() => fn());
  }

  refresh() {
    for (const u of this.updaters) u();
  }

  show() {
    const { app } = this;
    const sel = app.selection;
    const doc = app.doc;
    this.updaters = [];
    this.root.replaceChildren();
    const rebuild = () => this.show();
    if (!doc || !sel) {
      this.title.textContent = 'Nothing selected';
      this.root.append(el('p', { class: 'muted' }, 'Click an object in the image, or pick one on the left.'));
      return;
    }
    const ctx = this;
    if (sel.kind === 'object') {
      const o = () => doc.objects && doc.objects[sel.index];
      const obj = o();
      if (!obj) return;
      this.title.textContent = `${label(obj, sel.index)} (${obj.type})`;
      const geo = objectKeys(obj.type).filter(([, kind]) => kind !== 'vec3list' && kind !== 'vec2list')
        .map(([k, kind, d]) => field(ctx, k.replace(/_/g, ' '), kind, o, k, d));
      if (obj.type === 'triangle') {
        for (let i = 0; i < 3; i++) geo.push(field(ctx, `vertex ${i}`, 'vec3', () => o().vertices, i, [0, 0, 0]));
      }
      this.root.append(field(ctx, 'name', 'text', o, 'name', ''), ...geo);
      this.root.append(this.materialGroup(o, rebuild));
      this.root.append(this.transformGroup(o, rebuild));
      this.root.append(el('div', { class: 'actions' },
        el('button', { onclick: () => this.edit(() => resizeObject(o(), 1 / 1.1)), title: 'Smaller (−)' }, 'Smaller'),
        el('button', { onclick: () => this.edit(() => resizeObject(o(), 1.1)), title: 'Bigger (+)' }, 'Bigger'),
        el('button', { onclick: () => app.duplicateSelection() }, 'Duplicate'),
        el('button', { class: 'danger', onclick: () => app.deleteSelection() }, 'Delete')));
    } else if (sel.kind === 'light') {
      const l = () => doc.lights && doc.lights[sel.index];
      const light = l();
      if (!light) return;
      this.title.textContent = `${label(light, sel.index)} (${light.type} light)`;
      // the name first, then the type's own keys, then colour and intensity
      const common = lightCommonKeys();
      const rows = [...common.filter((k) => k[0] === 'name'), ...lightKeys(light.type),
        ...common.filter((k) => k[0] !== 'name')];
      for (const [k, kind, d] of rows) this.root.append(field(ctx, k.replace(/_/g, ' '), kind, l, k, d));
      this.root.append(el('div', { class: 'actions' },
        el('button', { onclick: () => app.duplicateSelection() }, 'Duplicate'),
        el('button', { class: 'danger', onclick: () => app.deleteSelection() }, 'Delete')));
    } else if (sel.kind === 'render') {
      this.title.textContent = 'Render settings';
      const r = () => { doc.render = doc.render || {}; return doc.render; };
      for (const [k, kind, d] of renderKeys()) this.root.append(field(ctx, k.replace('_', ' '), kind, r, k, d));
      this.root.append(group('Environment', ...environmentFields(ctx, doc, rebuild, this.pickEnvironment)));
    } else if (sel.kind === 'camera') {
      this.title.textContent = 'Camera';
      const c = () => { doc.camera = doc.camera || {}; return doc.camera; };
      for (const [k, kind, d] of cameraKeys()) this.root.append(field(ctx, k.replace('_', ' '), kind, c, k, d));
      this.root.append(el('div', { class: 'actions' },
        el('button', { onclick: () => { app.viewToCamera(); rebuild(); } }, 'Use the current view')));
    } else if (sel.kind === 'materials') {
      this.title.textContent = 'Materials';
      doc.materials = doc.materials || {};
      for (const name of Object.keys(doc.materials)) {
        const m = () => doc.materials[name];
        this.root.append(group(name, ...materialFields(ctx, m, rebuild)));
      }
      this.root.append(el('div', { class: 'actions' }, el('button', {
        onclick: () => {
          let i = 1;
          while (doc.materials[`material${i}`]) i++;
          this.edit(() => { doc.materials[`material${i}`] = { color: [0.8, 0.8, 0.8] }; });
          rebuild();
        },
      }, '+ New material')));
    }
  }

  materialGroup(o, rebuild) {
    const doc = this.app.doc;
    const names = Object.keys(doc.materials || {});
    const cur = o().material;
    const s = el('select', { 'aria-label': 'material' },
      el('option', { value: ':default' }, '(default white)'), el('option', { value: ':own' }, '(own material)'),
      ...names.map((n) => el('option', { value: n }, n)));
    s.value = cur === undefined ? ':default' : typeof cur === 'string' ? cur : ':own';
    s.addEventListener('change', () => {
      this.edit(() => {
        const obj = o();
        if (s.value === ':default') delete obj.material;
        else if (s.value === ':own') {
          const from = typeof obj.material === 'string' ? (doc.materials || {})[obj.material] : null;
          obj.material = from ? JSON.parse(JSON.stringify(from)) : { color: [0.8, 0.8, 0.8] };
        } else obj.material = s.value;
      });
      rebuild();
    });
    const rows = [el('div', { class: 'field' }, el('label', {}, 'material'), el('span', { class: 'inputs' }, s))];
    if (typeof cur === 'string') {
      const users = (doc.objects || []).filter((x) => x.material === cur).length;
      rows.push(el('p', { class: 'muted' }, `Named material, used by ${users} object${users === 1 ? '' : 's'}: changes apply to all.`));
      rows.push(...materialFields(this, () => (doc.materials || {})[cur], rebuild));
    } else if (cur && typeof cur === 'object') {
      rows.push(...materialFields(this, () => o().material, rebuild));
    }
    return group('Material', ...rows);
  }

  transformGroup(o, rebuild) {
    const t = () => o().transform;
    if (!o().transform) {
      return group('Transform', el('button', {
        onclick: () => { this.edit(() => { o().transform = { translate: [0, 0, 0] }; }); rebuild(); },
      }, 'Add a transform'));
    }
    // `scale`: one factor, or one per axis as the transform has it
    const rows = transformKeys().map(([k, kind, d]) => {
      if (kind !== 'scale') return field(this, k === 'rotate' ? 'rotate °' : k, kind, t, k, d);
      const perAxis = Array.isArray(t()[k]);
      return field(this, k, perAxis ? 'vec3' : 'num', t, k, perAxis ? [d, d, d] : d);
    });
    return group('Transform', ...rows,
      el('button', { onclick: () => { this.edit(() => { delete o().transform; }); rebuild(); } }, 'Remove the transform'));
  }
}

export { el };

// The inspector: a form for the selected object, light, material, the render settings or the
// camera, built from the format's keys. Every input edits the document at once; the fields
// refresh in place when the document changes elsewhere (dragging in the image).

import {
  OBJECT_KEYS, LIGHT_KEYS, LIGHT_COMMON, MATERIAL_KEYS, RENDER_KEYS, CAMERA_KEYS, label, resizeObject,
} from './scene-doc.js';

const UNIT = new Set(['ambient', 'diffuse', 'specular', 'reflection', 'transparency']);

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
 * One labelled input bound to `obj()[key]`. `kind`: 'num' | 'pos' | 'int' | 'vec3' | 'dir' |
 * 'int2' | 'color' | 'text' | an array of choices. `fallback` shows when the key is absent.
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
    update = () => { s.value = get() ?? fallback; };
  } else if (kind === 'vec3' || kind === 'dir' || kind === 'int2') {
    const n = kind === 'int2' ? 2 : 3;
    const boxes = [];
    for (let c = 0; c < n; c++) {
      const b = numInput(kind === 'int2' ? 1 : 0.1, null, (v) => {
        const cur = (Array.isArray(get()) ? get() : fallback).slice();
        cur[c] = v ?? 0;
        set(cur);
      }, { 'aria-label': `${key} ${'xyz'[c]}` });
      boxes.push(b);
      inputs.append(b);
    }
    update = () => {
      const v = Array.isArray(get()) ? get() : fallback;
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
      if (document.activeElement !== txt) txt.value = Array.isArray(v) ? `[${v.join(', ')}]` : String(v);
    };
  } else if (kind === 'text') {
    const t = el('input', { type: 'text', spellcheck: 'false' });
    t.addEventListener('change', () => set(t.value === '' ? undefined : t.value));
    inputs.append(t);
    update = () => { if (document.activeElement !== t) t.value = get() ?? ''; };
  } else {
    const step = kind === 'int' ? 1 : UNIT.has(key) ? 0.05 : 0.1;
    const extra = kind === 'int' || kind === 'pos' || UNIT.has(key) ? { min: kind === 'int' ? 0 : 0 } : {};
    const b = numInput(step, null, (v) => set(v), { 'aria-label': key, ...extra });
    inputs.append(b);
    let range = null;
    if (UNIT.has(key)) {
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

/** The colour key of a material: a colour, or a checker or image texture. */
function textureFields(ctx, mat, rebuild) {
  const cur = () => (mat() || {}).color;
  const kindOf = (c) => (c && typeof c === 'object' && !Array.isArray(c) ? c.type : 'colour');
  const s = el('select', { 'aria-label': 'colour kind' },
    ...['colour', 'checker', 'image'].map((k) => el('option', { value: k }, k)));
  s.value = kindOf(cur());
  s.addEventListener('change', () => {
    ctx.edit(() => {
      const m = mat();
      if (s.value === 'colour') m.color = [0.8, 0.8, 0.8];
      else if (s.value === 'checker') m.color = { type: 'checker', even: [0.9, 0.9, 0.9], odd: [0.1, 0.1, 0.1], scale: 1 };
      else m.color = { type: 'image', file: '', scale: [1, 1] };
    });
    rebuild();
  });
  const rows = [el('div', { class: 'field' }, el('label', {}, 'colour'), el('span', { class: 'inputs' }, s))];
  const tex = () => cur();
  switch (kindOf(cur())) {
    case 'checker':
      rows.push(field(ctx, 'even', 'color', tex, 'even', [1, 1, 1]), field(ctx, 'odd', 'color', tex, 'odd', [0, 0, 0]),
        field(ctx, 'cube side', 'pos', tex, 'scale', 1));
      break;
    case 'image':
      rows.push(field(ctx, 'file', 'text', tex, 'file', ''), field(ctx, 'scale', 'int2', tex, 'scale', [1, 1]));
      break;
    default:
      rows.push(field(ctx, '', 'color', mat, 'color', [1, 1, 1]));
  }
  return rows;
}

function materialFields(ctx, mat, rebuild) {
  const rows = textureFields(ctx, mat, rebuild);
  for (const [k, kind, d] of MATERIAL_KEYS) if (k !== 'color') rows.push(field(ctx, k, kind, mat, k, d));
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
      const geo = (OBJECT_KEYS[obj.type] || []).filter(([, kind]) => kind !== 'vec3list')
        .map(([k, kind, d]) => field(ctx, k, kind, o, k, d));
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
      for (const [k, kind, d] of [...(LIGHT_KEYS[light.type] || []), ...LIGHT_COMMON]) {
        this.root.append(field(ctx, k, kind, l, k, d));
      }
      this.root.append(el('div', { class: 'actions' },
        el('button', { onclick: () => app.duplicateSelection() }, 'Duplicate'),
        el('button', { class: 'danger', onclick: () => app.deleteSelection() }, 'Delete')));
    } else if (sel.kind === 'render') {
      this.title.textContent = 'Render settings';
      const r = () => { doc.render = doc.render || {}; return doc.render; };
      for (const [k, kind, d] of RENDER_KEYS) this.root.append(field(ctx, k.replace('_', ' '), kind, r, k, d));
    } else if (sel.kind === 'camera') {
      this.title.textContent = 'Camera';
      const c = () => { doc.camera = doc.camera || {}; return doc.camera; };
      for (const [k, kind, d] of CAMERA_KEYS) this.root.append(field(ctx, k.replace('_', ' '), kind, c, k, d));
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
    const scaleKind = Array.isArray(t().scale) ? 'vec3' : 'num';
    return group('Transform',
      field(this, 'translate', 'vec3', t, 'translate', [0, 0, 0]),
      field(this, 'rotate °', 'vec3', t, 'rotate', [0, 0, 0]),
      field(this, 'scale', scaleKind, t, 'scale', scaleKind === 'vec3' ? [1, 1, 1] : 1),
      el('button', { onclick: () => { this.edit(() => { delete o().transform; }); rebuild(); } }, 'Remove the transform'));
  }
}

export { el };

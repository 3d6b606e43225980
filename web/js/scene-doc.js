// The scene document as the editor keeps it: a plain JSON object with the format's keys
// (scene-format.md). Here: the keys each kind of thing has, key order for writing, TOML and JSON
// writers, the files a scene refers to, and the geometric edits (move, resize).

import { add, scale, sub, length } from './camera.js';

/** Keys per object type, in the order the format lists them, with editor hints. */
export const OBJECT_KEYS = {
  sphere: [['center', 'vec3', [0, 0, 0]], ['radius', 'pos', 1]],
  disc: [['center', 'vec3', [0, 0, 0]], ['normal', 'dir', [0, 1, 0]], ['radius', 'pos', 1],
    ['inner_radius', 'num', 0]],
  plane: [['point', 'vec3', [0, 0, 0]], ['normal', 'dir', [0, 1, 0]]],
  box: [['min', 'vec3', [-0.5, -0.5, -0.5]], ['max', 'vec3', [0.5, 0.5, 0.5]]],
  triangle: [['vertices', 'vec3list', [[0, 0, 0], [1, 0, 0], [0, 1, 0]]]],
  mesh: [['file', 'text', '']],
};

export const LIGHT_KEYS = {
  point: [['position', 'vec3', [0, 5, 0]], ['falloff', ['none', 'inverse_square'], 'none']],
  directional: [['direction', 'dir', [0, -1, 0]]],
  spot: [['position', 'vec3', [0, 5, 0]], ['look_at', 'vec3', [0, 0, 0]], ['angle', 'num', 30],
    ['falloff_angle', 'num', 25]],
  area: [['position', 'vec3', [0, 5, 0]], ['u', 'vec3', [1, 0, 0]], ['v', 'vec3', [0, 0, 1]],
    ['samples', 'int2', [4, 4]]],
};
export const LIGHT_COMMON = [['color', 'color', [1, 1, 1]], ['intensity', 'num', 1]];

export const MATERIAL_KEYS = [
  ['color', 'texture', [1, 1, 1]], ['ambient', 'num', 0.1], ['diffuse', 'num', 0.6],
  ['specular', 'num', 0], ['shininess', 'num', 40], ['reflection', 'num', 0],
  ['transparency', 'num', 0], ['ior', 'num', 1], ['emission', 'color', [0, 0, 0]],
];

export const RENDER_KEYS = [
  ['width', 'int', 800], ['height', 'int', 600], ['samples', 'int', 1], ['max_depth', 'int', 5],
  ['background', 'color', [0, 0, 0]], ['ambient', 'color', [1, 1, 1]],
  ['integrator', ['whitted', 'path'], 'whitted'], ['seed', 'int', 0],
  ['exposure', 'num', 0], ['tone_map', ['none', 'aces', 'neutral'], 'none'],
];

/** The keys of a `model = "pbr"` material (glTF 2.0's model), in the format's order. Kinds as
 * for objects; 'unit' is a number in [0, 1] with a slider. */
export const PBR_KEYS = [
  ['base_color', 'texture', [1, 1, 1]], ['metallic', 'unit', 0], ['roughness', 'unit', 0.5],
  ['ior', 'num', 1.5], ['specular', 'unit', 1], ['specular_color', 'color', [1, 1, 1]],
  ['transmission', 'unit', 0], ['thickness', 'num', 0], ['attenuation_color', 'color', [1, 1, 1]],
  ['attenuation_distance', 'num', 0], ['sheen_color', 'color', [0, 0, 0]],
  ['sheen_roughness', 'unit', 0], ['clearcoat', 'unit', 0], ['clearcoat_roughness', 'unit', 0],
  ['emission', 'color', [0, 0, 0]], ['alpha', 'unit', 1], ['double_sided', 'bool', false],
];

/** The keys of `[environment]`: `file`, `color` and `type` are the three kinds of source. */
export const ENVIRONMENT_KEYS = [
  ['file', 'text', ''], ['color', 'color', [1, 1, 1]], ['type', ['studio'], 'studio'],
  ['intensity', 'num', 1], ['rotate', 'num', 0], ['visible', 'bool', true],
];

/** The display of a scene's 8-bit picture: `{ exposure (stops, as the f32 the core keeps),
 * toneMap }` from `render.exposure` and `render.tone_map`. */
export function displayOf(doc) {
  const r = (doc && doc.render) || {};
  return { exposure: Math.fround(Number(r.exposure) || 0), toneMap: r.tone_map || 'none' };
}

export const CAMERA_KEYS = [
  ['position', 'vec3', [0, 0, 0]], ['look_at', 'vec3', [0, 0, -1]], ['up', 'dir', [0, 1, 0]],
  ['fov', 'num', 60], ['aperture', 'num', 0], ['focus_distance', 'num', null],
];

/** The `render` settings with the format's defaults filled in. */
export function renderSettings(doc) {
  const r = (doc && doc.render) || {};
  const out = {};
  for (const [k, , d] of RENDER_KEYS) out[k] = r[k] ?? d;
  return out;
}

// ---------------------------------------------------------------- key order and writers ----

const TOP_ORDER = ['version', 'render', 'camera', 'environment', 'materials', 'objects', 'lights'];

function ordered(obj, first) {
  const keys = Object.keys(obj);
  const head = first.filter((k) => keys.includes(k));
  return [...head, ...keys.filter((k) => !head.includes(k))];
}

function itemOrder(item, table) {
  const t = item && table[item.type];
  const keys = ['type', 'name', ...(t ? t.map((k) => k[0]) : [])];
  return [...keys, 'material', 'transform', ...LIGHT_COMMON.map((k) => k[0])];
}

/** A copy with keys in the format's order (version, render, camera, materials, objects, lights;
 * inside an object: type, name, its geometry, material, transform). */
export function canonical(doc) {
  const out = {};
  for (const k of ordered(doc, TOP_ORDER)) {
    const v = doc[k];
    if (k === 'objects' && Array.isArray(v)) out[k] = v.map((o) => reorder(o, itemOrder(o, OBJECT_KEYS)));
    else if (k === 'lights' && Array.isArray(v)) out[k] = v.map((l) => reorder(l, itemOrder(l, LIGHT_KEYS)));
    else if (k === 'render') out[k] = reorder(v, RENDER_KEYS.map((x) => x[0]));
    else if (k === 'camera') out[k] = reorder(v, CAMERA_KEYS.map((x) => x[0]));
    else if (k === 'environment') out[k] = reorder(v, ENVIRONMENT_KEYS.map((x) => x[0]));
    else if (k === 'materials' && v && typeof v === 'object') {
      out[k] = {};
      for (const name of Object.keys(v)) out[k][name] = reorder(v[name], materialOrder(v[name]));
    } else out[k] = v;
  }
  return out;
}

/** A material's keys in the format's order: `model` first, then the keys of its model. */
export const materialOrder = (m) => (m && m.model === 'pbr'
  ? ['model', ...PBR_KEYS.map((x) => x[0])] : ['model', ...MATERIAL_KEYS.map((x) => x[0])]);

function reorder(obj, first) {
  if (!obj || typeof obj !== 'object' || Array.isArray(obj)) return obj;
  const out = {};
  for (const k of ordered(obj, first)) out[k] = obj[k];
  return out;
}

const isTable = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
const isTableArray = (v) => Array.isArray(v) && v.length > 0 && v.every(isTable);

/** JSON text: two-space indent, arrays of numbers on one line. */
export function toJsonText(doc) {
  const write = (v, ind) => {
    if (Array.isArray(v)) {
      if (v.every((x) => x === null || typeof x !== 'object' || (Array.isArray(x) && x.every((y) => typeof y !== 'object')))) {
        return `[${v.map((x) => JSON.stringify(x)).join(', ')}]`;
      }
      const inner = ind + '  ';
      return `[\n${v.map((x) => inner + write(x, inner)).join(',\n')}\n${ind}]`;
    }
    if (isTable(v)) {
      const keys = Object.keys(v).filter((k) => v[k] !== undefined);
      if (keys.length === 0) return '{}';
      const inner = ind + '  ';
      return `{\n${keys.map((k) => `${inner}${JSON.stringify(k)}: ${write(v[k], inner)}`).join(',\n')}\n${ind}}`;
    }
    return JSON.stringify(v);
  };
  return write(canonical(doc), '') + '\n';
}

const bareKey = (k) => (/^[A-Za-z0-9_-]+$/.test(k) ? k : JSON.stringify(k));

function tomlValue(v) {
  if (typeof v === 'string') return JSON.stringify(v);
  if (typeof v === 'number') {
    if (Number.isNaN(v)) return 'nan';
    if (!Number.isFinite(v)) return v > 0 ? 'inf' : '-inf';
    return String(v);
  }
  if (typeof v === 'boolean') return String(v);
  if (Array.isArray(v)) return `[${v.filter((x) => x != null).map(tomlValue).join(', ')}]`;
  if (isTable(v)) {
    const keys = Object.keys(v).filter((k) => v[k] != null);
    return keys.length ? `{ ${keys.map((k) => `${bareKey(k)} = ${tomlValue(v[k])}`).join(', ')} }` : '{}';
  }
  return '""';
}

/** TOML text in the layout of the example scenes: top-level tables as sections, named
 * materials as `[materials.NAME]`, objects and lights as `[[objects]]` and `[[lights]]`, and
 * anything deeper as inline tables. */
export function toTomlText(doc) {
  const d = canonical(doc);
  const out = [];
  const body = (obj, sectionDepth, path) => {
    const keys = Object.keys(obj).filter((k) => obj[k] != null);
    for (const k of keys) {
      const v = obj[k];
      if (sectionDepth > 0 && (isTable(v) || isTableArray(v))) continue;
      out.push(`${bareKey(k)} = ${tomlValue(v)}`);
    }
    if (sectionDepth === 0) return;
    for (const k of keys) {
      const v = obj[k];
      const p = [...path, bareKey(k)];
      if (isTable(v)) {
        out.push('', `[${p.join('.')}]`);
        body(v, sectionDepth - 1, p);
      } else if (isTableArray(v)) {
        for (const item of v) {
          out.push('', `[[${p.join('.')}]]`);
          body(item, 0, p);
        }
      }
    }
  };
  body(d, 2, []);
  // a section that only holds sub-sections (`[materials]`) is implied by them
  const text = out.join('\n').replace(/\n\[materials\]\n(?=\n\[materials\.)/, '\n');
  return text.replace(/^\n+/, '') + '\n';
}

// ---------------------------------------------------------------------------- assets ----

/** Every file the scene refers to: the `file` keys of meshes and image textures. */
export function assetPaths(doc) {
  const found = new Set();
  const walk = (v) => {
    if (Array.isArray(v)) v.forEach(walk);
    else if (isTable(v)) {
      for (const [k, x] of Object.entries(v)) {
        if (k === 'file' && typeof x === 'string') found.add(x);
        else walk(x);
      }
    }
  };
  walk(doc);
  return [...found];
}

// --------------------------------------------------------------------- geometric edits ----

const r4 = (x) => Math.round(x * 1e4) / 1e4;
const r4v = (v) => v.map(r4);

/** A representative point of an object (for placing, dragging and showing it), or null. */
export function objectAnchor(o) {
  if (!o) return null;
  const t = o.transform && Array.isArray(o.transform.translate) ? o.transform.translate : [0, 0, 0];
  switch (o.type) {
    case 'sphere': case 'disc': return o.transform ? add(t, o.center || [0, 0, 0]) : (o.center || [0, 0, 0]);
    case 'plane': return o.point || [0, 0, 0];
    case 'box': {
      const c = scale(add(o.min || [0, 0, 0], o.max || [0, 0, 0]), 0.5);
      return o.transform ? add(t, c) : c;
    }
    case 'triangle': {
      const v = o.vertices || [[0, 0, 0]];
      return add(t, scale(v.reduce(add, [0, 0, 0]), 1 / v.length));
    }
    default: return t;
  }
}

/** Moves an object by `d` (world space): its own position keys when it has no transform,
 * otherwise (and for meshes) its transform's translation. */
export function translateObject(o, d) {
  if (o.transform || o.type === 'mesh') {
    o.transform = o.transform || {};
    o.transform.translate = r4v(add(o.transform.translate || [0, 0, 0], d));
    return;
  }
  switch (o.type) {
    case 'sphere': case 'disc': o.center = r4v(add(o.center || [0, 0, 0], d)); break;
    case 'plane': o.point = r4v(add(o.point || [0, 0, 0], d)); break;
    case 'box': o.min = r4v(add(o.min, d)); o.max = r4v(add(o.max, d)); break;
    case 'triangle': o.vertices = o.vertices.map((v) => r4v(add(v, d))); break;
    default: break;
  }
}

/** Scales an object's size by `f` about its anchor (planes have no size). */
export function resizeObject(o, f) {
  switch (o.type) {
    case 'sphere': o.radius = r4((o.radius ?? 1) * f); break;
    case 'disc':
      o.radius = r4((o.radius ?? 1) * f);
      if (o.inner_radius) o.inner_radius = r4(o.inner_radius * f);
      break;
    case 'box': {
      const c = scale(add(o.min, o.max), 0.5);
      const h = scale(sub(o.max, o.min), 0.5 * f);
      o.min = r4v(sub(c, h)); o.max = r4v(add(c, h));
      break;
    }
    case 'triangle': {
      const c = scale(o.vertices.reduce(add, [0, 0, 0]), 1 / o.vertices.length);
      o.vertices = o.vertices.map((v) => r4v(add(c, scale(sub(v, c), f))));
      break;
    }
    case 'mesh': {
      o.transform = o.transform || {};
      const s = o.transform.scale ?? 1;
      o.transform.scale = Array.isArray(s) ? r4v(scale(s, f)) : r4(s * f);
      break;
    }
    default: break;
  }
}

/** A new object of `type` at `at`, sized `size` (about a tenth of the view's distance). */
export function newObject(type, at, size, material) {
  const s = r4(size);
  switch (type) {
    case 'sphere': return { type, center: r4v(at), radius: s, material };
    case 'disc': return { type, center: r4v(at), normal: [0, 1, 0], radius: s, material };
    case 'plane': return { type, point: r4v(at), normal: [0, 1, 0], material };
    case 'box': return { type, min: r4v(sub(at, [s, s, s])), max: r4v(add(at, [s, s, s])), material };
    default: throw new Error(`cannot add a ${type}`);
  }
}

/** A new light of `type` near `at`. */
export function newLight(type, at, dist) {
  const up = r4v(add(at, [0, Math.max(1, dist), 0]));
  switch (type) {
    case 'point': return { type, position: up, color: [1, 1, 1], intensity: 1 };
    case 'directional': return { type, direction: [-0.3, -1, -0.4], color: [1, 1, 1], intensity: 1 };
    case 'spot': return { type, position: up, look_at: r4v(at), angle: 30, falloff_angle: 25, color: [1, 1, 1], intensity: 1 };
    case 'area': {
      const e = r4(Math.max(0.5, dist / 4));
      return { type, position: up, u: [e, 0, 0], v: [0, 0, e], samples: [4, 4], color: [1, 1, 1], intensity: 1 };
    }
    default: throw new Error(`cannot add a ${type} light`);
  }
}

/** A light's anchor point, or null for a directional one. */
export const lightAnchor = (l) => (l && Array.isArray(l.position) ? l.position : null);

export function translateLight(l, d) {
  if (Array.isArray(l.position)) l.position = r4v(add(l.position, d));
  if (l.type === 'spot' && Array.isArray(l.look_at)) l.look_at = r4v(add(l.look_at, d));
}

/** A label for outlines and messages: the name, or `type #i`. */
export const label = (x, i) => (x && x.name ? x.name : `${(x && x.type) || '?'} #${i}`);

export const distance = (a, b) => length(sub(a, b));

// The scene document as the editor keeps it: a plain JSON object with the format's keys
// (scene-format.md). Here: the keys each kind of thing has, key order for writing, TOML and JSON
// writers, the files a scene refers to, and the geometric edits (move, resize).

import { add, scale, sub, length } from './camera.js';
import { sceneSchemaObject, rows } from './schema.js';

/** The format's keys per section, in its order, as rows `[key, kind, default, entry]`: all
 * from the wasm module's schema (schema.js). Kinds: 'vec3', 'dir', 'num', 'pos' (> 0), 'int',
 * 'int2', 'unit' (a number in [0, 1] with a slider), 'color', 'texture' (a colour or a texture
 * table), 'bool', 'text', 'vec3list', 'vec2list', 'colors' (colours by name), 'names' (a list of names),
 * 'table' (another table, edited as JSON), 'material',
 * 'transform', 'scale', or the list of valid words; `entry.image`: the number may also be an
 * image channel (`numberTextureKeys`). */
export const objectKeys = (type) => rows(sceneSchemaObject().objects[type]);
export const objectTypes = () => sceneSchemaObject().object_types;
export const objectCommonKeys = () => rows(sceneSchemaObject().object_common);
export const lightKeys = (type) => rows(sceneSchemaObject().lights[type]);
export const lightTypes = () => sceneSchemaObject().light_types;
export const lightCommonKeys = () => rows(sceneSchemaObject().light_common);
export const renderKeys = () => rows(sceneSchemaObject().render);
export const cameraKeys = () => rows(sceneSchemaObject().camera);
export const environmentKeys = () => rows(sceneSchemaObject().environment);
export const transformKeys = () => rows(sceneSchemaObject().transform);
export const textureKeys = (type) => rows(sceneSchemaObject().textures[type]);
export const textureTypes = () => Object.keys(sceneSchemaObject().textures);
export const numberTextureKeys = () => rows(sceneSchemaObject().number_texture);
/** The material models (`model` words), in the format's order. */
export const materialModels = () => sceneSchemaObject().material_models;
/** The model of material `m`: its `model`, or the format's default. */
export const modelOf = (m) => (m && m.model) || sceneSchemaObject().material_model;
/** The keys of material `m`'s model (starting with `model`). */
export const materialKeys = (m) => rows(sceneSchemaObject().materials[modelOf(m)]
  || sceneSchemaObject().materials[modelOf(null)]);

/** The display of a scene's 8-bit picture: `{ exposure (stops, as the f32 the core keeps),
 * toneMap }` from `render.exposure` and `render.tone_map`, absent keys at the format's
 * defaults. */
export function displayOf(doc) {
  const r = renderSettings(doc);
  return { exposure: Math.fround(Number(r.exposure)), toneMap: r.tone_map };
}

/** The `render` settings with the format's defaults filled in. */
export function renderSettings(doc) {
  const r = (doc && doc.render) || {};
  const out = {};
  for (const [k, , d] of renderKeys()) out[k] = r[k] ?? d;
  return out;
}

// ---------------------------------------------------------------- key order and writers ----

function ordered(obj, first) {
  const keys = Object.keys(obj);
  const head = first.filter((k) => keys.includes(k));
  return [...head, ...keys.filter((k) => !head.includes(k))];
}

/** An entry's keys in the format's order: `type`, `name`, its type's own keys, then the keys
 * every entry has (`material`, `transform` of objects; `color`, `intensity` of lights). */
function itemOrder(item, own, common) {
  const mine = item && item.type ? own(item.type).map((k) => k[0]) : [];
  const shared = common().map((k) => k[0]).filter((k) => k !== 'name');
  return ['type', 'name', ...mine, ...shared];
}

/** A copy with keys in the format's order (version, render, camera, materials, objects, lights;
 * inside an object: type, name, its geometry, material, transform). */
export function canonical(doc) {
  const out = {};
  const names = (keys) => keys.map((x) => x[0]);
  for (const k of ordered(doc, sceneSchemaObject().top)) {
    const v = doc[k];
    if (k === 'objects' && Array.isArray(v)) out[k] = v.map((o) => reorder(o, itemOrder(o, objectKeys, objectCommonKeys)));
    else if (k === 'lights' && Array.isArray(v)) out[k] = v.map((l) => reorder(l, itemOrder(l, lightKeys, lightCommonKeys)));
    else if (k === 'render') out[k] = reorder(v, names(renderKeys()));
    else if (k === 'camera') out[k] = reorder(v, names(cameraKeys()));
    else if (k === 'environment') out[k] = reorder(v, names(environmentKeys()));
    else if (k === 'materials' && v && typeof v === 'object') {
      out[k] = {};
      for (const name of Object.keys(v)) out[k][name] = reorder(v[name], materialOrder(v[name]));
    } else out[k] = v;
  }
  return out;
}

/** A material's keys in the format's order: `model` first, then the keys of its model. */
export const materialOrder = (m) => materialKeys(m).map((x) => x[0]);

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

/** A new light of `type` near `at`, with the keys every light has at the format's defaults. */
export function newLight(type, at, dist) {
  const up = r4v(add(at, [0, Math.max(1, dist), 0]));
  const common = {};
  for (const [k, , d] of lightCommonKeys()) if (d != null) common[k] = d;
  const own = (k) => lightKeys(type).find((x) => x[0] === k)[2];
  switch (type) {
    case 'point': return { type, position: up, ...common };
    case 'directional': return { type, direction: [-0.3, -1, -0.4], ...common };
    case 'spot': return { type, position: up, look_at: r4v(at), angle: 30, falloff_angle: 25, ...common };
    case 'cylinder': return { type, position: up, look_at: r4v(at), radius: r4(Math.max(0.5, dist / 4)), ...common };
    case 'area': {
      const e = r4(Math.max(0.5, dist / 4));
      return { type, position: up, u: [e, 0, 0], v: [0, 0, e], samples: own('samples'), ...common };
    }
    default: throw new Error(`cannot add a ${type} light`);
  }
}

/** A light's anchor point, or null for a directional one. */
export const lightAnchor = (l) => (l && Array.isArray(l.position) ? l.position : null);

export function translateLight(l, d) {
  if (Array.isArray(l.position)) l.position = r4v(add(l.position, d));
  if ((l.type === 'spot' || l.type === 'cylinder') && Array.isArray(l.look_at)) l.look_at = r4v(add(l.look_at, d));
}

/** A label for outlines and messages: the name, or `type #i`. */
export const label = (x, i) => (x && x.name ? x.name : `${(x && x.type) || '?'} #${i}`);

export const distance = (a, b) => length(sub(a, b));

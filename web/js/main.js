// The page: starts the wasm module and the worker pool, wires the panels, the gallery, files
// (picker and drag and drop), share links and downloads, and exposes `window.sahne`.

import init, { srgb8Thresholds, sceneToJson, sceneFormat, povToScene } from '../pkg/sahne_wasm.js';
import { setThresholds } from './srgb.js';
import { Pool } from './pool.js';
import { Progressive } from './render.js';
import { App } from './app.js';
import { Inspector, el } from './inspector.js';
import { Controls } from './controls.js';
import { toTomlText, toJsonText, assetPaths, label } from './scene-doc.js';
import { encodeScene, decodeScene } from './share.js';
import { RayInspector } from './raytree.js';
import { Lesson } from './lesson.js';

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);

let readyResolve;
const ready = new Promise((r) => { readyResolve = r; });
window.sahne = { ready };

/** An Error whose message and string form are both exactly `text` (the CLI's message). */
function sceneError(text) {
  const e = new Error(text);
  e.name = '';
  return e;
}

function docOf(text, format) {
  try {
    return JSON.parse(sceneToJson(text, format));
  } catch {
    return null;
  }
}

const joinPath = (base, p) => base + p.replace(/^(\.\/)+/, '');

async function fetchAssets(paths, base) {
  const files = new Map();
  await Promise.all(paths.map(async (p) => {
    try {
      const r = await fetch(joinPath(base, p));
      if (r.ok) files.set(p, new Uint8Array(await r.arrayBuffer()));
    } catch {
      // the scene's error names the missing file
    }
  }));
  return files;
}

// ------------------------------------------------------------------------ gallery ----

let gallery = { scenes: [], api: false };
let currentExample = null;

async function listScenes() {
  try {
    const r = await fetch('/api/scenes');
    if (r.ok) {
      const j = await r.json();
      if (j && Array.isArray(j.scenes)) return { scenes: j.scenes, api: true };
    }
  } catch {
    // a static server: use the copy made by web/build.sh
  }
  try {
    const r = await fetch('scenes/index.json');
    if (r.ok) return { scenes: (await r.json()).scenes || [], api: false };
  } catch {
    // no examples
  }
  return { scenes: [], api: false };
}

function sceneBase(entry) {
  const dir = entry.file.includes('/') ? entry.file.slice(0, entry.file.lastIndexOf('/') + 1) : '';
  return (gallery.api ? '/api/scene-files/' : 'scenes/') + dir;
}

async function openExample(name, opts = {}) {
  const entry = gallery.scenes.find((s) => s.name === name || s.file === name);
  if (!entry) throw sceneError(`no example scene \`${name}\``);
  const text = entry.text ?? await (await fetch(entry.url)).text();
  const format = entry.format || sceneFormat(entry.file, text);
  const base = sceneBase(entry);
  const doc = docOf(text, format);
  const assets = await fetchAssets(doc ? assetPaths(doc) : [], base);
  const info = await load(text, { name: entry.file.split('/').pop(), format, assets, base, ...opts });
  currentExample = entry.name;
  showGallery();
  const url = new URL(location.href);
  url.searchParams.set('scene', entry.name);
  url.hash = '';
  history.replaceState(null, '', url);
  return info;
}

function showGallery() {
  const ul = $('gallery');
  ul.replaceChildren();
  if (!gallery.scenes.length) ul.append(el('li', { class: 'muted' }, 'no example scenes'));
  for (const s of gallery.scenes) {
    ul.append(el('li', {}, el('button', {
      class: `item gallery-item${s.name === currentExample ? ' selected' : ''}`, 'data-scene': s.name, title: s.title || s.name,
      onclick: () => openExample(s.name).catch(() => {}),
    }, el('span', {}, s.name), el('span', {}, s.title || ''))));
  }
}

// -------------------------------------------------------------------------- files ----

let lastAttempt = null; // the last scene asked for, to retry when its files are dropped later

/** Whether `opts` (name, format) say the text is a POV-Ray scene. */
const isPov = (opts) => opts.format === 'pov' || /\.pov$/i.test(opts.name || '');

/** A POV-Ray scene as the scene document (TOML) it becomes, with the reader's warnings: from
 * here on it is a scene like any other. `opts.assets` holds its include files (no standard
 * includes in the browser). Throws the reader's located message. */
function fromPov(text, opts) {
  const name = (opts.name || 'scene.pov').split('/').pop();
  const conv = JSON.parse(povToScene(text, name, opts.assets || new Map()));
  const tomlName = `${name.replace(/\.pov$/i, '')}.toml`;
  return { text: conv.toml, opts: { ...opts, name: tomlName, format: 'toml' }, warnings: conv.warnings };
}

/** Shows the reader's warnings where errors are shown (an error shown wins), or hides them. */
function showWarnings(warnings) {
  const box = $('error');
  canvas.dataset.warnings = String(warnings.length);
  if (app.error !== null && app.error !== undefined) return;
  box.classList.toggle('warning', warnings.length > 0);
  box.hidden = warnings.length === 0;
  $('error-text').textContent = warnings.map((w) => w.text).join('\n');
}

async function load(text, opts) {
  lastAttempt = { text, opts };
  let warnings = [];
  if (isPov(opts)) {
    try {
      ({ text, opts, warnings } = fromPov(text, opts));
    } catch (e) {
      const message = String(e.message || e);
      app.showError(message);
      throw sceneError(message);
    }
  }
  try {
    const info = await app.loadScene(text, opts);
    showWarnings(warnings);
    return info;
  } catch (e) {
    throw sceneError(e.message);
  }
}

async function openFiles(list) {
  const files = [...list];
  if (!files.length) return;
  const sceneFile = files.find((f) => /\.(toml|json|pov)$/i.test(f.name));
  const others = files.filter((f) => f !== sceneFile);
  const relative = (f) => (f.webkitRelativePath ? f.webkitRelativePath.split('/').slice(1).join('/') : f.name);
  const match = async (refs, into) => {
    for (const ref of refs) {
      const base = ref.split('/').pop();
      const f = others.find((x) => relative(x) === ref) || others.find((x) => x.name === base);
      if (f) into.set(ref, new Uint8Array(await f.arrayBuffer()));
    }
    return into;
  };
  if (!sceneFile) {
    // only meshes or images: they may be what the last scene was missing
    if (!lastAttempt) return app.showError('Drop a scene file (.toml, .json or .pov) together with the files it uses.');
    if (isPov(lastAttempt.opts)) {
      // a POV-Ray scene's includes: every file dropped, by its path
      const assets = new Map(lastAttempt.opts.assets || []);
      for (const f of others) assets.set(relative(f), new Uint8Array(await f.arrayBuffer()));
      return load(lastAttempt.text, { ...lastAttempt.opts, assets }).catch(() => {});
    }
    const doc = docOf(lastAttempt.text, lastAttempt.opts.format || sceneFormat(lastAttempt.opts.name, lastAttempt.text));
    const refs = doc ? assetPaths(doc) : [];
    // an environment image the scene does not name yet: it lights the current scene
    const env = others.find((f) => /\.(hdr|exr)$/i.test(f.name) && !refs.some((r) => r.split('/').pop() === f.name));
    if (env && app.doc) return setEnvironmentFile(env);
    const assets = await match(refs, new Map(lastAttempt.opts.assets || []));
    return load(lastAttempt.text, { ...lastAttempt.opts, assets }).catch(() => {});
  }
  const text = await sceneFile.text();
  currentExample = null;
  showGallery();
  if (/\.pov$/i.test(sceneFile.name)) {
    // the files dropped with a POV-Ray scene are its includes, by their paths
    const assets = new Map();
    for (const f of others) assets.set(relative(f), new Uint8Array(await f.arrayBuffer()));
    await load(text, { name: sceneFile.name, format: 'pov', assets }).catch(() => {});
    const url = new URL(location.href);
    url.searchParams.delete('scene');
    url.hash = '';
    history.replaceState(null, '', url);
    return;
  }
  const format = sceneFormat(sceneFile.name, text);
  const doc = docOf(text, format);
  const assets = await match(doc ? assetPaths(doc) : [], new Map());
  await load(text, { name: sceneFile.name, format, assets }).catch(() => {});
  const url = new URL(location.href);
  url.searchParams.delete('scene');
  url.hash = '';
  history.replaceState(null, '', url);
}

/** Lights the current scene by a dropped or picked `.hdr`/`.exr` file. */
async function setEnvironmentFile(file) {
  try {
    await app.setEnvironmentFile(file.name, new Uint8Array(await file.arrayBuffer()));
    lastAttempt = { text: toJsonText(app.doc), opts: { name: app.name, format: 'json', assets: app.assets } };
  } catch {
    // shown by the app, which keeps the last good picture
  }
}

// -------------------------------------------------------------------- share, save ----

async function shareUrl() {
  const frag = await encodeScene(JSON.stringify(app.docWithView()), app.base);
  const url = new URL(location.href);
  url.searchParams.delete('scene');
  url.hash = frag;
  return url.toString();
}

async function openShared(hash) {
  const s = await decodeScene(hash);
  if (!s) return false;
  const doc = docOf(s.text, 'json');
  const assets = s.base ? await fetchAssets(doc ? assetPaths(doc) : [], s.base) : new Map();
  await load(s.text, { name: 'shared.json', format: 'json', assets, base: s.base });
  return true;
}

function download(name, blob) {
  const a = el('a', { href: URL.createObjectURL(blob), download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10_000);
}

function stem() {
  return (app.name || 'scene').replace(/\.(toml|json)$/i, '');
}

// ------------------------------------------------------------------------ panels ----

function showOutline() {
  const doc = app.doc || {};
  const sel = app.selection;
  const list = (ul, items, kind) => {
    ul.replaceChildren();
    (items || []).forEach((x, i) => {
      const on = sel && sel.kind === kind && sel.index === i;
      ul.append(el('li', {}, el('button', {
        class: `item${on ? ' selected' : ''}`, 'data-kind': kind, 'data-index': i,
        onclick: () => app.select({ kind, index: i }),
      }, el('span', {}, label(x, i)), el('small', {}, x.type))));
    });
    if (!items || !items.length) ul.append(el('li', { class: 'muted' }, 'none'));
  };
  list($('objects'), doc.objects, 'object');
  list($('lights'), doc.lights, 'light');
  for (const b of document.querySelectorAll('[data-select]')) {
    b.classList.toggle('selected', !!sel && sel.kind === b.dataset.select);
  }
}

const fmt = (x, d = 2) => (Number.isFinite(x) ? x.toFixed(d) : '–');

function showStatus(f) {
  const s = $('status');
  if (!f) { s.textContent = ''; return; }
  const ms = f.renderMs ?? performance.now() - f.t0;
  const w = f.spec.width, h = f.spec.height;
  const mrays = f.rays / Math.max(1e-3, ms / 1000) / 1e6;
  const parts = [];
  if (f.server) {
    const what = { done: 'Done', rendering: 'Rendering', failed: 'Failed' }[f.state] || f.state;
    parts.push(`<b>${what} on the server</b> ${w}×${h}, ${f.state === 'done' ? f.samplesDone : `${f.samplesDone}/${f.spec.samples}`} spp`);
  } else if (f.state === 'done') {
    parts.push(`<b>Done</b> ${w}×${h}, ${f.samplesDone} spp`);
  } else if (f.state === 'rendering') {
    parts.push(`<b>Rendering</b> ${w}×${h}, ${f.samplesDone}/${f.spec.samples} spp`);
  } else {
    parts.push(`<b>${f.state}</b>`);
  }
  // the film's estimated relative error after the last complete pass (Film::relative_error)
  if (f.relError != null) parts.push(`error ≈ ${fmt(100 * f.relError, f.relError < 0.1 ? 2 : 1)} %`);
  if (app.committed && app.committed.integrator === 'path') parts.push('path traced');
  parts.push(`${fmt(ms / 1000)} s`);
  if (f.rays) parts.push(`${fmt(mrays)} Mrays/s`, `${fmt(f.rays / 1e6)} M rays`);
  if (f.previewMs != null) parts.push(`preview ${fmt(f.previewMs, 0)} ms`);
  if (!f.server) parts.push(`${pool.size} worker${pool.size === 1 ? '' : 's'}`);
  if (app.committed) parts.push(`${app.committed.primitives} primitives`);
  s.innerHTML = parts.join(' · ');
}

// -------------------------------------------------------------------------- start ----

// The wasm module is compiled once, here, and posted to the workers: they start at once, and
// they and the page share its compiled (and later optimized) code.
const wasmUrl = new URL('../pkg/sahne_wasm_bg.wasm', import.meta.url);
const wasmModule = WebAssembly.compileStreaming(fetch(wasmUrl))
  // a server that does not send application/wasm
  .catch(() => fetch(wasmUrl).then((r) => r.arrayBuffer()).then((b) => WebAssembly.compile(b)));
const workers = Math.max(1, Math.min(16, Number(params.get('workers')) || navigator.hardwareConcurrency || 2));
// `?shared=0`: tiles handed out by the page, as without cross-origin isolation (pool.js)
const pool = new Pool(workers, undefined, { module: wasmModule, shared: params.get('shared') !== '0' });
await init({ module_or_path: await wasmModule });
setThresholds(srgb8Thresholds());
const canvas = $('render');
const progressive = new Progressive(canvas, pool);
const app = new App(pool, progressive);
const inspector = new Inspector(app, $('inspector'), $('inspector-title'));
// the environment's *Pick an .hdr/.exr…*: a file input of its own (`#environment-input`)
inspector.pickEnvironment = () => $('environment-input').click();
$('environment-input').onchange = (e) => {
  const f = e.target.files && e.target.files[0];
  if (f) setEnvironmentFile(f);
  e.target.value = '';
};
const controls = new Controls(app, canvas, $('overlay'));
pool.onFatal = (msg) => app.showError(msg);
const rays = new RayInspector(app, pool, $('raytree'));
controls.inspector = rays;
rays.onDraw = () => controls.draw();
$('inspect-mode').checked = false;
$('inspect-mode').onchange = (e) => rays.setEnabled(e.target.checked);
const lesson = new Lesson(app, $('lesson'));
const LAYER_TITLES = { beauty: 'Picture (all layers)', ambient: 'Ambient + emission', reflection: 'Reflection (k_r)',
  refraction: 'Refraction (k_t)', background: 'Background', depth: 'Depth of the ray tree' };
let layersShown = '';
function showLayers() {
  const sel = $('layer-select');
  const names = (app.committed && app.committed.layers) || ['beauty'];
  const labels = (app.doc && app.doc.lights) || [];
  const key = JSON.stringify([names, labels.map((l, i) => label(l, i)), app.layer || 0]);
  if (key === layersShown) return;
  layersShown = key;
  sel.replaceChildren(...names.map((n, i) => el('option', { value: String(i) }, LAYER_TITLES[n]
    || (n.startsWith('light-') ? `Direct light: ${label(labels[Number(n.slice(6))] || {}, Number(n.slice(6)))}` : n))));
  sel.value = String(app.layer || 0);
  canvas.dataset.layer = names[app.layer || 0];
}
$('layer-select').onchange = (e) => {
  app.setLayer(Number(e.target.value));
  canvas.dataset.layer = ((app.committed && app.committed.layers) || ['beauty'])[app.layer || 0];
};
$('lesson-mode').checked = false;
$('lesson-mode').onchange = (e) => lesson.setEnabled(e.target.checked);

let shape = '';
app.on('change', (c) => {
  const sel = app.selection;
  const d = app.doc || {};
  const now = JSON.stringify([sel, (d.objects || []).length, (d.lights || []).length,
    sel && sel.kind === 'object' && d.objects && d.objects[sel.index] && d.objects[sel.index].type]);
  if (c.loaded || c.selection || now !== shape) inspector.show(); else inspector.refresh();
  shape = now;
  if (!c.view) showOutline();
  $('scene-name').textContent = app.name || 'no scene';
  if ((c.loaded || c.edited || c.view) && rays.tree) rays.clear();
  if (c.loaded) { lesson.reset(); showLayers(); }
  controls.drawSoon();
});
// the overlay depends on the view, the scene and the canvas size, not on the tiles coming in:
// redrawn when a frame starts, changes size or ends, not at every status update (a canvas
// redrawn at every animation frame costs the page's main thread and the compositor)
let overlayKey = null;
app.on('frame', (f) => {
  showStatus(f);
  const key = [f, f && f.state, canvas.width, canvas.height];
  if (!overlayKey || key.some((k, i) => k !== overlayKey[i])) controls.drawSoon();
  overlayKey = key;
  showLayers();
});
app.on('error', (text) => {
  $('error').classList.remove('warning');
  $('error').hidden = text === null;
  $('error-text').textContent = text || '';
  canvas.dataset.error = text === null ? '' : 'yes';
});
$('error-close').onclick = () => { app.clearError(); $('error').hidden = true; };

for (const b of document.querySelectorAll('[data-add-object]')) b.onclick = () => app.addObject(b.dataset.addObject);
for (const b of document.querySelectorAll('[data-add-light]')) b.onclick = () => app.addLight(b.dataset.addLight);
for (const b of document.querySelectorAll('[data-select]')) b.onclick = () => app.select({ kind: b.dataset.select, index: 0 });
$('btn-reset-view').onclick = () => app.resetView();
$('btn-view-to-camera').onclick = () => app.viewToCamera();
$('server-mode').checked = params.get('server') === '1';
$('server-mode').onchange = (e) => app.setServerMode(e.target.checked);
if ($('server-mode').checked) app.serverMode = true;
$('file-input').onchange = (e) => { openFiles(e.target.files); e.target.value = ''; };
$('btn-share').onclick = async () => {
  const url = await shareUrl();
  let box = $('share-link');
  if (!box) {
    box = el('input', { id: 'share-link', type: 'text', readonly: '', 'aria-label': 'share link' });
    $('status').after(box);
  }
  box.value = url;
  box.select();
  try { await navigator.clipboard.writeText(url); box.title = 'copied to the clipboard'; } catch { box.title = 'copy this link'; }
};
for (const b of document.querySelectorAll('[data-download]')) {
  b.onclick = () => {
    if (!app.doc && b.dataset.download !== 'png') return;
    const kind = b.dataset.download;
    if (kind === 'toml') download(`${stem()}.toml`, new Blob([toTomlText(app.doc)], { type: 'application/toml' }));
    else if (kind === 'json') download(`${stem()}.json`, new Blob([toJsonText(app.doc)], { type: 'application/json' }));
    else canvas.toBlob((blob) => download(`${stem()}.png`, blob), 'image/png');
  };
}
const vp = $('viewport');
vp.addEventListener('dragover', (e) => { e.preventDefault(); vp.classList.add('dropping'); $('drop-hint').hidden = false; });
vp.addEventListener('dragleave', () => { vp.classList.remove('dropping'); $('drop-hint').hidden = true; });
vp.addEventListener('drop', (e) => {
  e.preventDefault();
  vp.classList.remove('dropping');
  $('drop-hint').hidden = true;
  openFiles(e.dataTransfer.files);
});
window.addEventListener('hashchange', () => { openShared(location.hash).catch(() => {}); });

Object.assign(window.sahne, {
  app,
  /** Loads scene text (TOML, JSON, or POV-Ray's with `{ name: 'x.pov' }` or `{ format: 'pov' }`,
   * its includes in `assets`); resolves when loaded, rejects with the CLI's message. */
  loadScene: (text, opts = {}) => load(text, opts),
  /** Renders the current scene again; resolves when the picture is complete. */
  render: () => { app.startFrame(); return app.whenDone(); },
  /** The current picture as ImageData (8-bit sRGB, as the PNG). */
  image: () => app.image(),
  whenDone: () => app.whenDone(),
  scene: () => JSON.parse(JSON.stringify(app.doc)),
  setScene: (doc) => { app.doc = JSON.parse(JSON.stringify(doc)); return app.reload().catch((e) => { throw sceneError(e.message); }); },
  view: () => app.currentView,
  setView: (v) => app.setView(v),
  resetView: () => app.resetView(),
  select: (sel) => app.select(sel),
  pick: (x, y) => app.pick(x, y),
  shareUrl,
  openExample,
  examples: () => gallery.scenes.map((s) => s.name),
  frame: () => {
    const f = app.frame;
    return f && { state: f.state, previewMs: f.previewMs, firstDrawMs: f.firstDrawMs, firstFullMs: f.firstFullMs, renderMs: f.renderMs,
      samples: f.samplesDone, rays: f.rays, width: f.spec.width, height: f.spec.height, error: f.error,
      relError: f.relError ?? null };
  },
  workers: pool.size,
  /** Inspect mode on or off. */
  setInspect: (on) => { $('inspect-mode').checked = on; rays.setEnabled(on); },
  /** Traces the ray tree of pixel (x, y) and shows it; resolves with { pixel, sample, root }. */
  inspect: (x, y, sample = 0) => rays.inspect([x + 0.5, y + 0.5], sample),
  /** The tree shown in inspect mode, or null. */
  rayTree: () => rays.tree,
  /** Lesson mode: `on` turns it on or off; `step(i)` shows step i (0-based); `steps()` lists them. */
  lesson: {
    set: (on) => { $('lesson-mode').checked = on; return lesson.setEnabled(on); },
    step: (i) => lesson.go(i),
    steps: () => lesson.steps.map((s) => ({ title: s.title, text: s.text, terms: s.terms })),
    index: () => lesson.index,
  },
  /** The layers of the picture (`sahne render --layers`): `layers()` names them, `setLayer(i)`
   * shows one (0: the picture); resolves when it is done. */
  layers: () => [...((app.committed && app.committed.layers) || ['beauty'])],
  setLayer: (i) => { app.setLayer(i); $('layer-select').value = String(app.layer || 0);
    canvas.dataset.layer = ((app.committed && app.committed.layers) || ['beauty'])[app.layer || 0]; return app.whenDone(); },
});

try {
  await pool.ready;
} catch (e) {
  app.showError(String(e.message || e));
}
gallery = await listScenes();
showGallery();

const wanted = params.get('scene');
try {
  if (await openShared(location.hash)) {
    // the link's scene
  } else if (wanted) {
    await openExample(wanted);
  } else if (params.get('empty') !== '1' && gallery.scenes.length) {
    const first = gallery.scenes.find((s) => s.name === 'paper') || gallery.scenes[0];
    await openExample(first.name);
  }
} catch {
  // shown on the page
}
// ready: the page is up and the scene it was opened with is loaded (or has shown its error)
readyResolve(true);

// <sahne-viewer src="product.glb">: an embeddable product viewer for glTF models, added to a page
// with one script tag (`<script type="module" src=".../viewer/sahne-viewer.js">`). Every other
// file it needs (js/, pkg/) is found relative to this script, so web/ can be copied anywhere.
//
// The model is fetched here and imported in the workers of the editor's pool (each in parallel);
// its studio is the CLI's (`sahne render product.glb`: the same scene, so the same pixels), and
// it renders with the editor's progressive renderer. Attributes: src, variant, color-material +
// color, poster, auto-rotate, server[=URL], samples, orbit="AZ,EL", zoom, background, and
// model-viewer's environment-image, skybox-image, exposure, tone-mapping (+ integrator) and its
// camera attributes (camera-element.js: camera-orbit, camera-target, field-of-view, ...) and
// animations (animation.js: animation-name, autoplay, play(), currentTime, ...). See
// web/README.md for the JS API and the events (ready, preview, rendered, error, camera-change).

import init, { srgb8Thresholds } from '../pkg/sahne_wasm.js';
import { Pool } from '../js/pool.js';
import { Progressive } from '../js/render.js';
import { setThresholds } from '../js/srgb.js';
import { length, orbit, sub, viewFromArray, viewToArray } from '../js/camera.js';
import { DEG, parseOrbit, parseOrientation, parseScale, studioFraming } from './camera-attrs.js';
import { CAMERA_ATTRIBUTES, CAMERA_STYLE, CameraElement, PROMPT_HTML } from './camera-element.js';
import { sameState, stateOf } from './camera-control.js';
import { fetchModel } from './load-model.js';
import { Looks } from './looks.js';
import { Gestures } from './gestures.js';
import { HOTSPOT_STYLE, Hotspots } from './hotspots.js';
import { PARTS_STYLE, Parts } from './parts.js';
import { renderOnServer } from './server-render.js';
import { warmUpModel } from './warm-up.js';
import { ANIMATION_ATTRIBUTES, Animator, installAnimationApi } from './animation.js';

// the terms of a model's first preview (worker.js useTerms: flat, local, shadows, reflection,
// refraction, depth, one sample per light)
const PREVIEW_TERMS = [0, 1, 0, 1, 1, 0, 1];

const MAX_DPR = 2;
const STYLE = `
:host { display: block; position: relative; width: 480px; height: 360px; overflow: hidden;
  background: #e6e6e6; contain: content; font: 13px system-ui, sans-serif; }
canvas, .poster { position: absolute; inset: 0; width: 100%; height: 100%; }
canvas { touch-action: none; cursor: grab; }
canvas:active { cursor: grabbing; }
.poster { object-fit: contain; }
[hidden] { display: none !important; }
.bar { position: absolute; left: 8px; bottom: 8px; display: flex; gap: 6px; }
.bar select, .bar input { font: inherit; }
.error { position: absolute; inset: auto 8px 8px 8px; padding: 8px; background: #fff3f0;
  color: #8a1c0c; border: 1px solid #e3a393; white-space: pre-wrap; }
${CAMERA_STYLE}${PARTS_STYLE}${HOTSPOT_STYLE}`;

// The wasm module, compiled once as this script loads: the page and the workers of every viewer
// instantiate it (they get it posted), so it is neither fetched nor compiled again, and the code
// each function is compiled to is shared.
const wasmUrl = new URL('../pkg/sahne_wasm_bg.wasm', import.meta.url);
const wasmModule = WebAssembly.compileStreaming(fetch(wasmUrl))
  // a server that does not send application/wasm
  .catch(() => fetch(wasmUrl).then((r) => r.arrayBuffer()).then((b) => WebAssembly.compile(b)));
// the page shows pixels with the wasm module's 8-bit sRGB thresholds, exactly as the CLI's PNG
const thresholds = wasmModule.then((module) => init({ module_or_path: module }))
  .then(() => setThresholds(srgb8Thresholds()));

let nextId = 0;
let nextKey = 0;

/** model-viewer's `tone-mapping` values as the format's `render.tone_map`: `neutral` (its
 * default) and `commerce` are the Khronos PBR Neutral mapper, `aces` ACES, `none`/`linear`
 * none; any other value (`agx`, `reinhard`, ...) falls back to neutral. */
export function toneMapOf(value) {
  const v = (value || '').trim().toLowerCase();
  if (v === 'aces') return 'aces';
  if (v === 'none' || v === 'linear') return 'none';
  return 'neutral';
}

/** model-viewer's `exposure` (a linear factor, default 1) as stops (`render.exposure`):
 * log2(exposure); `null` for no change (absent, 1, not a positive number). */
export function exposureStops(value) {
  if (value === null || value === undefined || String(value).trim() === '') return null;
  const x = Number(value);
  if (!(x > 0) || !Number.isFinite(x)) return null;
  return Math.log2(x);
}

/** The studio options of the display attributes: `exposure`, `tone_map`. */
function displayOptions(el) {
  const o = { tone_map: toneMapOf(el.getAttribute('tone-mapping')) };
  const stops = exposureStops(el.getAttribute('exposure'));
  if (stops !== null && stops !== 0) o.exposure = stops;
  return o;
}

/** The environment image's URL: `skybox-image`, else `environment-image`; null for the
 * built-in studio (`neutral`, `legacy`, or neither). */
function environmentUrl(el) {
  for (const a of ['skybox-image', 'environment-image']) {
    const v = (el.getAttribute(a) || '').trim();
    if (v && v !== 'neutral' && v !== 'legacy') return v;
  }
  return null;
}

export class SahneViewer extends CameraElement {
  static observedAttributes = ['src', 'variant', 'color-material', 'color', 'poster', 'auto-rotate',
    'server', 'samples', 'orbit', 'zoom', 'background', 'environment-image', 'skybox-image', 'exposure',
    'tone-mapping', 'integrator', 'orientation', 'scale', ...CAMERA_ATTRIBUTES, ...ANIMATION_ATTRIBUTES];

  constructor() {
    super();
    // focusing the element focuses its canvas, which takes the keys
    const root = this.attachShadow({ mode: 'open', delegatesFocus: true });
    root.innerHTML = `<style>${STYLE}</style><canvas part="canvas"></canvas>
      <img class="poster" part="poster" alt="" hidden>${PROMPT_HTML}
      <div class="bar" part="controls"><select part="variants" aria-label="Variant" hidden></select>
      <input type="color" part="color" aria-label="Colour" hidden></div>
      <div class="error" part="error" role="alert" hidden></div>`;
    this.canvas = root.querySelector('canvas');
    this.posterEl = root.querySelector('.poster');
    this.variantEl = root.querySelector('select');
    this.colorEl = root.querySelector('input');
    this.errorEl = root.querySelector('.error');
    this.variantEl.addEventListener('change', () => { this.variant = this.variantEl.value; });
    this.colorEl.addEventListener('input', () => this.setAttribute('color', this.colorEl.value));
    this.initCamera(root, this.canvas);
    this.gestures = new Gestures(this.canvas, this);
    // part-click, part-hover, highlight-parts (parts.js); hotspots (hotspots.js)
    this.picker = new Parts(this, this.canvas, root);
    this.hotspots = new Hotspots(this, this.canvas, root);
    // a new size renders again at that size, with the same view
    new ResizeObserver(() => {
      const [w, h] = this.size();
      const f = this.progressive && this.progressive.frame;
      if (this.doc && f && (f.spec.width !== w || f.spec.height !== h)) this.render();
    }).observe(this);
    this.model = null; // what the file offers: { variants, materials, warnings, triangles }
    this.doc = null; // the studio scene, as the workers built it
    this.view = null; // the camera (js/camera.js), moved by orbit, zoom and pan
    this.timings = {};
    this.colors = {}; // material key -> colour, from setColor()
    this.looks = new Looks(); // parts and textures, from setMaterial() and the others
    this.loadGen = 0;
    this.buildGen = 0;
    this.serverGen = 0;
    this.dragging = false;
    this.anim = new Animator(this); // animation.js: animation-name, play(), currentTime, ...
  }

  connectedCallback() {
    if (!this.pool) {
      this.poolAt = performance.now();
      // the workers skip their own warm-up (a scene of spheres): warmUp() gives them a model
      this.pool = new Pool(Math.max(1, Math.min(navigator.hardwareConcurrency || 2, 8)),
        new URL('../js/worker.js?warm-up=none', import.meta.url), { module: wasmModule });
      this.pool.onFatal = (msg) => this.fail(msg);
      this.progressive = new Progressive(this.canvas, this.pool);
      this.progressive.onStatus = (f) => this.onStatus(f);
      if (!this.hasAttribute('server')) this.warmUp();
    }
    if (this.getAttribute('src') && this.loadedSrc !== this.getAttribute('src')) this.load();
    else if (this.progressive.frame && this.progressive.frame.state === 'cancelled') this.render(); // moved
  }

  disconnectedCallback() {
    if (this.progressive) this.progressive.cancel();
    // taken off the page, not moved (which connects it again at once): its workers end
    queueMicrotask(() => { if (!this.isConnected) this.stop(); });
  }

  /** Ends the workers and all that is under way; connected again, the element starts anew. */
  stop() {
    if (!this.pool) return;
    this.loadGen++;
    this.buildGen++;
    this.serverGen++;
    if (this.abort) this.abort.abort();
    if (this.serverAbort) this.serverAbort.abort();
    this.camera.stop();
    this.anim.halt();
    clearTimeout(this.spinTimer);
    clearTimeout(this.promptTimer);
    this.spinTimer = null;
    this.progressive.cancel();
    this.pool.terminate();
    this.pool = null;
    this.loadedSrc = null;
    this.sceneId = null;
    this.doc = null;
  }

  attributeChangedCallback(name, old, value) {
    if (old === value) return;
    if (this.anim.attributeChanged(name, value)) return;
    if (CAMERA_ATTRIBUTES.includes(name)) {
      this.cameraAttributeChanged(name, value);
      return;
    }
    if (name === 'poster') {
      this.posterEl.src = value || '';
      this.posterEl.hidden = !value || this.dataset.state === 'done' || this.progressive?.frame?.drawn;
      return;
    }
    if (name === 'color-material') this.colorEl.hidden = !value;
    if (name === 'color' && value) this.colorEl.value = /^#[0-9a-f]{6}$/i.test(value) ? value : this.colorEl.value;
    if (!this.isConnected || !this.pool) return;
    if (name === 'src') this.load();
    else if (name === 'environment-image' || name === 'skybox-image') this.loadEnvironment().then(() => this.rebuild());
    else if (name === 'auto-rotate') this.spin(this.progressive.frame);
    else if (name === 'server') this.render();
    else if (name === 'orbit' || name === 'zoom') {
      this.framingOrbit = this.getAttribute('camera-orbit');
      this.rebuild({ reframe: true });
    }
    else this.rebuild();
  }

  // ---- the JS API ----

  /** The names of the file's material variants. */
  get variants() { return this.model ? this.model.variants.slice() : []; }
  get variant() { return this.getAttribute('variant') || ''; }
  set variant(v) { if (v) this.setAttribute('variant', v); else this.removeAttribute('variant'); }
  /** The file's materials: { index, key, name, color, textured }. */
  get materials() { return this.model ? this.model.materials.map((m) => ({ ...m })) : []; }
  get autoRotate() { return this.hasAttribute('auto-rotate'); }
  set autoRotate(on) { this.toggleAttribute('auto-rotate', !!on); }

  /** The view around the model: { azimuth, elevation (degrees), distance, target }. */
  get orbit() {
    if (!this.view) return null;
    const off = sub(this.view.position, this.view.lookAt);
    const r = length(off);
    return { azimuth: (Math.atan2(off[0], off[2]) * 180) / Math.PI,
      elevation: (Math.asin(Math.max(-1, Math.min(1, off[1] / r))) * 180) / Math.PI,
      distance: r, target: this.view.lookAt.slice() };
  }

  /** Sets the view at once (azimuth, elevation degrees; distance; missing ones kept), inside
   * the limits (camera-element.js). */
  set orbit(o) {
    const cur = this.camera.current();
    if (!cur || !o || !this.camera.frame) return;
    const goal = { ...cur };
    if (o.azimuth !== undefined) goal.theta = o.azimuth * DEG;
    if (o.elevation !== undefined) goal.phi = (90 - o.elevation) * DEG;
    if (o.distance !== undefined) goal.radius = o.distance;
    this.camera.setGoal(goal, 'none', { jump: true });
  }

  /** The file's parts (mesh primitives in node order): { index, key, name (its node's),
   * material (glTF index or null) }. A part's name or `#index` is its key in the calls below. */
  get parts() { return this.model ? this.model.parts.map((p) => ({ ...p })) : []; }

  /** Replaces the base colour of material `key` (its name, or `#index`) with `color`
   * ("#rrggbb" sRGB, or [r, g, b] linear); null restores the file's. Resolves when the
   * picture shows it. */
  setColor(key, color) {
    this.checkKey('material', key);
    if (color === null || color === undefined) delete this.colors[key]; else this.colors[key] = color;
    return this.change();
  }

  /** Part `part` shows glTF material `material` (name or `#index`) in every variant; null
   * gives it its own again. Resolves when the picture shows it. */
  setMaterial(part, material) {
    this.checkKey('part', part);
    if (material !== null && material !== undefined) this.checkKey('material', material);
    this.looks.setMaterial(part, material);
    return this.change();
  }

  /** The emissive factor of part `part`'s material becomes `color` ("#rrggbb" sRGB, [r, g, b]
   * linear; [0, 0, 0] turns it off; null: the file's). Resolves when the picture shows it. */
  setEmissive(part, color) {
    this.checkKey('part', part);
    this.looks.setEmissive(part, color);
    return this.change();
  }

  /** Shows or hides part `part`. Resolves when the picture shows it. */
  setVisible(part, visible) {
    this.checkKey('part', part);
    this.looks.setVisible(part, visible);
    return this.change();
  }

  /** Texture `slot` (baseColor, emissive, metallicRoughness, normal; or model-viewer's
   * baseColorTexture, ...) of material `material` becomes `image` (an <img>, a canvas, an
   * OffscreenCanvas, an ImageBitmap, ImageData, a Blob or a URL); null gives back the file's.
   * Resolves when the picture shows it. */
  async setTexture(material, slot, image) {
    this.checkKey('material', material);
    await this.looks.setTexture(material, slot, image);
    return this.change();
  }

  /** Throws a TypeError for a part or material key the loaded model does not have (before a
   * model is loaded, the build that uses it reports it as the element's error). */
  checkKey(what, key) {
    if (!this.model) return;
    const list = what === 'part' ? this.model.parts : this.model.materials;
    const k = String(key);
    const m = /^#(\d+)$/.exec(k);
    if (m ? Number(m[1]) < list.length : list.some((x) => x.name === k)) return;
    const names = [...new Set(list.map((x) => x.name).filter(Boolean))].map((n) => `\`${n}\``);
    throw new TypeError(`${this.files ? this.files.file : 'the model'} has no ${what} \`${k}\`; its ${what}s are ${names.join(', ') || 'unnamed'} (or \`#0\` to \`#${list.length - 1}\`)`);
  }

  /** Builds the studio again for a change of the API and resolves (true) when the picture
   * shows it; rejects with the build's error (the element shows it too). */
  async change() {
    // a build started meanwhile has this change too: the picture that counts is the last's
    let b = this.rebuild();
    for (;;) {
      await b;
      if (b === this.lastBuild) break;
      b = this.lastBuild;
    }
    if (this.buildError) throw new Error(this.buildError);
    return this.whenShown();
  }

  /** Resolves (true) once the current picture is on the canvas whole (its first preview or
   * pass), following a newer picture that replaced it first; false when there is none. */
  whenShown() {
    if (this.hasAttribute('server')) return this.whenDone();
    const f = this.progressive && this.progressive.frame;
    if (!f || !f.shown) return Promise.resolve(false);
    return Promise.race([f.shown, f.done]).then((ok) => {
      const now = this.progressive && this.progressive.frame;
      return ok || (now && now !== f ? this.whenShown() : false);
    });
  }

  /** The part of the model under client position (x, y): part-click's detail without the
   * client position (see web/README.md), or null. */
  pickPart(clientX, clientY) { return this.picker.pickAt(clientX, clientY); }

  /** model-viewer's: moves hotspot `name` to `position` and/or `normal` ("x y z" as
   * data-position, [x, y, z] or {x, y, z} metres). */
  updateHotspot(config) { this.hotspots.update(config); }

  /** model-viewer's: a promise of `{ position, normal, uv }` of the model under client
   * position (x, y) (model space; the normal faces the camera; uv TEXCOORD_0 or null), or of
   * null off the model. */
  positionAndNormalFromPoint(clientX, clientY) { return this.picker.pickAt(clientX, clientY).then(Hotspots.surfaceOf); }

  /** model-viewer's: a promise of the surface under client position (x, y) as a string, "NODE
   * PRIMITIVE A B C WA WB WC" (see web/README.md), or of null off the model. */
  surfaceFromPoint(clientX, clientY) { return this.picker.pickAt(clientX, clientY).then((h) => (h && h.surface) || null); }

  /** Moves the camera (a js/camera.js view) at once and renders (fires camera-change, source
   * 'none'). */
  setView(v) {
    this.camera.stop();
    this.showView(v, 'none');
  }

  /** Frames the model again as the studio fits it now (as model-viewer's: after `orientation`
   * or `scale` changed once the model showed, the view is kept until this is called).
   * Resolves when the picture shows it. */
  async updateFraming() {
    const b = this.rebuild({ reframe: true });
    await b;
    return this.whenShown();
  }

  /** Back to the studio's framing. */
  resetView() {
    if (this.doc) this.setView(viewFromArray(this.fileView));
  }

  /** Resolves when the current picture is complete (true) or replaced (false). */
  whenDone() {
    if (this.serverFrame) return this.serverFrame;
    const f = this.progressive && this.progressive.frame;
    return f ? f.done : Promise.resolve(false);
  }

  /** The picture as ImageData (8-bit sRGB, as the CLI's PNG). */
  image() {
    return this.canvas.getContext('2d').getImageData(0, 0, this.canvas.width, this.canvas.height);
  }

  /** The studio scene (JSON document) as it renders now: the camera is the current view. */
  scene() {
    if (!this.doc) return null;
    const doc = JSON.parse(JSON.stringify(this.doc));
    const v = this.view;
    doc.camera = { ...doc.camera, position: v.position, look_at: v.lookAt, up: v.up, fov: v.fov };
    [doc.render.width, doc.render.height] = this.size();
    return doc;
  }

  // ---- loading ----

  /** While the model downloads, the workers import, build and render a small one of their own
   * (warm-up.js): a wasm function is compiled on its first call and optimized once it is hot,
   * so the import, the BVH build and the shading are ready by the time the real model comes.
   * The tiles are only rendered while there is nothing else to do. */
  warmUp() {
    const id = `viewer-${++nextId}`;
    const [w, h] = [64, 48];
    // as a model's first preview: untextured, its BVH built the quick way, its tiles traced with
    // the preview's terms
    const fields = { key: 'warm-up', bytes: warmUpModel(), file: 'warm-up.glb', untextured: true,
      options: { width: w, height: h, samples: 1, preview: true } };
    this.pool.loadModel(id, fields).then((reply) => {
      if (!reply.ok || this.files || this.progressive.frame) return;
      // the warm-up exercises the integrator the model will use
      const terms = reply.integrator === 'whitted' ? PREVIEW_TERMS : null;
      const tasks = [];
      for (let y = 0; y < h; y += h / 2) {
        for (let x = 0; x < w; x += w / 2) {
          tasks.push({ id, view: null, terms, layer: 0, w, h, total: 1, x0: x, y0: y, x1: x + w / 2, y1: y + h / 2, s0: 0, s1: 1 });
        }
      }
      this.pool.run(tasks, () => {});
    });
  }

  /** The render size: the element's size in device pixels (at most 2 per CSS pixel). */
  size() {
    const dpr = Math.min(window.devicePixelRatio || 1, MAX_DPR);
    return [Math.max(1, Math.round((this.clientWidth || 480) * dpr)), Math.max(1, Math.round((this.clientHeight || 360) * dpr))];
  }

  /** The studio options (ModelFile.studio) the attributes and setColor() ask for. */
  options() {
    const [width, height] = this.size();
    const o = { width, height, material_colors: { ...this.colors } };
    const samples = parseInt(this.getAttribute('samples'), 10);
    if (samples > 0) o.samples = samples;
    // the studio's framing: camera-orbit as the model came (later changes move the camera in
    // this studio, they do not rebuild it), else the orbit and zoom attributes
    const legacy = {};
    const orbitAttr = (this.getAttribute('orbit') || '').split(',').map(Number);
    if (orbitAttr.length === 2 && orbitAttr.every(Number.isFinite)) legacy.orbit = orbitAttr;
    const zoom = Number(this.getAttribute('zoom'));
    if (zoom > 0) legacy.zoom = zoom;
    Object.assign(o, studioFraming(this.parsedFraming(), legacy));
    if (this.getAttribute('background')) o.background = this.getAttribute('background');
    if (this.variant) o.variant = this.variant;
    const cm = this.getAttribute('color-material'), c = this.getAttribute('color');
    if (cm && c) o.material_colors[cm] = c;
    Object.assign(o, displayOptions(this), this.looks.options());
    const integrator = this.getAttribute('integrator');
    if (integrator === 'whitted' || integrator === 'path') o.integrator = integrator;
    const env = this.env && this.env.name ? this.env : null;
    if (env) o.environment = env.name;
    if (this.hasAttribute('skybox-image')) o.environment_visible = true;
    Object.assign(o, this.anim.options()); // the pose (animation.js)
    // model-viewer's model transforms: the studio fits the model as they place it
    const orientation = this.parsed('orientation', parseOrientation);
    if (orientation) o.orientation = orientation;
    const scale = this.parsed('scale', parseScale);
    if (scale) o.scale = scale;
    return o;
  }

  /** Fetches the image of `skybox-image` (seen and lighting) or else `environment-image` (lighting
   * only); `neutral`, `legacy` or none: the built-in studio. A failed fetch is the element's
   * error, and the studio stands in. */
  async loadEnvironment() {
    const url = environmentUrl(this);
    if ((this.env && this.env.url) === url) return this.env.ready;
    const env = { url, name: null, bytes: null };
    this.env = env;
    env.ready = (async () => {
      if (!url) return;
      try {
        const r = await fetch(new URL(url, document.baseURI));
        if (!r.ok) throw new Error(`HTTP ${r.status}`);
        env.bytes = new Uint8Array(await r.arrayBuffer());
        // the scene names it by its file name (scene() beside it renders in the CLI)
        env.name = decodeURIComponent(new URL(url, document.baseURI).pathname.split('/').pop() || 'environment.hdr');
      } catch (err) {
        if (this.env === env) this.fail(`${url}: cannot fetch the environment image: ${err.message}`);
      }
    })();
    return env.ready;
  }

  /** The camera-orbit the studio frames the model for (parsed once per value). */
  parsedFraming() {
    const value = this.framingOrbit ?? null;
    // the attribute as it is now: the camera's own reading (a bad value warns once)
    if (value === this.getAttribute('camera-orbit')) return this.parsed('camera-orbit', parseOrbit);
    if (!this.framing || this.framing.value !== value) this.framing = { value, orbit: parseOrbit(value) };
    return this.framing.orbit;
  }

  async load() {
    const src = this.getAttribute('src');
    this.loadedSrc = src;
    this.framingOrbit = this.getAttribute('camera-orbit');
    const gen = ++this.loadGen;
    if (this.abort) this.abort.abort();
    this.abort = new AbortController();
    this.progressive.cancel();
    // the parts and textures a page changed belong to the model they were changed on
    if (this.model) this.looks.clear();
    this.model = null;
    this.doc = null;
    this.timings = {};
    this.showError(null);
    this.posterEl.hidden = !this.getAttribute('poster');
    this.dataset.state = 'loading';
    if (!src) return;
    let files;
    try {
      files = await fetchModel(src, document.baseURI, { signal: this.abort.signal });
    } catch (err) {
      if (gen === this.loadGen) this.fail(err.message);
      return;
    }
    if (gen !== this.loadGen) return;
    this.bytesAt = performance.now();
    this.pool.clear(); // the warm-up's tiles
    this.timings.fetchMs = files.fetchMs;
    this.files = files;
    this.modelKey = `model-${++nextKey}`;
    this.view = null;
    this.fullBuilt = false;
    // the workers import a quick copy without textures (decoding them takes most of an import)
    // and show its coarse preview first, then import the model itself
    if (!this.hasAttribute('server')) await this.previewBuild(files);
    if (gen !== this.loadGen) return;
    // (framed again when its preview was the rest pose and the model shows an animation's pose)
    await this.rebuild({ files, reframe: this.anim.reframes() });
  }

  /** Shows a coarse preview of the model imported without its textures (resolves once it is on
   * the canvas, or failed), unless another build came first. */
  async previewBuild(files) {
    const gen = this.buildGen;
    const id = `viewer-${++nextId}`;
    // an import without textures reads no image file: only the buffers are sent (and copied
    // into each worker's memory), not the 7 MB of a shoe's pictures
    // (and its BVH is built the quick way: it is rendered once, small)
    await this.loadEnvironment();
    const fields = { key: `${this.modelKey}-preview`, options: { ...this.options(), preview: true }, untextured: true,
      bytes: files.bytes, file: files.file, assets: files.buffers };
    if (this.env && this.env.name) fields.environment = { name: this.env.name, bytes: this.env.bytes };
    fields.files = this.looks.filesFor(fields.key, true);
    // the first worker to have it renders the preview (the others join when they are done)
    this.trace = { posted: performance.now() };
    const [reply] = await Promise.all([this.pool.loadModel(id, fields, { first: true }), thresholds]);
    if (gen !== this.buildGen || this.fullBuilt || !reply.ok) return;
    this.trace.replied = performance.now();
    // the worker's times are timeOrigin + now
    for (const [k, t] of Object.entries(reply.trace || {})) if (t) this.trace[`worker.${k}`] = t - performance.timeOrigin;
    this.timings.previewImportMs = reply.importMs;
    this.previewing = true;
    this.adopt(id, reply, { imported: true, reframe: true, zoom: fields.options.zoom });
    await new Promise((resolve) => { this.previewShown = resolve; setTimeout(resolve, 2000); });
  }

  /** (Re)builds the studio in the workers, for new options or a new file; keeps the view unless
   * `reframe`. Resolves when this build is shown or given up for a newer one. */
  rebuild(args) {
    const b = this.buildStudio(args);
    this.lastBuild = b;
    return b;
  }

  async buildStudio({ files, reframe = false } = {}) {
    if (!this.files || (!files && !this.doc)) return;
    const gen = ++this.buildGen;
    const id = `viewer-${++nextId}`;
    await this.loadEnvironment();
    if (gen !== this.buildGen) return;
    const fields = { key: this.modelKey, options: this.options() };
    if (files) Object.assign(fields, { bytes: files.bytes, file: files.file, assets: files.assets, images: files.images });
    // the environment image goes to each worker once per import (worker.js keeps it with the model)
    if (this.env && this.env.name) fields.environment = { name: this.env.name, bytes: this.env.bytes };
    fields.files = this.looks.filesFor(fields.key, Boolean(files));
    const [reply] = await Promise.all([this.pool.loadModel(id, fields), thresholds]);
    if (gen !== this.buildGen) return;
    if (!reply.ok) {
      // the workers have the files all the same
      this.buildError = reply.error;
      this.fail(reply.error);
      return;
    }
    this.buildError = null;
    this.showError(null);
    this.pool.retain([id]);
    this.fullBuilt = true;
    this.previewing = false;
    if (files) this.timings.importMs = reply.importMs;
    this.adopt(id, reply, { imported: Boolean(files), reframe, zoom: fields.options.zoom });
  }

  /** Shows the studio scene `id` the workers built (`reply`): a new import when `imported`
   * (the file's variants and materials, and `ready` once per file), the studio's framing when
   * `reframe` or there is no view yet, moved as the camera attributes say (`zoom`: the
   * studio's, the 100% of a camera-orbit radius). */
  adopt(id, reply, { imported, reframe, zoom }) {
    this.sceneId = id;
    this.samples = reply.samples;
    // how the picture is shown and traced: the studio's display and integrator
    this.display = { exposure: reply.exposure || 0, toneMap: reply.toneMap || 'none' };
    this.integrator = reply.integrator || 'path';
    this.stride = reply.stride || 3;
    this.doc = JSON.parse(reply.scene);
    this.fileView = reply.fileView;
    const framed = reframe || !this.view;
    if (framed) {
      this.camera.stop();
      this.view = viewFromArray(reply.fileView);
      this.camera.reframe(this.view, zoom || 1);
      // a radius in metres, a target, a field of view or limits: the camera moves at once
      // (a view that is already there is left exactly the studio's)
      this.camera.applyAttributes({ jump: true, quiet: true });
    }
    // the tiles first: the pickers change the page, and the next read of its layout (the
    // render's size) would wait for a new one
    this.render();
    if (framed) {
      this.dispatchEvent(new CustomEvent('camera-change', { detail: { source: 'none' } }));
      this.schedulePrompt();
    }
    if (imported) {
      const first = !this.model;
      this.model = reply.info;
      this.fillPickers();
      if (first) this.dispatchEvent(new CustomEvent('ready', { detail: { ...reply.info, timings: { ...this.timings } } }));
    }
  }

  fillPickers() {
    const names = this.model.variants;
    this.variantEl.replaceChildren(...names.map((n) => new Option(n, n)));
    this.variantEl.hidden = names.length < 2;
    if (this.variant) this.variantEl.value = this.variant;
    const cm = this.getAttribute('color-material');
    const m = this.model.materials.find((x) => x.key === cm || x.name === cm);
    if (m && !this.getAttribute('color')) this.colorEl.value = m.color;
  }

  // ---- rendering ----

  render() {
    if (!this.sceneId || !this.view) return;
    if (this.hasAttribute('server')) {
      this.renderOnServer();
      return;
    }
    this.serverFrame = null;
    const [width, height] = this.size();
    // A model's first preview traces no shadow rays (the studio's three area lights take 34 of
    // them at every hit, most of a preview's work) and takes each area light as one point at
    // its centre. It only has to show the model soon; the picture that follows has them.
    // (Whitted's terms: a path traced product's preview is a path traced one, 1 sample a pixel)
    const previewTerms = this.bytesAt && this.integrator === 'whitted' ? PREVIEW_TERMS : undefined;
    const f = this.progressive.start({ id: this.sceneId, view: viewToArray(this.view), width, height,
      samples: this.samples, previewTerms, display: this.display, stride: this.stride });
    f.fromBytes = this.bytesAt;
    f.shown = new Promise((resolve) => { f.markShown = resolve; });
    this.dataset.state = 'rendering';
    f.done.then((ok) => {
      // a preview without textures is never the finished picture
      if (!ok || f !== this.progressive.frame || this.previewing) return;
      this.dataset.state = 'done';
      this.dataset.samples = String(f.samplesDone);
      this.timings.renderMs = f.renderMs;
      this.dispatchEvent(new CustomEvent('rendered', { detail: { samples: f.samplesDone, timings: { ...this.timings } } }));
    });
  }

  onStatus(f) {
    if (!f || f !== this.progressive.frame) return;
    if (f.error) this.fail(f.error);
    if (f.drawn) this.posterEl.hidden = true;
    this.dataset.samples = String(f.samplesDone);
    const previewed = f.previewMs !== null || f.samplesDone > 0;
    if (previewed && f.markShown) {
      f.markShown(true);
      f.markShown = null;
    }
    if (f.fromBytes && previewed) {
      // the first picture of a model: from its bytes' arrival to a whole coarse preview
      const at = f.previewMs !== null ? f.t0 + f.previewMs : f.t0 + f.firstFullMs;
      this.timings.firstPreviewMs = at - f.fromBytes;
      // where that time went: ms from the bytes' arrival (see web/tools/viewer-timing.mjs)
      const trace = { ...this.trace, pool: this.poolAt, renderStart: f.t0, firstBand: f.t0 + f.firstDrawMs, preview: at };
      this.timings.trace = Object.fromEntries(Object.entries(trace).map(([k, t]) => [k, Math.round((t - f.fromBytes) * 10) / 10]));
      f.fromBytes = null;
      this.bytesAt = null;
      if (this.previewShown) this.previewShown();
      this.previewShown = null;
      this.dispatchEvent(new CustomEvent('preview', { detail: { timings: { ...this.timings } } }));
    }
    if (previewed) this.spin(f);
  }

  /** Auto-rotate: once the frame has a preview, and auto-rotate-delay ms after the first
   * picture or the user's last touch, turn by rotation-per-second for the time passed, and
   * render again; never while the camera moves to a goal or the page asks for reduced motion. */
  spin(f) {
    if (!this.autoRotate || this.dragging || !this.view || !f || f.spun || this.hasAttribute('server')) return;
    if (f.previewMs === null && f.samplesDone === 0) return;
    if (this.camera.moving || !this.motionAllowed()) return;
    const wait = this.spinWait();
    if (wait > 0) {
      if (!this.spinTimer) {
        this.spinTimer = setTimeout(() => {
          this.spinTimer = null;
          this.spin(this.progressive && this.progressive.frame);
        }, wait);
      }
      return;
    }
    f.spun = true;
    const now = performance.now();
    const dt = this.lastSpin ? Math.min(0.25, (now - this.lastSpin) / 1000) : 1 / 30;
    this.lastSpin = now;
    requestAnimationFrame(() => {
      if (!this.autoRotate || this.dragging || f !== this.progressive.frame || this.camera.moving) return;
      const v = this.camera.constrain(orbit(this.view, this.rotationPerSecond * dt, 0));
      // held at a limit of θ: the picture stays (and refines) rather than starting again
      if (sameState(stateOf(v), stateOf(this.view), 1e-9)) return;
      this.showView(v, 'automatic');
    });
  }

  /** Called by the gestures: a drag stops the spin until it ends (and its delay has passed). */
  onGesture(active) {
    this.dragging = active;
    this.noteInteraction();
    if (!active) this.spin(this.progressive.frame);
  }

  async renderOnServer() {
    const gen = ++this.serverGen;
    this.progressive.cancel();
    this.dataset.state = 'rendering';
    let resolve;
    this.serverFrame = new Promise((r) => { resolve = r; });
    const attr = this.getAttribute('server');
    const endpoint = attr ? new URL('api/render', new URL(attr, document.baseURI).href.replace(/\/?$/, '/'))
      : new URL('../api/render', import.meta.url);
    if (this.serverAbort) this.serverAbort.abort();
    this.serverAbort = new AbortController();
    let r;
    try {
      r = await renderOnServer(endpoint, this.scene(), this.files, { signal: this.serverAbort.signal, extra: this.looks.fileMap() });
    } catch {
      resolve(false);
      return;
    }
    if (gen !== this.serverGen) { resolve(false); return; }
    if (r.error) {
      this.fail(`server: ${r.error}`);
      resolve(false);
      return;
    }
    this.showError(null);
    this.canvas.width = r.bitmap.width;
    this.canvas.height = r.bitmap.height;
    this.canvas.getContext('2d').drawImage(r.bitmap, 0, 0);
    this.posterEl.hidden = true;
    this.dataset.state = 'done';
    this.dataset.samples = String(this.doc.render.samples);
    this.dispatchEvent(new CustomEvent('rendered', { detail: { samples: this.doc.render.samples, server: true } }));
    resolve(true);
  }

  // ---- errors ----

  showError(msg) {
    this.errorEl.hidden = !msg;
    this.errorEl.textContent = msg || '';
  }

  fail(msg) {
    this.showError(msg);
    this.dataset.state = 'error';
    this.dispatchEvent(new CustomEvent('error', { detail: { message: msg } }));
  }
}

installAnimationApi(SahneViewer);

if (!customElements.get('sahne-viewer')) customElements.define('sahne-viewer', SahneViewer);

// The page's state and its one path for every change: a scene (loaded from a file, the gallery,
// a share link, or edited) goes to every worker as text; the picture restarts at once with a
// coarse preview. A scene that fails keeps the last good picture and shows the CLI's message.

import {
  viewFromArray, viewToArray, viewOfSceneText, cloneView, add, sub, scale, length, frame,
} from './camera.js';
import {
  renderSettings, displayOf, toJsonText, newObject, newLight, translateObject, translateLight,
} from './scene-doc.js';
import { sceneToJson, sceneFormat } from '../pkg/sahne_wasm.js';
import { streamOnServer } from './server.js';

const PALETTE = ['#e0533d', '#3d8ee0', '#52c46b', '#e0b43d', '#a15be0', '#e07a3d'];
const r4 = (x) => Math.round(x * 1e4) / 1e4;

const asJsonName = (name) => (name || 'scene').replace(/\.(toml|json)$/i, '') + '.json';

export class App {
  constructor(pool, progressive) {
    this.pool = pool;
    this.progressive = progressive;
    this.canvas = progressive.canvas;
    this.doc = null; // the scene as edited (what the inspector shows)
    this.name = null; // the file name used in messages
    this.assets = new Map();
    this.base = null; // where the scene's files came from (for share links)
    this.loadSeq = 0;
    this.committed = null; // { id, width, height, samples, objects, primitives }
    this.renderId = 0; // the newest scene the workers are asked to render
    this.fileView = null;
    this.view = null; // null: the scene's own camera
    this.selection = null;
    this.serverMode = false;
    this.frame = null;
    this.error = null;
    this.listeners = { change: [], error: [], frame: [] };
    this.editQueued = false;
    progressive.onStatus = (f) => this.emit('frame', f);
  }

  on(event, fn) {
    this.listeners[event].push(fn);
  }

  emit(event, arg) {
    for (const fn of this.listeners[event]) fn(arg);
  }

  get currentView() {
    return this.view || this.fileView;
  }

  /** Loads scene text. `opts`: name (for messages and the format), format, assets (Map path ->
   * Uint8Array), base (where the assets came from), overrides ({width, height, samples, ...}
   * as the CLI's options). Resolves once every worker holds the scene; rejects with an Error
   * whose message is the CLI's text, keeping the last good picture. */
  async loadScene(text, opts = {}) {
    const format = opts.format || sceneFormat(opts.name, text);
    const name = opts.name || `scene.${format}`;
    let doc = null;
    try {
      doc = JSON.parse(sceneToJson(text, format));
    } catch {
      // not even TOML/JSON: the workers' message says where, as the CLI does
    }
    const overrides = opts.overrides || null;
    if (doc && overrides) {
      doc.render = doc.render || {};
      for (const [k, v] of Object.entries(overrides)) if (v != null) doc.render[k === 'maxDepth' ? 'max_depth' : k] = v;
    }
    const info = await this.request({
      text, format, file: name, doc, assets: opts.assets || new Map(), overrides, edit: false,
    });
    this.name = name;
    this.base = opts.base || null;
    this.selection = null;
    this.emit('change', { loaded: true });
    return info;
  }

  /** Applies `mutate(doc)` and re-renders at once (coalesced to one reload per frame). */
  edit(mutate) {
    if (!this.doc) return;
    mutate(this.doc);
    this.emit('change', { edited: true });
    if (this.editQueued) return;
    this.editQueued = true;
    this.queued(() => {
      this.editQueued = false;
      this.reload().catch(() => {});
    });
  }

  /** Lights the scene by the environment image `bytes` (`.hdr` or `.exr`) called `name`: the
   * file joins the scene's files and `[environment]` names it, keeping its intensity, rotation
   * and visibility. Resolves as `loadScene`. */
  setEnvironmentFile(name, bytes) {
    if (!this.doc) return Promise.reject(new Error('no scene to light'));
    const assets = new Map(this.assets || []);
    assets.set(name, bytes);
    const keep = {};
    for (const k of ['intensity', 'rotate', 'visible']) {
      if (this.doc.environment && this.doc.environment[k] !== undefined) keep[k] = this.doc.environment[k];
    }
    this.doc.environment = { file: name, ...keep };
    this.emit('change', { edited: true });
    return this.request({
      text: toJsonText(this.doc), format: 'json', file: asJsonName(this.name), doc: this.doc,
      assets, overrides: null, edit: true,
    });
  }

  /** Sends the edited document to the workers now. */
  reload() {
    return this.request({
      text: toJsonText(this.doc), format: 'json', file: asJsonName(this.name), doc: this.doc,
      assets: this.assets, overrides: null, edit: true,
    });
  }

  /** Sends a scene to the workers; `whenDone` waits for it to be answered. */
  request(r) {
    const p = this.send(r);
    const settled = p.then(() => {}, () => {});
    this.pending = settled;
    settled.then(() => { if (this.pending === settled) this.pending = null; });
    return p;
  }

  async send(r) {
    const id = ++this.loadSeq;
    const assetsChanged = r.assets !== this.assets;
    if (assetsChanged) this.pool.setAssets(r.assets);
    // an edit keeps the view; a new scene starts from its own camera
    const view = r.edit && this.view ? viewToArray(this.view) : null;
    const before = { renderId: this.renderId, view: this.view, fileView: this.fileView };
    // the load goes first: each worker handles its messages in order
    const loaded = this.pool.load(id, r.text, r.format, r.file, view, r.overrides);
    if (r.doc && !this.serverMode) {
      // render at once, before the workers answer: a failed load cancels it
      const rs = renderSettings(r.doc);
      this.renderId = id;
      if (!r.edit) {
        this.view = null;
        this.layer = 0;
        // the new scene's camera at once (the renderer's own), for gestures and the overlay
        this.fileView = cameraOf(r.doc) || this.fileView;
      }
      // the film's floats a pixel as the scene shown last had them (a shadow catcher's sums
      // make them 13): if the workers say otherwise, the frame starts again below
      const stride = (this.committed && this.committed.stride) || 3;
      this.dims = { width: rs.width, height: rs.height, samples: rs.samples, stride };
      this.startFrame(r.doc);
    }
    const reply = await loaded;
    this.loadedAt = performance.now();
    if (id !== this.loadSeq) {
      // a newer request owns the picture now
      if (!reply.ok) throw new Error(reply.error);
      return reply;
    }
    if (!reply.ok) {
      if (assetsChanged) this.pool.setAssets(this.assets);
      this.renderId = before.renderId;
      this.view = before.view;
      this.fileView = before.fileView;
      if (this.committed) this.dims = { ...this.committed };
      if (!this.serverMode) {
        const f = this.progressive.revert();
        this.frame = f || this.progressive.frame;
        this.emit('frame', this.frame);
      }
      this.showError(reply.error);
      throw new Error(reply.error);
    }
    this.committed = { id, width: reply.width, height: reply.height, samples: reply.samples,
      objects: reply.objects, primitives: reply.primitives, maxDepth: reply.maxDepth,
      layers: reply.layers || ['beauty'], integrator: reply.integrator || 'whitted', stride: reply.stride || 3,
      display: { exposure: reply.exposure || 0, toneMap: reply.toneMap || 'none' } };
    if (!r.edit) this.layer = 0;
    this.assets = r.assets;
    this.doc = r.doc || this.doc;
    this.fileView = viewFromArray(reply.fileView);
    this.renderId = id;
    if (!r.edit) this.view = null;
    const ids = [];
    for (let i = id; i <= this.loadSeq; i++) ids.push(i);
    this.pool.retain(ids);
    const d = this.dims;
    this.dims = { width: reply.width, height: reply.height, samples: reply.samples, stride: reply.stride || 3 };
    // the picture started above is right unless the workers found another size or film
    const shown = displayOf(r.doc);
    if (!r.doc || !d || d.width !== reply.width || d.height !== reply.height || d.samples !== reply.samples
      || d.stride !== this.dims.stride
      || shown.exposure !== this.committed.display.exposure || shown.toneMap !== this.committed.display.toneMap
      || this.serverMode) {
      this.startFrame(this.doc);
    }
    this.clearError();
    return reply;
  }

  /** The terms of the Whitted sum the picture traces (the lesson mode): null for all, or
   * `[flat, local, shadows, reflection, refraction, max_depth]` (max_depth 0: the scene's). */
  setTerms(terms) {
    const key = (t) => (t ? t.join(',') : '');
    if (key(terms) === key(this.terms)) return this.frame;
    this.terms = terms ? [...terms] : null;
    return this.startFrame(this.doc);
  }

  /** Shows layer `i` of `committed.layers` (0: the picture; see `sahne render --layers`). */
  setLayer(i) {
    const n = this.committed ? this.committed.layers.length : 1;
    const l = Math.max(0, Math.min(n - 1, i | 0));
    if (l === (this.layer || 0)) return this.frame;
    this.layer = l;
    return this.startFrame(this.doc);
  }

  /** Restarts the picture of the current scene and view. */
  startFrame(doc = this.doc) {
    if (this.serverStream) this.serverStream.abort();
    this.serverStream = null;
    if (!this.dims) return null;
    if (this.serverMode && doc) {
      this.frame = this.serverRender(doc);
      return this.frame;
    }
    const spec = {
      id: this.renderId, view: this.view ? viewToArray(this.view) : null, ...this.dims,
      terms: this.terms || null, layer: this.layer || 0,
      // the layers are linear parts of the sum, shown as `sahne render --layers` writes them
      display: this.layer ? null : doc ? displayOf(doc) : this.committed && this.committed.display,
    };
    this.frame = this.progressive.start(spec);
    this.emit('frame', this.frame);
    return this.frame;
  }

  /** A frame streamed by the server's `POST /api/render/stream` (the view baked into the
   * camera): its tiles are drawn as they arrive, pass after pass of more samples. Any new
   * frame aborts it. On an error the last good picture comes back. */
  serverRender(doc) {
    const before = this.frame;
    if (!before || before.state === 'done') this.good = this.snapshot();
    this.progressive.cancel();
    const f = { server: true, t0: performance.now(), state: 'rendering', samplesDone: 0, rays: 0,
      spec: { ...this.dims }, passes: [], tilesIn: [], tiles: 0 };
    this.frame = f;
    const sent = JSON.parse(JSON.stringify(doc));
    if (this.view) sent.camera = { ...(sent.camera || {}), ...viewToDoc(this.view) };
    const abort = new AbortController();
    this.serverStream = abort;
    this.canvas.dataset.state = 'rendering';
    this.canvas.dataset.samples = '0';
    this.emit('frame', f);
    const ctx = this.progressive.ctx;
    const on = {
      start: (s) => {
        f.spec = { width: s.width, height: s.height, samples: s.samples };
        f.passes = s.passes;
        f.tiles = s.tiles;
        this.progressive.ensureSize(s.width, s.height);
      },
      tile: (t, image) => {
        ctx.putImageData(image, t.x0, t.y0);
        f.tilesIn[t.pass] = (f.tilesIn[t.pass] || 0) + 1;
        // a pass is complete when every tile has sent it (and every pass before it)
        let p = f.passes.indexOf(f.samplesDone) + 1;
        while (p < f.passes.length && f.tilesIn[p] === f.tiles) f.samplesDone = f.passes[p++];
        if (this.canvas.dataset.samples !== String(f.samplesDone)) {
          this.canvas.dataset.samples = String(f.samplesDone);
          this.emit('frame', f);
        }
      },
    };
    f.done = streamOnServer(sent, this.assets, this.name, this.dims, abort.signal, on).then((res) => {
      if (abort.signal.aborted) return false;
      this.serverStream = null;
      f.renderMs = performance.now() - f.t0;
      this.canvas.dataset.state = 'done';
      if (res.error) {
        f.state = 'failed';
        this.restore(this.good);
        this.showError(`server: ${res.error}`);
        this.emit('frame', f);
        return false;
      }
      f.state = 'done';
      f.rays = res.done.rays;
      f.samplesDone = res.done.samples;
      this.canvas.dataset.samples = String(f.samplesDone);
      this.clearError();
      this.emit('frame', f);
      return true;
    }, () => false);
    return f;
  }

  /** The picture on the canvas, to put back with `restore`. */
  snapshot() {
    const c = this.canvas;
    if (!c.width || !c.height) return null;
    return { image: this.progressive.ctx.getImageData(0, 0, c.width, c.height), samples: c.dataset.samples };
  }

  restore(shot) {
    if (!shot) return;
    this.progressive.ensureSize(shot.image.width, shot.image.height);
    this.progressive.ctx.putImageData(shot.image, 0, 0);
    this.canvas.dataset.samples = shot.samples;
  }

  setServerMode(on) {
    this.serverMode = on;
    this.startFrame();
  }

  /** Moves the camera (orbit, zoom, pan): only the camera is rebuilt in the workers. */
  setView(v) {
    this.view = v ? cloneView(v) : null;
    this.emit('change', { view: true });
    if (this.viewQueued) return;
    this.viewQueued = true;
    this.queued(() => {
      this.viewQueued = false;
      this.startFrame();
    });
  }

  resetView() {
    this.setView(null);
  }

  /** Writes the current view into the scene's `camera` (then the view is the scene's own). */
  viewToCamera() {
    if (!this.view || !this.doc) return;
    const v = this.view;
    this.edit((d) => { d.camera = { ...(d.camera || {}), ...viewToDoc(v) }; });
    this.view = null;
  }

  // ------------------------------------------------------------------ editing ----

  select(sel) {
    this.selection = sel;
    this.emit('change', { selection: true });
  }

  /** Adds an object of `type` where the view looks: in front of the surface under the image
   * centre, or at the camera's target. */
  async addObject(type) {
    if (!this.doc) return;
    const v = this.currentView;
    const w = this.dims.width, h = this.dims.height;
    const dist = length(sub(v.lookAt, v.position));
    const size = Math.max(0.05, dist * 0.08);
    const f = frame(v, w, h);
    let at = v.lookAt;
    const hit = await this.pick(w / 2, h / 2);
    if (hit && hit[4] < dist + size) at = sub([hit[0], hit[1], hit[2]], scale(f.forward, size * 1.05));
    const color = PALETTE[(this.doc.objects || []).length % PALETTE.length];
    const material = { color, diffuse: 0.7, specular: 0.3, shininess: 40 };
    let o;
    if (type === 'plane') {
      // a wall behind the target, facing the camera
      o = { type, point: add(v.lookAt, scale(f.forward, dist * 0.6)).map(r4), normal: scale(f.forward, -1).map(r4), material };
    } else {
      o = newObject(type, at, size, material);
      // a disc faces the camera, so that it shows as more than a sliver
      if (type === 'disc') o.normal = scale(f.forward, -1).map(r4);
    }
    this.edit((d) => { (d.objects = d.objects || []).push(o); });
    this.select({ kind: 'object', index: this.doc.objects.length - 1 });
  }

  /** Adds a light of `type` above and beside the camera. */
  addLight(type) {
    if (!this.doc) return;
    const v = this.currentView;
    const f = frame(v, this.dims.width, this.dims.height);
    const dist = length(sub(v.lookAt, v.position));
    const l = newLight(type, v.lookAt, dist * 0.6);
    // above and to the right of the target, a little towards the camera: in view, so that its
    // marker can be dragged
    const at = add(add(add(v.lookAt, scale(f.up, dist * 0.25)), scale(f.right, dist * 0.25)), scale(f.forward, -dist * 0.3));
    if (l.position) l.position = at.map(r4);
    if (type === 'spot') l.look_at = v.lookAt.map(r4);
    this.edit((d) => { (d.lights = d.lights || []).push(l); });
    this.select({ kind: 'light', index: this.doc.lights.length - 1 });
  }

  deleteSelection() {
    const s = this.selection;
    if (!s || !this.doc) return;
    const list = s.kind === 'object' ? this.doc.objects : s.kind === 'light' ? this.doc.lights : null;
    if (!list || !list[s.index]) return;
    this.edit(() => { list.splice(s.index, 1); });
    this.select(null);
  }

  duplicateSelection() {
    const s = this.selection;
    if (!s || !this.doc) return;
    const key = s.kind === 'object' ? 'objects' : s.kind === 'light' ? 'lights' : null;
    if (!key) return;
    const copy = JSON.parse(JSON.stringify(this.doc[key][s.index]));
    if (copy.name) copy.name += ' copy';
    const v = this.currentView;
    const f = frame(v, this.dims.width, this.dims.height);
    const offset = scale(f.right, length(sub(v.lookAt, v.position)) * 0.1);
    if (key === 'objects') translateObject(copy, offset); else translateLight(copy, offset);
    this.edit((d) => { d[key].push(copy); });
    this.select({ kind: s.kind, index: this.doc[key].length - 1 });
  }

  /** `[x, y, z, object, t]` of the hit under canvas pixel position (x, y), or null. */
  pick(x, y) {
    if (!this.committed) return Promise.resolve(null);
    return this.pool.pick(this.renderId, this.view ? viewToArray(this.view) : null, x, y);
  }

  /** Runs `fn` on the next animation frame: many changes in one frame make one new picture. */
  queued(fn) {
    if (!this.nextTick) {
      this.nextTick = new Promise((resolve) => {
        requestAnimationFrame(() => {
          this.nextTick = null;
          resolve();
        });
      });
    }
    this.nextTick.then(fn);
  }

  /** Resolves when the picture of every change made so far is complete (true) or failed. */
  async whenDone() {
    for (;;) {
      if (this.nextTick) await this.nextTick;
      if (this.pending) await this.pending;
      const f = this.frame;
      if (!f) return false;
      const ok = await f.done;
      if (this.frame === f && !this.nextTick && !this.pending) return ok;
    }
  }

  /** The current picture, 8-bit sRGB as the PNG. */
  image() {
    const c = this.canvas;
    return this.progressive.ctx.getImageData(0, 0, c.width, c.height);
  }

  showError(text) {
    this.error = text;
    this.emit('error', text);
  }

  clearError() {
    if (this.error === null) return;
    this.error = null;
    this.emit('error', null);
  }

  /** The document with the current view written into its camera (for share links). */
  docWithView() {
    const d = JSON.parse(JSON.stringify(this.doc));
    if (this.view) d.camera = { ...(d.camera || {}), ...viewToDoc(this.view) };
    return d;
  }
}

/** The shortest decimal that reads back as the same f32: all the renderer keeps of a number. */
function r6(x) {
  const f = Math.fround(x);
  for (let p = 6; p <= 9; p++) {
    const y = Number(f.toPrecision(p));
    if (Math.fround(y) === f) return y;
  }
  return f;
}

/** A view as the format's camera keys, each value exactly the f32 the workers render with. */
export function viewToDoc(v) {
  return {
    position: v.position.map(r6), look_at: v.lookAt.map(r6), up: v.up.map(r6), fov: r6(v.fov),
    aperture: r6(v.aperture), focus_distance: r6(v.focus),
  };
}

/** The view of a document's camera as the renderer makes it, or null when it is not valid. */
function cameraOf(doc) {
  try {
    return viewOfSceneText(JSON.stringify({ version: doc.version, camera: doc.camera || {} }), 'json');
  } catch {
    return null;
  }
}

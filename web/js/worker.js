// One render worker: its own wasm instance, one Renderer per scene version, tiles on demand.
// Replies to every message that asks for one, errors included (an async exception in a module
// worker would otherwise vanish).

import init, { Renderer, ModelFile, srgb8Rgba } from '../pkg/sahne_wasm.js';
import { tileIn, tileOut } from './film.js';

// A tiny scene loaded and rendered at start-up: the engine compiles and optimizes the
// renderer's hot code then, not during the first real render.
const WARM_UP = `version = 1
[render]
width = 16
height = 16
samples = 2
[camera]
position = [0, 1, 4]
look_at = [0, 0.5, 0]
[materials.glass]
color = [1, 1, 1]
reflection = 0.2
transparency = 0.8
ior = 1.5
specular = 0.5
[[objects]]
type = "plane"
normal = [0, 1, 0]
material = { color = { type = "checker", even = [0.9, 0.9, 0.9], odd = [0.1, 0.1, 0.1] }, reflection = 0.2 }
[[objects]]
type = "sphere"
center = [0, 0.5, 0]
radius = 0.5
material = "glass"
[[objects]]
type = "box"
min = [0.8, 0, -0.5]
max = [1.4, 0.6, 0.1]
[[objects]]
type = "disc"
center = [-1, 0.5, 0]
normal = [0, 0, 1]
radius = 0.4
[[lights]]
type = "point"
position = [2, 4, 3]
[[lights]]
type = "area"
position = [-2, 4, 2]
u = [1, 0, 0]
v = [0, 0, 1]
samples = [2, 2]
`;

const WARM_UP_SIZE = 128;
const WARM_UP_PAD = 800;

// times for <sahne-viewer>'s trace, comparable with the page's: timeOrigin + now
const clock = () => performance.timeOrigin + performance.now();
const startup = { start: clock() };
const params = new URL(import.meta.url).searchParams;
// `wasm=posted`: the pool posts the module, compiled once for all its workers, as the first
// message (null: fetch it here after all)
const posted = params.get('wasm') === 'posted'
  ? new Promise((resolve) => {
    self.addEventListener('message', (ev) => { if (ev.data.type === 'wasm') resolve(ev.data.module); });
  })
  : Promise.resolve(null);
const ready = posted.then((module) => init(module ? { module_or_path: module } : undefined)).then(() => {
  startup.wasm = clock();
  // `warm-up=none`: the page warms the worker up itself (<sahne-viewer>, with a model)
  if (params.get('warm-up') === 'none') return;
  try {
    // a function is compiled on its first call and optimized once it has run enough: a
    // picture of 128x128 pixels makes the engine optimize the shading now, not during the
    // first render. An empty scene of WARM_UP_PAD comment lines is read first: reading TOML
    // text is then hot enough to be optimized now too (else a real scene's load sets that
    // off during its first render; docs/benchmarks.md, "Figures behind the code's shape").
    new Renderer('version = 1\n' + '# warm-up: reading comments\n'.repeat(WARM_UP_PAD), 'toml', undefined, 'warm-up.toml', undefined).free();
    const r = new Renderer(WARM_UP, 'toml', undefined, 'warm-up.toml', undefined);
    for (let y = 0; y < WARM_UP_SIZE; y += 16) {
      for (let x = 0; x < WARM_UP_SIZE; x += 16) srgb8Rgba(r.renderTile(WARM_UP_SIZE, WARM_UP_SIZE, 2, x, y, x + 16, y + 16, 0, 2), 2);
    }
    r.free();
  } catch (err) {
    console.warn('warm-up failed', err);
  }
});
let assets = new Map();
const renderers = new Map(); // scene id -> { r: Renderer, view: string | null }
let model = null; // the glTF model of <sahne-viewer>: { key, m: ModelFile, importMs }
let models = Promise.resolve(); // its messages, one after the other

function useView(entry, view) {
  const key = view ? view.join(',') : null;
  if (key === entry.view) return;
  if (view) entry.r.setView(Float32Array.from(view)); else entry.r.resetView();
  entry.view = key;
}

function useTerms(entry, terms) {
  const key = terms ? terms.join(',') : null;
  if (key === (entry.terms ?? null)) return;
  if (terms && terms[0] === 'path') {
    // a path traced lesson step: the path tracer at that depth limit
    entry.r.setPathDepth(terms[1]);
  } else {
    entry.r.setPathDepth(0);
    const t = terms || [0, 1, 1, 1, 1, 0];
    entry.r.setTerms(!!t[0], !!t[1], !!t[2], !!t[3], !!t[4], t[5], !!t[6]);
  }
  entry.terms = key;
}

function useLayer(entry, layer) {
  const l = layer || 0;
  if (l === (entry.layer || 0)) return;
  entry.r.setLayer(l);
  entry.layer = l;
}

function scene(id) {
  const e = renderers.get(id);
  if (!e) throw new Error(`scene ${id} is not loaded in this worker`);
  return e;
}

// <sahne-viewer>'s images, decoded by the browser: { width, height, data (RGBA), alpha }.
async function decodeImages(files) {
  const out = new Map();
  await Promise.all([...(files || [])].map(async ([index, bytes]) => {
    try {
      const bmp = await createImageBitmap(new Blob([bytes]), { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
      const ctx = new OffscreenCanvas(bmp.width, bmp.height).getContext('2d', { willReadFrequently: true });
      ctx.drawImage(bmp, 0, 0);
      const d = ctx.getImageData(0, 0, bmp.width, bmp.height);
      bmp.close();
      out.set(index, { width: d.width, height: d.height, data: d.data, alpha: false });
    } catch {
      // left to the importer, which names what is wrong with the image
    }
  }));
  return out;
}

async function loadModel(m) {
  try {
    if (m.bytes) {
      if (model) model.m.free();
      model = null;
      const t0 = performance.now();
      // a quick import for the first preview uses no image at all
      const images = m.untextured ? new Map() : await decodeImages(m.images);
      const mf = new ModelFile(m.bytes, m.file, m.assets, images, Boolean(m.untextured));
      model = { key: m.key, m: mf, importMs: performance.now() - t0 };
      m.imported = clock();
    }
    if (!model || model.key !== m.key) throw new Error(`model ${m.key} is not imported in this worker`);
    // the studio's environment image (<sahne-viewer environment-image>), kept with the model
    if (m.environment && m.environment.bytes && !model.m.hasEnvironment(m.environment.name)) {
      model.m.addEnvironment(m.environment.name, m.environment.bytes);
    }
    // images that replace textures (<sahne-viewer> setTexture), each sent once, kept likewise
    for (const f of m.files || []) model.m.addFile(f.name, f.bytes);
    const options = JSON.stringify(m.options || {});
    const r = model.m.renderer(options);
    const scene = model.m.studio(options);
    const e = { r, view: null };
    renderers.set(m.id, e);
    if (m.view) useView(e, m.view);
    const trace = { ...startup, taken: m.taken, imported: m.imported, built: clock() };
    postMessage({ type: 'loaded', id: m.id, ok: true, width: r.width(), height: r.height(),
      samples: r.samples(), fileView: Array.from(r.fileView()), scene,
      integrator: r.integratorName(), exposure: r.exposure(), toneMap: r.toneMap(), stride: r.sumStride(),
      info: JSON.parse(model.m.info()), importMs: model.importMs, trace });
  } catch (err) {
    postMessage({ type: 'loaded', id: m.id, ok: false, error: String(err && err.message || err) });
  }
}

/** The running sums and squares of tile `m` in the shared `film`, once the pass before `m`
 * is in it (another worker may be rendering it: tiles are taken in order, so it is under way). */
function sharedInputs(m, film) {
  const [tile, passes] = m.after;
  for (;;) {
    const done = Atomics.load(film.done, tile);
    if (done >= passes) break;
    Atomics.wait(film.done, tile, done, 1000);
  }
  return tileOut(film.acc, film.sq, film.width, m, film.stride);
}

/** Puts tile `m`'s new running sums into the shared `film` and says its pass is done. */
function shareOutputs(m, film, data, squares) {
  if (data) tileIn(film.acc, film.sq, film.width, m, data, squares, film.stride);
  Atomics.store(film.done, m.tile, m.pass + 1);
  Atomics.notify(film.done, m.tile);
}

/** Renders tile `m` of its scene: [the reply's fields, the buffers to transfer]. A task that
 * continues a tile (`m.after`) takes the tile's running sums from `m.sums` and `m.squares`, or
 * from the job's shared `film`, and its reply holds the tile's new running sums. */
function renderTile(m, film = null) {
  let data = null, squares = null;
  try {
    const e = scene(m.id);
    useView(e, m.view);
    useTerms(e, m.terms);
    useLayer(e, m.layer);
    const inputs = m.after && film ? sharedInputs(m, film) : m;
    const t0 = performance.now();
    data = m.after
      ? e.r.continueTile(m.w, m.h, m.total, m.x0, m.y0, m.x1, m.y1, m.s0, m.s1, inputs.sums, inputs.squares)
      : e.r.renderTile(m.w, m.h, m.total, m.x0, m.y0, m.x1, m.y1, m.s0, m.s1);
    // a pixel's first samples are all it has so far: their 8-bit sRGB comes from here, and
    // the page's main thread only copies it to the canvas (through the scene's exposure and
    // tone map: the same bytes as srgb8Rgba when they change nothing)
    const rgba = m.s0 === 0 ? (m.layer ? srgb8Rgba(data, m.s1 - m.s0, e.r.sumStride()) : e.r.displayRgba(data, m.s1 - m.s0)) : null;
    // the core film's squares, for the error estimate and the tile's next pass
    squares = m.squares ? e.r.lastSquares() : null;
    if (film && m.pass !== undefined) shareOutputs(m, film, data, squares);
    const transfer = [data.buffer];
    if (rgba) transfer.push(rgba.buffer);
    if (squares) transfer.push(squares.buffer);
    return [{ data, rgba, squares, rays: e.r.lastRays(), ms: performance.now() - t0 }, transfer];
  } catch (err) {
    // the tile's next pass must not wait for ever (the frame fails with this error)
    if (film && m.pass !== undefined && !data) shareOutputs(m, film, null, null);
    return [{ error: String(err && err.message || err) }, []];
  }
}

// A job's tiles go back in batches, at most BATCH_MS apart while tiles are taken (each message
// costs the page's main thread a task), at once for a task marked `now` (the coarse preview) or
// an error, and when no tile is left.
const BATCH_MS = 40;

// Between two tiles the worker lets its other messages in (a pick, the next scene, a newer job):
// a macrotask through a channel of its own, which is not clamped as nested timeouts are.
const turns = new MessageChannel();
const waiting = [];
turns.port1.onmessage = () => waiting.shift()();
const nextTurn = () => new Promise((resolve) => {
  waiting.push(resolve);
  turns.port2.postMessage(0);
});

async function runJob(m) {
  const { job, tasks, claim, film } = m;
  let items = [], transfer = [], since = performance.now();
  const send = (last) => {
    postMessage({ type: 'tiles', job, items, last }, transfer);
    items = [];
    transfer = [];
    since = performance.now();
  };
  for (;;) {
    // no tile while this worker imports a model (<sahne-viewer>): the others take them
    await models;
    const i = Atomics.add(claim, 0, 1);
    if (i >= tasks.length) break;
    const t = tasks[i];
    const [reply, buffers] = renderTile(t, film);
    items.push({ i, ...reply });
    transfer.push(...buffers);
    if (t.now || reply.error || performance.now() - since >= BATCH_MS) send(false);
    await nextTurn();
  }
  send(true);
}

const handlers = {
  wasm() {}, // taken before `ready`
  assets(m) { assets = m.files; },
  load(m) {
    try {
      const r = new Renderer(m.text, m.format, assets, m.file, m.overrides || undefined);
      const e = { r, view: null };
      renderers.set(m.id, e);
      if (m.view) useView(e, m.view);
      postMessage({ type: 'loaded', id: m.id, ok: true, width: r.width(), height: r.height(),
        samples: r.samples(), maxDepth: r.maxDepth(), layers: JSON.parse(r.layerNames()),
        integrator: r.integratorName(), exposure: r.exposure(), toneMap: r.toneMap(), stride: r.sumStride(), fileView: Array.from(r.fileView()), objects: r.objectCount(),
        primitives: r.primitiveCount() });
    } catch (err) {
      postMessage({ type: 'loaded', id: m.id, ok: false, error: String(err && err.message || err) });
    }
  },
  // A glTF model's studio scene (<sahne-viewer>): imports the model when `bytes` come with
  // it (every worker imports its own copy, in parallel; the browser decodes its JPEG and PNG
  // images), then builds the studio for `options`. One at a time, in order.
  model(m) {
    m.taken = clock();
    models = models.then(() => loadModel(m));
  },
  retain(m) {
    for (const [id, e] of renderers) {
      if (!m.ids.includes(id)) { e.r.free(); renderers.delete(id); }
    }
  },
  tile(m) {
    const [reply, transfer] = renderTile(m);
    postMessage({ type: 'tile', task: m.task, ...reply }, transfer);
  },
  // A job (pool.js, shared mode): the tiles of a frame, claimed one at a time through the
  // shared counter `claim` by every worker of the pool until none is left or the job is
  // cancelled (the counter set past the end).
  job(m) {
    runJob(m);
  },
  raytree(m) {
    try {
      const e = scene(m.id);
      useView(e, m.view);
      const tree = JSON.parse(e.r.rayTree(m.x, m.y, m.sample));
      const far = 1e4;
      const seg = (a, b) => {
        const s = e.r.projectSegment(Float32Array.from([...a, ...b]));
        return s ? Array.from(s) : null;
      };
      const along = (a, d) => a.map((o, i) => o + d[i] * far);
      if (tree.integrator === 'path') {
        // a sampled path: the camera ray, each vertex's light sample and BSDF ray, the end
        const vs = tree.vertices;
        tree.seg = seg(tree.origin, vs.length ? vs[0].point : tree.end.point || along(tree.origin, tree.direction));
        vs.forEach((v, i) => {
          if (v.light && v.light.outcome !== 'no_sample' && v.light.outcome !== 'skipped') {
            v.light.seg = seg(v.point, v.light.point || along(v.point, v.light.direction));
          }
          if (v.bsdf && i + 1 < vs.length) v.bsdf.seg = seg(v.point, vs[i + 1].point);
        });
        const last = vs.length ? vs[vs.length - 1].point : null;
        const end = tree.end;
        if (last && end.point) end.seg = seg(last, end.point);
        else if (last && end.direction) end.seg = seg(last, along(last, end.direction));
        postMessage({ type: 'pick', req: m.req, hit: { tree } });
        return;
      }
      // each ray as a segment of the image: to its light (shadow rays), its hit, or far away
      const project = (n) => {
        const end = n.kind === 'shadow'
          ? (n.shadow && n.shadow.light_point) || n.origin.map((o, i) => o + n.direction[i] * far)
          : n.hit ? n.hit.point : n.origin.map((o, i) => o + n.direction[i] * far);
        const s = e.r.projectSegment(Float32Array.from([...n.origin, ...end]));
        n.seg = s ? Array.from(s) : null;
        n.children.forEach(project);
      };
      project(tree);
      postMessage({ type: 'pick', req: m.req, hit: { tree } });
    } catch (err) {
      postMessage({ type: 'pick', req: m.req, hit: { error: String(err && err.message || err) } });
    }
  },
  // <sahne-viewer>'s parts and hotspots (viewer/parts.js, viewer/hotspots.js), once the model's
  // studio `id` is built: the part under film point (x, y) of a w x h film (pickPart's JSON), the
  // part under every pixel of an iw x ih image of that view (partIds), and which of `points`
  // (6 numbers each: model-space position and normal) the camera sees (pointsVisible)
  partPick(m) {
    answerOnModel(m, (e) => {
      const json = e.r.pickPart(m.w, m.h, m.x, m.y);
      return [json ? JSON.parse(json) : null, []];
    });
  },
  partIds(m) {
    answerOnModel(m, (e) => {
      const ids = e.r.partIds(m.w, m.h, m.iw, m.ih);
      return [{ width: m.iw, height: m.ih, ids }, [ids.buffer]];
    });
  },
  visible(m) {
    answerOnModel(m, (e) => {
      const v = e.r.pointsVisible(m.w, m.h, Float32Array.from(m.points));
      return [v, [v.buffer]];
    });
  },
  pick(m) {
    try {
      const e = scene(m.id);
      useView(e, m.view);
      const h = e.r.hitPoint(m.x, m.y);
      postMessage({ type: 'pick', req: m.req, hit: h ? Array.from(h) : null });
    } catch (err) {
      postMessage({ type: 'pick', req: m.req, hit: null, error: String(err && err.message || err) });
    }
  },
};

/** Answers request `m` (a `pick` reply: `hit`) with `fn(scene)` = [value, transfer] once the
 * models before it are imported, in the view `m.view`; null and `error` when it fails. */
function answerOnModel(m, fn) {
  models.then(() => {
    try {
      const e = scene(m.id);
      useView(e, m.view);
      const [hit, transfer] = fn(e);
      postMessage({ type: 'pick', req: m.req, hit }, transfer);
    } catch (err) {
      postMessage({ type: 'pick', req: m.req, hit: null, error: String(err && err.message || err) });
    }
  });
}

self.onmessage = async (ev) => {
  try {
    await ready;
  } catch (err) {
    postMessage({ type: 'fatal', error: `could not start the wasm module: ${err && err.message || err}` });
    return;
  }
  const m = ev.data;
  const h = handlers[m.type];
  if (h) h(m); else postMessage({ type: 'fatal', error: `unknown message ${m.type}` });
};

ready.then(() => postMessage({ type: 'ready' }),
  (err) => postMessage({ type: 'fatal', error: `could not start the wasm module: ${err && err.message || err}` }));

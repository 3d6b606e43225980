// The worker pool: one module Worker per core, each with its own wasm instance. Scenes are
// loaded into every worker. A frame's tiles are a job: in a cross-origin isolated page (COOP and
// COEP, so SharedArrayBuffer exists) every worker gets the job's whole list and the workers claim
// tiles themselves, in order, through a shared counter (Atomics.add), and post what they rendered
// in batches: no worker waits for the main thread, which reads a few messages a frame instead of
// one per tile. Elsewhere the tiles are handed out from one queue, a few in flight per worker, so
// no worker waits for a message round trip between tiles.

// Each worker has at least IN_FLIGHT tiles, and more (up to MAX_IN_FLIGHT) while the tiles it
// holds come to less than AHEAD_MS of work by the pool's recent cost per pixel sample. The main
// thread of a busy page (canvas commits, layout) can take several milliseconds to read a reply;
// a worker holding only the next tile then waits. Tiles of a cancelled frame are still rendered,
// so the lead is kept short: an edit's preview waits about AHEAD_MS behind them, and at most
// MAX_IN_FLIGHT tiles (the cost per pixel may be a lighter scene's, just after a switch).
const IN_FLIGHT = 2;
const MAX_IN_FLIGHT = 8;
const AHEAD_MS = 20;

/** Shared tile claiming works in a cross-origin isolated page. */
export const canShare = () => typeof SharedArrayBuffer === 'function' && globalThis.crossOriginIsolated === true;

/** The running sums that the workers of a shared pool pass each other between a tile's passes:
 * `acc` (`stride` floats a pixel, film.js) and `sq` (1) of a `width x height` image, and
 * `done[tile]`, the passes of each tile in them (the workers wait on it with `Atomics.wait`). */
export function sharedFilm(width, height, tiles, stride = 3) {
  const f32 = (n) => new Float32Array(new SharedArrayBuffer(4 * n));
  return { width, stride, acc: f32(stride * width * height), sq: f32(width * height), done: new Int32Array(new SharedArrayBuffer(4 * Math.max(1, tiles))) };
}

/** A tile's work in pixel samples. */
const workOf = (t) => (t.x1 - t.x0) * (t.y1 - t.y0) * (t.s1 - t.s0);

export class Pool {
  /** `count` workers of `url`. With `module` (a compiled `WebAssembly.Module`, or a promise of
   * one), the workers instantiate that module instead of fetching and compiling their own: it is
   * compiled once, and its compiled code is shared by all of them. */
  constructor(count, url = new URL('./worker.js', import.meta.url), { module, shared = canShare() } = {}) {
    this.workers = [];
    this.queue = [];
    // with `shared`, the workers claim the tiles of a job themselves (see `run`)
    this.shared = shared && canShare();
    this.jobs = new Map(); // job id -> { tasks, onDone, claim, open }
    this.job = null; // the job whose tiles are still being claimed
    this.pending = new Map(); // task id -> { task, worker, onDone }
    this.loads = new Map(); // scene id -> { replies, resolve }
    this.picks = new Map();
    this.seq = 0;
    this.msPerWork = 0; // worker milliseconds per pixel sample, a running mean of the replies
    this.onFatal = (msg) => console.error(msg);
    const ready = [];
    if (module) {
      url = new URL(url);
      url.searchParams.set('wasm', 'posted');
    }
    for (let i = 0; i < count; i++) {
      const w = new Worker(url, { type: 'module', name: `sahne-${i}` });
      const slot = { w, inflight: 0, ahead: 0, loading: 0, index: i, tiles: 0 };
      ready.push(new Promise((resolve, reject) => {
        slot.ready = resolve;
        slot.fail = reject;
      }));
      w.onmessage = (ev) => this.onMessage(slot, ev.data);
      w.onerror = (ev) => {
        const msg = `worker ${i}: ${ev.message || 'failed to start'}`;
        slot.fail(new Error(msg));
        this.onFatal(msg);
      };
      this.workers.push(slot);
    }
    this.ready = Promise.all(ready);
    // without a module (it failed to compile), each worker fetches its own
    if (module) Promise.resolve(module).catch(() => null).then((m) => this.broadcast({ type: 'wasm', module: m }));
  }

  /** Ends the workers: nothing more is answered. */
  terminate() {
    this.clear();
    for (const s of this.workers) s.w.terminate();
  }

  get size() {
    return this.workers.length;
  }

  broadcast(msg) {
    for (const s of this.workers) s.w.postMessage(msg);
  }

  setAssets(files) {
    this.broadcast({ type: 'assets', files });
  }

  /** Loads scene `id` in every worker; resolves with the first reply once all agree. */
  load(id, text, format, file, view, overrides) {
    return new Promise((resolve) => {
      this.loads.set(id, { replies: [], resolve });
      this.broadcast({ type: 'load', id, text, format, file, view, overrides });
    });
  }

  /** Loads the studio scene `id` of a glTF model in every worker (see worker.js `model`):
   * `fields` = { key, options, view, and with a new model file, bytes, file, assets }. Resolves
   * once all agree, or with the first reply when `first`. A worker takes no tile while it
   * imports a model, so the first to be done renders alone until the others are. */
  loadModel(id, fields, { first = false } = {}) {
    return new Promise((resolve) => {
      this.loads.set(id, { replies: [], resolve, first, model: true });
      for (const s of this.workers) s.loading++;
      this.broadcast({ type: 'model', id, ...fields });
    });
  }

  /** Frees every scene but `ids` in the workers. */
  retain(ids) {
    this.broadcast({ type: 'retain', ids });
  }

  /** `[x, y, z, object, t]` under film point (x, y) of scene `id`, or null. */
  pick(id, view, x, y) {
    const req = ++this.seq;
    return new Promise((resolve) => {
      this.picks.set(req, resolve);
      this.workers[0].w.postMessage({ type: 'pick', req, id, view, x, y });
    });
  }

  /** Asks the first worker `type` (worker.js) about scene `id` in `view` with `fields`;
   * resolves with its answer (null when it failed). */
  ask(type, id, view, fields) {
    const req = ++this.seq;
    return new Promise((resolve) => {
      this.picks.set(req, resolve);
      this.workers[0].w.postMessage({ type, req, id, view, ...fields });
    });
  }

  /** The model's part under film point (x, y) of a `w x h` film of studio `id` (the JSON of
   * wasm `pickPart`), or null. */
  pickPart(id, view, w, h, x, y) {
    return this.ask('partPick', id, view, { w, h, x, y });
  }

  /** `{ width: iw, height: ih, ids }`: the part under every pixel (Int32Array, -1: none) of an
   * `iw x ih` image of the view of a `w x h` film of studio `id`. */
  partIds(id, view, w, h, iw, ih) {
    return this.ask('partIds', id, view, { w, h, iw, ih });
  }

  /** A Uint8Array: 1 for each point of `points` (6 numbers each: model-space position and
   * normal) that the camera of a `w x h` film of studio `id` sees. */
  pointsVisible(id, view, w, h, points) {
    return this.ask('visible', id, view, { w, h, points });
  }

  /** The ray tree of sample `sample` of pixel (x, y) of scene `id`: `{ tree }` (the JSON of
   * `sahne raytree --json`, each node with `seg`: its ray in image pixels, or null) or
   * `{ error }`. */
  rayTree(id, view, x, y, sample) {
    const req = ++this.seq;
    return new Promise((resolve) => {
      this.picks.set(req, resolve);
      this.workers[0].w.postMessage({ type: 'raytree', req, id, view, x, y, sample });
    });
  }

  /** Replaces the tiles to render with `tasks`; `onDone(task, reply)` gets each result. A task
   * with `now` is posted back as soon as it is rendered; others may wait for a batch.
   *
   * A task with `after` continues the running sums of an earlier task's tile (`after` =
   * `[tile, passes]`: it needs `passes` passes of tile `tile` done first). With `film` (made by
   * `sharedFilm` when the pool is `shared`) the workers hand each other the sums through it;
   * else `film.ready(task)` says whether a task may go yet and `film.inputs(task)` gives its
   * `{ sums, squares }`, both asked when the task is handed out. */
  run(tasks, onDone, film = null) {
    this.clear();
    if (!this.shared) {
      this.queue = tasks.map((t) => ({ t, onDone }));
      this.film = film;
      this.pump();
      return;
    }
    // claim[0]: the next task to take; every worker takes tasks until it is past the end
    const claim = new Int32Array(new SharedArrayBuffer(4));
    const job = { id: ++this.seq, tasks, onDone, claim, open: this.workers.length };
    this.jobs.set(job.id, job);
    this.job = job;
    this.broadcast({ type: 'job', job: job.id, tasks, claim, film: film && film.shared });
  }

  /** Drops the tiles not taken yet; the ones being rendered still report, to their own
   * `onDone`. */
  clear() {
    this.queue = [];
    this.film = null;
    if (this.job) {
      // past the end: the workers' next claim finds nothing (Atomics.add returns the old
      // value); `claimed` is how many tiles they had taken, all still to be reported
      const n = this.job.tasks.length;
      this.job.claimed = Math.min(n, Atomics.exchange(this.job.claim, 0, n));
      this.job = null;
    }
  }

  /** May worker `s` take one more tile? */
  wants(s) {
    if (s.inflight >= MAX_IN_FLIGHT) return false;
    return s.inflight < IN_FLIGHT || (this.msPerWork > 0 && s.ahead * this.msPerWork < AHEAD_MS);
  }

  pump() {
    // one tile at a time to the worker with the least work ahead, so that all of them run dry
    // at about the same time at the end of a frame; none to a worker that imports a model
    while (this.queue.length) {
      let s = null;
      for (const x of this.workers) {
        if (!x.loading && this.wants(x) && (!s || x.ahead < s.ahead)) s = x;
      }
      if (!s) break;
      // the first task that may go: one that continues a tile waits for the tile's last pass
      const k = this.film ? this.queue.findIndex(({ t }) => !t.after || this.film.ready(t)) : 0;
      if (k < 0) break;
      const [{ t, onDone }] = this.queue.splice(k, 1);
      const task = ++this.seq;
      const work = workOf(t);
      this.pending.set(task, { t, s, onDone, work });
      s.inflight++;
      s.ahead += work;
      const inputs = t.after && this.film ? this.film.inputs(t) : null;
      s.w.postMessage({ type: 'tile', task, ...t, ...inputs });
    }
  }

  onMessage(slot, m) {
    switch (m.type) {
      case 'ready': slot.ready(); break;
      case 'fatal': slot.fail(new Error(m.error)); this.onFatal(m.error); break;
      case 'loaded': {
        const l = this.loads.get(m.id);
        if (!l) break;
        l.replies.push(m);
        if (l.first && l.replies.length === 1) l.resolve(m);
        if (l.model) {
          slot.loading--;
          this.pump();
        }
        if (l.replies.length === this.workers.length) {
          this.loads.delete(m.id);
          l.resolve(l.replies.find((r) => !r.ok) || l.replies[0]);
        }
        break;
      }
      case 'pick': {
        const r = this.picks.get(m.req);
        this.picks.delete(m.req);
        if (r) r(m.hit);
        break;
      }
      case 'tiles': {
        // a batch of a job's tiles, in the order this worker rendered them
        const job = this.jobs.get(m.job);
        if (!job) break;
        if (m.last && --job.open === 0) this.jobs.delete(m.job);
        slot.tiles += m.items.length;
        job.received = (job.received || 0) + m.items.length;
        for (const r of m.items) job.onDone(job.tasks[r.i], r);
        break;
      }
      case 'tile': {
        const p = this.pending.get(m.task);
        this.pending.delete(m.task);
        slot.inflight--;
        slot.tiles++;
        if (p) {
          slot.ahead -= p.work;
          if (p.work > 0 && m.ms > 0) {
            const c = m.ms / p.work;
            this.msPerWork = this.msPerWork ? 0.8 * this.msPerWork + 0.2 * c : c;
          }
        }
        this.pump();
        if (p) p.onDone(p.t, m);
        // the tile's next pass may go now
        if (this.film) this.pump();
        break;
      }
      default: break;
    }
  }
}

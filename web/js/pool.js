// The worker pool: one module Worker per core, each with its own wasm instance. Scenes are
// loaded into every worker; tiles are handed out from one queue, a few in flight per worker, so
// no worker waits for a message round trip between tiles.

const IN_FLIGHT = 2;

export class Pool {
  /** `count` workers of `url`. With `module` (a compiled `WebAssembly.Module`, or a promise of
   * one), the workers instantiate that module instead of fetching and compiling their own: it is
   * compiled once, and its compiled code is shared by all of them. */
  constructor(count, url = new URL('./worker.js', import.meta.url), { module } = {}) {
    this.workers = [];
    this.queue = [];
    this.pending = new Map(); // task id -> { task, worker, onDone }
    this.loads = new Map(); // scene id -> { replies, resolve }
    this.picks = new Map();
    this.seq = 0;
    this.onFatal = (msg) => console.error(msg);
    const ready = [];
    if (module) {
      url = new URL(url);
      url.searchParams.set('wasm', 'posted');
    }
    for (let i = 0; i < count; i++) {
      const w = new Worker(url, { type: 'module', name: `sahne-${i}` });
      const slot = { w, inflight: 0, loading: 0, index: i };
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
    for (const s of this.workers) s.w.terminate();
    this.queue = [];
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

  /** Replaces the queue with `tasks`; `onDone(task, reply)` gets each result. */
  run(tasks, onDone) {
    this.queue = tasks.map((t) => ({ t, onDone }));
    this.pump();
  }

  /** Drops the queued tiles; the ones in flight still report, to their own `onDone`. */
  clear() {
    this.queue = [];
  }

  pump() {
    for (const s of this.workers) {
      while (s.inflight < IN_FLIGHT && this.queue.length && !s.loading) {
        const { t, onDone } = this.queue.shift();
        const task = ++this.seq;
        this.pending.set(task, { t, s, onDone });
        s.inflight++;
        s.w.postMessage({ type: 'tile', task, ...t });
      }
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
      case 'tile': {
        const p = this.pending.get(m.task);
        this.pending.delete(m.task);
        slot.inflight--;
        this.pump();
        if (p) p.onDone(p.t, m);
        break;
      }
      default: break;
    }
  }
}

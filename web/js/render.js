// Progressive rendering into the canvas: a coarse preview (1 sample at 1/4 or 1/8 of the
// resolution), then the full image at 1 sample, then more samples by the core's pass schedule
// (`render::Passes`: 1, 1, 2, 4, 8, 16, 16, ... at a time) until the scene's `render.samples`.
// Each pixel's linear sums, sum of squared luminances and sample count are kept (the core
// film's sums, squares and counts), shown as 8-bit sRGB exactly as the CLI's PNG (through the
// scene's exposure and tone map), and the film's error estimate after each pass.

import { encodeRect } from './srgb.js';
import { sharedFilm } from './pool.js';
import { tileIn, tileOut } from './film.js';
import { passEnds, displayRgbaCounts, relativeError } from '../pkg/sahne_wasm.js';

// Tiles are 64 pixels square; the first full pass of a scene whose last preview says a tile
// that size takes longer than SMALL_TILE_MS comes in tiles of 32, so that it still fills in
// steadily. (Each tile costs the page's main thread a message and a copy; small tiles in a
// light scene cost more than they show.)
const TILE_SMALL = 32;
const TILE = 64;
const SMALL_TILE_MS = 50;

// While a pass comes in, its tiles reach the canvas at most every DRAW_MS (and when the pass
// completes, at once): every change of the canvas costs the page a frame (the main thread's
// commit, the compositor), which on a machine with as many cores as workers takes the CPU
// from the workers. (The coarse preview is up by then; a light scene's first full pass is
// complete before the next draw.)
const DRAW_MS = 200;

/** The preview's divisor: about 160 pixels across, between 1 (no preview) and 8. */
export function previewLevel(width) {
  const l = 2 ** Math.round(Math.log2(width / 160));
  return Math.max(1, Math.min(8, l));
}

// A preview should take about this long in the workers; a scene whose last preview took longer
// gets a coarser one (down to 1/32), so edits stay interactive in heavy scenes too.
const PREVIEW_BUDGET_MS = 25;

function adaptiveLevel(width, height, msPerPixel, workers) {
  let level = previewLevel(width);
  if (level === 1 || !msPerPixel) return level;
  const pixels = (l) => Math.round(width / l) * Math.round(height / l);
  while (level < 32 && (pixels(level) * msPerPixel) / workers > PREVIEW_BUDGET_MS) level *= 2;
  return level;
}

/** Sample ranges of the full-resolution passes, the core's schedule (`passEnds`, as the CLI
 * and the server's stream): [0,1), [1,2), [2,4), [4,8), [8,16), [16,32), [32,48), ... up to n. */
export function passRanges(n) {
  let s = 0;
  return Array.from(passEnds(Math.max(1, n)), (e) => {
    const r = [s, e];
    s = e;
    return r;
  });
}

/** Whether a display (`{ exposure, toneMap }`, or null) changes nothing: the page then encodes
 * with the exact sRGB thresholds, else through the wasm module (`displayRgbaCounts`). */
export const plainDisplay = (d) => !d || ((d.exposure || 0) === 0 && (d.toneMap || 'none') === 'none');

function tilesByDistance(w, h, size) {
  const tiles = [];
  for (let y = 0; y < h; y += size) {
    for (let x = 0; x < w; x += size) {
      tiles.push([x, y, Math.min(w, x + size), Math.min(h, y + size)]);
    }
  }
  const cx = w / 2, cy = h / 2;
  const d = (t) => ((t[0] + t[2]) / 2 - cx) ** 2 + ((t[1] + t[3]) / 2 - cy) ** 2;
  return tiles.sort((a, b) => d(a) - d(b));
}

export class Progressive {
  constructor(canvas, pool) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.pool = pool;
    this.frame = null;
    this.last = null; // the last frame that completed
    this.gen = 0;
    this.onStatus = () => {};
    this.previewCanvas = document.createElement('canvas');
    this.previewCost = 0; // worker milliseconds per preview pixel, from the last preview
    this.drawMs = DRAW_MS;
    this.lastPaint = 0;
    this.paintTimer = null;
    this.paintFrame = null;
  }

  /** Starts rendering `spec` = { id, view, width, height, samples; optional: terms, layer,
   * preview (false: none), previewTerms (the preview's own terms), display ({ exposure (stops),
   * toneMap }: how the main thread encodes accumulated pixels, as the scene's own display) };
   * returns the frame, whose
   * `done` promise settles with true when complete, false when cancelled or failed. */
  start(spec) {
    this.cancel();
    const gen = ++this.gen;
    const { width: w, height: h, samples: n } = spec;
    const f = {
      gen, spec, t0: performance.now(), rays: 0, mainMs: 0, previewMs: null, firstDrawMs: null, firstFullMs: null, renderMs: null,
      samplesDone: 0, drawn: false, state: 'rendering', error: null,
      // the film's estimated relative error after the last complete pass (null: unknown yet)
      relError: null,
      // the pixels' sums, squares and sample counts (made when a tile needs them), the later
      // passes' RGBA8, and the tiles not on the canvas yet
      acc: null, sq: null, counts: null, image: null, dirty: [],
    };
    f.done = new Promise((resolve) => { f.resolve = resolve; });
    const tasks = [];
    const base = { id: spec.id, view: spec.view, terms: spec.terms || null, layer: spec.layer || 0 };
    const level = spec.preview === false ? 1 : adaptiveLevel(w, h, this.previewCost, this.pool.size);
    if (level > 1) {
      const pw = Math.max(1, Math.round(w / level)), ph = Math.max(1, Math.round(h / level));
      f.preview = { w: pw, h: ph, level, remaining: 0, workMs: 0 };
      const bands = Math.max(1, Math.min(ph, this.pool.size * 2));
      for (let b = 0; b < bands; b++) {
        const y0 = Math.floor((b * ph) / bands), y1 = Math.floor(((b + 1) * ph) / bands);
        if (y1 > y0) {
          // `now`: each band comes back as soon as it is rendered (pool.js)
          tasks.push({ ...base, terms: spec.previewTerms || base.terms, kind: 'preview', now: true, w: pw, h: ph, total: 1, x0: 0, y0, x1: pw, y1, s0: 0, s1: 1 });
          f.preview.remaining++;
        }
      }
    }
    // Each tile's passes continue its running sums (`after`: the tile's passes before), as the
    // core's film does, so that the picture is the CLI's to the bit. One tile size for the
    // whole frame: smaller in a scene whose tiles take long, so that it fills in steadily.
    const small = this.previewCost * TILE * TILE > SMALL_TILE_MS;
    const tiles = tilesByDistance(w, h, small ? TILE_SMALL : TILE);
    f.tilePasses = new Int32Array(tiles.length); // passes of each tile in `acc`
    f.passes = passRanges(n).map(([s0, s1], p) => {
      tiles.forEach(([x0, y0, x1, y1], tile) => {
        // `squares`: the film's squares come back too (the error estimate), when there is more
        // than one sample
        tasks.push({ ...base, kind: 'full', pass: p, tile, after: p > 0 ? [tile, p] : null,
          w, h, total: n, x0, y0, x1, y1, s0, s1, squares: n > 1 });
      });
      return { s0, s1, remaining: tiles.length };
    });
    this.frame = f;
    this.canvas.dataset.state = 'rendering';
    this.canvas.dataset.samples = '0';
    delete this.canvas.dataset.error;
    let film = null;
    if (f.passes.length > 1) {
      film = this.pool.shared ? { shared: sharedFilm(w, h, tiles.length, spec.stride || 3) } : {
        ready: (t) => f.tilePasses[t.after[0]] >= t.after[1],
        inputs: (t) => this.tileInputs(f, t),
      };
    }
    this.pool.run(tasks, (t, reply) => this.onTile(f, t, reply), film);
    this.status();
    return f;
  }

  cancel() {
    const f = this.frame;
    this.flush();
    if (f && f.state === 'rendering') {
      f.state = 'cancelled';
      this.pool.clear();
      f.resolve(false);
    }
  }

  /** After a failed frame (a scene that did not load): the previous picture stands. */
  revert() {
    const f = this.frame;
    this.flush();
    if (f && f.state === 'rendering') {
      f.state = 'failed';
      this.pool.clear();
      f.resolve(false);
    }
    if (this.last && f && !f.drawn) {
      this.frame = this.last;
      this.canvas.dataset.state = 'done';
      this.canvas.dataset.samples = String(this.last.samplesDone);
      this.status();
      return this.last;
    }
    if (this.last) return this.start(this.last.spec);
    this.canvas.dataset.state = 'done';
    return null;
  }

  ensureSize(w, h) {
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
  }

  onTile(f, t, reply) {
    if (f.state !== 'rendering' || f.gen !== this.gen) return;
    if (reply.error) {
      f.state = 'failed';
      f.error = reply.error;
      this.pool.clear();
      f.resolve(false);
      this.status();
      return;
    }
    const m0 = performance.now();
    f.rays += reply.rays;
    this.ensureSize(f.spec.width, f.spec.height);
    const before = [f.drawn, f.previewMs, f.samplesDone];
    if (!f.drawn) f.firstDrawMs = performance.now() - f.t0;
    f.drawn = true;
    if (t.kind === 'preview') this.onPreview(f, t, reply.data, reply);
    else this.onFull(f, t, reply.data, reply.rgba, reply.squares);
    f.mainMs += performance.now() - m0;
    if (f.passes.every((p) => p.remaining === 0)) {
      f.state = 'done';
      f.renderMs = performance.now() - f.t0;
      this.last = f;
      this.canvas.dataset.state = 'done';
      f.resolve(true);
      this.status();
    } else {
      // the first picture, a whole preview and a whole pass are shown at once, other tiles later
      this.status(!before[0] || (before[1] === null && f.previewMs !== null) || before[2] !== f.samplesDone);
    }
  }

  onPreview(f, t, data, reply) {
    const p = f.preview;
    p.remaining--;
    p.workMs += reply.ms;
    const tw = t.x1 - t.x0, th = t.y1 - t.y0;
    let img;
    if (reply.rgba) {
      img = new ImageData(new Uint8ClampedArray(reply.rgba.buffer), tw, th);
    } else {
      const d = f.spec.display;
      const px = plainDisplay(d) && (f.spec.stride || 3) === 3 ? null
        : displayRgbaCounts(data, new Uint32Array(tw * th).fill(1), (d && d.exposure) || 0, (d && d.toneMap) || 'none');
      img = px ? new ImageData(new Uint8ClampedArray(px.buffer), tw, th) : new ImageData(tw, th);
      if (!px) encodeRect(data, new Uint32Array(tw * th).fill(1), tw, 0, 0, tw, th, img.data);
    }
    const pc = this.previewCanvas;
    if (pc.width !== p.w || pc.height !== p.h) {
      pc.width = p.w;
      pc.height = p.h;
    } else if (this.previewOf !== f) {
      pc.getContext('2d').clearRect(0, 0, p.w, p.h); // the last frame's preview
    }
    this.previewOf = f;
    pc.getContext('2d').putImageData(img, t.x0, t.y0);
    // scaled onto the canvas by the next flush, once for all the bands that came in by then
    p.dirty = true;
    if (p.remaining === 0) {
      f.previewMs = performance.now() - f.t0;
      this.previewCost = p.workMs / (p.w * p.h);
      // the full tiles that came before it go over it
      this.flush();
    }
  }

  /** The running sums and squares of task `t`'s tile, for its next pass (a pool that is not
   * shared hands them to the worker). */
  tileInputs(f, t) {
    return tileOut(f.acc, f.sq, f.spec.width, t, f.spec.stride || 3);
  }

  onFull(f, t, data, rgba, squares) {
    f.passes[t.pass].remaining--;
    // a reply holds the tile's running sums: a later pass's may come in first (shared pool:
    // the next worker need not wait for this one's batch), and then this one is out of date
    if (f.tilePasses[t.tile] <= t.pass) {
      f.tilePasses[t.tile] = t.pass + 1;
      this.addTile(f, t, data, rgba, squares);
    }
    let done = 0;
    for (const p of f.passes) {
      if (p.remaining) break;
      done = p.s1;
    }
    if (done !== f.samplesDone) {
      // a pass is complete: the canvas shows it as data-samples says
      this.flush();
      f.samplesDone = done;
      if (f.firstFullMs === null) f.firstFullMs = performance.now() - f.t0;
      this.canvas.dataset.samples = String(done);
      if (f.sq && done >= 2) {
        // the core film's estimate (`Film::relative_error`), once a pass: 20 bytes a pixel
        // copied into the module
        f.relError = relativeError(f.acc, f.sq, f.counts) ?? null;
        if (f.relError !== null) this.canvas.dataset.error = f.relError.toFixed(5);
      }
    }
  }

  /** The tile's running sums (and squares) into the film, its pixels now of `t.s1` samples. */
  keepTile(f, t, data, squares) {
    const w = f.spec.width;
    tileIn(f.acc, f.sq, w, t, data, squares, f.spec.stride || 3);
    for (let y = t.y0; y < t.y1; y++) f.counts.fill(t.s1, y * w + t.x0, y * w + t.x1);
  }

  /** Puts a tile's running sums of full-resolution samples (and of the squares of their
   * luminances, when the worker sent them) into the picture. */
  addTile(f, t, data, rgba, squares) {
    const w = f.spec.width, h = f.spec.height, stride = f.spec.stride || 3;
    const tw = t.x1 - t.x0;
    if (squares) f.sq ||= new Float32Array(w * h);
    if (rgba && t.s0 === 0) {
      // the pixels' first samples: the worker's pixels (through the scene's display) go to the
      // canvas as they are, and the sums are kept only if more passes follow
      if (f.passes.length > 1) {
        f.acc ||= new Float32Array(w * h * stride);
        f.counts ||= new Uint32Array(w * h);
        this.keepTile(f, t, data, squares);
      }
      f.dirty.push({ t, img: new ImageData(new Uint8ClampedArray(rgba.buffer), tw, t.y1 - t.y0) });
      return;
    }
    f.acc ||= new Float32Array(w * h * stride);
    f.counts ||= new Uint32Array(w * h);
    f.image ||= new ImageData(w, h);
    this.keepTile(f, t, data, squares);
    const d = f.spec.display;
    if (plainDisplay(d) && stride === 3) {
      encodeRect(f.acc, f.counts, w, t.x0, t.y0, t.x1, t.y1, f.image.data, w);
    } else {
      // exposure and tone map as the core applies them, and a shadow catcher's ratio of all
      // the pixel's samples: the tile's sums through the module
      const th = t.y1 - t.y0;
      const sums = new Float32Array(tw * th * stride), counts = new Uint32Array(tw * th);
      for (let y = t.y0, r = 0; y < t.y1; y++, r += tw) {
        const i = y * w + t.x0;
        sums.set(f.acc.subarray(stride * i, stride * (i + tw)), stride * r);
        counts.set(f.counts.subarray(i, i + tw), r);
      }
      const px = displayRgbaCounts(sums, counts, (d && d.exposure) || 0, (d && d.toneMap) || 'none');
      for (let y = t.y0, r = 0; y < t.y1; y++, r += tw) {
        f.image.data.set(px.subarray(4 * r, 4 * (r + tw)), 4 * (y * w + t.x0));
      }
    }
    f.dirty.push({ t, img: null });
  }

  /** Puts the current frame's tiles that came in since the last time on the canvas. */
  flush() {
    const f = this.frame;
    if (f && f.preview && f.preview.dirty) {
      // the whole preview, scaled at once: bands scaled one by one show seams between them
      const p = f.preview;
      p.dirty = false;
      this.ctx.imageSmoothingEnabled = true;
      this.ctx.drawImage(this.previewCanvas, 0, 0, p.w, p.h, 0, 0, f.spec.width, f.spec.height);
    }
    if (!f || !f.dirty || !f.dirty.length) return;
    // a preview band still to come would cover them: they go on with the preview's last band
    if (f.preview && f.previewMs === null) return;
    for (const { t, img } of f.dirty) {
      if (img) this.ctx.putImageData(img, t.x0, t.y0);
      else this.ctx.putImageData(f.image, 0, 0, t.x0, t.y0, t.x1 - t.x0, t.y1 - t.y0);
    }
    f.dirty = [];
  }

  /** Shows the new tiles and the status at the next animation frame; with `soon` false (a
   * tile came in), not before `drawMs` after the last time. */
  status(soon = true) {
    if (this.paintFrame !== null) return;
    if (this.paintTimer !== null) {
      if (!soon) return;
      clearTimeout(this.paintTimer);
      this.paintTimer = null;
    }
    const paint = () => {
      this.paintTimer = null;
      this.paintFrame = requestAnimationFrame(() => {
        this.paintFrame = null;
        this.lastPaint = performance.now();
        this.flush();
        this.onStatus(this.frame);
      });
    };
    const wait = soon ? 0 : this.lastPaint + this.drawMs - performance.now();
    if (wait > 0) this.paintTimer = setTimeout(paint, wait); else paint();
  }
}

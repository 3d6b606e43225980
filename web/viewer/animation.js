// The animations of <sahne-viewer>, with model-viewer's names: the attributes `animation-name`
// (default: the file's first animation) and `autoplay`; the properties `availableAnimations`,
// `duration`, `currentTime` and `paused`; the methods `play({ repetitions, pingpong })` and
// `pause()`; the events `play`, `pause`, `loop` and `finished`.
//
// A pose is a studio option (`animation`, `animation_time`: wasm ModelFile, the CLI's
// `--animation NAME --animation-time T`, posed by the same code), so each pose is a rebuild of
// the studio in the workers, which re-pose the model they imported (it is not read again).
// While playing, each animation frame (requestAnimationFrame, the time advanced by the wall
// clock) shows the pose at the time passed as a camera move does: a studio whose BVH is built
// the quick way (the `preview` option) and a progressive picture that starts with its coarse
// preview. A pose is asked for only once the picture of the last one has its preview: when the
// workers are behind, frames are dropped, never queued. Paused, the pose at currentTime is built
// the full way and refines to the finished picture. The camera keeps its view while the model
// moves (framed once, at the first pose shown: SahneViewer.load asks reframes()); the studio's
// floor and lights follow the posed model, as the CLI's studio at that time.

/** The attributes this file handles. */
export const ANIMATION_ATTRIBUTES = ['animation-name', 'autoplay'];

// A frame after a long gap (a tab in the background) advances the time by at most this, s.
const MAX_STEP_S = 0.25;

/** Whether frame `f` (js/render.js) shows its whole coarse preview (or a full pass) yet, or
 * is over. */
const previewed = (f) => !f || f.state !== 'rendering' || f.previewMs !== null || f.samplesDone > 0;

export class Animator {
  /** The animation state of viewer `el` (a SahneViewer). */
  constructor(el) {
    this.el = el;
    this.time = 0; // currentTime, seconds
    this.playing = false;
    this.repetitions = Infinity;
    this.pingpong = false;
    this.direction = 1; // +1 forwards, -1 backwards (the second pass of a ping-pong)
    this.loops = 0; // passes done since play()
    this.raf = null;
    this.last = null; // the time of the last animation frame, ms
    this.pending = null; // the pose under way: { t0, time, frame (once built) }
    this.wanted = null; // play()'s options, asked for before the model's animations were known
    this.autoplayed = false;
    this.warned = null; // the animation-name a warning was given for
    this.stats = { shown: 0, dropped: 0, buildMs: [], shownMs: [] }; // for web/tools/viewer-anim-bench.mjs
    el.addEventListener('ready', () => this.onReady());
  }

  /** The file's animations: [{ name, duration }] (the worker's ModelFile.info). */
  get list() {
    return (this.el.model && this.el.model.animations) || [];
  }

  /** The animation shown: { index, name, duration } by `animation-name` (a name, else an index),
   * the first one without it; null when the file has none or not that one (a console warning,
   * once per value). */
  current() {
    const list = this.list;
    if (!list.length) return null;
    const key = this.el.getAttribute('animation-name');
    if (key === null || key.trim() === '') return { index: 0, ...list[0] };
    let i = list.findIndex((a) => a.name === key);
    if (i < 0 && /^\d+$/.test(key.trim()) && Number(key) < list.length) i = Number(key);
    if (i >= 0) return { index: i, ...list[i] };
    if (this.warned !== key) {
      this.warned = key;
      const names = list.map((a) => `"${a.name}"`).join(', ');
      console.warn(`<sahne-viewer>: no animation "${key}" in ${this.el.getAttribute('src')}; its animations are ${names}`);
    }
    return null;
  }

  /** The studio options of the pose: `animation` (its index), `animation_time`, and the quick
   * BVH (`preview`) while playing; none without an animation. */
  options() {
    // before the file's animations are known (its first preview), the rest pose
    this.unposed = !this.el.model;
    const c = this.current();
    if (!c) return {};
    const o = { animation: c.index, animation_time: this.time };
    if (this.playing) o.preview = true;
    this.sent = `${c.index} ${this.time}`;
    return o;
  }

  /** Whether the model's own studio, about to be built, is to be framed again: the preview
   * before it showed the rest pose, this one an animation's pose (framed as the CLI frames
   * `--animation NAME --animation-time T`), and the user has not moved the camera yet. */
  reframes() {
    return Boolean(this.unposed && this.current() && !this.el.interacted);
  }

  get duration() {
    const c = this.current();
    return c ? c.duration : 0;
  }

  get currentTime() { return this.time; }

  /** Moves to `t` seconds (inside [0, duration]; 0 without an animation); paused, that pose
   * is rendered. */
  set currentTime(t) {
    const x = Number(t);
    if (!Number.isFinite(x)) return;
    const c = this.current();
    // a model without that animation stays at 0; before the model is known, the time waits
    if (this.el.model && !c) {
      this.time = 0;
      return;
    }
    this.time = Math.max(0, c ? Math.min(x, c.duration) : x);
    if (!this.playing) this.refine();
  }

  /** Handles one of ANIMATION_ATTRIBUTES (true), or notes a new `src` (false: not handled). */
  attributeChanged(name, value) {
    if (name === 'src') {
      this.halt();
      this.time = 0;
      this.autoplayed = false;
      this.warned = null;
      return false;
    }
    if (name === 'animation-name') {
      this.time = 0;
      this.loops = 0;
      this.direction = 1;
      if (!this.playing) this.refine();
      return true;
    }
    if (name === 'autoplay') {
      if (value !== null && this.el.model) this.autoplay();
      return true;
    }
    return false;
  }

  /** A model (or its first preview) is shown: autoplay, a play() asked for before, or the pose
   * of a build that came before the animations were known. */
  onReady() {
    if (this.el.fullBuilt && this.current()) this.refine();
    if (this.wanted) {
      const w = this.wanted;
      this.wanted = null;
      this.play(w);
    }
    this.autoplay();
  }

  /** `autoplay`: plays once per model, unless the page asks for reduced motion (as
   * auto-rotate). */
  autoplay() {
    if (this.autoplayed || !this.el.hasAttribute('autoplay') || !this.el.motionAllowed()) return;
    if (!this.current()) return;
    this.autoplayed = true;
    this.play();
  }

  /** Plays the animation from currentTime (from the start when it is at the end): each pass
   * (forwards, or with `pingpong` forwards then backwards) is one of `repetitions` (default:
   * for ever), `loop` fires between two and `finished` after the last. No animation: nothing. */
  play({ repetitions = Infinity, pingpong = false } = {}) {
    if (!this.el.model) {
      this.wanted = { repetitions, pingpong };
      return;
    }
    const c = this.current();
    // the render server renders the file as it is: a pose is not in the scene it is sent
    if (!c || !(c.duration > 0) || this.el.hasAttribute('server')) return;
    const n = Number(repetitions);
    this.repetitions = n >= 1 ? Math.floor(n) : Infinity;
    this.pingpong = Boolean(pingpong);
    this.loops = 0;
    if (this.playing) return;
    this.direction = 1;
    if (this.time >= c.duration) this.time = 0;
    this.playing = true;
    this.last = null;
    this.el.dispatchEvent(new CustomEvent('play', { detail: { name: c.name } }));
    this.raf = requestAnimationFrame((now) => this.tick(now));
  }

  /** Stops at currentTime (fires `pause`), whose pose then refines to the finished picture. */
  pause() {
    this.wanted = null;
    if (!this.playing) return;
    this.halt();
    this.el.dispatchEvent(new CustomEvent('pause'));
    this.refine();
  }

  /** Stops playing without an event (the element is stopped or gets another model). */
  halt() {
    this.playing = false;
    this.pending = null;
    if (this.raf !== null) cancelAnimationFrame(this.raf);
    this.raf = null;
  }

  /** Renders the pose at currentTime the full way, once the model's own studio is built (a
   * pose asked for during the load is the one the load builds, or it follows it). */
  refine() {
    const el = this.el;
    if (!el.pool || !el.doc) return;
    if (el.fullBuilt) {
      el.rebuild();
      return;
    }
    // the load's own build is still to come: check what it sent once it is there
    if (this.waiting) return;
    this.waiting = true;
    const check = () => {
      if (!el.pool || !el.isConnected) { this.waiting = false; return; }
      if (!el.fullBuilt) { requestAnimationFrame(check); return; }
      this.waiting = false;
      const c = this.current();
      if (!this.playing && c && this.sent !== `${c.index} ${this.time}`) el.rebuild();
    };
    requestAnimationFrame(check);
  }

  /** One animation frame while playing: the time moves on by the wall clock; the pose at it is
   * asked for when the last one shows, else this frame is dropped. */
  tick(now) {
    this.raf = null;
    if (!this.playing) return;
    const el = this.el;
    if (!el.isConnected || !el.pool) { this.halt(); return; }
    this.raf = requestAnimationFrame((t) => this.tick(t));
    // the time starts once the model's own studio is built (the preview of its import is not it)
    if (!el.fullBuilt || !el.doc) { this.last = now; return; }
    const c = this.current();
    if (!c) { this.halt(); return; }
    const dt = this.last === null ? 0 : Math.min(MAX_STEP_S, Math.max(0, now - this.last) / 1000);
    this.last = now;
    this.advance(dt, c.duration);
    if (!this.playing) return;
    const p = this.pending;
    if (p) {
      if (!p.frame || (p.frame === el.progressive.frame && !previewed(p.frame))) {
        this.stats.dropped++;
        return;
      }
      this.stats.shown++;
      this.stats.buildMs.push(p.built - p.t0);
      this.stats.shownMs.push(now - p.t0);
    }
    this.showPose();
  }

  /** Moves currentTime by `dt` seconds, across the ends of an animation `d` seconds long: a
   * loop wraps (or turns back, ping-pong) and fires `loop`; the last repetition ends there. */
  advance(dt, d) {
    let t = this.time + dt * this.direction;
    while (t > d || t < 0) {
      this.loops++;
      if (this.loops >= this.repetitions) {
        this.time = t > d ? d : 0;
        this.finish();
        return;
      }
      if (this.pingpong) {
        this.direction = -this.direction;
        t = t > d ? 2 * d - t : -t;
      } else {
        t -= d;
      }
      this.el.dispatchEvent(new CustomEvent('loop', { detail: { count: this.loops } }));
    }
    this.time = t;
  }

  /** The last repetition ended: `finished`, and its last pose refines. */
  finish() {
    this.halt();
    this.el.dispatchEvent(new CustomEvent('finished'));
    this.refine();
  }

  /** Rebuilds the studio at the pose of currentTime, quickly, and notes the picture it starts. */
  async showPose() {
    const p = { t0: performance.now(), time: this.time, frame: null, built: null };
    this.pending = p;
    await this.el.rebuild();
    if (this.pending !== p) return;
    p.built = performance.now();
    // (a build overtaken by another one starts no picture: the one shown counts)
    p.frame = this.el.progressive.frame || { state: 'cancelled' };
  }
}

/** Adds the JS API to `cls` (SahneViewer, whose `anim` is its Animator). */
export function installAnimationApi(cls) {
  Object.defineProperties(cls.prototype, {
    /** The names of the file's animations (an unnamed one by its index), in file order. */
    availableAnimations: { get() { return this.anim.list.map((a) => a.name); } },
    /** `animation-name` (the property): the animation to play; '' for the first. */
    animationName: {
      get() { return this.getAttribute('animation-name') || ''; },
      set(v) { if (v) this.setAttribute('animation-name', v); else this.removeAttribute('animation-name'); },
    },
    autoplay: {
      get() { return this.hasAttribute('autoplay'); },
      set(on) { this.toggleAttribute('autoplay', !!on); },
    },
    /** The length of the current animation, seconds (its last keyframe); 0 without one. */
    duration: { get() { return this.anim.duration; } },
    /** The time in the current animation, seconds; setting it shows that pose. */
    currentTime: {
      get() { return this.anim.currentTime; },
      set(t) { this.anim.currentTime = t; },
    },
    /** False while the animation plays. */
    paused: { get() { return !this.anim.playing; } },
    play: { value(options) { this.anim.play(options); }, writable: true, configurable: true },
    pause: { value() { this.anim.pause(); }, writable: true, configurable: true },
  });
}

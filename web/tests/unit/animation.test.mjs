// The animation state of <sahne-viewer> (web/viewer/animation.js) with a stand-in for the
// element: which animation animation-name picks, the pose options, the time's passes, loops,
// ping-pong and the end of the repetitions, and their events. No browser, no wasm.
//   node --test web/tests/unit/
import { test, beforeEach, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { Animator } from '../../viewer/animation.js';

let warnings, frames;
const realWarn = console.warn;
beforeEach(() => {
  warnings = [];
  console.warn = (...a) => warnings.push(a.join(' '));
  // animation frames run only when a test steps them
  frames = [];
  globalThis.requestAnimationFrame = (fn) => frames.push(fn);
  globalThis.cancelAnimationFrame = () => {};
  globalThis.CustomEvent = class { constructor(type, o = {}) { this.type = type; this.detail = o.detail; } };
});
afterEach(() => { console.warn = realWarn; });

/** A stand-in for the element with `animations`, built (no pool: rebuilds are counted). */
function element(animations, attrs = {}) {
  const el = {
    attrs: { src: 'm.glb', ...attrs }, events: [], rebuilds: 0, listeners: {},
    model: { animations }, fullBuilt: true, doc: {}, pool: {}, isConnected: true,
    progressive: { frame: { state: 'done' } },
    getAttribute(k) { return this.attrs[k] ?? null; },
    hasAttribute(k) { return k in this.attrs; },
    addEventListener(t, fn) { this.listeners[t] = fn; },
    dispatchEvent(e) { this.events.push(e.detail && e.detail.count ? `${e.type} ${e.detail.count}` : e.type); },
    motionAllowed() { return true; },
    async rebuild() { this.rebuilds++; },
  };
  return el;
}

const TWO = [{ name: 'walk', duration: 2 }, { name: '1', duration: 0.5 }];

test('animation-name picks by name, then by index; the first without it; an unknown one warns once', () => {
  const el = element(TWO);
  const a = new Animator(el);
  assert.equal(a.current().name, 'walk');
  el.attrs['animation-name'] = '1';
  assert.deepEqual(a.current(), { index: 1, name: '1', duration: 0.5 });
  el.attrs['animation-name'] = '0';
  assert.equal(a.current().index, 0);
  el.attrs['animation-name'] = 'run';
  assert.equal(a.current(), null);
  assert.equal(a.current(), null);
  assert.equal(warnings.length, 1);
  assert.match(warnings[0], /no animation "run" in m\.glb; its animations are "walk", "1"/);
  assert.deepEqual(a.options(), {});
  assert.equal(a.duration, 0);
});

test('the options pose the model at currentTime, clamped to the duration, quick while playing', () => {
  const el = element(TWO);
  const a = new Animator(el);
  a.currentTime = 5;
  assert.deepEqual(a.options(), { animation: 0, animation_time: 2 });
  a.currentTime = -1;
  assert.equal(a.currentTime, 0);
  a.currentTime = 'x';
  assert.equal(a.currentTime, 0, 'not a number: no change');
  assert.equal(el.rebuilds, 2, 'each new time while paused renders its pose');
  a.play();
  assert.deepEqual(a.options(), { animation: 0, animation_time: 0, preview: true });
});

test('time passes by the wall clock and loops for ever by default, with a loop event per pass', () => {
  const el = element(TWO);
  const a = new Animator(el);
  a.play();
  assert.deepEqual(el.events, ['play']);
  const step = (ms) => frames.shift()(ms);
  step(1000); // the first frame starts the clock
  step(1200);
  assert.ok(Math.abs(a.currentTime - 0.2) < 1e-9, `${a.currentTime}`);
  for (let t = 1400; t <= 2400; t += 200) step(t);
  assert.ok(Math.abs(a.currentTime - 1.4) < 1e-9, `${a.currentTime}`);
  for (let t = 2600; t <= 3200; t += 200) step(t);
  assert.ok(Math.abs(a.currentTime - 0.2) < 1e-9, `wrapped: ${a.currentTime}`);
  assert.deepEqual(el.events, ['play', 'loop 1']);
  assert.equal(a.playing, true);
  a.pause();
  assert.deepEqual(el.events, ['play', 'loop 1', 'pause']);
  assert.equal(a.playing, false);
});

test('repetitions end at the end with finished; ping-pong comes back and ends at the start', () => {
  const el = element(TWO, { 'animation-name': '1' });
  const a = new Animator(el);
  a.play({ repetitions: 2 });
  const run = (from, to) => { for (let t = from; t <= to && frames.length; t += 100) frames.shift()(t); };
  run(0, 2000);
  assert.deepEqual(el.events, ['play', 'loop 1', 'finished']);
  assert.equal(a.currentTime, 0.5);
  assert.equal(a.playing, false);
  el.events = [];
  a.play({ repetitions: 2, pingpong: true });
  assert.equal(a.currentTime, 0, 'at the end: from the start');
  run(0, 2000);
  assert.deepEqual(el.events, ['play', 'loop 1', 'finished']);
  assert.equal(a.currentTime, 0);
});

test('play() without an animation does nothing; before the model is known it waits for it', () => {
  const el = element([]);
  const a = new Animator(el);
  a.play();
  a.currentTime = 1;
  assert.equal(a.playing, false);
  assert.equal(a.currentTime, 0);
  assert.equal(el.rebuilds, 0);
  assert.deepEqual(el.events, []);
  const later = element(TWO);
  later.model = null;
  const b = new Animator(later);
  b.play({ repetitions: 1 });
  assert.equal(b.playing, false);
  later.model = { animations: TWO };
  later.listeners.ready();
  assert.equal(b.playing, true);
  assert.equal(b.repetitions, 1);
});

test('autoplay plays once the model is ready, but not when the page prefers reduced motion', () => {
  const el = element(TWO, { autoplay: '' });
  const a = new Animator(el);
  el.listeners.ready();
  assert.equal(a.playing, true);
  const calm = element(TWO, { autoplay: '' });
  calm.motionAllowed = () => false;
  const b = new Animator(calm);
  calm.listeners.ready();
  assert.equal(b.playing, false);
});

// <sahne-viewer>'s animations with model-viewer's names, on a tiny animated glTF the test writes
// (web/tests/lib/anim-model.mjs): currentTime = T then pause gives the picture of
// `sahne render --animation NAME --animation-time T`; availableAnimations and duration are the
// file's; play() advances currentTime (play, loop, finished, pause events; repetitions and
// ping-pong); a model without animations and an unknown animation-name do no harm; autoplay
// plays, unless the page asks for reduced motion.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { assert, assertRegionsMatch, changedIn, cliRender, compare, requireCli } from './lib/helpers.mjs';
import { ANIMATIONS, animatedModelText } from './lib/anim-model.mjs';
import { viewerPicture, withViewer } from './lib/viewer.mjs';

const TEXT = animatedModelText();
// the same model without its animations
const STILL = (() => {
  const doc = JSON.parse(TEXT);
  delete doc.animations;
  return JSON.stringify(doc);
})();
const FILES = { 'turn.gltf': TEXT, 'still.gltf': STILL, 'lifted.gltf': animatedModelText({ lifted: true }) };

/** The files on disk, for the CLI. */
function written() {
  const dir = mkdtempSync(join(tmpdir(), 'sahne-vanim-'));
  for (const [name, text] of Object.entries(FILES)) writeFileSync(join(dir, name), text);
  return dir;
}

/** withViewer's context, whose pages get FILES at tests/fixtures/vanim/NAME (served by the
 * browser context, not from web/), with `options` for the browser context; the console's
 * warnings go to `warnings`. */
function routed(ctx, warnings = [], options = {}) {
  return {
    base: ctx.base,
    browser: {
      async newContext(o) {
        const c = await ctx.browser.newContext({ ...o, ...options });
        await c.route('**/tests/fixtures/vanim/*', (route) => {
          const name = new URL(route.request().url()).pathname.split('/').pop();
          if (!FILES[name]) return route.fulfill({ status: 404, body: '' });
          return route.fulfill({ status: 200, contentType: 'model/gltf+json', body: FILES[name] });
        });
        c.on('console', (m) => { if (m.type() === 'warning') warnings.push(m.text()); });
        return c;
      },
    },
  };
}

const src = 'vanim/turn.gltf';
const CLI_ARGS = ['--width', '160', '--tone-map', 'neutral'];

/** The viewer's next finished picture after `change` (run in the page) has started one. */
async function pictureAfter(page, change, arg) {
  await page.evaluate(() => { document.getElementById('v').dataset.state = 'changing'; });
  await page.evaluate(change, arg);
  return viewerPicture(page);
}

export const tests = [
  {
    name: 'currentTime = T then pause gives the picture of sahne render --animation NAME --animation-time T',
    async run(ctx) {
      requireCli();
      const dir = written();
      const file = join(dir, 'turn.gltf');
      await withViewer(routed(ctx), { src, 'animation-name': 'turn' }, async (page) => {
        const start = await viewerPicture(page);
        const at0 = await cliRender(file, [...CLI_ARGS, '--animation', 'turn', '--animation-time', '0']);
        assertRegionsMatch(start, at0, 'the first picture: the pose at t = 0');
        // 45 degrees: the bar turned halfway to its 90-degree key
        const img = await pictureAfter(page, () => {
          const v = document.getElementById('v');
          v.currentTime = 0.5;
          v.pause();
        });
        const ref = await cliRender(file, [...CLI_ARGS, '--animation', 'turn', '--animation-time', '0.5']);
        const d = assertRegionsMatch(img, ref, 'currentTime = 0.5 vs --animation turn --animation-time 0.5');
        const c = compare(img, ref, 0);
        console.log(`      (t = 0.5: ${c.differ} of ${c.total} channels differ from the CLI's, max ${c.max}; region means within ${d.toFixed(2)})`);
        assert(changedIn(img, at0, 0, 0, 160, 120, 8) > 0.02, 'the pose at 0.5 is another picture than at 0');
        // past the end: the last pose (180 degrees), as the CLI holds it
        const end = await pictureAfter(page, () => { document.getElementById('v').currentTime = 99; });
        const t = await page.evaluate(() => document.getElementById('v').currentTime);
        assert(t === 2, `currentTime is clamped to the duration: ${t}`);
        const ref2 = await cliRender(file, [...CLI_ARGS, '--animation', 'turn', '--animation-time', '2']);
        assertRegionsMatch(end, ref2, 'currentTime = 99 vs --animation-time 2');
      });
    },
  },
  {
    name: 'a model whose rest pose is elsewhere is framed at the pose of t = 0, as the CLI frames --animation NAME',
    async run(ctx) {
      requireCli();
      const file = join(written(), 'lifted.gltf');
      await withViewer(routed(ctx), { src: 'vanim/lifted.gltf' }, async (page) => {
        const img = await viewerPicture(page);
        const ref = await cliRender(file, [...CLI_ARGS, '--animation', 'turn']);
        assertRegionsMatch(img, ref, 'the first picture vs --animation turn (t = 0)');
        const rest = await cliRender(file, CLI_ARGS);
        assert(changedIn(ref, rest, 0, 0, 160, 120, 8) > 0.05, 'the rest pose is another picture');
      });
    },
  },
  {
    name: 'availableAnimations and duration are the file\'s; animation-name takes a name or an index',
    async run(ctx) {
      await withViewer(routed(ctx), { src }, async (page) => {
        await viewerPicture(page);
        const r = await page.evaluate(() => {
          const v = document.getElementById('v');
          const out = { names: v.availableAnimations, first: v.duration, paused: v.paused, time: v.currentTime };
          v.setAttribute('animation-name', 'wiggle');
          out.wiggle = v.duration;
          v.animationName = '0';
          out.byIndex = v.duration;
          return out;
        });
        assert(JSON.stringify(r.names) === JSON.stringify(ANIMATIONS.map((a) => a.name)), `availableAnimations: ${r.names}`);
        assert(r.first === 2 && r.wiggle === 0.5 && r.byIndex === 2, `durations: ${JSON.stringify(r)}`);
        assert(r.paused && r.time === 0, `no autoplay: paused at 0: ${JSON.stringify(r)}`);
      });
    },
  },
  {
    name: 'play() advances currentTime and fires play; pause() stops it, fires pause and the pose refines to the CLI\'s',
    async run(ctx) {
      requireCli();
      const dir = written();
      await withViewer(routed(ctx), { src }, async (page) => {
        await viewerPicture(page);
        const r = await page.evaluate(async () => {
          const v = document.getElementById('v');
          const events = [];
          for (const t of ['play', 'pause', 'loop', 'finished']) v.addEventListener(t, () => events.push(t));
          v.play();
          const playing = !v.paused;
          await new Promise((ok) => setTimeout(ok, 700));
          const mid = v.currentTime;
          v.dataset.state = 'changing';
          v.pause();
          const atPause = v.currentTime;
          await new Promise((ok) => setTimeout(ok, 300));
          return { playing, mid, atPause, after: v.currentTime, paused: v.paused, events, shown: v.anim.stats.shown };
        });
        assert(r.playing, 'playing after play()');
        assert(r.mid > 0.2 && r.mid < 2, `currentTime advanced by the wall clock (0.7 s): ${r.mid}`);
        assert(r.shown >= 1, `poses were shown while playing: ${r.shown}`);
        assert(r.paused && r.after === r.atPause, `pause() stopped at ${r.atPause}: ${JSON.stringify(r)}`);
        assert(JSON.stringify(r.events) === '["play","pause"]', `events: ${r.events}`);
        const img = await viewerPicture(page);
        const ref = await cliRender(join(dir, 'turn.gltf'), [...CLI_ARGS, '--animation', 'turn', '--animation-time', String(r.atPause)]);
        assertRegionsMatch(img, ref, `paused at ${r.atPause} vs the CLI at that time`);
      });
    },
  },
  {
    name: 'play({ repetitions }) fires loop between passes and finished at the end; ping-pong comes back',
    async run(ctx) {
      await withViewer(routed(ctx), { src, 'animation-name': 'wiggle' }, async (page) => {
        await viewerPicture(page);
        const run = (options) => page.evaluate(async (o) => {
          const v = document.getElementById('v');
          const events = [];
          for (const t of ['play', 'pause', 'loop', 'finished']) v.addEventListener(t, () => events.push(t));
          const done = new Promise((ok, fail) => {
            v.addEventListener('finished', ok, { once: true });
            setTimeout(() => fail(new Error('no finished event in 10 s')), 10_000);
          });
          v.play(o);
          await done;
          return { events, time: v.currentTime, paused: v.paused };
        }, options);
        const once = await run({ repetitions: 2 });
        assert(JSON.stringify(once.events) === '["play","loop","finished"]', `events: ${once.events}`);
        assert(once.time === 0.5 && once.paused, `ends at the end, paused: ${JSON.stringify(once)}`);
        const back = await run({ repetitions: 2, pingpong: true });
        assert(back.events.join() === 'play,loop,finished', `events: ${back.events}`);
        assert(back.time === 0 && back.paused, `ping-pong ends where it started: ${JSON.stringify(back)}`);
      });
    },
  },
  {
    name: 'a model without animations has duration 0 and play() does nothing; an unknown animation-name warns',
    async run(ctx) {
      requireCli();
      const dir = written();
      await withViewer(routed(ctx), { src: 'vanim/still.gltf', autoplay: '' }, async (page) => {
        await viewerPicture(page);
        const r = await page.evaluate(async () => {
          const v = document.getElementById('v');
          let played = 0;
          v.addEventListener('play', () => played++);
          v.play();
          v.currentTime = 1;
          await new Promise((ok) => setTimeout(ok, 200));
          return { names: v.availableAnimations, duration: v.duration, paused: v.paused, time: v.currentTime, played, state: v.dataset.state };
        });
        assert(r.names.length === 0 && r.duration === 0, `no animations: ${JSON.stringify(r)}`);
        assert(r.paused && r.played === 0 && r.time === 0, `play() did nothing: ${JSON.stringify(r)}`);
      });
      const warnings = [];
      await withViewer(routed(ctx, warnings), { src, 'animation-name': 'jump', autoplay: '' }, async (page) => {
        const img = await viewerPicture(page);
        const r = await page.evaluate(() => {
          const v = document.getElementById('v');
          v.play();
          return { duration: v.duration, paused: v.paused, errors: window.viewerEvents.filter((e) => e.type === 'error').length };
        });
        assert(r.duration === 0 && r.paused && r.errors === 0, `no animation, no error: ${JSON.stringify(r)}`);
        assert(warnings.some((w) => w.includes('no animation "jump"') && w.includes('"turn", "wiggle"')), `a console warning: ${warnings}`);
        // the model as its file places it: the CLI without --animation
        const ref = await cliRender(join(dir, 'turn.gltf'), CLI_ARGS);
        assertRegionsMatch(img, ref, 'an unknown animation-name shows the rest pose');
      });
    },
  },
  {
    name: 'autoplay plays the first animation, unless the page prefers reduced motion',
    async run(ctx) {
      await withViewer(routed(ctx), { src, autoplay: '' }, async (page) => {
        await page.waitForFunction(() => document.getElementById('v').currentTime > 0.1, null, { timeout: 30_000 });
        const paused = await page.evaluate(() => document.getElementById('v').paused);
        assert(!paused, 'autoplay: playing');
      });
      await withViewer(routed(ctx, [], { reducedMotion: 'reduce' }), { src, autoplay: '' }, async (page) => {
        await viewerPicture(page);
        await page.waitForTimeout(500);
        const r = await page.evaluate(() => ({ paused: document.getElementById('v').paused, time: document.getElementById('v').currentTime }));
        assert(r.paused && r.time === 0, `reduced motion: not played: ${JSON.stringify(r)}`);
      });
    },
  },
];

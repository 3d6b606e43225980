#!/usr/bin/env node
// Benchmark (not a test) of <sahne-viewer>'s animations: frames per second of previews while an
// animation plays. A fresh page (headless chromium) shows each model at the viewer's default
// size (480x360 CSS pixels, device pixel ratio 1) with the element's own pool (as many workers
// as the machine's cores, at most 8: 2 here), waits for its first finished picture, then plays
// its first animation for --seconds and counts the poses whose picture showed its preview.
// Prints one JSON line per model: fps (poses shown per second of playing), dropped (animation
// frames skipped because the last pose was not shown yet), pose_build_ms (median time of one
// pose's rebuild in the workers: posing the imported model, its studio and the quick BVH, until
// the page has the reply), pose_shown_ms (median, from asking for a pose to its preview on the
// canvas), import_ms (the model's import in a worker, for comparison), triangles, workers.
// Usage: node web/tools/viewer-anim-bench.mjs [--seconds 5] [--width 480] [--height 360]
//                                             [--model PATH.glb|.gltf ...] [--shared DIR]
// Without --model: the test's model (web/tests/lib/anim-model.mjs) and, when the shared folder
// is there, ../shared/gltf-anim's BoxAnimated and CesiumMan (testing only; see its README);
// --shared: where that shared folder is (default: ../shared beside the repository).
// Needs web/build.sh done (the optimized build, for numbers worth quoting).
import { existsSync, readFileSync } from 'node:fs';
import { basename, dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../tests/lib/server.mjs';
import { launch } from '../tests/lib/browser.mjs';
import { animatedModelText } from '../tests/lib/anim-model.mjs';

const web = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const opt = (name, d) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : d;
};
const seconds = Number(opt('seconds', 5)), width = Number(opt('width', 480)), height = Number(opt('height', 360));
const shared = resolve(opt('shared', resolve(web, '../../shared')), 'gltf-anim');
const models = [];
args.forEach((a, i) => { if (a === '--model') models.push(resolve(args[i + 1])); });
if (!models.length) {
  models.push(null); // the test's model
  for (const m of ['BoxAnimated/glTF-Binary/BoxAnimated.glb', 'CesiumMan/glTF-Binary/CesiumMan.glb']) {
    if (existsSync(join(shared, m))) models.push(join(shared, m));
  }
}

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? +s[Math.floor(s.length / 2)].toFixed(1) : null;
};
const server = await serve(web);
const browser = await launch();
for (const path of models) {
  const name = path ? basename(path) : 'anim-model.gltf';
  // a .gltf's other files are beside it; the test's model is one self-contained text
  const body = (file) => (path ? readFileSync(join(dirname(path), file)) : animatedModelText());
  const context = await browser.newContext({ viewport: { width: width + 40, height: height + 40 } });
  await context.route('**/bench-model/**', (route) => {
    const file = decodeURIComponent(new URL(route.request().url()).pathname.split('/bench-model/')[1]);
    try {
      return route.fulfill({ status: 200, body: body(file) });
    } catch {
      return route.fulfill({ status: 404, body: '' });
    }
  });
  const page = await context.newPage();
  await page.goto(`${server.url}tests/fixtures/viewer.html`);
  const r = await page.evaluate(([src, w, h, s]) => new Promise((ok, fail) => {
    const v = document.createElement('sahne-viewer');
    v.style.width = `${w}px`;
    v.style.height = `${h}px`;
    v.addEventListener('error', (e) => fail(new Error(e.detail.message)));
    v.addEventListener('rendered', async () => {
      if (!v.duration) { fail(new Error('no animation')); return; }
      const st = v.anim.stats;
      Object.assign(st, { shown: 0, dropped: 0, buildMs: [], shownMs: [] });
      v.play();
      await new Promise((r) => setTimeout(r, s * 1000));
      v.pause();
      ok({ shown: st.shown, dropped: st.dropped, buildMs: st.buildMs, shownMs: st.shownMs,
        importMs: v.timings.importMs, triangles: v.model.triangles, workers: v.pool.size,
        duration: v.duration, animation: v.availableAnimations[0] });
    }, { once: true });
    v.setAttribute('src', `bench-model/${src}`);
    document.body.append(v);
  }), [name, width, height, seconds]);
  await context.close();
  console.log(JSON.stringify({
    model: name, animation: r.animation, fps: +(r.shown / seconds).toFixed(2), dropped: r.dropped,
    pose_build_ms: median(r.buildMs), pose_shown_ms: median(r.shownMs), import_ms: +r.importMs.toFixed(1),
    triangles: r.triangles, workers: r.workers, width, height, seconds,
  }));
}
await browser.close();
await server.close();

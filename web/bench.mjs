#!/usr/bin/env node
// Benchmark of the browser renderer, for the benchmark harness: loads a scene into the page in
// headless chromium (N workers, wasm), renders it once, and prints one JSON line:
//   {"wall_s": ..., "render_s": ..., "first_preview_ms": ..., ...}
// wall_s: loadScene() called -> picture complete (parse and build in every worker, preview,
//   all passes); render_s: workers built the scene -> picture complete; first_preview_ms:
//   loadScene() called -> coarse preview on the canvas; edit_preview_ms: median of 5 edits
//   (a sphere's radius, or a light's position) -> coarse preview of the edited scene
//   (edit_previews_ms: each of them); mrays_s: rays / render_s.
// Usage: node web/bench.mjs --scene PATH [--width 960] [--height 540] [--samples 1]
//                           [--workers 2] [--runs 1] [--warmup 0] [--settle 1000]
//   --settle MS: waits MS after the page is ready before the first render: the browser's own
//   start-up work is then done (here another renderer process of the browser keeps a core busy
//   for 0.3-0.6 s after the page is ready) and does not take a core from the workers.
//   --file-settings: the scene's own width, height and samples (no overrides).
//   --runs N: medians of N renders; --warmup N: N renders first, not counted (the first render
//   of a page includes compiling the wasm module's hot code).
// Assets the scene refers to are read from the scene's folder. Needs web/build.sh done.
import { readFileSync, existsSync } from 'node:fs';
import { dirname, join, resolve, basename } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from './tests/lib/server.mjs';
import { launch, openPage } from './tests/lib/browser.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const opt = (name, d) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : d;
};
const scenePath = opt('scene');
if (!scenePath || args.includes('--help')) {
  console.error('usage: node web/bench.mjs --scene PATH [--width 960] [--height 540] [--samples 1] [--workers 2] [--runs 1] [--warmup 0] [--settle 1000] [--file-settings]');
  process.exit(2);
}
if (!existsSync(join(here, 'pkg', 'sahne_wasm_bg.wasm'))) {
  console.error('web/pkg is missing: run web/build.sh first');
  process.exit(1);
}
const fileSettings = args.includes('--file-settings');
const width = fileSettings ? null : Number(opt('width', 960)), height = fileSettings ? null : Number(opt('height', 540));
const samples = fileSettings ? null : Number(opt('samples', 1)), workers = Number(opt('workers', 2)), runs = Number(opt('runs', 1));
const warmup = Number(opt('warmup', 0));
const settle = Number(opt('settle', 1000));
const text = readFileSync(scenePath, 'utf8');
const name = basename(scenePath);

// the scene's files, by the paths it names (found with the page's own converter below)
const server = await serve(here);
const browser = await launch();
const page = await openPage(browser, `${server.url}?empty=1&workers=${workers}`);
await new Promise((resolve) => setTimeout(resolve, settle));
const refs = await page.evaluate(async ([t, n]) => {
  const { sceneToJson, sceneFormat } = await import('./pkg/sahne_wasm.js');
  const { assetPaths } = await import('./js/scene-doc.js');
  return assetPaths(JSON.parse(sceneToJson(t, sceneFormat(n, t))));
}, [text, name]);
const assets = Object.fromEntries(refs.map((p) => [p, readFileSync(resolve(dirname(scenePath), p)).toString('base64')]));

const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const results = [];
for (let r = 0; r < warmup + runs; r++) {
  results.push(await page.evaluate(async ([t, n, files, o]) => {
    const { app } = window.sahne;
    const assets = new Map(Object.entries(files).map(([p, b]) => [p, Uint8Array.from(atob(b), (c) => c.charCodeAt(0))]));
    const t0 = performance.now();
    await window.sahne.loadScene(t, { name: n, assets, overrides: o });
    await window.sahne.whenDone();
    const t1 = performance.now();
    const f = app.frame;
    return { wall: t1 - t0, render: t1 - app.loadedAt, preview: f.t0 + f.previewMs - t0, rays: f.rays, state: f.state, main: f.mainMs };
  }, [text, name, assets, { width, height, samples }]));
}
results.splice(0, warmup);
// edits, 5 times, each timed to its coarse preview: the first sphere's radius, or in a scene
// without spheres the first light with a position moved by 0.1
const edits = await page.evaluate(async () => {
  const { app } = window.sahne;
  const i = app.doc.objects.findIndex((o) => o.type === 'sphere');
  const l = (app.doc.lights || []).findIndex((o) => Array.isArray(o.position));
  if (i < 0 && l < 0) return [];
  const out = [];
  for (let k = 0; k < 5; k++) {
    const t0 = performance.now();
    if (i >= 0) app.edit((d) => { d.objects[i].radius *= k % 2 ? 1 / 1.05 : 1.05; });
    else app.edit((d) => { d.lights[l].position[0] += k % 2 ? -0.1 : 0.1; });
    await new Promise((res) => {
      const poll = () => (app.frame && app.frame.t0 >= t0 && app.frame.previewMs !== null ? res() : setTimeout(poll, 1));
      poll();
    });
    out.push(app.frame.t0 + app.frame.previewMs - t0);
    await window.sahne.whenDone();
  }
  return out;
});
await browser.close();
await server.close();
// the page's exceptions (its console also reports the static server's 404 for /api/scenes)
const errors = page.problems.filter((p) => p.startsWith('pageerror:'));
if (errors.length || results.some((r) => r.state !== 'done')) {
  console.error(`render failed: ${errors.join('; ')} ${JSON.stringify(results)}`);
  process.exit(1);
}
const render = median(results.map((r) => r.render)) / 1000;
console.log(JSON.stringify({
  wall_s: +(median(results.map((r) => r.wall)) / 1000).toFixed(4),
  render_s: +render.toFixed(4),
  first_preview_ms: +median(results.map((r) => r.preview)).toFixed(1),
  edit_preview_ms: edits.length ? +median(edits).toFixed(1) : null,
  edit_previews_ms: edits.map((e) => +e.toFixed(1)),
  mrays_s: +(median(results.map((r) => r.rays)) / render / 1e6).toFixed(2),
  rays: median(results.map((r) => r.rays)),
  main_thread_ms: +median(results.map((r) => r.main)).toFixed(1),
  width, height, samples, workers, runs, warmup, settle_ms: settle, scene: name,
}));

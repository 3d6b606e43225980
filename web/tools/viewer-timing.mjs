#!/usr/bin/env node
// Measures <sahne-viewer>'s first preview: a fresh page per run (headless chromium) shows the
// model, and the element's `timings` are collected. Prints one JSON line with the median of
// each timing: fetch_ms (the model's files), import_ms (in a worker), first_preview_ms (from the
// files' arrival to a whole coarse preview on the canvas) and render_ms (the complete picture),
// and trace_ms: the median of each mark of the element's own trace (timings.trace, ms from the
// files' arrival; in order): pool (its workers created), worker.start and worker.wasm (the
// first worker to reply: its script running, its wasm instance made), posted (the preview's
// import sent), worker.taken, worker.imported, worker.built (its studio and BVH), replied (on
// the page), renderStart, firstBand (the first preview band drawn), preview (= first_preview_ms).
// Usage: node web/tools/viewer-timing.mjs [--src viewer/models/shoe/shoe.gltf] [--width 480]
//                                         [--height 360] [--runs 5]
// Needs web/build.sh done (the optimized build, for numbers worth quoting).
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../tests/lib/server.mjs';
import { launch } from '../tests/lib/browser.mjs';

const web = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const opt = (name, d) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : d;
};
const src = opt('src', 'viewer/models/shoe/shoe.gltf');
const width = Number(opt('width', 480)), height = Number(opt('height', 360)), runs = Number(opt('runs', 5));

const server = await serve(web);
const browser = await launch();
const all = [];
for (let i = 0; i < runs; i++) {
  const context = await browser.newContext({ viewport: { width: width + 40, height: height + 40 } });
  const page = await context.newPage();
  await page.goto(`${server.url}tests/fixtures/viewer.html`);
  const t = await page.evaluate(([s, w, h]) => new Promise((ok, fail) => {
    const v = document.createElement('sahne-viewer');
    v.style.width = `${w}px`;
    v.style.height = `${h}px`;
    v.addEventListener('rendered', () => ok(v.timings), { once: true });
    v.addEventListener('error', (e) => fail(new Error(e.detail.message)));
    v.setAttribute('src', `../../${s}`);
    document.body.append(v);
  }), [src, width, height]);
  all.push(t);
  await context.close();
}
await browser.close();
await server.close();
const median = (k) => {
  const v = all.map((t) => t[k]).sort((a, b) => a - b);
  return Math.round(v[Math.floor(v.length / 2)]);
};
const marks = Object.keys(all[0].trace || {});
const trace = marks.map((k) => {
  const v = all.map((t) => (t.trace || {})[k]).filter(Number.isFinite).sort((a, b) => a - b);
  return [k, Math.round(v[Math.floor(v.length / 2)])];
}).sort((a, b) => a[1] - b[1]);
console.log(JSON.stringify({
  src, width, height, runs, fetch_ms: median('fetchMs'), import_ms: median('importMs'),
  first_preview_ms: median('firstPreviewMs'), render_ms: median('renderMs'),
  first_preview_all_ms: all.map((t) => Math.round(t.firstPreviewMs)),
  trace_ms: Object.fromEntries(trace),
}));

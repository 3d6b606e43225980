#!/usr/bin/env node
// Where the CPU of a fresh page's first render goes: as web/bench.mjs, a fresh headless chromium
// page per run (`?empty=1&workers=N`) loads the scene and renders it once, timed from
// loadScene() to the complete picture, while chromium traces; the trace's thread CPU time in
// that window is summed per group of threads: workers (the render workers), main (the page's
// main thread), compositor (viz, compositor, GPU and raster threads), compile (the thread pool:
// mostly V8 optimizing wasm functions), other. With several web/ folders (e.g. a checkout of an
// older commit, with its pkg/ and scenes/), the runs alternate between them, so that a busy
// machine weighs on each the same. Prints one line per folder: medians of wall ms and each
// group's CPU ms, and the machine's load. --settle MS (default 1000): as web/bench.mjs, the wait
// after the page is ready.
// Usage: node web/tools/render-cpu.mjs --scene PATH [--runs 5] [--workers 2] [--width 960]
//                                      [--height 540] [--samples 1] [--settle 1000] [WEB_DIR ...]
import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { basename, dirname, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const opts = {};
const dirs = [];
for (let i = 0; i < args.length; i++) {
  if (args[i].startsWith('--')) opts[args[i].slice(2)] = args[++i];
  else dirs.push(resolve(args[i]));
}
if (!opts.scene) {
  console.error('usage: node web/tools/render-cpu.mjs --scene PATH [--runs 5] [--workers 2] [--width 960] [--height 540] [--samples 1] [--settle 1000] [WEB_DIR ...]');
  process.exit(2);
}
if (!dirs.length) dirs.push(here);
const runs = Number(opts.runs || 5), workers = Number(opts.workers || 2);
const settle = Number(opts.settle ?? 1000);
const overrides = { width: Number(opts.width || 960), height: Number(opts.height || 540), samples: Number(opts.samples || 1) };
const text = readFileSync(opts.scene, 'utf8');
const name = basename(opts.scene);

const GROUPS = ['workers', 'main', 'compositor', 'compile', 'other'];
const group = (thread) => (/DedicatedWorker/.test(thread) ? 'workers'
  : /CrRendererMain/.test(thread) ? 'main'
    : /Viz|Compositor|Gpu|Raster/.test(thread) ? 'compositor'
      : /ThreadPool/.test(thread) ? 'compile' : 'other');
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

async function once(dir) {
  const { serve } = await import(pathToFileURL(resolve(dir, 'tests/lib/server.mjs')));
  const { launch, openPage } = await import(pathToFileURL(resolve(here, 'tests/lib/browser.mjs')));
  const server = await serve(dir);
  const browser = await launch();
  try {
    const page = await openPage(browser, `${server.url}?empty=1&workers=${workers}`);
    await new Promise((r) => setTimeout(r, settle));
    await browser.startTracing(page, { categories: ['toplevel', 'blink.user_timing', '__metadata'] });
    const wall = await page.evaluate(async ([t, n, o]) => {
      performance.mark('render-cpu-start');
      const t0 = performance.now();
      await window.sahne.loadScene(t, { name: n, assets: new Map(), overrides: o });
      await window.sahne.whenDone();
      const ms = performance.now() - t0;
      performance.mark('render-cpu-end');
      return ms;
    }, [text, name, overrides]);
    const events = JSON.parse((await browser.stopTracing()).toString()).traceEvents;
    const threads = new Map();
    for (const e of events) if (e.ph === 'M' && e.name === 'thread_name') threads.set(`${e.pid}:${e.tid}`, e.args.name);
    const t0 = events.find((e) => e.name === 'render-cpu-start').ts;
    const t1 = events.find((e) => e.name === 'render-cpu-end').ts;
    const cpu = Object.fromEntries(GROUPS.map((g) => [g, 0]));
    for (const e of events) {
      // the top-level tasks of each thread, their CPU time (tdur) prorated to the window
      if (e.ph !== 'X' || !e.tdur || !e.dur) continue;
      if (e.name !== 'ThreadControllerImpl::RunTask' && e.name !== 'ThreadPool_RunTask') continue;
      const a = Math.max(e.ts, t0), b = Math.min(e.ts + e.dur, t1);
      if (b > a) cpu[group(threads.get(`${e.pid}:${e.tid}`) || '')] += (e.tdur / 1000) * ((b - a) / e.dur);
    }
    return { wall, ...cpu };
  } finally {
    await browser.close();
    await server.close();
  }
}

const results = dirs.map(() => []);
for (let r = 0; r < runs; r++) {
  for (let i = 0; i < dirs.length; i++) results[i].push(await once(dirs[i]));
}
for (let i = 0; i < dirs.length; i++) {
  const m = (k) => median(results[i].map((x) => x[k])).toFixed(0);
  console.log(`${dirs[i]}: wall ${m('wall')} ms; CPU ms ${GROUPS.map((g) => `${g} ${m(g)}`).join(', ')} (medians of ${runs})`);
}
console.log(`load ${loadavg().map((x) => x.toFixed(2)).join(' ')}`);

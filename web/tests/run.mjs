#!/usr/bin/env node
// Browser tests of the web viewer/editor: serves web/ on 127.0.0.1 (port 0, application/wasm,
// COOP/COEP), drives Debian's chromium headless with playwright-core, runs every
// web/tests/*.test.mjs, and ends with the line `N passed, M failed` (exit 1 on any failure).
// A test that calls `sahneServe(args)` gets the real `sahne serve` (SAHNE_BIN) on its own free
// port, with `open(query)` for pages of it; it is stopped when the test ends.
//   node web/tests/run.mjs [substring]     only tests whose "file: name" contains it
// Needs: web/build.sh done (web/pkg, web/scenes); the CLI for the comparisons and the server
// (SAHNE_BIN, default target/release/sahne, built after web/ since it embeds it).
import { readdirSync, existsSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { serve } from './lib/server.mjs';
import { launch, CHROMIUM } from './lib/browser.mjs';
import { sahneServe } from './lib/sahne-serve.mjs';
import { context } from './lib/helpers.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const web = resolve(here, '..');
const filter = process.argv[2] || '';
const TIMEOUT_MS = Number(process.env.SAHNE_TEST_TIMEOUT_MS || 90_000);

function bail(msg) {
  console.error(msg);
  console.log('0 passed, 1 failed');
  process.exit(1);
}
if (!existsSync(join(web, 'pkg', 'sahne_wasm_bg.wasm'))) bail('web/pkg is missing: run web/build.sh first');
if (!existsSync(CHROMIUM)) bail(`no browser at ${CHROMIUM}: apt-get install -y chromium chromium-driver (or set CHROMIUM)`);

const server = await serve(web);
const browser = await launch();
const ctx = context(browser, server.url);
let passed = 0, failed = 0;
const started = Date.now();
for (const file of readdirSync(here).filter((f) => f.endsWith('.test.mjs')).sort()) {
  const { tests } = await import(pathToFileURL(join(here, file)));
  for (const t of tests) {
    const title = `${file.replace('.test.mjs', '')}: ${t.name}`;
    if (filter && !title.includes(filter)) continue;
    const t0 = Date.now();
    const pages = [], servers = [];
    const open = (base) => async (q, o) => { const p = await ctx.open(q, o, base); pages.push(p); return p; };
    const serveReal = async (args) => {
      const s = await sahneServe(args);
      servers.push(s);
      return { ...s, open: open(s.url) };
    };
    let timer;
    try {
      await Promise.race([
        t.run({ ...ctx, open: open(ctx.base), sahneServe: serveReal }),
        new Promise((_, rej) => { timer = setTimeout(() => rej(new Error(`timed out after ${TIMEOUT_MS} ms`)), TIMEOUT_MS); }),
      ]);
      const problems = pages.flatMap((p) => p.unexpected());
      if (problems.length) throw new Error(`errors on the page:\n    ${problems.join('\n    ')}`);
      passed++;
      console.log(`ok     ${title} (${Date.now() - t0} ms)`);
    } catch (e) {
      failed++;
      console.log(`FAILED ${title} (${Date.now() - t0} ms)\n    ${String(e && e.stack || e).split('\n').slice(0, 6).join('\n    ')}`);
    } finally {
      clearTimeout(timer);
      for (const p of pages) await p.context().close().catch(() => {});
      for (const s of servers) await s.close();
    }
  }
}
await browser.close();
await server.close();
console.log(`(${((Date.now() - started) / 1000).toFixed(1)} s)`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);

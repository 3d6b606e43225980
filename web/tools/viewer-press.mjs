#!/usr/bin/env node
// Measures how soon <sahne-viewer> shows a change of a part: the demo phone at the viewer's
// default size (480x360 CSS pixels) in headless Chromium (one worker per core), and for each
// kind of change the time from the call to the picture on the canvas showing it (the promise
// of setTexture, setColor, setMaterial, setVisible resolving; a variant set by its attribute,
// to the first preview) and to the finished picture. Prints one JSON line of medians.
// Usage: node web/tools/viewer-press.mjs [--runs 9] [--width 480] [--height 360]
// Needs web/build.sh done (the optimized build, for numbers worth quoting).
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { serve } from '../tests/lib/server.mjs';
import { launch } from '../tests/lib/browser.mjs';

const web = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const opt = (name, d) => {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? Number(args[i + 1]) : d;
};
const width = opt('width', 480), height = opt('height', 360), runs = opt('runs', 9);

const server = await serve(web);
const browser = await launch();
const context = await browser.newContext({ viewport: { width: width + 40, height: height + 40 } });
const page = await context.newPage();
await page.goto(`${server.url}tests/fixtures/viewer.html`);
const result = await page.evaluate(async ([w, h, n]) => {
  const { PhoneScreen } = await import('../../viewer/demo/phone-screen.js');
  const v = document.createElement('sahne-viewer');
  v.style.width = `${w}px`;
  v.style.height = `${h}px`;
  await new Promise((ok, fail) => {
    v.addEventListener('rendered', ok, { once: true });
    v.addEventListener('error', (e) => fail(new Error(e.detail.message)));
    v.setAttribute('src', '../../viewer/models/phone/phone.glb');
    document.body.append(v);
  });
  const screen = new PhoneScreen();
  const colours = ['#c03030', '#30c030', '#3030c0'];
  const variants = ['silver', 'coral', 'graphite'];
  const kinds = {
    setTexture: (i) => { screen.move(1); return v.setTexture('screen', 'emissive', screen.draw()); },
    setColor: (i) => v.setColor('coral', colours[i % 3]),
    setMaterial: (i) => v.setMaterial('button-power', i % 2 ? 'coral' : null),
    setVisible: (i) => v.setVisible('camera-ring', i % 2 === 0),
    variant: async (i) => { v.variant = variants[i % 3]; await v.lastBuild; return v.whenShown(); },
  };
  const out = {};
  for (const [kind, change] of Object.entries(kinds)) {
    const shown = [], done = [];
    for (let i = 0; i < n; i++) {
      await v.whenDone();
      const t0 = performance.now();
      await change(i);
      shown.push(performance.now() - t0);
      await v.whenDone();
      done.push(performance.now() - t0);
    }
    const med = (a) => Math.round(a.sort((x, y) => x - y)[Math.floor(a.length / 2)]);
    out[kind] = { shown_ms: med(shown), done_ms: med(done) };
  }
  return { workers: navigator.hardwareConcurrency, samples: v.dataset.samples, ...out };
}, [width, height, runs]);
await browser.close();
await server.close();
console.log(JSON.stringify({ width, height, runs, ...result }));

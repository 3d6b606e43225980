// Looking inside the path tracer: in a path traced scene the inspector shows the path sampled
// for a pixel (the film's own sample: the mean of a pixel's paths is its colour), with the light
// and BSDF samples and their MIS weights, drawn over the picture; the lesson mode goes on from
// Whitted's terms to direct light, one bounce and all bounces.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { assert, changedIn, cli, picture, pixel, requireCli, ROOT, show } from './lib/helpers.mjs';

const CORNELL = readFileSync(join(ROOT, 'scenes/cornell.toml'), 'utf8');
const OVERRIDES = { width: 64, height: 64, samples: 4 };

/** 8-bit sRGB of a linear value (to within a code of the page's exact encoding). */
const encode = (c) => {
  const x = Math.min(1, Math.max(0, c));
  return Math.round(255 * (x <= 0.0031308 ? 12.92 * x : 1.055 * x ** (1 / 2.4) - 0.055));
};

const overlay = (page) => page.evaluate(() => document.getElementById('overlay').toDataURL());

/** The mean grey level (8-bit) of the pixels [x0, x1) x [y0, y1). */
function mean(img, x0, y0, x1, y1) {
  let s = 0, n = 0;
  for (let y = y0; y < y1; y++) for (let x = x0; x < x1; x++) { const p = pixel(img, x, y); s += p[0] + p[1] + p[2]; n += 3; }
  return s / n;
}

export const tests = [
  {
    name: 'the inspector shows the sampled path of a pixel of a path traced scene, its mean the pixel',
    async run({ open }) {
      const page = await open();
      const img = await show(page, CORNELL, { name: 'cornell.toml', overrides: OVERRIDES });
      await page.evaluate(() => window.sahne.setInspect(true));
      const hint = await page.textContent('#raytree');
      assert(/path traced/.test(hint), `the hint says what the inspector shows: ${hint}`);
      const before = await overlay(page);
      // the back wall under the light: every sample's path, averaged, is the pixel
      const [x, y] = [32, 40];
      const sum = [0, 0, 0];
      for (let k = 0; k < 4; k++) {
        const t = await page.evaluate(([a, b, s]) => window.sahne.inspect(a, b, s), [x, y, k]);
        const p = t.root;
        assert(p.integrator === 'path', `a sampled path: ${JSON.stringify(p).slice(0, 200)}`);
        assert(p.vertices.length >= 1 && p.vertices[0].depth === 1, `at least one vertex: ${p.vertices.length}`);
        p.radiance.forEach((v, i) => { sum[i] += v; });
      }
      const want = pixel(img, x, y);
      const got = sum.map((v) => encode(v / 4));
      assert(got.every((v, i) => Math.abs(v - want[i]) <= 1), `the mean of the pixel's paths ${got} is its colour ${want}`);
      await page.waitForSelector('#raytree[data-state=ready][data-integrator=path][data-sample="3"]');
      // the list: vertices with their light samples (MIS weights) and BSDF samples, the end
      const vertices = await page.locator('#raytree .path-vertex').count();
      assert(vertices >= 1, `${vertices} vertices listed`);
      const mis = await page.$$eval('#raytree .path-light', (rows) => rows.map((r) => Number(r.dataset.mis)));
      assert(mis.length >= 1 && mis.every((w) => w >= 0 && w <= 1), `light samples with MIS weights: ${mis}`);
      const text = await page.textContent('#raytree');
      assert(/MIS/.test(text) && /BSDF sample/.test(text) && /end: /.test(text) && /= radiance/.test(text), text);
      // the path is drawn over the picture, and hovering a vertex highlights its rays
      const drawn = await overlay(page);
      assert(drawn !== before, 'the path is drawn on the overlay');
      await page.hover('#raytree .path-vertex >> nth=0');
      assert(await overlay(page) !== drawn, 'hovering a vertex changes the overlay');
      await page.mouse.move(0, 0);
      // "next sample": another path of the same pixel (sample 4 of 4 goes round to 1)
      await page.click('#path-next');
      await page.waitForSelector('#raytree[data-state=ready][data-sample="0"]');
      await page.click('#path-next');
      await page.waitForSelector('#raytree[data-state=ready][data-sample="1"]');
      assert(await page.getAttribute('#raytree', 'data-pixel') === `${x},${y}`, 'the same pixel');
      if (process.env.SAHNE_SCREENSHOTS) {
        await page.screenshot({ path: join(process.env.SAHNE_SCREENSHOTS, 'inspect-path.png') });
      }
    },
  },
  {
    name: 'the page\'s sampled path is the one `sahne raytree --json` prints',
    async run({ open }) {
      requireCli();
      const page = await open();
      await show(page, CORNELL, { name: 'cornell.toml', overrides: OVERRIDES });
      for (const [x, y, k] of [[32, 40, 0], [20, 50, 2]]) {
        const t = await page.evaluate(([a, b, s]) => window.sahne.inspect(a, b, s), [x, y, k]);
        const r = await cli(['raytree', 'scenes/cornell.toml', '--pixel', `${x},${y}`, '--sample', String(k),
          '--width', '64', '--height', '64', '--samples', '4', '--json']);
        assert(r.code === 0, r.stderr);
        const want = JSON.parse(r.stdout);
        const names = (p) => p.vertices.map((v) => v.name).join(' > ') + ` | ${p.end.reason}`;
        // the browser's libm may round sin, cos and exp otherwise: the same path, close values
        assert(names(t.root) === names(want), `(${x}, ${y}) sample ${k}: ${names(t.root)} vs ${names(want)}`);
        const close = t.root.radiance.every((v, i) => Math.abs(v - want.radiance[i]) <= 1e-3 * Math.max(1, want.radiance[i]));
        assert(close, `(${x}, ${y}) sample ${k}: radiance ${t.root.radiance} vs ${want.radiance}`);
      }
    },
  },
  {
    name: 'the lesson of a path traced scene goes on with direct light, one bounce and all bounces',
    async run({ open }) {
      const page = await open();
      const full = await show(page, CORNELL, { name: 'cornell.toml', overrides: OVERRIDES });
      const steps = await page.evaluate(() => { window.sahne.lesson.set(true); return window.sahne.lesson.steps(); });
      const titles = steps.map((s) => s.title);
      const direct = titles.indexOf('Direct light');
      assert(direct > 0 && titles[direct + 1] === 'One bounce' && titles[direct + 2] === '6 bounces' && steps.length === direct + 3,
        `the path tracer's steps come after Whitted's: ${titles.join(', ')}`);
      assert(steps.slice(direct).every((s) => s.text.length > 40), 'each says what it adds');
      const at = async (i) => {
        await page.evaluate((k) => window.sahne.lesson.step(k), i);
        await page.waitForSelector(`#lesson[data-step="${i}"][data-integrator=path]`);
        await page.evaluate(() => window.sahne.whenDone());
        return picture(page);
      };
      const d = await at(direct);
      assert(/path tracer/.test(await page.textContent('#lesson')), 'the lesson says it is the path tracer');
      const one = await at(direct + 1);
      const all = await at(direct + 2);
      assert(changedIn(all, full, 0, 0, 64, 64, 0) === 0, 'the last step is the picture itself');
      // the ceiling beside the light (which faces down) gets no direct light at all
      const ceiling = (img) => (mean(img, 6, 1, 16, 6) + mean(img, 48, 1, 58, 6)) / 2;
      const [cd, c1, cn] = [ceiling(d), ceiling(one), ceiling(all)];
      assert(cd < 5 && c1 > cd + 20 && cn >= c1 - 3, `the ceiling: direct ${cd}, one bounce ${c1}, all ${cn}`);
      assert(changedIn(d, all, 0, 0, 64, 64, 8) > 0.3, 'direct light differs from all bounces');
      await page.evaluate(() => window.sahne.lesson.set(false));
    },
  },
];

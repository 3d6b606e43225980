// What the tests share: opening the page, waiting for pictures, reading pixels, the CLI.
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { openPage } from './browser.mjs';
import { decodePng, compare } from './png.mjs';

const here = dirname(fileURLToPath(import.meta.url));
export const ROOT = resolve(here, '../../..');
export const WEB = join(ROOT, 'web');
export const FIXTURES = resolve(here, '../fixtures');
export const SAHNE_BIN = resolve(ROOT, process.env.SAHNE_BIN || 'target/release/sahne');

// Messages the page may log that are not failures: the static server has no /api/scenes, and
// the render server refuses scenes that the tests of its errors send.
const EXPECTED = [/Failed to load resource: the server responded with a status of (404|400|422)/];

export function context(browser, base) {
  return {
    browser, base,
    /** A fresh page at `query` (e.g. `?scene=paper`) of `at`; `?empty=1` opens no scene. */
    async open(query = '?empty=1', opts, at = base) {
      const page = await openPage(browser, at + query, opts);
      page.unexpected = () => page.problems.filter((p) => !EXPECTED.some((re) => re.test(p)));
      return page;
    },
  };
}

export function assert(cond, msg) {
  if (!cond) throw new Error(`assertion failed: ${msg}`);
}

export const fixture = (name) => readFileSync(join(FIXTURES, name), 'utf8');

/** Waits for the current picture to finish; returns it as { width, height, data }. */
export async function picture(page) {
  await page.evaluate(() => window.sahne.whenDone());
  return page.evaluate(() => {
    const i = window.sahne.image();
    return { width: i.width, height: i.height, data: Array.from(i.data) };
  });
}

/** Loads scene text and waits for its picture. */
export async function show(page, text, opts = {}) {
  await page.evaluate(([t, o]) => window.sahne.loadScene(t, o), [text, opts]);
  return picture(page);
}

export const pixel = (img, x, y) => {
  const o = (y * img.width + x) * 4;
  return [img.data[o], img.data[o + 1], img.data[o + 2]];
};

/** Fraction of the pixels of the rectangle whose colour differs by more than `tol` in a channel. */
export function changedIn(a, b, x0, y0, x1, y1, tol = 2) {
  let n = 0, changed = 0;
  for (let y = y0; y < y1; y++) {
    for (let x = x0; x < x1; x++) {
      n++;
      const p = pixel(a, x, y), q = pixel(b, x, y);
      if (p.some((v, c) => Math.abs(v - q[c]) > tol)) changed++;
    }
  }
  return changed / n;
}

export const sameImage = (a, b) => a.width === b.width && a.height === b.height && a.data.every((v, i) => v === b.data[i]);

export { compare, decodePng };

/** Runs the CLI; resolves with { code, stdout, stderr }. */
export function cli(args, cwd = ROOT) {
  return new Promise((ok) => {
    execFile(SAHNE_BIN, args, { cwd }, (err, stdout, stderr) => ok({ code: err ? err.code ?? 1 : 0, stdout, stderr }));
  });
}

export function requireCli() {
  if (!existsSync(SAHNE_BIN)) throw new Error(`the CLI is missing at ${SAHNE_BIN} (cargo build --release -p sahne-cli, or set SAHNE_BIN)`);
}

/** The CLI's render of `scene` (a path relative to `cwd`) as { width, height, data }. */
export async function cliRender(scene, args = [], cwd = ROOT) {
  requireCli();
  const out = join(mkdtempSync(join(tmpdir(), 'sahne-web-')), 'out.png');
  const r = await cli(['render', scene, '-o', out, '-q', ...args], cwd);
  if (r.code !== 0) throw new Error(`sahne render ${scene} failed: ${r.stderr}`);
  return decodePng(readFileSync(out));
}

/** Asserts the browser's picture matches the CLI's: >= 99% of channels within 2/255. */
export function assertMatches(img, ref, what) {
  const c = compare(img, ref, 2);
  assert(c.sameSize, `${what}: size ${img.width}x${img.height} vs ${ref.width}x${ref.height}`);
  assert(c.within >= 0.99, `${what}: only ${(c.within * 100).toFixed(2)}% of channels within 2/255 (max difference ${c.max})`);
  return c;
}

/** Asserts two pictures are the same, pixel for pixel (the page's film continues each tile's
 * sums as the core's does, so its picture is the CLI's to the bit); the channels that differ. */
export function assertSamePixels(img, ref, what) {
  const c = compare(img, ref, 0);
  assert(c.sameSize, `${what}: size ${img.width}x${img.height} vs ${ref.width}x${ref.height}`);
  assert(c.differ === 0, `${what}: ${c.differ} of ${c.total} channels differ (max difference ${c.max})`);
  return c;
}

/** The mean of each channel (8-bit values) over each cell of a `cols x rows` grid of `img`. */
export function regionMeans(img, cols = 4, rows = 3) {
  const out = [];
  for (let r = 0; r < rows; r++) {
    for (let c = 0; c < cols; c++) {
      const x0 = Math.floor((c * img.width) / cols), x1 = Math.floor(((c + 1) * img.width) / cols);
      const y0 = Math.floor((r * img.height) / rows), y1 = Math.floor(((r + 1) * img.height) / rows);
      const sum = [0, 0, 0];
      for (let y = y0; y < y1; y++) {
        for (let x = x0; x < x1; x++) {
          const o = (y * img.width + x) * 4;
          for (let k = 0; k < 3; k++) sum[k] += img.data[o + k];
        }
      }
      const n = Math.max(1, (x1 - x0) * (y1 - y0));
      out.push(sum.map((s) => s / n));
    }
  }
  return out;
}

/** The largest difference of a region's channel mean between two pictures (8-bit units). */
export function regionDifference(a, b, cols = 4, rows = 3) {
  const ma = regionMeans(a, cols, rows), mb = regionMeans(b, cols, rows);
  let max = 0;
  ma.forEach((m, i) => m.forEach((v, k) => { max = Math.max(max, Math.abs(v - mb[i][k])); }));
  return max;
}

/** Asserts a path traced picture matches the CLI's at the same samples: every region's mean
 * within `tol` of 255 (native and wasm libm differ in the last bits, which can send a path
 * elsewhere, so pixels may differ; a region's mean may not). */
export function assertRegionsMatch(img, ref, what, tol = 3) {
  assert(img.width === ref.width && img.height === ref.height, `${what}: size ${img.width}x${img.height} vs ${ref.width}x${ref.height}`);
  const d = regionDifference(img, ref);
  assert(d <= tol, `${what}: a region's mean differs by ${d.toFixed(2)}/255 (tolerance ${tol})`);
  return d;
}

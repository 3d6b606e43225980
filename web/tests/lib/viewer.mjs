// What the <sahne-viewer> tests share: a page with one element, its pictures and its state.
import { assert } from './helpers.mjs';

// the demo's sneaker, built by web/build.sh (web/tools/make-models.mjs)
export const SHOE = 'viewer/models/shoe/shoe.gltf';
// the demo's phone: named parts, a screen texture, variants
export const PHONE = 'viewer/models/phone/phone.glb';

// Messages a viewer page may log that are not failures.
const EXPECTED = [/Failed to load resource: the server responded with a status of (404|400)/];

/** Runs `fn(page)` on a fresh page (web/tests/fixtures/viewer.html) holding one
 * `<sahne-viewer id="v">` of `width x height` CSS pixels with `attrs`; closes it after, and
 * fails on unexpected console errors. */
export async function withViewer({ browser, base }, attrs, fn, { width = 160, height = 120 } = {}) {
  const context = await browser.newContext({ viewport: { width: 800, height: 600 } });
  try {
    const page = await context.newPage();
    const problems = [];
    page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
    page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
    await page.goto(`${base}tests/fixtures/viewer.html`);
    await page.waitForFunction(() => customElements.get('sahne-viewer'));
    await page.evaluate(([a, w, h]) => {
      const v = document.createElement('sahne-viewer');
      v.id = 'v';
      v.style.width = `${w}px`;
      v.style.height = `${h}px`;
      window.viewerEvents = [];
      for (const type of ['ready', 'preview', 'rendered', 'error']) {
        v.addEventListener(type, (e) => window.viewerEvents.push({ type, detail: e.detail }));
      }
      // the tests move the camera as a user would: `camera-controls` unless a test says null
      for (const [k, val] of Object.entries({ 'camera-controls': '', ...a })) {
        if (val !== null) v.setAttribute(k, val);
      }
      document.body.append(v);
    }, [attrs, width, height]);
    await fn(page);
    const bad = problems.filter((p) => !EXPECTED.some((re) => re.test(p)));
    assert(bad.length === 0, `errors on the page:\n    ${bad.join('\n    ')}`);
  } finally {
    await context.close().catch(() => {});
  }
}

/** Waits until the viewer's picture is complete; returns it as { width, height, data }. */
export async function viewerPicture(page) {
  await page.waitForFunction(() => document.getElementById('v').dataset.state === 'done', null, { timeout: 60_000 });
  return page.evaluate(() => {
    const i = document.getElementById('v').image();
    return { width: i.width, height: i.height, data: Array.from(i.data) };
  });
}

/** Waits for the next picture after `change()` (which starts a new one) is complete. */
export async function nextPicture(page, change) {
  await page.evaluate(() => { document.getElementById('v').dataset.state = 'changing'; });
  await change();
  return viewerPicture(page);
}

/** The text of the viewer's error box, once it shows one. */
export async function viewerError(page) {
  await page.waitForFunction(() => document.getElementById('v').dataset.state === 'error', null, { timeout: 60_000 });
  return page.evaluate(() => document.getElementById('v').shadowRoot.querySelector('.error').textContent);
}

/** A drag across the viewer from `from` to `to` (fractions of its box). */
export async function dragViewer(page, from, to, { button = 'left', hold } = {}) {
  const box = await page.locator('#v').boundingBox();
  const p = (f) => [box.x + f[0] * box.width, box.y + f[1] * box.height];
  await page.mouse.move(...p(from));
  await page.mouse.down({ button });
  await page.mouse.move(...p(to), { steps: 8 });
  if (hold) await hold();
  await page.mouse.up({ button });
}

/** The fraction of pixels that differ from the top-left pixel (the background) by more than
 * `tol` in a channel. */
export function notBackground(img, tol = 8) {
  const bg = img.data.slice(0, 3);
  let n = 0;
  for (let i = 0; i < img.width * img.height; i++) {
    if ([0, 1, 2].some((c) => Math.abs(img.data[4 * i + c] - bg[c]) > tol)) n++;
  }
  return n / (img.width * img.height);
}

/** Mean [r, g, b] of `img` over the pixels where `mask` differs from its top-left pixel. */
export function meanWhereModel(img, mask) {
  const sum = [0, 0, 0];
  let n = 0;
  const bg = mask.data.slice(0, 3);
  for (let i = 0; i < img.width * img.height; i++) {
    if (![0, 1, 2].some((c) => Math.abs(mask.data[4 * i + c] - bg[c]) > 8)) continue;
    n++;
    for (let c = 0; c < 3; c++) sum[c] += img.data[4 * i + c];
  }
  return sum.map((s) => s / Math.max(1, n));
}

// <sahne-viewer>: a glTF model shown as `sahne render model.gltf` shows it, its variants and
// colours, orbit/zoom/pan, auto-rotate, errors with the CLI's text, rendering on the server.
import { copyFileSync, mkdtempSync, writeFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { assert, assertRegionsMatch, changedIn, cli, cliRender, FIXTURES, requireCli, WEB } from './lib/helpers.mjs';
import { SHOE, dragViewer, meanWhereModel, nextPicture, notBackground, viewerError, viewerPicture, withViewer } from './lib/viewer.mjs';

const SHOE_DIR = join(WEB, dirname(SHOE));
const src = `../../${SHOE}`; // relative to the test page, web/tests/fixtures/viewer.html

/** The CLI's render of a scene document beside the shoe's files (copied into a temporary
 * folder, so the scene's `mesh` finds them). */
function cliRenderScene(doc) {
  const dir = mkdtempSync(join(tmpdir(), 'sahne-viewer-'));
  for (const f of readdirSync(SHOE_DIR)) copyFileSync(join(SHOE_DIR, f), join(dir, f));
  writeFileSync(join(dir, 'scene.json'), JSON.stringify(doc));
  return cliRender('scene.json', [], dir);
}

export const tests = [
  {
    name: 'shows the shoe as `sahne render` does, with what the file offers and its timings',
    async run(ctx) {
      requireCli();
      await withViewer(ctx, { src }, async (page) => {
        const img = await viewerPicture(page);
        assert(img.width === 160 && img.height === 120, `size ${img.width}x${img.height}`);
        const cover = notBackground(img);
        assert(cover > 0.1 && cover < 0.9, `the model covers part of the picture: ${cover}`);
        // products path trace; the viewer's tone mapping is model-viewer's default, neutral
        const ref = await cliRender(join('web', SHOE), ['--width', '160', '--tone-map', 'neutral']);
        assertRegionsMatch(img, ref, 'viewer vs sahne render --width 160 --tone-map neutral');
        const v = await page.evaluate(() => {
          const el = document.getElementById('v');
          return { variants: el.variants, materials: el.materials, timings: el.timings, samples: el.dataset.samples,
            events: window.viewerEvents.map((e) => e.type), picker: el.shadowRoot.querySelector('select').options.length };
        });
        assert(v.variants.join() === 'midnight,beach,street', `variants ${v.variants}`);
        assert(v.picker === 3, `the variant picker lists them: ${v.picker}`);
        // the sneaker's upper is textured in each variant; its sole and laces are not
        const textured = v.materials.filter((m) => m.textured).map((m) => m.name);
        assert(v.materials.length === 8 && textured.join() === 'upper-midnight,upper-beach,upper-street', JSON.stringify(v.materials));
        assert(v.samples === '4', `4 samples per pixel, as the CLI: ${v.samples}`);
        assert(v.timings.firstPreviewMs > 0 && v.timings.importMs > 0, `timings ${JSON.stringify(v.timings)}`);
        assert(v.events.join() === 'ready,preview,rendered', `events ${v.events}`);
      });
    },
  },
  {
    name: 'the variant picker changes the picture where the model is, not the background',
    async run(ctx) {
      await withViewer(ctx, { src }, async (page) => {
        const first = await viewerPicture(page);
        const beach = await nextPicture(page, () => page.evaluate(() => {
          const s = document.getElementById('v').shadowRoot.querySelector('select');
          s.value = 'beach';
          s.dispatchEvent(new Event('change'));
        }));
        assert(await page.evaluate(() => document.getElementById('v').variant) === 'beach', 'the element reports the variant');
        assert(changedIn(first, beach, 0, 0, 160, 120, 8) > 0.05, 'the picture changed');
        assert(changedIn(first, beach, 0, 0, 16, 16, 2) === 0, 'the background did not');
        const street = await nextPicture(page, () => page.evaluate(() => { document.getElementById('v').variant = 'street'; }));
        assert(changedIn(beach, street, 0, 0, 160, 120, 8) > 0.05, 'another variant, another picture');
        assert(await page.evaluate(() => document.getElementById('v').getAttribute('variant')) === 'street', 'reflected as the attribute');
      });
    },
  },
  {
    name: 'dragging orbits, the wheel zooms, right-drag pans: the picture and the view change',
    async run(ctx) {
      await withViewer(ctx, { src }, async (page) => {
        const start = await viewerPicture(page);
        const o0 = await page.evaluate(() => document.getElementById('v').orbit);
        assert(Math.abs(o0.azimuth - 30) < 1e-3 && Math.abs(o0.elevation - 20) < 1e-3, `the studio's view: ${JSON.stringify(o0)}`);
        const turned = await nextPicture(page, () => dragViewer(page, [0.3, 0.5], [0.7, 0.5]));
        const o1 = await page.evaluate(() => document.getElementById('v').orbit);
        assert(Math.abs(o1.azimuth - o0.azimuth) > 20, `dragging turned the camera: ${o0.azimuth} -> ${o1.azimuth}`);
        assert(Math.abs(o1.distance - o0.distance) < 1e-6 * o0.distance, 'at the same distance');
        assert(changedIn(start, turned, 0, 0, 160, 120, 8) > 0.05, 'the picture changed');
        await nextPicture(page, async () => {
          const box = await page.locator('#v').boundingBox();
          await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
          await page.mouse.wheel(0, -300);
        });
        const o2 = await page.evaluate(() => document.getElementById('v').orbit);
        assert(o2.distance < o1.distance * 0.9, `the wheel zoomed in: ${o1.distance} -> ${o2.distance}`);
        await nextPicture(page, () => dragViewer(page, [0.5, 0.5], [0.3, 0.5], { button: 'right' }));
        const o3 = await page.evaluate(() => document.getElementById('v').orbit);
        assert(o3.target.some((t, i) => Math.abs(t - o2.target[i]) > 1e-4), `right-drag moved the target: ${o2.target} -> ${o3.target}`);
        // the view set from the API
        await nextPicture(page, () => page.evaluate(() => { document.getElementById('v').orbit = { azimuth: -60, elevation: 10 }; }));
        const o4 = await page.evaluate(() => document.getElementById('v').orbit);
        assert(Math.abs(o4.azimuth + 60) < 1e-3 && Math.abs(o4.elevation - 10) < 1e-3, `orbit set: ${JSON.stringify(o4)}`);
      });
    },
  },
  {
    name: 'touch: one finger orbits, two fingers pinch to zoom',
    async run(ctx) {
      await withViewer(ctx, { src }, async (page) => {
        await viewerPicture(page);
        const touch = (events) => page.evaluate((evs) => {
          const c = document.getElementById('v').shadowRoot.querySelector('canvas');
          const r = c.getBoundingClientRect();
          for (const [type, id, fx, fy] of evs) {
            c.dispatchEvent(new PointerEvent(type, { pointerId: id, pointerType: 'touch', isPrimary: id === 1,
              clientX: r.left + fx * r.width, clientY: r.top + fy * r.height, bubbles: true, button: 0, buttons: type === 'pointerup' ? 0 : 1 }));
          }
        }, events);
        const o0 = await page.evaluate(() => document.getElementById('v').orbit);
        await touch([['pointerdown', 1, 0.5, 0.5], ['pointermove', 1, 0.6, 0.5], ['pointermove', 1, 0.7, 0.5], ['pointerup', 1, 0.7, 0.5]]);
        const o1 = await page.evaluate(() => document.getElementById('v').orbit);
        assert(Math.abs(o1.azimuth - o0.azimuth) > 10, `one finger turned the camera: ${o0.azimuth} -> ${o1.azimuth}`);
        await touch([['pointerdown', 1, 0.45, 0.5], ['pointerdown', 2, 0.55, 0.5], ['pointermove', 1, 0.3, 0.5], ['pointermove', 2, 0.7, 0.5],
          ['pointerup', 1, 0.3, 0.5], ['pointerup', 2, 0.7, 0.5]]);
        const o2 = await page.evaluate(() => document.getElementById('v').orbit);
        assert(o2.distance < o1.distance * 0.5, `the pinch zoomed in: ${o1.distance} -> ${o2.distance}`);
        await viewerPicture(page);
      });
    },
  },
  {
    name: 'a material colour tints the model and matches the CLI rendering the same scene',
    async run(ctx) {
      requireCli();
      await withViewer(ctx, { src }, async (page) => {
        const plain = await viewerPicture(page);
        const red = await nextPicture(page, () => page.evaluate(() => document.getElementById('v').setColor('upper-midnight', '#ff2000')));
        const [r0, g0, b0] = meanWhereModel(plain, plain);
        const [r1, g1, b1] = meanWhereModel(red, plain);
        // path traced: the studio's white reflections stay white, so the shift is smaller than Whitted's
        assert(g1 < g0 * 0.92 && b1 < b0 * 0.92 && r1 > g1 * 1.05, `redder: ${[r0, g0, b0]} -> ${[r1, g1, b1]}`);
        const doc = await page.evaluate(() => document.getElementById('v').scene());
        const c = doc.objects[0].material_colors['upper-midnight']; // linear RGB of sRGB #ff2000
        assert(c[0] === 1 && Math.abs(c[1] - 0.01444) < 1e-4 && c[2] === 0, `the scene carries the colour: ${JSON.stringify(doc.objects[0])}`);
        assertRegionsMatch(red, await cliRenderScene(doc), 'viewer vs sahne render of its scene');
        // the attributes do the same for one material, by index
        const green = await nextPicture(page, () => page.evaluate(() => {
          const v = document.getElementById('v');
          v.setColor('upper-midnight', null);
          v.setAttribute('color-material', '#0'); // upper-midnight, which the default variant shows
          v.setAttribute('color', '#00c000');
        }));
        const [r2, g2] = meanWhereModel(green, plain);
        assert(g2 > r2, `greener: ${meanWhereModel(green, plain)}`);
        assert(await page.evaluate(() => !document.getElementById('v').shadowRoot.querySelector('input[type=color]').hidden), 'the colour picker shows');
      });
    },
  },
  {
    name: 'a broken file and an unsupported required extension show the CLI\'s message and an error event',
    async run(ctx) {
      requireCli();
      for (const name of ['cut.glb', 'draco.gltf']) {
        const c = await cli(['render', name, '-o', join(tmpdir(), 'never.png')], FIXTURES);
        assert(c.code === 2, `the CLI refuses ${name} (exit ${c.code})`);
        const expected = c.stderr.trim().split('\n').pop().replace(/^error: /, '');
        await withViewer(ctx, { src: name }, async (page) => {
          const text = await viewerError(page);
          assert(text === expected, `the CLI's text:\n  viewer: ${text}\n  cli:    ${expected}`);
          const events = await page.evaluate(() => window.viewerEvents);
          const err = events.find((e) => e.type === 'error');
          assert(err && err.detail.message === expected, `an error event: ${JSON.stringify(events)}`);
        });
      }
      await withViewer(ctx, { src: 'no-such-model.glb' }, async (page) => {
        const text = await viewerError(page);
        assert(text === 'no-such-model.glb: cannot fetch the model: 404 Not Found', text);
      });
    },
  },
  {
    name: 'auto-rotate turns the model and stops while the user drags',
    async run(ctx) {
      await withViewer(ctx, { src, 'auto-rotate': '' }, async (page) => {
        const az = () => page.evaluate(() => document.getElementById('v').orbit?.azimuth ?? null);
        await page.waitForFunction(() => window.viewerEvents.some((e) => e.type === 'preview'));
        const a0 = await az();
        await page.waitForFunction((a) => Math.abs(document.getElementById('v').orbit.azimuth - a) > 2, a0, { timeout: 30_000 });
        let held;
        await dragViewer(page, [0.5, 0.5], [0.52, 0.5], {
          hold: async () => {
            const h0 = await az();
            await page.waitForTimeout(800);
            held = [h0, await az()];
          },
        });
        assert(held[0] === held[1], `no turning while held: ${held}`);
        const a1 = await az();
        await page.waitForFunction((a) => Math.abs(document.getElementById('v').orbit.azimuth - a) > 2, a1, { timeout: 30_000 });
        await page.evaluate(() => { document.getElementById('v').autoRotate = false; });
      });
    },
  },
  {
    name: 'taken off the page, the element ends its workers; moved, it keeps them; put back, it shows the model again',
    async run(ctx) {
      await withViewer(ctx, { src }, async (page) => {
        const first = await viewerPicture(page);
        const n = page.workers().length;
        assert(n > 0, 'the viewer renders in workers');
        // moved into another parent: disconnected and connected at once
        await page.evaluate(() => {
          const box = document.createElement('div');
          document.body.append(box);
          box.append(document.getElementById('v'));
        });
        await page.waitForTimeout(300);
        assert(page.workers().length === n, `a move keeps the workers: ${page.workers().length} of ${n}`);
        // removed while it renders (a new view): the workers end
        await page.evaluate(() => {
          const v = document.getElementById('v');
          v.orbit = { azimuth: 60 };
          v.remove();
          window.removed = v;
        });
        const t0 = Date.now();
        while (page.workers().length > 0 && Date.now() - t0 < 10_000) await page.waitForTimeout(50);
        assert(page.workers().length === 0, `workers left after removal: ${page.workers().length}`);
        // back on the page: new workers, the same picture
        await page.evaluate(() => {
          window.removed.dataset.state = 'changing';
          document.body.append(window.removed);
        });
        const again = await viewerPicture(page);
        assert(page.workers().length === n, `new workers: ${page.workers().length}`);
        assert(changedIn(first, again, 0, 0, 160, 120, 2) === 0, 'the same picture as before');
      });
    },
  },
  {
    name: 'the server attribute renders on a real sahne serve (another origin) with the model\'s files',
    async run(ctx) {
      const srv = await ctx.sahneServe();
      await withViewer(ctx, { src }, async (page) => {
        const local = await viewerPicture(page);
        const [req] = await Promise.all([
          page.waitForRequest((r) => r.url().includes('/api/render?')),
          page.evaluate((url) => {
            document.getElementById('v').dataset.state = 'changing';
            document.getElementById('v').setAttribute('server', url);
          }, srv.url),
        ]);
        const q = new URL(req.url()).searchParams;
        assert(q.get('width') === '160' && q.get('height') === '120' && q.get('samples') === '4', `query ${q}`);
        assert(/^multipart\/form-data/.test(req.headers()['content-type']), req.headers()['content-type']);
        const remote = await viewerPicture(page);
        assertRegionsMatch(remote, local, 'server picture');
        const last = await page.evaluate(() => window.viewerEvents.at(-1));
        assert(last.type === 'rendered' && last.detail.server, JSON.stringify(last));
      });
    },
  },
];

// The picture: example scenes as the CLI renders them, and the progressive passes.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { assert, assertMatches, assertSamePixels, cliRender, fixture, picture, show, WEB } from './lib/helpers.mjs';

const examples = () => JSON.parse(readFileSync(join(WEB, 'scenes', 'index.json'), 'utf8')).scenes;

export const tests = [
  {
    name: 'every example scene renders like the CLI at 160x120',
    async run({ open }) {
      const list = examples();
      assert(list.length > 0, 'web/scenes/index.json lists example scenes (run web/build.sh)');
      const page = await open();
      for (const s of list) {
        const text = readFileSync(join(WEB, '..', 'scenes', s.file), 'utf8');
        if (/^integrator\s*=\s*"path"/m.test(text)) {
          // path traced, in passes of 1, 1, 2, 4, 8, 16 samples: each tile's sums continued
          // from pass to pass as the CLI's film does, so the same pixels
          const o = ['--width', '80', '--height', '80', '--samples', '32'];
          const ref = await cliRender(`scenes/${s.file}`, o);
          await page.evaluate((n) => window.sahne.openExample(n, { overrides: { width: 80, height: 80, samples: 32 } }), s.name);
          assertSamePixels(await picture(page), ref, `${s.name} (path traced, 32 spp)`);
          continue;
        }
        const ref = await cliRender(`scenes/${s.file}`, ['--width', '160', '--height', '120']);
        await page.evaluate((n) => window.sahne.openExample(n, { overrides: { width: 160, height: 120 } }), s.name);
        const img = await picture(page);
        const c = assertMatches(img, ref, s.name);
        console.log(`       ${s.name}: ${(c.within * 100).toFixed(3)}% within 2/255, max difference ${c.max}, ${c.differ} channels differ`);
      }
    },
  },
  {
    name: 'a scene loaded as text renders like the CLI (fixture)',
    async run({ open }) {
      const page = await open();
      const img = await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      assertMatches(img, await cliRender('web/tests/fixtures/simple.toml'), 'simple.toml');
    },
  },
  {
    name: 'progressive: coarse preview, then full size, then more samples; data-state and data-samples',
    async run({ open }) {
      const page = await open();
      // record every data-samples value the canvas shows
      await page.evaluate(() => {
        window.seen = [];
        const c = document.getElementById('render');
        new MutationObserver(() => window.seen.push(`${c.dataset.state}:${c.dataset.samples}`))
          .observe(c, { attributes: true, attributeFilter: ['data-state', 'data-samples'] });
      });
      await page.evaluate(() => window.sahne.openExample('paper', { overrides: { width: 640, height: 480, samples: 4 } }));
      await page.evaluate(() => window.sahne.whenDone());
      const f = await page.evaluate(() => window.sahne.frame());
      const seen = await page.evaluate(() => window.seen);
      assert(f.state === 'done' && f.samples === 4, `finished with 4 samples: ${JSON.stringify(f)}`);
      assert(f.previewMs !== null && f.previewMs < f.firstFullMs, `the preview came before the full image: ${JSON.stringify(f)}`);
      for (const s of ['rendering:0', 'rendering:1', 'rendering:2', 'done:4']) assert(seen.includes(s), `saw ${s} in ${seen}`);
      const attrs = await page.$eval('#render', (c) => [c.dataset.state, c.dataset.samples, c.width, c.height]);
      assert(attrs.join() === 'done,4,640,480', `canvas attributes ${attrs}`);
      const status = await page.textContent('#status');
      assert(/Done 640×480, 4 spp/.test(status) && /Mrays\/s/.test(status), `status: ${status}`);
    },
  },
  {
    name: 'first coarse preview within 100 ms after an edit (median of 5 edits)',
    async run({ open }) {
      const page = await open();
      await page.evaluate(() => window.sahne.openExample('paper', { overrides: { width: 960, height: 540, samples: 1 } }));
      await page.evaluate(() => window.sahne.whenDone());
      const times = [];
      for (let i = 0; i < 5; i++) {
        times.push(await page.evaluate(async (k) => {
          const app = window.sahne.app;
          const t0 = performance.now();
          app.edit((d) => { d.objects[1].radius = 1 + 0.05 * (k + 1); });
          // the edit is sent on the next animation frame; the preview is the first picture of it
          await new Promise((r) => {
            const poll = () => (app.frame && app.frame.previewMs !== null && app.frame.t0 >= t0 ? r() : setTimeout(poll, 1));
            poll();
          });
          const t = app.frame.t0 + app.frame.previewMs - t0;
          await window.sahne.whenDone();
          return t;
        }, i));
      }
      times.sort((a, b) => a - b);
      console.log(`       preview after an edit: ${times.map((t) => t.toFixed(0)).join(', ')} ms`);
      assert(times[2] < 100, `median ${times[2].toFixed(0)} ms`);
    },
  },
];

// Layers in the page: the picture taken apart at the first hit, as `sahne render --layers`.
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { assert, changedIn, cli, compare, decodePng, picture, requireCli, sameImage, show } from './lib/helpers.mjs';
import { SCENE } from './inspect.test.mjs';

export const tests = [
  {
    name: 'the layer picker shows each layer as `sahne render --layers` writes it',
    async run({ open }) {
      requireCli();
      const page = await open();
      const full = await show(page, SCENE, { name: 'layers.toml', overrides: { samples: 1 } });
      const names = await page.evaluate(() => window.sahne.layers());
      assert(JSON.stringify(names) === JSON.stringify(['beauty', 'ambient', 'light-0', 'reflection', 'refraction', 'background', 'depth']),
        `layers: ${names}`);
      const options = await page.locator('#layer-select option').count();
      assert(options === names.length, `${options} options in the picker`);
      const dir = mkdtempSync(join(tmpdir(), 'sahne-layers-'));
      writeFileSync(join(dir, 'layers.toml'), SCENE);
      const r = await cli(['render', 'layers.toml', '-o', 'out.png', '--samples', '1', '--layers', 'layers', '-q'], dir);
      assert(r.code === 0, r.stderr);
      const shown = [];
      for (let i = 0; i < names.length; i++) {
        await page.selectOption('#layer-select', String(i));
        await page.waitForFunction((n) => document.getElementById('render').dataset.layer === n, names[i]);
        const img = await picture(page);
        shown.push(img);
        const ref = decodePng(readFileSync(join(dir, 'layers', `${names[i]}.png`)));
        const c = compare(img, ref, 1);
        assert(c.within >= 0.999, `${names[i]}: ${(c.within * 100).toFixed(2)}% of channels within 1/255 of the CLI's layer (max ${c.max})`);
        if (process.env.SAHNE_SCREENSHOTS && names[i] === 'reflection') {
          await page.screenshot({ path: join(process.env.SAHNE_SCREENSHOTS, 'layer-reflection.png') });
        }
      }
      assert(sameImage(shown[0], full), 'the beauty layer is the picture');
      for (let i = 1; i < names.length; i++) {
        assert(changedIn(shown[0], shown[i], 0, 0, 160, 120) > 0.05, `${names[i]} is not the picture`);
      }
      await page.selectOption('#layer-select', '0');
      await page.waitForFunction(() => document.getElementById('render').dataset.layer === 'beauty');
      assert(sameImage(await picture(page), full), 'back to the picture');
    },
  },
];

// POV-Ray scenes (.pov): opened with the file picker, converted in the browser into a scene
// document (TOML), rendered as the CLI renders the .pov; the reader's warnings and located
// errors are shown where scene errors are.
import { join } from 'node:path';
import { assert, assertMatches, cliRender, fixture, FIXTURES, picture, pixel, SAHNE_BIN } from './lib/helpers.mjs';
import { existsSync } from 'node:fs';

export const tests = [
  {
    name: 'a .pov file opened in the page shows its red sphere where POV-Ray puts it, with its warning',
    async run({ open }) {
      const page = await open();
      await page.setInputFiles('#file-input', [join(FIXTURES, 'red.pov')]);
      await page.waitForFunction(() => document.getElementById('scene-name').textContent === 'red.toml');
      const img = await picture(page);
      // POV-Ray's default 800 wide; the converter fits the height to the camera's `right` 1.33
      assert(img.width === 800 && Math.abs(img.height - 600) <= 2, `POV-Ray's default size: ${img.width}x${img.height}`);
      // the sphere is left of the centre (POV-Ray's +x is to the right); the right is background
      const [r, g, b] = pixel(img, 280, 300);
      assert(r > 100 && g < 20 && b < 20, `red sphere at (280, 300): ${[r, g, b]}`);
      const right = pixel(img, 620, 300);
      assert(right.every((c) => c < 5), `background at (620, 300): ${right}`);
      // the reader's warning, located, in the error box marked as a warning
      assert(await page.isVisible('#error'), 'the warning is shown');
      const text = await page.textContent('#error-text');
      assert(/^red\.pov:2:1: warning: .*a warning from red\.pov/.test(text), `the warning: ${text}`);
      assert(await page.$eval('#error', (e) => e.classList.contains('warning')), 'shown as a warning');
      // the converted scene is a scene like any other: the outline lists its sphere
      const doc = await page.evaluate(() => window.sahne.scene());
      assert(doc.objects.length === 1 && doc.objects[0].type === 'sphere', JSON.stringify(doc.objects));
      if (existsSync(SAHNE_BIN)) assertMatches(img, await cliRender(join(FIXTURES, 'red.pov')), 'red.pov');
    },
  },
  {
    name: 'a bad .pov and a missing include show their located errors and keep the picture',
    async run({ open }) {
      const page = await open();
      await page.evaluate((t) => window.sahne.loadScene(t, { name: 'red.pov' }), fixture('red.pov'));
      const good = await picture(page);
      const cases = {
        'bad.pov': 'camera { location <0, 0, -5> }\nsphere { <0, 0, 0>, 1 pigment { colour rgb <1, 0, 0> }\n',
        'inc.pov': '// the browser has no standard includes\n  #include "colors.inc"\nsphere { 0, 1 }\n',
      };
      for (const [name, text] of Object.entries(cases)) {
        const err = await page.evaluate(([t, n]) => window.sahne.loadScene(t, { name: n }).then(() => null, (e) => e.message), [text, name]);
        assert(err, `${name}: loadScene rejected`);
        assert(new RegExp(`^${name.replace('.', '\\.')}:\\d+:\\d+: `).test(err), `${name}: located: ${err}`);
        assert(await page.isVisible('#error'), `${name}: the error box is visible`);
        assert((await page.textContent('#error-text')) === err, `${name}: the page shows the message`);
        assert(!(await page.$eval('#error', (e) => e.classList.contains('warning'))), `${name}: an error, not a warning`);
        if (name === 'inc.pov') assert(err.startsWith('inc.pov:2:3: ') && err.includes('colors.inc'), err);
      }
      const after = await picture(page);
      assert(after.data.every((v, i) => v === good.data[i]), 'the last good picture stays');
      // the include given with the scene is found
      await page.evaluate(() => window.sahne.loadScene('#include "ball.inc"\ncamera { location <0, 0, -5> look_at 0 }\nlight_source { <5, 5, -5> color rgb 1 }\n',
        { name: 'inc.pov', assets: new Map([['ball.inc', new TextEncoder().encode('sphere { 0, 1 pigment { color rgb <0, 0, 1> } }')]]) }));
      const img = await picture(page);
      const [r, g, b] = pixel(img, 400, 300);
      assert(b > 100 && r < 20, `the included blue sphere: ${[r, g, b]}`);
      assert(!(await page.isVisible('#error')), 'no error, no warning');
    },
  },
];

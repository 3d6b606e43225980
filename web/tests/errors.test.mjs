// Errors: shown with the CLI's text, and the last good picture stays.
import { assert, cli, fixture, FIXTURES, picture, requireCli, sameImage, show } from './lib/helpers.mjs';

export const tests = [
  {
    name: 'a bad scene shows the same message as the CLI and keeps the old picture',
    async run({ open }) {
      requireCli();
      const page = await open();
      const good = await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      const err = await page.evaluate((t) => window.sahne.loadScene(t, { name: 'bad.toml' }).then(() => null, (e) => [String(e), e.message]), fixture('bad.toml'));
      assert(err, 'loadScene rejected');
      const c = await cli(['check', 'bad.toml'], FIXTURES);
      assert(c.code === 2, `the CLI refuses it too (exit ${c.code})`);
      const expected = c.stderr.trim().replace(/^error: /, '');
      assert(err[0] === expected && err[1] === expected, `rejected with the CLI's text:\n  page: ${err[0]}\n  cli:  ${expected}`);
      assert(expected === 'bad.toml:28:10: objects[1].radius: must be positive, found -0.5', `the message: ${expected}`);
      assert(await page.isVisible('#error'), 'the error box is visible');
      assert((await page.textContent('#error-text')) === expected, 'the page shows the same text');
      const state = await page.$eval('#render', (el) => el.dataset.state);
      assert(state === 'done', `the canvas is done, not rendering: ${state}`);
      assert(sameImage(good, await picture(page)), 'the old picture stays');
      // the old scene is still the one being edited and viewed
      const name = await page.textContent('#scene-name');
      assert(name === 'simple.toml', `still showing ${name}`);
      // a good scene clears the message
      await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      assert(!(await page.isVisible('#error')), 'the error box is gone');
    },
  },
  {
    name: 'a syntax error and an unknown key are reported as the CLI does',
    async run({ open }) {
      requireCli();
      const page = await open();
      await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      const cases = {
        'syntax.toml': fixture('simple.toml').replace('fov = 50', 'fov = = 50'),
        'unknown.toml': fixture('simple.toml').replace('radius = 0.5', 'radius = 0.5\nradios = 2'),
      };
      const { writeFileSync, mkdtempSync } = await import('node:fs');
      const { join } = await import('node:path');
      const { tmpdir } = await import('node:os');
      const dir = mkdtempSync(join(tmpdir(), 'sahne-err-'));
      for (const [name, text] of Object.entries(cases)) {
        writeFileSync(join(dir, name), text);
        const c = await cli(['check', name], dir);
        const expected = c.stderr.trim().replace(/^error: /gm, '');
        const got = await page.evaluate(([t, n]) => window.sahne.loadScene(t, { name: n }).then(() => 'loaded', (e) => e.message), [text, name]);
        assert(got === expected, `${name}:\n  page: ${got}\n  cli:  ${expected}`);
      }
    },
  },
  {
    name: 'a bad edit (negative radius) shows its error, keeps the picture, and fixing it re-renders',
    async run({ open }) {
      const page = await open();
      const good = await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      await page.evaluate(() => window.sahne.select({ kind: 'object', index: 1 }));
      await page.fill('#inspector [data-key="radius"] input', '-1');
      await page.waitForSelector('#error:not([hidden])');
      const text = await page.textContent('#error-text');
      assert(/objects\[1\]\.radius: must be positive, found -1/.test(text), `message: ${text}`);
      assert(sameImage(good, await picture(page)), 'the old picture stays');
      await page.fill('#inspector [data-key="radius"] input', '0.7');
      await page.waitForSelector('#error', { state: 'hidden' });
      assert(!sameImage(good, await picture(page)), 'the fixed scene renders');
    },
  },
  {
    name: 'a scene whose mesh is missing names the file; dropping the file afterwards loads it',
    async run({ open }) {
      const page = await open();
      await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      const { readFileSync } = await import('node:fs');
      const text = readFileSync(new URL('../../scenes/mesh.toml', import.meta.url), 'utf8');
      const msg = await page.evaluate((t) => window.sahne.loadScene(t, { name: 'mesh.toml' }).then(() => 'loaded', (e) => e.message), text);
      assert(/meshes\/knot\.obj/.test(msg) && /mesh\.toml/.test(msg), `names the file: ${msg}`);
      // now the OBJ alone, as if dropped on the page
      const obj = readFileSync(new URL('../../scenes/meshes/knot.obj', import.meta.url));
      await page.evaluate(async (b64) => {
        const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
        const dt = new DataTransfer();
        dt.items.add(new File([bytes], 'knot.obj'));
        document.getElementById('viewport').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
      }, obj.toString('base64'));
      await page.waitForFunction(() => document.getElementById('scene-name').textContent === 'mesh.toml');
      await picture(page);
      assert(!(await page.isVisible('#error')), 'no error once the mesh came');
    },
  },
];

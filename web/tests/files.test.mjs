// Files: the picker and drag and drop (scene plus meshes and images), downloads of the scene
// (TOML and JSON, which the CLI renders like the page) and of the picture (PNG).
import { readFileSync, writeFileSync, mkdtempSync, copyFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { assert, assertMatches, cliRender, decodePng, fixture, picture, ROOT, sameImage, show } from './lib/helpers.mjs';

export const tests = [
  {
    name: 'the file picker opens a TOML scene with its OBJ mesh',
    async run({ open }) {
      const page = await open();
      await page.setInputFiles('#file-input', [join(ROOT, 'scenes/mesh.toml'), join(ROOT, 'scenes/meshes/knot.obj')]);
      await page.waitForFunction(() => document.getElementById('scene-name').textContent === 'mesh.toml');
      await page.evaluate(() => window.sahne.whenDone());
      const objs = await page.locator('#objects .item').allTextContents();
      assert(objs.some((t) => /mesh/.test(t)), `the outline lists the mesh: ${objs}`);
      assert(!(await page.isVisible('#error')), 'no error');
    },
  },
  {
    name: 'dropping a JSON scene with a PNG texture renders it like the CLI',
    async run({ open }) {
      const page = await open();
      // the textures example as JSON, in a folder of its own with its texture
      const dir = mkdtempSync(join(tmpdir(), 'sahne-drop-'));
      mkdirSync(join(dir, 'textures'));
      copyFileSync(join(ROOT, 'scenes/textures/tiles.png'), join(dir, 'textures/tiles.png'));
      const json = await page.evaluate(async (t) => {
        const { sceneToJson } = await import('./pkg/sahne_wasm.js');
        const d = JSON.parse(sceneToJson(t, 'toml'));
        d.render.width = 160; d.render.height = 120;
        return JSON.stringify(d, null, 1);
      }, readFileSync(join(ROOT, 'scenes/textures.toml'), 'utf8'));
      writeFileSync(join(dir, 'textures.json'), json);
      const png = readFileSync(join(dir, 'textures/tiles.png')).toString('base64');
      await page.evaluate(([text, b64]) => {
        const dt = new DataTransfer();
        dt.items.add(new File([text], 'textures.json', { type: 'application/json' }));
        dt.items.add(new File([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], 'tiles.png', { type: 'image/png' }));
        document.getElementById('viewport').dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
      }, [json, png]);
      await page.waitForFunction(() => document.getElementById('scene-name').textContent === 'textures.json');
      const img = await picture(page);
      assertMatches(img, await cliRender(join(dir, 'textures.json')), 'dropped textures.json');
    },
  },
  {
    name: 'downloads: the edited scene as TOML and JSON renders in the CLI like the page; the PNG is the picture',
    async run({ open }) {
      const page = await open();
      await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      await page.click('[data-add-object="box"]');
      await page.click('[data-add-light="spot"]');
      await page.waitForFunction(() => window.sahne.scene().lights.length === 2);
      const img = await picture(page);
      const dir = mkdtempSync(join(tmpdir(), 'sahne-dl-'));
      for (const kind of ['toml', 'json']) {
        const [dl] = await Promise.all([page.waitForEvent('download'), page.evaluate((k) => document.querySelector(`[data-download="${k}"]`).click(), kind)]);
        assert(dl.suggestedFilename() === `simple.${kind}`, `file name ${dl.suggestedFilename()}`);
        const path = join(dir, `simple.${kind}`);
        await dl.saveAs(path);
        assertMatches(img, await cliRender(path), `downloaded ${kind}`);
      }
      const toml = readFileSync(join(dir, 'simple.toml'), 'utf8');
      assert(/^version = 1\n\n\[render\]/.test(toml) && /\n\[\[objects\]\]\ntype = "box"/.test(toml), `tidy TOML:\n${toml.slice(0, 200)}`);
      const [dl] = await Promise.all([page.waitForEvent('download'), page.evaluate(() => document.querySelector('[data-download="png"]').click())]);
      await dl.saveAs(join(dir, 'out.png'));
      const png = decodePng(readFileSync(join(dir, 'out.png')));
      assert(sameImage(png, { ...img, data: Uint8Array.from(img.data) }), 'the PNG holds the picture');
    },
  },
];

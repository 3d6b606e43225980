// The page takes the format's keys, defaults and format detection from the wasm module
// (sahne_scene's schema and Format::detect), and its camera from the core: keys the page's own
// copy lacked are offered, and what it shows is what the renderer reads.
import { assert, fixture, show } from './lib/helpers.mjs';

export const tests = [
  {
    name: 'the editor offers a Whitted material\'s shadow_catcher and metallic, and edits them',
    async run({ open }) {
      const page = await open();
      await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      await page.evaluate(() => window.sahne.select({ kind: 'object', index: 1 }));
      const catcher = page.locator('#inspector [data-key="shadow_catcher"] input[type=checkbox]');
      assert(await catcher.count() === 1, 'a shadow_catcher box');
      assert(!(await catcher.isChecked()), 'off by the format\'s default');
      await catcher.check();
      await page.waitForFunction(() => window.sahne.scene().materials.red.shadow_catcher === true);
      await page.locator('#inspector [data-key="metallic"] input[type=number]').fill('0.5');
      await page.waitForFunction(() => window.sahne.scene().materials.red.metallic === 0.5);
      await page.evaluate(() => window.sahne.whenDone());
      assert(await page.evaluate(() => window.sahne.app.error) === null, 'the edited scene renders');
    },
  },
  {
    name: 'a mesh shows its variant and material colours, from the schema, and the renderer reads them',
    async run({ open }) {
      const page = await open();
      const text = `${fixture('simple.toml')}\n[[objects]]\ntype = "mesh"\nfile = "tri.obj"\n`;
      await page.evaluate(async (t) => {
        const obj = new TextEncoder().encode('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
        await window.sahne.loadScene(t, { name: 'mesh.toml', assets: new Map([['tri.obj', obj]]) });
      }, text);
      await page.evaluate(() => window.sahne.select({ kind: 'object', index: 2 }));
      for (const key of ['file', 'variant', 'material_colors']) {
        assert(await page.locator(`#inspector [data-key="${key}"]`).count() === 1, `a ${key} field`);
      }
      const colours = page.locator('#inspector [data-key="material_colors"] input');
      await colours.fill('{"#0": [0, 1, 0]}');
      await colours.press('Enter');
      await page.waitForFunction(() => JSON.stringify(window.sahne.scene().objects[2].material_colors) === '{"#0":[0,1,0]}');
      // an OBJ has no glTF materials: the renderer read the key, and says so where it is
      await page.waitForFunction(() => /objects\[2\]\.material_colors/.test(window.sahne.app.error || ''));
    },
  },
  {
    name: 'the page\'s key lists and defaults are the wasm module\'s schema',
    async run({ open }) {
      const page = await open();
      const r = await page.evaluate(async () => {
        const { sceneSchema } = await import('./pkg/sahne_wasm.js');
        const doc = await import('./js/scene-doc.js');
        const s = JSON.parse(sceneSchema());
        return {
          render: JSON.stringify(doc.renderKeys().map((k) => [k[0], k[2]])) === JSON.stringify(s.render.map((k) => [k.key, k.default])),
          settings: doc.renderSettings({}),
          pbr: doc.materialKeys({ model: 'pbr' }).map((k) => k[0]),
          order: Object.keys(doc.canonical({ lights: [], objects: [], version: 1, render: {} })),
        };
      });
      assert(r.render, 'the render keys are the schema\'s');
      assert(r.settings.width === 800 && r.settings.height === 600 && r.settings.tone_map === 'none', JSON.stringify(r.settings));
      assert(r.pbr.includes('metallic') && r.pbr.includes('shadow_catcher') && r.pbr[0] === 'model', r.pbr.join());
      assert(r.order.join() === 'version,render,objects,lights', r.order.join());
    },
  },
  {
    name: 'a JSON scene under a name without .json is read as JSON (Format::detect via wasm)',
    async run({ open }) {
      const page = await open();
      // broken JSON: the message must be the JSON reader's, as the CLI gives it
      const bad = '\ufeff {"version": 1, "objects": [}';
      const r = await page.evaluate(async (t) => {
        const { checkScene } = await import('./pkg/sahne_wasm.js');
        const as = (f) => { try { checkScene(t, f, 'pasted'); return null; } catch (e) { return e.message; } };
        let got = null;
        try { await window.sahne.loadScene(t, { name: 'pasted' }); } catch (e) { got = e.message; }
        return { got, json: as('json'), toml: as('toml') };
      }, bad);
      assert(r.json && r.json !== r.toml, `the two readers differ: ${JSON.stringify(r)}`);
      assert(r.got === r.json, `read as JSON: ${r.got} (JSON: ${r.json})`);
      const good = JSON.stringify({ version: 1, render: { width: 32, height: 24 }, objects: [] });
      await show(page, good, { name: 'pasted' });
      assert(await page.evaluate(() => window.sahne.frame().width) === 32, 'the JSON scene loaded');
    },
  },
  {
    name: 'the page projects with the core camera: a sphere\'s centre projects onto the sphere',
    async run({ open }) {
      const page = await open();
      await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      const r = await page.evaluate(async () => {
        const cam = await import('./js/camera.js');
        const { viewOfScene } = await import('./pkg/sahne_wasm.js');
        const v = window.sahne.view();
        const c = document.getElementById('render');
        const q = cam.project(v, c.width, c.height, [-1.3, 0.5, 0]);
        const hit = await window.sahne.pick(q[0], q[1]);
        const fromText = Array.from(viewOfScene(window.sahne.app.doc ? JSON.stringify(window.sahne.scene()) : '', 'json'));
        return { q, hit, same: JSON.stringify(fromText) === JSON.stringify(cam.viewToArray(v)), behind: cam.project(v, c.width, c.height, [0, 1, 9]) };
      });
      assert(r.hit && r.hit[3] === 1, `the ball is under its projected centre: ${JSON.stringify(r)}`);
      assert(r.same, 'viewOfScene is the view the workers render');
      assert(r.behind === null, 'a point behind the camera has no place');
    },
  },
];

// <sahne-viewer>'s part API on the demo phone (web/viewer/models/phone, built by
// web/tools/make-models.mjs): setTexture changes the screen's pixels and nothing else of note,
// each change resolves once the picture shows it, and the scene the viewer renders (with the
// format's part keys) is the CLI's picture.
import { copyFileSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { assert, assertRegionsMatch, cliRender, requireCli, WEB } from './lib/helpers.mjs';
import { PHONE, nextPicture, viewerPicture, withViewer } from './lib/viewer.mjs';

const src = `../../${PHONE}`;
const SIZE = { width: 240, height: 180 };

/** The pixels (indices) where two pictures differ by more than `tol` in a channel. */
function changed(a, b, tol = 12) {
  const out = new Set();
  for (let i = 0; i < a.data.length; i += 4) {
    if ([0, 1, 2].some((c) => Math.abs(a.data[i + c] - b.data[i + c]) > tol)) out.add(i / 4);
  }
  return out;
}

/** The CLI's render of the viewer's scene, beside the phone and the texture files it names. */
function cliRenderScene(doc, files) {
  const dir = mkdtempSync(join(tmpdir(), 'sahne-parts-'));
  copyFileSync(join(WEB, PHONE), join(dir, 'phone.glb'));
  for (const [name, bytes] of Object.entries(files)) writeFileSync(join(dir, name), Buffer.from(bytes));
  writeFileSync(join(dir, 'scene.json'), JSON.stringify(doc));
  return cliRender('scene.json', [], dir);
}

/** Draws a plain screen of colour `color` on a canvas in the page (window.menu). */
const paintScreen = (page, color) => page.evaluate((c) => {
  const canvas = document.createElement('canvas');
  canvas.width = 64;
  canvas.height = 128;
  const g = canvas.getContext('2d');
  g.fillStyle = c;
  g.fillRect(0, 0, 64, 128);
  window.menu = canvas;
}, color);

export const tests = [
  {
    name: 'setTexture changes the screen, resolves once the picture shows it, and renders as the CLI',
    async run(ctx) {
      requireCli();
      await withViewer(ctx, { src, 'camera-orbit': '0deg 85deg auto' }, async (page) => {
        const plain = await viewerPicture(page);
        const parts = await page.evaluate(() => document.getElementById('v').parts.map((p) => p.name));
        assert(['body', 'screen', 'button-power', 'button-volume-up'].every((n) => parts.includes(n)), `parts ${parts}`);
        // the screen's pixels: those of a white screen that change when it is hidden (the black
        // glass shows)
        await paintScreen(page, '#ffffff');
        const white = await nextPicture(page, () => page.evaluate(() => document.getElementById('v').setTexture('screen', 'emissive', window.menu)));
        const hidden = await nextPicture(page, () => page.evaluate(() => document.getElementById('v').setVisible('screen', false)));
        const screen = changed(white, hidden);
        assert(screen.size > 0.05 * plain.width * plain.height, `the screen covers part of the picture: ${screen.size} pixels`);
        await nextPicture(page, () => page.evaluate(() => document.getElementById('v').setVisible('screen', true)));
        await paintScreen(page, '#ff0000');
        // the promise resolves with the new screen on the canvas
        const shown = await page.evaluate(async () => {
          const v = document.getElementById('v');
          const ok = await v.setTexture('screen', 'emissive', window.menu);
          const i = v.image();
          return { ok, width: i.width, height: i.height, data: Array.from(i.data) };
        });
        assert(shown.ok === true, `setTexture resolved ${shown.ok}`);
        const early = changed(white, shown);
        assert([...early].filter((i) => screen.has(i)).length > 0.5 * screen.size, 'the screen changed as soon as the promise resolved');
        const red = await viewerPicture(page);
        const diff = changed(white, red);
        const inside = [...diff].filter((i) => screen.has(i)).length;
        assert(inside > 0.9 * screen.size, `most of the screen changed: ${inside} of ${screen.size}`);
        // the screen's light reaches the floor and the frame a little (path traced): almost all
        // the change is on the screen
        assert(inside >= 0.97 * diff.size, `the change is on the screen: ${inside} of ${diff.size} changed pixels`);
        let reds = 0;
        for (const i of screen) if (red.data[4 * i] > red.data[4 * i + 1] + 60) reds++;
        assert(reds > 0.9 * screen.size, `the screen is red: ${reds} of ${screen.size}`);
        // the scene carries the texture as a file: the CLI renders the same picture
        const { doc, files } = await page.evaluate(() => {
          const v = document.getElementById('v');
          return { doc: v.scene(), files: Object.fromEntries(Object.entries(v.looks.fileMap()).map(([k, b]) => [k, Array.from(b)])) };
        });
        const slot = doc.objects[0].material_textures.screen.emissive;
        assert(files[slot], `the scene names the texture file ${slot}: ${Object.keys(files)}`);
        assertRegionsMatch(red, await cliRenderScene(doc, files), 'viewer vs sahne render of its scene');
        // null gives the file's screen back
        const back = await nextPicture(page, () => page.evaluate(() => document.getElementById('v').setTexture('screen', 'emissiveTexture', null)));
        assert(changed(plain, back).size <= 0.002 * plain.width * plain.height, 'the file\'s screen again');
      }, SIZE);
    },
  },
  {
    name: 'setMaterial, setEmissive and setVisible change the parts they name, as the CLI renders them',
    async run(ctx) {
      requireCli();
      await withViewer(ctx, { src, 'camera-orbit': '30deg 80deg auto' }, async (page) => {
        const plain = await viewerPicture(page);
        const after = await nextPicture(page, () => page.evaluate(async () => {
          const v = document.getElementById('v');
          v.setMaterial('body', 'coral');
          v.setEmissive('screen', [0, 0, 0]);
          await v.setVisible('camera-ring', false);
        }));
        assert(changed(plain, after).size > 0.1 * plain.width * plain.height, 'the phone changed');
        const doc = await page.evaluate(() => document.getElementById('v').scene());
        const mesh = doc.objects[0];
        assert(mesh.part_materials.body === 'coral' && mesh.part_emission.screen.join() === '0,0,0' && mesh.hidden_parts.join() === 'camera-ring',
          `the scene carries the changes: ${JSON.stringify(mesh)}`);
        assertRegionsMatch(after, await cliRenderScene(doc, {}), 'viewer vs sahne render of its scene');
        // a coral body: red where the phone changed
        let r = 0, g = 0;
        for (const i of changed(plain, after)) { r += after.data[4 * i]; g += after.data[4 * i + 1]; }
        assert(r > g * 1.3, `coral: ${r} vs ${g}`);
      }, SIZE);
    },
  },
  {
    name: 'orientation and scale place the model, the studio fits it, and the CLI renders the same',
    async run(ctx) {
      requireCli();
      await withViewer(ctx, { src }, async (page) => {
        const upright = await viewerPicture(page);
        // model-viewer's: a change after the model shows keeps the view until updateFraming()
        const lying = await nextPicture(page, () => page.evaluate(async () => {
          const v = document.getElementById('v');
          v.setAttribute('orientation', '0deg -90deg 0deg'); // the phone on its back
          v.setAttribute('scale', '1.5 1.5 1.5');
          await v.updateFraming();
        }));
        assert(changed(upright, lying).size > 0.1 * upright.width * upright.height, 'the phone lies down');
        const doc = await page.evaluate(() => document.getElementById('v').scene());
        const t = doc.objects[0].transform;
        const scale = [t && t.scale].flat(); // one factor, or one per axis
        assert(t && Math.abs(t.rotate[0] + 90) < 1e-9 && scale.every((k) => k === 1.5), `the scene places it: ${JSON.stringify(t)}`);
        assertRegionsMatch(lying, await cliRenderScene(doc, {}), 'viewer vs sahne render of its scene');
      }, SIZE);
    },
  },
  {
    name: 'a texture set by setTexture goes to the render server with the scene that names it',
    async run(ctx) {
      const srv = await ctx.sahneServe();
      await withViewer(ctx, { src }, async (page) => {
        await viewerPicture(page);
        await paintScreen(page, '#ff0000');
        const local = await nextPicture(page, () => page.evaluate(() => document.getElementById('v').setTexture('screen', 'emissive', window.menu)));
        const remote = await nextPicture(page, () => page.evaluate((url) => document.getElementById('v').setAttribute('server', url), srv.url));
        const err = await page.evaluate(() => document.getElementById('v').shadowRoot.querySelector('.error').textContent);
        assert(err === '', `no error: ${err}`);
        assertRegionsMatch(remote, local, 'server picture with the new screen');
      }, SIZE);
    },
  },
  {
    name: 'a part or material the model lacks is a TypeError naming what it has',
    async run(ctx) {
      await withViewer(ctx, { src }, async (page) => {
        await viewerPicture(page);
        const errors = await page.evaluate(async () => {
          const v = document.getElementById('v');
          const out = [];
          for (const call of [() => v.setMaterial('antenna', 'coral'), () => v.setMaterial('body', 'gold'),
            () => v.setTexture('screen', 'albedo', new ImageData(2, 2)), () => v.setEmissive('screen', 'red')]) {
            try { await call(); out.push('no error'); } catch (e) { out.push(`${e.name}: ${e.message}`); }
          }
          return out;
        });
        assert(/^TypeError: .*has no part `antenna`; its parts are `body`, `glass`, `screen`/.test(errors[0]), errors[0]);
        assert(/^TypeError: .*has no material `gold`; its materials are `graphite`/.test(errors[1]), errors[1]);
        assert(/^TypeError: setTexture: no texture slot `albedo`/.test(errors[2]), errors[2]);
        assert(/^TypeError: setEmissive: a colour is/.test(errors[3]), errors[3]);
        // nothing was changed by them: the element is still done, without an error
        const state = await page.evaluate(() => document.getElementById('v').dataset.state);
        assert(state === 'done', `state ${state}`);
      });
    },
  },
  {
    name: 'the demo phone at /viewer/ of sahne serve: its buttons walk the menus on its screen',
    async run(ctx) {
      requireCli();
      const srv = await ctx.sahneServe();
      const context = await ctx.browser.newContext({ viewport: { width: 1000, height: 1400 } });
      try {
        const page = await context.newPage();
        const problems = [];
        page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
        page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
        await page.goto(`${srv.url}viewer/`);
        await demo(page);
        assert(problems.length === 0, `errors on the page:\n    ${problems.join('\n    ')}`);
      } finally {
        await context.close().catch(() => {});
      }
    },
  },
];

/** Presses the demo page's phone: its own buttons, then the screen on the model. */
async function demo(page) {
  const status = () => page.locator('#phone-status').textContent();
  const phonePicture = async () => {
    await page.waitForFunction(() => document.getElementById('phone').dataset.state === 'done', null, { timeout: 60_000 });
    return page.evaluate(() => {
      const i = document.getElementById('phone').image();
      return { width: i.width, height: i.height, data: Array.from(i.data) };
    });
  };
  await page.waitForFunction(() => /menu: on screen/.test(document.getElementById('phone-status').textContent), null, { timeout: 60_000 });
  const home = await phonePicture();
  const n = home.width * home.height;
  // the page's own button
  await page.click('button[data-press="button-volume-down"]');
  await page.waitForFunction(() => /button-volume-down: on screen/.test(document.getElementById('phone-status').textContent), null, { timeout: 60_000 });
  const down = await phonePicture();
  const moved = changed(home, down).size;
  assert(moved > 0.002 * n && moved < 0.2 * n, `the selection moved on the screen: ${moved} of ${n} pixels`);
  // a press on the model itself: the screen (part-click) opens the selected entry
  const box = await page.locator('#phone').boundingBox();
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await page.waitForFunction(() => /screen: on screen/.test(document.getElementById('phone-status').textContent), null, { timeout: 60_000 });
  const opened = await phonePicture();
  assert(changed(down, opened).size > moved, 'another menu, with its own colour, fills the screen');
  assert(/^screen: on screen \d+ ms after the press$/.test(await status()), await status());
  await page.click('button[data-variant="coral"]');
  assert(await page.evaluate(() => document.getElementById('phone').variant) === 'coral', 'the colour is a variant');
}

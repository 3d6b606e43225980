// Share links and ?scene=NAME: the whole scene in the URL reopens the same picture.
import { assert, fixture, picture, sameImage, show } from './lib/helpers.mjs';

async function shareLink(page) {
  await page.click('#btn-share');
  await page.waitForFunction(() => document.getElementById('share-link') && document.getElementById('share-link').value);
  return page.inputValue('#share-link');
}

export const tests = [
  {
    name: 'the share link reopens the same scene with the same pixels',
    async run({ open }) {
      const page = await open();
      const img = await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      const url = await shareLink(page);
      assert(/#scene=z\./.test(url), `a compressed scene in the fragment: ${url.slice(0, 80)}`);
      const other = await open(url.slice(url.indexOf('?') >= 0 ? url.indexOf('?') : url.indexOf('#')).replace(/^\?empty=1/, ''));
      const again = await picture(other);
      assert(sameImage(img, again), 'same pixels');
      const doc = await other.evaluate(() => window.sahne.scene());
      assert(doc.objects.length === 2 && doc.objects[1].name === 'left ball', 'same scene');
    },
  },
  {
    name: 'a share link keeps edits and the orbited view, and fetches the example\'s textures again',
    async run({ open }) {
      const page = await open();
      await page.evaluate(() => window.sahne.openExample('textures', { overrides: { width: 160, height: 120 } }));
      await picture(page);
      await page.evaluate(() => {
        const { app } = window.sahne;
        app.edit((d) => { d.objects[1].radius = 0.9; });
        const v = app.currentView;
        app.setView({ ...v, position: [v.position[0] + 1.5, v.position[1] + 0.5, v.position[2]] });
      });
      const img = await picture(page);
      const url = await shareLink(page);
      assert(/&base=scenes%2F/.test(url), 'the link says where the textures are');
      const other = await open(url.slice(url.indexOf('#')));
      const again = await picture(other);
      assert(sameImage(img, again), 'same pixels (view baked into the camera, texture fetched)');
    },
  },
  {
    name: '?scene=NAME opens that example',
    async run({ open }) {
      const page = await open('?scene=textures');
      await picture(page);
      assert((await page.textContent('#scene-name')) === 'textures.toml', 'the textures example is shown');
      assert((await page.$eval('#render', (c) => `${c.width}x${c.height}`)) === '640x480', 'at its own size');
    },
  },
];

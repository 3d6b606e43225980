// Editing in the page: add, select, move, resize, recolour, delete; lights; render settings.
import { assert, changedIn, fixture, picture, show, pixel, sameImage } from './lib/helpers.mjs';

/** Canvas pixel (x, y) to page coordinates. */
async function at(page, x, y) {
  const box = await page.locator('#render').boundingBox();
  const size = await page.$eval('#render', (c) => [c.width, c.height]);
  return [box.x + ((x + 0.5) * box.width) / size[0], box.y + ((y + 0.5) * box.height) / size[1]];
}

async function clickAt(page, x, y) {
  const [px, py] = await at(page, x, y);
  await page.mouse.click(px, py);
}

/** Canvas position of a world point, by the page's own camera math. */
const project = (page, p) => page.evaluate(async (q) => {
  const cam = await import('./js/camera.js');
  const c = document.getElementById('render');
  return cam.project(window.sahne.view(), c.width, c.height, q);
}, p);

export const tests = [
  {
    name: 'adding a sphere changes the picture where it should, and only there',
    async run({ open }) {
      const page = await open();
      const before = await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      await page.click('[data-add-object="sphere"]');
      await page.waitForFunction(() => window.sahne.scene().objects.length === 3);
      const after = await picture(page);
      const s = (await page.evaluate(() => window.sahne.scene())).objects[2];
      assert(s.type === 'sphere' && s.radius > 0, `a sphere was added: ${JSON.stringify(s)}`);
      const [cx, cy] = await project(page, s.center);
      assert(Math.abs(cx - 80) < 2 && Math.abs(cy - 60) < 2, `it sits in the middle of the view (${cx}, ${cy})`);
      const r = 6; // well inside its silhouette (about 10 pixels)
      const inside = changedIn(before, after, Math.round(cx - r), Math.round(cy - r), Math.round(cx + r), Math.round(cy + r));
      assert(inside > 0.95, `pixels under the new sphere changed: ${inside}`);
      // the sky above it and the red ball on the left stay as they were
      assert(changedIn(before, after, 0, 0, 160, 20) === 0, 'the sky is untouched');
      assert(changedIn(before, after, 0, 30, 40, 80) < 0.02, 'the left ball is untouched');
      const title = await page.textContent('#inspector-title');
      assert(/sphere #2/.test(title), `the new sphere is selected: ${title}`);
    },
  },
  {
    name: 'clicking the image selects the object under the pointer; empty sky deselects',
    async run({ open }) {
      const page = await open();
      await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      const [x, y] = await project(page, [-1.3, 0.5, 0]);
      await clickAt(page, Math.round(x), Math.round(y));
      await page.waitForFunction(() => /left ball/.test(document.getElementById('inspector-title').textContent));
      assert(await page.locator('#objects .item.selected').textContent().then((t) => t.includes('left ball')), 'the outline marks it');
      await clickAt(page, 80, 5);
      await page.waitForFunction(() => document.getElementById('inspector-title').textContent === 'Nothing selected');
    },
  },
  {
    name: 'dragging the selected object moves it; the inspector resizes and recolours it; Delete removes it',
    async run({ open }) {
      const page = await open();
      const start = await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      const [x, y] = await project(page, [-1.3, 0.5, 0]);
      await clickAt(page, Math.round(x), Math.round(y));
      await page.waitForFunction(() => /left ball/.test(document.getElementById('inspector-title').textContent));
      // drag it 30 pixels to the right
      const [px, py] = await at(page, Math.round(x), Math.round(y));
      const [qx] = await at(page, Math.round(x) + 30, Math.round(y));
      await page.mouse.move(px, py);
      await page.mouse.down();
      for (let i = 1; i <= 6; i++) await page.mouse.move(px + ((qx - px) * i) / 6, py, { steps: 2 });
      await page.mouse.up();
      await page.waitForFunction(() => window.sahne.scene().objects[1].center[0] > -1.0);
      const moved = await picture(page);
      const c = (await page.evaluate(() => window.sahne.scene())).objects[1].center;
      assert(c[0] > -1.0 && Math.abs(c[1] - 0.5) < 0.05 && Math.abs(c[2]) < 0.05, `moved right in the view plane: ${c}`);
      assert(changedIn(start, moved, 0, 0, 160, 120) > 0.03, 'the picture changed');
      // resize with the inspector
      await page.fill('#inspector [data-key="radius"] input', '0.8');
      await page.waitForFunction(() => window.sahne.scene().objects[1].radius === 0.8);
      const bigger = await picture(page);
      assert(changedIn(moved, bigger, 0, 0, 160, 120) > 0.03, 'resizing changed the picture');
      // recolour the named material "red" to green
      const [gx, gy] = (await project(page, c)).map(Math.round);
      await page.locator('#inspector .group [data-key="color"] input[type=color]').first().fill('#10c020');
      await page.waitForFunction(() => window.sahne.scene().materials.red.color === '#10c020');
      const green = await picture(page);
      const [r, g] = pixel(green, gx, gy);
      assert(g > r, `the ball is green now: ${pixel(green, gx, gy)}`);
      // and delete it
      await page.locator('#render').focus();
      await page.keyboard.press('Delete');
      await page.waitForFunction(() => window.sahne.scene().objects.length === 1);
      const gone = await picture(page);
      const bg = pixel(gone, gx, gy);
      assert(!(bg[1] > bg[0] + 40), `the ball is gone: ${bg}`);
    },
  },
  {
    name: 'discs, planes and boxes can be added; lights of every type added and changed',
    async run({ open }) {
      const page = await open();
      let last = await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      for (const [i, type] of ['disc', 'box', 'plane'].entries()) {
        await page.click(`[data-add-object="${type}"]`);
        // (the floor is a plane already: wait for the new object)
        await page.waitForFunction(([t, n]) => window.sahne.scene().objects.length === n && window.sahne.scene().objects.at(-1).type === t, [type, 3 + i]);
        const img = await picture(page);
        assert(changedIn(last, img, 0, 0, 160, 120) > 0.01, `adding a ${type} changed the picture`);
        last = img;
      }
      last = await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      for (const [i, type] of ['point', 'directional', 'spot', 'area'].entries()) {
        await page.click(`[data-add-light="${type}"]`);
        await page.waitForFunction(([t, n]) => window.sahne.scene().lights.length === n && window.sahne.scene().lights.at(-1).type === t, [type, 2 + i]);
        const img = await picture(page);
        assert(changedIn(last, img, 0, 0, 160, 120) > 0.01, `adding a ${type} light changed the picture`);
        last = img;
        await page.fill('#inspector [data-key="intensity"] input', '0.3');
        await page.waitForFunction(() => window.sahne.scene().lights.at(-1).intensity === 0.3);
        const dimmer = await picture(page);
        assert(!sameImage(dimmer, last), `changing the ${type} light's intensity changed the picture`);
        last = dimmer;
      }
      // move the spot light with the inspector
      await page.click('#lights .item >> nth=3');
      await page.fill('#inspector [data-key="position"] input >> nth=0', '-2');
      await page.waitForFunction(() => window.sahne.scene().lights[3].position[0] === -2);
      const img = await picture(page);
      assert(!sameImage(img, last), 'moving the spot light changed the picture');
    },
  },
  {
    name: 'a light\'s marker in the image can be dragged to move the light',
    async run({ open }) {
      const page = await open();
      await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      await page.click('[data-add-light="point"]');
      await page.waitForFunction(() => window.sahne.scene().lights.length === 2);
      const before = await picture(page);
      const p0 = (await page.evaluate(() => window.sahne.scene())).lights[1].position;
      const q = await project(page, p0);
      assert(q && q[0] > 0 && q[0] < 160 && q[1] > 0 && q[1] < 120, `the new light is in view: ${q}`);
      const [ax, ay] = await at(page, Math.round(q[0]), Math.round(q[1]));
      const [bx, by] = await at(page, Math.round(q[0]) - 40, Math.round(q[1]) + 10);
      await page.mouse.move(ax, ay);
      await page.mouse.down();
      await page.mouse.move(bx, by, { steps: 6 });
      await page.mouse.up();
      await page.waitForFunction((x) => window.sahne.scene().lights[1].position[0] < x - 0.3, p0[0]);
      const after = await picture(page);
      assert(changedIn(before, after, 0, 0, 160, 120) > 0.05, 'moving the light changed the shading');
      const title = await page.textContent('#inspector-title');
      assert(/point #1/.test(title), `the light is selected: ${title}`);
      assert(await page.evaluate(() => window.sahne.app.view === null), 'the drag did not orbit the camera');
    },
  },
  {
    name: 'render settings: size, samples and background re-render at once',
    async run({ open }) {
      const page = await open();
      await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      await page.click('[data-select="render"]');
      await page.fill('#inspector [data-key="width"] input', '200');
      await page.fill('#inspector [data-key="samples"] input', '2');
      await page.waitForFunction(() => window.sahne.scene().render.width === 200 && window.sahne.scene().render.samples === 2);
      const img = await picture(page);
      const attrs = await page.$eval('#render', (c) => [c.width, c.height, c.dataset.samples]);
      assert(img.width === 200 && attrs.join() === '200,120,2', `canvas ${attrs}`);
      await page.fill('#inspector [data-key="background"] input[type=text]', '[1, 0, 0]');
      await page.locator('#inspector [data-key="background"] input[type=text]').press('Enter');
      await page.waitForFunction(() => JSON.stringify(window.sahne.scene().render.background) === '[1,0,0]');
      const red = await picture(page);
      assert(pixel(red, 100, 2).join() === '255,0,0', `red sky: ${pixel(red, 100, 2)}`);
    },
  },
];

// The view: orbit, zoom and pan with mouse, wheel and touch; reset restores the scene's camera.
import { assert, changedIn, fixture, picture, show, sameImage } from './lib/helpers.mjs';

async function drag(page, from, to, opts = {}) {
  const box = await page.locator('#render').boundingBox();
  const p = (f) => [box.x + f[0] * box.width, box.y + f[1] * box.height];
  const [ax, ay] = p(from), [bx, by] = p(to);
  await page.mouse.move(ax, ay);
  await page.mouse.down({ button: opts.button || 'left' });
  await page.mouse.move(bx, by, { steps: 8 });
  await page.mouse.up({ button: opts.button || 'left' });
}

export const tests = [
  {
    name: 'dragging orbits the camera (the picture changes) and Reset view restores it exactly',
    async run({ open }) {
      const page = await open();
      const start = await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      await drag(page, [0.5, 0.5], [0.8, 0.45]);
      await page.waitForFunction(() => window.sahne.app.view !== null);
      const orbited = await picture(page);
      const v = await page.evaluate(() => window.sahne.view());
      assert(Math.abs(Math.hypot(v.position[0], v.position[1] - 0.5, v.position[2]) - Math.hypot(0, 0.5, 5)) < 1e-6,
        'the eye keeps its distance from the target');
      assert(changedIn(start, orbited, 0, 0, 160, 120) > 0.2, 'the picture changed');
      await page.click('#btn-reset-view');
      await page.waitForFunction(() => window.sahne.app.view === null);
      const back = await picture(page);
      assert(sameImage(start, back), 'reset gives back the very same pixels');
    },
  },
  {
    name: 'the wheel zooms, right-drag pans, R resets',
    async run({ open }) {
      const page = await open();
      const start = await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      const box = await page.locator('#render').boundingBox();
      await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
      await page.mouse.wheel(0, -300);
      await page.waitForFunction(() => window.sahne.app.view !== null);
      const zoomed = await picture(page);
      const d = await page.evaluate(() => { const v = window.sahne.view(); return Math.hypot(v.position[0] - v.lookAt[0], v.position[1] - v.lookAt[1], v.position[2] - v.lookAt[2]); });
      assert(d < Math.hypot(0.5, 5) - 0.1, `closer to the target: ${d}`);
      assert(changedIn(start, zoomed, 0, 0, 160, 120) > 0.2, 'zooming changed the picture');
      const before = await page.evaluate(() => window.sahne.view().lookAt);
      await drag(page, [0.5, 0.5], [0.3, 0.5], { button: 'right' });
      await page.waitForFunction((b) => window.sahne.view().lookAt[0] !== b[0], before);
      const after = await page.evaluate(() => window.sahne.view().lookAt);
      assert(after[0] > before[0], `dragging left pans the view to the right: ${before} -> ${after}`);
      await picture(page);
      await page.locator('#render').focus();
      await page.keyboard.press('r');
      await page.waitForFunction(() => window.sahne.app.view === null);
      assert(sameImage(start, await picture(page)), 'R resets the view');
    },
  },
  {
    name: 'touch: one finger orbits, two fingers pinch to zoom',
    async run({ open }) {
      const page = await open('?empty=1', { width: 1000, height: 800 });
      const start = await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      // synthetic pointer events of type touch, as a touch screen sends them
      const touch = (events) => page.evaluate((evs) => {
        const c = document.getElementById('render');
        const r = c.getBoundingClientRect();
        for (const [type, id, fx, fy] of evs) {
          c.dispatchEvent(new PointerEvent(type, { pointerId: id, pointerType: 'touch', isPrimary: id === 1,
            clientX: r.left + fx * r.width, clientY: r.top + fy * r.height, bubbles: true, button: 0, buttons: type === 'pointerup' ? 0 : 1 }));
        }
      }, events);
      await touch([['pointerdown', 1, 0.5, 0.5], ['pointermove', 1, 0.6, 0.5], ['pointermove', 1, 0.7, 0.5], ['pointerup', 1, 0.7, 0.5]]);
      await page.waitForFunction(() => window.sahne.app.view !== null);
      const orbited = await picture(page);
      assert(changedIn(start, orbited, 0, 0, 160, 120) > 0.1, 'one finger orbits');
      const d0 = await page.evaluate(() => { const v = window.sahne.view(); return Math.hypot(...v.position.map((p, i) => p - v.lookAt[i])); });
      await touch([['pointerdown', 1, 0.45, 0.5], ['pointerdown', 2, 0.55, 0.5], ['pointermove', 1, 0.35, 0.5], ['pointermove', 2, 0.65, 0.5],
        ['pointermove', 1, 0.25, 0.5], ['pointermove', 2, 0.75, 0.5], ['pointerup', 1, 0.25, 0.5], ['pointerup', 2, 0.75, 0.5]]);
      await page.waitForFunction((d) => { const v = window.sahne.view(); return Math.hypot(...v.position.map((p, i) => p - v.lookAt[i])) < d - 0.5; }, d0);
      await picture(page);
    },
  },
];

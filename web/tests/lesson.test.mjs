// Lesson mode: the scene step by step, one term of the Whitted sum at a time.
import { join } from 'node:path';
import { assert, changedIn, picture, pixel, sameImage, show } from './lib/helpers.mjs';
import { SCENE } from './inspect.test.mjs';

const step = async (page, i) => {
  await page.evaluate((k) => window.sahne.lesson.step(k), i);
  await page.waitForSelector(`#lesson[data-step="${i}"]`);
  return picture(page);
};

export const tests = [
  {
    name: 'lesson: primary rays, lighting, shadows, reflection, refraction, then depth 1..N; the last step is the picture',
    async run({ open }) {
      const page = await open();
      const full = await show(page, SCENE, { name: 'lesson.toml', overrides: { samples: 1 } });
      await page.click('#lesson-mode');
      await page.waitForSelector('#lesson[data-step="0"]');
      const steps = await page.evaluate(() => window.sahne.lesson.steps());
      // 5 steps, then depths 1..5 (the scene's max_depth)
      assert(steps.length === 10, `${steps.length} steps`);
      assert(steps.every((s) => s.text.length > 20), 'every step says what it adds');
      assert((await page.textContent('#lesson-sentence')) === steps[0].text, 'the sentence is shown');
      const flat = await picture(page);
      // primary rays only: the red ball is its flat colour, sRGB of (0.8, 0.1, 0.1), and the sky the background
      const red = pixel(flat, 47, 60);
      assert(red.join(',') === '231,89,89', `the red ball is flat red: ${red}`);
      assert(pixel(flat, 3, 3).join(',') === pixel(full, 3, 3).join(','), 'the background is the same');
      const lit = await step(page, 1);
      assert(changedIn(flat, lit, 0, 0, 160, 120) > 0.3, 'lighting changes the picture');
      const shadows = await step(page, 2);
      const shadowed = changedIn(lit, shadows, 0, 0, 160, 120);
      assert(shadowed > 0.005 && shadowed < 0.3, `shadows darken a part of the picture: ${shadowed}`);
      const mirror = await step(page, 3);
      assert(changedIn(shadows, mirror, 70, 50, 90, 75) > 0.5, 'the mirror ball reflects');
      const glass = await step(page, 4);
      assert(changedIn(mirror, glass, 108, 52, 126, 72) > 0.3, 'the glass ball refracts');
      const depth1 = await step(page, 5);
      assert(sameImage(depth1, shadows), 'depth 1 is the picture with shadows and no secondary rays');
      const last = await step(page, 9);
      assert(sameImage(last, full), 'the last step (the scene\'s depth) is the picture itself');
      assert(sameImage(glass, full), 'all terms at the scene\'s depth are the picture itself');
      await page.click('#lesson-prev');
      await page.waitForSelector('#lesson[data-step="8"]');
      if (process.env.SAHNE_SCREENSHOTS) {
        await step(page, 2);
        await page.screenshot({ path: join(process.env.SAHNE_SCREENSHOTS, 'lesson-shadows.png') });
      }
      await page.click('#lesson-mode');
      assert(sameImage(await picture(page), full), 'leaving the lesson gives back the picture');
      assert(await page.locator('#lesson').isHidden(), 'the lesson bar is hidden');
    },
  },
];

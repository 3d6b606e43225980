// <sahne-viewer> path traces products, with model-viewer's attributes: exposure (a linear
// factor: log2 of it in stops), tone-mapping, environment-image and skybox-image.
import { join } from 'node:path';
import { assert, assertRegionsMatch, changedIn, cliRender, regionDifference, requireCli } from './lib/helpers.mjs';
import { SHOE, nextPicture, viewerPicture, withViewer } from './lib/viewer.mjs';

const src = `../../${SHOE}`;
const setAttr = (page, k, v) => page.evaluate(([a, b]) => document.getElementById('v').setAttribute(a, b), [k, v]);

export const tests = [
  {
    name: 'the viewer path traces; exposure and tone-mapping change the picture as --exposure and --tone-map do',
    async run(ctx) {
      requireCli();
      await withViewer(ctx, { src, samples: '2' }, async (page) => {
        const neutral = await viewerPicture(page);
        const doc = await page.evaluate(() => document.getElementById('v').scene());
        assert(doc.render.integrator === 'path' && doc.render.tone_map === 'neutral', `path traced, neutral: ${JSON.stringify(doc.render)}`);
        const shoe = join('web', SHOE);
        const cli = (args) => cliRender(shoe, ['--width', '160', '--samples', '2', ...args]);
        // exposure="2" is one stop
        const bright = await nextPicture(page, () => setAttr(page, 'exposure', '2'));
        const doc2 = await page.evaluate(() => document.getElementById('v').scene());
        assert(doc2.render.exposure === 1, `exposure 2 is 1 stop: ${doc2.render.exposure}`);
        assert(changedIn(neutral, bright, 0, 0, 160, 120, 8) > 0.1, 'brighter');
        const refBright = await cli(['--tone-map', 'neutral', '--exposure', '1']);
        assertRegionsMatch(bright, refBright, 'exposure="2" vs --exposure 1');
        const aces = await nextPicture(page, () => setAttr(page, 'tone-mapping', 'aces'));
        assert(changedIn(bright, aces, 0, 0, 160, 120, 4) > 0.1, 'aces is another curve');
        const refAces = await cli(['--tone-map', 'aces', '--exposure', '1']);
        const d = assertRegionsMatch(aces, refAces, 'tone-mapping="aces" vs --tone-map aces');
        // and the comparison would see the wrong one
        assert(regionDifference(aces, refBright) > 3 * Math.max(1, d), 'aces differs from neutral by more than the tolerance');
        const commerce = await nextPicture(page, () => setAttr(page, 'tone-mapping', 'commerce'));
        assert(changedIn(commerce, bright, 0, 0, 160, 120, 2) === 0, 'commerce is neutral');
      });
    },
  },
  {
    name: 'skybox-image shows the environment behind the model; environment-image only lights it',
    async run(ctx) {
      await withViewer(ctx, { src, samples: '1' }, async (page) => {
        const studio = await viewerPicture(page);
        // `neutral` is the built-in studio, seen by camera rays with skybox-image
        const sky = await nextPicture(page, () => setAttr(page, 'skybox-image', 'neutral'));
        const doc = await page.evaluate(() => document.getElementById('v').scene());
        assert(doc.environment && doc.environment.type === 'studio' && doc.environment.visible === true, JSON.stringify(doc.environment));
        assert(changedIn(studio, sky, 0, 0, 16, 16, 4) > 0.5, 'the corner shows the studio, not the background');
        // a missing environment image is the element's error, with its URL
        await page.evaluate(() => { const v = document.getElementById('v'); v.removeAttribute('skybox-image'); });
        await viewerPicture(page);
        await page.evaluate(() => document.getElementById('v').setAttribute('environment-image', 'missing.hdr'));
        await page.waitForFunction(() => window.viewerEvents.some((e) => e.type === 'error' && /missing\.hdr/.test(e.detail.message)), null, { timeout: 30_000 });
      });
    },
  },
];

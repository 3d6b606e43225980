// "Render on the server": the scene goes to POST /api/render (here the test server's stand-in,
// which runs the CLI) and its PNG is shown; its errors are shown like the browser's.
import { assert, assertMatches, fixture, picture, requireCli, show } from './lib/helpers.mjs';

export const tests = [
  {
    name: 'the server switch renders through POST /api/render and shows the same picture',
    async run({ open }) {
      requireCli();
      const page = await open();
      const local = await show(page, fixture('simple.toml'), { name: 'simple.toml' });
      const [req] = await Promise.all([
        page.waitForRequest((r) => r.url().includes('/api/render?')),
        page.check('#server-mode'),
      ]);
      const q = new URL(req.url()).searchParams;
      assert(q.get('width') === '160' && q.get('height') === '120' && q.get('samples') === '1', `query ${q}`);
      assert(req.headers()['content-type'] === 'application/json', `body type ${req.headers()['content-type']}`);
      const remote = await picture(page);
      assertMatches(remote, local, 'server picture');
      assert(/on the server/.test(await page.textContent('#status')), 'the status says where it was rendered');
      // an edit goes to the server too
      const [edited] = await Promise.all([
        page.waitForRequest((r) => r.url().includes('/api/render?')),
        page.evaluate(() => window.sahne.app.edit((d) => { d.objects[1].radius = 0.8; })),
      ]);
      assert(JSON.parse(edited.postData()).objects[1].radius === 0.8, 'the edited scene was sent');
      const bigger = await picture(page);
      assertMatches(bigger, await show(await open(), fixture('simple.toml').replace('radius = 0.5', 'radius = 0.8'), { name: 'simple.toml' }), 'edited on the server');
      // the server's error comes back as text on the page
      await page.evaluate(() => {
        const d = window.sahne.scene();
        d.objects[1].radius = -2;
        return window.sahne.app.serverRender(d).done;
      });
      await page.waitForSelector('#error:not([hidden])');
      const text = await page.textContent('#error-text');
      assert(/^server: .*objects\[1\]\.radius: must be positive/.test(text), `server error shown: ${text}`);
    },
  },
];

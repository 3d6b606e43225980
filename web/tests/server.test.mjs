// "Render on the server" against the real `sahne serve`: the page streams the picture from
// POST /api/render/stream, tile by tile and pass by pass, shows the browser's picture, re-renders
// on edits, cancels a stream that a change makes stale, shows the server's errors and keeps the
// last good picture, and renders in the browser again when the switch is off.
import { assert, assertMatches, changedIn, fixture, picture, sameImage, show } from './lib/helpers.mjs';

const SIMPLE = fixture('simple.toml');
const STREAM = '/api/render/stream?';

/** Records every value the canvas's data-samples takes, from now on, in `window.seenSamples`
 * (from the mutation records, so that two changes in one task are both seen). */
function recordSamples(page) {
  return page.evaluate(() => {
    const c = document.getElementById('render');
    const seen = window.seenSamples = [c.dataset.samples];
    new MutationObserver((recs) => {
      recs.forEach((r, i) => {
        const s = i + 1 < recs.length ? recs[i + 1].oldValue : c.dataset.samples;
        if (seen.at(-1) !== s) seen.push(s);
      });
    }).observe(c, { attributes: true, attributeFilter: ['data-samples'], attributeOldValue: true });
  });
}

const eventsIn = (sse, name) => sse.split('\n\n').filter((b) => b.startsWith(`event: ${name}\n`))
  .map((b) => JSON.parse(b.slice(b.indexOf('data:') + 5)));

async function serverStats(srv) {
  return (await (await fetch(`${srv.url}api/stats`)).json()).renders;
}

export const tests = [
  {
    name: 'the server switch streams tiles from sahne serve, pass by pass, and shows the browser\'s picture',
    async run({ sahneServe }) {
      const srv = await sahneServe();
      const page = await srv.open();
      const oldApi = [];
      page.on('request', (r) => { if (r.url().includes('/api/render?')) oldApi.push(r.url()); });
      const local = await show(page, SIMPLE, { name: 'simple.toml', overrides: { samples: 4 } });
      await recordSamples(page);
      const [res] = await Promise.all([
        page.waitForResponse((r) => r.url().includes(STREAM), { timeout: 20_000 }),
        page.check('#server-mode'),
      ]);
      const q = new URL(res.url()).searchParams;
      assert(q.get('width') === '160' && q.get('height') === '120' && q.get('samples') === '4', `query ${q}`);
      assert(res.request().headers()['content-type'] === 'application/json', 'the scene went as JSON');
      const remote = await picture(page);
      assertMatches(remote, local, 'server picture');
      const sse = await res.text();
      const [start] = eventsIn(sse, 'start');
      const tiles = eventsIn(sse, 'tile');
      // the core's pass schedule: 1, 1, 2 samples (pass ends 1, 2, 4)
      assert(start && start.tiles > 1 && String(start.passes) === '1,2,4', `start event ${JSON.stringify(start)}`);
      assert(tiles.length === start.tiles * 3, `${tiles.length} tile events for ${start.tiles} tiles in 3 passes`);
      assert(eventsIn(sse, 'done').length === 1, 'the stream ended with done');
      const seen = await page.evaluate(() => window.seenSamples);
      assert(String(seen) === '4,0,1,2,4', `data-samples went ${seen} (the browser's 4, then 0, 1, 2, 4 from the server)`);
      assert(await page.getAttribute('#render', 'data-state') === 'done', 'the canvas says done');
      const status = await page.textContent('#status');
      assert(/Done on the server 160×120, 4 spp/.test(status) && /Mrays\/s/.test(status), `status: ${status}`);
      assert(oldApi.length === 0, `the page used POST /api/render: ${oldApi}`);
    },
  },
  {
    name: 'an edit re-renders on the server; the switch off renders in the browser again',
    async run({ sahneServe }) {
      const srv = await sahneServe();
      const page = await srv.open();
      await show(page, SIMPLE, { name: 'simple.toml' });
      await page.check('#server-mode');
      const before = await picture(page);
      const [edited] = await Promise.all([
        page.waitForRequest((r) => r.url().includes(STREAM)),
        page.evaluate(() => window.sahne.app.edit((d) => { d.objects[1].radius = 0.8; })),
      ]);
      assert(JSON.parse(edited.postData()).objects[1].radius === 0.8, 'the edited scene was sent');
      const bigger = await picture(page);
      assert(changedIn(before, bigger, 0, 0, 160, 120) > 0.01, 'the server\'s picture shows the edit');
      const streams = [];
      page.on('request', (r) => { if (r.url().includes(STREAM)) streams.push(r.url()); });
      await page.uncheck('#server-mode');
      const local = await picture(page);
      assertMatches(bigger, local, 'the edited scene on the server and in the browser');
      const f = await page.evaluate(() => ({ server: !!window.sahne.app.frame.server, state: window.sahne.app.frame.state }));
      assert(!f.server && f.state === 'done', `the browser rendered the last picture: ${JSON.stringify(f)}`);
      assert(streams.length === 0, `switched off, the page still asked the server: ${streams}`);
      const status = await page.textContent('#status');
      assert(!/on the server/.test(status) && /worker/.test(status), `status: ${status}`);
    },
  },
  {
    name: 'a change during a server render cancels its stream, and the server stops rendering it',
    async run({ sahneServe }) {
      const srv = await sahneServe();
      const page = await srv.open();
      await page.check('#server-mode');
      const failed = [];
      page.on('requestfailed', (r) => { if (r.url().includes(STREAM)) failed.push(r.url()); });
      // 1024 samples at 320x240: many seconds of work even for a release build on 2 threads
      await page.evaluate((t) => { window.sahne.loadScene(t, { name: 'simple.toml', overrides: { width: 320, height: 240, samples: 1024 } }); }, SIMPLE);
      // a pass or more has come, and the render goes on
      await page.waitForFunction(() => Number(document.getElementById('render').dataset.samples) >= 1, null, { timeout: 30_000 });
      assert(await page.getAttribute('#render', 'data-state') === 'rendering', 'the long render is still streaming');
      const busy = await serverStats(srv);
      assert(busy.active === 1, `the long render runs on the server: ${JSON.stringify(busy)}`);
      await page.evaluate(() => window.sahne.app.edit((d) => { d.render.samples = 1; }));
      const img = await picture(page);
      assert(img.width === 320 && (await page.textContent('#status')).includes('Done on the server 320×240, 1 spp'), 'the new render finished');
      assert(failed.length === 1, `the first stream was aborted: ${failed}`);
      let st;
      for (const until = Date.now() + 20_000; Date.now() < until; await new Promise((r) => setTimeout(r, 100))) {
        st = await serverStats(srv);
        if (st.active === 0) break;
      }
      assert(st.active === 0 && st.cancelled === 1 && st.finished === 1, `the server stopped the old render: ${JSON.stringify(st)}`);
    },
  },
  {
    name: 'server errors, before the stream and as its error event, are shown and keep the last picture',
    async run({ sahneServe }) {
      const srv = await sahneServe(['--max-samples', '512', '--max-render-seconds', '1']);
      const page = await srv.open();
      await show(page, SIMPLE, { name: 'simple.toml', overrides: { width: 80, height: 60 } });
      await page.check('#server-mode');
      const good = await picture(page);
      assert(await page.evaluate(() => window.sahne.app.error === null), 'the small render was fine');
      const attempt = async (change) => {
        const ok = await page.evaluate((c) => {
          window.sahne.app.edit((d) => { Object.assign(d.render, c); });
          return window.sahne.whenDone();
        }, change);
        assert(ok === false, `the render with ${JSON.stringify(change)} failed`);
        await page.waitForSelector('#error:not([hidden])');
        const kept = await picture(page);
        assert(sameImage(kept, good), `the last good picture stays after ${JSON.stringify(change)}`);
        assert(await page.getAttribute('#render', 'data-state') === 'done', 'the canvas is not left rendering');
        assert(await page.getAttribute('#render', 'data-samples') === '1', 'data-samples is the picture\'s');
        return page.textContent('#error-text');
      };
      // refused before the stream starts: a JSON error with status 422
      const refused = await attempt({ samples: 1000 });
      assert(/^server: 1000 samples per pixel is more than this server renders \(at most 512\)/.test(refused), `shown: ${refused}`);
      // past the time limit: the stream has started and ends with an `error` event
      const [res, timedOut] = await Promise.all([
        page.waitForResponse((r) => r.url().includes(STREAM)),
        attempt({ samples: 512, width: 400, height: 300 }),
      ]);
      assert(/^server: the render took longer than this server's limit of 1\.0 s/.test(timedOut), `shown: ${timedOut}`);
      const sse = await res.text();
      assert(eventsIn(sse, 'start').length === 1 && eventsIn(sse, 'error')[0]?.status === 503, `the stream ended with an error event: ${sse.slice(0, 200)}`);
    },
  },
  {
    name: 'a scene with a mesh goes to the server as multipart, its file with it',
    async run({ sahneServe }) {
      const srv = await sahneServe();
      const page = await srv.open();
      // the real server's gallery: the example and its OBJ come from /api/scenes and /api/scene-files
      await page.evaluate(() => window.sahne.openExample('mesh', { overrides: { width: 160, height: 120, samples: 1 } }));
      const local = await picture(page);
      const [req] = await Promise.all([
        page.waitForRequest((r) => r.url().includes(STREAM)),
        page.check('#server-mode'),
      ]);
      assert(/^multipart\/form-data/.test(req.headers()['content-type']), `body type ${req.headers()['content-type']}`);
      // the server reads no files of its own: without the OBJ in the form it answers 400
      assertMatches(await picture(page), local, 'the mesh on the server');
      assert(await page.evaluate(() => window.sahne.app.error === null), 'no error');
    },
  },
];

// The worker pool: tiles claimed by the workers themselves through shared memory (the page is
// cross-origin isolated), the same pixels at any worker count and as with tiles handed out by
// the page, and a cancelled frame whose workers stop taking its tiles.
import { assert, picture, sameImage } from './lib/helpers.mjs';

const SPEC = { overrides: { width: 320, height: 240, samples: 4 } };

async function render(open, query) {
  const page = await open(query);
  const pool = await page.evaluate(() => ({ shared: window.sahne.app.pool.shared, isolated: crossOriginIsolated }));
  await page.evaluate((o) => window.sahne.openExample('paper', o), SPEC);
  const img = await picture(page);
  const tiles = await page.evaluate(() => window.sahne.app.pool.workers.map((s) => s.tiles));
  return { pool, img, tiles };
}

export const tests = [
  {
    name: 'shared tile claiming: the same picture with 1 and 2 workers and with tiles handed out by the page',
    async run({ open }) {
      const one = await render(open, '?empty=1&workers=1');
      const two = await render(open, '?empty=1&workers=2');
      const queued = await render(open, '?empty=1&workers=2&shared=0');
      assert(one.pool.isolated && one.pool.shared && two.pool.shared, `cross-origin isolated, shared claiming: ${JSON.stringify([one.pool, two.pool])}`);
      assert(!queued.pool.shared, '?shared=0 hands the tiles out from the page');
      assert(two.tiles.every((n) => n > 0), `both workers took tiles: ${two.tiles}`);
      assert(sameImage(one.img, two.img), 'the same pixels with 1 and 2 workers');
      assert(sameImage(two.img, queued.img), 'the same pixels as with tiles handed out by the page');
    },
  },
  {
    name: 'a cancelled frame: its workers take no more of its tiles, and the next frame renders',
    async run({ open }) {
      const page = await open('?empty=1&workers=2');
      const r = await page.evaluate(async () => {
        const { app } = window.sahne;
        await window.sahne.openExample('paper', { overrides: { width: 640, height: 480, samples: 16 } });
        const canvas = document.getElementById('render');
        await new Promise((res) => {
          const poll = () => (Number(canvas.dataset.samples) >= 1 ? res() : setTimeout(poll, 2));
          poll();
        });
        const job = app.pool.job;
        app.progressive.cancel();
        // every worker reports the tiles it had taken, then that it is done with the job
        await new Promise((res) => {
          const poll = () => (app.pool.jobs.has(job.id) ? setTimeout(poll, 5) : res());
          poll();
        });
        await new Promise((res) => setTimeout(res, 100));
        const out = { tasks: job.tasks.length, claimed: job.claimed, received: job.received, state: app.frame.state };
        app.startFrame();
        out.next = await app.whenDone();
        out.samples = app.frame.samplesDone;
        return out;
      });
      assert(r.state === 'cancelled', `the frame was cancelled: ${JSON.stringify(r)}`);
      assert(r.claimed < r.tasks, `cancelled before all tiles were taken: ${JSON.stringify(r)}`);
      assert(r.received === r.claimed, `exactly the tiles taken before the cancel came back: ${JSON.stringify(r)}`);
      assert(r.next === true && r.samples === 16, `the next frame completed: ${JSON.stringify(r)}`);
    },
  },
];

// Takes a screenshot of the web app with an example scene loaded, for the README:
//   node web/tools/screenshot.mjs OUT.png [SCENE]
import { serve } from '../tests/lib/server.mjs';
import { launch, openPage } from '../tests/lib/browser.mjs';
import { WEB } from '../tests/lib/helpers.mjs';

const [out = 'screenshot.png', scene = 'paper'] = process.argv.slice(2);
const server = await serve(WEB);
const browser = await launch();
try {
  const page = await openPage(browser, `${server.url}?scene=${scene}`, { width: 1400, height: 860 });
  await page.waitForFunction(() => document.querySelector('canvas[data-state]')?.dataset.state === 'done', null, { timeout: 120000 });
  await page.screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
  server.close();
}

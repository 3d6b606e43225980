// The path tracer in the page: the CLI's picture at the same samples (exposure and tone map
// included), the error estimate while samples accumulate, pbr materials and the environment in
// the editor, and the lesson mode's and the inspector's word on which integrator they show.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { assert, assertSamePixels, assertRegionsMatch, changedIn, cliRender, picture, regionDifference, show } from './lib/helpers.mjs';

/** A small path traced scene: a pbr sphere and floor under a constant environment and a point
 * light, with exposure and the ACES tone map. */
export const PATH_SCENE = `version = 1
[render]
width = 96
height = 72
samples = 16
max_depth = 5
integrator = "path"
exposure = 0.5
tone_map = "aces"
[camera]
position = [0, 1.2, 4]
look_at = [0, 0.5, 0]
fov = 45
[environment]
color = [0.4, 0.5, 0.7]
[materials.red]
model = "pbr"
base_color = [0.8, 0.15, 0.1]
roughness = 0.35
[materials.floor]
model = "pbr"
base_color = [0.7, 0.7, 0.7]
roughness = 0.8
[[objects]]
type = "sphere"
center = [0, 0.6, 0]
radius = 0.6
material = "red"
[[objects]]
type = "plane"
point = [0, 0, 0]
normal = [0, 1, 0]
material = "floor"
[[lights]]
type = "point"
position = [2, 4, 3]
intensity = 20
`;

const WHITTED_SCENE = PATH_SCENE.replace('integrator = "path"', 'integrator = "whitted"')
  .replace(/exposure = 0.5\ntone_map = "aces"\n/, '').replace(/\[environment\]\ncolor = \[0.4, 0.5, 0.7\]\n/, '')
  .replace(/\[materials.red\]\nmodel = "pbr"\nbase_color = \[0.8, 0.15, 0.1\]\nroughness = 0.35\n/,
    '[materials.red]\ncolor = [0.8, 0.15, 0.1]\ndiffuse = 0.8\n')
  .replace(/\[materials.floor\]\nmodel = "pbr"\nbase_color = \[0.7, 0.7, 0.7\]\nroughness = 0.8\n/,
    '[materials.floor]\ncolor = [0.7, 0.7, 0.7]\n');

function sceneFile(text, name = 'path.toml') {
  const dir = mkdtempSync(join(tmpdir(), 'sahne-path-'));
  writeFileSync(join(dir, name), text);
  return { dir, name };
}

/** A 4x2 Radiance .hdr (flat scanlines, as the format allows below 8 pixels across): a bright
 * warm top row (the sky), a dark bottom row. */
export function tinyHdr() {
  const head = Buffer.from('#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n', 'latin1');
  const top = [255, 160, 40, 128], bottom = [40, 40, 40, 127];
  const px = [];
  for (let i = 0; i < 4; i++) px.push(...top);
  for (let i = 0; i < 4; i++) px.push(...bottom);
  return new Uint8Array([...head, ...px]);
}

async function selectObject(page, index) {
  await page.evaluate((i) => window.sahne.select({ kind: 'object', index: i }), index);
}

export const tests = [
  {
    name: 'a path traced scene equals the CLI at the same samples, through its exposure and tone map',
    async run({ open }) {
      const page = await open();
      const img = await show(page, PATH_SCENE, { name: 'path.toml' });
      const f = sceneFile(PATH_SCENE);
      const ref = await cliRender(f.name, [], f.dir);
      const d = assertRegionsMatch(img, ref, 'page vs sahne render (path, 16 spp)', 3);
      assertSamePixels(img, ref, 'page vs sahne render (path, 16 spp), pixel for pixel');
      // the tolerance tells real mismatches apart: a missing tone map, or twice the light
      const plain = await cliRender(f.name, ['--tone-map', 'none', '--exposure', '0.5'], f.dir);
      const brighter = await cliRender(f.name, ['--exposure', '1.5'], f.dir);
      const dPlain = regionDifference(img, plain), dBright = regionDifference(img, brighter);
      console.log(`       region means: ${d.toFixed(2)}/255 from the CLI; ${dPlain.toFixed(1)} without the tone map, ${dBright.toFixed(1)} at twice the exposure`);
      assert(dPlain > 3 * 3 && dBright > 3 * 3, `the comparison would see a missing tone map (${dPlain}) or a factor of 2 (${dBright})`);
      // the film's error estimate is shown while (and after) samples accumulate
      const e = await page.$eval('#render', (c) => Number(c.dataset.error));
      assert(e > 0 && e < 1, `data-error is the estimated relative error: ${e}`);
      const status = await page.textContent('#status');
      assert(/Done 96×72, 16 spp/.test(status) && /error ≈ [\d.]+ %/.test(status) && /path traced/.test(status), `status: ${status}`);
    },
  },
  {
    name: 'a shadow-catching floor equals the CLI pixel for pixel: its shadow ratio over all the samples',
    async run({ open }) {
      // the ratio of sums is not the sum of each pass's ratio: the page keeps the catcher's
      // sums in its film as the CLI's film does (16 samples come in 5 passes)
      const text = PATH_SCENE.replace('roughness = 0.8\n', 'roughness = 0.8\nshadow_catcher = true\n');
      for (const q of ['?empty=1', '?empty=1&shared=0']) {
        const page = await open(q);
        const img = await show(page, text, { name: 'catcher.toml' });
        assert(await page.evaluate(() => window.sahne.app.committed.stride) === 13, 'the film keeps the catcher');
        const f = sceneFile(text, 'catcher.toml');
        const ref = await cliRender(f.name, [], f.dir);
        assertSamePixels(img, ref, `page (${q}) vs sahne render, a shadow catcher under the sphere`);
      }
    },
  },
  {
    name: 'the error estimate falls as samples accumulate',
    async run({ open }) {
      // one worker finishes the passes in order, each in its own message; with two, a slow tile
      // can hold back a pass until later passes are done too, and the count jumps past them
      const page = await open('?empty=1&workers=1');
      await page.evaluate(() => {
        window.errors = [];
        const c = document.getElementById('render');
        new MutationObserver(() => { if (c.dataset.error) window.errors.push([Number(c.dataset.samples), Number(c.dataset.error)]); })
          .observe(c, { attributes: true, attributeFilter: ['data-error'] });
      });
      await show(page, PATH_SCENE.replace('samples = 16', 'samples = 32'), { name: 'path.toml' });
      const seen = await page.evaluate(() => window.errors);
      assert(seen.length >= 3, `an estimate after each pass from 2 samples on: ${JSON.stringify(seen)}`);
      const [first, last] = [seen[0], seen[seen.length - 1]];
      // the first estimate the observer sees comes after the first passes (2, 4 or, on a quick
      // machine where several passes land before the observer runs, 8 samples)
      assert(first[0] <= 8 && last[0] === 32, `from the first passes to 32 samples: ${JSON.stringify(seen)}`);
      // 1/sqrt(n): from n to 32 samples a factor of sqrt(32 / n) (2.8 from 4, 2 from 8); the
      // estimate is itself noisy, so within 1.6 times that
      const expected = Math.sqrt(first[0] / last[0]);
      assert(last[1] < 1.6 * expected * first[1], `the error fell as 1/sqrt(n): ${JSON.stringify(seen)}`);
    },
  },
  {
    name: 'the editor switches a material to pbr and the picture changes',
    async run({ open }) {
      const page = await open();
      const before = await show(page, WHITTED_SCENE, { name: 'whitted.toml' });
      await selectObject(page, 0);
      const model = page.locator('#inspector select[aria-label="material model"]');
      assert(await model.inputValue() === 'whitted', 'a named Whitted material');
      await model.selectOption('pbr');
      await page.waitForFunction(() => window.sahne.scene().materials.red.model === 'pbr');
      const m = await page.evaluate(() => window.sahne.scene().materials.red);
      assert(JSON.stringify(m.base_color) === '[0.8,0.15,0.1]' && m.color === undefined, `the colour became base_color: ${JSON.stringify(m)}`);
      // the pbr keys are there: metallic to 1 through its slider
      await page.locator('#inspector [data-key="metallic"] input[type=number]').fill('1');
      await page.waitForFunction(() => window.sahne.scene().materials.red.metallic === 1);
      const after = await picture(page);
      assert(changedIn(before, after, 0, 0, 96, 72, 8) > 0.05, 'the picture changed where the sphere is');
      // and the path integrator from the render settings
      await page.evaluate(() => window.sahne.select({ kind: 'render' }));
      await page.locator('#inspector [data-key="integrator"] select').selectOption('path');
      await page.waitForFunction(() => window.sahne.scene().render.integrator === 'path');
      const path = await picture(page);
      assert(changedIn(after, path, 0, 0, 96, 72, 8) > 0.05, 'the path tracer gives another picture');
    },
  },
  {
    name: 'the environment can be set: colour, studio, and an .hdr file, with intensity',
    async run({ open }) {
      const page = await open();
      const base = await show(page, PATH_SCENE.replace(/\[environment\]\ncolor = \[0.4, 0.5, 0.7\]\n/, ''), { name: 'path.toml' });
      await page.evaluate(() => window.sahne.select({ kind: 'render' }));
      const env = page.locator('#inspector select[aria-label="environment"]');
      assert(await env.inputValue() === 'none', 'no environment yet');
      await env.selectOption('colour');
      await page.waitForFunction(() => window.sahne.scene().environment && window.sahne.scene().environment.color);
      const colour = await picture(page);
      assert(changedIn(base, colour, 0, 0, 96, 72, 8) > 0.3, 'a grey environment lights the scene and shows behind it');
      await page.locator('#inspector [data-key="intensity"] input[type=number]').fill('3');
      await page.waitForFunction(() => window.sahne.scene().environment.intensity === 3);
      const bright = await picture(page);
      assert(changedIn(colour, bright, 0, 0, 96, 72, 8) > 0.3, 'intensity 3 is brighter');
      // an .hdr as dropped or picked: the app names it in [environment] and sends the file along
      await page.evaluate((bytes) => window.sahne.app.setEnvironmentFile('sky.hdr', Uint8Array.from(bytes)), Array.from(tinyHdr()));
      const sky = await picture(page);
      const doc = await page.evaluate(() => window.sahne.scene().environment);
      assert(doc.file === 'sky.hdr' && doc.intensity === 3 && doc.color === undefined, `the file replaces the colour: ${JSON.stringify(doc)}`);
      assert(changedIn(bright, sky, 0, 0, 96, 72, 8) > 0.3, 'the sky lights the scene');
      // the top of the picture sees the warm sky: more red than blue
      const top = sky.data.slice(0, 96 * 4 * 4);
      let r = 0, b = 0;
      for (let i = 0; i < top.length; i += 4) { r += top[i]; b += top[i + 2]; }
      // (the ACES tone map desaturates the bright sky, so the margin is small but the sign holds)
      assert(r > b * 1.05, `the warm sky shows at the top: red ${r}, blue ${b}`);
      // the same scene with the file beside it, in the CLI
      const text = await page.evaluate(() => JSON.stringify(window.sahne.scene()));
      const f = sceneFile(text, 'scene.json');
      writeFileSync(join(f.dir, 'sky.hdr'), tinyHdr());
      assertRegionsMatch(sky, await cliRender(f.name, [], f.dir), 'page vs CLI with sky.hdr', 3);
      await page.locator('#inspector select[aria-label="environment"]').selectOption('studio');
      await page.waitForFunction(() => window.sahne.scene().environment.type === 'studio');
      await picture(page);
    },
  },
  {
    name: 'lesson mode says which integrator each step shows, and the inspector offers sampled paths of a path traced scene',
    async run({ open }) {
      const page = await open();
      const path = await show(page, PATH_SCENE, { name: 'path.toml' });
      const steps = await page.evaluate(() => { window.sahne.lesson.set(true); return window.sahne.lesson.steps(); });
      const n = steps.length;
      assert(steps[n - 1].title === '4 bounces' && steps[n - 1].terms === null, `the last step is the path tracer: ${JSON.stringify(steps[n - 1])}`);
      await page.evaluate(() => window.sahne.lesson.step(1));
      await page.evaluate(() => window.sahne.whenDone());
      const note = await page.textContent('#lesson');
      assert(/the Whitted integrator: this scene is path traced/.test(note), `the lesson says so: ${note}`);
      const lit = await picture(page);
      assert(changedIn(path, lit, 0, 0, 96, 72, 8) > 0.2, 'a lesson step is not the path traced picture');
      await page.evaluate((i) => window.sahne.lesson.step(i), n - 1);
      const last = await picture(page);
      assert(changedIn(path, last, 0, 0, 96, 72, 2) === 0, 'the last step is the picture itself');
      await page.evaluate(() => window.sahne.lesson.set(false));
      await page.evaluate(() => window.sahne.setInspect(true));
      const hint = await page.textContent('#raytree');
      assert(/path traced/.test(hint) && /sampled/.test(hint), `the inspector says so: ${hint}`);
    },
  },
];

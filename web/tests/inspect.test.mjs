// Inspect mode: clicking a pixel shows the ray tree traced for it, drawn over the picture and as
// a tree whose root is that pixel's colour.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { assert, cli, picture, pixel, requireCli, show } from './lib/helpers.mjs';

// a mirror ball in the middle, a glass ball on the right, a red ball on the left casting a shadow
export const SCENE = `version = 1
[render]
width = 160
height = 120
samples = 4
max_depth = 5
background = [0.2, 0.3, 0.5]
[camera]
position = [0, 1, 5]
look_at = [0, 0.5, 0]
fov = 50
[[objects]]
type = "plane"
name = "floor"
normal = [0, 1, 0]
material = { color = { type = "checker", even = [0.8, 0.8, 0.8], odd = [0.2, 0.2, 0.2], scale = 1 } }
[[objects]]
type = "sphere"
name = "mirror"
center = [0, 0.5, 0]
radius = 0.5
material = { color = [0.9, 0.9, 0.9], diffuse = 0.1, reflection = 0.8, specular = 0.5 }
[[objects]]
type = "sphere"
name = "glass"
center = [1.3, 0.5, 0.5]
radius = 0.5
material = { color = [1, 1, 1], diffuse = 0, ambient = 0, reflection = 0.1, transparency = 0.9, ior = 1.5 }
[[objects]]
type = "sphere"
name = "red"
center = [-1.3, 0.5, 0]
radius = 0.5
material = { color = [0.8, 0.1, 0.1], specular = 0.3 }
[[lights]]
type = "point"
position = [3, 4, 4]
`;

const kinds = (n, out = []) => { out.push(n.kind); n.children.forEach((c) => kinds(c, out)); return out; };
const stripSeg = (n) => { const { seg, ...rest } = n; return { ...rest, children: n.children.map(stripSeg) }; };

async function clickPixel(page, x, y) {
  const box = await page.locator('#render').boundingBox();
  await page.mouse.click(box.x + ((x + 0.5) / 160) * box.width, box.y + ((y + 0.5) / 120) * box.height);
}

const overlay = (page) => page.evaluate(() => document.getElementById('overlay').toDataURL());

export const tests = [
  {
    name: 'clicking a pixel in inspect mode shows its ray tree, whose root is the pixel colour',
    async run({ open }) {
      const page = await open();
      const img = await show(page, SCENE, { name: 'inspect.toml', overrides: { samples: 1 } });
      await page.click('#inspect-mode');
      const before = await overlay(page);
      // the mirror ball in the middle: the tree has a reflected ray
      await clickPixel(page, 80, 62);
      await page.waitForSelector('#raytree[data-state=ready][data-pixel="80,62"]');
      const t = await page.evaluate(() => window.sahne.rayTree());
      assert(t.root.kind === 'primary' && t.root.hit && t.root.hit.name === 'mirror', `the primary ray hits the mirror: ${JSON.stringify(t.root.hit)}`);
      assert(kinds(t.root).includes('reflected'), 'a reflected ray');
      assert(kinds(t.root).includes('shadow'), 'a shadow ray');
      const root = await page.getAttribute('#raytree', 'data-root-srgb');
      assert(root === pixel(img, 80, 62).join(','), `root colour ${root} is the pixel ${pixel(img, 80, 62)}`);
      // every node is listed, and the rays are drawn over the picture
      const nodes = await page.locator('#raytree .ray-node').count();
      assert(nodes === kinds(t.root).length, `${nodes} nodes listed for ${kinds(t.root).length} rays`);
      const drawn = await overlay(page);
      assert(drawn !== before, 'the rays are drawn on the overlay');
      // hovering a node highlights its ray
      await page.hover('#raytree .ray-node[data-kind=reflected]');
      assert(await page.locator('#raytree .ray-node.hover[data-kind=reflected]').count() === 1, 'the hovered node is marked');
      assert(await overlay(page) !== drawn, 'hovering changes the overlay (the ray is highlighted)');
      if (process.env.SAHNE_SCREENSHOTS) {
        await page.screenshot({ path: join(process.env.SAHNE_SCREENSHOTS, 'inspect-mirror.png') });
      }
      await page.mouse.move(0, 0);
      // glass (with refraction), shadow and background pixels, by click too
      for (const [x, y, want] of [[117, 62, 'refracted'], [40, 85, null], [3, 3, null]]) {
        await clickPixel(page, x, y);
        await page.waitForSelector(`#raytree[data-state=ready][data-pixel="${x},${y}"]`);
        const tr = await page.evaluate(() => window.sahne.rayTree());
        const got = await page.getAttribute('#raytree', 'data-root-srgb');
        assert(got === pixel(img, x, y).join(','), `(${x}, ${y}): root ${got}, pixel ${pixel(img, x, y)}`);
        if (want) assert(kinds(tr.root).includes(want), `(${x}, ${y}) has a ${want} ray`);
        if (x === 3) assert(!tr.root.hit && tr.root.children.length === 0, 'the background pixel: one ray that missed');
      }
      if (process.env.SAHNE_SCREENSHOTS) {
        await clickPixel(page, 117, 62);
        await page.waitForSelector('#raytree[data-state=ready][data-pixel="117,62"]');
        await page.screenshot({ path: join(process.env.SAHNE_SCREENSHOTS, 'inspect-glass.png') });
      }
      // leaving inspect mode hides the tree and clicks select again
      await page.click('#inspect-mode');
      assert(await page.locator('#raytree').isHidden(), 'the tree is hidden outside inspect mode');
    },
  },
  {
    name: 'the page\'s ray tree is the JSON of `sahne raytree --json`',
    async run({ open }) {
      requireCli();
      const page = await open();
      await show(page, SCENE, { name: 'inspect.toml' });
      const dir = mkdtempSync(join(tmpdir(), 'sahne-inspect-'));
      writeFileSync(join(dir, 'inspect.toml'), SCENE);
      for (const [x, y, k] of [[80, 62, 0], [117, 62, 3]]) {
        const t = await page.evaluate(([a, b, s]) => window.sahne.inspect(a, b, s), [x, y, k]);
        const r = await cli(['raytree', 'inspect.toml', '--pixel', `${x},${y}`, '--sample', String(k), '--json'], dir);
        assert(r.code === 0, r.stderr);
        const want = JSON.parse(r.stdout);
        assert(JSON.stringify(stripSeg(t.root)) === JSON.stringify(want), `(${x}, ${y}) sample ${k}: the same tree as the CLI`);
      }
    },
  },
];

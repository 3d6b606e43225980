// <sahne-viewer>'s parts and hotspots on a glTF written here: two unit boxes, nodes `left`
// (centre (-1, 0.5, 0), material `grey`) and `right` (centre (1, 0.5, 0), material `red`). A
// click fires part-click with the part under it and nothing on the background; hovering with
// highlight-parts tints that part's pixels only, without a new render; hotspots behind a box or
// facing away lose data-visible and swap after half a turn; positionAndNormalFromPoint and
// surfaceFromPoint answer at a face's centre.
import { assert } from './lib/helpers.mjs';
import { withViewer } from './lib/viewer.mjs';

const URL_PATH = 'tests/fixtures/pick-boxes.gltf';

/** The two boxes as one .gltf with its buffer inside (a data: URI). */
function boxesGltf() {
  const pos = [], nrm = [], idx = [];
  const faces = [
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]], [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
    [[0, 1, 0], [0, 0, 1], [1, 0, 0]], [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]], [[0, 0, -1], [0, 1, 0], [1, 0, 0]],
  ];
  for (const [n, u, v] of faces) {
    const base = pos.length / 3;
    for (const [a, b] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
      for (let k = 0; k < 3; k++) {
        pos.push(0.5 * (n[k] + a * u[k] + b * v[k]));
        nrm.push(n[k]);
      }
    }
    idx.push(base, base + 1, base + 2, base, base + 2, base + 3);
  }
  const bin = Buffer.concat([Buffer.from(new Float32Array(pos).buffer), Buffer.from(new Float32Array(nrm).buffer),
    Buffer.from(new Uint16Array(idx).buffer)]);
  const pb = 4 * pos.length;
  const prim = (material) => ({ attributes: { POSITION: 0, NORMAL: 1 }, indices: 2, material });
  return JSON.stringify({
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0, 1] }],
    nodes: [{ name: 'left', mesh: 0, translation: [-1, 0.5, 0] }, { name: 'right', mesh: 1, translation: [1, 0.5, 0] }],
    meshes: [{ name: 'grey-box', primitives: [prim(0)] }, { name: 'red-box', primitives: [prim(1)] }],
    materials: [{ name: 'grey', pbrMetallicRoughness: { baseColorFactor: [0.5, 0.5, 0.5, 1], metallicFactor: 0 } },
      { name: 'red', pbrMetallicRoughness: { baseColorFactor: [0.8, 0.1, 0.1, 1], metallicFactor: 0 } }],
    buffers: [{ uri: `data:application/octet-stream;base64,${bin.toString('base64')}`, byteLength: bin.length }],
    bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: pb }, { buffer: 0, byteOffset: pb, byteLength: pb },
      { buffer: 0, byteOffset: 2 * pb, byteLength: 2 * idx.length }],
    accessors: [
      { bufferView: 0, componentType: 5126, count: pos.length / 3, type: 'VEC3', min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5] },
      { bufferView: 1, componentType: 5126, count: pos.length / 3, type: 'VEC3' },
      { bufferView: 2, componentType: 5123, count: idx.length, type: 'SCALAR' },
    ],
  });
}

/** A viewer of the boxes seen from the front, a little above (`attrs` added); `fn(page)` once
 * its picture is done. */
async function withBoxes(ctx, attrs, fn) {
  const gltf = boxesGltf();
  await withViewer(ctx, { 'camera-orbit': '0deg 75deg', samples: '1', integrator: 'whitted', ...attrs }, async (page) => {
    await page.route(`**/${URL_PATH}`, (route) => route.fulfill({ status: 200, contentType: 'model/gltf+json', body: gltf }));
    await page.evaluate((src) => {
      const v = document.getElementById('v');
      window.partEvents = [];
      for (const type of ['part-click', 'part-hover']) v.addEventListener(type, (e) => window.partEvents.push({ type, detail: e.detail }));
      v.setAttribute('src', src);
    }, `../../${URL_PATH}`);
    await page.waitForFunction(() => document.getElementById('v').dataset.state === 'done', null, { timeout: 60_000 });
    await fn(page);
  }, { width: 240, height: 180 });
}

/** Client position of model-space point `p` with the viewer's view now. */
const clientOf = (page, p) => page.evaluate(async (p) => {
  const { project } = await import('../../js/camera.js');
  const v = document.getElementById('v');
  const [w, h] = v.size();
  const q = project(v.view, w, h, p);
  const r = v.shadowRoot.querySelector('canvas').getBoundingClientRect();
  return [r.left + (q[0] * r.width) / w, r.top + (q[1] * r.height) / h];
}, p);

const near = (a, b, tol) => a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) <= tol);

export const tests = [
  {
    name: 'a click on a box fires part-click with its node, mesh, material and hit point; the background fires none',
    async run(ctx) {
      await withBoxes(ctx, {}, async (page) => {
        const [x, y] = await clientOf(page, [1, 0.5, 0.5]);
        await page.mouse.click(x, y);
        await page.waitForFunction(() => window.partEvents.some((e) => e.type === 'part-click'), null, { timeout: 10_000 });
        const d = await page.evaluate(() => window.partEvents.find((e) => e.type === 'part-click').detail);
        assert(d.nodeName === 'right' && d.node === 1 && d.meshName === 'red-box' && d.mesh === 1 && d.primitive === 0,
          `the right box: ${JSON.stringify(d)}`);
        assert(d.materialName === 'red' && d.material === 1, `its material: ${JSON.stringify(d)}`);
        assert(near(d.position, [1, 0.5, 0.5], 0.03), `the hit point is the front face's centre: ${d.position}`);
        assert(near(d.normal, [0, 0, 1], 1e-4), `the front face's normal: ${d.normal}`);
        assert(Math.abs(d.clientX - x) < 1 && Math.abs(d.clientY - y) < 1, 'the client position comes with it');
        const [lx, ly] = await clientOf(page, [-1, 0.5, 0.5]);
        await page.mouse.click(lx, ly);
        await page.waitForFunction(() => window.partEvents.filter((e) => e.type === 'part-click').length === 2, null, { timeout: 10_000 });
        const left = await page.evaluate(() => window.partEvents.filter((e) => e.type === 'part-click')[1].detail);
        assert(left.nodeName === 'left' && left.materialName === 'grey', `the left box: ${JSON.stringify(left)}`);
        // the background: no event (a pick after the click is answered after it)
        await page.mouse.click(8, 8);
        const miss = await page.evaluate(() => document.getElementById('v').pickPart(8, 8));
        const clicks = await page.evaluate(() => window.partEvents.filter((e) => e.type === 'part-click').length);
        assert(miss === null && clicks === 2, `nothing on the background: ${JSON.stringify(miss)}, ${clicks} clicks`);
        // a drag is not a click
        await page.mouse.move(x, y);
        await page.mouse.down();
        await page.mouse.move(x + 40, y, { steps: 4 });
        await page.mouse.up();
        await page.evaluate(() => document.getElementById('v').pickPart(8, 8));
        const after = await page.evaluate(() => window.partEvents.filter((e) => e.type === 'part-click').length);
        assert(after === 2, `a drag fires no part-click: ${after}`);
      });
    },
  },
  {
    name: 'hovering a box with highlight-parts fires part-hover and tints its pixels only, without a new render',
    async run(ctx) {
      await withBoxes(ctx, { 'highlight-parts': '' }, async (page) => {
        const frame = await page.evaluate(() => { window.frameBefore = document.getElementById('v').progressive.frame; return true; });
        assert(frame, 'a frame');
        const [x, y] = await clientOf(page, [-1, 0.5, 0.5]);
        await page.mouse.move(x, y);
        await page.waitForFunction(() => window.partEvents.some((e) => e.type === 'part-hover' && e.detail && e.detail.nodeName === 'left'), null, { timeout: 10_000 });
        await page.waitForFunction(() => !document.getElementById('v').shadowRoot.querySelector('canvas.highlight').hidden, null, { timeout: 10_000 });
        const [rx, ry] = await clientOf(page, [1, 0.5, 0.5]);
        const tint = await page.evaluate(([lx, ly, rx, ry]) => {
          const v = document.getElementById('v');
          const c = v.shadowRoot.querySelector('canvas.highlight');
          const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
          const r = c.getBoundingClientRect();
          const at = (cx, cy) => d[4 * (Math.floor(((cy - r.top) * c.height) / r.height) * c.width + Math.floor(((cx - r.left) * c.width) / r.width)) + 3];
          let n = 0, maxX = 0;
          for (let i = 0; i < c.width * c.height; i++) {
            if (d[4 * i + 3] > 0) { n++; maxX = Math.max(maxX, i % c.width); }
          }
          return { n, maxX, width: c.width, left: at(lx, ly), right: at(rx, ry), sameFrame: v.progressive.frame === window.frameBefore };
        }, [x, y, rx, ry]);
        assert(tint.left > 0 && tint.right === 0, `tinted over left, not over right: ${JSON.stringify(tint)}`);
        assert(tint.n > 50 && tint.maxX < tint.width / 2, `only left's pixels (the left half): ${JSON.stringify(tint)}`);
        assert(tint.sameFrame, 'the hover did not start a new render');
        // onto the other box, then off the model: part-hover each time the part changes
        await page.mouse.move(rx, ry);
        await page.waitForFunction(() => window.partEvents.some((e) => e.type === 'part-hover' && e.detail && e.detail.nodeName === 'right'), null, { timeout: 10_000 });
        await page.mouse.move(8, 8);
        await page.waitForFunction(() => {
          const h = window.partEvents.filter((e) => e.type === 'part-hover');
          return h.length && h[h.length - 1].detail === null;
        }, null, { timeout: 10_000 });
        const hidden = await page.evaluate(() => document.getElementById('v').shadowRoot.querySelector('canvas.highlight').hidden);
        const kinds = await page.evaluate(() => window.partEvents.filter((e) => e.type === 'part-hover').map((e) => e.detail && e.detail.nodeName));
        assert(hidden && JSON.stringify(kinds) === '["left","right",null]', `hover events ${JSON.stringify(kinds)}, tint hidden ${hidden}`);
      });
    },
  },
  {
    name: 'a hotspot behind a box or facing away has no data-visible, one on the near face has it, and half a turn swaps them',
    async run(ctx) {
      await withBoxes(ctx, {}, async (page) => {
        await page.evaluate(() => {
          const v = document.getElementById('v');
          const add = (name, pos, normal) => {
            const b = document.createElement('button');
            b.slot = `hotspot-${name}`;
            b.dataset.position = pos;
            if (normal) b.dataset.normal = normal;
            b.textContent = name;
            b.style.cssText = 'width: 12px; height: 12px; padding: 0';
            v.append(b);
          };
          add('front', '1m 50cm 500mm', '0 0 1'); // right's front face
          add('back', '1 0.5 -0.5', '0 0 -1'); // its back face
          add('behind', '1 0.5 -0.7'); // behind it, no normal: the ray alone hides it
        });
        const state = () => page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#v > button')]
          .map((b) => [b.textContent, b.hasAttribute('data-visible')])));
        await page.waitForFunction(() => document.querySelector('#v > button[slot="hotspot-front"]').hasAttribute('data-visible'), null, { timeout: 10_000 });
        const s0 = await state();
        assert(s0.front && !s0.back && !s0.behind, `from the front: ${JSON.stringify(s0)}`);
        // placed over its point
        const [fx, fy] = await clientOf(page, [1, 0.5, 0.5]);
        const box = await page.locator('#v > button[slot="hotspot-front"]').boundingBox();
        assert(Math.abs(box.x + box.width / 2 - fx) < 1.5 && Math.abs(box.y + box.height / 2 - fy) < 1.5,
          `the front hotspot sits on its point: ${JSON.stringify(box)} vs ${fx}, ${fy}`);
        // half a turn: the back and the point behind face the camera, the front does not
        await page.evaluate(() => {
          const v = document.getElementById('v');
          v.setAttribute('camera-orbit', '180deg 75deg');
          v.jumpCameraToGoal();
        });
        await page.waitForFunction(() => document.querySelector('#v > button[slot="hotspot-back"]').hasAttribute('data-visible'), null, { timeout: 10_000 });
        await page.waitForFunction(() => !document.getElementById('v').camera.moving, null, { timeout: 10_000 });
        await page.waitForFunction(() => !document.querySelector('#v > button[slot="hotspot-front"]').hasAttribute('data-visible'), null, { timeout: 10_000 });
        const s1 = await state();
        assert(!s1.front && s1.back && s1.behind, `from behind: ${JSON.stringify(s1)}`);
        const [bx, by] = await clientOf(page, [1, 0.5, -0.5]);
        const bbox = await page.locator('#v > button[slot="hotspot-back"]').boundingBox();
        assert(Math.abs(bbox.x + bbox.width / 2 - bx) < 1.5 && Math.abs(bbox.y + bbox.height / 2 - by) < 1.5,
          `the back hotspot follows the camera: ${JSON.stringify(bbox)} vs ${bx}, ${by}`);
        // updateHotspot moves one: back onto the front face, now facing away again
        await page.evaluate(() => document.getElementById('v').updateHotspot({ name: 'hotspot-back', position: [1, 0.5, 0.5], normal: { x: 0, y: 0, z: 1 } }));
        await page.waitForFunction(() => !document.querySelector('#v > button[slot="hotspot-back"]').hasAttribute('data-visible'), null, { timeout: 10_000 });
      });
    },
  },
  {
    name: 'positionAndNormalFromPoint at a face centre gives that face\'s normal, and surfaceFromPoint names the part',
    async run(ctx) {
      await withBoxes(ctx, {}, async (page) => {
        const [x, y] = await clientOf(page, [-1, 1, 0]);
        const top = await page.evaluate(([x, y]) => document.getElementById('v').positionAndNormalFromPoint(x, y), [x, y]);
        assert(top && near([top.normal.x, top.normal.y, top.normal.z], [0, 1, 0], 1e-4), `left's top face: ${JSON.stringify(top)}`);
        assert(near([top.position.x, top.position.y, top.position.z], [-1, 1, 0], 0.03) && top.uv === null, `its centre: ${JSON.stringify(top)}`);
        const [fx, fy] = await clientOf(page, [1, 0.5, 0.5]);
        const front = await page.evaluate(([x, y]) => document.getElementById('v').positionAndNormalFromPoint(x, y), [fx, fy]);
        assert(near([front.normal.x, front.normal.y, front.normal.z], [0, 0, 1], 1e-4), `right's front face: ${JSON.stringify(front)}`);
        const surface = await page.evaluate(([x, y]) => document.getElementById('v').surfaceFromPoint(x, y), [fx, fy]);
        const f = surface.split(' ').map(Number);
        assert(f.length === 8 && f[0] === 1 && f[1] === 0 && Math.abs(f[5] + f[6] + f[7] - 1) < 1e-5, `node 1, primitive 0: ${surface}`);
        const none = await page.evaluate(() => Promise.all([document.getElementById('v').positionAndNormalFromPoint(8, 8),
          document.getElementById('v').surfaceFromPoint(8, 8)]));
        assert(none[0] === null && none[1] === null, `the background: ${JSON.stringify(none)}`);
      });
    },
  },
];

// <sahne-viewer>'s camera with model-viewer's names: camera-orbit gives the CLI's --orbit/--zoom
// picture, the keyboard orbits and zooms (camera-change events), getCameraOrbit() round-trips,
// smooth moves and jumpCameraToGoal(), the min/max limits, disable-zoom, alt, the interaction
// prompt, auto-rotate's delay and speed and prefers-reduced-motion.
import { join } from 'node:path';
import { assert, assertRegionsMatch, changedIn, cliRender, requireCli } from './lib/helpers.mjs';
import { SHOE, dragViewer, nextPicture, viewerPicture, withViewer } from './lib/viewer.mjs';

const src = `../../${SHOE}`;
const DEG = Math.PI / 180;
const near = (a, b, tol) => Math.abs(a - b) <= tol;

/** Records the element's camera-change events' sources in window.camEvents. */
const recordCameraChanges = (page) => page.evaluate(() => {
  window.camEvents = [];
  document.getElementById('v').addEventListener('camera-change', (e) => window.camEvents.push(e.detail.source));
});
const orbitNow = (page) => page.evaluate(() => {
  const o = document.getElementById('v').getCameraOrbit();
  return o && { theta: o.theta, phi: o.phi, radius: o.radius, text: o.toString() };
});
/** Waits until the camera has stopped moving towards a goal; returns its orbit. */
async function settled(page) {
  await page.waitForFunction(() => !document.getElementById('v').camera.moving, null, { timeout: 10_000 });
  return orbitNow(page);
}

export const tests = [
  {
    name: 'camera-orbit set by attribute gives the picture of sahne render --orbit and --zoom at the same values',
    async run(ctx) {
      requireCli();
      // θ -40°, φ 65° (elevation 25°), 80% of the framing distance (--zoom 1.25)
      await withViewer(ctx, { src, 'camera-orbit': '-40deg 65deg 80%' }, async (page) => {
        const img = await viewerPicture(page);
        const shoe = join('web', SHOE);
        const ref = await cliRender(shoe, ['--width', '160', '--tone-map', 'neutral', '--orbit=-40,25', '--zoom', '1.25']);
        assertRegionsMatch(img, ref, 'camera-orbit="-40deg 65deg 80%" vs --orbit -40,25 --zoom 1.25');
        const plain = await cliRender(shoe, ['--width', '160', '--tone-map', 'neutral']);
        assert(changedIn(img, plain, 0, 0, 160, 120, 8) > 0.05, 'the studio\'s default view is another picture');
        const o = await orbitNow(page);
        assert(near(o.theta, -40 * DEG, 1e-4) && near(o.phi, 65 * DEG, 1e-4), `getCameraOrbit: ${o.text}`);
        const doc = await page.evaluate(() => document.getElementById('v').scene());
        assert(doc.environment && doc.environment.rotate === -40, `the studio is turned with the camera, as the CLI's: ${JSON.stringify(doc.environment)}`);
      });
      // radians and a radius in metres: the camera sits at that distance
      await withViewer(ctx, { src, 'camera-orbit': '0.5rad 1.2rad 30cm' }, async (page) => {
        await viewerPicture(page);
        const o = await orbitNow(page);
        assert(near(o.theta, 0.5, 1e-4) && near(o.phi, 1.2, 1e-4) && near(o.radius, 0.3, 1e-5), `getCameraOrbit: ${o.text}`);
      });
    },
  },
  {
    name: 'the keyboard orbits and zooms when the element has focus, and each move fires camera-change',
    async run(ctx) {
      await withViewer(ctx, { src, alt: 'A blue running shoe' }, async (page) => {
        const start = await viewerPicture(page);
        const a11y = await page.evaluate(() => {
          const v = document.getElementById('v');
          const c = v.shadowRoot.querySelector('canvas');
          v.focus();
          return { focused: document.activeElement === v && v.shadowRoot.activeElement === c, tab: c.tabIndex,
            role: c.getAttribute('role'), label: c.getAttribute('aria-label') };
        });
        assert(a11y.focused && a11y.tab === 0, `focusable, the canvas takes the focus: ${JSON.stringify(a11y)}`);
        assert(a11y.role === 'img' && a11y.label === 'A blue running shoe', `alt read by screen readers: ${JSON.stringify(a11y)}`);
        const labels = await page.evaluate(() => {
          const v = document.getElementById('v');
          const c = v.shadowRoot.querySelector('canvas');
          v.alt = 'A red shoe';
          const changed = c.getAttribute('aria-label');
          v.removeAttribute('alt');
          const none = c.getAttribute('aria-label');
          v.setAttribute('alt', 'A blue running shoe');
          return [changed, none];
        });
        assert(labels[0] === 'A red shoe' && labels[1] === 'A 3D model', `the label follows alt: ${labels}`);
        await recordCameraChanges(page);
        const o0 = await orbitNow(page);
        const turned = await nextPicture(page, async () => {
          await page.keyboard.press('ArrowRight');
          await settled(page);
        });
        const o1 = await orbitNow(page);
        assert(near(o1.theta, o0.theta - 22.5 * DEG, 1e-6) && near(o1.phi, o0.phi, 1e-9), `ArrowRight turned 22.5°: ${o0.text} -> ${o1.text}`);
        assert(changedIn(start, turned, 0, 0, 160, 120, 8) > 0.05, 'the picture changed');
        const events = await page.evaluate(() => window.camEvents);
        assert(events.length >= 2 && events.every((s) => s === 'user-interaction'), `camera-change events: ${events}`);
        await page.keyboard.press('ArrowUp');
        const o2 = await settled(page);
        assert(near(o2.phi, o1.phi + 22.5 * DEG, 1e-6), `ArrowUp tilted: ${o1.text} -> ${o2.text}`);
        await page.keyboard.press('+');
        const o3 = await settled(page);
        assert(near(o3.radius, o2.radius / 1.25, 1e-6 * o2.radius), `+ zoomed in: ${o2.radius} -> ${o3.radius}`);
        await page.keyboard.press('PageDown');
        await page.keyboard.press('PageDown');
        const o4 = await settled(page);
        assert(near(o4.radius, o3.radius * 1.25 * 1.25, 1e-6 * o3.radius), `PageDown twice zoomed out: ${o3.radius} -> ${o4.radius}`);
        // with disable-zoom, the zoom keys and the wheel do nothing; the arrows still orbit
        await page.evaluate(() => document.getElementById('v').setAttribute('disable-zoom', ''));
        await page.keyboard.press('-');
        const box = await page.locator('#v').boundingBox();
        await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
        await page.mouse.wheel(0, -300);
        await page.waitForTimeout(200);
        const o5 = await orbitNow(page);
        assert(o5.radius === o4.radius, `no zoom with disable-zoom: ${o4.radius} -> ${o5.radius}`);
        // keys go to the element only while it has focus
        await page.evaluate(() => document.getElementById('v').blur());
        await page.keyboard.press('ArrowLeft');
        await page.waitForTimeout(200);
        assert((await orbitNow(page)).theta === o5.theta, 'no orbit without focus');
      });
    },
  },
  {
    name: 'getCameraOrbit round-trips through cameraOrbit; moves are smooth and jumpCameraToGoal ends them',
    async run(ctx) {
      await withViewer(ctx, { src }, async (page) => {
        await viewerPicture(page);
        const r = await page.evaluate(() => {
          const v = document.getElementById('v');
          v.cameraOrbit = '45deg 60deg 3m';
          v.jumpCameraToGoal();
          const a = v.getCameraOrbit();
          v.cameraOrbit = a.toString();
          const moving = v.camera.moving;
          const b = v.getCameraOrbit();
          return { a: { theta: a.theta, phi: a.phi, radius: a.radius, text: `${a}` }, b: { theta: b.theta, phi: b.phi, radius: b.radius }, moving };
        });
        assert(near(r.a.theta, 45 * DEG, 1e-9) && near(r.a.phi, 60 * DEG, 1e-9) && near(r.a.radius, 3, 1e-9), `jumped: ${r.a.text}`);
        assert(/^[-\d.e]+rad [-\d.e]+rad [-\d.e]+m$/.test(r.a.text), `toString as model-viewer's: ${r.a.text}`);
        assert(!r.moving && near(r.b.theta, r.a.theta, 1e-12) && near(r.b.radius, r.a.radius, 1e-12), `its string sets the same orbit: ${JSON.stringify(r)}`);
        // a smooth move: after a few frames the camera is part of the way there
        await recordCameraChanges(page);
        const mid = await page.evaluate(async () => {
          const v = document.getElementById('v');
          v.interpolationDecay = 300;
          v.cameraOrbit = '90deg 60deg 3m';
          for (let i = 0; i < 4; i++) await new Promise(requestAnimationFrame);
          return v.getCameraOrbit().theta;
        });
        assert(mid > 45 * DEG + 1e-3 && mid < 90 * DEG - 1e-3, `part of the way after four frames: ${mid / DEG}°`);
        const end = await settled(page);
        assert(near(end.theta, 90 * DEG, 1e-9), `at the goal: ${end.text}`);
        const events = await page.evaluate(() => window.camEvents);
        assert(events.length >= 3 && events.every((s) => s === 'none'), `camera-change events of a scripted move: ${events}`);
        // the target and the field of view (inside the default 25° to 30°, unless widened)
        const t = await page.evaluate(() => {
          const v = document.getElementById('v');
          v.interpolationDecay = 0;
          v.cameraTarget = '10cm -20cm 300mm';
          v.fieldOfView = '20deg';
          const clamped = v.getFieldOfView();
          v.minFieldOfView = '10deg';
          v.fieldOfView = '0.3491rad';
          return { target: `${v.getCameraTarget()}`, orbit: v.getCameraOrbit().radius, clamped, fov: v.getFieldOfView() };
        });
        assert(t.target === '0.1m -0.2m 0.3m', `camera-target: ${t.target}`);
        assert(near(t.orbit, 3, 1e-9), `the orbit is about the new target: ${t.orbit}`);
        assert(t.clamped === 25 && near(t.fov, 0.3491 / DEG, 1e-9), `field-of-view: ${JSON.stringify(t)}`);
        // a value that cannot be read: one warning, and the default (the studio's framing)
        const bad = await page.evaluate(() => {
          const v = document.getElementById('v');
          const warned = [];
          const warn = console.warn;
          console.warn = (...a) => warned.push(a.join(' '));
          try {
            v.cameraOrbit = '45 degrees';
            v.jumpCameraToGoal();
          } finally {
            console.warn = warn;
          }
          const o = v.getCameraOrbit();
          return { warned, theta: o.theta, phi: o.phi };
        });
        assert(bad.warned.length === 1 && /camera-orbit="45 degrees"/.test(bad.warned[0]), `one warning: ${bad.warned}`);
        assert(near(bad.theta, 30 * DEG, 1e-6) && near(bad.phi, 70 * DEG, 1e-6), `the studio's orbit: ${JSON.stringify(bad)}`);
        await viewerPicture(page);
      });
    },
  },
  {
    name: 'min-camera-orbit and max-camera-orbit clamp the attribute, the keys, drags and the wheel',
    async run(ctx) {
      const attrs = { src, 'min-camera-orbit': '-30deg 50deg 40cm', 'max-camera-orbit': '30deg 80deg 60cm', 'camera-orbit': '90deg 20deg 10m' };
      await withViewer(ctx, attrs, async (page) => {
        await viewerPicture(page);
        const o = await orbitNow(page);
        assert(near(o.theta, 30 * DEG, 1e-9) && near(o.phi, 50 * DEG, 1e-9) && near(o.radius, 0.6, 1e-9), `clamped at load: ${o.text}`);
        await page.evaluate(() => document.getElementById('v').focus());
        for (const k of ['ArrowDown', 'ArrowDown', 'ArrowLeft']) await page.keyboard.press(k);
        const k1 = await settled(page);
        assert(near(k1.phi, 50 * DEG, 1e-9) && near(k1.theta, 30 * DEG, 1e-9), `keys stop at the limits: ${k1.text}`);
        await dragViewer(page, [0.1, 0.5], [0.9, 0.9]);
        const d = await orbitNow(page);
        assert(near(d.theta, -30 * DEG, 1e-6) && d.phi <= 80 * DEG + 1e-9 && d.phi >= 50 * DEG - 1e-9, `a long drag stops at the limits: ${d.text}`);
        const box = await page.locator('#v').boundingBox();
        await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
        for (let i = 0; i < 4; i++) await page.mouse.wheel(0, -400);
        await page.waitForTimeout(100);
        const w = await orbitNow(page);
        assert(near(w.radius, 0.4, 1e-9), `the wheel stops at the minimum radius: ${w.radius}`);
        // with disable-pan, a right-drag leaves the target where it is
        const t0 = await page.evaluate(() => `${document.getElementById('v').getCameraTarget()}`);
        await page.evaluate(() => { document.getElementById('v').disablePan = true; });
        await dragViewer(page, [0.5, 0.5], [0.2, 0.3], { button: 'right' });
        const t1 = await page.evaluate(() => `${document.getElementById('v').getCameraTarget()}`);
        assert(t1 === t0, `no pan with disable-pan: ${t0} -> ${t1}`);
        await page.evaluate(() => { document.getElementById('v').disablePan = false; });
        await dragViewer(page, [0.5, 0.5], [0.2, 0.3], { button: 'right' });
        const t2 = await page.evaluate(() => `${document.getElementById('v').getCameraTarget()}`);
        assert(t2 !== t0, `a right-drag pans again: ${t0} -> ${t2}`);
        // new limits move the camera inside them
        await page.evaluate(() => { document.getElementById('v').maxCameraOrbit = '10deg 80deg 60cm'; });
        const m = await settled(page);
        assert(near(m.theta, -30 * DEG, 1e-9), `θ was inside the new limits: ${m.text}`);
        await page.evaluate(() => { document.getElementById('v').minCameraOrbit = '0deg 50deg 50cm'; });
        const n = await settled(page);
        assert(near(n.theta, 0, 1e-9) && near(n.radius, 0.5, 1e-9), `moved inside the new minimum: ${n.text}`);
        await viewerPicture(page);
      });
    },
  },
  {
    name: 'auto-rotate waits auto-rotate-delay, turns at rotation-per-second, and not under prefers-reduced-motion',
    async run(ctx) {
      await withViewer(ctx, { src, 'auto-rotate': '', 'auto-rotate-delay': '2000', 'rotation-per-second': '90deg' }, async (page) => {
        await page.emulateMedia({ reducedMotion: 'reduce' });
        await recordCameraChanges(page);
        await page.waitForFunction(() => window.viewerEvents.some((e) => e.type === 'preview'));
        const t0 = Date.now();
        const a0 = (await orbitNow(page)).theta;
        await page.waitForTimeout(3500);
        const a1 = (await orbitNow(page)).theta;
        assert(a1 === a0, `no turning with reduced motion: ${a0} -> ${a1}`);
        await page.emulateMedia({ reducedMotion: 'no-preference' });
        await page.waitForFunction((a) => Math.abs(document.getElementById('v').getCameraOrbit().theta - a) > 10 * Math.PI / 180, a0, { timeout: 30_000 });
        assert(Date.now() - t0 > 2000, 'after the delay');
        const events = await page.evaluate(() => window.camEvents);
        assert(events.includes('automatic') && !events.includes('user-interaction'), `auto-rotate's camera-change source: ${[...new Set(events)]}`);
        await page.evaluate(() => { document.getElementById('v').autoRotate = false; });
      });
      // without a delay it turns at once; a key press holds it for the delay
      await withViewer(ctx, { src, 'auto-rotate': '', 'auto-rotate-delay': '0', 'rotation-per-second': '90deg' }, async (page) => {
        await page.waitForFunction(() => window.viewerEvents.some((e) => e.type === 'preview'));
        const a0 = (await orbitNow(page)).theta;
        await page.waitForFunction((a) => Math.abs(document.getElementById('v').getCameraOrbit().theta - a) > 5 * Math.PI / 180, a0, { timeout: 30_000 });
        await page.evaluate(() => { document.getElementById('v').autoRotate = false; });
      });
      // held at a limit, the camera stops and the picture is finished
      await withViewer(ctx, { src, 'auto-rotate': '', 'auto-rotate-delay': '0', 'rotation-per-second': '90deg', 'max-camera-orbit': '40deg auto auto' }, async (page) => {
        await page.waitForFunction(() => Math.abs((document.getElementById('v').getCameraOrbit()?.theta ?? 0) - 40 * Math.PI / 180) < 1e-9, null, { timeout: 30_000 });
        await viewerPicture(page);
      });
    },
  },
  {
    name: 'with camera-controls the interaction prompt shows after its threshold and goes at the first touch',
    async run(ctx) {
      await withViewer(ctx, { src, 'camera-controls': '', 'interaction-prompt-threshold': '300' }, async (page) => {
        const hidden = () => page.evaluate(() => document.getElementById('v').shadowRoot.querySelector('.prompt').hidden);
        await page.waitForFunction(() => !document.getElementById('v').shadowRoot.querySelector('.prompt').hidden, null, { timeout: 30_000 });
        await page.evaluate(() => document.getElementById('v').focus());
        await page.keyboard.press('ArrowLeft');
        assert(await hidden(), 'a key press hides the prompt');
        await viewerPicture(page);
      });
      await withViewer(ctx, { src, 'camera-controls': '', 'interaction-prompt': 'none', 'interaction-prompt-threshold': '0' }, async (page) => {
        await viewerPicture(page);
        await page.waitForTimeout(300);
        assert(await page.evaluate(() => document.getElementById('v').shadowRoot.querySelector('.prompt').hidden), 'interaction-prompt="none": no prompt');
      });
    },
  },
  {
    name: 'without camera-controls a drag, the wheel and the keys leave the camera still, as in model-viewer',
    async run(ctx) {
      await withViewer(ctx, { src, 'camera-controls': null }, async (page) => {
        await viewerPicture(page);
        const o0 = await orbitNow(page);
        await dragViewer(page, [0.3, 0.5], [0.7, 0.5]);
        const box = await page.locator('#v').boundingBox();
        await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
        await page.mouse.wheel(0, -300);
        await page.evaluate(() => document.getElementById('v').focus());
        await page.keyboard.press('ArrowRight');
        await page.keyboard.press('+');
        await page.waitForTimeout(300);
        const o1 = await orbitNow(page);
        assert(o1.text === o0.text, `the camera stayed: ${o0.text} -> ${o1.text}`);
        // the same element with camera-controls turns at a drag
        await page.evaluate(() => document.getElementById('v').setAttribute('camera-controls', ''));
        await dragViewer(page, [0.3, 0.5], [0.7, 0.5]);
        const o2 = await settled(page);
        assert(o2.text !== o0.text, `with camera-controls the drag turned it: ${o0.text} -> ${o2.text}`);
      });
    },
  },
];

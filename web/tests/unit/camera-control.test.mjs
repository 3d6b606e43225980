// The camera's goal, limits and smooth moves (web/viewer/camera-control.js), with a stand-in for
// the element: no browser, no wasm.
//   node --test web/tests/unit/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { CameraControl, KEY_ORBIT_STEP, springStep, stateOf, viewOfState } from '../../viewer/camera-control.js';
import { DEG, positionOf } from '../../viewer/camera-attrs.js';

const near = (a, b, tol, what) => assert.ok(Math.abs(a - b) <= tol, `${what}: ${a} vs ${b}`);

/** A stand-in element: attributes, a view, and the views it was asked to show. */
function element(attrs = {}, view = null) {
  const el = {
    attrs: { ...attrs },
    view,
    shown: [],
    interpolationDecay: 0,
    getAttribute: (k) => (k in el.attrs ? el.attrs[k] : null),
    parsed: (k, fn) => fn(el.getAttribute(k), k),
    showView(v, source) { el.view = v; el.shown.push(source); },
  };
  return el;
}

const studioView = () => {
  const target = [0, 0.5, 0];
  return { position: positionOf({ theta: 30 * DEG, phi: 70 * DEG, radius: 4 }, target), lookAt: target, up: [0, 1, 0],
    fov: 30, aperture: 0, focus: 4 };
};

test('a view and its state are inverse, and the focus follows the radius', () => {
  const v = studioView();
  const s = stateOf(v);
  near(s.theta, 30 * DEG, 1e-12, 'theta');
  near(s.radius, 4, 1e-12, 'radius');
  const w = viewOfState({ ...s, radius: 2 }, v);
  near(w.focus, 2, 1e-12, 'focus halves with the radius');
  w.position.forEach((p, i) => near(p, v.lookAt[i] + (v.position[i] - v.lookAt[i]) / 2, 1e-12, `position ${i}`));
});

test('a spring step matches the critically damped solution and never overshoots', () => {
  const w = 1 / 50;
  // one long step equals many short ones (the exact solution composes)
  let a = { e: 1, v: 0 };
  for (let i = 0; i < 100; i++) a = springStep(a.e, a.v, w, 1);
  const b = springStep(1, 0, w, 100);
  near(a.e, b.e, 1e-9, 'offset');
  near(b.e, (1 + w * 100) * Math.exp(-w * 100), 1e-12, 'e(t) = (1 + wt) exp(-wt)');
  for (const t of [1, 10, 50, 200, 1000, 1e5]) assert.ok(springStep(1, 0, w, t).e >= 0, `no overshoot at ${t} ms`);
  assert.ok(springStep(1, 0, w, 50).e < 0.75 && springStep(1, 0, w, 200).e < 0.1, 'most of the way in a few decay times');
});

test('camera-orbit, camera-target and field-of-view resolve against the studio framing, inside the limits', () => {
  const el = element({ 'camera-orbit': '-40deg auto 50%', 'camera-target': 'auto 1m auto', 'field-of-view': '28deg' }, studioView());
  const c = new CameraControl(el);
  c.reframe(el.view, 2); // framed at --zoom 2: 100% is 8 m
  const g = c.attributeGoal();
  near(g.theta, -40 * DEG, 1e-12, 'theta');
  near(g.phi, 70 * DEG, 1e-9, 'phi: the studio\'s');
  near(g.radius, 4, 1e-9, '50% of 8 m');
  assert.deepEqual([g.x, g.y, g.z], [0, 1, 0]);
  assert.equal(g.fov, 28);
  el.attrs['max-camera-orbit'] = 'auto 60deg 3m';
  el.attrs['min-field-of-view'] = '29deg';
  const h = c.attributeGoal();
  near(h.phi, 60 * DEG, 1e-12, 'phi at its maximum');
  near(h.radius, 3, 1e-12, 'radius at its maximum');
  assert.equal(h.fov, 29);
});

test('a jump shows the goal at once; the studio\'s own view is left exactly as it is', () => {
  const el = element({}, studioView());
  const c = new CameraControl(el);
  c.reframe(el.view);
  const before = el.view;
  c.applyAttributes({ jump: true });
  assert.equal(el.view, before, 'all auto: the same view object');
  assert.equal(el.shown.length, 0);
  el.attrs['camera-orbit'] = '90deg 90deg 2m';
  c.applyAttributes({ jump: true });
  const s = stateOf(el.view);
  near(s.theta, Math.PI / 2, 1e-12, 'theta');
  near(s.radius, 2, 1e-12, 'radius');
  assert.deepEqual(el.shown, ['none']);
});

test('gesture views are kept inside the limits, and left alone inside them', () => {
  const el = element({ 'min-camera-orbit': '0deg auto 3m' }, studioView());
  const c = new CameraControl(el);
  c.reframe(el.view);
  const v = studioView();
  assert.equal(c.constrain(v), v, 'inside: the same object');
  const s = stateOf(c.constrain(viewOfState({ ...stateOf(v), theta: -0.5, radius: 1 }, v)));
  near(s.theta, 0, 1e-12, 'theta raised to its minimum');
  near(s.radius, 3, 1e-12, 'radius raised to its minimum');
});

test('keys step the goal from where it is heading, and zoom keys do nothing while zoom is off', () => {
  const el = element({}, studioView());
  const c = new CameraControl(el);
  c.reframe(el.view);
  const s = stateOf(el.view);
  near(c.keyGoal('ArrowLeft').theta, s.theta + KEY_ORBIT_STEP, 1e-12, 'left');
  near(c.keyGoal('ArrowDown').phi, s.phi - KEY_ORBIT_STEP, 1e-12, 'down');
  near(c.keyGoal('PageUp').radius, s.radius / 1.25, 1e-12, 'PageUp');
  near(c.keyGoal('-').radius, s.radius * 1.25, 1e-12, 'minus');
  assert.equal(c.keyGoal('+', { zoom: false }), null);
  assert.equal(c.keyGoal('a'), null);
});

test('a changed attribute moves only its own parts: a new camera-orbit keeps a panned target', () => {
  const el = element({ 'camera-target': '1m 1m 1m' }, studioView());
  const c = new CameraControl(el);
  c.reframe(el.view);
  c.applyAttributes({ jump: true });
  // the user pans: the target moves off the attribute's
  const panned = { ...el.view, lookAt: [2, 1, 1], position: el.view.position.map((p, i) => p + [1, 0, 0][i]) };
  el.view = panned;
  el.attrs['camera-orbit'] = '0deg 90deg 5m';
  el.attrs['field-of-view'] = '27deg';
  c.applyAttributes({ jump: true, only: 'camera-orbit' });
  const s = stateOf(el.view);
  assert.deepEqual([s.x, s.y, s.z], [2, 1, 1], 'the panned target stays');
  near(s.radius, 5, 1e-12, 'the new radius');
  assert.equal(s.fov, 30, 'field-of-view waits for its own change');
  c.applyAttributes({ jump: true, only: 'field-of-view' });
  assert.equal(stateOf(el.view).fov, 27);
  c.applyAttributes({ jump: true });
  assert.deepEqual(el.view.lookAt, [1, 1, 1], 'all of them: the attribute\'s target');
});

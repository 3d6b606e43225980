// The camera attribute parsers of <sahne-viewer> (web/viewer/camera-attrs.js), every unit, and
// bad strings: a console warning and the default, never an exception.
//   node --test web/tests/unit/
import { test, beforeEach, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import {
  DEG, DEFAULT_ROTATION_PER_SECOND, clampFieldOfView, clampOrbit, fovLimits, orbitLimits, orbitOf, orbitValue,
  parseAngle, parseFieldOfView, parseLength, parseMilliseconds, parseOrbit, parseOrientation, parseRadius, parseRotationRate, parseScale,
  parseTarget, positionOf, resolveOrbit, resolveTarget, studioFraming, targetValue,
} from '../../viewer/camera-attrs.js';

let warnings;
const realWarn = console.warn;
beforeEach(() => {
  warnings = [];
  console.warn = (...a) => warnings.push(a.join(' '));
});
afterEach(() => { console.warn = realWarn; });

const near = (a, b, what, tol = 1e-12) => assert.ok(Math.abs(a - b) <= tol * Math.max(1, Math.abs(b)), `${what}: ${a} vs ${b}`);

test('angles read deg, rad and bare numbers as radians', () => {
  near(parseAngle('90deg'), Math.PI / 2, 'deg');
  near(parseAngle('-45DEG'), -Math.PI / 4, 'upper case deg');
  near(parseAngle('1.5rad'), 1.5, 'rad');
  near(parseAngle('.5'), 0.5, 'bare');
  near(parseAngle('1e1deg'), 10 * DEG, 'exponent');
  assert.equal(parseAngle('auto'), null);
  assert.equal(parseAngle('90m'), undefined);
  assert.equal(parseAngle('ninety'), undefined);
});

test('lengths read m, cm, mm and bare numbers as metres', () => {
  near(parseLength('2m'), 2, 'm');
  near(parseLength('25cm'), 0.25, 'cm');
  near(parseLength('-40mm'), -0.04, 'mm');
  near(parseLength('3'), 3, 'bare');
  assert.equal(parseLength('auto'), null);
  assert.equal(parseLength('3deg'), undefined);
  assert.equal(parseLength('3km'), undefined);
});

test('a radius is metres or a percentage, and must be above zero', () => {
  assert.deepEqual(parseRadius('150%'), { percent: 150 });
  near(parseRadius('120cm').metres, 1.2, 'cm');
  near(parseRadius('5mm').metres, 0.005, 'mm');
  assert.deepEqual(parseRadius('1.5m'), { metres: 1.5 });
  assert.equal(parseRadius('auto'), null);
  assert.equal(parseRadius('0m'), undefined);
  assert.equal(parseRadius('-1m'), undefined);
  assert.equal(parseRadius('10deg'), undefined);
});

test('camera-orbit reads three components, auto and missing ones as null, without a warning', () => {
  const o = parseOrbit('45deg 1rad 150%');
  near(o.theta, Math.PI / 4, 'theta');
  near(o.phi, 1, 'phi');
  assert.deepEqual(o.radius, { percent: 150 });
  assert.deepEqual(parseOrbit('auto 60deg'), { theta: null, phi: 60 * DEG, radius: null });
  assert.deepEqual(parseOrbit('  10deg   auto   2m '), { theta: 10 * DEG, phi: null, radius: { metres: 2 } });
  assert.deepEqual(parseOrbit(null), { theta: null, phi: null, radius: null });
  assert.deepEqual(parseOrbit(''), { theta: null, phi: null, radius: null });
  assert.equal(warnings.length, 0, warnings.join('\n'));
});

test('a bad camera-orbit warns once, names the attribute, and gives every component auto', () => {
  for (const bad of ['45 deg 60deg', '1 2 3 4', 'calc(30deg) 75deg 2m', '10deg 20deg 0%', '10m 20deg', '10deg 20deg 3deg', 'NaN']) {
    warnings = [];
    assert.deepEqual(parseOrbit(bad, 'min-camera-orbit'), { theta: null, phi: null, radius: null }, bad);
    assert.equal(warnings.length, 1, `one warning for "${bad}"`);
    assert.match(warnings[0], /min-camera-orbit=/);
  }
});

test('camera-target reads three lengths; a bad one warns and gives auto', () => {
  assert.deepEqual(parseTarget('0m 150cm -500mm'), [0, 1.5, -0.5]);
  assert.deepEqual(parseTarget('auto 1m'), [null, 1, null]);
  assert.equal(warnings.length, 0);
  assert.deepEqual(parseTarget('1m 2deg 3m'), [null, null, null]);
  assert.deepEqual(parseTarget('1 2 3 4'), [null, null, null]);
  assert.equal(warnings.length, 2);
});

test('field-of-view is degrees between 0 and 180, from deg or rad; bad values warn and give auto', () => {
  near(parseFieldOfView('45deg'), 45, 'deg');
  near(parseFieldOfView(`${Math.PI / 6}rad`), 30, 'rad');
  assert.equal(parseFieldOfView('auto'), null);
  assert.equal(parseFieldOfView(null), null);
  assert.equal(warnings.length, 0);
  for (const bad of ['0deg', '180deg', '-10deg', '30m', '30deg 40deg']) assert.equal(parseFieldOfView(bad), null, bad);
  assert.equal(warnings.length, 5);
});

test('rotation-per-second is an angle a second, model-viewer\'s π/32 rad by default', () => {
  near(parseRotationRate('30deg'), 30 * DEG, 'deg');
  near(parseRotationRate('-0.5rad'), -0.5, 'rad');
  assert.equal(parseRotationRate(null), DEFAULT_ROTATION_PER_SECOND);
  assert.equal(parseRotationRate('auto'), DEFAULT_ROTATION_PER_SECOND);
  assert.equal(warnings.length, 0);
  assert.equal(parseRotationRate('fast'), DEFAULT_ROTATION_PER_SECOND);
  assert.equal(warnings.length, 1);
});

test('milliseconds take a bare number, ms or s; a bad value warns and gives the fallback', () => {
  assert.equal(parseMilliseconds('1500', 3000, 'auto-rotate-delay'), 1500);
  assert.equal(parseMilliseconds('20ms', 50, 'interpolation-decay'), 20);
  assert.equal(parseMilliseconds('2s', 3000, 'x'), 2000);
  assert.equal(parseMilliseconds(null, 3000, 'x'), 3000);
  assert.equal(warnings.length, 0);
  assert.equal(parseMilliseconds('-1', 3000, 'auto-rotate-delay'), 3000);
  assert.equal(parseMilliseconds('soon', 3000, 'auto-rotate-delay'), 3000);
  assert.equal(warnings.length, 2);
  assert.match(warnings[0], /auto-rotate-delay/);
});

test('resolving takes auto parts from the defaults and a percentage of the framing distance', () => {
  const d = { theta: 0.1, phi: 0.2, radius: 7 };
  assert.deepEqual(resolveOrbit(parseOrbit('auto auto auto'), d, 4), d);
  assert.deepEqual(resolveOrbit(parseOrbit('1rad auto 50%'), d, 4), { theta: 1, phi: 0.2, radius: 2 });
  assert.deepEqual(resolveOrbit(parseOrbit('auto 1rad 3m'), d, 4), { theta: 0.1, phi: 1, radius: 3 });
  assert.deepEqual(resolveTarget([null, 2, null], [1, 1, 1]), [1, 2, 1]);
});

test('limits default to a free azimuth and the studio\'s poles; the minimum wins a conflict', () => {
  const l = orbitLimits(null, null, 5);
  assert.equal(l.min.theta, -Infinity);
  assert.equal(l.max.radius, Infinity);
  const c = clampOrbit({ theta: 10, phi: 0, radius: 1 }, l);
  assert.deepEqual(c, { theta: 10, phi: DEG, radius: 1 });
  const m = orbitLimits('-30deg 60deg 50%', '30deg 0deg 2m', 4);
  near(m.min.phi, 60 * DEG, 'min phi');
  near(m.max.phi, DEG, 'a maximum beyond the pole limit is kept at the pole limit');
  const k = clampOrbit({ theta: 2, phi: Math.PI / 2, radius: 1 }, m);
  near(k.theta, 30 * DEG, 'theta clamped to the maximum');
  near(k.phi, 60 * DEG, 'the minimum phi wins over the smaller maximum');
  near(k.radius, 2, 'radius raised to 50% of 4 m');
  near(clampOrbit({ theta: 0, phi: 1, radius: 9 }, m).radius, 2, 'radius lowered to 2 m');
});

test('field-of-view limits default to 25° and the studio\'s field of view', () => {
  assert.deepEqual(fovLimits(null, null, 30), { min: 25, max: 30 });
  assert.deepEqual(fovLimits('10deg', '60deg', 30), { min: 10, max: 60 });
  assert.equal(clampFieldOfView(80, 10, 60), 60);
  assert.equal(clampFieldOfView(5, 10, 60), 10);
  assert.equal(clampFieldOfView(40, 50, 20), 50);
});

test('an orbit value prints as camera-orbit reads it back', () => {
  const o = { theta: 0.75, phi: 1.25, radius: 2.5 };
  const v = orbitValue(o);
  assert.equal(`${v}`, '0.75rad 1.25rad 2.5m');
  const back = resolveOrbit(parseOrbit(v.toString()), { theta: 0, phi: 0, radius: 1 }, 1);
  assert.deepEqual(back, o);
  assert.equal(`${targetValue([1, -2, 0.5])}`, '1m -2m 0.5m');
  assert.deepEqual(parseTarget(targetValue([1, -2, 0.5]).toString()), [1, -2, 0.5]);
});

test('positions and orbits are inverse, with θ from +z towards +x and φ from +y', () => {
  const t = [0.5, 1, -2];
  near(positionOf({ theta: Math.PI / 2, phi: Math.PI / 2, radius: 2 }, t)[0], 2.5, 'θ 90°, φ 90° looks from +x');
  near(positionOf({ theta: 0, phi: 0, radius: 2 }, t)[1], 3, 'φ 0 looks from above');
  for (const o of [{ theta: 0.3, phi: 1.1, radius: 4 }, { theta: -2.9, phi: 2.8, radius: 0.01 }]) {
    const back = orbitOf(positionOf(o, t), t);
    near(back.theta, o.theta, 'theta', 1e-9);
    near(back.phi, o.phi, 'phi', 1e-9);
    near(back.radius, o.radius, 'radius', 1e-9);
  }
  assert.deepEqual(orbitOf(t, t), { theta: 0, phi: 0, radius: 0 });
});

test('the studio framing is the CLI\'s --orbit θ,90°-φ and --zoom 100/percent', () => {
  const f = studioFraming(parseOrbit('60deg 45deg 80%'));
  near(f.orbit[0], 60, 'azimuth', 1e-9);
  near(f.orbit[1], 45, 'elevation', 1e-9);
  near(f.zoom, 1.25, 'zoom');
  assert.deepEqual(studioFraming(parseOrbit('auto auto 2m')), { orbit: [30, 20] }, 'the fitted camera, not the file\'s');
  assert.deepEqual(studioFraming(parseOrbit('auto')), {}, 'all auto: the studio\'s own framing');
  assert.deepEqual(studioFraming(parseOrbit('auto 90deg'), { orbit: [10, 20], zoom: 2 }), { orbit: [10, 0], zoom: 2 });
  assert.deepEqual(studioFraming(parseOrbit(null), { orbit: [10, 20] }), { orbit: [10, 20] });
});

test('orientation reads three angles as degrees; anything else warns and is none', () => {
  assert.deepEqual(parseOrientation('0deg 90deg -45deg'), [0, 90, -45]);
  const r = parseOrientation(`0 ${Math.PI / 2} 1rad`);
  near(r[1], 90, 'a bare number is radians');
  near(r[2], 180 / Math.PI, 'rad');
  assert.equal(parseOrientation(''), null);
  assert.equal(parseOrientation(null), null);
  assert.equal(warnings.length, 0);
  for (const bad of ['90deg', '0 0 0 0', 'auto 0 0', '1m 0 0', 'a b c']) {
    assert.equal(parseOrientation(bad), null, bad);
  }
  assert.equal(warnings.length, 5);
  assert.match(warnings[0], /<sahne-viewer> orientation="90deg": expected "roll pitch yaw"/);
});

test('scale reads three factors; zero, words or two factors warn and are none', () => {
  assert.deepEqual(parseScale('2 1 0.5'), [2, 1, 0.5]);
  assert.deepEqual(parseScale(' -1  1 1 '), [-1, 1, 1]);
  assert.equal(parseScale(''), null);
  for (const bad of ['1 0 1', '1 1', 'big 1 1', '1 1 1 1', '1 Infinity 1']) {
    assert.equal(parseScale(bad), null, bad);
  }
  assert.equal(warnings.length, 5);
  assert.match(warnings[1], /<sahne-viewer> scale="1 1": expected "x y z"/);
});

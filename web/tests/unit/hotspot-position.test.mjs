// Hotspot positions of <sahne-viewer> (web/viewer/hotspot-position.js): model-viewer's
// "x y z" with m, cm and mm; anything else is null, never an exception.
//   node --test web/tests/unit/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parsePosition, positionText } from '../../viewer/hotspot-position.js';

const near = (a, b) => a.length === b.length && a.every((v, i) => Math.abs(v - b[i]) < 1e-12);

test('numbers are metres and each unit scales its value', () => {
  assert.deepEqual(parsePosition('1 -2 0.5'), [1, -2, 0.5]);
  assert.ok(near(parsePosition('1m 2cm 3mm'), [1, 0.02, 0.003]));
  assert.ok(near(parsePosition('  -10cm\t0.25M 1e1mm '), [-0.1, 0.25, 0.01]));
  assert.deepEqual(parsePosition('0 0 0'), [0, 0, 0]);
});

test('anything but three lengths is null', () => {
  for (const bad of ['', '1 2', '1 2 3 4', 'auto 0 0', '1deg 0 0', '1 2 x', '1 2 50%', 'NaN 0 0']) {
    assert.equal(parsePosition(bad), null, JSON.stringify(bad));
  }
  for (const bad of [null, undefined, 3, [1, 2, 3]]) assert.equal(parsePosition(bad), null);
});

test('positions given as arrays or objects become data-position text', () => {
  assert.equal(positionText([1, 0.5, -2]), '1 0.5 -2');
  assert.equal(positionText({ x: 0, y: 1, z: 2 }), '0 1 2');
  assert.equal(positionText('1m 2cm 3mm'), '1m 2cm 3mm');
  assert.deepEqual(parsePosition(positionText({ x: 0.1, y: 0.2, z: 0.3 })), [0.1, 0.2, 0.3]);
  assert.equal(positionText(7), '');
});

// model-viewer's hotspot positions and normals (`data-position`, `data-normal`,
// `updateHotspot`): "x y z", each a length as camera-target takes it (a number in metres, or
// with a unit m, cm or mm: "1m 2cm 3mm").

import { parseLength } from './camera-attrs.js';

/** `text` ("x y z") as [x, y, z] metres; null for anything else: fewer or more than three
 * values, `auto`, a number without a known unit, null or blank. Never throws. */
export function parsePosition(text) {
  if (typeof text !== 'string') return null;
  const ts = text.trim().split(/\s+/);
  if (ts.length !== 3) return null;
  const xyz = ts.map((t) => parseLength(t));
  return xyz.every((v) => typeof v === 'number' && Number.isFinite(v)) ? xyz : null;
}

/** `value` as a data-position string: a string as it is, [x, y, z] or { x, y, z } metres as
 * "x y z"; '' for anything else. */
export function positionText(value) {
  if (typeof value === 'string') return value;
  if (Array.isArray(value) && value.length === 3) return value.join(' ');
  if (value && typeof value === 'object' && 'x' in value) return `${value.x} ${value.y} ${value.z}`;
  return '';
}

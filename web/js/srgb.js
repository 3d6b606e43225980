// Linear sums to 8-bit sRGB, bit for bit as sahne-core's Rgb::to_srgb8 (the CLI's PNG): the
// thresholds come from the wasm module (see crates/sahne-wasm/src/srgb.rs).

let T = null;
const BUCKETS = 4096;
let LUT = null; // LUT[i]: the code of i / BUCKETS, a lower bound for the bucket

/** The code by binary search: the count of t[1..=255] that are <= c. */
function search(c) {
  let lo = 1, hi = 256;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (c >= T[mid]) lo = mid + 1; else hi = mid;
  }
  return lo - 1;
}

/** Installs `t[v]`: the smallest linear value that encodes to at least `v`. */
export function setThresholds(t) {
  T = Float32Array.from(t);
  LUT = new Uint8Array(BUCKETS);
  for (let i = 0; i < BUCKETS; i++) LUT[i] = search(i / BUCKETS);
}

/** The 8-bit code of one linear f32 value: a table for the bucket, then at most a step or two
 * up through the thresholds (the encoding is monotonic, so this is exact). */
export function encode(c) {
  if (!(c > 0)) return 0;
  if (c >= 1) return 255;
  let v = LUT[Math.floor(c * BUCKETS)];
  while (v < 255 && c >= T[v + 1]) v++;
  return v;
}

/**
 * Writes the RGBA8 pixels of the rectangle `[x0, x1) x [y0, y1)` of an image `width` wide
 * (sums: 3 floats per pixel, counts: 1 per pixel) into `out`: in tile row order, or with
 * `outWidth` into an image that wide, at the same place.
 */
export function encodeRect(sums, counts, width, x0, y0, x1, y1, out, outWidth = 0) {
  let o = 0;
  for (let y = y0; y < y1; y++) {
    if (outWidth) o = 4 * (y * outWidth + x0);
    for (let x = x0; x < x1; x++) {
      const i = y * width + x;
      const n = counts[i];
      if (n === 0) {
        out[o++] = 0; out[o++] = 0; out[o++] = 0;
      } else {
        // f32 division, as Film::image does (the quotient of two f32s, rounded once to f32)
        out[o++] = encode(Math.fround(sums[3 * i] / n));
        out[o++] = encode(Math.fround(sums[3 * i + 1] / n));
        out[o++] = encode(Math.fround(sums[3 * i + 2] / n));
      }
      out[o++] = 255;
    }
  }
}

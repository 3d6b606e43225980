// A tile's part of the page's film: the running sums (3 floats a pixel) and squared luminances
// (1 a pixel) of a `width` pixels wide image, copied out for a tile's next pass and back in
// when it returns. The main thread's film and the workers' shared one use the same copies.

/** Tile `t`'s `{ sums, squares }` (tile rows from the top) out of `acc` and `sq`. */
export function tileOut(acc, sq, width, t) {
  const tw = t.x1 - t.x0, th = t.y1 - t.y0;
  const sums = new Float32Array(3 * tw * th), squares = new Float32Array(tw * th);
  for (let y = 0; y < th; y++) {
    const i = (t.y0 + y) * width + t.x0;
    sums.set(acc.subarray(3 * i, 3 * (i + tw)), 3 * y * tw);
    squares.set(sq.subarray(i, i + tw), y * tw);
  }
  return { sums, squares };
}

/** Puts tile `t`'s `sums` (and `squares`, when given) into `acc` and `sq`. */
export function tileIn(acc, sq, width, t, sums, squares) {
  const tw = t.x1 - t.x0;
  for (let y = t.y0, k = 0; y < t.y1; y++, k += tw) {
    const i = y * width + t.x0;
    acc.set(sums.subarray(3 * k, 3 * (k + tw)), 3 * i);
    if (squares) sq.set(squares.subarray(k, k + tw), i);
  }
}

// A tile's part of the page's film: the running sums (`stride` floats a pixel: 3 colour sums,
// 13 with a shadow catcher's, see the wasm module's `sumStride`) and squared luminances (1 a
// pixel) of a `width` pixels wide image, copied out for a tile's next pass and back in when it
// returns. The main thread's film and the workers' shared one use the same copies.

/** Tile `t`'s `{ sums, squares }` (tile rows from the top) out of `acc` and `sq`. */
export function tileOut(acc, sq, width, t, stride = 3) {
  const tw = t.x1 - t.x0, th = t.y1 - t.y0;
  const sums = new Float32Array(stride * tw * th), squares = new Float32Array(tw * th);
  for (let y = 0; y < th; y++) {
    const i = (t.y0 + y) * width + t.x0;
    sums.set(acc.subarray(stride * i, stride * (i + tw)), stride * y * tw);
    squares.set(sq.subarray(i, i + tw), y * tw);
  }
  return { sums, squares };
}

/** Puts tile `t`'s `sums` (and `squares`, when given) into `acc` and `sq`. */
export function tileIn(acc, sq, width, t, sums, squares, stride = 3) {
  const tw = t.x1 - t.x0;
  for (let y = t.y0, k = 0; y < t.y1; y++, k += tw) {
    const i = y * width + t.x0;
    acc.set(sums.subarray(stride * k, stride * (k + tw)), stride * i);
    if (squares) sq.set(squares.subarray(k, k + tw), i);
  }
}

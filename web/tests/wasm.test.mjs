// The built wasm module itself (web/pkg): a browser optimizes a hot function as a whole, so a
// very large function costs a core for a long time once it is hot (see web/build.sh's
// wasm-opt options). Read from the module's code section; no page needed.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { assert } from './lib/helpers.mjs';

const WASM = join(dirname(fileURLToPath(import.meta.url)), '..', 'pkg', 'sahne_wasm_bg.wasm');
const MAX_BODY = 100_000;

/** The body sizes in bytes of the module's functions, in the order of its code section. */
function bodySizes(bytes) {
  let i = 8; // magic and version
  const leb = () => {
    let v = 0, shift = 0, b;
    do {
      b = bytes[i++];
      v += (b & 0x7f) * 2 ** shift;
      shift += 7;
    } while (b & 0x80);
    return v;
  };
  while (i < bytes.length) {
    const id = bytes[i++];
    const size = leb();
    const end = i + size;
    if (id === 10) {
      const sizes = [];
      for (let n = leb(); n > 0; n--) {
        const body = leb();
        sizes.push(body);
        i += body;
      }
      return sizes;
    }
    i = end;
  }
  return [];
}

export const tests = [
  {
    name: `no function of the wasm module is over ${MAX_BODY / 1000} KB`,
    async run() {
      const sizes = bodySizes(readFileSync(WASM));
      assert(sizes.length > 1000, `the code section lists the module's functions: ${sizes.length}`);
      const largest = Math.max(...sizes);
      assert(largest <= MAX_BODY, `the largest function body is ${largest} bytes (index ${sizes.indexOf(largest)} of the code section)`);
    },
  },
];

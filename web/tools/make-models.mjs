// Builds the product viewer's demo models into web/viewer/models/ (web/build.sh runs it):
// the phone of the demo page, a fabric chair with sheen and a sneaker with variants. They are
// the repository's own (made here from code), so the repository holds no third-party models.
//   node web/tools/make-models.mjs [OUT_DIR]
import { mkdirSync, rmSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chair } from './models/chair.mjs';
import { phone } from './models/phone.mjs';
import { shoe } from './models/shoe.mjs';

const out = process.argv[2] || join(dirname(fileURLToPath(import.meta.url)), '../viewer/models');
rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });
phone().writeGlb(join(out, 'phone'), 'phone');
chair().writeGlb(join(out, 'chair'), 'chair');
shoe().writeGltf(join(out, 'shoe'), 'shoe');
console.error(`models written to ${out}`);

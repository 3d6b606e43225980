// The scene format's schema, as the wasm module gives it (sahne_scene::schema): every section's
// keys in the format's order, with an editor kind and the default. The page restates none of
// it. Read once, on first use, after the module is initialised (main.js awaits `init` first).

import { sceneSchema } from '../pkg/sahne_wasm.js';

let schema = null;

/** The schema object: `render`, `camera`, `environment`, `materials.{whitted,pbr}`,
 * `object_common`, `objects.TYPE`, `light_common`, `lights.TYPE`, `transform`,
 * `textures.TYPE`, `number_texture` (each a list of `{ key, kind, default, required?, image? }`),
 * and `top`, `object_types`, `light_types`. */
export function sceneSchemaObject() {
  if (!schema) schema = JSON.parse(sceneSchema());
  return schema;
}

/** A section's keys as the editor's rows `[key, kind, default, entry]` (kind: a name such as
 * 'vec3' or 'unit', or the list of valid words). */
export const rows = (section) => (section || []).map((k) => [k.key, k.kind, k.default, k]);

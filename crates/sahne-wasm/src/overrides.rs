//! Options that replace keys of a scene's `[render]` table, as the CLI's `--width`, `--height`,
//! `--samples`, `--max-depth` and `--seed` do (applied to the description before building).

use js_sys::Reflect;
use sahne_scene::SceneDesc;
use wasm_bindgen::JsValue;

/// `[render]` keys to replace; `None` keeps the file's value.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Overrides {
    /// Image width in pixels.
    pub width: Option<u32>,
    /// Image height in pixels.
    pub height: Option<u32>,
    /// Samples per pixel.
    pub samples: Option<u32>,
    /// Depth limit of the ray tree.
    pub max_depth: Option<u32>,
    /// Random seed.
    pub seed: Option<u64>,
}

impl Overrides {
    /// Replaces the keys that are set, exactly as `sahne render` does.
    pub fn apply(&self, d: &mut SceneDesc) {
        let r = &mut d.render;
        r.width = self.width.unwrap_or(r.width);
        r.height = self.height.unwrap_or(r.height);
        r.samples = self.samples.unwrap_or(r.samples);
        r.max_depth = self.max_depth.unwrap_or(r.max_depth);
        r.seed = self.seed.unwrap_or(r.seed);
    }

    /// From a JS object with any of `width`, `height`, `samples`, `max_depth` (or `maxDepth`),
    /// `seed`; `undefined` and `null` mean none.
    pub fn from_js(v: &JsValue) -> Result<Overrides, String> {
        if v.is_undefined() || v.is_null() {
            return Ok(Overrides::default());
        }
        let get = |keys: &[&str], max: f64| -> Result<Option<f64>, String> {
            for k in keys {
                let x = Reflect::get(v, &JsValue::from_str(k))
                    .map_err(|_| "overrides: not an object")?;
                if x.is_undefined() || x.is_null() {
                    continue;
                }
                return match x.as_f64() {
                    Some(n) if n.fract() == 0.0 && n >= 0.0 && n <= max => Ok(Some(n)),
                    _ => Err(format!("overrides: `{k}` must be a whole number from 0 to {max}")),
                };
            }
            Ok(None)
        };
        let positive = |keys: &[&str]| -> Result<Option<u32>, String> {
            match get(keys, u32::MAX as f64)? {
                Some(n) if n < 1.0 => Err(format!("overrides: `{}` must be at least 1", keys[0])),
                n => Ok(n.map(|n| n as u32)),
            }
        };
        Ok(Overrides {
            width: positive(&["width"])?,
            height: positive(&["height"])?,
            samples: positive(&["samples"])?,
            max_depth: positive(&["max_depth", "maxDepth"])?,
            seed: get(&["seed"], 9_007_199_254_740_991.0)?.map(|n| n as u64),
        })
    }
}

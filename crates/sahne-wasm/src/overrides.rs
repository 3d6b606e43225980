//! The page's overrides, `{ width, height, samples, max_depth, seed }`, read into the scene
//! crate's [`Overrides`] (which are put into the description before it is validated, as the
//! CLI's options are).

use js_sys::Reflect;
use sahne_scene::Overrides;
use wasm_bindgen::JsValue;

/// Overrides from a JS object with any of `width`, `height`, `samples`, `max_depth` (or
/// `maxDepth`), `seed`; `undefined` and `null` mean none. Only the JavaScript types are checked
/// here (whole numbers that fit); the ranges are the format's, checked with the scene.
pub fn from_js(v: &JsValue) -> Result<Overrides, String> {
    if v.is_undefined() || v.is_null() {
        return Ok(Overrides::default());
    }
    let get = |keys: &[&str], max: f64| -> Result<Option<f64>, String> {
        for k in keys {
            let x =
                Reflect::get(v, &JsValue::from_str(k)).map_err(|_| "overrides: not an object")?;
            if x.is_undefined() || x.is_null() {
                continue;
            }
            return match x.as_f64() {
                Some(n) if n.fract() == 0.0 && n >= 0.0 && n <= max => Ok(Some(n)),
                _ => Err(format!("overrides.{k}: must be a whole number from 0 to {max}")),
            };
        }
        Ok(None)
    };
    let count = |keys: &[&str]| get(keys, u32::MAX as f64).map(|n| n.map(|n| n as u32));
    Ok(Overrides {
        width: count(&["width"])?,
        height: count(&["height"])?,
        samples: count(&["samples"])?,
        max_depth: count(&["max_depth", "maxDepth"])?,
        seed: get(&["seed"], 9_007_199_254_740_991.0)?.map(|n| n as u64),
        ..Overrides::default()
    })
}

//! The files sent with a scene (meshes, textures), from JavaScript into a resolver.

use js_sys::{Array, ArrayBuffer, Map, Object, Uint8Array};
use sahne_io::MemoryResolver;
use wasm_bindgen::{JsCast, JsValue};

/// The assets of a JS `Map` or plain object from path to `Uint8Array`, `ArrayBuffer` or string;
/// `undefined` and `null` mean none.
pub fn from_js(assets: &JsValue) -> Result<MemoryResolver, String> {
    let mut files = MemoryResolver::new();
    for (path, bytes) in entries(assets)? {
        files.insert(path, bytes);
    }
    Ok(files)
}

/// The (path, bytes) pairs of a JS `Map` or plain object, in its order, as [`from_js`] reads
/// them.
pub fn entries(assets: &JsValue) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut files = Vec::new();
    if assets.is_undefined() || assets.is_null() {
        return Ok(files);
    }
    let entries: Array = if let Some(map) = assets.dyn_ref::<Map>() {
        let out = Array::new();
        map.for_each(&mut |value, key| {
            out.push(&Array::of2(&key, &value));
        });
        out
    } else if assets.is_object() {
        Object::entries(assets.unchecked_ref::<Object>())
    } else {
        return Err("assets: expected a Map or an object from file name to bytes".into());
    };
    for entry in entries.iter() {
        let pair: Array = entry.unchecked_into();
        let path = pair.get(0).as_string().ok_or("assets: file names must be strings")?;
        let value = pair.get(1);
        let bytes = if let Some(a) = value.dyn_ref::<Uint8Array>() {
            a.to_vec()
        } else if let Some(b) = value.dyn_ref::<ArrayBuffer>() {
            Uint8Array::new(b).to_vec()
        } else if let Some(s) = value.as_string() {
            s.into_bytes()
        } else {
            return Err(format!("assets: `{path}`: expected a Uint8Array, ArrayBuffer or string"));
        };
        files.push((path, bytes));
    }
    Ok(files)
}

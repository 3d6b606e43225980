//! The material extensions the `gltf` crate does not model, read from their JSON
//! (`KHR_materials_sheen`, `_clearcoat`, `_specular`, `_iridescence`, `_anisotropy`), and the
//! texture references inside them, with the same handling as the crate's (`index`, `texCoord`,
//! `KHR_texture_transform`, the sampler's wrap modes).
//!
//! A value of the wrong JSON type is taken as absent (its default); a texture index the file
//! does not have is left out with a warning that names its place.

use gltf::json::Value;
use sahne_core::math::Affine2;
use sahne_core::texture::UvMap;

use super::materials::{texture_transform_map, wrap};
use super::model::TextureRef;

/// Reads one material's extension objects, collecting warnings for what it leaves out.
pub(crate) struct ExtensionReader<'a> {
    /// The document, for its textures.
    pub doc: &'a gltf::Document,
    /// `materials[i]`, the start of every warning's place.
    pub place: String,
    /// What was left out.
    pub warnings: &'a mut Vec<String>,
}

/// A number of `v` at `key`, `default` when absent, not a number or not finite.
pub(crate) fn num(v: &Value, key: &str, default: f32) -> f32 {
    match v.get(key).and_then(Value::as_f64) {
        Some(x) if (x as f32).is_finite() => x as f32,
        _ => default,
    }
}

/// A colour (three numbers) of `v` at `key`, `default` unless it is three finite numbers.
pub(crate) fn color3(v: &Value, key: &str, default: [f32; 3]) -> [f32; 3] {
    let Some(a) = v.get(key).and_then(Value::as_array) else { return default };
    let c: Vec<f32> = a.iter().filter_map(Value::as_f64).map(|x| x as f32).collect();
    match c[..] {
        [r, g, b] if c.iter().all(|x| x.is_finite()) => [r, g, b],
        _ => default,
    }
}

/// The map of a texture reference's `KHR_texture_transform` (JSON `ext`), and the set of
/// texture coordinates it overrides, if it does.
pub(crate) fn transform_of(ext: &Value) -> (Affine2, Option<u32>) {
    let pair = |key: &str, default: [f32; 2]| {
        let Some(a) = ext.get(key).and_then(Value::as_array) else { return default };
        match a.iter().map(Value::as_f64).collect::<Option<Vec<_>>>().as_deref() {
            Some(&[x, y]) if (x as f32).is_finite() && (y as f32).is_finite() => {
                [x as f32, y as f32]
            }
            _ => default,
        }
    };
    let map = texture_transform_map(
        pair("offset", [0.0, 0.0]),
        num(ext, "rotation", 0.0),
        pair("scale", [1.0, 1.0]),
    );
    let tex_coord =
        ext.get("texCoord").and_then(Value::as_u64).map(|t| t.min(u32::MAX as u64) as u32);
    (map, tex_coord)
}

impl ExtensionReader<'_> {
    /// The texture reference of `ext` at `key` (a glTF `textureInfo`, or a `normalTextureInfo`
    /// whose `scale` is returned too, default 1); `None` when absent or invalid (with a
    /// warning for an index the file does not have).
    pub(crate) fn texture(
        &mut self,
        ext: &Value,
        name: &str,
        key: &str,
    ) -> Option<(TextureRef, f32)> {
        let info = ext.get(key)?;
        let place = format!("{}.extensions.{name}.{key}", self.place);
        let Some(index) = info.get("index").and_then(Value::as_u64) else {
            self.warnings.push(format!("{place}: no texture `index`; the texture is ignored"));
            return None;
        };
        let Some(t) = self.doc.textures().nth(index as usize) else {
            self.warnings.push(format!(
                "{place}: texture {index} does not exist (the file has {}); the texture is ignored",
                self.doc.textures().len()
            ));
            return None;
        };
        let set = info.get("texCoord").and_then(Value::as_u64).unwrap_or(0).min(u32::MAX as u64);
        let (matrix, set_override) = match info.pointer("/extensions/KHR_texture_transform") {
            Some(tt) => transform_of(tt),
            None => (Affine2::IDENTITY, None),
        };
        let sampler = t.sampler();
        let r = TextureRef {
            image: t.source().index(),
            tex_coord: set_override.unwrap_or(set as u32),
            map: UvMap { matrix, wrap: [wrap(sampler.wrap_s()), wrap(sampler.wrap_t())] },
        };
        Some((r, num(info, "scale", 1.0)))
    }

    /// As [`ExtensionReader::texture`], without the scale.
    pub(crate) fn tex(&mut self, ext: &Value, name: &str, key: &str) -> Option<TextureRef> {
        self.texture(ext, name, key).map(|(t, _)| t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn numbers_and_colours_of_the_wrong_type_take_their_defaults() {
        let v = json!({ "a": 0.25, "b": "x", "c": [0.1, 0.2, 0.3], "d": [1, 2], "e": 1e39 });
        assert_eq!(num(&v, "a", 1.0), 0.25);
        assert_eq!(num(&v, "b", 1.0), 1.0);
        assert_eq!(num(&v, "e", 1.0), 1.0);
        assert_eq!(num(&v, "missing", 0.5), 0.5);
        assert_eq!(color3(&v, "c", [1.0; 3]), [0.1, 0.2, 0.3]);
        assert_eq!(color3(&v, "d", [1.0; 3]), [1.0; 3]);
    }

    #[test]
    fn a_raw_texture_transform_is_the_same_map_as_the_crates() {
        let ext = json!({ "offset": [0.25, 0.5], "rotation": 0.3, "scale": [2, 3], "texCoord": 1 });
        let (m, set) = transform_of(&ext);
        let want = texture_transform_map([0.25, 0.5], 0.3, [2.0, 3.0]);
        assert_eq!(m, want);
        assert_eq!(set, Some(1));
        assert_eq!(transform_of(&json!({})), (Affine2::IDENTITY, None));
    }
}

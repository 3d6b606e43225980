//! glTF animations in the browser (`<sahne-viewer>`'s `animation-name` and `currentTime`): the
//! studio options name an animation and a time, and the model is posed as `sahne render
//! --animation NAME --animation-time T` poses it (`sahne_io::gltf::Model::posed_by`, the one
//! code path of both); the model's info lists its animations.

use std::sync::Arc;

use sahne_io::gltf::Model;
use serde::Deserialize;
use serde_json::{json, Value};

/// The `animation` option: an animation's name, or its index in the file (as `--animation`
/// takes either; a name is looked up first, so the string `"0"` is the animation called "0"
/// if there is one, else index 0).
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum AnimationKey {
    /// Its glTF index (`animations[i]`).
    Index(u64),
    /// Its name (or an index written as text).
    Name(String),
}

impl AnimationKey {
    /// The key as `--animation` takes it.
    pub fn text(&self) -> String {
        match self {
            AnimationKey::Index(i) => i.to_string(),
            AnimationKey::Name(n) => n.clone(),
        }
    }
}

/// `model` posed by `animation` at `time` seconds (default 0), or `model` itself without an
/// animation. Errors are the CLI's text, with `file` in front; a time without an animation is
/// an error, as `--animation-time` without `--animation` is.
pub fn posed(
    model: &Arc<Model>,
    file: &str,
    animation: Option<&AnimationKey>,
    time: Option<f64>,
) -> Result<Arc<Model>, String> {
    match (animation, time) {
        (None, None) => Ok(model.clone()),
        (None, Some(_)) => Err("viewer options: animation_time needs animation".into()),
        (Some(key), t) => model
            .posed_by(&key.text(), t.unwrap_or(0.0))
            .map(Arc::new)
            .map_err(|e| format!("{file}: {e}")),
    }
}

/// The model's animations for the page: `{ name, duration }` each, by glTF index; `name` is the
/// animation's name, or its index as text for one without a name (either is a key the
/// `animation` option takes), `duration` the time of its last keyframe in seconds.
pub fn animations_info(model: &Model) -> Value {
    let list: Vec<Value> = model
        .animations
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let name = a.name.clone().unwrap_or_else(|| i.to_string());
            json!({ "name": name, "duration": a.duration() })
        })
        .collect();
    Value::Array(list)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::ModelFile;
    use sahne_io::MemoryResolver;

    /// A triangle on node 0 with two animations: `slide` (a LINEAR translation from (0,0,0) at
    /// t = 0 to (2,0,0) at t = 2) and one without a name (a translation to (0,1,0) at t = 1).
    pub(crate) fn animated() -> ModelFile {
        let floats = [
            0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, // positions, 36 bytes
            0.0, 2.0, // slide's times, 8
            0.0, 0.0, 0.0, 2.0, 0.0, 0.0, // slide's translations, 24
            0.0, 1.0, // the other's times, 8
            0.0, 0.0, 0.0, 0.0, 1.0, 0.0, // its translations, 24
        ];
        let bin: Vec<u8> = floats.iter().flat_map(|f| f.to_le_bytes()).collect();
        let view = |o: usize, n: usize| json!({ "buffer": 0, "byteOffset": o, "byteLength": n });
        let acc = |v: usize, n: usize, t: &str, lo: Value, hi: Value| json!({ "bufferView": v, "componentType": 5126, "count": n, "type": t, "min": lo, "max": hi });
        let anim = |name: Option<&str>, input: usize, output: usize| {
            let mut a = json!({
                "channels": [{ "sampler": 0, "target": { "node": 0, "path": "translation" } }],
                "samplers": [{ "input": input, "output": output, "interpolation": "LINEAR" }]
            });
            if let Some(n) = name {
                a["name"] = json!(n);
            }
            a
        };
        let doc = json!({
            "asset": { "version": "2.0" },
            "scene": 0,
            "scenes": [{ "nodes": [0] }],
            "nodes": [{ "mesh": 0 }],
            "meshes": [{ "primitives": [{ "attributes": { "POSITION": 0 } }] }],
            "animations": [anim(Some("slide"), 1, 2), anim(None, 3, 4)],
            "buffers": [{ "uri": "anim.bin", "byteLength": bin.len() }],
            "bufferViews": [view(0, 36), view(36, 8), view(44, 24), view(68, 8), view(76, 24)],
            "accessors": [
                acc(0, 3, "VEC3", json!([0, 0, 0]), json!([1, 1, 0])),
                acc(1, 2, "SCALAR", json!([0]), json!([2])),
                acc(2, 2, "VEC3", json!([0, 0, 0]), json!([2, 0, 0])),
                acc(3, 2, "SCALAR", json!([0]), json!([1])),
                acc(4, 2, "VEC3", json!([0, 0, 0]), json!([0, 1, 0]))
            ]
        });
        let mut assets = MemoryResolver::new();
        assets.insert("anim.bin", bin);
        ModelFile::import(&serde_json::to_vec(&doc).unwrap(), "anim.gltf", &assets).unwrap()
    }

    /// The x of the camera's look-at point of the studio for `options`: the centre of the
    /// posed model's bounds.
    fn centre_x(m: &ModelFile, options: &str) -> f64 {
        m.studio_desc(&serde_json::from_str(options).unwrap()).unwrap().camera.look_at[0]
    }

    #[test]
    fn the_info_lists_each_animation_by_name_or_index_with_its_duration() {
        let info = animated().info_value();
        assert_eq!(
            info["animations"],
            json!([{ "name": "slide", "duration": 2.0 }, { "name": "1", "duration": 1.0 }])
        );
    }

    #[test]
    fn the_studio_of_an_animation_at_a_time_frames_the_model_posed_there() {
        let m = animated();
        // the triangle spans x in [0, 1]; slid by 1 at t = 1 it spans [1, 2]
        assert!((centre_x(&m, "{}") - 0.5).abs() < 1e-6);
        let slid = r#"{ "animation": "slide", "animation_time": 1.0 }"#;
        assert!((centre_x(&m, slid) - 1.5).abs() < 1e-6);
        // by index, as a number or as text; past the end the last pose; no time: t = 0
        assert!((centre_x(&m, r#"{ "animation": 0, "animation_time": 9 }"#) - 2.5).abs() < 1e-6);
        assert!((centre_x(&m, r#"{ "animation": "0", "animation_time": 1 }"#) - 1.5).abs() < 1e-6);
        assert!((centre_x(&m, r#"{ "animation": "slide" }"#) - 0.5).abs() < 1e-6);
        // the rendered scene is posed too (a pick at the image centre hits the model)
        let mut r = m.studio_renderer(slid).unwrap();
        let (w, h) = (r.width() as f32, r.height() as f32);
        assert_eq!(r.pick(w / 2.0, h / 2.0), 0, "the posed model is at the image centre");
    }

    #[test]
    fn an_unknown_animation_is_the_clis_error_and_a_time_needs_an_animation() {
        let m = animated();
        let e = m.studio_json(r#"{ "animation": "jump" }"#).unwrap_err();
        assert_eq!(
            e,
            "anim.gltf: no animation `jump`; the file's animations are `slide`, 1 (or their index, 0 to 1)"
        );
        let e = m.studio_json(r#"{ "animation": 2 }"#).unwrap_err();
        assert!(e.starts_with("anim.gltf: no animation `2`;"), "{e}");
        let e = m.studio_json(r#"{ "animation_time": 1 }"#).unwrap_err();
        assert!(e.contains("animation_time needs animation"), "{e}");
    }
}

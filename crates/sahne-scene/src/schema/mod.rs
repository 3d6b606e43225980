//! The format's schema for editors: for each section of a scene document (render, camera,
//! environment, the two material models, each object and light type, transforms, textures), its
//! keys in the format's order, with an editor kind and the default as JSON.
//!
//! Only the kinds (how an editor shows a key) are stated here. Which keys a section accepts and
//! which enum words are valid come from the serde types the parser reads the document with (the
//! same lists its "unknown key" and "valid values" messages name); defaults come from the
//! description types' own defaults (`RenderDesc::default()`, the core's `PbrMaterial::default()`,
//! serde's field defaults). The tests prove every key listed is accepted, every key accepted is
//! listed, and every default is what the parser assumes when the key is absent.

use serde::Serialize;
use serde_json::{json, Map, Value};

use crate::validate::FORMAT_VERSION;
use sections::*;

mod probe;
mod sections;

/// How an editor shows and edits a key's value.
#[derive(Clone, Debug, PartialEq)]
pub enum EditorKind {
    /// A point `[x, y, z]` (world units).
    Vec3,
    /// A direction `[x, y, z]`, not zero (need not be unit length).
    Dir,
    /// Any number.
    Num,
    /// A number > 0.
    Pos,
    /// A whole number >= 0.
    Int,
    /// Two whole numbers `[a, b]`.
    Int2,
    /// A number in [0, 1] (a slider).
    Unit,
    /// A linear colour `[r, g, b]` or `"#rrggbb"`.
    Color,
    /// A colour, or a texture table (`textures`).
    Texture,
    /// `true` or `false`.
    Bool,
    /// A string (a name, a file path).
    Text,
    /// A list of points `[[x, y, z], ...]`.
    Vec3List,
    /// A list of texture coordinates `[[u, v], ...]`.
    Vec2List,
    /// A table of colours keyed by name.
    Colors,
    /// A list of names.
    Names,
    /// Another table (of names, of files), edited as JSON text.
    Table,
    /// A material name, or an inline material table.
    Material,
    /// A transform table (`transform`).
    Transform,
    /// A number, or one per axis `[x, y, z]`.
    Scale,
    /// One of these words.
    Words(Vec<String>),
}

impl Serialize for EditorKind {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let name = match self {
            EditorKind::Vec3 => "vec3",
            EditorKind::Dir => "dir",
            EditorKind::Num => "num",
            EditorKind::Pos => "pos",
            EditorKind::Int => "int",
            EditorKind::Int2 => "int2",
            EditorKind::Unit => "unit",
            EditorKind::Color => "color",
            EditorKind::Texture => "texture",
            EditorKind::Bool => "bool",
            EditorKind::Text => "text",
            EditorKind::Vec3List => "vec3list",
            EditorKind::Vec2List => "vec2list",
            EditorKind::Colors => "colors",
            EditorKind::Names => "names",
            EditorKind::Table => "table",
            EditorKind::Material => "material",
            EditorKind::Transform => "transform",
            EditorKind::Scale => "scale",
            EditorKind::Words(w) => return w.serialize(s),
        };
        s.serialize_str(name)
    }
}

/// One key of a section.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct KeySchema {
    /// The key as written in files.
    pub key: &'static str,
    /// How an editor shows it.
    pub kind: EditorKind,
    /// The value the format assumes when the key is absent; `null` when there is none to write
    /// (a required key, or an absence that means something of its own, such as "no file").
    pub default: Value,
    /// The key must be given.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub required: bool,
    /// The value may also be an image channel (`number_texture`), as glTF's textured factors.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub image: bool,
}

/// The keys of one section, in the format's order.
pub type Section = Vec<KeySchema>;

/// The whole schema; see [`scene_schema`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SceneSchema {
    /// The format version this Sahne reads and writes.
    pub version: u32,
    /// The top-level keys, in the format's order.
    pub top: Vec<&'static str>,
    /// `[render]`.
    pub render: Section,
    /// `[camera]`.
    pub camera: Section,
    /// `[environment]`.
    pub environment: Section,
    /// Materials by `model`: `whitted` and `pbr`, each starting with `model` (whose default
    /// there is the section's own model).
    pub materials: Vec<(String, Section)>,
    /// The model of a material without `model`.
    pub default_model: crate::desc::MaterialModel,
    /// The keys every object has (`name`, `material`, `transform`).
    pub object_common: Section,
    /// Each object `type`'s own keys, in the parser's order of types.
    pub objects: Vec<(String, Section)>,
    /// The keys every light has (`name`, `color`, `intensity`).
    pub light_common: Section,
    /// Each light `type`'s own keys.
    pub lights: Vec<(String, Section)>,
    /// An object's `transform` table.
    pub transform: Section,
    /// The texture tables by `type` (`checker`, `image`), without `type`.
    pub textures: Vec<(String, Section)>,
    /// An image channel standing for a number (`{ type = "image", file, channel, ... }`).
    pub number_texture: Section,
}

impl SceneSchema {
    /// The schema as JSON: sections keyed by name, typed sections (`materials`, `objects`,
    /// `lights`, `textures`) as objects keyed by type, each key as `{ key, kind, default }` (plus
    /// `required: true` and `image: true` where they hold). A kind is a name (`"vec3"`, `"num"`,
    /// ...) or the list of valid words. `top`, `object_types`, `light_types` and
    /// `material_models` list the top-level keys and the types in the format's order;
    /// `material_model` is the model of a material without `model`.
    pub fn to_json(&self) -> Value {
        let typed = |list: &[(String, Section)]| -> Value {
            let mut m = Map::new();
            for (name, keys) in list {
                m.insert(name.clone(), json!(keys));
            }
            Value::Object(m)
        };
        json!({
            "version": self.version,
            "top": self.top,
            "render": self.render,
            "camera": self.camera,
            "environment": self.environment,
            "materials": typed(&self.materials),
            "material_models": self.materials.iter().map(|(n, _)| n).collect::<Vec<_>>(),
            "material_model": self.default_model,
            "object_common": self.object_common,
            "objects": typed(&self.objects),
            "object_types": self.objects.iter().map(|(n, _)| n).collect::<Vec<_>>(),
            "light_common": self.light_common,
            "lights": typed(&self.lights),
            "light_types": self.lights.iter().map(|(n, _)| n).collect::<Vec<_>>(),
            "transform": self.transform,
            "textures": typed(&self.textures),
            "number_texture": self.number_texture,
        })
    }
}

/// The format's schema (see the module's doc). Built on each call (about a hundred keys).
pub fn scene_schema() -> SceneSchema {
    SceneSchema {
        version: FORMAT_VERSION,
        top: vec!["version", "render", "camera", "environment", "materials", "objects", "lights"],
        render: render(),
        camera: camera(),
        environment: environment(),
        materials: materials(),
        default_model: Default::default(),
        object_common: object_common(),
        objects: objects(),
        light_common: light_common(),
        lights: lights(),
        transform: transform(),
        textures: textures(),
        number_texture: number_texture(),
    }
}

/// [`scene_schema`] as JSON text ([`SceneSchema::to_json`]).
pub fn scene_schema_json() -> String {
    scene_schema().to_json().to_string()
}

#[cfg(test)]
mod tests {
    use super::probe::{keys_of, words_of, words_of_tagged};
    use super::*;
    use crate::desc::{
        CameraDesc, EnvironmentDesc, LightDesc, LightKind, MaterialDesc, MaterialModel, ObjectDesc,
        ObjectKind, RenderDesc, SceneDesc, TransformDesc,
    };
    use crate::values::{NumberTextureDesc, TextureTableDesc};
    use crate::{build, parse, Format};

    fn sorted(v: impl IntoIterator<Item = String>) -> Vec<String> {
        let mut v: Vec<String> = v.into_iter().collect();
        v.sort();
        v.dedup();
        v
    }

    fn names<'a>(s: impl IntoIterator<Item = &'a KeySchema>) -> Vec<String> {
        sorted(s.into_iter().map(|k| k.key.to_string()))
    }

    fn typed<'a>(list: &'a [(String, Section)], t: &str) -> &'a Section {
        &list.iter().find(|(n, _)| n == t).unwrap_or_else(|| panic!("no section `{t}`")).1
    }

    #[test]
    fn every_key_the_parser_accepts_is_in_the_schema_and_no_other() {
        let s = scene_schema();
        let top = s.top.iter().map(|k| k.to_string());
        assert_eq!(sorted(top.clone()), sorted(keys_of::<SceneDesc>(None)));
        // the slow path's own list of top-level keys, too
        assert_eq!(sorted(top), sorted(crate::parse::TOP_KEYS.map(String::from)));
        assert_eq!(names(&s.render), sorted(keys_of::<RenderDesc>(None)));
        assert_eq!(names(&s.camera), sorted(keys_of::<CameraDesc>(None)));
        assert_eq!(names(&s.environment), sorted(keys_of::<EnvironmentDesc>(None)));
        assert_eq!(names(&s.transform), sorted(keys_of::<TransformDesc>(None)));
        assert_eq!(names(&s.number_texture), sorted(keys_of::<NumberTextureDesc>(None)));
        assert!(keys_of::<RenderDesc>(None).len() >= 10, "the probe reads serde's list");

        // the two models' keys together are a material's; neither offers the other's own keys
        let models: Vec<&String> = s.materials.iter().map(|(m, _)| m).collect();
        assert_eq!(models, words_of::<MaterialModel>().iter().collect::<Vec<_>>());
        let (whitted, pbr) = (typed(&s.materials, "whitted"), typed(&s.materials, "pbr"));
        assert_eq!(names(whitted.iter().chain(pbr)), sorted(keys_of::<MaterialDesc>(None)));
        let read: MaterialDesc = serde_json::from_value(json!({})).unwrap();
        assert_eq!(read.model, s.default_model);
        let d = MaterialDesc::default();
        for (k, _) in d.pbr_keys() {
            assert!(!names(whitted).contains(&k.to_string()), "whitted offers {k}");
        }
        for (k, _) in d.whitted_keys() {
            assert!(!names(pbr).contains(&k.to_string()), "pbr offers {k}");
        }

        let types: Vec<String> = s.objects.iter().map(|(t, _)| t.clone()).collect();
        assert_eq!(types, words_of::<ObjectKind>());
        for (t, own) in &s.objects {
            assert!(!own.is_empty(), "object type {t} has no keys in the schema");
            let keys = names(s.object_common.iter().chain(own));
            assert_eq!(keys, sorted(keys_of::<ObjectDesc>(Some(t))), "object type {t}");
        }
        let types: Vec<String> = s.lights.iter().map(|(t, _)| t.clone()).collect();
        assert_eq!(types, words_of::<LightKind>());
        for (t, own) in &s.lights {
            assert!(!own.is_empty(), "light type {t} has no keys in the schema");
            let keys = names(s.light_common.iter().chain(own));
            assert_eq!(keys, sorted(keys_of::<LightDesc>(Some(t))), "light type {t}");
        }
        let types: Vec<String> = s.textures.iter().map(|(t, _)| t.clone()).collect();
        assert_eq!(types, words_of_tagged::<TextureTableDesc>());
        for (t, keys) in &s.textures {
            assert!(!keys.is_empty(), "texture type {t} has no keys in the schema");
            assert_eq!(names(keys), sorted(keys_of::<TextureTableDesc>(Some(t))), "texture {t}");
        }
    }

    /// Where a section's key goes in a document.
    #[derive(Clone, Copy)]
    enum Place<'a> {
        Render,
        Camera,
        Environment,
        Material(&'a str),
        ObjectCommon,
        Object(&'a str),
        LightCommon,
        Light(&'a str),
        Transform,
        Texture(&'a str),
        NumberTexture,
    }

    /// A valid entry of each type, before the key under test is set.
    fn base_object(t: &str) -> Value {
        match t {
            "sphere" => json!({"type": t, "center": [0, 0, -3], "radius": 1}),
            "disc" => json!({"type": t, "center": [0, 0, -3], "normal": [0, 0, 1], "radius": 1}),
            "plane" => json!({"type": t, "normal": [0, 1, 0]}),
            "box" => json!({"type": t, "min": [-1, -1, -4], "max": [1, 1, 2]}),
            "cylinder" => json!({"type": t, "base": [0, -1, -3], "cap": [0, 1, -3], "radius": 1}),
            "cone" => {
                json!({"type": t, "base": [0, -1, -3], "base_radius": 1, "cap": [0, 1, -3], "cap_radius": 0})
            }
            "torus" => json!({"type": t, "major_radius": 3, "minor_radius": 0.25}),
            "poly" => {
                json!({"type": t, "order": 2, "coefficients": [1, 0, 0, 0, 1, 0, 0, 1, 0, -1]})
            }
            "superellipsoid" => json!({"type": t, "exponents": [0.5, 0.5]}),
            "blob" => json!({"type": t, "components": [{"center": [0, 0, -3], "radius": 1}]}),
            "sor" => json!({"type": t, "points": [[0.5, -1], [1, 0], [0.8, 1], [0.5, 2]]}),
            "lathe" => json!({"type": t, "points": [[0, 0], [1, 0], [1, 1], [0, 1]]}),
            "prism" => {
                json!({"type": t, "bottom": 0.5, "top": 1, "points": [[0, 0], [1, 0], [0, 1], [0, 0]]})
            }
            "triangle" => json!({"type": t, "vertices": [[0, 0, -3], [1, 0, -3], [0, 1, -3]]}),
            "mesh" => json!({"type": t, "file": "m.glb"}),
            "csg" => json!({"type": t, "operation": "merge", "children": [
                {"type": "sphere", "center": [0, 0, -3], "radius": 1}]}),
            _ => panic!("no base object of type {t}"),
        }
    }

    fn base_light(t: &str) -> Value {
        match t {
            "point" => json!({"type": t, "position": [0, 5, 0]}),
            "directional" => json!({"type": t, "direction": [0, -1, 0]}),
            "spot" => json!({"type": t, "position": [0, 5, 0], "look_at": [0, 0, -3], "angle": 30}),
            "area" => json!({"type": t, "position": [0, 5, 0], "u": [1, 0, 0], "v": [0, 0, 1]}),
            "cylinder" => {
                json!({"type": t, "position": [0, 5, 0], "look_at": [0, 0, -3], "radius": 1})
            }
            _ => panic!("no base light of type {t}"),
        }
    }

    /// A scene with `key = value` (when given) in the section `place` names.
    fn doc(place: Place, set: Option<(&str, &Value)>) -> Value {
        let mut d = json!({
            "version": 1,
            "objects": [base_object("sphere")],
            "lights": [base_light("point")],
        });
        let with = |mut t: Value| {
            if let (Some((k, v)), Some(m)) = (set, t.as_object_mut()) {
                m.insert(k.to_string(), v.clone());
            }
            t
        };
        match place {
            Place::Render => d["render"] = with(json!({})),
            Place::Camera => d["camera"] = with(json!({})),
            Place::Environment => {
                // `file`, `color` and `type` are the sources: one, alone
                let sources = ["file", "color", "type"];
                let base = match set {
                    Some((k, _)) if sources.contains(&k) => json!({}),
                    _ => json!({"type": "studio"}),
                };
                d["environment"] = with(base);
            }
            Place::Material("pbr") => d["objects"][0]["material"] = with(json!({"model": "pbr"})),
            Place::Material(_) => d["objects"][0]["material"] = with(json!({})),
            Place::ObjectCommon => d["objects"][0] = with(base_object("sphere")),
            Place::Object(t) => d["objects"][0] = with(base_object(t)),
            Place::LightCommon => d["lights"][0] = with(base_light("point")),
            // adaptive sampling is of POV-Ray's lattice: set with its model
            Place::Light("area") if matches!(set, Some(("adaptive", _))) => {
                let mut base = base_light("area");
                base["model"] = json!("povray");
                d["lights"][0] = with(base)
            }
            Place::Light(t) => d["lights"][0] = with(base_light(t)),
            Place::Transform => d["objects"][0]["transform"] = with(json!({})),
            Place::Texture(t) => {
                let base = match t {
                    "checker" => json!({"type": t, "even": [1, 1, 1], "odd": [0, 0, 0]}),
                    "pattern" => json!({"type": t, "pattern": "gradient"}),
                    _ => json!({"type": t, "file": "t.png"}),
                };
                d["objects"][0]["material"] = json!({"color": with(base)});
            }
            Place::NumberTexture => {
                let tex = with(json!({"type": "image", "file": "r.png"}));
                d["objects"][0]["material"] = json!({"model": "pbr", "roughness": tex});
            }
        }
        d
    }

    /// What `doc` gives: the parsed description as JSON, and the built scene and settings
    /// (unless `parse_only`: for documents that name files, which these tests do not have).
    fn outcome(doc: &Value, parse_only: bool) -> Result<(String, String), String> {
        let text = doc.to_string();
        let desc = parse(&text, Format::Json, "t.json").map_err(|e| e.to_string())?;
        let written = serde_json::to_string(&desc).unwrap_or_default();
        if parse_only {
            return Ok((written.clone(), written));
        }
        let b =
            build(desc, &sahne_io::MemoryResolver::new(), "t.json").map_err(|e| e.to_string())?;
        let built = format!(
            "{:?} {:?} {:?} {:?} {}",
            b.scene, b.settings, b.integrator, b.display, b.transparent
        );
        Ok((written, built))
    }

    /// A valid value of the key's kind other than its default, if the kind has one.
    fn sample(k: &KeySchema) -> Option<Value> {
        use EditorKind::*;
        let d = &k.default;
        let pick = |a: Value, b: Value| Some(if *d == a { b } else { a });
        match &k.kind {
            Vec3 => pick(json!([0.25, 0.5, 0.75]), json!([0.5, 0.25, 0.75])),
            Dir => pick(json!([0.6, 0.8, 0.0]), json!([0.0, 0.6, 0.8])),
            Num | Pos | Scale => Some(json!(d.as_f64().map_or(2.0, |x| x + 0.5))),
            Int => Some(json!(d.as_u64().map_or(2, |x| x + 1))),
            Unit => pick(json!(0.25), json!(0.75)),
            Int2 => pick(json!([2, 3]), json!([3, 2])),
            Color | Texture => pick(json!([0.25, 0.5, 0.75]), json!([0.75, 0.5, 0.25])),
            Bool => Some(json!(!d.as_bool().unwrap_or(false))),
            Text => Some(json!("x")),
            Words(w) => w.iter().find(|w| json!(w) != *d).map(|w| json!(w)),
            Colors => Some(json!({"a": [1, 0, 0]})),
            Vec3List | Vec2List | Material | Transform | Names | Table => None,
        }
    }

    fn places(s: &SceneSchema) -> Vec<(Place<'_>, &Section, bool)> {
        let mut v = vec![
            (Place::Render, &s.render, false),
            (Place::Camera, &s.camera, false),
            (Place::Environment, &s.environment, false),
            (Place::ObjectCommon, &s.object_common, false),
            (Place::LightCommon, &s.light_common, false),
            (Place::Transform, &s.transform, false),
            (Place::NumberTexture, &s.number_texture, true),
        ];
        v.extend(s.materials.iter().map(|(m, k)| (Place::Material(m), k, false)));
        v.extend(s.objects.iter().map(|(t, k)| (Place::Object(t), k, t == "mesh")));
        v.extend(s.lights.iter().map(|(t, k)| (Place::Light(t), k, false)));
        v.extend(s.textures.iter().map(|(t, k)| (Place::Texture(t), k, t == "image")));
        v
    }

    #[test]
    fn every_default_is_what_the_parser_assumes_and_every_key_is_read() {
        let s = scene_schema();
        let mut checked = (0, 0);
        for (place, keys, files) in places(&s) {
            let base = outcome(&doc(place, None), files).unwrap();
            for k in keys {
                // a file cannot be read here: the document is only parsed
                let parse_only = files || k.key == "file";
                let base = match place {
                    // a source replaces the studio of the base: compare with no environment
                    Place::Environment if ["file", "color", "type"].contains(&k.key) => {
                        let mut d = doc(place, None);
                        d.as_object_mut().map(|m| m.remove("environment"));
                        outcome(&d, parse_only).unwrap()
                    }
                    _ if parse_only => outcome(&doc(place, None), true).unwrap(),
                    _ => base.clone(),
                };
                if !k.default.is_null() {
                    let d = doc(place, Some((k.key, &k.default)));
                    // what is rendered is the same (the description may keep the key given)
                    let got = outcome(&d, parse_only).map(|o| o.1);
                    assert_eq!(
                        got,
                        Ok(base.1.clone()),
                        "{} = {} is not the default",
                        k.key,
                        k.default
                    );
                    checked.0 += 1;
                }
                let file = match place {
                    Place::Object(_) => "x.gltf",
                    Place::Environment => "x.hdr",
                    _ => "x.png",
                };
                let v = if k.key == "file" { Some(json!(file)) } else { sample(k) };
                if let Some(v) = v {
                    let d = doc(place, Some((k.key, &v)));
                    let got = outcome(&d, parse_only);
                    let got = got.unwrap_or_else(|e| panic!("{} = {v}: {e}", k.key));
                    // (a required key's only word is the base's value already)
                    if d != doc(place, None) {
                        assert_ne!(got, base, "{} = {v} changes nothing", k.key);
                    }
                    checked.1 += 1;
                }
            }
        }
        assert!(checked.0 > 60 && checked.1 > 80, "{checked:?}");
    }

    #[test]
    fn the_json_offers_the_keys_the_pages_old_copy_lacked() {
        let v = scene_schema().to_json();
        let has = |section: &Value, key: &str| {
            section.as_array().is_some_and(|a| a.iter().any(|k| k["key"] == key))
        };
        assert!(has(&v["materials"]["whitted"], "metallic"));
        assert!(has(&v["materials"]["whitted"], "shadow_catcher"));
        assert!(has(&v["objects"]["mesh"], "variant"));
        assert!(has(&v["objects"]["mesh"], "material_colors"));
        let metallic = &v["materials"]["pbr"].as_array().unwrap()[2];
        assert_eq!((&metallic["key"], &metallic["image"]), (&json!("metallic"), &json!(true)));
        assert_eq!(v["render"][0], json!({"key": "width", "kind": "int", "default": 800}));
        assert_eq!(v["render"][6]["kind"], json!(["whitted", "path"]));
        assert_eq!(v["objects"]["sphere"][1]["required"], json!(true));
        assert_eq!(v["object_types"][0], "sphere");
        assert_eq!(
            (&v["material_models"], &v["material_model"]),
            (&json!(["whitted", "pbr"]), &json!("whitted"))
        );
        assert_eq!(v["lights"]["area"][3]["default"], json!([4, 4]));
        let text = scene_schema_json();
        assert_eq!(serde_json::from_str::<Value>(&text).ok(), Some(v));
    }
}

//! glTF models in the browser (the `<sahne-viewer>` element): a [`ModelFile`] is a model
//! imported from its bytes and the files beside it (`.bin`, images), which tells the page what
//! it offers (variants, materials with their base colours, warnings) and sets up the same studio
//! around it as `sahne render model.glb` does (`sahne_scene::studio`).

use std::collections::{BTreeMap, HashMap};
use std::sync::Arc;

use js_sys::{Array, Map, Reflect, Uint8ClampedArray};
use sahne_io::gltf::{import_gltf_with, Model, OtherImages};
use sahne_io::{texture_from_rgba8, DecodedTexture, MemoryResolver};
use sahne_scene::desc::{EnvironmentDesc, EnvironmentType, IntegratorDesc, ToneMapDesc};
use sahne_scene::studio::{studio, StudioOptions};
use sahne_scene::values::ColorDesc;
use sahne_scene::Models;
use serde::Deserialize;
use serde_json::{json, Value};
use wasm_bindgen::prelude::*;

use crate::animation::{animations_info, posed, AnimationKey};
use crate::Renderer;

/// What the page may ask of the studio: the CLI's model options, and material colours.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ModelOptions {
    /// Image width in pixels (default 800, as the CLI).
    pub width: Option<u32>,
    /// Image height in pixels (default: 3/4 of the width, or the file camera's aspect).
    pub height: Option<u32>,
    /// Samples per pixel (default 4, as the CLI).
    pub samples: Option<u32>,
    /// Camera azimuth and elevation, degrees (`--orbit`).
    pub orbit: Option<[f64; 2]>,
    /// Moves the fitted camera closer (`--zoom`).
    pub zoom: Option<f64>,
    /// Background colour: `[r, g, b]` linear or `"#rrggbb"` (`--background`).
    pub background: Option<ColorDesc>,
    /// The material variant (`--variant`).
    pub variant: Option<String>,
    /// Base colours by material name or `#index`: the mesh object's `material_colors`.
    pub material_colors: BTreeMap<String, ColorDesc>,
    /// The material each part shows, by part key: the mesh object's `part_materials`.
    pub part_materials: BTreeMap<String, String>,
    /// Emissive factors by part key: the mesh object's `part_emission`.
    pub part_emission: BTreeMap<String, ColorDesc>,
    /// Parts left out, by key: the mesh object's `hidden_parts`.
    pub hidden_parts: Vec<String>,
    /// Images that replace the materials' textures, by material key and slot, naming files
    /// given to [`ModelFile::add_file`]: the mesh object's `material_textures`.
    pub material_textures: BTreeMap<String, BTreeMap<String, String>>,
    /// A scene for a first preview: its BVH is built the quick way (the same picture, traced
    /// somewhat slower); the studio scene itself is the same.
    pub preview: bool,
    /// The integrator (`--integrator`): `path` (default, the studio's) or `whitted`.
    pub integrator: Option<IntegratorDesc>,
    /// `render.exposure` in stops (`--exposure`); default 0.
    pub exposure: Option<f64>,
    /// `render.tone_map` (`--tone-map`): `none` (default), `aces` or `neutral`.
    pub tone_map: Option<ToneMapDesc>,
    /// The path tracer's environment: `studio` (the built-in one, the default) or the name of an
    /// `.hdr`/`.exr` file given to [`ModelFile::add_environment`] (`--environment FILE`).
    pub environment: Option<String>,
    /// Camera rays that escape see the environment (model-viewer's `skybox-image`); default
    /// false: they see the background.
    pub environment_visible: bool,
    /// Turns the model: roll, pitch, yaw in degrees (model-viewer's `orientation`; see
    /// `StudioOptions::orientation`).
    pub orientation: Option<[f64; 3]>,
    /// Scales the model along x, y, z (model-viewer's `scale`).
    pub scale: Option<[f64; 3]>,
    /// Pose the model by this glTF animation (`--animation`): its name or index.
    pub animation: Option<AnimationKey>,
    /// With `animation`: the time in it, seconds (`--animation-time`, default 0); before its
    /// start or past its end the first or last pose is held.
    pub animation_time: Option<f64>,
}

/// A glTF model read into memory, with the name its studio scene's `mesh` object uses.
#[wasm_bindgen]
pub struct ModelFile {
    model: Arc<Model>,
    file: String,
    /// The studio's files by name: environment images ([`ModelFile::add_environment`]) and
    /// texture images ([`ModelFile::add_file`]).
    files: MemoryResolver,
}

impl ModelFile {
    /// Imports the glTF file `bytes` called `file` (`.gltf` or `.glb`); its other files come
    /// from `assets`, by their paths relative to it. The error is the text the CLI prints.
    pub fn import(bytes: &[u8], file: &str, assets: &MemoryResolver) -> Result<ModelFile, String> {
        ModelFile::import_with(bytes, file, assets, HashMap::new(), OtherImages::Decode)
    }

    /// As [`ModelFile::import`], with images the page has decoded already, by glTF image index;
    /// `other` says whether the rest are decoded here or left out.
    pub fn import_with(
        bytes: &[u8],
        file: &str,
        assets: &MemoryResolver,
        decoded: HashMap<usize, DecodedTexture>,
        other: OtherImages,
    ) -> Result<ModelFile, String> {
        let model =
            import_gltf_with(bytes, file, assets, decoded, other).map_err(|e| e.to_string())?;
        Ok(ModelFile {
            model: Arc::new(model),
            file: file.to_string(),
            files: MemoryResolver::new(),
        })
    }

    /// The file name the scene's `mesh` object names.
    pub fn file(&self) -> &str {
        &self.file
    }

    /// The model under its name, as `sahne_scene::build_with` takes it.
    pub fn models(&self) -> Models {
        Models::from([(self.file.clone(), self.model.clone())])
    }

    /// What the model offers: `variants` (names), `materials` (`index`, `key` to use in
    /// `material_colors`, `name`, `color`: the base colour factor as sRGB `#rrggbb`,
    /// `textured`), `parts` (`index`, `key`, `name`: its node's, the key for `part_materials`
    /// and the others; `material`: its glTF material index or null), `warnings`, `triangles`
    /// and `animations` (`name`: its name, or its index as text for one without; `duration`:
    /// seconds).
    pub fn info_value(&self) -> Value {
        let m = &self.model;
        let materials: Vec<Value> = m
            .materials
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let [r, g, b, _] = p.base_color;
                json!({
                    "index": i,
                    "key": format!("#{i}"),
                    "name": p.name,
                    "color": hex(r, g, b),
                    "textured": p.base_color_texture.is_some(),
                })
            })
            .collect();
        let parts: Vec<Value> = m
            .parts
            .iter()
            .enumerate()
            .map(|(i, p)| json!({ "index": i, "key": format!("#{i}"), "name": p.name, "material": p.material }))
            .collect();
        json!({
            "file": self.file,
            "variants": m.variants,
            "materials": materials,
            "parts": parts,
            "warnings": m.warnings,
            "triangles": m.triangle_count(),
            "animations": animations_info(m),
        })
    }

    /// The studio scene for `options`, with its `material_colors`: the same scene as
    /// `sahne render FILE` with the same options. Errors are the CLI's text.
    pub fn studio_desc(&self, o: &ModelOptions) -> Result<sahne_scene::SceneDesc, String> {
        let model = self.posed(o)?;
        self.studio_desc_of(&model, o)
    }

    /// The model as `o` poses it (by `animation` at `animation_time`; itself without them).
    fn posed(&self, o: &ModelOptions) -> Result<Arc<Model>, String> {
        posed(&self.model, &self.file, o.animation.as_ref(), o.animation_time)
    }

    /// The studio scene of `model` (this file's model, posed) for `o`.
    fn studio_desc_of(
        &self,
        model: &Model,
        o: &ModelOptions,
    ) -> Result<sahne_scene::SceneDesc, String> {
        let defaults = StudioOptions::default();
        let environment = match (o.environment.as_deref(), o.environment_visible) {
            (None | Some("studio"), false) => None,
            (None | Some("studio"), true) => Some(EnvironmentDesc {
                kind: Some(EnvironmentType::Studio),
                ..EnvironmentDesc::default()
            }),
            (Some(file), visible) => Some(EnvironmentDesc {
                file: Some(file.to_string()),
                visible,
                ..EnvironmentDesc::default()
            }),
        };
        let options = StudioOptions {
            width: o.width.unwrap_or(defaults.width),
            height: o.height,
            samples: o.samples.unwrap_or(defaults.samples),
            orbit: o.orbit,
            zoom: o.zoom.unwrap_or(1.0),
            background: o.background.map(|c| c.0),
            variant: o.variant.clone(),
            integrator: o.integrator.unwrap_or(defaults.integrator),
            environment,
            orientation: o.orientation,
            scale: o.scale,
            ..defaults
        };
        let mut desc = studio(model, &self.file, &options)?.desc;
        // as the CLI's --exposure and --tone-map replace the studio's [render] keys
        if let Some(e) = o.exposure {
            desc.render.exposure = e;
        }
        if let Some(t) = o.tone_map {
            desc.render.tone_map = t;
        }
        if let Some(sahne_scene::desc::ObjectDesc::Mesh(mesh)) = desc.objects.first_mut() {
            mesh.material_colors = o.material_colors.clone();
            mesh.part_materials = o.part_materials.clone();
            mesh.part_emission = o.part_emission.clone();
            mesh.hidden_parts = o.hidden_parts.clone();
            mesh.material_textures = o.material_textures.clone();
        }
        Ok(desc)
    }

    /// As [`ModelFile::studio_desc`], from the options as JSON text, as JSON text.
    pub fn studio_json(&self, options: &str) -> Result<String, String> {
        let desc = self.studio_desc(&parse_options(options)?)?;
        serde_json::to_string(&desc).map_err(|e| format!("cannot write the studio scene: {e}"))
    }

    /// A renderer of the studio for `options` (JSON text), built from the description itself:
    /// the very scene the CLI builds (a trip through JSON text may move a float by one unit in
    /// the last place).
    pub fn studio_renderer(&self, options: &str) -> Result<Renderer, String> {
        let o = parse_options(options)?;
        // posed once: the studio and the scene it builds share the posed model
        let model = self.posed(&o)?;
        let desc = self.studio_desc_of(&model, &o)?;
        // the studio's first object is the model: where it is placed, and which parts with
        // which materials (a key it lacks fails the build below)
        let (to_world, choice) = match desc.objects.first() {
            Some(sahne_scene::desc::ObjectDesc::Mesh(m)) => (
                sahne_scene::transform_of(m.transform.as_deref()),
                sahne_scene::PartChoice::of(&model, m),
            ),
            _ => (sahne_core::math::Transform::IDENTITY, Default::default()),
        };
        let models = Models::from([(self.file.clone(), model.clone())]);
        let mut r = Renderer::from_desc_with(desc, &self.files, &self.file, &models, o.preview)?;
        let variant = o.variant.as_deref().and_then(|v| model.variant_index(v));
        let looks = crate::pick::PartLooks { variant, choice, to_world };
        r.parts = Some(crate::pick::PartMap::new(model.clone(), &r.scene, 0, looks));
        Ok(r)
    }
}

fn parse_options(options: &str) -> Result<ModelOptions, String> {
    if options.trim().is_empty() {
        return Ok(ModelOptions::default());
    }
    serde_json::from_str(options).map_err(|e| format!("viewer options: {e}"))
}

/// The images of a JS `Map` from image index to `{ width, height, data, alpha }`.
fn decoded_from_js(images: &JsValue) -> Result<HashMap<usize, DecodedTexture>, String> {
    let mut out = HashMap::new();
    let Some(map) = images.dyn_ref::<Map>() else { return Ok(out) };
    let get = |v: &JsValue, k: &str| Reflect::get(v, &JsValue::from_str(k)).unwrap_or_default();
    for entry in map.entries().into_iter().flatten() {
        let pair: Array = entry.unchecked_into();
        let (key, value) = (pair.get(0), pair.get(1));
        let index = key.as_f64().filter(|i| *i >= 0.0 && i.fract() == 0.0);
        let (w, h) = (get(&value, "width").as_f64(), get(&value, "height").as_f64());
        let data = get(&value, "data").dyn_into::<Uint8ClampedArray>().ok();
        match (index, w, h, data) {
            (Some(i), Some(w), Some(h), Some(d)) if d.length() as f64 == 4.0 * w * h => {
                let alpha = get(&value, "alpha").is_truthy();
                out.insert(i as usize, texture_from_rgba8(w as u32, h as u32, &d.to_vec(), alpha));
            }
            _ => return Err("images: expected index -> { width, height, data (RGBA) }".into()),
        }
    }
    Ok(out)
}

/// A linear colour as sRGB `#rrggbb`, as the CLI's PNG encodes it.
fn hex(r: f32, g: f32, b: f32) -> String {
    let c = sahne_core::math::Rgb::new(r, g, b).to_srgb8();
    format!("#{:02x}{:02x}{:02x}", c[0], c[1], c[2])
}

#[wasm_bindgen]
impl ModelFile {
    /// Imports a glTF model: `bytes` (a `Uint8Array`) of the file called `file`, and `assets`
    /// (a `Map` or object from paths relative to it to bytes: its `.bin` and image files).
    /// `images` (optional) is a `Map` from glTF image index to `{ width, height, data, alpha }`
    /// (`ImageData`-like: 8-bit RGBA rows from the top, not premultiplied; `alpha`: the file
    /// has an alpha channel) for images the page has decoded; the others are decoded here,
    /// unless `untextured` is true: then no image is used, and the materials keep their factors
    /// (a quick import for a first preview). Throws an `Error` whose message is the CLI's text.
    #[wasm_bindgen(constructor)]
    pub fn new(
        bytes: &[u8],
        file: &str,
        assets: JsValue,
        images: JsValue,
        untextured: Option<bool>,
    ) -> Result<ModelFile, JsError> {
        let files = crate::assets::from_js(&assets).map_err(|e| JsError::new(&e))?;
        let (decoded, other) = if untextured == Some(true) {
            (HashMap::new(), OtherImages::Skip)
        } else {
            (decoded_from_js(&images).map_err(|e| JsError::new(&e))?, OtherImages::Decode)
        };
        ModelFile::import_with(bytes, file, &files, decoded, other).map_err(|e| JsError::new(&e))
    }

    /// Adds an environment image (`bytes` of a Radiance `.hdr` or OpenEXR `.exr` file) under
    /// `name`, for the `environment` option to name. It is decoded when a renderer is built:
    /// a malformed file is that call's error.
    #[wasm_bindgen(js_name = addEnvironment)]
    pub fn add_environment(&mut self, name: &str, bytes: &[u8]) {
        self.files.insert(name, bytes.to_vec());
    }

    /// Adds a file (an image for `material_textures`) under `name`; it is decoded when a
    /// renderer is built: a malformed file is that call's error, naming its key.
    #[wasm_bindgen(js_name = addFile)]
    pub fn add_file(&mut self, name: &str, bytes: &[u8]) {
        self.files.insert(name, bytes.to_vec());
    }

    /// Whether an environment image called `name` was added.
    #[wasm_bindgen(js_name = hasEnvironment)]
    pub fn has_environment(&self, name: &str) -> bool {
        sahne_io::AssetResolver::load(&self.files, name).is_ok()
    }

    /// See [`ModelFile::info_value`]: JSON text.
    pub fn info(&self) -> String {
        self.info_value().to_string()
    }

    /// The studio scene (JSON text of the scene description) for `options`, JSON text with any
    /// of `width`, `height`, `samples`, `orbit`, `zoom`, `background`, `variant`,
    /// `material_colors`, `animation` (a name or index) and `animation_time` (seconds), and
    /// `preview`, which only `renderer` heeds. Throws the CLI's message
    /// (an unknown variant, say).
    pub fn studio(&self, options: &str) -> Result<String, JsError> {
        self.studio_json(options).map_err(|e| JsError::new(&e))
    }

    /// A `Renderer` of the studio for `options` (as `studio`), ready for `renderTile`; the
    /// model is not read again. Throws the CLI's message.
    pub fn renderer(&self, options: &str) -> Result<Renderer, JsError> {
        self.studio_renderer(options).map_err(|e| JsError::new(&e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A glTF with one triangle and two variants that map material #0 (`body`, red) to #1
    /// (`body`, blue): names need not be unique.
    fn tiny() -> (Vec<u8>, MemoryResolver) {
        let mut bin = Vec::new();
        for v in [0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
            bin.extend_from_slice(&v.to_le_bytes());
        }
        for i in [0u16, 1, 2, 0] {
            bin.extend_from_slice(&i.to_le_bytes());
        }
        let pbr = |c: [f32; 4]| json!({ "name": "body", "pbrMetallicRoughness": { "baseColorFactor": c } });
        let doc = json!({
            "asset": { "version": "2.0" },
            "extensionsUsed": ["KHR_materials_variants"],
            "extensions": { "KHR_materials_variants": { "variants": [{ "name": "red" }, { "name": "blue" }] } },
            "scene": 0,
            "scenes": [{ "nodes": [0] }],
            "nodes": [{ "mesh": 0 }],
            "meshes": [{ "primitives": [{
                "attributes": { "POSITION": 0 }, "indices": 1, "material": 0,
                "extensions": { "KHR_materials_variants": { "mappings": [
                    { "material": 0, "variants": [0] }, { "material": 1, "variants": [1] }
                ] } }
            }] }],
            "materials": [pbr([1.0, 0.0, 0.0, 1.0]), pbr([0.0, 0.0, 1.0, 1.0])],
            "buffers": [{ "uri": "parts/tri.bin", "byteLength": 44 }],
            "bufferViews": [
                { "buffer": 0, "byteOffset": 0, "byteLength": 36 },
                { "buffer": 0, "byteOffset": 36, "byteLength": 6 }
            ],
            "accessors": [
                { "bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                  "min": [0, 0, 0], "max": [1, 1, 0] },
                { "bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR" }
            ]
        });
        let mut assets = MemoryResolver::new();
        assets.insert("parts/tri.bin", bin);
        (serde_json::to_vec(&doc).unwrap(), assets)
    }

    fn import() -> ModelFile {
        let (bytes, assets) = tiny();
        ModelFile::import(&bytes, "tri.gltf", &assets).unwrap()
    }

    #[test]
    fn a_model_offers_its_variants_and_materials_with_their_colours() {
        let info = import().info_value();
        assert_eq!(info["variants"], json!(["red", "blue"]));
        assert_eq!(info["triangles"], 1);
        let m = &info["materials"];
        assert_eq!(
            m[0],
            json!({ "index": 0, "key": "#0", "name": "body", "color": "#ff0000", "textured": false })
        );
        assert_eq!(m[1]["color"], "#0000ff");
        assert_eq!(info["warnings"], json!([]));
    }

    #[test]
    fn the_studio_is_the_clis_studio_and_its_json_parses_as_a_scene() {
        let model = import();
        let o = ModelOptions { width: Some(64), ..Default::default() };
        let desc = model.studio_desc(&o).unwrap();
        let cli =
            studio(&model.model, "tri.gltf", &StudioOptions { width: 64, ..Default::default() })
                .unwrap()
                .desc;
        assert_eq!(desc, cli);
        assert_eq!((desc.render.width, desc.render.height, desc.render.samples), (64, 48, 4));
        let text = model
            .studio_json(r##"{ "width": 64, "material_colors": { "body": "#808080" } }"##)
            .unwrap();
        let parsed = sahne_scene::parse(&text, sahne_scene::Format::Json, "tri.gltf").unwrap();
        assert_eq!(parsed.objects.len(), cli.objects.len());
        let sahne_scene::desc::ObjectDesc::Mesh(m) = &parsed.objects[0] else {
            panic!("{parsed:?}")
        };
        assert_eq!((m.file.as_str(), m.material_colors.len()), ("tri.gltf", 1));
    }

    #[test]
    fn variants_and_colours_reach_the_built_scene() {
        let model = import();
        let colour_of = |options: &str| {
            let text = model.studio_json(options).unwrap();
            let desc = sahne_scene::parse(&text, sahne_scene::Format::Json, "tri.gltf").unwrap();
            let built =
                sahne_scene::build_with(desc, &MemoryResolver::new(), "tri.gltf", &model.models())
                    .unwrap();
            let s = &built.scene;
            let triangle = (0..s.primitive_count() as u32).find(|&p| s.primitive(p).object == 0);
            match &s.whitted_material_of(triangle.unwrap()).color {
                sahne_core::texture::Texture::Constant(c) => *c,
                other => panic!("{other:?}"),
            }
        };
        assert_eq!(colour_of("{}").r, 1.0);
        assert_eq!(colour_of(r#"{ "variant": "blue" }"#).b, 1.0);
        let green = colour_of(r##"{ "variant": "blue", "material_colors": { "#1": "#00ff00" } }"##);
        assert_eq!((green.r, green.g, green.b), (0.0, 1.0, 0.0));
    }

    #[test]
    fn a_renderer_of_the_studio_shows_the_model_in_its_variant_colour() {
        let model = import();
        let render = |options: &str| {
            let mut r = model.studio_renderer(options).unwrap();
            let hits =
                (0..16 * 12).filter(|i| r.pick((i % 16) as f32 + 0.5, (i / 16) as f32 + 0.5) == 0);
            assert!(hits.count() > 10, "the model fills part of the frame");
            let sums = r.render_tile_sums(16, 12, 1, 0, 0, 16, 12, 0, 1).unwrap();
            let stride = r.sum_stride() as usize;
            sums.chunks_exact(stride).map(|px| crate::pixels::mean(px, 1)).collect::<Vec<_>>()
        };
        let red = render(r#"{ "width": 16, "height": 12 }"#);
        let blue = render(r#"{ "width": 16, "height": 12, "variant": "blue" }"#);
        let redder = red.iter().zip(&blue).filter(|(r, b)| r.r > b.r + 0.05).count();
        let bluer = red.iter().zip(&blue).filter(|(r, b)| b.b > r.b + 0.05).count();
        assert!(redder > 10 && bluer > 10, "{redder} {bluer}");
    }

    #[test]
    fn products_path_trace_and_take_the_clis_exposure_tone_map_and_environment() {
        let model = import();
        let r = model.studio_renderer(r#"{ "width": 16, "height": 12 }"#).unwrap();
        assert_eq!(r.integrator_name(), "path", "the studio path traces by default");
        assert_eq!((r.exposure(), r.tone_map().as_str()), (0.0, "none"));
        let o = r#"{ "width": 16, "height": 12, "exposure": 1.5, "tone_map": "neutral", "integrator": "whitted" }"#;
        let r = model.studio_renderer(o).unwrap();
        assert_eq!((r.integrator_name().as_str(), r.exposure()), ("whitted", 1.5));
        assert_eq!(r.tone_map(), "neutral");
        // the desc is the CLI's with --exposure and --tone-map
        let desc = model.studio_desc(&parse_options(o).unwrap()).unwrap();
        assert_eq!((desc.render.exposure, desc.render.tone_map), (1.5, ToneMapDesc::Neutral));
        // a visible studio is seen by camera rays: the corners change from the background
        let plain = r#"{ "width": 16, "height": 12, "background": [0, 0, 0] }"#;
        let sky = r#"{ "width": 16, "height": 12, "background": [0, 0, 0], "environment_visible": true }"#;
        let corner = |o: &str| {
            let mut r = model.studio_renderer(o).unwrap();
            crate::pixels::mean(&r.render_tile_sums(16, 12, 1, 0, 0, 1, 1, 0, 1).unwrap(), 1)
        };
        assert_eq!(corner(plain), sahne_core::math::Rgb::BLACK);
        assert!(corner(sky).max_channel() > 0.0, "{:?}", corner(sky));
        // a named environment file must have been added: else the CLI's missing-file error
        let missing = r#"{ "width": 16, "height": 12, "environment": "sky.hdr" }"#;
        assert!(model.studio_renderer(missing).err().unwrap().contains("sky.hdr"));
        let mut with = import();
        with.add_environment("sky.hdr", b"not an hdr".to_vec().as_slice());
        assert!(with.has_environment("sky.hdr") && !with.has_environment("other.hdr"));
        assert!(with.studio_renderer(missing).err().unwrap().contains("sky.hdr"));
    }

    #[test]
    fn errors_are_the_clis_text() {
        let model = import();
        let e = model.studio_json(r#"{ "variant": "green" }"#).unwrap_err();
        assert_eq!(e, "tri.gltf: no variant `green`; the file's variants are `red`, `blue`");
        assert!(model.studio_json(r#"{ "colour": 1 }"#).unwrap_err().contains("unknown field"));
        let (bytes, _) = tiny();
        let e = ModelFile::import(&bytes, "tri.gltf", &MemoryResolver::new()).err().unwrap();
        assert!(e.starts_with("`tri.gltf`: buffers[0] (`parts/tri.bin`): "), "{e}");
        let e = ModelFile::import(&bytes[..40], "cut.glb", &MemoryResolver::new()).err().unwrap();
        assert!(e.starts_with("`cut.glb`: not a valid glTF file"), "{e}");
    }
}

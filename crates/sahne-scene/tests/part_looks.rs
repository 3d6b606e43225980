//! The part by part keys of glTF `mesh` objects (`part_materials`, `part_emission`,
//! `hidden_parts`, `material_textures`): each changes only the parts or materials it names,
//! and every wrong key, colour or file is reported where it is.

use sahne_core::film::Image;
use sahne_core::material::{Material, PbrMaterial};
use sahne_core::math::Rgb;
use sahne_core::texture::Texture;
use sahne_io::MemoryResolver;
use sahne_scene::{load, Format};
use serde_json::json;

/// Two nodes, `left` and `right`, each placing one triangle of its own mesh: `left` shows
/// material #0 `paint` (white), `right` #1 `trim` (grey, glowing red). A 2x2 green PNG is
/// beside it as `green.png`.
fn two_nodes() -> MemoryResolver {
    let mut bin = Vec::new();
    for v in [0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        bin.extend_from_slice(&v.to_le_bytes());
    }
    for i in [0u16, 1, 2, 0] {
        bin.extend_from_slice(&i.to_le_bytes());
    }
    let mesh = |m: u32| json!({ "primitives": [{ "attributes": { "POSITION": 0 }, "indices": 1, "material": m }] });
    let doc = json!({
        "asset": { "version": "2.0" },
        "scene": 0,
        "scenes": [{ "nodes": [0, 1] }],
        "nodes": [
            { "name": "left", "mesh": 0 },
            { "name": "right", "mesh": 1, "translation": [2, 0, 0] }
        ],
        "meshes": [mesh(0), mesh(1)],
        "materials": [
            { "name": "paint", "pbrMetallicRoughness": { "baseColorFactor": [1, 1, 1, 1] } },
            { "name": "trim", "emissiveFactor": [1, 0, 0],
              "pbrMetallicRoughness": { "baseColorFactor": [0.5, 0.5, 0.5, 1] } }
        ],
        "buffers": [{ "uri": "tri.bin", "byteLength": 44 }],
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
    assets.insert("two.gltf", serde_json::to_vec(&doc).unwrap());
    assets.insert("tri.bin", bin);
    let green = Image::from_pixels(2, 2, vec![Rgb::new(0.0, 1.0, 0.0); 4]);
    assets.insert("green.png", sahne_io::encode_png(&green).unwrap());
    assets.insert("broken.png", b"not a png".to_vec());
    assets
}

fn scene(file: &str, keys: &str) -> String {
    format!(
        "version = 1\n[camera]\nposition = [1, 0.3, 5]\nlook_at = [1, 0.3, 0]\n\
         [[objects]]\ntype = \"mesh\"\nfile = \"{file}\"\n{keys}\n"
    )
}

/// Each triangle's material, left to right (by the x of its first corner).
fn materials(keys: &str) -> Vec<PbrMaterial> {
    let built = load(&scene("two.gltf", keys), Format::Toml, "s.toml", &two_nodes()).unwrap();
    let s = &built.scene;
    let mut prims: Vec<u32> = (0..s.primitive_count() as u32).collect();
    let x = |p: u32| match &s.primitive(p).shape {
        sahne_core::shape::Shape::Triangle(t) => t.p[0].x,
        _ => panic!("triangles only"),
    };
    prims.sort_by(|a, b| x(*a).total_cmp(&x(*b)));
    prims
        .into_iter()
        .map(|p| match s.material_of(p) {
            Material::Pbr(m) => (**m).clone(),
            other => panic!("a glTF material, found {other:?}"),
        })
        .collect()
}

fn base(m: &PbrMaterial) -> Rgb {
    match &m.base_color {
        Texture::Constant(c) => *c,
        other => panic!("a constant colour, found {other:?}"),
    }
}

fn error(keys: &str) -> String {
    error_in("two.gltf", keys)
}

fn error_in(file: &str, keys: &str) -> String {
    load(&scene(file, keys), Format::Toml, "s.toml", &two_nodes()).unwrap_err().to_string()
}

#[test]
fn without_the_keys_each_part_shows_its_own_material() {
    let m = materials("");
    assert_eq!(m.iter().map(base).collect::<Vec<_>>(), [Rgb::WHITE, Rgb::splat(0.5)]);
    assert_eq!((m[0].emission, m[1].emission), (Rgb::BLACK, Rgb::new(1.0, 0.0, 0.0)));
}

#[test]
fn a_part_material_puts_another_material_on_that_part_only() {
    let m = materials("part_materials = { right = \"paint\" }");
    assert_eq!(m.iter().map(base).collect::<Vec<_>>(), [Rgb::WHITE, Rgb::WHITE]);
    let m = materials("part_materials = { \"#0\" = \"#1\" }");
    assert_eq!(m.iter().map(base).collect::<Vec<_>>(), [Rgb::splat(0.5), Rgb::splat(0.5)]);
}

#[test]
fn a_part_emission_changes_that_part_and_not_the_others_of_its_material() {
    let m = materials("part_emission = { left = [0, 2, 0] }");
    assert_eq!((m[0].emission, m[1].emission), (Rgb::new(0.0, 2.0, 0.0), Rgb::new(1.0, 0.0, 0.0)));
    // two parts of one material, one of them glowing: two materials
    let m = materials(
        "part_materials = { right = \"paint\" }\npart_emission = { right = \"#ffffff\" }",
    );
    assert_eq!((m[0].emission, m[1].emission), (Rgb::BLACK, Rgb::WHITE));
    assert_eq!(base(&m[1]), Rgb::WHITE);
    // a glowing part turned off
    let m = materials("part_emission = { right = [0, 0, 0] }");
    assert_eq!(m[1].emission, Rgb::BLACK);
}

#[test]
fn a_hidden_part_leaves_the_scene() {
    assert_eq!(materials("").len(), 2);
    let m = materials("hidden_parts = [\"left\"]");
    assert_eq!((m.len(), base(&m[0])), (1, Rgb::splat(0.5)));
    assert!(materials("hidden_parts = [\"left\", \"#1\"]").is_empty());
}

#[test]
fn a_material_texture_replaces_that_slot_of_that_material() {
    let m = materials("material_textures = { trim = { base_color = \"green.png\" } }");
    assert_eq!(base(&m[0]), Rgb::WHITE);
    match &m[1].base_color {
        Texture::MappedImage { image, .. } => {
            let c = image.get(0, 0);
            assert!(c.g > 0.99 && c.r < 0.01 && c.b < 0.01, "green: {c:?}");
        }
        other => panic!("an image, found {other:?}"),
    }
    // the factor stays: grey times the texture
    assert_eq!(m[1].base_color_factor, Rgb::splat(0.5));
    assert!(m[1].alpha_texture.is_some());
    let m = materials("material_textures = { trim = { emissive = \"green.png\" } }");
    assert!(m[1].emission_texture.is_some() && m[0].emission_texture.is_none());
    assert_eq!(m[1].emission, Rgb::new(1.0, 0.0, 0.0));
    let m = materials("material_textures = { paint = { metallic_roughness = \"green.png\", normal = \"green.png\" } }");
    assert!(m[0].metallic_texture.is_some() && m[0].roughness_texture.is_some());
    assert!(m[0].normal_texture.is_some() && m[1].normal_texture.is_none());
}

#[test]
fn every_wrong_key_is_reported_where_it_is() {
    let e = error("part_materials = { middle = \"paint\" }");
    assert!(
        e.contains("objects[0].part_materials.middle: the file has no part `middle`; its parts are `left`, `right` (or `#0` to `#1`)"),
        "{e}"
    );
    let e = error("part_materials = { left = \"gold\" }");
    assert!(e.contains("objects[0].part_materials.left: the file has no material `gold`"), "{e}");
    let e = error("part_emission = { \"#2\" = [1, 1, 1] }");
    assert!(e.contains("objects[0].part_emission.#2: the file has no part `#2`"), "{e}");
    let e = error("part_emission = { left = [1, -1, 1] }");
    assert!(e.contains("part_emission.left: colour components must be >= 0"), "{e}");
    let e = error("hidden_parts = [\"left\", \"\"]");
    assert!(e.contains("objects[0].hidden_parts[1]: a part key must be a name or `#index`"), "{e}");
    let e = error("material_textures = { trim = { albedo = \"green.png\" } }");
    assert!(
        e.contains("s.toml:8:41: objects[0].material_textures.trim.albedo: no texture slot `albedo`; the slots are base_color, emissive, metallic_roughness, normal"),
        "{e}"
    );
    let e = error("material_textures = { trim = { base_color = \"nowhere.png\" } }");
    assert!(
        e.contains("objects[0].material_textures.trim.base_color:") && e.contains("nowhere.png"),
        "{e}"
    );
    let e = error("material_textures = { trim = { emissive = \"broken.png\" } }");
    assert!(
        e.contains("objects[0].material_textures.trim.emissive:") && e.contains("broken.png"),
        "{e}"
    );
    let e = error("material = { color = [1, 0, 0] }\npart_materials = { left = \"trim\" }");
    assert!(
        e.contains("objects[0].part_materials: has no effect: `material` replaces every material"),
        "{e}"
    );
    let e = error_in("box.obj", "hidden_parts = [\"left\"]");
    assert!(
        e.contains("objects[0].hidden_parts: parts and their materials exist only for glTF files"),
        "{e}"
    );
    // every problem of the object at once, each with its line
    let e = error("part_materials = { middle = \"paint\" }\nhidden_parts = [\"top\"]");
    assert!(e.contains("part_materials.middle") && e.contains("hidden_parts[0]"), "{e}");
}

#[test]
fn the_keys_survive_a_json_round_trip() {
    let keys = "part_materials = { left = \"trim\" }\npart_emission = { right = [0, 1, 0] }\n\
                hidden_parts = [\"#1\"]\nmaterial_textures = { paint = { emissive = \"green.png\" } }";
    let desc = sahne_scene::parse(&scene("two.gltf", keys), Format::Toml, "s.toml").unwrap();
    let json = serde_json::to_string(&desc).unwrap();
    assert!(
        json.contains("\"material_textures\":{\"paint\":{\"emissive\":\"green.png\"}}"),
        "{json}"
    );
    assert_eq!(sahne_scene::parse(&json, Format::Json, "s.json").unwrap(), desc);
}

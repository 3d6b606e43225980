//! `material_colors` on glTF `mesh` objects: the named (or numbered) materials get the given
//! base colour, the others keep theirs, and every wrong key or colour is reported where it is.

use sahne_core::math::Rgb;
use sahne_core::texture::Texture;
use sahne_io::MemoryResolver;
use sahne_scene::{load, Format};
use serde_json::json;

/// Two triangles, each its own primitive: material #0 `paint` (white) and #1 `trim` (grey).
fn two_parts() -> MemoryResolver {
    let mut bin = Vec::new();
    for v in [0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        bin.extend_from_slice(&v.to_le_bytes());
    }
    for i in [0u16, 1, 2, 0] {
        bin.extend_from_slice(&i.to_le_bytes());
    }
    let primitive =
        |m: u32| json!({ "attributes": { "POSITION": 0 }, "indices": 1, "material": m });
    let doc = json!({
        "asset": { "version": "2.0" },
        "scene": 0,
        "scenes": [{ "nodes": [0] }],
        "nodes": [{ "mesh": 0 }],
        "meshes": [{ "primitives": [primitive(0), primitive(1)] }],
        "materials": [
            { "name": "paint", "pbrMetallicRoughness": { "baseColorFactor": [1, 1, 1, 1] } },
            { "name": "trim", "pbrMetallicRoughness": { "baseColorFactor": [0.5, 0.5, 0.5, 1] } }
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
    assets.insert("tri.gltf", serde_json::to_vec(&doc).unwrap());
    assets.insert("tri.bin", bin);
    assets
}

fn scene(mesh: &str) -> String {
    format!(
        "version = 1\n[camera]\nposition = [0.3, 0.3, 3]\nlook_at = [0.3, 0.3, 0]\n\
         [[objects]]\ntype = \"mesh\"\nfile = \"{mesh}\"\n"
    )
}

/// The constant base colour of each primitive's material, in primitive order of the file.
fn colours(text: &str) -> Vec<Rgb> {
    let built = load(text, Format::Toml, "s.toml", &two_parts()).unwrap();
    let scene = &built.scene;
    let mut out: Vec<(u32, Rgb)> = (0..scene.primitive_count() as u32)
        .map(|p| match &scene.whitted_material_of(p).color {
            Texture::Constant(c) => (p, *c),
            other => panic!("a constant colour, found {other:?}"),
        })
        .collect();
    out.sort_by(|a, b| a.1.r.total_cmp(&b.1.r).then(a.1.b.total_cmp(&b.1.b)));
    out.into_iter().map(|(_, c)| c).collect()
}

fn error(text: &str) -> String {
    load(text, Format::Toml, "s.toml", &two_parts()).unwrap_err().to_string()
}

#[test]
fn a_material_colour_replaces_the_base_colour_of_that_material_only() {
    let plain = colours(&scene("tri.gltf"));
    assert_eq!(plain, [Rgb::splat(0.5), Rgb::WHITE]);
    let red = colours(&(scene("tri.gltf") + "material_colors = { paint = [1, 0, 0] }\n"));
    assert_eq!(red, [Rgb::splat(0.5), Rgb::new(1.0, 0.0, 0.0)]);
}

#[test]
fn materials_are_named_by_index_too_and_hex_colours_are_srgb() {
    let text =
        scene("tri.gltf") + "material_colors = { \"#1\" = \"#000000\", paint = \"#ffffff\" }\n";
    assert_eq!(colours(&text), [Rgb::splat(0.0), Rgb::WHITE]);
    let text = scene("tri.gltf") + "material_colors = { \"#0\" = \"#808080\" }\n";
    let c = colours(&text);
    // sRGB 0x80 is linear 0.2159
    assert!(c.iter().any(|c| (c.r - 0.2159).abs() < 1e-3), "{c:?}");
}

#[test]
fn an_unknown_material_lists_the_files_materials() {
    let e = error(&(scene("tri.gltf") + "material_colors = { seat = [1, 0, 0] }\n"));
    assert_eq!(
        e,
        "s.toml:objects[0].material_colors.seat: the file has no material `seat`; its materials \
         are #0 (`paint`), #1 (`trim`)"
    );
    let e = error(&(scene("tri.gltf") + "material_colors = { \"#2\" = [1, 0, 0] }\n"));
    assert!(e.contains("objects[0].material_colors.#2: the file has no material `#2`"), "{e}");
}

#[test]
fn bad_keys_and_colours_are_located_and_obj_files_refuse_them() {
    let e = error(&(scene("tri.gltf") + "material_colors = { \"#x\" = [1, 0, 0] }\n"));
    assert!(e.starts_with("s.toml:8:"), "located: {e}");
    assert!(e.contains("`#x`: `#` must be followed by a material index"), "{e}");
    let e = error(&(scene("tri.gltf") + "material_colors = { paint = [1, -1, 0] }\n"));
    assert!(e.contains("material_colors.paint: colour components must be >= 0"), "{e}");
    let e = error(&(scene("box.obj") + "material_colors = { paint = [1, 0, 0] }\n"));
    assert!(e.contains("material colours exist only for glTF files"), "{e}");
    let e = error(
        &(scene("tri.gltf")
            + "material = { color = [1, 0, 0] }\nmaterial_colors = { paint = [1, 0, 0] }\n"),
    );
    assert!(e.contains("has no effect"), "{e}");
}

#[test]
fn material_colours_survive_a_json_round_trip() {
    let text = scene("tri.gltf") + "material_colors = { paint = [1, 0, 0] }\n";
    let desc = sahne_scene::parse(&text, Format::Toml, "s.toml").unwrap();
    let json = serde_json::to_string(&desc).unwrap();
    assert!(json.contains("\"material_colors\":{\"paint\":[1.0,0.0,0.0]}"), "{json}");
    assert_eq!(sahne_scene::parse(&json, Format::Json, "s.json").unwrap(), desc);
}

//! glTF's material extensions, each read from a small file written here (JSON with base64
//! `data:` buffers and images), with known values landing in the core's physically based
//! material; and the TANGENT attribute.

use sahne_core::material::TextureChannel;
use sahne_core::math::Affine2;
use sahne_core::texture::{TextureSlot, Wrap};
use sahne_io::gltf::{import_gltf, pbr_material, texture_transform_map, Model};
use sahne_io::MemoryResolver;
use serde_json::{json, Value};

use sahne_testkit::models::base64;

/// A 1x1 RGBA PNG as a `data:` URI.
fn png(rgba: [u8; 4]) -> String {
    use image::ImageEncoder;
    let mut out = Vec::new();
    image::codecs::png::PngEncoder::new(&mut out)
        .write_image(&rgba, 1, 1, image::ExtendedColorType::Rgba8)
        .unwrap();
    format!("data:image/png;base64,{}", base64(&out))
}

/// How many images (and textures) the test files have: image k's red channel is `red(k)`.
const IMAGES: usize = 16;

fn red(k: usize) -> u8 {
    (16 * k + 7) as u8
}

/// One triangle in z = 0 with normals +z, texture coordinates and tangents (1, 0, 0, 1):
/// positions, normals, uvs, tangents, u16 indices.
fn buffer() -> Vec<u8> {
    let mut b = Vec::new();
    let floats: [&[f32]; 4] = [
        &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        &[0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
        &[0.0, 1.0, 1.0, 1.0, 0.0, 0.0],
        &[1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0],
    ];
    for f in floats.iter().flat_map(|a| a.iter()) {
        b.extend_from_slice(&f.to_le_bytes());
    }
    for i in [0u16, 1, 2, 0] {
        b.extend_from_slice(&i.to_le_bytes());
    }
    b
}

/// A file with one triangle of material 0 (`material`), `IMAGES` one-texel images (texture k
/// shows image k, clamped along s and mirrored along t) and the extensions it lists.
fn file(material: Value, used: &[&str], required: &[&str], normals: bool) -> Value {
    let b = buffer();
    let mut attributes = json!({ "POSITION": 0, "TEXCOORD_0": 2, "TANGENT": 3 });
    if normals {
        attributes["NORMAL"] = json!(1);
    }
    json!({
        "asset": { "version": "2.0" },
        "extensionsUsed": used,
        "extensionsRequired": required,
        "scene": 0,
        "scenes": [{ "nodes": [0] }],
        "nodes": [{ "mesh": 0, "scale": [-2, 1, 1] }],
        "meshes": [{ "primitives": [{ "attributes": attributes, "indices": 4, "material": 0 }] }],
        "materials": [material],
        "buffers": [{
            "uri": format!("data:application/octet-stream;base64,{}", base64(&b)),
            "byteLength": b.len()
        }],
        "bufferViews": [
            { "buffer": 0, "byteOffset": 0, "byteLength": 36 },
            { "buffer": 0, "byteOffset": 36, "byteLength": 36 },
            { "buffer": 0, "byteOffset": 72, "byteLength": 24 },
            { "buffer": 0, "byteOffset": 96, "byteLength": 48 },
            { "buffer": 0, "byteOffset": 144, "byteLength": 6 }
        ],
        "accessors": [
            { "bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
              "min": [0, 0, 0], "max": [1, 1, 0] },
            { "bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3" },
            { "bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2" },
            { "bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC4" },
            { "bufferView": 4, "componentType": 5123, "count": 3, "type": "SCALAR" }
        ],
        "samplers": [{ "wrapS": 33071, "wrapT": 33648 }],
        "images": (0..IMAGES).map(|k| json!({ "uri": png([red(k), 100, 200, 255]) })).collect::<Vec<_>>(),
        "textures": (0..IMAGES).map(|k| json!({ "source": k, "sampler": 0 })).collect::<Vec<_>>(),
    })
}

fn import(j: &Value) -> Result<Model, String> {
    let bytes = serde_json::to_vec(j).unwrap();
    import_gltf(&bytes, "ext.gltf", &MemoryResolver::default()).map_err(|e| e.to_string())
}

const ALL: &[&str] = &[
    "KHR_materials_anisotropy",
    "KHR_materials_clearcoat",
    "KHR_materials_emissive_strength",
    "KHR_materials_ior",
    "KHR_materials_iridescence",
    "KHR_materials_sheen",
    "KHR_materials_specular",
    "KHR_materials_transmission",
    "KHR_materials_volume",
    "KHR_texture_transform",
];

/// A material with every extension, each texture a different image.
fn everything() -> Value {
    let t = |k: usize| json!({ "index": k });
    json!({
        "name": "all",
        "pbrMetallicRoughness": {
            "baseColorFactor": [0.5, 0.6, 0.7, 0.8], "baseColorTexture": t(0),
            "metallicFactor": 0.3, "roughnessFactor": 0.4, "metallicRoughnessTexture": t(1)
        },
        "normalTexture": { "index": 2, "scale": 0.7, "extensions": {
            "KHR_texture_transform": { "offset": [0.1, 0.2], "rotation": 0.5, "scale": [2, 3] } } },
        "emissiveTexture": t(3),
        "emissiveFactor": [1.0, 0.5, 0.25],
        "extensions": {
            "KHR_materials_emissive_strength": { "emissiveStrength": 4.0 },
            "KHR_materials_sheen": { "sheenColorFactor": [0.9, 0.1, 0.2], "sheenColorTexture": t(4),
                "sheenRoughnessFactor": 0.35, "sheenRoughnessTexture": t(5) },
            "KHR_materials_clearcoat": { "clearcoatFactor": 0.8, "clearcoatTexture": t(6),
                "clearcoatRoughnessFactor": 0.15, "clearcoatRoughnessTexture": t(7),
                "clearcoatNormalTexture": { "index": 8, "scale": 0.5 } },
            "KHR_materials_specular": { "specularFactor": 0.6, "specularTexture": t(9),
                "specularColorFactor": [0.2, 0.4, 0.8], "specularColorTexture": t(10) },
            "KHR_materials_volume": { "thicknessFactor": 0.25, "thicknessTexture": t(11),
                "attenuationColor": [0.9, 0.5, 0.1], "attenuationDistance": 2.5 },
            "KHR_materials_iridescence": { "iridescenceFactor": 0.9, "iridescenceTexture": t(12),
                "iridescenceIor": 1.8, "iridescenceThicknessMinimum": 150.0,
                "iridescenceThicknessMaximum": 650.0, "iridescenceThicknessTexture": t(13) },
            "KHR_materials_anisotropy": { "anisotropyStrength": 0.55, "anisotropyRotation": 1.25,
                "anisotropyTexture": { "index": 14, "texCoord": 1, "extensions": {
                    "KHR_texture_transform": { "offset": [0.5, 0.0], "texCoord": 0 } } } },
            "KHR_materials_transmission": { "transmissionFactor": 0.45, "transmissionTexture": t(15) },
            "KHR_materials_ior": { "ior": 1.7 }
        }
    })
}

/// The image (by its red texel) a slot shows.
fn image_of(s: &TextureSlot) -> usize {
    let r = s.data.raw[0][0];
    (0..IMAGES).find(|&k| red(k) == r).unwrap_or_else(|| panic!("unknown image, red {r}"))
}

fn channel(c: &Option<TextureChannel>) -> (usize, u8) {
    let c = c.as_ref().expect("a texture");
    (image_of(&c.slot), c.channel)
}

#[test]
fn every_material_extension_lands_in_the_core_material_with_its_textures() {
    let model = import(&file(everything(), ALL, &[], true)).unwrap();
    assert!(model.warnings.is_empty(), "{:?}", model.warnings);
    assert_eq!(model.images.iter().flatten().count(), IMAGES, "every texture is decoded");
    let m = pbr_material(&model, &model.materials[0]);
    let rgb = |c: sahne_core::math::Rgb| [c.r, c.g, c.b];
    // the factors
    assert_eq!(rgb(m.base_color_factor), [0.5, 0.6, 0.7]);
    assert_eq!((m.alpha, m.metallic, m.roughness), (0.8, 0.3, 0.4));
    assert_eq!(rgb(m.emission), [4.0, 2.0, 1.0]);
    assert_eq!(rgb(m.sheen_color), [0.9, 0.1, 0.2]);
    assert_eq!(m.sheen_roughness, 0.35);
    assert_eq!((m.clearcoat, m.clearcoat_roughness), (0.8, 0.15));
    assert_eq!((m.specular, rgb(m.specular_color)), (0.6, [0.2, 0.4, 0.8]));
    assert_eq!((m.thickness, m.attenuation_distance), (0.25, 2.5));
    assert_eq!(rgb(m.attenuation_color), [0.9, 0.5, 0.1]);
    assert_eq!((m.iridescence, m.iridescence_ior), (0.9, 1.8));
    assert_eq!(m.iridescence_thickness, [150.0, 650.0]);
    assert_eq!((m.anisotropy, m.anisotropy_rotation), (0.55, 1.25));
    assert_eq!((m.transmission, m.ior), (0.45, 1.7));
    // each texture in its slot, data ones with the extension's channel
    assert_eq!(channel(&m.alpha_texture), (0, 3));
    assert_eq!(channel(&m.metallic_texture), (1, 2));
    assert_eq!(channel(&m.roughness_texture), (1, 1));
    let (normal, scale) = m.normal_texture.as_ref().unwrap();
    assert_eq!((image_of(normal), *scale), (2, 0.7));
    assert_eq!(image_of(m.emission_texture.as_ref().unwrap()), 3);
    assert_eq!(image_of(m.sheen_color_texture.as_ref().unwrap()), 4);
    assert_eq!(channel(&m.sheen_roughness_texture), (5, 3));
    assert_eq!(channel(&m.clearcoat_texture), (6, 0));
    assert_eq!(channel(&m.clearcoat_roughness_texture), (7, 1));
    let (coat, coat_scale) = m.clearcoat_normal_texture.as_ref().unwrap();
    assert_eq!((image_of(coat), *coat_scale), (8, 0.5));
    assert_eq!(channel(&m.specular_texture), (9, 3));
    assert_eq!(image_of(m.specular_color_texture.as_ref().unwrap()), 10);
    assert_eq!(model.materials[0].thickness_texture.unwrap().image, 11);
    assert_eq!(channel(&m.iridescence_texture), (12, 0));
    assert_eq!(channel(&m.iridescence_thickness_texture), (13, 1));
    assert_eq!(image_of(m.anisotropy_texture.as_ref().unwrap()), 14);
    assert_eq!(channel(&m.transmission_texture), (15, 0));
    // colour slots are read as sRGB-decoded colour, data slots as stored: the sheen colour
    // texel's green 100 is 0.127 in linear, the raw 100 / 255 = 0.39
    let sheen = m.sheen_color_texture.as_ref().unwrap();
    let c = sheen.data.color_at(&sheen.map, sahne_core::math::Vec2::splat(0.5));
    assert!((c.g - 0.1274).abs() < 2e-3, "{c:?}");
    // KHR_texture_transform on the normal texture and on an extension's texture (which also
    // overrides its texCoord), the sampler's wrap modes on all
    assert_eq!(normal.map.matrix, texture_transform_map([0.1, 0.2], 0.5, [2.0, 3.0]));
    assert_eq!(normal.map.wrap, [Wrap::Clamp, Wrap::Mirror]);
    let aniso = m.anisotropy_texture.as_ref().unwrap();
    assert_eq!(aniso.map.matrix, texture_transform_map([0.5, 0.0], 0.0, [1.0, 1.0]));
    assert_eq!(model.materials[0].anisotropy_texture.unwrap().tex_coord, 0);
    assert_eq!(m.sheen_color_texture.as_ref().unwrap().map.matrix, Affine2::IDENTITY);
    assert_eq!(m.sheen_color_texture.as_ref().unwrap().map.wrap, [Wrap::Clamp, Wrap::Mirror]);
}

#[test]
fn absent_extensions_keep_gltfs_defaults() {
    let model = import(&file(json!({}), &[], &[], true)).unwrap();
    let m = pbr_material(&model, &model.materials[0]);
    assert_eq!(m.sheen_color, sahne_core::math::Rgb::BLACK);
    assert_eq!((m.clearcoat, m.specular, m.iridescence, m.anisotropy), (0.0, 1.0, 0.0, 0.0));
    assert_eq!((m.iridescence_ior, m.iridescence_thickness), (1.3, [100.0, 400.0]));
    assert_eq!(m.attenuation_distance, f32::INFINITY);
    assert!(m.normal_texture.is_none() && m.anisotropy_texture.is_none());
    assert_eq!(model.images.iter().flatten().count(), 0, "no image is decoded for nothing");
}

#[test]
fn a_file_requiring_a_supported_extension_loads_and_an_unsupported_one_is_refused() {
    let sheen =
        json!({ "extensions": { "KHR_materials_sheen": { "sheenColorFactor": [1, 0, 0] } } });
    let req = ["KHR_materials_sheen"];
    let model = import(&file(sheen.clone(), &req, &req, true)).unwrap();
    assert_eq!(model.materials[0].sheen_color, [1.0, 0.0, 0.0]);
    let e = import(&file(
        sheen.clone(),
        &["EXT_meshopt_compression"],
        &["EXT_meshopt_compression"],
        true,
    ))
    .unwrap_err();
    assert!(e.contains("ext.gltf") && e.contains("`EXT_meshopt_compression`"), "{e}");
    let model = import(&file(sheen, &["KHR_materials_dispersion"], &[], true)).unwrap();
    assert!(
        model.warnings.iter().any(|w| w.contains("`KHR_materials_dispersion`")),
        "{:?}",
        model.warnings
    );
}

#[test]
fn an_extension_texture_that_does_not_exist_is_left_out_with_a_located_warning() {
    let bad = json!({ "extensions": { "KHR_materials_clearcoat": {
        "clearcoatFactor": 1.0, "clearcoatTexture": { "index": 99 },
        "clearcoatRoughnessTexture": { "texCoord": 0 } } } });
    let model = import(&file(bad, &["KHR_materials_clearcoat"], &[], true)).unwrap();
    let w = model.warnings.join("\n");
    assert!(
        w.contains("materials[0].extensions.KHR_materials_clearcoat.clearcoatTexture: texture 99 does not exist"),
        "{w}"
    );
    assert!(w.contains("clearcoatRoughnessTexture: no texture `index`"), "{w}");
    assert_eq!(model.materials[0].clearcoat, 1.0);
    assert!(model.materials[0].clearcoat_texture.is_none());
}

#[test]
fn tangents_are_read_in_scene_space_and_ignored_without_normals() {
    let model = import(&file(json!({}), &[], &[], true)).unwrap();
    // the node scales x by -2: the tangent (1, 0, 0) turns to -x and the mirror flips w
    assert_eq!(model.parts[0].tangents, vec![[-1.0, 0.0, 0.0, -1.0]; 3]);
    let flat = import(&file(json!({}), &[], &[], false)).unwrap();
    assert!(flat.parts[0].tangents.is_empty());
}

#[test]
fn a_normal_map_without_tangents_gets_mikktspace_tangents_placed_like_the_files() {
    let without = |material: Value| {
        let mut j = file(material, &[], &[], true);
        j["meshes"][0]["primitives"][0]["attributes"].as_object_mut().unwrap().remove("TANGENT");
        import(&j).unwrap()
    };
    // the file's own tangents are (1, 0, 0, 1), MikkTSpace's of its u along +x and v up: the
    // same, through the node's mirror
    let mapped = without(json!({ "normalTexture": { "index": 2 } }));
    let t = &mapped.parts[0].tangents;
    assert_eq!(t.len(), 3);
    for t in t {
        assert!((t[0] + 1.0).abs() < 1e-6 && t[1].abs() < 1e-6 && t[2].abs() < 1e-6, "{t:?}");
        assert_eq!(t[3], -1.0);
    }
    // no normal map, no tangent frame needed: none made
    assert!(without(json!({})).parts[0].tangents.is_empty());
}

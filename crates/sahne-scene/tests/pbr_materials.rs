//! "pbr" materials of scene files: where a number is expected a texture may stand too (an
//! image's channel, as stored, times a factor), with located errors for what is wrong.

use sahne_core::film::Image;
use sahne_core::material::Material;
use sahne_core::math::Rgb;
use sahne_io::{encode_png, MemoryResolver};
use sahne_scene::{build, parse, Format};

/// A 2x1 image: black, then white (raw channels 0 and 255).
fn black_white() -> Vec<u8> {
    encode_png(&Image::from_pixels(2, 1, vec![Rgb::BLACK, Rgb::WHITE])).unwrap()
}

fn scene(material: &str) -> String {
    format!(
        r#"version = 1
[render]
integrator = "path"
[camera]
position = [0, 0, 3]
look_at = [0, 0, 0]
[materials.m]
{material}
[[objects]]
type = "sphere"
center = [0, 0, 0]
radius = 1
material = "m"
"#
    )
}

fn built(material: &str) -> Result<sahne_scene::Built, String> {
    let text = scene(material);
    let desc = parse(&text, Format::Toml, "t.toml").map_err(|e| e.to_string())?;
    let mut assets = MemoryResolver::new();
    assets.insert("bw.png", black_white());
    build(desc, &assets, "t.toml").map_err(|e| e.to_string())
}

fn pbr(built: &sahne_scene::Built) -> &sahne_core::material::PbrMaterial {
    built
        .scene
        .materials()
        .iter()
        .find_map(|m| match m {
            Material::Pbr(p) => Some(&**p),
            Material::Whitted(_) => None,
        })
        .expect("a pbr material")
}

#[test]
fn numbers_may_be_textures_whose_channel_multiplies_a_factor() {
    let b = built(
        r#"model = "pbr"
roughness = { type = "image", file = "bw.png", channel = "g", factor = 0.5 }
metallic = { type = "image", file = "bw.png", channel = "b", scale = [2, 3] }
clearcoat = 1
transmission = 0.25"#,
    )
    .unwrap();
    let m = pbr(&b);
    assert_eq!(m.roughness, 0.5);
    let r = m.roughness_texture.as_ref().expect("a roughness texture");
    assert_eq!(r.channel, 1);
    assert_eq!(r.slot.data.raw.as_slice(), &[[0, 0, 0, 255], [255, 255, 255, 255]]);
    assert_eq!(m.metallic, 1.0);
    let t = m.metallic_texture.as_ref().expect("a metallic texture");
    assert_eq!(t.channel, 2);
    assert_eq!(t.slot.map.matrix.matrix2.x_axis.x, 2.0);
    assert_eq!(t.slot.map.matrix.matrix2.y_axis.y, 3.0);
    // plain numbers stay numbers
    assert_eq!((m.clearcoat, m.transmission), (1.0, 0.25));
    assert!(m.clearcoat_texture.is_none() && m.transmission_texture.is_none());
}

#[test]
fn a_texture_where_a_number_is_expected_is_checked_where_it_stands() {
    let err = built(
        r#"model = "pbr"
roughness = { type = "image", file = "bw.png", factor = 1.5 }
clearcoat = { type = "image", file = "bw.png", scale = [0, 1] }"#,
    )
    .unwrap_err();
    assert!(
        err.contains("materials.m.roughness.factor: must be between 0 and 1, found 1.5"),
        "{err}"
    );
    assert!(err.contains("materials.m.clearcoat.scale: must be two positive numbers"), "{err}");
    let err = built(
        r#"model = "pbr"
alpha = { type = "image", file = "bw.png", channel = "x" }"#,
    )
    .unwrap_err();
    assert!(
        err.contains("materials.m.alpha.channel: unknown value `x`; valid values: r, g, b, a"),
        "{err}"
    );
    let err = built(
        r#"model = "pbr"
sheen_roughness = { type = "image", file = "missing.png" }"#,
    )
    .unwrap_err();
    assert!(err.contains("materials.m.sheen_roughness.file"), "{err}");
    assert!(err.contains("missing.png"), "{err}");
    // a whitted material takes numbers only
    let err = built(r#"metallic = { type = "image", file = "bw.png" }"#).unwrap_err();
    assert!(err.contains("materials.m.metallic: a texture stands for a number only"), "{err}");
    let err = built(
        r#"model = "pbr"
roughness = "rough""#,
    )
    .unwrap_err();
    assert!(err.contains("materials.m.roughness"), "{err}");
}

#[test]
fn number_textures_survive_a_round_trip_through_json() {
    let text = scene(
        r#"model = "pbr"
roughness = { type = "image", file = "bw.png", channel = "g", factor = 0.5 }
specular = 0.75"#,
    );
    let desc = parse(&text, Format::Toml, "t.toml").unwrap();
    let json = serde_json::to_string(&desc).unwrap();
    assert!(json.contains(r#""roughness":{"type":"image","file":"bw.png","channel":"g","scale":[1.0,1.0],"factor":0.5}"#), "{json}");
    let again = parse(&json, Format::Json, "t.json").unwrap();
    assert_eq!(again.materials, desc.materials);
}

//! A glTF product in its studio: under the path tracer (the default) its floor is a shadow
//! catcher, which shows the background but for the model's shadow, and on a transparent
//! background the shadow alone in the alpha channel; under "whitted" the floor is the matte
//! disc of the paper's look (its golden images are in `gltf.rs`).

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use sahne_core::film::Film;
use sahne_core::render::{render_pass, Strata};
use sahne_io::gltf::import_gltf;
use sahne_io::MemoryResolver;
use sahne_scene::desc::{BackgroundDesc, IntegratorDesc};
use sahne_scene::studio::{studio, StudioOptions, DEFAULT_BACKGROUND};
use sahne_scene::{build_with, Built, Models};
use serde_json::json;

/// A tetrahedron standing on its base (y = 0) with its apex 1 up, as a glTF file.
fn tetrahedron() -> (Vec<u8>, MemoryResolver) {
    let mut bin = Vec::new();
    let p = [[0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.3, 1.0, 0.3]];
    for v in p.iter().flatten() {
        bin.extend_from_slice(&v.to_le_bytes());
    }
    for i in [0u16, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2] {
        bin.extend_from_slice(&i.to_le_bytes());
    }
    let doc = json!({
        "asset": { "version": "2.0" },
        "scene": 0,
        "scenes": [{ "nodes": [0] }],
        "nodes": [{ "mesh": 0 }],
        "meshes": [{ "primitives": [{ "attributes": { "POSITION": 0 }, "indices": 1, "material": 0 }] }],
        "materials": [{ "name": "clay", "doubleSided": true,
            "pbrMetallicRoughness": { "baseColorFactor": [0.8, 0.3, 0.2, 1.0], "metallicFactor": 0.0 } }],
        "buffers": [{ "uri": "tet.bin", "byteLength": 72 }],
        "bufferViews": [
            { "buffer": 0, "byteOffset": 0, "byteLength": 48 },
            { "buffer": 0, "byteOffset": 48, "byteLength": 24 }
        ],
        "accessors": [
            { "bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
              "min": [0, 0, 0], "max": [1, 1, 1] },
            { "bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR" }
        ]
    });
    let mut assets = MemoryResolver::new();
    assets.insert("tet.bin", bin);
    (serde_json::to_vec(&doc).unwrap(), assets)
}

/// The product's studio built, as `sahne render tet.gltf` makes it, on a transparent
/// background or the studio's colour.
fn product(integrator: IntegratorDesc, transparent: bool) -> Built {
    let (bytes, assets) = tetrahedron();
    let m = import_gltf(&bytes, "tet.gltf", &assets).unwrap();
    let o = StudioOptions {
        width: 48,
        height: Some(36),
        samples: 16,
        integrator,
        ..Default::default()
    };
    let mut s = studio(&m, "tet.gltf", &o).unwrap();
    if transparent {
        s.desc.render.background = BackgroundDesc::Transparent;
    }
    let mut models = Models::new();
    models.insert("tet.gltf".to_string(), Arc::new(m));
    build_with(s.desc, &assets, "tet.gltf", &models).unwrap()
}

fn film_of(b: &Built) -> Film {
    let s = &b.settings;
    let mut film = Film::new(s.width, s.height);
    let no = AtomicBool::new(false);
    let out = render_pass(
        &b.scene,
        &b.integrator,
        s,
        &mut film,
        0..s.samples,
        Strata::Whole,
        &no,
        &|_, _| {},
    );
    assert!(out.complete);
    film
}

fn catchers(b: &Built) -> usize {
    (0..b.scene.primitive_count() as u32).filter(|&p| b.scene.is_shadow_catcher(p)).count()
}

#[test]
fn a_product_renders_with_a_shadow_catching_floor_by_default() {
    let default = StudioOptions::default();
    assert_eq!(default.integrator, IntegratorDesc::Path);
    let b = product(default.integrator, false);
    assert_eq!(b.integrator.name(), "path");
    assert_eq!(catchers(&b), 1, "the floor disc");
    let film = film_of(&b);
    let img = film.image();
    let bg = DEFAULT_BACKGROUND[1] as f32;
    let green: Vec<f32> = img.pixels.iter().map(|p| p.g).collect();
    // the floor far from the model (the bottom corners) is the background within noise
    let (w, h) = (img.width as usize, img.height as usize);
    let corners = [green[(h - 1) * w], green[h * w - 1]];
    for c in corners {
        assert!((c - bg).abs() < 0.03 * bg, "a far floor corner {c} against {bg}");
    }
    // the shadow: some floor pixels well below the background that are not the model (grey)
    let shadowed = img
        .pixels
        .iter()
        .filter(|p| p.g < 0.85 * bg && (p.r - p.g).abs() < 0.02 && (p.g - p.b).abs() < 0.02)
        .count();
    assert!(shadowed > 0, "no grey shadow under the model");
    assert!(film.is_opaque(), "an opaque background: every pixel covered");
}

#[test]
fn on_a_transparent_background_the_product_keeps_its_shadow_as_alpha() {
    let b = product(IntegratorDesc::Path, true);
    assert!(b.transparent);
    let film = film_of(&b);
    let alpha = film.alpha();
    let img = film.image();
    let w = img.width as usize;
    // the top corners are the sky: uncovered and black
    assert_eq!(alpha[0], 0.0);
    assert_eq!(alpha[w - 1], 0.0);
    assert_eq!(img.pixels[0], sahne_core::math::Rgb::BLACK);
    // the model is covered; the floor far away nearly clear; the shadow partly covered
    let covered = alpha.iter().filter(|&&a| a == 1.0).count();
    assert!(covered > 10, "{covered} pixels of the model");
    let shadow = alpha.iter().filter(|&&a| a > 0.15 && a < 1.0).count();
    assert!(shadow > 0, "a shadow in the alpha channel");
    let corner = alpha[alpha.len() - 1];
    assert!(corner < 0.05, "a far floor corner {corner} is nearly clear");
}

#[test]
fn the_whitted_product_has_its_matte_floor_and_no_catcher() {
    let b = product(IntegratorDesc::Whitted, false);
    assert_eq!(b.integrator.name(), "whitted");
    assert_eq!(catchers(&b), 0);
    assert!(film_of(&b).is_opaque());
}

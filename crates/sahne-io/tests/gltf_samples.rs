//! The glTF importer on the sample models of `shared/gltf/` (skipped, with a notice, where that
//! folder is absent): every model loads, and what it holds matches what its own JSON says, read
//! here independently of the importer.

use std::path::Path;

use glam::{Mat4, Quat, Vec3};
use sahne_io::gltf::{import_gltf, AlphaMode, Model};
use sahne_io::DirResolver;
use serde_json::Value;

use sahne_testkit::gltf_samples as samples;

fn import(path: &Path) -> Model {
    let bytes = std::fs::read(path).unwrap();
    let name = path.file_name().unwrap().to_string_lossy().into_owned();
    import_gltf(&bytes, &name, &DirResolver::new(path.parent().unwrap()))
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The JSON of a `.gltf`, or of a `.glb`'s first chunk.
fn json_of(path: &Path) -> Value {
    let bytes = std::fs::read(path).unwrap();
    let text = if bytes.starts_with(b"glTF") {
        let len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
        bytes[20..20 + len].to_vec()
    } else {
        bytes
    };
    serde_json::from_slice(&text).unwrap()
}

fn f32s(v: &Value) -> Vec<f32> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap() as f32).collect()
}

fn local_matrix(node: &Value) -> Mat4 {
    if let Some(m) = node.get("matrix") {
        return Mat4::from_cols_slice(&f32s(m));
    }
    let t = node.get("translation").map_or(Vec3::ZERO, |v| Vec3::from_slice(&f32s(v)));
    let r = node.get("rotation").map_or(Quat::IDENTITY, |v| Quat::from_slice(&f32s(v)));
    let s = node.get("scale").map_or(Vec3::ONE, |v| Vec3::from_slice(&f32s(v)));
    Mat4::from_scale_rotation_translation(s, r, t)
}

/// What the JSON says the default scene holds.
#[derive(Debug, Default)]
struct Expected {
    triangles: usize,
    /// The union of each instanced POSITION accessor's min/max box, transformed.
    bounds: Option<(Vec3, Vec3)>,
    lights: usize,
    cameras: usize,
}

fn expected(j: &Value) -> Expected {
    let scene = j["scene"].as_u64().unwrap_or(0) as usize;
    let roots: Vec<usize> = j["scenes"][scene]["nodes"]
        .as_array()
        .map(|a| a.iter().map(|v| v.as_u64().unwrap() as usize).collect())
        .unwrap_or_default();
    let mut e = Expected::default();
    let mut stack: Vec<(usize, Mat4)> = roots.iter().map(|&n| (n, Mat4::IDENTITY)).collect();
    while let Some((n, parent)) = stack.pop() {
        let node = &j["nodes"][n];
        let world = parent * local_matrix(node);
        if node.get("camera").is_some() {
            e.cameras += 1;
        }
        if node.pointer("/extensions/KHR_lights_punctual").is_some() {
            e.lights += 1;
        }
        if let Some(m) = node.get("mesh").and_then(Value::as_u64) {
            for p in j["meshes"][m as usize]["primitives"].as_array().unwrap() {
                let pos = &j["accessors"][p["attributes"]["POSITION"].as_u64().unwrap() as usize];
                let count = match p.get("indices").and_then(Value::as_u64) {
                    Some(i) => j["accessors"][i as usize]["count"].as_u64().unwrap() as usize,
                    None => pos["count"].as_u64().unwrap() as usize,
                };
                e.triangles += match p.get("mode").and_then(Value::as_u64).unwrap_or(4) {
                    4 => count / 3,
                    5 | 6 => count.saturating_sub(2),
                    _ => 0,
                };
                let (lo, hi) =
                    (Vec3::from_slice(&f32s(&pos["min"])), Vec3::from_slice(&f32s(&pos["max"])));
                for k in 0..8 {
                    let c = Vec3::new(
                        if k & 1 == 0 { lo.x } else { hi.x },
                        if k & 2 == 0 { lo.y } else { hi.y },
                        if k & 4 == 0 { lo.z } else { hi.z },
                    );
                    let w = world.transform_point3(c);
                    e.bounds = Some(match e.bounds {
                        None => (w, w),
                        Some((a, b)) => (a.min(w), b.max(w)),
                    });
                }
            }
        }
        for c in node["children"].as_array().into_iter().flatten() {
            stack.push((c.as_u64().unwrap() as usize, world));
        }
    }
    e
}

#[test]
fn every_sample_model_loads_with_the_triangles_lights_and_cameras_its_json_lists() {
    let Some(dir) = samples() else { return };
    let files = sahne_testkit::gltf_model_files(&dir);
    assert!(files.len() >= 18, "found only {} models", files.len());
    for f in &files {
        let m = import(f);
        let e = expected(&json_of(f));
        let name = f.display();
        assert_eq!(m.triangle_count(), e.triangles, "{name}: triangles");
        assert_eq!(m.lights.len(), e.lights, "{name}: lights");
        assert_eq!(m.cameras.len(), e.cameras, "{name}: cameras");
        // the accessors' min/max boxes, transformed, hold the model; for boxes mapped by
        // axis-aligned transforms they are its bounds
        let (lo, hi) = e.bounds.unwrap();
        let b = m.bounds();
        let tol = 1e-4 * (hi - lo).length().max(1.0);
        assert!(
            b.min.cmpge(lo - tol).all() && b.max.cmple(hi + tol).all(),
            "{name}: {b:?} not in {lo}..{hi}"
        );
        let tight = !name.to_string().contains("OrientationTest");
        if tight {
            assert!((b.min - lo).abs().max_element() <= tol, "{name}: min {} vs {lo}", b.min);
            assert!((b.max - hi).abs().max_element() <= tol, "{name}: max {} vs {hi}", b.max);
        }
    }
}

#[test]
fn materials_and_variants_are_those_of_the_json() {
    let Some(dir) = samples() else { return };
    for f in sahne_testkit::gltf_model_files(&dir) {
        let m = import(&f);
        let j = json_of(&f);
        let mats = j["materials"].as_array().cloned().unwrap_or_default();
        assert_eq!(m.materials.len(), mats.len(), "{}", f.display());
        for (k, (got, want)) in m.materials.iter().zip(&mats).enumerate() {
            let pbr = &want["pbrMetallicRoughness"];
            let base = pbr.get("baseColorFactor").map_or(vec![1.0; 4], f32s);
            assert_eq!(got.base_color.to_vec(), base, "{}: materials[{k}]", f.display());
            let num = |v: &Value, d: f32| v.as_f64().map_or(d, |x| x as f32);
            assert_eq!(got.metallic, num(&pbr["metallicFactor"], 1.0));
            assert_eq!(got.roughness, num(&pbr["roughnessFactor"], 1.0));
            let mode = match want["alphaMode"].as_str().unwrap_or("OPAQUE") {
                "MASK" => AlphaMode::Mask,
                "BLEND" => AlphaMode::Blend,
                _ => AlphaMode::Opaque,
            };
            assert_eq!(got.alpha_mode, mode, "{}: materials[{k}]", f.display());
            assert_eq!(got.alpha_cutoff, num(&want["alphaCutoff"], 0.5));
            let t =
                num(&want["extensions"]["KHR_materials_transmission"]["transmissionFactor"], 0.0);
            assert_eq!(got.transmission, t, "{}: materials[{k}]", f.display());
            assert_eq!(got.base_color_texture.is_some(), pbr.get("baseColorTexture").is_some());
            assert_eq!(got.name.as_deref(), want["name"].as_str());
        }
        let variants: Vec<String> = j["extensions"]["KHR_materials_variants"]["variants"]
            .as_array()
            .map(|a| a.iter().map(|v| v["name"].as_str().unwrap().to_string()).collect())
            .unwrap_or_default();
        assert_eq!(m.variants, variants, "{}", f.display());
    }
}

#[test]
fn the_shoe_swaps_materials_by_variant_index_not_by_name() {
    let Some(dir) = samples() else { return };
    let m = import(&dir.join("MaterialsVariantsShoe/glTF/MaterialsVariantsShoe.gltf"));
    assert_eq!(m.variants, ["midnight", "beach", "street"]);
    // all three materials are called `phong1SG`: each variant must still get its own
    let per_variant: Vec<Option<usize>> = (0..3).map(|v| m.parts[0].material_in(Some(v))).collect();
    let mut distinct = per_variant.clone();
    distinct.dedup();
    assert_eq!(distinct.len(), 3, "{per_variant:?}");
    let images: Vec<usize> = per_variant
        .iter()
        .map(|i| m.materials[i.unwrap()].base_color_texture.unwrap().image)
        .collect();
    assert!(images[0] != images[1] && images[1] != images[2], "{images:?}");
}

#[test]
fn optional_extensions_sahne_ignores_are_warnings() {
    let Some(dir) = samples() else { return };
    // sheen is read now: no warning for it
    let chair = import(&dir.join("SheenChair/glTF/SheenChair.gltf"));
    assert!(
        !chair.warnings.iter().any(|w| w.contains("KHR_materials_sheen")),
        "{:?}",
        chair.warnings
    );
    let t = import(&dir.join("TransmissionTest/glTF-Binary/TransmissionTest.glb"));
    assert!(t.warnings.iter().any(|w| w.contains("KHR_xmp")), "{:?}", t.warnings);
    let sparse = import(&dir.join("SimpleSparseAccessor/glTF-Embedded/SimpleSparseAccessor.gltf"));
    // the sparse values lift vertices 8 and 10 of the flat grid to y = 4
    assert!((sparse.bounds().max.y - 4.0).abs() < 1e-6);
}

#[test]
fn truncated_and_corrupted_sample_files_give_errors_not_panics() {
    let Some(dir) = samples() else { return };
    let files = [
        "Box/glTF-Binary/Box.glb",
        "BoxVertexColors/glTF-Binary/BoxVertexColors.glb",
        "TextureCoordinateTest/glTF-Binary/TextureCoordinateTest.glb",
        "OrientationTest/glTF-Binary/OrientationTest.glb",
        "SimpleSparseAccessor/glTF-Embedded/SimpleSparseAccessor.gltf",
        "Triangle/glTF/Triangle.gltf",
    ];
    for f in files {
        let path = dir.join(f);
        let bytes = std::fs::read(&path).unwrap();
        let assets = DirResolver::new(path.parent().unwrap());
        let step = (bytes.len() / 150).max(1);
        for cut in (0..bytes.len()).step_by(step) {
            let r = import_gltf(&bytes[..cut], "cut.glb", &assets);
            assert!(r.is_err() || cut > bytes.len() * 9 / 10, "{f} cut at {cut} loaded");
            if let Err(e) = r {
                assert!(e.to_string().contains("cut.glb"), "{e}");
            }
        }
        // flipped bytes: any outcome but a panic
        let mut rng = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..150 {
            let mut b = bytes.clone();
            for _ in 0..4 {
                rng ^= rng << 13;
                rng ^= rng >> 7;
                rng ^= rng << 17;
                let i = (rng % b.len() as u64) as usize;
                b[i] = (rng >> 32) as u8;
            }
            let _ = import_gltf(&b, "flipped.glb", &assets);
        }
    }
}

#[test]
fn an_import_may_leave_its_images_out() {
    let Some(dir) = samples() else { return };
    let path = dir.join("BoxTextured/glTF/BoxTextured.gltf");
    let bytes = std::fs::read(&path).unwrap();
    let assets = DirResolver::new(path.parent().unwrap());
    let with = |other| {
        sahne_io::gltf::import_gltf_with(
            &bytes,
            "BoxTextured.gltf",
            &assets,
            Default::default(),
            other,
        )
        .unwrap()
    };
    let full = with(sahne_io::gltf::OtherImages::Decode);
    let bare = with(sahne_io::gltf::OtherImages::Skip);
    assert_eq!(full.images.iter().flatten().count(), 1, "the Cesium logo is decoded");
    assert_eq!(bare.images.iter().flatten().count(), 0, "no image is decoded");
    // the rest of the model is the same
    assert_eq!(full.materials, bare.materials);
    assert_eq!(full.parts.len(), bare.parts.len());
}

//! The real sample models of `shared/gltf/` and `shared/gltf-more/` (where present: they add
//! cases, never decide): every one imports with its material extensions read into its
//! materials, and warns only of extensions Sahne does not support.

use std::path::{Path, PathBuf};

use sahne_io::gltf::{import_gltf, Model, SUPPORTED_EXTENSIONS};
use sahne_io::DirResolver;
use serde_json::Value;

/// The sample folders that are there.
fn sample_dirs() -> Vec<PathBuf> {
    let root = sahne_testkit::repo_root().join("..").join("shared");
    let dirs: Vec<PathBuf> =
        ["gltf", "gltf-more"].iter().map(|d| root.join(d)).filter(|d| d.is_dir()).collect();
    if dirs.is_empty() {
        println!("skipped: no sample models under {}", root.display());
    }
    dirs
}

fn import(path: &Path) -> Result<Model, String> {
    let bytes = std::fs::read(path).unwrap();
    let name = path.file_name().unwrap().to_string_lossy().into_owned();
    import_gltf(&bytes, &name, &DirResolver::new(path.parent().unwrap())).map_err(|e| e.to_string())
}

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

fn num(v: &Value, key: &str, default: f32) -> f32 {
    v.get(key).and_then(Value::as_f64).map_or(default, |x| x as f32)
}

fn color(v: &Value, key: &str, default: [f32; 3]) -> [f32; 3] {
    v.get(key).and_then(Value::as_array).map_or(default, |a| {
        let c: Vec<f32> = a.iter().map(|x| x.as_f64().unwrap() as f32).collect();
        [c[0], c[1], c[2]]
    })
}

#[test]
fn every_sample_imports_with_its_extensions_read_and_warns_only_of_unsupported_ones() {
    let mut report = Vec::new();
    for dir in sample_dirs() {
        for f in sahne_testkit::gltf_model_files(&dir) {
            let j = json_of(&f);
            let name = f.strip_prefix(&dir).unwrap().display().to_string();
            let required: Vec<&str> = j["extensionsRequired"]
                .as_array()
                .map_or(Vec::new(), |a| a.iter().filter_map(Value::as_str).collect());
            let model = match import(&f) {
                Ok(m) => m,
                Err(e) => {
                    // only a required extension Sahne lacks may refuse a sample
                    let lacking: Vec<&&str> =
                        required.iter().filter(|e| !SUPPORTED_EXTENSIONS.contains(e)).collect();
                    assert!(!lacking.is_empty(), "{name}: {e}");
                    assert!(e.contains(lacking[0]), "{name}: {e}");
                    report.push(format!("{name}: refused ({e})"));
                    continue;
                }
            };
            for w in &model.warnings {
                for s in SUPPORTED_EXTENSIONS {
                    assert!(!w.contains(&format!("`{s}`")), "{name}: warns of {s}: {w}");
                }
            }
            let mats = j["materials"].as_array().cloned().unwrap_or_default();
            for (k, (got, want)) in model.materials.iter().zip(&mats).enumerate() {
                let e = &want["extensions"];
                let at = format!("{name}: materials[{k}]");
                let sheen = &e["KHR_materials_sheen"];
                assert_eq!(got.sheen_color, color(sheen, "sheenColorFactor", [0.0; 3]), "{at}");
                assert_eq!(got.sheen_roughness, num(sheen, "sheenRoughnessFactor", 0.0), "{at}");
                let coat = &e["KHR_materials_clearcoat"];
                assert_eq!(got.clearcoat, num(coat, "clearcoatFactor", 0.0), "{at}");
                assert_eq!(
                    got.clearcoat_normal_texture.is_some(),
                    coat.get("clearcoatNormalTexture").is_some(),
                    "{at}"
                );
                let spec = &e["KHR_materials_specular"];
                assert_eq!(got.specular, num(spec, "specularFactor", 1.0), "{at}");
                assert_eq!(got.specular_color, color(spec, "specularColorFactor", [1.0; 3]));
                let film = &e["KHR_materials_iridescence"];
                assert_eq!(got.iridescence, num(film, "iridescenceFactor", 0.0), "{at}");
                let aniso = &e["KHR_materials_anisotropy"];
                assert_eq!(got.anisotropy, num(aniso, "anisotropyStrength", 0.0), "{at}");
                assert_eq!(
                    got.anisotropy_texture.is_some(),
                    aniso.get("anisotropyTexture").is_some()
                );
                let volume = &e["KHR_materials_volume"];
                assert_eq!(got.attenuation_color, color(volume, "attenuationColor", [1.0; 3]));
                assert_eq!(got.normal_scale, num(&want["normalTexture"], "scale", 1.0), "{at}");
                // every texture the material uses is decoded
                for t in got.textures() {
                    assert!(model.images[t.image].is_some(), "{at}: image {} not decoded", t.image);
                }
            }
            let warns = if model.warnings.is_empty() {
                "no warning".into()
            } else {
                model.warnings.join("; ")
            };
            report.push(format!("{name}: {warns}"));
        }
    }
    println!("{}", report.join("\n"));
}

/// The sheen colour of every part's material in `variant`.
fn sheen_colours(m: &Model, variant: usize) -> Vec<[f32; 3]> {
    let mut out: Vec<[f32; 3]> = m
        .parts
        .iter()
        .filter_map(|p| p.material_in(Some(variant)))
        .map(|i| m.materials[i].sheen_color)
        .filter(|c| *c != [0.0; 3])
        .collect();
    out.sort_by(|a, b| a.partial_cmp(b).unwrap());
    out.dedup();
    out
}

#[test]
fn the_sheen_chair_and_the_velvet_sofa_keep_their_sheen_colours_per_variant() {
    for dir in sample_dirs() {
        let chair = dir.join("SheenChair/glTF/SheenChair.gltf");
        if chair.is_file() {
            let m = import(&chair).unwrap();
            let mango = m.variant_index("Mango Velvet").unwrap();
            let peacock = m.variant_index("Peacock Velvet").unwrap();
            assert_eq!(sheen_colours(&m, mango), vec![[1.0, 0.329, 0.1]]);
            assert_eq!(sheen_colours(&m, peacock), vec![[0.013, 0.284, 0.298]]);
            let fabric = m.materials.iter().find(|x| x.sheen_color == [1.0, 0.329, 0.1]).unwrap();
            assert_eq!(fabric.sheen_roughness, 0.8);
            // and the core material has it
            let core = sahne_io::gltf::pbr_material(&m, fabric);
            assert_eq!((core.sheen_color.r, core.sheen_color.g), (1.0, 0.329));
        }
        for sofa in [
            "GlamVelvetSofa/glTF/GlamVelvetSofa.gltf",
            "GlamVelvetSofa/glTF-Binary/GlamVelvetSofa.glb",
        ] {
            let sofa = dir.join(sofa);
            if !sofa.is_file() {
                continue;
            }
            let m = import(&sofa).unwrap();
            let navy = m.variant_index("Navy").unwrap();
            let black = m.variant_index("Black").unwrap();
            assert_eq!(sheen_colours(&m, navy), vec![[0.05, 0.17, 0.5]], "{}", sofa.display());
            assert_eq!(sheen_colours(&m, black), vec![[0.12, 0.12, 0.13]]);
            let all: Vec<Vec<[f32; 3]>> =
                (0..m.variants.len()).map(|v| sheen_colours(&m, v)).collect();
            for (a, x) in all.iter().enumerate() {
                assert_eq!(x.len(), 1, "variant {a}: {x:?}");
                for (b, y) in all.iter().enumerate().skip(a + 1) {
                    assert_ne!(x, y, "variants {a} and {b} have the same sheen");
                }
            }
        }
    }
}

//! Real glTF products path traced in the studio, by statistics of their pictures: sheen colours
//! per variant, rough glass without speckle, and every sample model lit by each environment of
//! `shared/environments`. The models come from `shared/gltf` and `shared/gltf-more` beside the
//! repository; without them these tests print a notice and pass (they only add cases).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use sahne_core::film::{luminance, Image};
use sahne_core::math::{Rgb, Vec2};
use sahne_io::gltf::import_gltf;
use sahne_io::{AssetResolver, DirResolver, IoError};
use sahne_scene::desc::{EnvironmentDesc, ObjectDesc};
use sahne_scene::studio::{studio, StudioOptions};
use sahne_scene::{build_with, Built, Models};
use sahne_testkit::{gltf_model_files, render_built, shared_dir};

/// The model's folder, and one environment file outside it under the name `environment`.
struct WithEnvironment {
    folder: DirResolver,
    environment: Option<PathBuf>,
}

impl AssetResolver for WithEnvironment {
    fn load(&self, path: &str) -> Result<Vec<u8>, IoError> {
        match &self.environment {
            Some(file) if path == ENVIRONMENT => Ok(std::fs::read(file).unwrap()),
            _ => self.folder.load(path),
        }
    }
}

const ENVIRONMENT: &str = "environment";

/// A model path traced in its studio (`adjust` sets size, samples, variant, environment), and a
/// mask of the pixels whose centre ray meets the model (not the floor, not the background).
fn product(path: &Path, adjust: impl FnOnce(&mut StudioOptions)) -> (Image, Vec<bool>, Built) {
    let folder = path.parent().unwrap();
    let name = path.file_name().unwrap().to_string_lossy().into_owned();
    let folder = DirResolver::new(folder);
    let m = import_gltf(&std::fs::read(path).unwrap(), &name, &folder)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut o = StudioOptions { width: 64, height: Some(48), samples: 16, ..Default::default() };
    adjust(&mut o);
    // an environment file is named by its path: served under one name
    let environment = o.environment.as_mut().and_then(|e| e.file.replace(ENVIRONMENT.into()));
    let assets = WithEnvironment { folder, environment: environment.map(PathBuf::from) };
    let s = studio(&m, &name, &o).unwrap();
    let model =
        s.desc.objects.iter().position(|o| matches!(o, ObjectDesc::Mesh(_))).unwrap() as u32;
    let mut models = Models::new();
    models.insert(name.clone(), Arc::new(m));
    let built = build_with(s.desc, &assets, &name, &models)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let img = render_built(&built, 2);
    let scene = &built.scene;
    let mut mask = Vec::with_capacity(img.pixels.len());
    for y in 0..img.height {
        for x in 0..img.width {
            let film = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
            let ray = scene.camera().generate_ray(film, Vec2::splat(0.5));
            let hit = scene.intersect(&ray, f32::INFINITY);
            mask.push(hit.is_some_and(|h| scene.primitive(h.prim).object == model));
        }
    }
    (img, mask, built)
}

/// The mean colour of the masked pixels.
fn mean_where(img: &Image, mask: &[bool]) -> Rgb {
    let (mut sum, mut n) = (Rgb::BLACK, 0);
    for (p, &m) in img.pixels.iter().zip(mask) {
        if m {
            sum += *p;
            n += 1;
        }
    }
    assert!(n > 0, "the model covers no pixel");
    sum * (1.0 / n as f32)
}

fn model_file(dir: &Path, name: &str) -> Option<PathBuf> {
    gltf_model_files(&dir.join(name)).into_iter().find(|p| !p.to_string_lossy().contains("Draco"))
}

/// Hue angle in degrees (0 red, 120 green, 240 blue) of a colour.
fn hue(c: Rgb) -> f32 {
    let (r, g, b) = (c.r, c.g, c.b);
    let h = (3f32.sqrt() * (g - b)).atan2(2.0 * r - g - b).to_degrees();
    if h < 0.0 {
        h + 360.0
    } else {
        h
    }
}

#[test]
fn the_velvet_sofas_variants_show_their_sheen_colours() {
    let Some(dir) = shared_dir("gltf-more") else { return };
    let Some(sofa) = model_file(&dir, "GlamVelvetSofa") else { return };
    let colour = |variant: &str| {
        let (img, mask, _) = product(&sofa, |o| o.variant = Some(variant.into()));
        mean_where(&img, &mask)
    };
    let (navy, black, champagne) = (colour("Navy"), colour("Black"), colour("Champagne"));
    println!("sofa means: Navy {navy:?}, Black {black:?}, Champagne {champagne:?}");
    // the variants differ only in their fabric's sheen: Navy is blue, Black grey and darker
    // than Navy, Champagne light and warm
    assert!(navy.b > 2.0 * navy.r, "Navy is blue: {navy:?}");
    assert!(black.b < 1.25 * black.r && black.r < 1.25 * black.b, "Black is grey: {black:?}");
    assert!(luminance(black) < luminance(navy), "Black {black:?} vs Navy {navy:?}");
    assert!(luminance(champagne) > 1.5 * luminance(navy), "Champagne {champagne:?}");
    assert!(champagne.r > champagne.b, "Champagne is warm: {champagne:?}");
}

#[test]
fn the_sheen_chairs_fabric_takes_the_hue_of_each_variants_sheen() {
    let Some(dir) = shared_dir("gltf") else { return };
    let Some(chair) = model_file(&dir, "SheenChair") else { return };
    let colour = |variant: &str| {
        let (img, mask, _) = product(&chair, |o| o.variant = Some(variant.into()));
        mean_where(&img, &mask)
    };
    let (mango, peacock) = (colour("Mango Velvet"), colour("Peacock Velvet"));
    println!(
        "chair means: Mango {mango:?} (hue {}), Peacock {peacock:?} (hue {})",
        hue(mango),
        hue(peacock)
    );
    // mango velvet is orange-yellow, peacock velvet blue-green
    assert!(mango.r > mango.b && hue(mango) < 70.0, "Mango Velvet: {mango:?}");
    assert!(
        peacock.b > peacock.r && (150.0..260.0).contains(&hue(peacock)),
        "Peacock: {peacock:?}"
    );
}

/// The fraction of masked pixels much brighter than the median of their 8 neighbours: the
/// salt-and-pepper speckle of badly sampled glass.
fn speckle(img: &Image, mask: &[bool]) -> f32 {
    let (w, h) = (img.width as i32, img.height as i32);
    let lum = |x: i32, y: i32| luminance(img.pixels[(y * w + x) as usize]);
    let (mut outliers, mut n) = (0, 0);
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            if !mask[(y * w + x) as usize] {
                continue;
            }
            let mut around = Vec::with_capacity(8);
            for (dx, dy) in [(-1, -1), (0, -1), (1, -1), (-1, 0), (1, 0), (-1, 1), (0, 1), (1, 1)] {
                around.push(lum(x + dx, y + dy));
            }
            around.sort_by(f32::total_cmp);
            let median = 0.5 * (around[3] + around[4]);
            n += 1;
            if lum(x, y) > 3.0 * median + 0.05 {
                outliers += 1;
            }
        }
    }
    outliers as f32 / n.max(1) as f32
}

#[test]
fn rough_glass_renders_without_speckle_at_64_samples() {
    let Some(dir) = shared_dir("gltf-more") else { return };
    let Some(glass) = model_file(&dir, "TransmissionRoughnessTest") else { return };
    let at = |samples| {
        let (img, mask, _) = product(&glass, |o| {
            o.width = 96;
            o.height = Some(72);
            o.samples = samples;
        });
        speckle(&img, &mask)
    };
    let (one, converged) = (at(1), at(64));
    println!(
        "speckle: {:.2}% of the model's pixels at 1 spp, {:.2}% at 64 spp",
        100.0 * one,
        100.0 * converged
    );
    assert!(converged < 0.005, "speckle at 64 spp: {converged}");
    // the measure sees speckle where there is some: one sample per pixel is full of it
    assert!(one > 4.0 * converged.max(0.002), "speckle at 1 spp: {one}, at 64: {converged}");
}

#[test]
fn every_sample_model_renders_lit_by_each_environment() {
    let Some(env_dir) = shared_dir("environments") else { return };
    let mut envs: Vec<PathBuf> = std::fs::read_dir(&env_dir)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| matches!(p.extension().and_then(|e| e.to_str()), Some("hdr" | "exr")))
        .collect();
    envs.sort();
    assert!(!envs.is_empty(), "no .hdr or .exr in {}", env_dir.display());
    let mut models = Vec::new();
    for sub in ["gltf", "gltf-more"] {
        if let Some(dir) = shared_dir(sub) {
            models.extend(gltf_model_files(&dir).into_iter().filter(|p| {
                // one file per model: the Draco and the embedded copies add nothing here
                let s = p.to_string_lossy();
                !s.contains("Draco") && !s.contains("Embedded") && !s.contains("Quantized")
            }));
        }
    }
    let mut seen = std::collections::BTreeSet::new();
    for (i, path) in models.iter().enumerate() {
        // one file of each model (glTF and GLB copies), each lit by the environments in turn
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        if !seen.insert(stem.clone()) {
            continue;
        }
        let env = &envs[i % envs.len()];
        let (img, mask, _) = product(path, |o| {
            o.width = 32;
            o.height = Some(24);
            o.samples = 2;
            o.environment = Some(EnvironmentDesc {
                file: Some(env.to_string_lossy().into_owned()),
                ..Default::default()
            });
        });
        assert!(img.pixels.iter().all(|p| p.r.is_finite() && p.g.is_finite() && p.b.is_finite()));
        // the environment is seen behind the model, and lights it
        let lit = img.pixels.iter().map(|p| luminance(*p)).sum::<f32>() / img.pixels.len() as f32;
        assert!(lit > 0.01, "{stem} under {}: mean luminance {lit}", env.display());
        if mask.iter().any(|&m| m) {
            let m = mean_where(&img, &mask);
            assert!(m.r.is_finite(), "{stem}");
        }
    }
    assert!(seen.len() >= 10 || models.is_empty(), "models rendered: {seen:?}");
}

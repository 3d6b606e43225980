//! Test support for Sahne: loading the repository's scenes, rendering them deterministically,
//! an image tolerance metric and golden-image comparison with failure artefacts.
//!
//! Golden references are 8-bit sRGB PNGs in `crates/sahne-testkit/golden/`. A render passes when
//! at least 99.9% of its 8-bit channels are within 1 of the reference and none is off by more
//! than 8; on failure, `target/golden/<name>/` gets `actual.png`, `expected.png` and `diff.png`
//! (differences amplified 16 times). `SAHNE_BLESS=1` rewrites the references.
#![deny(missing_docs)]

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use sahne_core::film::Image;
use sahne_core::render::render;
use sahne_scene::{Built, Format};

pub mod animated;
pub mod models;
pub mod nats;

/// The repository's root folder.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap_or_else(|_| PathBuf::from("../.."))
}

/// The folder of real glTF sample models, `shared/gltf/` beside the repository, or `None` (with
/// a notice on stdout, so that a test without it passes visibly skipped) where it is absent.
pub fn gltf_samples() -> Option<PathBuf> {
    let dir = repo_root().join("../shared/gltf");
    if dir.is_dir() {
        Some(dir)
    } else {
        println!("skipped: no sample models at {}", dir.display());
        None
    }
}

/// The folder `shared/NAME` beside the repository (`gltf-more`, `environments`, ...), or `None`
/// with a notice on stdout where it is absent (a clone without `../shared`: the tests that use
/// it only add cases).
pub fn shared_dir(name: &str) -> Option<PathBuf> {
    let dir = repo_root().join("../shared").join(name);
    if dir.is_dir() {
        Some(dir)
    } else {
        println!("skipped: no {}", dir.display());
        None
    }
}

/// Every `.gltf` and `.glb` file under `dir`, in path order.
pub fn gltf_model_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else { continue };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if sahne_io::gltf::is_gltf_path(&p.to_string_lossy()) {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// Loads a scene file from disk with its assets, with the render settings adjusted by `adjust`.
pub fn load_scene(
    path: &Path,
    adjust: impl FnOnce(&mut sahne_scene::SceneDesc),
) -> Result<Built, String> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| format!("{name}: {e}"))?;
    let format = Format::from_path(&name).ok_or("not a scene file")?;
    let mut desc = sahne_scene::parse(&text, format, &name).map_err(|e| e.to_string())?;
    adjust(&mut desc);
    let dir = path.parent().unwrap_or(Path::new("."));
    sahne_scene::build(desc, &sahne_io::DirResolver::new(dir), &name).map_err(|e| e.to_string())
}

/// Loads a scene from text, with assets from `dir`.
pub fn load_text(text: &str, format: Format, dir: &Path) -> Result<Built, String> {
    sahne_scene::load(text, format, "<test>", &sahne_io::DirResolver::new(dir))
        .map_err(|e| e.to_string())
}

/// Renders a built scene on a pool of `threads` threads.
pub fn render_built(built: &Built, threads: usize) -> Image {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("thread pool");
    pool.install(|| {
        render(&built.scene, &built.integrator, &built.settings, &AtomicBool::new(false), &|_| {})
            .expect("not cancelled")
            .0
    })
}

/// How two 8-bit images differ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Difference {
    /// Fraction of channels that differ by more than 1.
    pub fraction_over_one: f64,
    /// The largest difference of any channel.
    pub max: u8,
}

impl Difference {
    /// The golden-image rule: at least 99.9% of channels within 1, none off by more than 8.
    pub fn passes(&self) -> bool {
        self.fraction_over_one <= 0.001 && self.max <= 8
    }
}

/// Compares two RGB8 buffers of equal size.
pub fn compare_rgb8(a: &[u8], b: &[u8]) -> Difference {
    assert_eq!(a.len(), b.len(), "images of different sizes");
    let mut over = 0usize;
    let mut max = 0u8;
    for (x, y) in a.iter().zip(b) {
        let d = x.abs_diff(*y);
        max = max.max(d);
        if d > 1 {
            over += 1;
        }
    }
    Difference { fraction_over_one: over as f64 / a.len().max(1) as f64, max }
}

/// The image as 8-bit sRGB RGB bytes.
pub fn to_rgb8(img: &Image) -> Vec<u8> {
    img.pixels.iter().flat_map(|p| p.to_srgb8()).collect()
}

fn save_rgb8(path: &Path, w: u32, h: u32, rgb: &[u8]) {
    if let Some(d) = path.parent() {
        let _ = std::fs::create_dir_all(d);
    }
    image::save_buffer(path, rgb, w, h, image::ExtendedColorType::Rgb8).expect("write PNG");
}

/// Compares `img` with the golden reference `name` (blessing it when `SAHNE_BLESS=1`), writing
/// artefacts on failure. Returns the difference, or an error that says where to look.
pub fn check_golden(name: &str, img: &Image) -> Result<Difference, String> {
    let golden = Path::new(env!("CARGO_MANIFEST_DIR")).join("golden").join(format!("{name}.png"));
    let actual = to_rgb8(img);
    if std::env::var_os("SAHNE_BLESS").is_some_and(|v| v == "1") {
        save_rgb8(&golden, img.width, img.height, &actual);
        return Ok(Difference { fraction_over_one: 0.0, max: 0 });
    }
    let expected = image::open(&golden)
        .map_err(|e| {
            format!("no reference {} ({e}); run with SAHNE_BLESS=1 to make it", golden.display())
        })?
        .to_rgb8();
    if expected.width() != img.width || expected.height() != img.height {
        return Err(format!(
            "{name}: reference is {}x{}, render is {}x{}",
            expected.width(),
            expected.height(),
            img.width,
            img.height
        ));
    }
    let diff = compare_rgb8(&actual, expected.as_raw());
    if !diff.passes() {
        let out = repo_root().join("target/golden").join(name);
        save_rgb8(&out.join("actual.png"), img.width, img.height, &actual);
        save_rgb8(&out.join("expected.png"), img.width, img.height, expected.as_raw());
        let amplified: Vec<u8> = actual
            .iter()
            .zip(expected.as_raw())
            .map(|(a, b)| a.abs_diff(*b).saturating_mul(16))
            .collect();
        save_rgb8(&out.join("diff.png"), img.width, img.height, &amplified);
        return Err(format!(
            "{name}: {:.3}% of channels differ by more than 1, max difference {}; see {}",
            diff.fraction_over_one * 100.0,
            diff.max,
            out.display()
        ));
    }
    Ok(diff)
}

/// The peak signal-to-noise ratio of two RGB8 buffers of equal size, in dB (PSNR = 10
/// log10(255^2 / MSE)); `f64::INFINITY` for equal buffers.
pub fn psnr_rgb8(a: &[u8], b: &[u8]) -> f64 {
    assert_eq!(a.len(), b.len(), "images of different sizes");
    let se: f64 = a.iter().zip(b).map(|(x, y)| (f64::from(*x) - f64::from(*y)).powi(2)).sum();
    let mse = se / a.len().max(1) as f64;
    if mse == 0.0 {
        f64::INFINITY
    } else {
        10.0 * (255.0f64 * 255.0 / mse).log10()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metric_tolerates_rounding_and_rejects_real_changes() {
        let a = vec![100u8; 3000];
        let mut b = a.clone();
        b[0] = 101;
        b[1] = 103; // one channel of 3000 over 1: 0.033%
        assert!(compare_rgb8(&a, &b).passes());
        b[2] = 120;
        assert!(!compare_rgb8(&a, &b).passes(), "a difference of 20 fails");
        let c: Vec<u8> = a.iter().map(|v| v + 2).collect();
        assert!(!compare_rgb8(&a, &c).passes(), "a shift of 2 everywhere fails");
    }

    #[test]
    fn psnr_is_infinite_for_equal_buffers_and_falls_with_the_error() {
        let a = [10u8, 20, 30, 40];
        assert_eq!(super::psnr_rgb8(&a, &a), f64::INFINITY);
        let near = super::psnr_rgb8(&a, &[11, 20, 30, 40]);
        let far = super::psnr_rgb8(&a, &[60, 20, 30, 40]);
        // one channel of four off by 1: MSE 0.25, 10 log10(255^2 / 0.25) = 54.15 dB
        assert!((near - 54.15).abs() < 0.01, "{near}");
        assert!(far < near);
    }
}

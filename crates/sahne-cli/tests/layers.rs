//! `sahne render --layers DIR`: the layers are written as EXR and PNG, and the colour layers add
//! up to the beauty image.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn sahne(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sahne")).args(args).output().expect("run sahne")
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sahne-layers-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

/// The RGB pixels of an EXR file, and its size.
fn read_exr(path: &Path) -> (usize, usize, Vec<[f32; 3]>) {
    use exr::prelude::*;
    let img = read_first_rgba_layer_from_file(
        path,
        |res, _| (res.width(), res.height(), vec![[0f32; 3]; res.width() * res.height()]),
        |(w, _, px), pos, (r, g, b, _a): (f32, f32, f32, f32)| {
            px[pos.y() * *w + pos.x()] = [r, g, b]
        },
    )
    .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    img.layer_data.channel_data.pixels
}

fn render_with_layers(scene: &str, samples: &str, name: &str) -> (PathBuf, PathBuf) {
    let out = tmp(&format!("{name}.exr"));
    let dir = tmp(&format!("{name}-layers"));
    let o = sahne(&[
        "render",
        repo().join(scene).to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--width",
        "80",
        "--height",
        "60",
        "--samples",
        samples,
        "--layers",
        dir.to_str().unwrap(),
        "-q",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    (out, dir)
}

#[test]
fn layers_add_up_to_the_beauty_image() {
    for (scene, samples, lights) in [("scenes/paper.toml", "2", 3), ("scenes/area.toml", "2", 1)] {
        let name = Path::new(scene).file_stem().unwrap().to_str().unwrap();
        let (out, dir) = render_with_layers(scene, samples, name);
        let manifest: serde_json::Value =
            serde_json::from_slice(&std::fs::read(dir.join("layers.json")).unwrap()).unwrap();
        let sum: Vec<String> = manifest["sum"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap().to_string())
            .collect();
        let n_lights = sum.iter().filter(|s| s.starts_with("light-")).count();
        assert_eq!(n_lights, lights, "{scene}: one layer per light");
        for part in ["ambient", "reflection", "refraction", "background"] {
            assert!(sum.iter().any(|s| s == part), "{scene}: no {part} layer");
        }
        let (w, h, beauty) = read_exr(&out);
        assert_eq!((w, h), (80, 60));
        // the layer render's beauty is the render itself, to the bit
        assert_eq!(read_exr(&dir.join("beauty.exr")).2, beauty, "{scene}: beauty.exr");
        let mut total = vec![[0f32; 3]; w * h];
        for layer in &sum {
            let (lw, lh, px) = read_exr(&dir.join(format!("{layer}.exr")));
            assert_eq!((lw, lh), (w, h));
            let energy: f32 = px.iter().map(|p| p[0] + p[1] + p[2]).sum();
            if scene.contains("paper") {
                assert!(energy > 0.0, "{scene}: the {layer} layer is black");
            }
            for (t, p) in total.iter_mut().zip(&px) {
                for c in 0..3 {
                    t[c] += p[c];
                }
            }
            let png = image::open(dir.join(format!("{layer}.png"))).unwrap();
            assert_eq!((png.width(), png.height()), (80, 60));
        }
        let mut worst = 0f32;
        for (t, b) in total.iter().zip(&beauty) {
            for c in 0..3 {
                worst = worst.max((t[c] - b[c]).abs() / b[c].abs().max(1.0));
            }
        }
        assert!(worst < 1e-5, "{scene}: the layers differ from the beauty image by {worst}");
        // the depth of the ray tree: at least the primary ray, at most max_depth
        let max_depth = manifest["depth"]["max_depth"].as_f64().unwrap() as f32;
        let (_, _, depth) = read_exr(&dir.join("depth.exr"));
        assert!(depth.iter().all(|d| d[0] >= 1.0 && d[0] <= max_depth), "{scene}: depth");
        if scene.contains("paper") {
            assert!(depth.iter().any(|d| d[0] > 2.0), "{scene}: no deep ray trees");
        }
    }
}

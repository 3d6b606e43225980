//! `sahne raytree` on a path traced scene: the sampled path of a pixel's sample, as text and
//! JSON, is the sample that `sahne render` puts in the film.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn sahne(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sahne")).args(args).output().expect("run sahne")
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sahne-raytree-path-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

/// The RGB pixels of an EXR file, and its width.
fn read_exr(path: &Path) -> (usize, Vec<[f32; 3]>) {
    use exr::prelude::*;
    let img = read_first_rgba_layer_from_file(
        path,
        |res, _| (res.width(), vec![[0f32; 3]; res.width() * res.height()]),
        |(w, px), pos, (r, g, b, _a): (f32, f32, f32, f32)| px[pos.y() * *w + pos.x()] = [r, g, b],
    )
    .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    img.layer_data.channel_data.pixels
}

const SIZE: [&str; 6] = ["--width", "24", "--height", "24", "--samples", "4"];

fn raytree(pixel: &str, sample: u32, json: bool) -> Output {
    let scene = repo().join("scenes/cornell.toml");
    let k = sample.to_string();
    let mut args = vec!["raytree", scene.to_str().unwrap(), "--pixel", pixel, "--sample", &k];
    args.extend(SIZE);
    if json {
        args.push("--json");
    }
    sahne(&args)
}

fn rgb(v: &serde_json::Value) -> [f32; 3] {
    let a = v.as_array().unwrap_or_else(|| panic!("not a colour: {v}"));
    [0, 1, 2].map(|i| a[i].as_f64().unwrap() as f32)
}

#[test]
fn raytree_of_a_path_traced_scene_prints_the_films_sampled_path() {
    // the film: `sahne render` with the same size and samples
    let exr = tmp("cornell.exr");
    let scene = repo().join("scenes/cornell.toml");
    let mut args = vec!["render", scene.to_str().unwrap(), "-o", exr.to_str().unwrap(), "-q"];
    args.extend(SIZE);
    let o = sahne(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (w, film) = read_exr(&exr);
    // a pixel of the back wall under the light, and one of the ceiling beside it
    for (x, y) in [(12usize, 14usize), (6, 2)] {
        let pixel = format!("{x},{y}");
        let mut sum = [0f32; 3];
        let mut lights = 0;
        for k in 0..4 {
            let o = raytree(&pixel, k, true);
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
            assert_eq!(v["integrator"], "path");
            let vertices = v["vertices"].as_array().unwrap();
            assert!(!vertices.is_empty(), "the camera ray meets the box");
            assert_eq!(vertices[0]["depth"], 1);
            for vx in vertices {
                if let Some(l) = vx["light"].as_object() {
                    let w = l["weight"].as_f64().unwrap();
                    assert!((0.0..=1.0).contains(&w), "an MIS weight: {w}");
                    assert!(l.contains_key("pdf") && l.contains_key("contribution"));
                    lights += 1;
                }
            }
            assert!(v["end"]["reason"].is_string());
            let r = rgb(&v["radiance"]);
            for c in 0..3 {
                sum[c] += r[c];
            }
        }
        assert!(lights > 0, "pixel {pixel}: some vertex sampled the light");
        let mean = sum.map(|s| s / 4.0);
        let want = film[y * w + x];
        for c in 0..3 {
            assert!(
                (mean[c] - want[c]).abs() <= 1e-5 * want[c].abs().max(1e-3),
                "pixel {pixel}: the mean of its sampled paths {mean:?}, the film {want:?}"
            );
        }
    }
    // the text form: each vertex, its light and BSDF samples, the end, the parts' sum
    let o = raytree("12,14", 1, false);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    for want in ["pixel (12, 14), sample 1 of 4", "vertex 1 depth 1: hit", "light sample:", "MIS"] {
        assert!(text.contains(want), "`{want}` in\n{text}");
    }
    assert!(text.contains("\nend: ") && text.contains("sum of the + parts"), "{text}");
    // a sample the pixel does not have
    assert_eq!(raytree("12,14", 4, false).status.code(), Some(2));
}

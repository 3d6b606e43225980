//! The Cornell box (`scenes/cornell.toml`, benchmark scene S4) under the path tracer, against a
//! converged Mitsuba 3 reference of the same scene and camera at 64x64.
//!
//! The reference is stored small in `crates/sahne-testkit/reference/cornell_64.json`: the mean
//! linear colour of the whole image and of pixel rectangles that each lie fully inside one
//! surface (the five walls and the front faces of the two boxes), with their standard errors;
//! `bench/cornell_reference.py small` made it (the file says with what, when and how many
//! samples) and regenerates it. The rectangles were computed from the geometry (every one of 5x5
//! rays through each pixel of a rectangle, and of its one-pixel border, hits the same surface).
//!
//! Sahne renders the scene `RUNS` times with independent seeds. Pixels are independent (each
//! draws its own random numbers, the box filter is one pixel wide), so the variance of a region's
//! mean is the sum of its pixels' variances over n^2; each pixel's variance is estimated from
//! its `RUNS` values, which gives the error bar n (RUNS - 1) degrees of freedom. A region agrees
//! when, in each channel, |sahne - reference| <= K_SIGMA * sigma + MODEL_TOL * reference, where
//! sigma combines Sahne's and the reference's standard errors and MODEL_TOL allows for what two
//! correct renderers may still differ in (single-precision geometry at the box's edges, the
//! reference's finite samples beyond its error bar). The same comparison must then reject Sahne's
//! means scaled by 0.95 and by 1.05: the test checks that it can see a 5% energy error.
//!
//! `bench/cornell_reference.py check` runs these statistics on Mitsuba images of the same budget,
//! and checks that they reject a light or reflectances 5% off.

use std::path::Path;

use sahne_core::film::Image;
use sahne_testkit::{load_scene, render_built, repo_root};

/// Independent renders (seeds 1..=RUNS).
const RUNS: u64 = 8;
/// Samples per pixel of each render.
const SPP: u32 = 16;
/// Error bars of four standard errors.
const K_SIGMA: f64 = 4.0;
/// The model tolerance: 1% of the reference.
const MODEL_TOL: f64 = 0.01;
/// The energy error the comparison must be able to see.
const ENERGY_ERROR: f64 = 0.05;

/// One region of the reference: a half-open pixel rectangle [x0, x1) x [y0, y1) (x the column,
/// y the row from the top) with the reference's mean and its standard error, per channel.
struct Region {
    name: String,
    rect: [usize; 4],
    mean: [f64; 3],
    stderr: [f64; 3],
}

fn reference() -> (u32, u32, Vec<Region>) {
    let path = repo_root().join("crates/sahne-testkit/reference/cornell_64.json");
    let text = std::fs::read_to_string(&path).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let triple = |x: &serde_json::Value| -> [f64; 3] {
        let a = x.as_array().unwrap();
        [a[0].as_f64().unwrap(), a[1].as_f64().unwrap(), a[2].as_f64().unwrap()]
    };
    let regions = v["regions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            let rect: Vec<usize> = r["rect"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_u64().unwrap() as usize)
                .collect();
            Region {
                name: r["name"].as_str().unwrap().to_string(),
                rect: [rect[0], rect[1], rect[2], rect[3]],
                mean: triple(&r["mean"]),
                stderr: triple(&r["stderr"]),
            }
        })
        .collect();
    (v["width"].as_u64().unwrap() as u32, v["height"].as_u64().unwrap() as u32, regions)
}

fn render(width: u32, height: u32, seed: u64) -> Image {
    let path = repo_root().join("scenes/cornell.toml");
    let built = load_scene(Path::new(&path), |d| {
        d.render.width = width;
        d.render.height = height;
        d.render.samples = SPP;
        d.render.seed = seed;
    })
    .unwrap_or_else(|e| panic!("scenes/cornell.toml: {e}"));
    render_built(&built, 2)
}

/// Sahne's mean of one region over all runs, and its standard error, per channel.
fn region_stats(runs: &[Image], rect: [usize; 4]) -> ([f64; 3], [f64; 3]) {
    let [x0, y0, x1, y1] = rect;
    let k = runs.len() as f64;
    let n = ((x1 - x0) * (y1 - y0)) as f64;
    let (mut sum, mut var) = ([0.0; 3], [0.0; 3]);
    for y in y0..y1 {
        for x in x0..x1 {
            let vals: Vec<[f64; 3]> = runs
                .iter()
                .map(|img| {
                    let c = img.get(x as u32, y as u32);
                    [c.r as f64, c.g as f64, c.b as f64]
                })
                .collect();
            for c in 0..3 {
                let m = vals.iter().map(|v| v[c]).sum::<f64>() / k;
                sum[c] += m;
                // unbiased sample variance of this pixel's runs
                var[c] += vals.iter().map(|v| (v[c] - m).powi(2)).sum::<f64>() / (k - 1.0);
            }
        }
    }
    // Var(region mean) = sum of the pixels' variances of their k-run means, over n^2
    let mean = sum.map(|s| s / n);
    let se = var.map(|v| (v / k).sqrt() / n);
    (mean, se)
}

/// The channels where Sahne's means, scaled by `scale`, fall outside the error bars.
fn disagreements(stats: &[([f64; 3], [f64; 3])], regions: &[Region], scale: f64) -> Vec<String> {
    let mut out = Vec::new();
    for ((mean, se), r) in stats.iter().zip(regions) {
        for c in 0..3 {
            let (m, s) = (mean[c] * scale, se[c] * scale);
            let sigma = s.hypot(r.stderr[c]);
            let tol = K_SIGMA * sigma + MODEL_TOL * r.mean[c].abs();
            if (m - r.mean[c]).abs() > tol {
                out.push(format!(
                    "{}[{}]: sahne {m:.5} (se {s:.5}), mitsuba {:.5} (se {:.5}): off by {:.1} sigma",
                    r.name,
                    ["r", "g", "b"][c],
                    r.mean[c],
                    r.stderr[c],
                    (m - r.mean[c]).abs() / sigma.max(1e-12)
                ));
            }
        }
    }
    out
}

#[test]
fn reference_regions_lie_inside_the_image_and_apart_from_each_other() {
    let (w, h, regions) = reference();
    assert_eq!((w, h), (64, 64));
    assert_eq!(regions[0].name, "all");
    assert_eq!(regions[0].rect, [0, 0, 64, 64]);
    let walls = regions[1..].iter().map(|r| r.name.as_str()).collect::<Vec<_>>();
    for wall in ["floor", "ceiling", "back", "left", "right"] {
        assert!(walls.contains(&wall), "no region for the {wall}: {walls:?}");
    }
    for (i, a) in regions.iter().enumerate().skip(1) {
        let [x0, y0, x1, y1] = a.rect;
        assert!(x0 < x1 && y0 < y1 && x1 <= w as usize && y1 <= h as usize, "{}", a.name);
        assert!(a.mean.iter().all(|m| *m > 0.0) && a.stderr.iter().all(|s| *s > 0.0), "{}", a.name);
        for b in &regions[i + 1..] {
            let [u0, v0, u1, v1] = b.rect;
            let apart = x1 <= u0 || u1 <= x0 || y1 <= v0 || v1 <= y0;
            assert!(apart, "{} and {} overlap", a.name, b.name);
        }
    }
    // the colour of the side walls (red at x = -1 on the left, green at x = +1 on the right)
    let left = &regions.iter().find(|r| r.name == "left").unwrap().mean;
    let right = &regions.iter().find(|r| r.name == "right").unwrap().mean;
    assert!(left[0] > 3.0 * left[1] && right[1] > 2.0 * right[0], "{left:?} {right:?}");
}

#[test]
fn path_traced_cornell_box_matches_mitsuba_within_error_bars_and_sees_a_five_percent_error() {
    let (w, h, regions) = reference();
    let runs: Vec<Image> = (1..=RUNS).map(|seed| render(w, h, seed)).collect();
    let stats: Vec<_> = regions.iter().map(|r| region_stats(&runs, r.rect)).collect();
    let off = disagreements(&stats, &regions, 1.0);
    assert!(off.is_empty(), "Sahne disagrees with Mitsuba 3:\n{}", off.join("\n"));
    for scale in [1.0 - ENERGY_ERROR, 1.0 + ENERGY_ERROR] {
        let off = disagreements(&stats, &regions, scale);
        let all = off.iter().any(|line| line.starts_with("all["));
        assert!(all, "a {scale} energy error would pass unseen: the error bars are too wide");
    }
}

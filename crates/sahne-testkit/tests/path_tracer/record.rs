//! The recorded path (`PathTracer::trace_path`, what `sahne raytree` and the page's inspector
//! show) is the renderer's sample: for every pixel and sample of a few small scenes (the
//! Cornell box, glossy and metal under an area light and an emitting sphere, glass, an
//! environment), the recorded radiances summed in sample order are the film's sums to the bit,
//! each path's parts add up to its radiance, and the throughput goes from vertex to vertex by
//! the recorded BSDF weights and roulette.

use sahne_core::film::Tile;
use sahne_core::integrator::{IntegratorKind, LightOutcome, PathEnd, RayStats, SampledPath};
use sahne_core::math::Rgb;
use sahne_core::render::{pixel_sample, render_tile};
use sahne_scene::Built;
use sahne_testkit::repo_root;

use super::{path_tracer, scene};

/// Counts of what the paths of a scene did, for checking that a scene exercises what it is for.
#[derive(Debug, Default)]
struct Seen {
    paths: u32,
    vertices: u32,
    lit: u32,
    shadowed: u32,
    mis_below_one: u32,
    delta_bsdf: u32,
    transmitted: u32,
    emission: u32,
    environment: u32,
    roulette: u32,
    max_depth: u32,
}

/// Traces every sample of every pixel of the `w x h` image with `samples` samples, recorded,
/// and checks it against the renderer's film; returns what the paths did.
fn check(built: &Built, samples: u32) -> Seen {
    let pt = path_tracer(built);
    let mut settings = built.settings;
    settings.samples = samples;
    let (w, h) = (settings.width, settings.height);
    let tile = Tile { x0: 0, y0: 0, x1: w, y1: h };
    let film = render_tile(&built.scene, &IntegratorKind::Path(pt), &settings, tile, 0..samples);
    let mut seen = Seen::default();
    let mut stats = RayStats::default();
    for y in 0..h {
        for x in 0..w {
            let mut sum = Rgb::BLACK;
            for k in 0..samples {
                let (ray, mut rng) = pixel_sample(&built.scene, &settings, x, y, k);
                let p = pt.trace_path(&built.scene, ray, &mut rng, &mut stats);
                let l = p.radiance;
                if l.r.is_finite() && l.g.is_finite() && l.b.is_finite() {
                    sum += l;
                }
                check_parts(&p, (x, y, k));
                count(&p, &mut seen);
            }
            let film_sum = film.sums[(y * w + x) as usize];
            assert_eq!(
                sum.to_array().map(f32::to_bits),
                film_sum.to_array().map(f32::to_bits),
                "pixel ({x}, {y}): recorded {sum:?}, film {film_sum:?}"
            );
        }
    }
    seen
}

/// The parts of one path add up to its radiance, and the throughput chain holds.
fn check_parts(p: &SampledPath, at: (u32, u32, u32)) {
    let parts = p.sum_of_parts();
    let l = p.radiance;
    for (a, b) in parts.to_array().into_iter().zip(l.to_array()) {
        assert!(
            a == b || (a - b).abs() <= 1e-5 * b.abs().max(1e-3),
            "{at:?}: parts {parts:?} but radiance {l:?}"
        );
    }
    assert!(!p.vertices.is_empty() || p.end.emission().is_some(), "{at:?}: an empty path");
    for (i, pair) in p.vertices.windows(2).enumerate() {
        let (a, b) = (&pair[0], &pair[1]);
        assert_eq!(b.depth, a.depth + 1, "{at:?}: depth from vertex {i}");
        let bs = a.bsdf.unwrap_or_else(|| panic!("{at:?}: vertex {i} went on without a sample"));
        let mut beta = a.throughput * bs.weight;
        if let Some(r) = a.roulette {
            assert!(r.survived, "{at:?}: vertex {i} went on after losing the roulette");
            beta = beta / r.q;
        }
        // inside an attenuating volume the segment's Beer-Lambert factor comes on arrival
        let attenuated =
            !b.front_face && (0..3).all(|c| b.throughput.to_array()[c] <= beta.to_array()[c]);
        assert!(
            beta == b.throughput || attenuated,
            "{at:?}: throughput {beta:?} from vertex {i} but {:?} at {}",
            b.throughput,
            i + 1
        );
    }
    if let Some(last) = p.vertices.last() {
        if p.end == PathEnd::Roulette {
            assert_eq!(last.roulette.map(|r| r.survived), Some(false), "{at:?}");
        }
        if let Some(s) = last.light {
            assert!(s.weight <= 1.0 && s.weight >= 0.0, "{at:?}: light weight {}", s.weight);
        }
    }
}

fn count(p: &SampledPath, s: &mut Seen) {
    s.paths += 1;
    s.vertices += p.vertices.len() as u32;
    for v in &p.vertices {
        if let Some(l) = v.light {
            match l.outcome {
                LightOutcome::Lit => s.lit += 1,
                LightOutcome::Shadowed => s.shadowed += 1,
                _ => {}
            }
            if l.outcome == LightOutcome::Lit && !l.delta && l.weight < 0.999 {
                s.mis_below_one += 1;
            }
        }
        if let Some(b) = v.bsdf {
            s.delta_bsdf += b.delta as u32;
            s.transmitted += b.transmitted as u32;
        }
        s.emission += v.emission.is_some_and(|e| !e.contribution.is_black()) as u32;
    }
    match p.end {
        PathEnd::Escaped { environment: true, .. } => s.environment += 1,
        PathEnd::Roulette => s.roulette += 1,
        PathEnd::MaxDepth => s.max_depth += 1,
        _ => {}
    }
}

#[test]
fn the_recorded_paths_of_the_cornell_box_are_the_films_samples() {
    let text = std::fs::read_to_string(repo_root().join("scenes/cornell.toml")).unwrap();
    let text = text.replace("width = 512", "width = 20").replace("height = 512", "height = 20");
    let built = scene(&text);
    let s = check(&built, 3);
    assert!(s.vertices > 2 * s.paths, "deep paths: {s:?}");
    assert!(s.lit > 0 && s.shadowed > 0 && s.mis_below_one > 0, "{s:?}");
    assert!(s.emission > 0 && s.roulette > 0 && s.max_depth > 0, "{s:?}");
}

#[test]
fn the_recorded_paths_of_glossy_and_metal_surfaces_are_the_films_samples() {
    let built = scene(
        r#"
version = 1
[render]
width = 16
height = 16
samples = 4
integrator = "path"
max_depth = 4
seed = 7
[camera]
position = [0, 1.5, 3]
look_at = [0, 0.3, 0]
fov = 60
[[objects]]
type = "plane"
normal = [0, 1, 0]
material = { model = "pbr", base_color = [0.5, 0.5, 0.5], roughness = 0.3 }
[[objects]]
type = "sphere"
center = [-0.6, 0.5, 0]
radius = 0.5
material = { model = "pbr", base_color = [0.9, 0.7, 0.5], metallic = 1, roughness = 0.2 }
[[objects]]
type = "sphere"
center = [0.8, 1.6, -1.2]
radius = 0.25
material = { emission = [20, 18, 15] }
[[lights]]
type = "area"
position = [0, 2.5, -1.5]
u = [0.5, 0, 0]
v = [0, 0, 0.5]
intensity = 10
"#,
    );
    let s = check(&built, 4);
    assert!(s.lit > 0 && s.shadowed > 0 && s.mis_below_one > 0 && s.emission > 0, "{s:?}");
}

#[test]
fn the_recorded_paths_through_glass_are_the_films_samples() {
    let built = scene(
        r#"
version = 1
[render]
width = 16
height = 16
samples = 4
integrator = "path"
max_depth = 6
seed = 3
[camera]
position = [0, 1, 3]
look_at = [0, 0.5, 0]
fov = 50
[[objects]]
type = "plane"
normal = [0, 1, 0]
material = { color = [0.8, 0.8, 0.8], diffuse = 1 }
[[objects]]
type = "sphere"
center = [-0.5, 0.5, 0]
radius = 0.5
material = { model = "pbr", base_color = [1, 1, 1], transmission = 1, roughness = 0, thickness = 1, attenuation_color = [0.9, 0.5, 0.5], attenuation_distance = 1 }
[[objects]]
type = "sphere"
center = [0.6, 0.4, 0.3]
radius = 0.4
material = { model = "pbr", base_color = [1, 1, 1], transmission = 1, roughness = 0.4 }
[[lights]]
type = "point"
position = [2, 4, 3]
intensity = 30
[[lights]]
type = "area"
position = [-1, 3, -1]
u = [0.6, 0, 0]
v = [0, 0, 0.6]
intensity = 8
"#,
    );
    let s = check(&built, 4);
    assert!(s.delta_bsdf > 0 && s.transmitted > 0 && s.lit > 0, "{s:?}");
}

#[test]
fn the_recorded_paths_under_an_environment_are_the_films_samples() {
    let built = scene(
        r#"
version = 1
[render]
width = 16
height = 16
samples = 4
integrator = "path"
max_depth = 4
[camera]
position = [0, 1, 3]
look_at = [0, 0.5, 0]
fov = 60
[environment]
type = "studio"
[[objects]]
type = "plane"
normal = [0, 1, 0]
material = { model = "pbr", base_color = [0.6, 0.6, 0.6], roughness = 0.8 }
[[objects]]
type = "sphere"
center = [0, 0.5, 0]
radius = 0.5
material = { model = "pbr", base_color = [0.95, 0.95, 0.95], metallic = 1, roughness = 0.3 }
"#,
    );
    let s = check(&built, 4);
    assert!(s.environment > 0 && s.lit > 0 && s.mis_below_one > 0, "{s:?}");
}

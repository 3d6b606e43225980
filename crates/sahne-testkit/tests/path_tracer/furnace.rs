//! White furnaces through the whole integrator: a unit sphere inside a constant environment of
//! radiance 1, seen by the camera. Nothing may come back brighter than the light around it; a
//! lossless material (Lambert of albedo 1, smooth glass) looks exactly like the environment; a
//! lobe that loses energy to single scattering (rough GGX) loses exactly what its BSDF loses.
//!
//! The sphere is convex, so light reflected off it leaves for the environment at once: a pixel
//! of an opaque sphere is the BSDF's directional albedo at that pixel's `wo`. The test measures
//! that albedo from the BSDF itself (the mean of `f / pdf` over its own samples, at the same
//! hit points), and the integrator's pixels must agree with it: this is the single-scattering
//! loss the bsdf module's furnace tests measured, here at every angle the sphere shows.

use sahne_core::render::pixel_sample;
use sahne_core::sampler::Rng;

use super::{agree, grey, path_tracer, region, scene, Stat, K_SIGMA};

/// 32x32 pixels; the sphere (angular radius 14.5 degrees from 4 away) covers the central 20x20
/// of a 32-degree field of view: the region below lies inside it.
const RECT: [u32; 4] = [8, 8, 24, 24];
const SPP: u32 = 32;

fn furnace_scene(material: &str, seed: u64) -> sahne_scene::Built {
    scene(&format!(
        r#"
version = 1
[render]
width = 32
height = 32
integrator = "path"
max_depth = 32
seed = {seed}
[camera]
position = [0, 0, 4]
look_at = [0, 0, 0]
fov = 32
[environment]
color = [1, 1, 1]
[[objects]]
type = "sphere"
center = [0, 0, 0]
radius = 1
material = {material}
"#
    ))
}

/// The mean over the region of the BSDF's directional albedo at each camera ray's hit: `n`
/// samples of `f / pdf` a pixel sample.
fn bsdf_albedo(built: &sahne_scene::Built, spp: u32, n: u32) -> Stat {
    let scene = &built.scene;
    let mut settings = built.settings;
    settings.samples = spp;
    let mut s = Stat::default();
    let [x0, y0, x1, y1] = RECT;
    for y in y0..y1 {
        for x in x0..x1 {
            for k in 0..spp {
                let (ray, _) = pixel_sample(scene, &settings, x, y, k);
                let hit = scene.intersect(&ray, f32::INFINITY).expect("the region sees the sphere");
                let m = scene.material_of(hit.prim);
                let si = scene.interaction(&ray, &hit, m.needs_uv());
                let sp = m.at(&si);
                let mut rng = Rng::new(99, (y * 32 + x) as u64, k as u64);
                let mut a = 0.0;
                for _ in 0..n {
                    let uc = rng.next_f32();
                    if let Some(b) = sp.bsdf.sample(-ray.dir, uc, rng.next_vec2()) {
                        if b.pdf > 0.0 {
                            a += grey(b.f / b.pdf);
                        }
                    }
                }
                s.add(a / n as f64);
            }
        }
    }
    s
}

/// Renders the furnace and checks that it is at most 1; returns the region's mean and error.
fn furnace(name: &str, material: &str, seed: u64) -> (sahne_scene::Built, f64, f64) {
    let built = furnace_scene(material, seed);
    let r = region(&built, &path_tracer(&built), RECT, SPP);
    println!("{name}: mean {:.5} +- {:.5}", r.mean, r.se);
    assert!(r.mean <= 1.0 + K_SIGMA * r.se + 1e-3, "{name}: {} +- {} above 1", r.mean, r.se);
    (built, r.mean, r.se)
}

#[test]
fn a_white_lambert_sphere_in_a_white_furnace_disappears() {
    for (name, m) in [
        ("whitted diffuse 1", r#"{ color = [1, 1, 1], diffuse = 1, ambient = 0 }"#),
        ("pbr lambert", r#"{ model = "pbr", metallic = 0, roughness = 1, specular = 0 }"#),
    ] {
        let (_, mean, se) = furnace(name, m, 1);
        assert!(agree(mean, se, 1.0, 0.0, 1e-3), "{name}: {mean} +- {se}, not 1");
    }
}

#[test]
fn smooth_and_rough_glass_spheres_in_a_white_furnace_keep_their_energy() {
    // smooth glass loses nothing; rough glass loses to single scattering at each of its (at
    // least two) crossings: the bsdf module measured >= 0.87 a crossing at roughness 0.6
    for (name, roughness, lo) in
        [("smooth", 0.0, 1.0), ("rough 0.3", 0.3, 0.9), ("rough 0.6", 0.6, 0.7)]
    {
        let m = format!(
            r#"{{ model = "pbr", base_color = [1, 1, 1], roughness = {roughness}, transmission = 1, thickness = 1 }}"#
        );
        let (_, mean, se) = furnace(name, &m, 2);
        if lo == 1.0 {
            assert!(agree(mean, se, 1.0, 0.0, 2e-3), "{name}: {mean} +- {se}, not 1");
        } else {
            assert!(mean > lo, "{name}: {mean} +- {se} loses more than single scattering");
        }
    }
}

#[test]
fn opaque_lobes_in_a_white_furnace_lose_exactly_what_their_bsdf_loses() {
    for (name, m, lossless) in [
        ("ggx conductor 0.2", r#"{ model = "pbr", metallic = 1, roughness = 0.2 }"#, false),
        ("ggx conductor 0.8", r#"{ model = "pbr", metallic = 1, roughness = 0.8 }"#, false),
        (
            "sheen over white diffuse",
            r#"{ model = "pbr", roughness = 1, specular = 0, sheen_color = [1, 1, 1], sheen_roughness = 0.5 }"#,
            false,
        ),
        (
            "sheen alone",
            r#"{ model = "pbr", base_color = [0, 0, 0], specular = 0, sheen_color = [1, 1, 1], sheen_roughness = 0.3 }"#,
            false,
        ),
        (
            "clearcoat over white diffuse",
            r#"{ model = "pbr", roughness = 1, specular = 0, clearcoat = 1, clearcoat_roughness = 0.3 }"#,
            false,
        ),
        ("pbr lambert", r#"{ model = "pbr", metallic = 0, roughness = 1, specular = 0 }"#, true),
    ] {
        let (built, mean, se) = furnace(name, m, 3);
        let a = bsdf_albedo(&built, 4, 64);
        println!("{name}: bsdf albedo {:.5} +- {:.5}", a.mean(), a.se());
        assert!(
            agree(mean, se, a.mean(), a.se(), 2e-3),
            "{name}: the integrator gives {mean} +- {se}, the BSDF's albedo is {} +- {}",
            a.mean(),
            a.se()
        );
        if lossless {
            assert!(agree(mean, se, 1.0, 0.0, 1e-3), "{name}: {mean} +- {se}, not 1");
        }
    }
}

//! Multiple importance sampling: a glossy plane lit by a small bright emitter (an area light, an
//! emitting sphere, emitting triangles) and by a sharp environment (one small bright patch).
//! Light sampling alone, BSDF sampling alone and MIS are each unbiased, so each region of the
//! image has the same mean under all three within error bars; MIS is never much noisier than
//! the worse of the two, and far less noisy than it where they differ. Environment importance
//! sampling and uniform sampling of the sphere give the same image, importance sampling with a
//! lower variance.

use sahne_core::film::Image;
use sahne_core::integrator::{EnvSampling, PathTracer, Strategy};
use sahne_core::light::environment::{direction_to_uv, Environment};
use sahne_core::math::{Rgb, Vec3};
use sahne_scene::Built;

use super::{agree, path_tracer, region, scene, Region};

/// 16x16 pixels in 2x2 regions of 8x8.
const SIZE: u32 = 16;
const SPP: u32 = 128;

const GLOSSY: &str = r#"{ model = "pbr", base_color = [0.5, 0.5, 0.5], roughness = 0.3 }"#;
const METAL: &str =
    r#"{ model = "pbr", base_color = [0.9, 0.7, 0.5], metallic = 1, roughness = 0.5 }"#;

/// A plane of `material` seen from above at an angle, with `emitter` (TOML) above and behind
/// the point where the camera sees its mirror image.
fn plane_scene(material: &str, emitter: &str, seed: u64) -> Built {
    scene(&format!(
        r#"
version = 1
[render]
width = {SIZE}
height = {SIZE}
integrator = "path"
max_depth = 5
seed = {seed}
[camera]
position = [0, 1.5, 3]
look_at = [0, 0, 0.3]
fov = 60
[[objects]]
type = "plane"
normal = [0, 1, 0]
material = {material}
{emitter}
"#
    ))
}

/// A 0.5 x 0.5 area light at height 2.5 above z = -1.5, of radiance 40.
const AREA: &str = r#"
[[lights]]
type = "area"
position = [0, 2.5, -1.5]
u = [0.5, 0, 0]
v = [0, 0, 0.5]
intensity = 10
"#;

/// A sphere of radius 0.3 there, of radiance 40.
const SPHERE: &str = r#"
[[objects]]
type = "sphere"
center = [0, 2.5, -1.5]
radius = 0.3
material = { model = "pbr", base_color = [0, 0, 0], specular = 0, emission = [40, 40, 40] }
"#;

/// Two triangles facing down making the same square as `AREA`, of radiance 40.
const TRIANGLES: &str = r#"
[[objects]]
type = "triangle"
vertices = [[-0.25, 2.5, -1.75], [0.25, 2.5, -1.75], [0.25, 2.5, -1.25]]
material = { model = "pbr", base_color = [0, 0, 0], specular = 0, emission = [40, 40, 40] }
[[objects]]
type = "triangle"
vertices = [[-0.25, 2.5, -1.75], [0.25, 2.5, -1.25], [-0.25, 2.5, -1.25]]
material = { model = "pbr", base_color = [0, 0, 0], specular = 0, emission = [40, 40, 40] }
"#;

fn with(base: PathTracer, strategy: Strategy, env_sampling: EnvSampling) -> PathTracer {
    PathTracer { strategy, env_sampling, ..base }
}

/// The 2x2 regions rendered with `pt`.
fn regions(built: &Built, pt: &PathTracer) -> Vec<Region> {
    let h = SIZE / 2;
    [[0, 0, h, h], [h, 0, SIZE, h], [0, h, h, SIZE], [h, h, SIZE, SIZE]]
        .iter()
        .map(|&rect| region(built, pt, rect, SPP))
        .collect()
}

/// Checks that light sampling, BSDF sampling and MIS agree on every region; returns the summed
/// per-sample variances (light, BSDF, MIS).
fn three_strategies_agree(name: &str, built: &Built) -> [f64; 3] {
    let base = path_tracer(built);
    let env = EnvSampling::Importance;
    let light = regions(built, &with(base, Strategy::LightOnly, env));
    let bsdf = regions(built, &with(base, Strategy::BsdfOnly, env));
    let mis = regions(built, &with(base, Strategy::Mis, env));
    let mut var = [0.0; 3];
    for (i, ((l, b), m)) in light.iter().zip(&bsdf).zip(&mis).enumerate() {
        println!(
            "{name} region {i}: light {:.5} +- {:.5} (var {:.4}), bsdf {:.5} +- {:.5} (var {:.4}), \
             mis {:.5} +- {:.5} (var {:.4})",
            l.mean, l.se, l.var, b.mean, b.se, b.var, m.mean, m.se, m.var
        );
        assert!(m.mean > 0.0, "{name} region {i}: black");
        for (what, x) in [("light sampling", l), ("bsdf sampling", b)] {
            assert!(
                agree(x.mean, x.se, m.mean, m.se, 0.0),
                "{name} region {i}: {what} gives {} +- {}, MIS {} +- {}",
                x.mean,
                x.se,
                m.mean,
                m.se
            );
        }
        assert!(agree(l.mean, l.se, b.mean, b.se, 0.0), "{name} region {i}: {l:?} vs {b:?}");
        // MIS is not noisier than the worse of the two strategies anywhere
        assert!(
            m.var <= 1.1 * l.var.max(b.var),
            "{name} region {i}: MIS variance {} above light {} and bsdf {}",
            m.var,
            l.var,
            b.var
        );
        var[0] += l.var;
        var[1] += b.var;
        var[2] += m.var;
    }
    println!(
        "{name}: variance light / mis {:.2}, bsdf / mis {:.2}",
        var[0] / var[2],
        var[1] / var[2]
    );
    var
}

#[test]
fn light_bsdf_and_mis_sampling_agree_under_a_small_area_light() {
    for (name, m) in [("glossy", GLOSSY), ("metal", METAL)] {
        let [l, b, m] =
            three_strategies_agree(&format!("{name} + area light"), &plane_scene(m, AREA, 1));
        // over the image, MIS is well below the worse strategy
        assert!(m < 0.8 * l.max(b), "{name}: {m} vs {l}, {b}");
    }
}

#[test]
fn light_bsdf_and_mis_sampling_agree_under_an_emitting_sphere_and_triangles() {
    for (name, e) in [("sphere", SPHERE), ("triangles", TRIANGLES)] {
        for (mname, m) in [("glossy", GLOSSY), ("metal", METAL)] {
            let [l, b, m] =
                three_strategies_agree(&format!("{mname} + {name}"), &plane_scene(m, e, 2));
            assert!(m < 0.8 * l.max(b), "{mname} + {name}: {m} vs {l}, {b}");
        }
    }
}

/// An equirectangular environment of radiance 0.05, but for a 2x2-texel patch of radiance
/// `bright` towards `towards`.
fn sharp_environment(towards: Vec3, bright: f32) -> Environment {
    let (w, h) = (64u32, 32u32);
    let mut pixels = vec![Rgb::splat(0.05); (w * h) as usize];
    let uv = direction_to_uv(towards.normalize());
    let (cx, cy) = ((uv.x * w as f32) as u32, (uv.y * h as f32) as u32);
    for y in cy..cy + 2 {
        for x in cx..cx + 2 {
            pixels[(y.min(h - 1) * w + x % w) as usize] = Rgb::splat(bright);
        }
    }
    Environment::from_image(Image { width: w, height: h, pixels }, 1.0, 0.0)
}

/// The plane under the sharp environment, the patch where the camera sees its mirror image.
fn environment_scene(material: &str, seed: u64) -> Built {
    let mut built = plane_scene(material, "", seed);
    let env = sharp_environment(Vec3::new(0.0, 0.643, -0.766), 300.0);
    built.scene.set_environment(Some(env), false);
    built
}

#[test]
fn light_bsdf_and_mis_sampling_agree_under_a_sharp_environment() {
    for (name, m) in [("glossy", GLOSSY), ("metal", METAL)] {
        let [l, b, m] =
            three_strategies_agree(&format!("{name} + environment"), &environment_scene(m, 3));
        assert!(m < 0.8 * l.max(b), "{name}: {m} vs {l}, {b}");
    }
}

#[test]
fn environment_importance_sampling_matches_uniform_sampling_with_less_variance() {
    let diffuse = r#"{ model = "pbr", base_color = [0.8, 0.8, 0.8], roughness = 1, specular = 0 }"#;
    for (name, m) in [("diffuse", diffuse), ("glossy", GLOSSY)] {
        let built = environment_scene(m, 4);
        let base = path_tracer(&built);
        for strategy in [Strategy::LightOnly, Strategy::Mis] {
            let imp = regions(&built, &with(base, strategy, EnvSampling::Importance));
            let uni = regions(&built, &with(base, strategy, EnvSampling::Uniform));
            let (mut vi, mut vu) = (0.0, 0.0);
            for (i, (a, b)) in imp.iter().zip(&uni).enumerate() {
                println!(
                    "{name} {strategy:?} region {i}: importance {:.5} +- {:.5} (var {:.4}), \
                     uniform {:.5} +- {:.5} (var {:.4})",
                    a.mean, a.se, a.var, b.mean, b.se, b.var
                );
                assert!(
                    agree(a.mean, a.se, b.mean, b.se, 0.0),
                    "{name} {strategy:?} region {i}: importance {a:?}, uniform {b:?}"
                );
                vi += a.var;
                vu += b.var;
            }
            println!("{name} {strategy:?}: variance uniform / importance {:.2}", vu / vi);
            assert!(vi < 0.5 * vu, "{name} {strategy:?}: importance {vi}, uniform {vu}");
        }
    }
}

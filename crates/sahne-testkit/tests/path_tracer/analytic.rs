//! Known answers: a Lambertian plane of albedo rho (radiance `rho E / pi` under irradiance E)
//! under a constant environment (E = pi L above a plane: `rho L`), a point light
//! (`E = I cos / d^2`) and a directional light (`E = E_perp cos`).

use std::f64::consts::PI;

use sahne_core::math::Vec3;

use super::{agree, along, path_tracer, ray_to, region, scene};

const RHO: f64 = 0.6;

/// The plane y = 0 of albedo `RHO`, as a "pbr" and as a "whitted" material.
const PLANES: [(&str, &str); 2] = [
    ("pbr", r#"{ model = "pbr", base_color = [0.6, 0.6, 0.6], roughness = 1, specular = 0 }"#),
    ("whitted", r#"{ color = [0.6, 0.6, 0.6], diffuse = 1, ambient = 0 }"#),
];

fn plane_scene(material: &str, extra: &str) -> sahne_scene::Built {
    scene(&format!(
        r#"
version = 1
[render]
width = 16
height = 16
integrator = "path"
max_depth = 5
[camera]
position = [0, 2, 2]
look_at = [0, 0, 0]
fov = 40
[[objects]]
type = "plane"
normal = [0, 1, 0]
material = {material}
{extra}
"#
    ))
}

#[test]
fn a_diffuse_plane_under_a_constant_environment_reflects_rho_times_l() {
    let l = 0.7;
    for (name, m) in PLANES {
        let built = plane_scene(m, "[environment]\ncolor = [0.7, 0.7, 0.7]\nvisible = false\n");
        let r = region(&built, &path_tracer(&built), [0, 0, 16, 16], 64);
        println!("{name}: {:.5} +- {:.5}, expected {:.5}", r.mean, r.se, RHO * l);
        assert!(agree(r.mean, r.se, RHO * l, 0.0, 1e-4), "{name}: {r:?}, expected {}", RHO * l);
        // and the test sees a 2% error
        assert!(!agree(r.mean, r.se, 1.02 * RHO * l, 0.0, 1e-4), "{name}: {r:?} too noisy");
    }
}

#[test]
fn a_point_light_above_a_lambert_plane_gives_i_cos_over_d2_rho_over_pi() {
    let (i, d) = (5.0, 2.0);
    for (name, m) in PLANES {
        let built =
            plane_scene(m, "[[lights]]\ntype = \"point\"\nposition = [0, 2, 0]\nintensity = 5\n");
        let pt = path_tracer(&built);
        for x in [0.0f64, 0.5, 1.5, 3.0] {
            let s = along(&built, &pt, ray_to([0.0, 2.0, 2.0], [x as f32, 0.0, 0.0]), 8, 1);
            let r2 = x * x + d * d;
            let expected = i * (d / r2.sqrt()) / r2 * RHO / PI;
            println!("{name} x {x}: {:.6} +- {:.6}, expected {expected:.6}", s.mean(), s.se());
            assert!((s.mean() - expected).abs() < 1e-4 * expected, "{name} x {x}: {s:?}");
        }
    }
}

#[test]
fn a_directional_light_on_a_lambert_plane_gives_e_cos_rho_over_pi() {
    let e = 3.0;
    let to_light = Vec3::new(1.0, 2.0, -0.5).normalize();
    for (name, m) in PLANES {
        let light =
            "[[lights]]\ntype = \"directional\"\ndirection = [-1, -2, 0.5]\nintensity = 3\n";
        let built = plane_scene(m, light);
        let pt = path_tracer(&built);
        for x in [0.0f32, -1.0, 2.0] {
            let s = along(&built, &pt, ray_to([0.0, 2.0, 2.0], [x, 0.0, 0.3]), 8, 2);
            let expected = e * to_light.y as f64 * RHO / PI;
            println!("{name} x {x}: {:.6}, expected {expected:.6}", s.mean());
            assert!((s.mean() - expected).abs() < 1e-4 * expected, "{name} x {x}: {s:?}");
        }
    }
}

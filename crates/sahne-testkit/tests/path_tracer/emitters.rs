//! Emitting surfaces against known irradiance: under a white Lambertian plane (radiance
//! `E / pi`), an emitting sphere, an area light of the same irradiance, one emitting square of
//! two triangles and the same square cut into many small triangles all give what the formulas
//! say, and so each other: this checks sampling by area and its conversion to solid angle.

use std::f64::consts::PI;

use super::{agree, along, path_tracer, ray_to, scene, Stat};

/// Height of the emitters' centres above the plane.
const H: f64 = 2.0;
/// Side of the square emitters.
const A: f64 = 1.0;

const WHITE: &str = r#"{ model = "pbr", base_color = [1, 1, 1], roughness = 1, specular = 0 }"#;

fn lit_plane(emitters: &str) -> sahne_scene::Built {
    scene(&format!(
        r#"
version = 1
[render]
integrator = "path"
max_depth = 5
[[objects]]
type = "plane"
normal = [0, 1, 0]
material = {WHITE}
{emitters}
"#
    ))
}

/// The irradiance at the foot of the axis of a square of side `a` and radiance `l` parallel to
/// the plane at height `h`: four corner-aligned rectangles of X = Y = a / (2h), each pi L times
/// the form factor (1 / 2pi) [X / sqrt(1 + X^2) atan(Y / sqrt(1 + X^2)) + (X <-> Y)] (Howell's
/// catalogue of configuration factors, B-3; Siegel and Howell, "Thermal Radiation Heat
/// Transfer").
fn square_irradiance(a: f64, h: f64, l: f64) -> f64 {
    let x = a / (2.0 * h);
    let s = (1.0 + x * x).sqrt();
    4.0 * (l / 2.0) * 2.0 * (x / s) * (x / s).atan()
}

/// The irradiance at a point at distance `h` from the centre of a sphere of radius `r` and
/// radiance `l`, on the axis and facing it: `pi L (r / h)^2` (the sphere's projected disc subtends
/// sin^2 of its half-angle, r / h).
fn sphere_irradiance(r: f64, h: f64, l: f64) -> f64 {
    PI * l * (r / h) * (r / h)
}

/// Estimates at the origin and beside it, seen from the side (no emitter in the way).
fn at_points(built: &sahne_scene::Built, n: u32, seed: u64) -> Vec<Stat> {
    let pt = path_tracer(built);
    [[0.0f32, 0.0, 0.0], [0.7, 0.0, 0.4], [-1.5, 0.0, 0.9]]
        .iter()
        .map(|&p| along(built, &pt, ray_to([3.0, 1.0, 0.0], p), n, seed))
        .collect()
}

/// The emitting square of side `a` at height `h` cut into `k x k` cells of two triangles each,
/// facing down, of radiance `l`.
fn square_of_triangles(k: usize, l: f64) -> String {
    let mut s = String::new();
    let c = A / k as f64;
    for i in 0..k {
        for j in 0..k {
            let (x0, z0) = (-A / 2.0 + i as f64 * c, -A / 2.0 + j as f64 * c);
            let (x1, z1) = (x0 + c, z0 + c);
            // counter-clockwise seen from below: the front face looks down
            for v in [[[x0, z0], [x1, z0], [x1, z1]], [[x0, z0], [x1, z1], [x0, z1]]] {
                s += &format!(
                    "[[objects]]\ntype = \"triangle\"\nvertices = [[{}, {H}, {}], [{}, {H}, {}], [{}, {H}, {}]]\n\
                     material = {{ model = \"pbr\", base_color = [0, 0, 0], specular = 0, emission = [{l}, {l}, {l}] }}\n",
                    v[0][0], v[0][1], v[1][0], v[1][1], v[2][0], v[2][1]
                );
            }
        }
    }
    s
}

#[test]
fn a_sphere_light_and_an_area_light_of_the_same_irradiance_light_a_point_alike() {
    let (r, l) = (0.5, 8.0);
    let e = sphere_irradiance(r, H, l);
    // the square area light of the same irradiance at the origin: radiance intensity / area
    let l_area = e / square_irradiance(A, H, 1.0);
    let sphere = lit_plane(&format!(
        "[[objects]]\ntype = \"sphere\"\ncenter = [0, {H}, 0]\nradius = {r}\n\
         material = {{ model = \"pbr\", base_color = [0, 0, 0], specular = 0, emission = [{l}, {l}, {l}] }}\n"
    ));
    let area = lit_plane(&format!(
        "[[lights]]\ntype = \"area\"\nposition = [0, {H}, 0]\nu = [{A}, 0, 0]\nv = [0, 0, {A}]\nintensity = {}\n",
        l_area * A * A
    ));
    // the sphere is sampled by the cone it fills, the square by area
    let s = at_points(&sphere, 20_000, 7);
    let a = at_points(&area, 20_000, 2);
    let expected = e / PI;
    println!(
        "sphere {:.5} +- {:.5}, area {:.5} +- {:.5}, expected {expected:.5}",
        s[0].mean(),
        s[0].se(),
        a[0].mean(),
        a[0].se()
    );
    assert!(agree(s[0].mean(), s[0].se(), expected, 0.0, 1e-3), "sphere: {:?}", s[0]);
    assert!(agree(a[0].mean(), a[0].se(), expected, 0.0, 1e-3), "area: {:?}", a[0]);
    // a 3% error in either would show
    assert!(!agree(s[0].mean(), s[0].se(), 1.03 * expected, 0.0, 1e-3), "too noisy: {:?}", s[0]);
    assert!(!agree(a[0].mean(), a[0].se(), 1.03 * expected, 0.0, 1e-3), "too noisy: {:?}", a[0]);
}

#[test]
fn a_mesh_of_many_small_emitting_triangles_lights_like_one_big_square() {
    let l = 5.0;
    let one = lit_plane(&square_of_triangles(1, l));
    let many = lit_plane(&square_of_triangles(8, l));
    let (a, b) = (at_points(&one, 20_000, 3), at_points(&many, 20_000, 4));
    let expected = square_irradiance(A, H, l) / PI;
    for (i, (x, y)) in a.iter().zip(&b).enumerate() {
        println!(
            "point {i}: 2 triangles {:.5} +- {:.5}, 128 triangles {:.5} +- {:.5}",
            x.mean(),
            x.se(),
            y.mean(),
            y.se()
        );
        assert!(agree(x.mean(), x.se(), y.mean(), y.se(), 1e-3), "point {i}: {x:?} vs {y:?}");
    }
    println!("expected at the origin {expected:.5}");
    for (name, s) in [("2 triangles", a[0]), ("128 triangles", b[0])] {
        assert!(agree(s.mean(), s.se(), expected, 0.0, 1e-3), "{name}: {s:?}, expected {expected}");
    }
}

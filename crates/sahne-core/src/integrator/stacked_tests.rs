//! Layered surfaces under the Whitted integrator, against the colours POV-Ray 3.7 gives the
//! same layers (a plane facing the camera, 16-bit linear renders read back, `assumed_gamma 1`,
//! `ambient_light 1`, a green background). POV-Ray's pigments with transmit `t` or filter `f`
//! are Sahne's layers with `transparency = f + t`, `filter = f / (f + t)` and, as the SDL
//! reader writes them, ambient and diffuse scaled by `1 - f - t`.

use std::sync::Arc;

use glam::Vec3;

use super::{Integrator, RayStats, Whitted};
use crate::camera::Camera;
use crate::geometry::Ray;
use crate::light::Light;
use crate::material::{Layering, Material, WhittedMaterial};
use crate::math::Rgb;
use crate::primitive::Primitive;
use crate::sampler::Rng;
use crate::scene::{Scene, SceneParts};
use crate::shape::{Plane, Shape};
use crate::texture::{grey, Pattern, SeeThrough, Texture};

const ORANGE: Rgb = Rgb::new(1.0, 0.5, 0.0);
const BLUE: Rgb = Rgb::new(0.0, 0.0, 1.0);

/// A material of colour `c` with ambient `ka` and diffuse `kd` and nothing else.
fn mat(c: Rgb, ka: f32, kd: f32) -> WhittedMaterial {
    WhittedMaterial { color: Texture::Constant(c), ambient: ka, diffuse: kd, ..Default::default() }
}

/// A layer POV-Ray would write `rgbft <c, f, t>` with ambient `ka` and diffuse `kd`.
fn pov_layer(c: Rgb, f: f32, t: f32, ka: f32, kd: f32) -> WhittedMaterial {
    let kt = f + t;
    WhittedMaterial {
        transparency: kt,
        filter: if kt > 0.0 { f / kt } else { 0.0 },
        ..mat(c, ka * (1.0 - kt), kd * (1.0 - kt))
    }
}

/// The colour seen straight at the plane z = 0 carrying `m`, lit from `to_light`.
fn seen(m: WhittedMaterial, to_light: Vec3) -> Rgb {
    let camera =
        Camera::new(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y, 0.5, 0.0, 1.0, 4, 4).unwrap();
    let scene = Scene::new(SceneParts {
        primitives: vec![Primitive {
            shape: Shape::Plane(Plane { point: Vec3::ZERO, normal: Vec3::Z }),
            material: 0,
            object: 0,
        }],
        meshes: vec![],
        materials: vec![Material::Whitted(m)],
        lights: vec![Light::Directional { to_light: to_light.normalize(), intensity: Rgb::WHITE }],
        camera,
        background: Rgb::new(0.0, 1.0, 0.0),
        ambient: Rgb::WHITE,
        objects: vec![],
    });
    let ray = Ray::new(Vec3::new(0.01, 0.02, 5.0), -Vec3::Z);
    let w = Whitted { max_depth: 5 };
    w.radiance(&scene, ray, &mut Rng::new(1, 2, 3), &mut RayStats::default())
}

fn close(a: Rgb, b: [f32; 3]) {
    let d = (a.r - b[0]).abs().max((a.g - b[1]).abs()).max((a.b - b[2]).abs());
    assert!(d < 1e-4, "{a:?} != {b:?}");
}

fn layered(bottom: WhittedMaterial, upper: Vec<WhittedMaterial>) -> WhittedMaterial {
    WhittedMaterial { layers: upper, ..bottom }
}

#[test]
fn a_transmitting_layer_shows_the_one_below_in_proportion() {
    // rgb <1, 0.5, 0> under rgbt <0, 0, 1, 0.5>, both `ambient 1 diffuse 0`: POV-Ray 0.5 0.25 0.5
    let m = layered(mat(ORANGE, 1.0, 0.0), vec![pov_layer(BLUE, 0.0, 0.5, 1.0, 0.0)]);
    close(seen(m, Vec3::Z), [0.5, 0.25, 0.5]);
}

#[test]
fn a_filtering_layer_tints_the_one_below() {
    // under rgbf <0, 0, 1, 0.5>: POV-Ray 0 0 0.5; under rgbft <0, 0, 1, 0.3, 0.3>: 0.3 0.15 0.4
    let m = layered(mat(ORANGE, 1.0, 0.0), vec![pov_layer(BLUE, 0.5, 0.0, 1.0, 0.0)]);
    close(seen(m, Vec3::Z), [0.0, 0.0, 0.5]);
    let m = layered(mat(ORANGE, 1.0, 0.0), vec![pov_layer(BLUE, 0.3, 0.3, 1.0, 0.0)]);
    close(seen(m, Vec3::Z), [0.3, 0.15, 0.4]);
}

#[test]
fn three_layers_compose_from_the_top() {
    // rgb <1, 0.5, 0> (ambient 0.2 diffuse 0.5, lit along the normal), rgbt <0, 0, 1, 0.5> and
    // rgbf <1, 1, 0, 0.5> (ambient 1): POV-Ray 0.675 0.5875 0
    let m = layered(
        mat(ORANGE, 0.2, 0.5),
        vec![
            pov_layer(BLUE, 0.0, 0.5, 1.0, 0.0),
            pov_layer(Rgb::new(1.0, 1.0, 0.0), 0.5, 0.0, 1.0, 0.0),
        ],
    );
    close(seen(m, Vec3::Z), [0.675, 0.5875, 0.0]);
}

#[test]
fn a_lower_layers_reflection_is_not_weighted_by_the_layers_above() {
    // the bottom `reflection 0.2` under rgbt <0, 0, 1, 0.8>: POV-Ray 0.56 0.48 0 (the green
    // background reflected at 0.2, not 0.2 x 0.8)
    let bottom = WhittedMaterial { reflection: 0.2, ..mat(ORANGE, 0.2, 0.5) };
    let m = layered(bottom, vec![pov_layer(BLUE, 0.0, 0.8, 0.0, 0.0)]);
    close(seen(m, Vec3::Z), [0.56, 0.48, 0.0]);
}

#[test]
fn a_lower_layers_highlight_is_weighted_by_what_passes_the_layers_above() {
    // `phong 0.5 phong_size 1` lit at 45 degrees under rgbt 0.5: POV-Ray 0.1768 (0.3536 alone)
    let bottom = WhittedMaterial { specular: 0.5, shininess: 1.0, ..mat(ORANGE, 0.0, 0.0) };
    let light = Vec3::new(1.0, 0.0, 1.0);
    close(seen(bottom.clone(), light), [0.3536, 0.3536, 0.3536]);
    let m = layered(bottom, vec![pov_layer(BLUE, 0.0, 0.5, 0.0, 0.0)]);
    close(seen(m, light), [0.1768, 0.1768, 0.1768]);
}

fn constant_see_through(kt: f32, filter: f32) -> Option<Arc<SeeThrough>> {
    let pattern = Arc::new(grey(Pattern::Gradient(Vec3::X)));
    Some(Arc::new(SeeThrough { pattern, map: vec![(0.0, kt, filter)] }))
}

#[test]
fn a_see_through_map_scales_the_ambient_and_lets_the_rest_through() {
    // a colour map entry rgbt <0, 0, 1, 0.5> with `ambient 1`: POV-Ray 0 0.5 0.5
    let m = WhittedMaterial { see_through: constant_see_through(0.5, 0.0), ..mat(BLUE, 1.0, 0.0) };
    close(seen(m, Vec3::Z), [0.0, 0.5, 0.5]);
}

#[test]
fn a_blended_layer_weights_its_reflection_too() {
    // a blend of a quarter red under three quarters of a blue mirror (reflection 0.4):
    // 0.75 blue + 0.25 red + 0.75 x 0.4 of the green background
    let top = WhittedMaterial {
        reflection: 0.4,
        see_through: constant_see_through(0.25, 0.0),
        ..mat(BLUE, 1.0, 0.0)
    };
    let m = WhittedMaterial {
        layering: Layering::Blended,
        ..layered(mat(Rgb::new(1.0, 0.0, 0.0), 1.0, 0.0), vec![top.clone()])
    };
    close(seen(m, Vec3::Z), [0.25, 0.3, 0.75]);
    let stacked = layered(mat(Rgb::new(1.0, 0.0, 0.0), 1.0, 0.0), vec![top]);
    close(seen(stacked, Vec3::Z), [0.25, 0.4, 0.75]);
}

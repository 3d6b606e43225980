//! Surfaces that cast no shadow (POV-Ray's `no_shadow`) under the Whitted integrator: a floor
//! under a sphere is lit as if the sphere were not there, whichever shadow walk is taken.

use glam::Vec3;

use super::{Integrator, RayStats, Whitted};
use crate::camera::Camera;
use crate::geometry::Ray;
use crate::light::Light;
use crate::material::{Material, WhittedMaterial};
use crate::math::Rgb;
use crate::primitive::Primitive;
use crate::sampler::Rng;
use crate::scene::{Scene, SceneParts};
use crate::shape::{Plane, Shape, Sphere};

/// The colour of the floor right under a sphere lit from above, the sphere made of `ball`.
fn floor_under(ball: WhittedMaterial) -> Rgb {
    let camera =
        Camera::new(Vec3::new(0.0, 5.0, 5.0), Vec3::ZERO, Vec3::Y, 0.8, 0.0, 1.0, 4, 4).unwrap();
    let floor = WhittedMaterial { ambient: 0.0, diffuse: 1.0, ..Default::default() };
    let scene = Scene::new(SceneParts {
        primitives: vec![
            Primitive {
                shape: Shape::Plane(Plane { point: Vec3::ZERO, normal: Vec3::Y }),
                material: 0,
                object: 0,
            },
            Primitive {
                shape: Shape::Sphere(Sphere { center: Vec3::new(0.0, 2.0, 0.0), radius: 0.5 }),
                material: 1,
                object: 1,
            },
        ],
        meshes: vec![],
        materials: vec![Material::Whitted(floor), Material::Whitted(ball)],
        lights: vec![Light::Point {
            position: Vec3::new(0.0, 10.0, 0.0),
            intensity: Rgb::WHITE,
            falloff: crate::light::Falloff::None,
        }],
        camera,
        background: Rgb::BLACK,
        ambient: Rgb::BLACK,
        objects: vec![],
    });
    // a ray down onto the floor beside the sphere's foot, slanted so that it misses the sphere
    let ray = Ray::new(Vec3::new(1.0, 1.0, 0.0), Vec3::new(-1.0, -1.0, 0.0).normalize());
    Whitted { max_depth: 3 }.radiance(&scene, ray, &mut Rng::new(1, 2, 3), &mut RayStats::default())
}

#[test]
fn a_surface_without_shadow_lets_the_light_reach_the_floor() {
    let opaque = floor_under(WhittedMaterial::default());
    assert!(opaque.r < 1e-6, "{opaque:?}");
    let none = floor_under(WhittedMaterial { no_shadow: true, ..Default::default() });
    assert!((none.r - 1.0).abs() < 1e-4, "{none:?}");
    // the tinted walk (filtered shadows) passes it too
    let tinted = WhittedMaterial {
        no_shadow: true,
        filter_shadows: true,
        transparency: 0.5,
        filter: 1.0,
        color: crate::texture::Texture::Constant(Rgb::new(1.0, 0.0, 0.0)),
        ..Default::default()
    };
    let t = floor_under(tinted);
    assert!((t.g - 1.0).abs() < 1e-4, "{t:?}");
}

//! Surfaces hidden from some rays under the Whitted integrator: one that casts no shadow
//! (POV-Ray's `no_shadow`) leaves a floor under it lit as if it were not there, whichever shadow
//! walk is taken; one not seen in mirrors (`no_reflection`) or by the camera (`no_image`) is
//! passed by those rays and seen by the others.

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

/// A floor (the plane y = 0) of material `floor` under a ball of material `ball` (radius 0.5,
/// centred 2 above it), lit by `lights`, on `background`, in `ambient` light.
fn floor_and_ball(
    floor: WhittedMaterial,
    ball: WhittedMaterial,
    lights: Vec<Light>,
    background: Rgb,
    ambient: Rgb,
) -> Scene {
    let camera =
        Camera::new(Vec3::new(0.0, 5.0, 5.0), Vec3::ZERO, Vec3::Y, 0.8, 0.0, 1.0, 4, 4).unwrap();
    Scene::new(SceneParts {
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
        lights,
        camera,
        background,
        ambient,
        objects: vec![],
    })
}

/// The colour of the floor right under a sphere lit from above, the sphere made of `ball`.
fn floor_under(ball: WhittedMaterial) -> Rgb {
    let floor = WhittedMaterial { ambient: 0.0, diffuse: 1.0, ..Default::default() };
    let light = Light::Point {
        position: Vec3::new(0.0, 10.0, 0.0),
        intensity: Rgb::WHITE,
        falloff: crate::light::Falloff::None,
    };
    let scene = floor_and_ball(floor, ball, vec![light], Rgb::BLACK, Rgb::BLACK);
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

/// What a camera ray straight at a red sphere and one at a mirror floor under it (towards the
/// sphere's reflection) see, the sphere made of `ball`; the background is blue.
fn seen_and_mirrored(ball: WhittedMaterial) -> (Rgb, Rgb) {
    let mirror =
        WhittedMaterial { ambient: 0.0, diffuse: 0.0, reflection: 1.0, ..Default::default() };
    let scene = floor_and_ball(mirror, ball, vec![], Rgb::new(0.0, 0.0, 1.0), Rgb::WHITE);
    let look = |o: Vec3, target: Vec3| {
        let ray = Ray::new(o, (target - o).normalize());
        let mut rng = Rng::new(1, 2, 3);
        Whitted { max_depth: 3 }.radiance(&scene, ray, &mut rng, &mut RayStats::default())
    };
    let eye = Vec3::new(0.0, 2.0, 6.0);
    // the sphere's centre seen directly, and mirrored in the floor (its image at y = -2)
    (look(eye, Vec3::new(0.0, 2.0, 0.0)), look(eye, Vec3::new(0.0, -2.0, 0.0)))
}

#[test]
fn surfaces_hidden_from_mirrors_or_the_camera_are_passed_by_those_rays_alone() {
    let red = WhittedMaterial {
        ambient: 1.0,
        diffuse: 0.0,
        color: crate::texture::Texture::Constant(Rgb::new(1.0, 0.0, 0.0)),
        ..Default::default()
    };
    let red_or_blue = |c: Rgb| {
        let is =
            |r: f32, b: f32| (c.r - r).abs() < 1e-4 && c.g.abs() < 1e-4 && (c.b - b).abs() < 1e-4;
        if is(1.0, 0.0) {
            "red"
        } else if is(0.0, 1.0) {
            "blue"
        } else {
            panic!("{c:?}")
        }
    };
    let look = |m: WhittedMaterial| {
        let (seen, mirrored) = seen_and_mirrored(m);
        (red_or_blue(seen), red_or_blue(mirrored))
    };
    assert_eq!(look(red.clone()), ("red", "red"));
    assert_eq!(look(WhittedMaterial { no_reflection: true, ..red.clone() }), ("red", "blue"));
    // the camera ray passes the sphere, and its mirror image still shows
    assert_eq!(look(WhittedMaterial { no_image: true, ..red.clone() }), ("blue", "red"));
    let both = WhittedMaterial { no_image: true, no_reflection: true, ..red };
    assert_eq!(look(both), ("blue", "blue"));
}

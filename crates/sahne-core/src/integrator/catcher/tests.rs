use super::*;
use crate::camera::Camera;
use crate::integrator::Sample;
use crate::light::environment::Environment;
use crate::light::Light;
use crate::material::Material;
use crate::primitive::Primitive;
use crate::scene::SceneParts;
use crate::shape::{Plane, Shape, Sphere};

const BACKGROUND: Rgb = Rgb::new(0.3, 0.5, 0.7);

/// A unit sphere centred 2 above a catching floor (y = 0, material 1), lit by `lights` and,
/// when given, a constant environment of that radiance (unseen: camera rays see the
/// background).
fn scene(lights: Vec<Light>, sky: Option<f32>, transparent: bool) -> Scene {
    let camera =
        Camera::new(Vec3::new(0.0, 1.0, 6.0), Vec3::ZERO, Vec3::Y, 0.8, 0.0, 6.0, 8, 8).unwrap();
    let mut s = Scene::new(SceneParts {
        primitives: vec![
            Primitive {
                shape: Shape::Sphere(Sphere { center: Vec3::new(0.0, 2.0, 0.0), radius: 1.0 }),
                material: 0,
                object: 0,
            },
            Primitive {
                shape: Shape::Plane(Plane { point: Vec3::ZERO, normal: Vec3::Y }),
                material: 1,
                object: 1,
            },
        ],
        meshes: vec![],
        materials: vec![Material::default(), Material::default()],
        lights,
        camera,
        background: if transparent { Rgb::BLACK } else { BACKGROUND },
        ambient: Rgb::BLACK,
        objects: vec![],
    });
    if let Some(l) = sky {
        s.set_environment(Some(Environment::constant(Rgb::splat(l))), false);
    }
    s.set_shadow_catchers(&[1]);
    s.set_transparent_background(transparent);
    s
}

fn sun() -> Vec<Light> {
    vec![Light::Directional { to_light: Vec3::Y, intensity: Rgb::WHITE }]
}

/// The camera sample that looks at floor point `p` from 6 in front of it and 0.5 up (clear of
/// the sphere), with the generator of seed `k`.
fn look_at(scene: &Scene, p: Vec3, k: u64) -> Sample {
    let eye = p + Vec3::new(0.0, 0.5, 6.0);
    let ray = Ray::new(eye, (p - eye).normalize());
    let mut rng = Rng::new(11, 3, k);
    PathTracer::new(5).li_sample(scene, ray, &mut rng, &mut RayStats::default())
}

/// The catcher's terms summed over `n` camera samples at `p`.
fn summed(scene: &Scene, p: Vec3, n: u64) -> CatcherSample {
    let mut sum = CatcherSample::default();
    for k in 0..n {
        let s = look_at(scene, p, k);
        let c = s.catcher.expect("the camera ray meets the catcher");
        sum.add(&c);
    }
    sum
}

#[test]
fn far_from_the_sphere_the_catcher_is_exactly_the_background() {
    let s = scene(sun(), None, false);
    for k in 0..16 {
        let sample = look_at(&s, Vec3::new(3.0, 0.0, 0.5), k);
        assert_eq!(sample.alpha, 1.0);
        assert_eq!(sample.rgb, Rgb::BLACK, "all of the colour is the catcher's");
        assert_eq!(sample.flattened(), BACKGROUND);
    }
}

#[test]
fn under_the_sphere_the_sun_casts_a_black_shadow() {
    let s = scene(sun(), None, false);
    let c = summed(&s, Vec3::new(0.2, 0.0, -0.3), 8);
    assert!(c.without.max_channel() > 0.0);
    assert_eq!(c.with, Rgb::BLACK);
    assert_eq!(c.colour(), Rgb::BLACK);
    assert!((c.behind.b - BACKGROUND.b * 8.0).abs() < 1e-5, "what is behind, 8 times");
}

#[test]
fn under_a_uniform_sky_the_shadow_ratio_is_that_of_the_spherical_cap() {
    // a sphere of radius a whose centre is d away, at angle alpha from the floor's normal,
    // hides a cap of half-angle asin(a / d) of a uniform sky: its irradiance is
    // pi L sin^2 cos(alpha) (the cap lies wholly above the horizon), of the sky's pi L
    let s = scene(vec![], Some(1.0), false);
    for (p, expected) in [(Vec3::ZERO, 0.75), (Vec3::new(1.5, 0.0, 0.0), 1.0 - 0.16 * 0.8)] {
        // 16000 light samples: a standard error of about 0.007 in the ratio
        let c = summed(&s, p, 4000);
        let r = c.luminance_ratio();
        assert!((r - expected).abs() < 0.025, "at {p}: {r}, expected {expected}");
        assert!((c.colour().b / c.behind.b - r).abs() < 1e-5, "grey light: one ratio");
    }
}

#[test]
fn on_a_transparent_background_the_shadow_becomes_alpha_and_the_rest_vanishes() {
    let s = scene(sun(), Some(0.2), true);
    let far = summed(&s, Vec3::new(3.0, 0.0, 0.5), 64);
    let under = summed(&s, Vec3::ZERO, 64);
    for c in [far, under] {
        assert_eq!(c.behind, Rgb::BLACK);
        assert_eq!(c.colour(), Rgb::BLACK, "the catcher adds no colour");
    }
    // far away the sky is hidden in part, the sun not at all: a faint shadow
    assert!(far.alpha() / 64.0 < 0.05, "{}", far.alpha() / 64.0);
    // under the sphere the sun (most of the light: 1 against the sky's 0.2 pi) is hidden
    let a = under.alpha() / 64.0;
    assert!(a > 0.7 && a < 1.0, "{a}");
    let sample = look_at(&s, Vec3::ZERO, 0);
    assert_eq!(sample.alpha, 0.0, "coverage comes from the catcher's part alone");
    // a camera ray that leaves the scene is uncovered and black
    let up = Ray::new(Vec3::new(0.0, 5.0, 6.0), Vec3::new(0.0, 0.6, -0.8));
    let mut rng = Rng::new(1, 2, 3);
    let miss = PathTracer::new(5).li_sample(&s, up, &mut rng, &mut RayStats::default());
    assert_eq!(miss, Sample { rgb: Rgb::BLACK, alpha: 0.0, catcher: None });
}

#[test]
fn a_catcher_seen_by_any_ray_but_the_camera_ray_is_its_material() {
    // a ray that starts on the sphere (as after a bounce, depth > 1) is not a camera ray; here
    // the path tracer's own camera ray hits the sphere and its paths meet the floor as a surface
    let s = scene(sun(), Some(0.5), false);
    let ray = Ray::new(Vec3::new(0.0, 2.0, 6.0), -Vec3::Z);
    let mut rng = Rng::new(5, 6, 7);
    let hit_sphere = PathTracer::new(5).li_sample(&s, ray, &mut rng, &mut RayStats::default());
    assert!(hit_sphere.catcher.is_none());
    assert_eq!(hit_sphere.alpha, 1.0);
    assert!(hit_sphere.rgb.max_channel() > 0.0);
}

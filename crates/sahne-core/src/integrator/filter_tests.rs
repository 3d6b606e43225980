//! Texture filtering seen in images: a tiled floor to the horizon, rendered with one sample per
//! pixel, against many point-sampled samples per pixel (the pixel's true mean).

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use glam::{Vec2, Vec3};

use super::{Integrator, PathTracer, Whitted};
use crate::camera::Camera;
use crate::film::Image;
use crate::light::Light;
use crate::material::{Material, WhittedMaterial};
use crate::math::Rgb;
use crate::primitive::Primitive;
use crate::render::{render, RenderSettings};
use crate::scene::{Scene, SceneParts};
use crate::shape::{Plane, Shape};
use crate::texture::{FilterMode, Texture};

/// Which pixels an error is measured over.
type Keep = Box<dyn Fn(u32, u32) -> bool>;

const W: u32 = 96;
const H: u32 = 64;

/// A 16 x 16 image of 4 x 4 black and white tiles.
fn tiles() -> Arc<Image> {
    let px = (0..16 * 16)
        .map(|i| if ((i % 16) / 4 + (i / 16) / 4) % 2 == 0 { Rgb::WHITE } else { Rgb::BLACK })
        .collect();
    Arc::new(Image::from_pixels(16, 16, px))
}

/// A floor of tiles (a quarter metre each) to the horizon under a low camera; with `mirror`, a
/// mirror across the view 3 m ahead, facing the camera.
fn floor_scene(mirror: bool) -> Scene {
    let camera = Camera::new(
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(0.0, 0.7, -10.0),
        Vec3::Y,
        50f32.to_radians(),
        0.0,
        1.0,
        W,
        H,
    )
    .unwrap();
    let floor = WhittedMaterial {
        color: Texture::Image { image: tiles(), scale: Vec2::splat(0.5) },
        ambient: 0.0,
        diffuse: 1.0,
        specular: 0.0,
        ..WhittedMaterial::default()
    };
    let chrome = WhittedMaterial {
        color: Texture::Constant(Rgb::BLACK),
        ambient: 0.0,
        diffuse: 0.0,
        specular: 0.0,
        reflection: 1.0,
        ..WhittedMaterial::default()
    };
    let mut primitives = vec![Primitive {
        shape: Shape::Plane(Plane { point: Vec3::ZERO, normal: Vec3::Y }),
        material: 0,
        object: 0,
    }];
    if mirror {
        primitives.push(Primitive {
            shape: Shape::Plane(Plane { point: Vec3::new(0.0, 0.0, -3.0), normal: Vec3::Z }),
            material: 1,
            object: 1,
        });
    }
    Scene::new(SceneParts {
        primitives,
        meshes: vec![],
        materials: vec![Material::Whitted(floor), Material::Whitted(chrome)],
        lights: vec![Light::Directional { to_light: Vec3::Y, intensity: Rgb::WHITE }],
        camera,
        background: Rgb::BLACK,
        ambient: Rgb::BLACK,
        objects: vec![],
    })
}

fn image(scene: &Scene, integrator: &impl Integrator, samples: u32) -> Image {
    let settings = RenderSettings { width: W, height: H, samples, seed: 7, tile_size: 16 };
    render(scene, integrator, &settings, &AtomicBool::new(false), &|_| {}).unwrap().0
}

/// The RMSE of `a` against `b` (green channel) over the pixels `keep` selects.
fn rmse(a: &Image, b: &Image, keep: impl Fn(u32, u32) -> bool) -> f32 {
    let (mut s, mut n) = (0.0f64, 0usize);
    for y in 0..H {
        for x in 0..W {
            if keep(x, y) {
                let d = (a.get(x, y).g - b.get(x, y).g) as f64;
                s += d * d;
                n += 1;
            }
        }
    }
    assert!(n > 100, "{n} pixels");
    (s / n as f64).sqrt() as f32
}

/// The rows of the floor between 6 and 60 metres away.
fn far_rows(scene: &Scene) -> impl Fn(u32, u32) -> bool {
    let c = scene.camera();
    let (near, far) = (c.project(Vec3::new(0.0, 0.0, -6.0)), c.project(Vec3::new(0.0, 0.0, -60.0)));
    let (y0, y1) = (far.unwrap().y, near.unwrap().y);
    move |_, y| (y as f32 + 0.5) > y0 && (y as f32 + 0.5) < y1
}

fn shimmer(integrator: &impl Integrator, mirror: bool, keep: &dyn Fn(&Scene) -> Keep) -> [f32; 3] {
    let mut point = floor_scene(mirror);
    point.set_texture_filter(FilterMode::Bilinear);
    let reference = image(&point, integrator, 64);
    let point1 = image(&point, integrator, 1);
    let mut filtered = floor_scene(mirror);
    let keep = keep(&filtered);
    let mut out = [rmse(&point1, &reference, &keep), 0.0, 0.0];
    for (i, mode) in [FilterMode::Trilinear, FilterMode::Ewa].into_iter().enumerate() {
        filtered.set_texture_filter(mode);
        out[i + 1] = rmse(&image(&filtered, integrator, 1), &reference, &keep);
    }
    out
}

#[test]
fn a_filtered_floor_at_one_sample_is_much_closer_to_the_pixels_mean_than_a_point_sampled_one() {
    let whitted = Whitted { max_depth: 3 };
    let keep = |s: &Scene| Box::new(far_rows(s)) as Keep;
    let [point, trilinear, ewa] = shimmer(&whitted, false, &keep);
    println!("whitted floor: {point} {trilinear} {ewa}");
    assert!(point > 0.15, "the point-sampled floor shimmers: {point}");
    assert!(trilinear * 2.0 < point, "trilinear {trilinear} vs point {point}");
    assert!(ewa * 2.0 < point, "EWA {ewa} vs point {point}");
    // the path tracer: the same footprints at the camera's first hit
    let [point, trilinear, ewa] = shimmer(&PathTracer::new(3), false, &keep);
    println!("path floor: {point} {trilinear} {ewa}");
    assert!(trilinear * 2.0 < point && ewa * 2.0 < point, "{point} {trilinear} {ewa}");
}

#[test]
fn the_floor_in_a_mirror_is_filtered_through_the_reflection() {
    // a mirror 3 m ahead: the far rows see the floor behind the camera in it, as far away as
    // the floor ahead would be without it; only reflected footprints filter it
    let keep = |s: &Scene| Box::new(far_rows(s)) as Keep;
    let [point, trilinear, ewa] = shimmer(&Whitted { max_depth: 3 }, true, &keep);
    println!("whitted mirror: {point} {trilinear} {ewa}");
    assert!(point > 0.15, "the point-sampled floor shimmers in the mirror: {point}");
    assert!(trilinear * 2.0 < point && ewa * 2.0 < point, "{point} {trilinear} {ewa}");
    let [point, trilinear, ewa] = shimmer(&PathTracer::new(3), true, &keep);
    println!("path mirror: {point} {trilinear} {ewa}");
    assert!(trilinear * 2.0 < point && ewa * 2.0 < point, "{point} {trilinear} {ewa}");
}

#[test]
fn scenes_without_images_follow_no_differentials() {
    let mut s = floor_scene(false);
    assert!(s.filters_textures());
    s.set_texture_filter(FilterMode::Bilinear);
    assert!(!s.filters_textures());
    let plain = Scene::new(SceneParts {
        primitives: vec![],
        meshes: vec![],
        materials: vec![Material::default()],
        lights: vec![],
        camera: s.camera().clone(),
        background: Rgb::BLACK,
        ambient: Rgb::BLACK,
        objects: vec![],
    });
    assert!(!plain.filters_textures());
}

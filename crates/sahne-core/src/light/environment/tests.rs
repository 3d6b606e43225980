//! Tests of the environment light: the lookup convention, rotation, sampling against the
//! density, the estimator, and the built-in studio.

use std::f32::consts::PI;

use glam::{Vec2, Vec3};

use super::*;
use crate::sampler::Rng;
use crate::sampling::{chi_square, chi_square_limit};

/// An image whose texel `(x, y)` has the value `(x, y, 1)`, so that a lookup tells which
/// texel it read.
fn indexed(w: u32, h: u32) -> Image {
    let pixels =
        (0..h).flat_map(|y| (0..w).map(move |x| Rgb::new(x as f32, y as f32, 1.0))).collect();
    Image::from_pixels(w, h, pixels)
}

/// A dim image with a small, very bright spot, a texel of 0 inside the spot and a black band.
fn peaked() -> Image {
    let (w, h) = (64, 32);
    let mut img = Image::from_pixels(w, h, vec![Rgb::new(0.1, 0.12, 0.08); (w * h) as usize]);
    for (x, y, v) in [(40, 10, 900.0), (41, 10, 1200.0), (40, 11, 0.0), (41, 11, 700.0)] {
        img.pixels[(y * w + x) as usize] = Rgb::new(v, 0.8 * v, 0.5 * v);
    }
    for x in 0..w {
        img.pixels[(20 * w + x) as usize] = Rgb::BLACK;
    }
    img.pixels[(3 * w + 7) as usize] = Rgb::new(f32::NAN, -4.0, f32::INFINITY);
    img
}

/// The integral of `f` over the unit sphere by the midpoint rule in (theta, phi), with
/// `d omega = sin theta d theta d phi`.
fn sphere_integral(n_theta: usize, n_phi: usize, mut f: impl FnMut(Vec3) -> f64) -> f64 {
    let (dt, dp) = (std::f64::consts::PI / n_theta as f64, std::f64::consts::TAU / n_phi as f64);
    let mut sum = 0.0;
    for i in 0..n_theta {
        let theta = (i as f64 + 0.5) * dt;
        for j in 0..n_phi {
            let phi = (j as f64 + 0.5) * dp;
            let d = Vec3::new(
                (theta.sin() * phi.cos()) as f32,
                theta.cos() as f32,
                (theta.sin() * phi.sin()) as f32,
            );
            sum += f(d) * theta.sin() * dt * dp;
        }
    }
    sum
}

#[test]
fn one_bright_texel_lies_where_the_format_says() {
    let (w, h, tx, ty) = (64u32, 32u32, 40u32, 10u32);
    let mut img = Image::new(w, h);
    let bright = Rgb::new(5.0, 3.0, 1.0);
    img.pixels[(ty * w + tx) as usize] = bright;
    let env = Environment::from_image(img, 1.0, 0.0);
    // the texel's centre, and the direction the format gives it, solved by hand:
    // v = 0.5 - asin(y) / pi, u = 0.5 + atan2(z, x) / (2 pi)
    let (u, v) = ((tx as f32 + 0.5) / w as f32, (ty as f32 + 0.5) / h as f32);
    let y = (PI * (0.5 - v)).sin();
    let phi = 2.0 * PI * (u - 0.5);
    let r = (1.0 - y * y).sqrt();
    let d = Vec3::new(r * phi.cos(), y, r * phi.sin());
    assert_eq!(env.radiance(d), bright);
    assert!((direction_to_uv(d) - Vec2::new(u, v)).length() < 1e-5);
    assert!((uv_to_direction(Vec2::new(u, v)) - d).length() < 1e-5);
    // the only texel with light: every sample lands in it and brings its radiance
    let mut rng = Rng::new(3, 1, 4);
    for _ in 0..1000 {
        let s = env.sample(rng.next_vec2()).unwrap();
        assert_eq!(s.radiance, bright);
        assert_eq!(env.radiance(s.wi), bright);
        let uv = direction_to_uv(s.wi);
        assert_eq!(((uv.x * w as f32) as u32, (uv.y * h as f32) as u32), (tx, ty));
        assert!((env.pdf(s.wi) / s.pdf - 1.0).abs() < 1e-3);
    }
}

#[test]
fn the_centre_is_plus_x_three_quarters_is_plus_z_and_the_top_is_plus_y() {
    // an 8 x 4 image: columns of 1/8 in u, rows of 1/4 in v
    let env = Environment::from_image(indexed(8, 4), 1.0, 0.0);
    let at = |x: f32, y: f32, z: f32| env.radiance(Vec3::new(x, y, z).normalize());
    // just past +x, below the horizon: u = 0.5 + a little, v = 0.5 + a little
    assert_eq!(at(1.0, -0.1, 0.1), Rgb::new(4.0, 2.0, 1.0));
    // just past +z (towards -x): u = 0.75 + a little
    assert_eq!(at(-0.1, -0.1, 1.0), Rgb::new(6.0, 2.0, 1.0));
    // just past -z: u = 0.25 + a little; just above the horizon: the row above the centre
    assert_eq!(at(0.1, 0.1, -1.0), Rgb::new(2.0, 1.0, 1.0));
    // up is the top row, down the bottom row
    assert_eq!(at(0.1, 1.0, 0.1).g, 0.0);
    assert_eq!(at(0.1, -1.0, 0.1).g, 3.0);
    // the axes themselves map to the format's coordinates
    for (d, uv) in [(Vec3::X, (0.5, 0.5)), (Vec3::Z, (0.75, 0.5)), (Vec3::NEG_Z, (0.25, 0.5))] {
        assert!((direction_to_uv(d) - Vec2::from(uv)).length() < 1e-6, "{d}");
    }
    assert_eq!(direction_to_uv(Vec3::Y).y, 0.0);
    assert_eq!(direction_to_uv(Vec3::NEG_Y).y, 1.0);
}

#[test]
fn rotation_turns_plus_z_towards_plus_x_by_the_right_hand_rule() {
    let img = indexed(8, 4);
    let still = Environment::from_image(img.clone(), 1.0, 0.0);
    let turned = Environment::from_image(img, 1.0, PI / 2.0);
    let at = |e: &Environment, x: f32, y: f32, z: f32| e.radiance(Vec3::new(x, y, z).normalize());
    // what was seen just past +z is seen just past +x after a quarter turn: R(90)(-0.1, y, 1)
    // = (1, y, 0.1); and what was seen towards +x is seen towards R(90)(+x) = -z
    assert_eq!(at(&turned, 1.0, -0.1, 0.1), at(&still, -0.1, -0.1, 1.0));
    assert_eq!(at(&turned, 0.1, -0.1, -1.0), at(&still, 1.0, -0.1, 0.1));
    // any angle: what was seen towards d is seen towards R(a) d, for every texel centre
    let a = 0.3f32;
    let env_a = Environment::from_image(indexed(8, 4), 1.0, a);
    let rot =
        |d: Vec3| Vec3::new(d.x * a.cos() + d.z * a.sin(), d.y, d.z * a.cos() - d.x * a.sin());
    for y in 0..4 {
        for x in 0..8 {
            let d = uv_to_direction(Vec2::new((x as f32 + 0.5) / 8.0, (y as f32 + 0.5) / 4.0));
            assert_eq!(env_a.radiance(rot(d)), still.radiance(d), "texel ({x}, {y})");
            assert!((env_a.pdf(rot(d)) - still.pdf(d)).abs() <= 1e-4 * still.pdf(d));
        }
    }
    // samples are turned with the image
    let mut rng = Rng::new(5, 5, 5);
    for _ in 0..200 {
        let s = env_a.sample(rng.next_vec2()).unwrap();
        assert!((s.wi.length() - 1.0).abs() < 1e-5);
        assert_eq!(env_a.radiance(s.wi), s.radiance);
    }
}

#[test]
fn samples_follow_the_density_by_chi_square_on_the_sphere() {
    // columns aligned with the phi bins (a rotation of 3 columns keeps them aligned)
    let env = Environment::from_image(peaked(), 1.0, 2.0 * PI * 3.0 / 64.0);
    let (nc, np) = (16usize, 32usize);
    let n = 300_000u64;
    let mut counts = vec![0u64; nc * np];
    let mut rng = Rng::new(17, 0, 0);
    for _ in 0..n {
        let Some(s) = env.sample(rng.next_vec2()) else { continue };
        let c = (((1.0 - s.wi.y) / 2.0 * nc as f32) as usize).min(nc - 1);
        let phi = s.wi.z.atan2(s.wi.x).rem_euclid(2.0 * PI);
        let p = ((phi / (2.0 * PI) * np as f32) as usize).min(np - 1);
        counts[c * np + p] += 1;
    }
    // expected counts: the density integrated over each bin (cos theta from 1 - 2c/nc), by the
    // midpoint rule in theta (64 steps) and phi (4 steps)
    let mut expected = vec![0.0f64; nc * np];
    for c in 0..nc {
        let t0 = (1.0 - 2.0 * c as f64 / nc as f64).acos();
        let t1 = (1.0 - 2.0 * (c + 1) as f64 / nc as f64).acos();
        for p in 0..np {
            let (steps_t, steps_p) = (64, 4);
            let (dt, dp) =
                ((t1 - t0) / steps_t as f64, std::f64::consts::TAU / (np * steps_p) as f64);
            let mut sum = 0.0;
            for i in 0..steps_t {
                let theta = t0 + (i as f64 + 0.5) * dt;
                for j in 0..steps_p {
                    let phi = (p * steps_p + j) as f64 * dp + 0.5 * dp;
                    let d = Vec3::new(
                        (theta.sin() * phi.cos()) as f32,
                        theta.cos() as f32,
                        (theta.sin() * phi.sin()) as f32,
                    );
                    sum += env.pdf(d) as f64 * theta.sin() * dt * dp;
                }
            }
            expected[c * np + p] = sum * n as f64;
        }
    }
    let (chi2, k) = chi_square(&counts, &expected);
    assert!(chi2 < chi_square_limit(k - 1), "chi2 {chi2} over {k} bins");
}

#[test]
fn the_density_integrates_to_one_and_covers_all_light() {
    for env in [
        Environment::from_image(peaked(), 2.0, 1.0),
        Environment::studio(1.0, 0.5),
        Environment::constant(Rgb::new(0.2, 0.3, 0.4)),
    ] {
        let integral = sphere_integral(1024, 2048, |d| env.pdf(d) as f64);
        assert!((integral - 1.0).abs() < 2e-3, "{env:?}: {integral}");
    }
    // wherever light comes from, the density is positive (the zero texel inside the spot, the
    // black band and the NaN texel have none)
    let env = Environment::from_image(peaked(), 1.0, 0.0);
    let mut dark = 0;
    sphere_integral(256, 512, |d| {
        if env.radiance(d).is_black() {
            dark += 1;
        } else {
            assert!(env.pdf(d) > 0.0, "{d}");
        }
        0.0
    });
    assert!(dark > 512, "some directions are dark: {dark}");
    assert_eq!(env.radiance(uv_to_direction(Vec2::new(7.5 / 64.0, 3.5 / 32.0))), Rgb::BLACK);
}

/// The mean and variance of the luminance estimate `L(wi) / pdf(wi)` over `n` samples.
fn estimate(n: u32, seed: u64, draw: impl Fn(Vec2) -> Option<(Rgb, f32)>) -> (f64, f64) {
    let (mut sum, mut sum2) = (0.0f64, 0.0f64);
    let mut rng = Rng::new(seed, 0, 0);
    for _ in 0..n {
        let x = draw(rng.next_vec2()).map_or(0.0, |(l, pdf)| luminance(l) as f64 / pdf as f64);
        sum += x;
        sum2 += x * x;
    }
    let mean = sum / n as f64;
    (mean, (sum2 / n as f64 - mean * mean).max(0.0))
}

#[test]
fn importance_sampling_is_unbiased_and_beats_uniform_sampling_on_a_peaked_image() {
    let env = Environment::from_image(peaked(), 1.0, 0.4);
    let img = env.image().unwrap();
    // the integral of the luminance over the sphere, exactly: each texel's luminance times its
    // solid angle 2 pi / w (cos theta0 - cos theta1)
    let (w, h) = (img.width as usize, img.height as usize);
    let mut exact = 0.0f64;
    for y in 0..h {
        let band = (std::f64::consts::PI * y as f64 / h as f64).cos()
            - (std::f64::consts::PI * (y + 1) as f64 / h as f64).cos();
        let row: f64 = img.pixels[y * w..(y + 1) * w].iter().map(|&p| luminance(p) as f64).sum();
        exact += row * band * std::f64::consts::TAU / w as f64;
    }
    assert!((env.mean_luminance() as f64 * 4.0 * std::f64::consts::PI / exact - 1.0).abs() < 1e-5);
    let n = 200_000;
    let (mean_is, var_is) = estimate(n, 1, |u| env.sample(u).map(|s| (s.radiance, s.pdf)));
    let uniform = Environment::constant(Rgb::WHITE);
    let (mean_un, var_un) =
        estimate(n, 2, |u| uniform.sample(u).map(|s| (env.radiance(s.wi), s.pdf)));
    for (mean, var) in [(mean_is, var_is), (mean_un, var_un)] {
        let err = (var / n as f64).sqrt();
        assert!((mean - exact).abs() < 4.0 * err + 1e-4 * exact, "{mean} vs {exact} +- {err}");
    }
    let ratio = var_un / var_is;
    println!("variance: uniform {var_un:.4e}, importance {var_is:.4e}, ratio {ratio:.0}");
    assert!(ratio > 100.0, "variance ratio {ratio}");
}

#[test]
fn a_constant_environment_is_sampled_uniformly() {
    let c = Rgb::new(0.5, 1.0, 2.0);
    let env = Environment::constant(c);
    assert_eq!(env.pdf(Vec3::new(0.3, -0.9, 0.1).normalize()), 1.0 / (4.0 * PI));
    assert!((env.mean_luminance() - luminance(c)).abs() < 1e-6);
    let (nc, np, n) = (8usize, 16usize, 64_000u64);
    let mut counts = vec![0u64; nc * np];
    let mut rng = Rng::new(9, 9, 9);
    for _ in 0..n {
        let s = env.sample(rng.next_vec2()).unwrap();
        assert_eq!((s.radiance, s.pdf), (c, 1.0 / (4.0 * PI)));
        assert!((s.wi.length() - 1.0).abs() < 1e-5);
        let ci = (((1.0 - s.wi.y) / 2.0 * nc as f32) as usize).min(nc - 1);
        let phi = s.wi.z.atan2(s.wi.x).rem_euclid(2.0 * PI);
        counts[ci * np + ((phi / (2.0 * PI) * np as f32) as usize).min(np - 1)] += 1;
    }
    let expected = vec![n as f64 / (nc * np) as f64; nc * np];
    let (chi2, k) = chi_square(&counts, &expected);
    assert!(chi2 < chi_square_limit(k - 1), "chi2 {chi2}");
    assert_eq!(
        Environment::constant(Rgb::new(f32::NAN, -1.0, 1.0)).radiance(Vec3::Y),
        Rgb::new(0.0, 0.0, 1.0)
    );
}

#[test]
fn the_studio_is_deterministic_and_bright_where_the_key_box_is() {
    let a = Environment::studio(1.0, 0.0);
    let b = Environment::studio(1.0, 0.0);
    assert!(a == b, "the same texels and tables every time");
    let (mut ra, mut rb) = (Rng::new(1, 1, 1), Rng::new(1, 1, 1));
    for _ in 0..100 {
        assert_eq!(a.sample(ra.next_vec2()), b.sample(rb.next_vec2()), "the same samples");
    }
    let img = a.image().unwrap();
    assert_eq!((img.width, img.height), (512, 256));
    // the key box: 50 degrees up, 30 degrees from +z towards +x
    let (el, az) = (50f32.to_radians(), 30f32.to_radians());
    let key = Vec3::new(el.cos() * az.sin(), el.sin(), el.cos() * az.cos());
    let wall = a.radiance(Vec3::new(-0.6, 0.5, -0.6).normalize());
    let floor = a.radiance(Vec3::new(0.2, -0.7, 0.3).normalize());
    assert!(a.radiance(key).g > 3.5, "{:?}", a.radiance(key));
    assert!(a.radiance(key).g > 20.0 * wall.g, "{wall:?}");
    assert!(floor.g < wall.g && floor.g > 0.0, "{floor:?} {wall:?}");
    // brighter with intensity, and the key turns with `rotate` (+z towards +x)
    assert_eq!(Environment::studio(2.0, 0.0).radiance(key), a.radiance(key) * 2.0);
    let t = 0.7f32;
    let turned = Environment::studio(1.0, t);
    let key_t =
        Vec3::new(key.x * t.cos() + key.z * t.sin(), key.y, key.z * t.cos() - key.x * t.sin());
    assert_eq!(turned.radiance(key_t), a.radiance(key));
    // most samples come from the key box
    let mut rng = Rng::new(21, 0, 0);
    let near_key = (0..2000)
        .filter(|_| a.sample(rng.next_vec2()).is_some_and(|s| s.wi.dot(key) > 0.8))
        .count();
    assert!(near_key > 1000, "{near_key} of 2000 samples near the key");
}

#[test]
fn a_white_diffuse_floor_under_the_studio_comes_out_near_0_8() {
    let env = Environment::studio(1.0, 0.0);
    // outgoing radiance of a white Lambertian floor facing +y: (1 / pi) of the integral of
    // L cos theta over the upper hemisphere
    let e = sphere_integral(1024, 2048, |d| {
        if d.y > 0.0 {
            luminance(env.radiance(d)) as f64 * d.y as f64
        } else {
            0.0
        }
    });
    let floor = e / std::f64::consts::PI;
    assert!((floor - 0.8).abs() < 0.03, "{floor}");
}

#[test]
fn empty_and_black_images_are_black_everywhere_without_panics() {
    for env in [
        Environment::from_image(Image::new(0, 0), 1.0, 0.0),
        Environment::from_image(Image::new(4, 2), 1.0, 0.0),
        Environment::from_image(peaked(), f32::NAN, f32::INFINITY),
        Environment::from_image(Image { width: 3, height: 3, pixels: vec![] }, 1.0, 0.0),
    ] {
        assert_eq!(env.radiance(Vec3::X), Rgb::BLACK);
        assert_eq!(env.mean_luminance(), 0.0);
        let s = env.sample(Vec2::new(0.3, 0.6)).unwrap();
        assert_eq!(s.radiance, Rgb::BLACK);
        assert!(s.pdf > 0.0 && env.pdf(s.wi) > 0.0);
        for u in [Vec2::ZERO, Vec2::ONE, Vec2::splat(f32::NAN)] {
            let _ = env.sample(u);
        }
        let _ = env.pdf(Vec3::Y);
        let _ = env.pdf(Vec3::splat(f32::NAN));
    }
}

#[test]
fn the_density_is_luminance_over_its_integral_so_radiance_over_pdf_is_flat() {
    // at a texel's centre, pdf = L / (integral of L over the sphere): the weights carry the
    // texels' solid angle (sin theta), so no row is favoured over another
    for env in [Environment::from_image(peaked(), 1.0, 0.2), Environment::studio(1.0, 0.0)] {
        let img = env.image().unwrap();
        let (w, h) = (img.width, img.height);
        let total = 4.0 * PI * env.mean_luminance();
        let mut worst = 0.0f32;
        for y in 0..h {
            for x in 0..w {
                let uv = Vec2::new((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32);
                let l = luminance(img.get(x, y));
                let d = env.to_world(uv_to_direction(uv));
                if l > 0.0 {
                    worst = worst.max((env.pdf(d) * total / l - 1.0).abs());
                }
            }
        }
        assert!(worst < 1e-3, "{env:?}: pdf differs from L / integral by {worst}");
    }
}

#[test]
fn the_studio_made_once_and_turned_is_the_studio_made_anew() {
    for t in [0.0, 0.7, -2.0] {
        let fresh = Environment::from_image(super::studio::studio_image(), 1.0, t);
        assert!(Environment::studio(1.0, t) == fresh, "turned by {t}");
    }
    // another intensity is made anew, and is not the cached one
    assert!(Environment::studio(2.0, 0.0) != Environment::studio(1.0, 0.0));
}

#[test]
fn a_pattern_sky_gives_its_pattern_exactly_and_samples_where_it_is_bright() {
    use crate::texture::{Colors, Pattern, SolidPattern, Wave};
    // POV-Ray's usual sky: gradient y from dark at the horizon to bright at the zenith
    let p = SolidPattern {
        pattern: Pattern::Gradient(Vec3::Y),
        to_pattern: glam::Affine3A::IDENTITY,
        wave: Wave::Ramp,
        frequency: 1.0,
        phase: 0.0,
        colors: Colors::Map(vec![(0.0, Rgb::splat(0.1)), (1.0, Rgb::splat(1.0))]),
        turbulence: None,
    };
    let env = Environment::from_pattern(std::sync::Arc::new(p.clone()), 2.0, 0.0, 64);
    let d = Vec3::new(0.3, 0.8, -0.52).normalize();
    assert_eq!(env.radiance(d), p.eval(d) * 2.0);
    let mut rng = crate::sampler::Rng::new(3, 1, 4);
    let (mut up, n) = (0, 2000);
    for _ in 0..n {
        let Some(s) = env.sample(rng.next_vec2()) else { continue };
        assert_eq!(s.radiance, env.radiance(s.wi));
        assert!(
            (s.pdf - env.pdf(s.wi)).abs() <= 1e-3 * s.pdf.max(1.0),
            "{} vs {}",
            s.pdf,
            env.pdf(s.wi)
        );
        up += (s.wi.y > 0.5) as u32;
    }
    // the cap above y = 0.5 is a quarter of the sphere (y is uniform on it) and holds
    // 0.3875 of the 1.1 of light (L = 0.1 + 0.9 frac(y); the ramp repeats below the horizon)
    let share = up as f32 / n as f32;
    assert!((share - 0.3875 / 1.1).abs() < 0.03, "{up} of {n}");
}

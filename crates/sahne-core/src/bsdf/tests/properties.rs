//! Properties of the values: reciprocity, sides, anisotropy, iridescence, Whitted passage, and no
//! NaN anywhere.

use super::*;

#[test]
fn reflection_lobes_are_reciprocal() {
    let cases = [
        ("lambert", lambert()),
        ("conductor", conductor(0.4)),
        ("anisotropic conductor", PbrParams { anisotropy: 0.6, ..conductor(0.3) }),
        ("dielectric reflection", glass(0.4)),
        ("plastic", plain(0.5, 0.4)),
        ("sheen", sheen_only(0.3)),
        ("sheen over plastic", PbrParams { sheen_color: Rgb::splat(0.7), ..plain(0.5, 0.4) }),
    ];
    let mut rng = Rng::new(21, 0, 0);
    for (name, p) in cases {
        let b = Bsdf::pbr(&p, &up());
        for _ in 0..2000 {
            let (mut wo, mut wi) = (random_dir(&mut rng), random_dir(&mut rng));
            wo.z = wo.z.abs().max(0.05);
            wi.z = wi.z.abs().max(0.05);
            let (wo, wi) = (wo.normalize(), wi.normalize());
            let a = b.eval(wo, wi).f / wi.z;
            let c = b.eval(wi, wo).f / wo.z;
            for (x, y) in a.to_array().into_iter().zip(c.to_array()) {
                assert!(
                    (x - y).abs() <= 1e-4 * x.abs().max(y.abs()) + 1e-9,
                    "{name}: {a:?} vs {c:?}"
                );
            }
        }
    }
}

#[test]
fn opaque_materials_pass_no_light_through_the_surface_from_either_side() {
    let b = Bsdf::pbr(&plain(0.8, 0.4), &tilted());
    let mut rng = Rng::new(23, 0, 0);
    for _ in 0..2000 {
        let (wo, wi) = (random_dir(&mut rng), random_dir(&mut rng));
        if wo.z * wi.z < 0.0 {
            assert!(b.eval(wo, wi).f.is_black(), "{wo} {wi}");
        }
        if let Some(s) = b.sample(wo, rng.next_f32(), rng.next_vec2()) {
            assert!(!s.transmitted && s.wi.z * wo.z > 0.0);
        }
    }
}

#[test]
fn dielectrics_refract_towards_the_normal_entering_and_away_leaving() {
    let b = Bsdf::pbr(&glass(0.0), &up());
    let wo = dir(45.0, 0.0);
    let mut rng = Rng::new(24, 0, 0);
    let (mut entering, mut leaving) = (false, false);
    for _ in 0..200 {
        let uc = rng.next_f32();
        if let Some(s) = b.sample(wo, uc, rng.next_vec2()).filter(|s| s.transmitted) {
            assert!(s.delta && (s.eta - 1.5).abs() < 1e-6);
            // sin 45 / 1.5
            assert!((s.wi.x + 45f32.to_radians().sin() / 1.5).abs() < 1e-5, "{s:?}");
            entering = true;
        }
        if let Some(s) = b.sample(-dir(20.0, 0.0), uc, rng.next_vec2()).filter(|s| s.transmitted) {
            assert!((s.eta - 1.0 / 1.5).abs() < 1e-6 && s.wi.z > 0.0);
            leaving = true;
        }
    }
    assert!(entering && leaving);
    assert!(!b.has_non_delta());
    assert!(Bsdf::pbr(&glass(0.3), &up()).has_non_delta());
}

#[test]
fn no_nan_for_grazing_normal_and_extreme_parameters() {
    let mut params = vec![];
    for r in [0.0, 1e-4, 0.02, 1.0] {
        for t in [0.0, 1.0] {
            for thin in [false, true] {
                params.push(PbrParams {
                    roughness: r,
                    transmission: t,
                    thin_walled: thin,
                    clearcoat_roughness: r,
                    sheen_roughness: r,
                    anisotropy: 1.0 - r,
                    ..everything(thin)
                });
            }
        }
    }
    params.push(PbrParams { ior: 1.0, transmission: 1.0, thin_walled: false, ..plain(1.0, 0.5) });
    params.push(PbrParams { ior: 1.0, transmission: 1.0, ..plain(1.0, 0.0) });
    params.push(PbrParams { base_color: Rgb::BLACK, specular: 0.0, ..plain(0.0, 0.5) });
    let mut rng = Rng::new(25, 0, 0);
    let special = [Vec3::Z, -Vec3::Z, Vec3::new(1.0, 0.0, 1e-7).normalize(), dir(89.99, 1.0)];
    for p in &params {
        for frame in [up(), tilted()] {
            let b = Bsdf::pbr(p, &frame);
            for k in 0..300 {
                let wo = if k < special.len() { special[k] } else { random_dir(&mut rng) };
                let wi = if k % 7 == 0 { frame.ns } else { random_dir(&mut rng) };
                let e = b.eval(wo, wi);
                let ok = |c: Rgb| c.to_array().iter().all(|v| v.is_finite() && *v >= 0.0);
                assert!(ok(e.f) && e.pdf.is_finite() && e.pdf >= 0.0, "{p:?} {wo} {wi}: {e:?}");
                for uc in [0.0, 0.3, 0.7, 0.999_999] {
                    if let Some(s) = b.sample(wo, uc, rng.next_vec2()) {
                        assert!(ok(s.f) && s.pdf.is_finite() && s.pdf > 0.0, "{p:?} {wo}: {s:?}");
                        assert!((s.wi.length() - 1.0).abs() < 1e-3 && s.eta.is_finite());
                    }
                }
            }
        }
    }
}

#[test]
fn anisotropy_rotation_turns_the_lobe_counter_clockwise_about_the_normal() {
    let base = PbrParams { anisotropy: 0.9, ..conductor(0.3) };
    let turned = PbrParams { anisotropy_rotation: std::f32::consts::FRAC_PI_2, ..base };
    let (a, b) = (Bsdf::pbr(&base, &up()), Bsdf::pbr(&turned, &up()));
    let quarter = |w: Vec3| Vec3::new(-w.y, w.x, w.z);
    let mut rng = Rng::new(26, 0, 0);
    let mut differs = false;
    for _ in 0..500 {
        let (mut wo, mut wi) = (random_dir(&mut rng), random_dir(&mut rng));
        wo.z = wo.z.abs();
        wi.z = wi.z.abs();
        let fa = a.eval(wo, wi).f.g;
        let fb = b.eval(quarter(wo), quarter(wi)).f.g;
        assert!((fa - fb).abs() <= 1e-4 * fa.max(fb) + 1e-7, "{fa} vs {fb}");
        differs |= (fa - b.eval(wo, wi).f.g).abs() > 0.1 * fa;
    }
    assert!(differs, "the rotation changed nothing");
}

#[test]
fn iridescence_tints_the_reflection_and_vanishes_with_its_factor() {
    let wo = dir(30.0, 0.0);
    let wi = dir(30.0, std::f32::consts::PI);
    let plain = PbrParams { specular: 1.0, ..plain(0.0, 0.3) };
    let film = PbrParams { iridescence: 1.0, iridescence_thickness: 500.0, ..plain };
    let f0 = Bsdf::pbr(&plain, &up()).eval(wo, wi).f;
    let f1 = Bsdf::pbr(&film, &up()).eval(wo, wi).f;
    let off = Bsdf::pbr(&PbrParams { iridescence: 0.0, ..film }, &up()).eval(wo, wi).f;
    assert_eq!(off, f0);
    assert!((f0.r - f0.b).abs() < 1e-6);
    assert!((f1.r - f1.b).abs() > 0.1 * f1.max_channel(), "{f1:?} is not tinted");
}

#[test]
fn whitted_transparency_of_index_one_passes_straight_through() {
    let m = WhittedLobes {
        diffuse: Rgb::BLACK,
        glossy: Rgb::BLACK,
        shininess: 10.0,
        mirror: Rgb::BLACK,
        transmission: 1.0,
        ior: 1.0,
    };
    let b = Bsdf::whitted(&m, &up());
    let wo = dir(40.0, 1.0);
    let s = b.sample(wo, 0.5, Vec2::splat(0.5)).unwrap();
    assert!(s.delta && s.transmitted && (s.wi + wo).length() < 1e-5, "{s:?}");
    assert!((s.f.r / s.pdf - 1.0).abs() < 1e-5 && s.eta == 1.0);
    assert!(!b.has_non_delta());
}

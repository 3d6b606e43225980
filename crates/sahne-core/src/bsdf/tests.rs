//! Statistical tests of the whole BSDF: white furnaces, chi-square tests of sampling against
//! the pdf, pdf normalisation, reciprocity, and the agreement of `sample` with `eval` and `pdf`.
//! Every random number comes from fixed seeds.

use super::*;
use crate::sampler::Rng;

fn up() -> ShadingFrame {
    ShadingFrame { ns: Vec3::Z, ng: Vec3::Z, tangent: Vec3::X, clearcoat_normal: None }
}

/// The unit direction at polar angle `theta_deg` from +z and azimuth `phi` (radians).
fn dir(theta_deg: f32, phi: f32) -> Vec3 {
    let t = theta_deg.to_radians();
    Vec3::new(t.sin() * phi.cos(), t.sin() * phi.sin(), t.cos())
}

/// A dielectric of base colour `c`, roughness `r`, nothing else.
fn plain(c: f32, r: f32) -> PbrParams {
    PbrParams { base_color: Rgb::splat(c), metallic: 0.0, roughness: r, ..PbrParams::default() }
}

fn lambert() -> PbrParams {
    PbrParams { specular: 0.0, ..plain(1.0, 0.5) }
}

fn conductor(r: f32) -> PbrParams {
    PbrParams { metallic: 1.0, ..plain(1.0, r) }
}

fn glass(r: f32) -> PbrParams {
    PbrParams { transmission: 1.0, thin_walled: false, ..plain(1.0, r) }
}

fn sheen_only(r: f32) -> PbrParams {
    PbrParams { sheen_color: Rgb::WHITE, sheen_roughness: r, specular: 0.0, ..plain(0.0, 0.5) }
}

fn everything(thin: bool) -> PbrParams {
    PbrParams {
        base_color: Rgb::new(0.8, 0.5, 0.3),
        metallic: 0.3,
        roughness: 0.5,
        ior: 1.45,
        specular: 0.8,
        specular_color: Rgb::new(1.0, 0.9, 0.8),
        transmission: 0.5,
        thin_walled: thin,
        sheen_color: Rgb::new(0.5, 0.4, 0.3),
        sheen_roughness: 0.4,
        clearcoat: 0.7,
        clearcoat_roughness: 0.35,
        iridescence: 0.6,
        iridescence_ior: 1.3,
        iridescence_thickness: 450.0,
        anisotropy: 0.5,
        anisotropy_rotation: 0.3,
    }
}

/// The white-furnace albedo at `wo`: the mean of f / pdf over `n` samples (delta ones
/// included), with the 1 / eta^2 radiance scaling of refraction undone so that energy is
/// measured.
fn furnace(b: &Bsdf, wo: Vec3, n: usize, seed: u64) -> Rgb {
    let mut rng = Rng::new(seed, 3, 5);
    let mut sum = [0.0f64; 3];
    for _ in 0..n {
        let uc = rng.next_f32();
        if let Some(s) = b.sample(wo, uc, rng.next_vec2()) {
            let mut w = s.f / s.pdf;
            if s.transmitted {
                w *= s.eta * s.eta;
            }
            for (acc, v) in sum.iter_mut().zip(w.to_array()) {
                *acc += v as f64;
            }
        }
    }
    Rgb::new((sum[0] / n as f64) as f32, (sum[1] / n as f64) as f32, (sum[2] / n as f64) as f32)
}

const COSINES: [f32; 5] = [0.1, 0.3, 0.6, 0.9, 1.0];

fn wo_at(c: f32) -> Vec3 {
    Vec3::new((1.0 - c * c).sqrt(), 0.0, c)
}

fn assert_at_most_one(name: &str, e: Rgb) {
    assert!(e.max_channel() <= 1.005, "{name}: albedo {e:?} above 1");
}

#[test]
fn lambert_furnace_reflects_everything() {
    let b = Bsdf::pbr(&lambert(), &up());
    for c in COSINES {
        let e = furnace(&b, wo_at(c), 20_000, 1);
        assert!((e.r - 1.0).abs() < 0.005 && (e.b - 1.0).abs() < 0.005, "cos {c}: {e:?}");
    }
}

#[test]
fn ggx_conductor_furnace_stays_below_one_and_loses_the_known_single_scattering_energy() {
    // measured at normal incidence with 100k samples: 0.999 (r 0.1), 0.991 (0.3), 0.825 (0.6),
    // 0.306 (1.0); GGX single scattering loses up to ~70% at roughness 1 (Kulla and Conty 2017)
    for (r, lo, hi) in [(0.1, 0.99, 1.0), (0.3, 0.97, 1.0), (0.6, 0.78, 0.87), (1.0, 0.27, 0.34)] {
        let b = Bsdf::pbr(&conductor(r), &up());
        for c in COSINES {
            let e = furnace(&b, wo_at(c), 40_000, 2);
            assert_at_most_one(&format!("roughness {r}, cos {c}"), e);
            if c == 1.0 {
                assert!(e.g > lo && e.g < hi, "roughness {r}: {e:?} outside [{lo}, {hi}]");
            }
        }
    }
}

#[test]
fn dielectric_furnace_sums_reflection_and_transmission_to_one_minus_single_scattering_loss() {
    // smooth: exactly 1; rough, measured: >= 0.919 at roughness 0.3, >= 0.891 at 0.6
    for (r, lo) in [(0.0, 0.998), (0.3, 0.9), (0.6, 0.87)] {
        let b = Bsdf::pbr(&glass(r), &up());
        for c in COSINES {
            for wo in [wo_at(c), -wo_at(c)] {
                let e = furnace(&b, wo, 40_000, 3);
                assert_at_most_one(&format!("roughness {r}, wo {wo}"), e);
                // from inside, total internal reflection makes the rough lobes lose more
                if wo.z > 0.0 || r == 0.0 {
                    assert!(e.g > lo, "roughness {r}, wo {wo}: {e:?}");
                }
            }
        }
    }
}

#[test]
fn sheen_alone_and_over_white_diffuse_never_reflect_more_than_one() {
    for r in [0.05, 0.3, 1.0] {
        let alone = Bsdf::pbr(&sheen_only(r), &up());
        let over = PbrParams { sheen_color: Rgb::WHITE, sheen_roughness: r, ..lambert() };
        let over = Bsdf::pbr(&over, &up());
        for c in COSINES {
            let e = furnace(&alone, wo_at(c), 20_000, 4);
            assert_at_most_one(&format!("sheen {r}, cos {c}"), e);
            assert!(e.r > 0.0);
            let e = furnace(&over, wo_at(c), 20_000, 5);
            assert_at_most_one(&format!("sheen over diffuse {r}, cos {c}"), e);
            // the albedo scaling takes only what the sheen adds
            assert!(e.r > 0.85, "sheen over diffuse {r}, cos {c}: {e:?}");
        }
    }
}

#[test]
fn clearcoat_over_white_diffuse_never_reflects_more_than_one() {
    for r in [0.0, 0.3, 0.8] {
        let p = PbrParams { clearcoat: 1.0, clearcoat_roughness: r, ..lambert() };
        let b = Bsdf::pbr(&p, &up());
        for c in COSINES {
            let e = furnace(&b, wo_at(c), 20_000, 6);
            assert_at_most_one(&format!("coat {r}, cos {c}"), e);
            assert!(e.r > 0.85, "coat {r}, cos {c}: {e:?}");
        }
    }
}

#[test]
fn whitted_lobes_whose_weights_pass_one_are_scaled_to_conserve_energy() {
    let m = WhittedLobes {
        diffuse: Rgb::new(0.8, 0.6, 0.4),
        glossy: Rgb::splat(0.5),
        shininess: 50.0,
        mirror: Rgb::splat(0.3),
        transmission: 0.4,
        ior: 1.5,
    };
    let b = Bsdf::whitted(&m, &up());
    for c in COSINES {
        let e = furnace(&b, wo_at(c), 20_000, 7);
        assert_at_most_one(&format!("cos {c}"), e);
        // red's weights sum to 2.0 and scale to 1: only the glossy lobe's loss remains
        assert!(e.r > 0.9, "cos {c}: {e:?}");
    }
}

#[test]
fn full_pbr_mixture_never_reflects_more_than_one() {
    for thin in [false, true] {
        let b = Bsdf::pbr(&everything(thin), &up());
        for c in COSINES {
            for wo in [wo_at(c), -wo_at(c)] {
                assert_at_most_one(&format!("thin {thin}, wo {wo}"), furnace(&b, wo, 20_000, 8));
            }
        }
    }
}

/// Number of chi-square tests, for the Bonferroni-corrected significance level.
const CHI2_TESTS: f64 = 40.0;

fn chi2(name: &str, b: &Bsdf, wos: &[Vec3]) {
    for (k, &wo) in wos.iter().enumerate() {
        let sample = |uc: f32, u: Vec2| b.draw_direction(wo, uc, u);
        let pdf = |wi: Vec3| b.pdf(wo, wi);
        if let Err(e) = chi2::test(&sample, &pdf, 200_000, 11 + k as u64, 0.01 / CHI2_TESTS) {
            panic!("{name}, wo {wo}: {e}");
        }
    }
}

fn three_wo() -> [Vec3; 3] {
    [dir(10.0, 0.3), dir(50.0, 1.0), dir(80.0, 2.0)]
}

#[test]
fn chi2_lambert_sampling_matches_its_pdf() {
    chi2("lambert", &Bsdf::pbr(&lambert(), &up()), &three_wo());
}

#[test]
fn chi2_ggx_conductor_sampling_matches_its_pdf_isotropic_and_anisotropic() {
    chi2("conductor", &Bsdf::pbr(&conductor(0.5), &up()), &three_wo());
    let p = PbrParams { anisotropy: 0.8, anisotropy_rotation: 0.7, ..conductor(0.4) };
    chi2("anisotropic", &Bsdf::pbr(&p, &up()), &three_wo());
}

#[test]
fn chi2_rough_dielectric_sampling_matches_its_pdf_from_both_sides() {
    let b = Bsdf::pbr(&glass(0.5), &up());
    let [a, c, d] = three_wo();
    chi2("glass", &b, &[a, c, d, -a, -c]);
}

#[test]
fn chi2_thin_walled_transmission_sampling_matches_its_pdf() {
    let p = PbrParams { transmission: 1.0, thin_walled: true, ..plain(0.9, 0.6) };
    chi2("thin", &Bsdf::pbr(&p, &up()), &three_wo());
}

#[test]
fn chi2_sheen_and_clearcoat_sampling_match_their_pdfs() {
    chi2("sheen", &Bsdf::pbr(&sheen_only(0.4), &up()), &three_wo());
    let p = PbrParams { clearcoat: 1.0, clearcoat_roughness: 0.4, ..lambert() };
    chi2("coat", &Bsdf::pbr(&p, &up()), &three_wo()[..2]);
}

#[test]
fn chi2_whitted_sampling_matches_its_pdf() {
    let m = WhittedLobes {
        diffuse: Rgb::splat(0.5),
        glossy: Rgb::splat(0.4),
        shininess: 20.0,
        mirror: Rgb::splat(0.1),
        transmission: 0.0,
        ior: 1.0,
    };
    chi2("whitted", &Bsdf::whitted(&m, &up()), &three_wo());
}

/// A frame with a tilted shading normal and clearcoat normal.
fn tilted() -> ShadingFrame {
    let ns = Vec3::new(0.2, 0.1, 1.0).normalize();
    let tangent = (Vec3::X - ns * ns.x).normalize();
    ShadingFrame {
        ns,
        ng: Vec3::Z,
        tangent,
        clearcoat_normal: Some(Vec3::new(-0.1, 0.15, 1.0).normalize()),
    }
}

#[test]
fn chi2_full_pbr_mixture_with_every_extension_matches_its_pdf() {
    let [a, b, _] = three_wo();
    chi2("everything", &Bsdf::pbr(&everything(false), &tilted()), &[a, b]);
}

#[test]
fn chi2_full_pbr_mixture_matches_its_pdf_seen_from_inside_and_near_grazing() {
    let [a, _, c] = three_wo();
    chi2("everything, inside", &Bsdf::pbr(&everything(false), &tilted()), &[-a]);
    chi2("everything", &Bsdf::pbr(&everything(false), &tilted()), &[c]);
}

#[test]
fn chi2_full_thin_walled_mixture_and_one_with_delta_lobes_match_their_pdfs() {
    let [a, _, c] = three_wo();
    chi2("everything, thin", &Bsdf::pbr(&everything(true), &tilted()), &[c]);
    // smooth coat and smooth base: only diffuse and sheen are densities (no anisotropy, which
    // would stretch the base into a line no binning resolves)
    let p = PbrParams {
        roughness: 0.0,
        clearcoat_roughness: 0.0,
        anisotropy: 0.0,
        ..everything(false)
    };
    chi2("everything, smooth", &Bsdf::pbr(&p, &tilted()), &[a]);
}

fn pdf_integral(b: &Bsdf, wo: Vec3) -> f64 {
    chi2::bin_integrals(&|wi| b.pdf(wo, wi)).iter().sum()
}

fn assert_pdfs_integrate_to_one(cases: &[(&str, Bsdf)]) {
    for (name, b) in cases {
        for wo in three_wo() {
            let i = pdf_integral(b, wo);
            assert!((i - 1.0).abs() < 0.01, "{name}, wo {wo}: {i}");
        }
    }
}

#[test]
fn pdfs_of_the_full_mixtures_integrate_to_one_over_the_sphere() {
    assert_pdfs_integrate_to_one(&[
        ("everything", Bsdf::pbr(&everything(false), &tilted())),
        ("everything thin", Bsdf::pbr(&everything(true), &tilted())),
    ]);
}

#[test]
fn pdfs_of_non_delta_materials_integrate_to_one_over_the_sphere() {
    assert_pdfs_integrate_to_one(&[
        ("lambert", Bsdf::pbr(&lambert(), &up())),
        ("conductor", Bsdf::pbr(&conductor(0.4), &up())),
        ("glass", Bsdf::pbr(&glass(0.5), &up())),
        ("sheen", Bsdf::pbr(&sheen_only(0.5), &up())),
    ]);
    // from inside glass, total internal reflection leaves refraction's share partly unused
    let b = Bsdf::pbr(&glass(0.5), &up());
    let i = pdf_integral(&b, -dir(60.0, 0.0));
    assert!(i < 1.01 && i > 0.3, "{i}");
    // a delta lobe takes its probability out of the density
    let p = PbrParams { clearcoat: 1.0, clearcoat_roughness: 0.0, ..lambert() };
    let i = pdf_integral(&Bsdf::pbr(&p, &up()), dir(30.0, 0.0));
    assert!(i < 0.99 && i > 0.5, "{i}");
}

fn random_dir(rng: &mut Rng) -> Vec3 {
    let u = rng.next_vec2();
    let z = 1.0 - 2.0 * u.x;
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * std::f32::consts::PI * u.y;
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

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
fn sample_reports_the_pdf_and_value_that_pdf_and_eval_give() {
    let mut rng = Rng::new(22, 0, 0);
    let materials = [
        Bsdf::pbr(&everything(false), &tilted()),
        Bsdf::pbr(&everything(true), &tilted()),
        Bsdf::pbr(&glass(0.3), &up()),
        Bsdf::whitted(
            &WhittedLobes {
                diffuse: Rgb::splat(0.5),
                glossy: Rgb::splat(0.3),
                shininess: 30.0,
                mirror: Rgb::splat(0.1),
                transmission: 0.3,
                ior: 1.5,
            },
            &tilted(),
        ),
    ];
    let mut checked = 0;
    for b in &materials {
        for _ in 0..5000 {
            let wo = random_dir(&mut rng);
            let uc = rng.next_f32();
            let Some(s) = b.sample(wo, uc, rng.next_vec2()) else { continue };
            assert!(s.f.to_array().iter().all(|v| v.is_finite() && *v >= 0.0), "{s:?}");
            assert!(s.pdf > 0.0 && s.pdf.is_finite());
            assert_eq!(s.transmitted, s.wi.dot(Vec3::Z) * wo.dot(Vec3::Z) < 0.0);
            if s.delta {
                assert_eq!(b.eval(wo, s.wi).f, b.eval(wo, s.wi).f);
                continue;
            }
            let e = b.eval(wo, s.wi);
            let pdf = b.pdf(wo, s.wi);
            assert!((s.pdf - pdf).abs() <= 1e-5 * pdf, "{} vs {}", s.pdf, pdf);
            assert_eq!(s.f, e.f);
            assert_eq!(e.pdf, pdf);
            checked += 1;
        }
    }
    assert!(checked > 10_000, "{checked}");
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

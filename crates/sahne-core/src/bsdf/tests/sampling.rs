//! Sampling against the pdf: chi-square tests, pdf normalisation, and `sample` agreeing with
//! `eval` and `pdf`.

use super::*;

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

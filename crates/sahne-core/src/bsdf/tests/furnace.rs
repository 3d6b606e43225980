//! White furnace tests: albedos never above 1, and the known single-scattering losses.

use super::*;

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

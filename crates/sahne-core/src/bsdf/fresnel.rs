//! Fresnel factors: the exact dielectric one, Schlick's approximation with F0 and F90 as glTF
//! uses it (for dielectrics and, tinted by the base colour, for metals), and the thin-film
//! iridescence of KHR_materials_iridescence.

use crate::math::Rgb;
use std::f32::consts::PI;

/// The unpolarised Fresnel reflectance of a smooth dielectric interface, for the cosine
/// `cos_i` (>= 0) of the angle between the incident direction and the normal on the incident
/// side and `eta` = n_transmitted / n_incident; 1 on total internal reflection (Born and Wolf,
/// "Principles of Optics", 1.5.2; pbrt-v4 section 9.3.1).
pub fn dielectric(cos_i: f32, eta: f32) -> f32 {
    let cos_i = cos_i.clamp(0.0, 1.0);
    let sin2_t = (1.0 - cos_i * cos_i) / (eta * eta);
    if sin2_t >= 1.0 {
        return 1.0;
    }
    let cos_t = (1.0 - sin2_t).sqrt();
    let r_par = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    let r_perp = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    (0.5 * (r_par * r_par + r_perp * r_perp)).clamp(0.0, 1.0)
}

/// Schlick's weight (1 - cos)^5 (Schlick 1994, "An Inexpensive BRDF Model for Physically-based
/// Rendering", eq. 15).
#[inline]
pub fn schlick_weight(cos: f32) -> f32 {
    let m = (1.0 - cos).clamp(0.0, 1.0);
    let m2 = m * m;
    m2 * m2 * m
}

/// Schlick's Fresnel F0 + (F90 - F0) (1 - cos)^5, per channel, as glTF 2.0 Appendix B writes it
/// (`fresnel_mix` and `conductor_fresnel`) and KHR_materials_specular generalises it.
#[inline]
pub fn schlick(f0: Rgb, f90: f32, cos: f32) -> Rgb {
    let w = schlick_weight(cos);
    Rgb::new(f0.r + (f90 - f0.r) * w, f0.g + (f90 - f0.g) * w, f0.b + (f90 - f0.b) * w)
}

/// The reflectance at normal incidence of an interface between indices `n_t` and `n_i`:
/// ((n_t - n_i) / (n_t + n_i))^2.
#[inline]
pub fn f0_from_ior(n_t: f32, n_i: f32) -> f32 {
    ((n_t - n_i) / (n_t + n_i)).powi(2)
}

/// The reflectance of a thin film of index `film_ior` and thickness `thickness_nm` (nanometres)
/// over a base whose normal-incidence reflectance is `base_f0`, seen from outside (index 1) at
/// the cosine `cos1` to the microfacet normal: Belcour and Barla 2017, "A Practical Extension to
/// Microfacet Theory for the Modeling of Varying Iridescence", eq. 7-10, with the Airy sum
/// truncated after its second term and the spectral integration done analytically against
/// Gaussian fits of the CIE 1931 matching functions (their supplemental, section 4), converted
/// from XYZ to linear Rec. 709. The interfaces' reflectances are Schlick's, and a film thinner
/// than 30 nm blends towards no film, as the KHR_materials_iridescence spec's sample
/// implementation does. Clamped to [0, 1] per channel so that a layer using it never creates
/// energy (the Gaussian fit can overshoot slightly).
pub fn iridescence(film_ior: f32, thickness_nm: f32, cos1: f32, base_f0: Rgb) -> Rgb {
    let outside = 1.0f32;
    // smoothstep(0, 30 nm): no film at zero thickness
    let t = (thickness_nm / 30.0).clamp(0.0, 1.0);
    let film = outside + (film_ior - outside) * t * t * (3.0 - 2.0 * t);
    let cos1 = cos1.clamp(0.0, 1.0);
    let sin2_2 = (outside / film).powi(2) * (1.0 - cos1 * cos1);
    if sin2_2 >= 1.0 {
        return Rgb::WHITE;
    }
    let cos2 = (1.0 - sin2_2).sqrt();
    // first interface, outside -> film (reflected both ways alike)
    let r12 = {
        let f0 = f0_from_ior(film, outside);
        f0 + (1.0 - f0) * schlick_weight(cos1)
    };
    let t121 = 1.0 - r12;
    let phi12 = if film < outside { PI } else { 0.0 };
    let phi21 = PI - phi12;
    let opd = 2.0 * film * thickness_nm.max(0.0) * cos2;
    // the sensitivity of orders m = 1, 2 at phase shift m phi21; a base that shifts the phase by
    // another pi flips the sign of every cosine in it, so it needs no evaluation of its own
    let s1 = sensitivity(opd, phi21);
    let s2 = sensitivity(2.0 * opd, 2.0 * phi21);
    let mut out = [0.0f32; 3];
    let f0 = base_f0.to_array();
    for c in 0..3 {
        let sq = f0[c].clamp(0.0, 0.9999).sqrt();
        let base_ior = (1.0 + sq) / (1.0 - sq);
        let f0_23 = f0_from_ior(base_ior, film);
        let r23 = f0_23 + (1.0 - f0_23) * schlick_weight(cos2);
        // phi23 = pi: a shift of pi per order (m pi), so the sign flips for m = 1 only
        let flip = if base_ior < film { -1.0 } else { 1.0 };
        let r123 = (r12 * r23).clamp(1e-5, 0.9999);
        let rs = t121 * t121 * r23 / (1.0 - r123);
        let cm1 = (rs - t121) * r123.sqrt();
        let cm2 = cm1 * r123.sqrt();
        let i = r12 + rs + cm1 * 2.0 * flip * s1[c] + cm2 * 2.0 * s2[c];
        out[c] = i.clamp(0.0, 1.0);
    }
    Rgb::new(out[0], out[1], out[2])
}

/// The Fourier transform of the CIE 1931 colour matching functions (sums of Gaussians, Belcour
/// and Barla 2017, supplemental section 4) at optical path difference `opd` (nm) with phase
/// `shift` (radians), normalised and converted from XYZ to linear Rec. 709 (IEC 61966-2-1's
/// matrix).
fn sensitivity(opd: f32, shift: f32) -> [f32; 3] {
    let phase = 2.0 * PI * opd * 1.0e-9;
    let val = [5.4856e-13f32, 4.4201e-13, 5.2481e-13];
    let pos = [1.6810e6f32, 1.7953e6, 2.2084e6];
    let var = [4.3278e9f32, 9.3046e9, 6.6121e9];
    let mut xyz = [0.0f32; 3];
    for k in 0..3 {
        xyz[k] = val[k]
            * (2.0 * PI * var[k]).sqrt()
            * (pos[k] * phase + shift).cos()
            * (-phase * phase * var[k]).exp();
    }
    xyz[0] += 9.7470e-14
        * (2.0 * PI * 4.5282e9f32).sqrt()
        * (2.2399e6 * phase + shift).cos()
        * (-4.5282e9 * phase * phase).exp();
    let [x, y, z] = xyz.map(|v| v / 1.0685e-7);
    [
        3.240_454_2 * x - 1.537_138_5 * y - 0.498_531_4 * z,
        -0.969_266 * x + 1.876_010_8 * y + 0.041_556 * z,
        0.055_643_4 * x - 0.204_025_9 * y + 1.057_225_2 * z,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_dielectric_fresnel_matches_normal_incidence_and_total_internal_reflection() {
        assert!((dielectric(1.0, 1.5) - 0.04).abs() < 1e-6);
        assert!((dielectric(1.0, 1.0 / 1.5) - 0.04).abs() < 1e-6);
        assert_eq!(dielectric(0.5, 1.0 / 1.5), 1.0); // 60 degrees inside glass
        assert!((dielectric(0.0, 1.5) - 1.0).abs() < 1e-6);
        assert_eq!(dielectric(0.7, 1.0), 0.0);
    }

    #[test]
    fn schlick_goes_from_f0_at_normal_incidence_to_f90_at_grazing() {
        let f0 = Rgb::new(0.04, 0.5, 1.0);
        assert_eq!(schlick(f0, 1.0, 1.0), f0);
        let g = schlick(f0, 0.7, 0.0);
        assert!((g.r - 0.7).abs() < 1e-6 && (g.b - 0.7).abs() < 1e-6);
    }

    #[test]
    fn iridescence_without_film_is_the_base_reflectance_and_a_film_colours_it() {
        let base = Rgb::splat(0.04);
        let none = iridescence(1.3, 0.0, 0.8, base);
        let schlick = schlick(base, 1.0, 0.8);
        assert!((none.r - schlick.r).abs() < 0.01 && (none.b - schlick.b).abs() < 0.01, "{none:?}");
        let film = iridescence(1.3, 400.0, 1.0, base);
        let spread = film.max_channel() - film.r.min(film.g).min(film.b);
        assert!(spread > 0.01, "a 400 nm film tints: {film:?}");
        for k in 0..=100 {
            let c = k as f32 / 100.0;
            let f = iridescence(1.8, 250.0 + 5.0 * k as f32, c, Rgb::new(0.9, 0.5, 0.04));
            assert!(f.to_array().iter().all(|v| (0.0..=1.0).contains(v)), "{f:?}");
        }
    }

    /// The film reflectance with every channel's phase shift evaluated on its own (the
    /// straightforward reading of Belcour and Barla's eq. 10).
    fn slow_iridescence(film_ior: f32, thickness_nm: f32, cos1: f32, base_f0: Rgb) -> Rgb {
        let t = (thickness_nm / 30.0).clamp(0.0, 1.0);
        let film = 1.0 + (film_ior - 1.0) * t * t * (3.0 - 2.0 * t);
        let sin2_2 = (1.0 - cos1 * cos1) / (film * film);
        if sin2_2 >= 1.0 {
            return Rgb::WHITE;
        }
        let cos2 = (1.0 - sin2_2).sqrt();
        let f0 = f0_from_ior(film, 1.0);
        let r12 = f0 + (1.0 - f0) * schlick_weight(cos1);
        let t121 = 1.0 - r12;
        let phi21 = PI - if film < 1.0 { PI } else { 0.0 };
        let opd = 2.0 * film * thickness_nm * cos2;
        let b = base_f0.to_array();
        let mut out = [0.0; 3];
        for c in 0..3 {
            let sq = b[c].clamp(0.0, 0.9999).sqrt();
            let base_ior = (1.0 + sq) / (1.0 - sq);
            let f0_23 = f0_from_ior(base_ior, film);
            let r23 = f0_23 + (1.0 - f0_23) * schlick_weight(cos2);
            let phi = phi21 + if base_ior < film { PI } else { 0.0 };
            let r123 = (r12 * r23).clamp(1e-5, 0.9999);
            let rs = t121 * t121 * r23 / (1.0 - r123);
            let (mut i, mut cm) = (r12 + rs, rs - t121);
            for m in 1..=2 {
                cm *= r123.sqrt();
                i += cm * 2.0 * sensitivity(m as f32 * opd, m as f32 * phi)[c];
            }
            out[c] = i.clamp(0.0, 1.0);
        }
        Rgb::new(out[0], out[1], out[2])
    }

    #[test]
    fn iridescence_sharing_the_phase_terms_equals_the_per_channel_evaluation() {
        for k in 0..200 {
            let c = (k % 20) as f32 / 19.0;
            let nm = 50.0 * (k / 20) as f32;
            // a base below the film's index in blue only, above it in red
            for (film, base) in [(1.3, Rgb::new(0.9, 0.04, 0.001)), (1.8, Rgb::splat(0.04))] {
                let fast = iridescence(film, nm, c, base);
                let slow = slow_iridescence(film, nm, c, base);
                for (a, b) in fast.to_array().into_iter().zip(slow.to_array()) {
                    assert!((a - b).abs() < 1e-5, "{film} {nm} {c}: {fast:?} vs {slow:?}");
                }
            }
        }
    }
}

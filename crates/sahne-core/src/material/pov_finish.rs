//! The terms of POV-Ray 3.7's finish and interior that the format's Whitted material takes as
//! options (additions to the format, all off by default): variable reflection, the metallic
//! tint's angle-dependent weight, and the fading of light inside a transparent solid. Each is
//! a plain function of its angle or distance here; the Whitted integrator applies them.

use crate::math::Rgb;

/// How the reflection varies with the angle of incidence (POV-Ray's `reflection { min max
/// [fresnel] [falloff F] }`): between `min` at normal incidence and the material's reflection
/// colour (`k_r` times `reflection_color`, "max") at grazing incidence.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VariableReflection {
    /// The reflection at normal incidence, per channel, >= 0.
    pub min: Rgb,
    /// The exponent of `1 - cos` of the blend (POV-Ray's `falloff`, 1 by default); > 0.
    pub falloff: f32,
    /// Blend by the Fresnel reflectance of the interface (with the material's `ior`) instead of
    /// by `(1 - cos)^falloff`.
    pub fresnel: bool,
}

impl VariableReflection {
    /// The reflection for the cosine `cos_i` in [0, 1] between the incoming ray and the normal,
    /// with `max` the reflection at grazing incidence and `eta` the ratio of indices across the
    /// surface (`n_beyond / n_here`): `min + w (max - min)` where w is the Fresnel reflectance
    /// or `(1 - cos)^falloff` ("POV-Ray 3.7 reference", finish, "Reflection").
    pub fn at(&self, cos_i: f32, max: Rgb, eta: f32) -> Rgb {
        let w = if self.fresnel {
            fresnel_unpolarized(cos_i, eta)
        } else if self.falloff == 1.0 {
            1.0 - cos_i
        } else {
            crate::math::powf((1.0 - cos_i).max(0.0), self.falloff)
        };
        self.min * (1.0 - w) + max * w
    }
}

/// The Fresnel reflectance of a dielectric interface for unpolarised light, at the cosine
/// `cos_i` of the angle of incidence and the ratio of indices `eta = n_t / n_i`; 1 on total
/// internal reflection. With `g = sqrt(eta^2 + cos^2 - 1)`:
/// `F = (g - c)^2 / (2 (g + c)^2) (1 + (c (g + c) - 1)^2 / (c (g - c) + 1)^2)` (Cook and
/// Torrance, "A Reflectance Model for Computer Graphics", ACM TOG 1(1), 1982, eq. in section 4;
/// R. Hall, "Illumination and Color in Computer Generated Imagery", 1989, p. 14).
pub fn fresnel_unpolarized(cos_i: f32, eta: f32) -> f32 {
    let c = cos_i.clamp(0.0, 1.0);
    let g2 = eta * eta + c * c - 1.0;
    if g2 <= 0.0 {
        return 1.0;
    }
    let g = g2.sqrt();
    let (gm, gp) = (g - c, g + c);
    if gp <= 0.0 {
        return 1.0;
    }
    let a = c * gp - 1.0;
    let b = c * gm + 1.0;
    let f = 0.5 * (gm * gm) / (gp * gp) * (1.0 + (a * a) / (b * b));
    f.clamp(0.0, 1.0)
}

/// POV-Ray's empirical Fresnel curve for metals (D. Buck, 1994, as POV-Ray 3.7 weighs its
/// `metallic` tints): with `x` the angle of incidence over a right angle, in [0, 1],
/// `F = 0.014567225 / (x - 1.12)^2 - 0.011612903`, clamped to [0, 1]; 0 at normal incidence
/// and 1 at grazing. The tint of a metal's highlight or reflection weighs `metallic (1 - F)`.
pub fn metallic_fresnel(cos_i: f32) -> f32 {
    let x = cos_i.clamp(-1.0, 1.0).acos().abs() / std::f32::consts::FRAC_PI_2;
    let d = x - 1.12;
    (0.014567225 / (d * d) - 0.011612903).clamp(0.0, 1.0)
}

/// The tint `lerp(white, c, weight)` of a metallic highlight or reflection of colour `c`.
#[inline]
pub fn metallic_tint(c: Rgb, weight: f32) -> Rgb {
    Rgb::WHITE * (1.0 - weight) + c * weight
}

/// The fading of light that travels inside a transparent solid (POV-Ray's `interior {
/// fade_distance fade_power fade_color }`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fade {
    /// The distance D the fade is measured by, > 0 (scene units).
    pub distance: f32,
    /// The power P of the fade, >= 0 (0: the same fade at every depth, as POV-Ray's default);
    /// 1000 and above: exponential.
    pub power: f32,
    /// The colour F the light fades towards, per channel in [0, 1].
    pub color: Rgb,
}

impl Fade {
    /// What is left of light that travelled the distance `d` inside: per channel
    /// `F + (1 - F) / (1 + (d / D)^P)` for P < 1000, and `exp(-(1 - F) d / D)` for P >= 1000
    /// ("POV-Ray 3.7 reference", interior, "Fade Distance and Fade Power"; both forms checked
    /// against POV-Ray 3.7's pictures of a slab: 0.6 of white through 2 D at P = 2 towards
    /// F = 0.5, `exp(-0.5)` through D at P = 1000).
    pub fn transmittance(&self, d: f32) -> Rgb {
        let x = (d / self.distance).max(0.0);
        let c = self.color;
        if self.power >= 1000.0 {
            let e = |f: f32| (-(1.0 - f) * x).exp();
            Rgb::new(e(c.r), e(c.g), e(c.b))
        } else {
            let k = 1.0 / (1.0 + crate::math::powf(x, self.power));
            c * (1.0 - k) + Rgb::splat(k)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f32, b: f32, tol: f32) -> bool {
        (a - b).abs() <= tol
    }

    #[test]
    fn fresnel_is_the_textbook_value_at_normal_incidence_and_one_at_grazing() {
        // at normal incidence F = ((n - 1) / (n + 1))^2: 0.04 for n = 1.5
        assert!(close(fresnel_unpolarized(1.0, 1.5), 0.04, 1e-5));
        assert!(close(fresnel_unpolarized(0.0, 1.5), 1.0, 1e-5));
        // no interface, no reflection
        assert!(close(fresnel_unpolarized(0.6, 1.0), 0.0, 1e-6));
    }

    #[test]
    fn fresnel_at_45_degrees_is_the_mean_of_the_two_polarisations() {
        // n = 1.5 at 45 degrees: Rs = 0.0920, Rp = 0.00847 (Fresnel's equations), mean 0.0502
        let c = std::f32::consts::FRAC_1_SQRT_2;
        let (ci, ct) = (c, (1.0f32 - 0.5 / 2.25).sqrt());
        let rs = ((ci - 1.5 * ct) / (ci + 1.5 * ct)).powi(2);
        let rp = ((ct - 1.5 * ci) / (ct + 1.5 * ci)).powi(2);
        assert!(close(fresnel_unpolarized(c, 1.5), 0.5 * (rs + rp), 1e-5));
        assert!(close(0.5 * (rs + rp), 0.0502, 2e-4));
    }

    #[test]
    fn fresnel_from_inside_past_the_critical_angle_reflects_everything() {
        // critical angle of glass 41.8 degrees: at 60 degrees cos = 0.5
        assert_eq!(fresnel_unpolarized(0.5, 1.0 / 1.5), 1.0);
        assert!(fresnel_unpolarized(0.9, 1.0 / 1.5) < 0.2);
    }

    #[test]
    fn variable_reflection_blends_min_and_max_by_the_falloff() {
        let v = VariableReflection { min: Rgb::splat(0.1), falloff: 2.0, fresnel: false };
        let max = Rgb::splat(0.9);
        // normal incidence: min; grazing: max; cos = 0.5: w = 0.25, 0.1 + 0.25 * 0.8 = 0.3
        assert!(close(v.at(1.0, max, 1.5).g, 0.1, 1e-6));
        assert!(close(v.at(0.0, max, 1.5).g, 0.9, 1e-6));
        assert!(close(v.at(0.5, max, 1.5).g, 0.3, 1e-5));
        let linear = VariableReflection { falloff: 1.0, ..v };
        assert!(close(linear.at(0.5, max, 1.5).r, 0.5, 1e-6));
    }

    #[test]
    fn fresnel_reflection_blends_by_the_reflectance() {
        let v = VariableReflection { min: Rgb::new(0.0, 1.0, 0.0), falloff: 1.0, fresnel: true };
        let r = v.at(1.0, Rgb::new(0.0, 0.0, 1.0), 1.5);
        // 4% of max and 96% of min at normal incidence
        assert!(close(r.b, 0.04, 1e-5) && close(r.g, 0.96, 1e-5) && r.r == 0.0);
    }

    #[test]
    fn the_metallic_curve_is_zero_at_normal_incidence_and_one_at_grazing() {
        assert!(metallic_fresnel(1.0) < 1e-5);
        assert!(close(metallic_fresnel(0.0), 1.0, 1e-4));
        // 60 degrees: x = 2/3, 0.014567225 / 0.4533^2 - 0.011612903 = 0.0593
        assert!(close(metallic_fresnel(0.5), 0.0593, 2e-4));
        let t = metallic_tint(Rgb::new(1.0, 0.5, 0.0), 0.5);
        assert_eq!(t, Rgb::new(1.0, 0.75, 0.5));
    }

    #[test]
    fn fade_halves_the_white_part_at_the_fade_distance() {
        let f = Fade { distance: 2.0, power: 2.0, color: Rgb::new(1.0, 0.0, 0.5) };
        // d = D: 1 / (1 + 1) of the unfaded part is left
        let t = f.transmittance(2.0);
        assert!(close(t.r, 1.0, 1e-6) && close(t.g, 0.5, 1e-6) && close(t.b, 0.75, 1e-6));
        // d = 2D, P = 2: 1 / (1 + 4)
        assert!(close(f.transmittance(4.0).g, 0.2, 1e-6));
        assert_eq!(f.transmittance(0.0), Rgb::WHITE);
    }

    #[test]
    fn fade_power_1000_and_above_is_exponential() {
        let f = Fade { distance: 1.0, power: 1000.0, color: Rgb::new(0.5, 0.0, 1.0) };
        let t = f.transmittance(2.0);
        assert!(close(t.r, (-1.0f32).exp(), 1e-6));
        assert!(close(t.g, (-2.0f32).exp(), 1e-6));
        assert_eq!(t.b, 1.0);
    }
}

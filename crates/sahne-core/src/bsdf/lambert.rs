//! The Lambertian lobe and the hemisphere samplers the diffuse and sheen lobes use, in a local
//! frame whose `z` is the normal.

use crate::sampler::concentric_disc;
use glam::{Vec2, Vec3};
use std::f32::consts::{FRAC_1_PI, PI};

/// A direction of the upper hemisphere drawn with density cos(theta) / pi, by Malley's method:
/// a uniform point of the disc lifted onto the hemisphere (pbrt-v4 section A.5.3).
#[inline]
pub fn sample_cosine(u: Vec2) -> Vec3 {
    let d = concentric_disc(u);
    Vec3::new(d.x, d.y, (1.0 - d.length_squared()).max(0.0).sqrt())
}

/// The density of [`sample_cosine`] at unit local `w`, per unit solid angle.
#[inline]
pub fn pdf_cosine(w: Vec3) -> f32 {
    w.z.max(0.0) * FRAC_1_PI
}

/// A direction of the upper hemisphere drawn uniformly (density 1 / (2 pi)).
#[inline]
pub fn sample_uniform(u: Vec2) -> Vec3 {
    let z = u.x;
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * PI * u.y;
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// The density of [`sample_uniform`] at unit local `w`, per unit solid angle.
#[inline]
pub fn pdf_uniform(w: Vec3) -> f32 {
    if w.z > 0.0 {
        0.5 * FRAC_1_PI
    } else {
        0.0
    }
}

/// f(wo, wi) cos(wi) of a Lambertian reflector of albedo 1: cos(wi) / pi in the upper
/// hemisphere (Lambert 1760; glTF 2.0 Appendix B, `diffuse_brdf`).
#[inline]
pub fn lambert_cos(wi: Vec3) -> f32 {
    wi.z.max(0.0) * FRAC_1_PI
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampler::Rng;

    #[test]
    fn cosine_samples_are_unit_and_above_the_surface_with_mean_cosine_two_thirds() {
        let mut rng = Rng::new(5, 0, 0);
        let n = 20_000;
        let mut sum = 0.0;
        for _ in 0..n {
            let w = sample_cosine(rng.next_vec2());
            assert!((w.length() - 1.0).abs() < 1e-4 && w.z >= 0.0);
            sum += w.z;
        }
        // E[cos] under cos/pi is 2/3
        assert!((sum / n as f32 - 2.0 / 3.0).abs() < 0.01);
    }

    #[test]
    fn uniform_samples_have_mean_cosine_one_half() {
        let mut rng = Rng::new(6, 0, 0);
        let n = 20_000;
        let sum: f32 = (0..n).map(|_| sample_uniform(rng.next_vec2()).z).sum();
        assert!((sum / n as f32 - 0.5).abs() < 0.01);
    }
}

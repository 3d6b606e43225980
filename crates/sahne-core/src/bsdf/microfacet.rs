//! The Trowbridge-Reitz (GGX) microfacet distribution, anisotropic, in a local shading frame
//! whose `z` is the macro-surface normal and whose `x` is the anisotropy direction.
//!
//! - D: Trowbridge and Reitz 1975, in the anisotropic form of Heitz 2014, "Understanding the
//!   Masking-Shadowing Function in Microfacet-Based BRDFs", JCGT 3(2), eq. 85;
//! - Lambda and the height-correlated G2 = 1 / (1 + Lambda(wo) + Lambda(wi)): Heitz 2014, eq. 86
//!   and eq. 99;
//! - visible normals D_wo(m) = G1(wo) max(0, wo.m) D(m) / wo.z: Heitz 2014, eq. 38, sampled by
//!   spherical caps (Dupuy and Benyoub 2023, "Sampling Visible GGX Normals with Spherical Caps",
//!   HPG), an exact sampler of that density.

use glam::{Vec2, Vec3};
use std::f32::consts::PI;

/// Below this alpha (in either direction) a lobe is treated as perfectly smooth, a delta
/// distribution: `roughness < 0.0316` for `alpha = roughness^2`. A GGX of smaller alpha peaks above
/// 3e5 and its samples and evaluations lose all their precision in f32.
pub const SMOOTH_ALPHA: f32 = 1e-3;

/// An anisotropic GGX distribution: `ax` the roughness along local `x`, `ay` along local `y`;
/// both at least [`SMOOTH_ALPHA`] (smoother lobes are deltas, handled by their callers).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ggx {
    /// Alpha along the local x axis (unitless, > 0).
    pub ax: f32,
    /// Alpha along the local y axis (unitless, > 0).
    pub ay: f32,
}

impl Ggx {
    /// The distribution of alphas `ax`, `ay`, or `None` when both are below [`SMOOTH_ALPHA`] (a
    /// smooth surface). One alpha below the threshold is raised to it.
    pub fn new(ax: f32, ay: f32) -> Option<Ggx> {
        if ax < SMOOTH_ALPHA && ay < SMOOTH_ALPHA {
            return None;
        }
        Some(Ggx { ax: ax.max(SMOOTH_ALPHA), ay: ay.max(SMOOTH_ALPHA) })
    }

    /// D(m): the density of microfacet normals `m` (unit, local) per unit solid angle, projected
    /// so that the integral of D(m) m.z over the hemisphere is 1; 0 below the surface.
    #[inline]
    pub fn d(&self, m: Vec3) -> f32 {
        if m.z <= 0.0 {
            return 0.0;
        }
        let e = (m.x / self.ax).powi(2) + (m.y / self.ay).powi(2) + m.z * m.z;
        1.0 / (PI * self.ax * self.ay * e * e)
    }

    /// Smith's Lambda(w) for unit local `w` (infinite at grazing w.z = 0, which makes G 0).
    #[inline]
    pub fn lambda(&self, w: Vec3) -> f32 {
        let t2 = ((self.ax * w.x).powi(2) + (self.ay * w.y).powi(2)) / (w.z * w.z);
        if !t2.is_finite() {
            return f32::INFINITY;
        }
        0.5 * ((1.0 + t2).sqrt() - 1.0)
    }

    /// G1(w) = 1 / (1 + Lambda(w)): the fraction of microfacets visible from `w`.
    #[inline]
    pub fn g1(&self, w: Vec3) -> f32 {
        1.0 / (1.0 + self.lambda(w))
    }

    /// The height-correlated masking-shadowing G2(wo, wi) (Heitz 2014, eq. 99).
    #[inline]
    pub fn g2(&self, wo: Vec3, wi: Vec3) -> f32 {
        1.0 / (1.0 + self.lambda(wo) + self.lambda(wi))
    }

    /// The density of normals visible from `w` (w.z > 0), per unit solid angle of `m`.
    #[inline]
    pub fn d_visible(&self, w: Vec3, m: Vec3) -> f32 {
        if w.z <= 0.0 {
            return 0.0;
        }
        self.g1(w) * w.dot(m).max(0.0) * self.d(m) / w.z
    }

    /// A microfacet normal drawn from [`Ggx::d_visible`] for `w` (w.z > 0) by spherical caps
    /// (Dupuy and Benyoub 2023, listing 3): stretch `w` to the unit-roughness configuration,
    /// sample the spherical cap of directions around it, unstretch.
    #[inline]
    pub fn sample_visible(&self, w: Vec3, u: Vec2) -> Option<Vec3> {
        let ws = Vec3::new(self.ax * w.x, self.ay * w.y, w.z).try_normalize()?;
        let phi = 2.0 * PI * u.x;
        let z = (1.0 - u.y) * (1.0 + ws.z) - ws.z;
        let sin_theta = (1.0 - z * z).clamp(0.0, 1.0).sqrt();
        let c = Vec3::new(sin_theta * phi.cos(), sin_theta * phi.sin(), z);
        let h = c + ws;
        let m = Vec3::new(self.ax * h.x, self.ay * h.y, h.z.max(0.0)).try_normalize()?;
        (m.z > 0.0).then_some(m)
    }

    /// The solid-angle pdf of `wi = reflect(wo, m)` for `m` drawn by [`Ggx::sample_visible`]:
    /// D_wo(m) / (4 |wo.m|) with `m` the half vector (Heitz 2018, eq. 17). Defined for `wi` on
    /// either side, so it integrates to 1 over the sphere.
    #[inline]
    pub fn pdf_reflect(&self, wo: Vec3, wi: Vec3) -> f32 {
        let Some(m) = (wo + wi).try_normalize() else { return 0.0 };
        let c = wo.dot(m);
        if m.z <= 0.0 || c <= 0.0 {
            return 0.0;
        }
        self.d_visible(wo, m) / (4.0 * c)
    }

    /// f(wo, wi) cos(wi) of a microfacet reflector whose Fresnel factor is 1, for `wo`, `wi` in
    /// the upper hemisphere and their half vector `m`: D G2 / (4 wo.z) (Walter et al. 2007,
    /// eq. 20, times wi.z).
    #[inline]
    pub fn reflect_cos(&self, wo: Vec3, wi: Vec3, m: Vec3) -> f32 {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return 0.0;
        }
        self.d(m) * self.g2(wo, wi) / (4.0 * wo.z)
    }
}

/// `wo` mirrored about the unit normal `m`: 2 (wo.m) m - wo (both pointing away).
#[inline]
pub fn reflect(wo: Vec3, m: Vec3) -> Vec3 {
    2.0 * wo.dot(m) * m - wo
}

/// `wo` refracted through the interface of unit normal `m` (on `wo`'s side) with `eta` = n_other
/// / n_wo (Snell's law, vectors pointing away); `None` on total internal reflection.
#[inline]
pub fn refract(wo: Vec3, m: Vec3, eta: f32) -> Option<Vec3> {
    let cos_o = wo.dot(m);
    let sin2_t = (1.0 - cos_o * cos_o).max(0.0) / (eta * eta);
    if sin2_t >= 1.0 {
        return None;
    }
    let cos_t = (1.0 - sin2_t).sqrt();
    (-wo / eta + (cos_o / eta - cos_t) * m).try_normalize()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampler::Rng;

    #[test]
    fn projected_distribution_integrates_to_one_for_isotropic_and_anisotropic_alphas() {
        for (ax, ay) in [(0.2, 0.2), (0.5, 0.5), (0.3, 0.8), (1.0, 1.0)] {
            let g = Ggx::new(ax, ay).unwrap();
            // midpoint rule in (cos theta, phi)
            let (nt, np) = (400, 200);
            let mut sum = 0.0f64;
            for i in 0..nt {
                let z = (i as f32 + 0.5) / nt as f32;
                let s = (1.0 - z * z).sqrt();
                for j in 0..np {
                    let phi = 2.0 * PI * (j as f32 + 0.5) / np as f32;
                    let m = Vec3::new(s * phi.cos(), s * phi.sin(), z);
                    sum += (g.d(m) * z) as f64;
                }
            }
            let integral = sum * 2.0 * PI as f64 / (nt * np) as f64;
            assert!((integral - 1.0).abs() < 0.01, "{ax} {ay}: {integral}");
        }
    }

    #[test]
    fn visible_normals_are_in_front_of_the_view_and_above_the_surface() {
        let g = Ggx::new(0.6, 0.2).unwrap();
        let mut rng = Rng::new(1, 2, 3);
        for k in 0..2000 {
            let z = (k as f32 + 0.5) / 2000.0;
            let w = Vec3::new((1.0 - z * z).sqrt(), 0.0, z);
            let m = g.sample_visible(w, rng.next_vec2()).unwrap();
            assert!(m.z > 0.0 && w.dot(m) >= -1e-5, "{w} {m}");
            assert!((m.length() - 1.0).abs() < 1e-4);
        }
    }

    #[test]
    fn refraction_obeys_snell_and_fails_past_the_critical_angle() {
        let theta = 30f32.to_radians();
        let wo = Vec3::new(theta.sin(), 0.0, theta.cos());
        let wi = refract(wo, Vec3::Z, 1.5).unwrap();
        assert!((wi.x + theta.sin() / 1.5).abs() < 1e-6 && wi.z < 0.0);
        let theta = 60f32.to_radians();
        assert!(refract(Vec3::new(theta.sin(), 0.0, theta.cos()), Vec3::Z, 1.0 / 1.5).is_none());
    }

    #[test]
    fn grazing_directions_give_zero_masking_and_no_nan() {
        let g = Ggx::new(0.3, 0.3).unwrap();
        let w = Vec3::X;
        assert_eq!(g.g1(w), 0.0);
        assert_eq!(g.d_visible(w, Vec3::Z), 0.0);
        assert_eq!(g.pdf_reflect(Vec3::Z, -Vec3::Z), 0.0);
        assert!(Ggx::new(0.0, 0.0).is_none());
    }
}

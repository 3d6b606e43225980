//! The format's Whitted material read physically ("scene-format.md", "The path integrator").
//!
//! - `diffuse` (k_d C): a Lambertian reflector of that albedo;
//! - `glossy` (k_s times the highlight tint) with the Phong exponent n: a GGX microfacet reflector
//!   with Fresnel factor 1 scaled by `glossy`, of alpha `sqrt(2 / (n + 2))`, the Phong-to-
//!   microfacet correspondence of Walter et al. 2007 ("Microfacet Models for Refraction through
//!   Rough Surfaces", EGSR, section 5.2). An exponent so high that alpha falls below
//!   [`super::microfacet::SMOOTH_ALPHA`] (n > about 2e6) makes it a mirror;
//! - `mirror` (k_r times the tint): a perfect mirror of that reflectance;
//! - `transmission` (k_t) with `ior`: k_t times a smooth dielectric of index `ior` (exact
//!   Fresnel: the share F reflects as a mirror, 1 - F refracts, with the radiance scaling
//!   1 / eta^2); an `ior` of 1 lets the light pass straight through.
//!
//! Energy: the lobes' albedos are at most their weights (GGX with F = 1 loses a little to
//! single scattering, the dielectric splits k_t between reflection and refraction), so when
//! `diffuse + glossy + mirror + transmission` exceeds 1 in any channel, every lobe is scaled by
//! 1 / (that largest channel sum): the BSDF never reflects more than it receives, and the
//! lobes keep their proportions.

use super::fresnel::dielectric;
use super::lambert::lambert_cos;
use super::microfacet::{refract, Ggx};
use super::{Lobes, Local, LOBES};
use crate::math::Rgb;
use glam::Vec3;

/// The format's Whitted material read physically ("scene-format.md": `diffuse * color` a
/// Lambertian reflectance, `reflection` a perfect mirror, `transparency` a smooth dielectric of
/// index `ior`, `specular` and `shininess` a glossy lobe); see the module documentation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WhittedLobes {
    /// k_d C: the Lambertian albedo (linear RGB, C the surface colour at the point).
    pub diffuse: Rgb,
    /// k_s times the highlight tint (white, or C for metals): the glossy lobe's weight.
    pub glossy: Rgb,
    /// The Phong exponent n (>= 0) of the glossy lobe.
    pub shininess: f32,
    /// k_r times the tint: the mirror's reflectance.
    pub mirror: Rgb,
    /// k_t in [0, 1]: the weight of the smooth dielectric.
    pub transmission: f32,
    /// The index of refraction of the inside (>= 1; 1 passes straight through).
    pub ior: f32,
}

/// [`WhittedLobes`] sanitised and scaled so that they never create energy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct WhittedModel {
    diffuse: Rgb,
    glossy: Rgb,
    mirror: Rgb,
    kt: f32,
    ior: f32,
    lobes: Lobes,
}

fn clean(c: Rgb) -> Rgb {
    let f = |x: f32| if x.is_nan() { 0.0 } else { x.clamp(0.0, f32::MAX) };
    Rgb::new(f(c.r), f(c.g), f(c.b))
}

fn avg(c: Rgb) -> f32 {
    (c.r + c.g + c.b) / 3.0
}

impl WhittedModel {
    pub(super) fn new(m: &WhittedLobes) -> WhittedModel {
        let (diffuse, mut glossy, mut mirror) =
            (clean(m.diffuse), clean(m.glossy), clean(m.mirror));
        let kt = if m.transmission.is_nan() { 0.0 } else { m.transmission.clamp(0.0, 1.0) };
        let n = if m.shininess.is_nan() { 0.0 } else { m.shininess.max(0.0) };
        let mut spec = Ggx::new((2.0 / (n + 2.0)).sqrt(), (2.0 / (n + 2.0)).sqrt());
        if spec.is_none() {
            mirror += glossy;
            glossy = Rgb::BLACK;
        }
        // no highlight (k_s = 0): no glossy lobe to evaluate at every light sample
        if glossy.is_black() {
            spec = None;
        }
        let sum = diffuse + glossy + mirror + Rgb::splat(kt);
        let s = 1.0 / sum.max_channel().max(1.0);
        WhittedModel {
            diffuse: diffuse * s,
            glossy: glossy * s,
            mirror: mirror * s,
            kt: kt * s,
            ior: if m.ior.is_nan() { 1.0 } else { m.ior.clamp(1.0, 10.0) },
            lobes: Lobes { spec, trans: None, thin: false, coat: None },
        }
    }

    pub(super) fn lobes(&self) -> &Lobes {
        &self.lobes
    }

    pub(super) fn eta(&self) -> f32 {
        self.ior
    }

    pub(super) fn has_non_delta(&self) -> bool {
        !self.diffuse.is_black() || !self.glossy.is_black()
    }

    /// The exact Fresnel reflectance of the dielectric lobe at `wo`'s cosine.
    fn fresnel(&self, l: &Local, cos: f32) -> f32 {
        if self.kt <= 0.0 {
            return 0.0;
        }
        dielectric(cos, l.etap)
    }

    pub(super) fn eval(&self, l: &Local, wo: Vec3, wi: Vec3) -> Rgb {
        if wi.dot(l.ng) <= 0.0 {
            return Rgb::BLACK;
        }
        let (wo_b, wi_b) = (l.base.to_local(wo), l.base.to_local(wi));
        if wi_b.z <= 0.0 {
            return Rgb::BLACK;
        }
        let mut f = self.diffuse * lambert_cos(wi_b);
        if let (Some(g), Some(m)) = (self.lobes.spec, (wo_b + wi_b).try_normalize()) {
            f += self.glossy * g.reflect_cos(wo_b, wi_b, m);
        }
        f
    }

    pub(super) fn weights(&self, l: &Local, wo: Vec3) -> [f32; LOBES] {
        let c = l.base.to_local(wo).z;
        let fr = self.fresnel(l, c);
        let mut w = [0.0; LOBES];
        w[super::DIFFUSE] = avg(self.diffuse);
        w[super::SPECULAR] = avg(self.glossy);
        w[super::DELTA_SPECULAR] = avg(self.mirror) + self.kt * fr;
        w[super::DELTA_TRANSMISSION] = self.kt * (1.0 - fr);
        w
    }

    pub(super) fn delta(&self, lobe: usize, l: &Local, wo: Vec3) -> Option<(Vec3, Rgb)> {
        let wo_b = l.base.to_local(wo);
        let fr = self.fresnel(l, wo_b.z);
        match lobe {
            super::DELTA_SPECULAR => {
                let wi = l.base.to_world(Vec3::new(-wo_b.x, -wo_b.y, wo_b.z));
                (wi.dot(l.ng) > 0.0).then_some((wi, self.mirror + Rgb::splat(self.kt * fr)))
            }
            super::DELTA_TRANSMISSION => {
                let wi = l.base.to_world(refract(wo_b, Vec3::Z, l.etap)?);
                let w = self.kt * (1.0 - fr) / (l.etap * l.etap);
                (wi.dot(l.ng) < 0.0).then_some((wi, Rgb::splat(w)))
            }
            _ => None,
        }
    }
}

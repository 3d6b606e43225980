//! The geometry of rough dielectric transmission (Walter et al. 2007, "Microfacet Models for
//! Refraction through Rough Surfaces", EGSR) and of thin-walled passage, in a local frame whose
//! `z` is the normal on `wo`'s side. `etap` is n of the far side over n of `wo`'s side.

use super::microfacet::Ggx;
use glam::Vec3;

/// The generalised half vector of a refraction from `wo` (above) to `wi` (below): the unit
/// microfacet normal `m` (m.z > 0) that refracts one into the other, -(wo + etap wi) normalised
/// (Walter et al. 2007, eq. 16); `None` when no microfacet facing both does so.
#[inline]
pub fn refraction_normal(etap: f32, wo: Vec3, wi: Vec3) -> Option<Vec3> {
    if wo.z <= 0.0 || wi.z >= 0.0 {
        return None;
    }
    let mut m = (wo + wi * etap).try_normalize()?;
    if m.z < 0.0 {
        m = -m;
    }
    (wo.dot(m) > 0.0 && wi.dot(m) < 0.0).then_some(m)
}

/// Walter et al. 2007's BTDF (eq. 21) with Fresnel factor 1, times |cos(wi)|, divided by etap^2
/// (the radiance scaling of non-symmetric transport, Veach 1997, section 5.2):
/// D G2 |wi.m| |wo.m| / (wo.z (wi.m + wo.m / etap)^2 etap^2), for `m` from
/// [`refraction_normal`].
#[inline]
pub fn btdf_cos(g: &Ggx, etap: f32, wo: Vec3, wi: Vec3, m: Vec3) -> f32 {
    let (co, ci) = (wo.dot(m), wi.dot(m));
    let denom = ci + co / etap;
    g.d(m) * g.g2(wo, wi) * (ci * co).abs() / (wo.z * denom * denom * etap * etap)
}

/// The pdf of `wi = refract(wo, m, etap)` for `m` drawn from GGX's visible normals: D_wo(m)
/// times the Jacobian |wi.m| / (wi.m + wo.m / etap)^2 of the generalised half vector (Walter et
/// al. 2007, eq. 17), for `wo` above and `wi` below the local surface.
#[inline]
pub fn pdf_refract(g: &Ggx, etap: f32, wo: Vec3, wi: Vec3) -> f32 {
    let Some(m) = refraction_normal(etap, wo, wi) else { return 0.0 };
    let (co, ci) = (wo.dot(m), wi.dot(m));
    let denom = ci + co / etap;
    g.d_visible(wo, m) * ci.abs() / (denom * denom)
}

/// `w` mirrored through the surface plane: thin-walled passage sends the light GGX would reflect
/// to `w` out on the other side at `mirror(w)`, unbent.
#[inline]
pub fn mirror(w: Vec3) -> Vec3 {
    Vec3::new(w.x, w.y, -w.z)
}

/// The cosine on the outside of an interface of index `ior` (outside 1) for light at cosine
/// `cos_in` inside it, by Snell's law; `None` past the critical angle (total internal
/// reflection).
#[inline]
pub fn outside_cosine(cos_in: f32, ior: f32) -> Option<f32> {
    let sin2 = (1.0 - cos_in * cos_in).max(0.0) * ior * ior;
    (sin2 < 1.0).then(|| (1.0 - sin2).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bsdf::microfacet::refract;

    #[test]
    fn refraction_normal_recovers_the_microfacet_that_refracted() {
        let m = Vec3::new(0.3, -0.2, 1.0).normalize();
        let wo = Vec3::new(-0.5, 0.1, 0.8).normalize();
        for etap in [1.5, 1.0 / 1.1] {
            let wi = refract(wo, m, etap).unwrap();
            let back = refraction_normal(etap, wo, wi).unwrap();
            assert!((back - m).length() < 1e-4, "{etap}: {back} vs {m}");
        }
        assert!(refraction_normal(1.5, wo, wo).is_none());
    }

    #[test]
    fn outside_cosine_follows_snell_and_stops_at_the_critical_angle() {
        // 30 degrees inside glass leaves at asin(0.75)
        let c = outside_cosine(30f32.to_radians().cos(), 1.5).unwrap();
        assert!((c - 0.75f32.asin().cos()).abs() < 1e-5);
        assert!(outside_cosine(0.5, 1.5).is_none());
    }
}

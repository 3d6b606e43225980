//! The lights read physically, as the "path" integrator reads them (`scene-format.md`): a point
//! or spot light gives `color * intensity / r^2` (its `falloff` ignored), a directional light an
//! irradiance of `color * intensity`, and an area light emits the radiance
//! `color * intensity / area` from both faces and is seen by the rays that meet it. POV-Ray's
//! parallel and cylinder lights are read as directional ones limited to their beam, a spot's
//! `tightness` is kept; the fading and POV-Ray's ways with area lights ([`super::AreaOptions`]) are
//! left to "whitted" (an area light is its parallelogram here).

use glam::{Vec2, Vec3};

use super::{spot_falloff, Light};
use crate::geometry::Ray;
use crate::math::Rgb;

/// A light sample for the path tracer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightLi {
    /// The point on the light; `None` for a directional light.
    pub point: Option<Vec3>,
    /// Unit direction from the shading point towards the light.
    pub wi: Vec3,
    /// The radiance arriving (for a delta light: irradiance, to be used without a pdf).
    pub li: Rgb,
    /// The solid-angle pdf of `wi` (1 for delta lights).
    pub pdf: f32,
    /// The light is a point or a direction: no BSDF sample can meet it.
    pub delta: bool,
}

/// Where a ray meets an area light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightHit {
    /// The ray parameter.
    pub t: f32,
    /// The radiance the light sends back along the ray.
    pub le: Rgb,
    /// The solid-angle pdf with which [`Light::sample_li`] would have chosen this direction
    /// from the ray's origin.
    pub pdf: f32,
}

impl Light {
    /// True for the lights no ray can meet (point, spot, directional): only light sampling
    /// finds them.
    #[inline]
    pub fn is_delta(&self) -> bool {
        !matches!(self, Light::Area { .. })
    }

    /// The light as seen from `p` for the path tracer; `u` picks the point on an area light.
    #[inline]
    pub fn sample_li(&self, p: Vec3, u: Vec2) -> Option<LightLi> {
        match *self {
            Light::Point { position, intensity, .. } => {
                let d = position - p;
                let d2 = d.length_squared();
                let wi = d.try_normalize()?;
                Some(LightLi {
                    point: Some(position),
                    wi,
                    li: intensity / d2,
                    pdf: 1.0,
                    delta: true,
                })
            }
            Light::Spot { position, axis, cos_outer, cos_inner, intensity, tightness, .. } => {
                let d = position - p;
                let wi = d.try_normalize()?;
                let cos = (-wi).dot(axis);
                let f =
                    spot_falloff(cos, cos_outer, cos_inner) * super::povray::tight(cos, tightness);
                (f > 0.0).then_some(())?;
                let li = intensity * (f / d.length_squared());
                Some(LightLi { point: Some(position), wi, li, pdf: 1.0, delta: true })
            }
            Light::Directional { to_light, intensity } => {
                Some(LightLi { point: None, wi: to_light, li: intensity, pdf: 1.0, delta: true })
            }
            Light::Parallel { position, to_light, beam, intensity, .. } => {
                // the beam as "whitted" draws it, without the fading
                let s = super::povray::parallel(
                    position,
                    to_light,
                    beam,
                    intensity,
                    super::Falloff::None,
                    p,
                )?;
                Some(LightLi { point: s.point, wi: s.wi, li: s.li, pdf: 1.0, delta: true })
            }
            Light::Area { center, u: eu, v: ev, intensity, .. } => {
                let q = center + (u.x - 0.5) * eu + (u.y - 0.5) * ev;
                let n = eu.cross(ev);
                let area = n.length();
                let d = q - p;
                let d2 = d.length_squared();
                let wi = d.try_normalize()?;
                let cos = (n.dot(wi) / area).abs();
                (cos > 0.0 && area > 0.0).then_some(())?;
                let pdf = d2 / (area * cos);
                Some(LightLi { point: Some(q), wi, li: intensity / area, pdf, delta: false })
            }
        }
    }

    /// Where `ray` meets this light in `(0, t_max)`: only area lights can be met.
    #[inline]
    pub fn hit(&self, ray: &Ray, t_max: f32) -> Option<LightHit> {
        let Light::Area { center, u, v, intensity, .. } = *self else { return None };
        let n = u.cross(v);
        let area = n.length();
        let denom = n.dot(ray.dir);
        if denom == 0.0 || area == 0.0 {
            return None;
        }
        let t = n.dot(center - ray.origin) / denom;
        if !(t > 0.0 && t < t_max) {
            return None;
        }
        let q = ray.at(t) - center;
        // coordinates along u and v of the hit, in [-1/2, 1/2] inside
        let (uu, vv, uv) = (u.dot(u), v.dot(v), u.dot(v));
        let (qu, qv) = (q.dot(u), q.dot(v));
        let det = uu * vv - uv * uv;
        let a = (qu * vv - qv * uv) / det;
        let b = (qv * uu - qu * uv) / det;
        if a.abs() > 0.5 || b.abs() > 0.5 {
            return None;
        }
        let len = ray.dir.length();
        let dist = t * len;
        let cos = (denom / (area * len)).abs();
        let pdf = dist * dist / (area * cos);
        Some(LightHit { t, le: intensity / area, pdf })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampler::Rng;

    fn square() -> Light {
        Light::Area {
            center: Vec3::new(0.0, 2.0, 0.0),
            u: Vec3::new(1.0, 0.0, 0.0),
            v: Vec3::new(0.0, 0.0, 2.0),
            nu: 1,
            nv: 1,
            intensity: Rgb::splat(4.0),
            options: None,
        }
    }

    #[test]
    fn an_area_light_sampled_and_hit_agrees_on_radiance_and_pdf() {
        let l = square();
        let p = Vec3::new(0.2, 0.0, 0.1);
        let mut rng = Rng::new(3, 1, 4);
        for _ in 0..100 {
            let s = l.sample_li(p, rng.next_vec2()).unwrap();
            assert_eq!(s.li, Rgb::splat(2.0));
            let h = l.hit(&Ray::new(p, s.wi), f32::INFINITY).expect("the sampled point is hit");
            assert!((h.pdf - s.pdf).abs() < 1e-3 * s.pdf, "{} vs {}", h.pdf, s.pdf);
            assert!((p + h.t * s.wi - s.point.unwrap()).length() < 1e-4);
        }
        assert!(l.hit(&Ray::new(p, Vec3::new(1.0, 0.1, 0.0).normalize()), 100.0).is_none());
    }

    #[test]
    fn the_solid_angle_pdf_of_an_area_light_integrates_its_radiance_to_its_irradiance() {
        // irradiance under a small square light straight above: E ~ L A cos / d^2
        let l = square();
        let p = Vec3::ZERO;
        let mut rng = Rng::new(7, 7, 7);
        let n = 20_000;
        let mut e = 0.0;
        for _ in 0..n {
            let s = l.sample_li(p, rng.next_vec2()).unwrap();
            e += s.li.r * s.wi.y / s.pdf;
        }
        e /= n as f32;
        // by quadrature over the square
        let mut q = 0.0;
        let m = 200;
        for i in 0..m {
            for j in 0..m {
                let x = (i as f32 + 0.5) / m as f32 - 0.5;
                let z = 2.0 * ((j as f32 + 0.5) / m as f32 - 0.5);
                let d = Vec3::new(x, 2.0, z);
                let d2 = d.length_squared();
                let cos = 2.0 / d2.sqrt();
                q += 2.0 * cos * cos / d2 * (2.0 / (m * m) as f32);
            }
        }
        assert!((e - q).abs() < 0.01 * q, "{e} vs {q}");
    }
}

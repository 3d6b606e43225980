use glam::{DVec3, Vec2, Vec3};

use super::poly::{first_hit, roots_in, MAX_DEGREE};
use super::{oriented, LineRoots};
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Bounds3;

/// A ring torus, POV-Ray's `torus { R, r }`: the points within `minor_radius` of the circle of
/// `major_radius` around `center` in the plane through it across +y. Any other placement is a
/// transform around it. Spindle and horn tori (`minor_radius >= major_radius`) are not
/// represented: the implicit quartic there has an inner surface that is no part of the tube.
///
/// (u, v): u the angle around the y axis over 2 pi, from +x towards -z (as on spheres); v the
/// angle around the tube over 2 pi, 0 on the outer equator and growing upwards (+y) there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Torus {
    /// The centre.
    pub center: Vec3,
    /// The radius of the circle the tube follows, > `minor_radius`.
    pub major_radius: f32,
    /// The radius of the tube, > 0.
    pub minor_radius: f32,
}

impl Torus {
    /// World-space bounds: tight.
    pub fn bounds(&self) -> Bounds3 {
        let (big, r) = (self.major_radius + self.minor_radius, self.minor_radius);
        let e = Vec3::new(big, r, big);
        Bounds3::new(self.center - e, self.center + e)
    }

    /// The roots in `(lo, hi)` of the quartic along the ray, in the ray's own parameter.
    ///
    /// The quartic of `(|p|^2 + R^2 - r^2)^2 = 4 R^2 (p_x^2 + p_z^2)` (p relative to the
    /// centre) is set up in f64 for a unit direction from the point of the line closest to the
    /// centre: there the coefficients have the size of the torus, not of the origin's
    /// distance, so a far camera loses no digits to cancellation. Only the part of the line
    /// inside the bounding box is searched; the roots are isolated between the critical
    /// points and polished by Newton steps (see `poly`), so grazing rays and rays seen
    /// edge-on keep both roots of a close pair.
    fn roots(&self, ray: &Ray, lo: f64, hi: f64) -> ([f64; MAX_DEGREE], usize) {
        let Some((c, s, (shift, len))) = self.quartic(ray, lo, hi) else {
            return ([0.0; MAX_DEGREE], 0);
        };
        let (mut out, n) = roots_in(&c, s.0, s.1);
        for s in &mut out[..n] {
            *s = shift + *s / len;
        }
        (out, n)
    }

    /// The quartic along the ray (see [`Torus::roots`]) in the distance s from the line's
    /// point nearest the centre, the interval of s to search, and the map back to the ray's
    /// parameter (`t = shift + s / len`) as `(shift, len)`; `None` when the line misses the
    /// bounding box within `(lo, hi)`.
    #[allow(clippy::type_complexity)]
    fn quartic(&self, ray: &Ray, lo: f64, hi: f64) -> Option<([f64; 5], (f64, f64), (f64, f64))> {
        let o = ray.origin.as_dvec3() - self.center.as_dvec3();
        let d = ray.dir.as_dvec3();
        let len = d.length();
        if len <= 0.0 || !len.is_finite() {
            return None;
        }
        let big = self.major_radius as f64;
        let r = self.minor_radius as f64;
        // the line's part inside the bounding box (slabs)
        let ext = DVec3::new(big + r, r, big + r);
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        for i in 0..3 {
            if d[i] == 0.0 {
                // parallel to this slab: inside it throughout, or never
                if o[i].abs() > ext[i] {
                    return None;
                }
                continue;
            }
            let (a, b) = ((-ext[i] - o[i]) / d[i], (ext[i] - o[i]) / d[i]);
            t0 = t0.max(a.min(b));
            t1 = t1.min(a.max(b));
        }
        let (t0, t1) = (t0.max(lo), t1.min(hi));
        if t0 > t1 || t0.is_nan() || t1.is_nan() {
            return None;
        }
        let dir = d / len;
        let shift = -o.dot(dir) / len; // the ray parameter of the closest point to the centre
        let p = o + d * shift;
        let m = p.dot(p);
        let f = p.dot(dir);
        let g = m + big * big - r * r;
        let q2 = dir.x * dir.x + dir.z * dir.z;
        let q1 = p.x * dir.x + p.z * dir.z;
        let q0 = p.x * p.x + p.z * p.z;
        let four_r2 = 4.0 * big * big;
        // (s^2 + 2 f s + g)^2 - 4 R^2 (q2 s^2 + 2 q1 s + q0), s the distance from p along dir
        let c = [
            g * g - four_r2 * q0,
            4.0 * f * g - 2.0 * four_r2 * q1,
            4.0 * f * f + 2.0 * g - four_r2 * q2,
            4.0 * f,
            1.0,
        ];
        // the box interval in s; widened by a hair so that a root on the box's face stays in
        let pad = 1e-9 * (big + r);
        let s0 = (t0 - shift) * len - pad;
        let s1 = (t1 - shift) * len + pad;
        Some((c, (s0, s1), (shift, len)))
    }

    /// Every parameter `t` (any sign) at which the infinite line `ray.origin + t ray.dir`
    /// crosses the surface, ascending: 0, 2 or 4 of them. A tangent
    /// line's double root is left out, so the inside state toggles at every root returned.
    pub fn line_roots(&self, ray: &Ray) -> LineRoots {
        let (r, n) = self.roots(ray, f64::NEG_INFINITY, f64::INFINITY);
        LineRoots::from_f64(r[..n].iter().copied())
    }

    /// The closest hit in `(0, t_max)`.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<f32> {
        let (c, s, (shift, len)) = self.quartic(ray, 0.0, t_max as f64)?;
        first_hit(&c, s, t_max, |s| shift + s / len)
    }

    /// How many times the segment `(0, t_max)` of the ray crosses the surface.
    pub fn crossings(&self, ray: &Ray, t_max: f32) -> u32 {
        let (r, n) = self.roots(ray, 0.0, t_max as f64);
        r[..n].iter().map(|&t| t as f32).filter(|&t| t > 0.0 && t < t_max).count() as u32
    }

    /// Whether `p` lies inside the solid (its surface included): within the minor radius of
    /// the major circle.
    pub fn contains(&self, p: Vec3) -> bool {
        let q = p - self.center;
        let rho = (q.x * q.x + q.z * q.z).sqrt() - self.major_radius;
        rho * rho + q.y * q.y <= self.minor_radius * self.minor_radius
    }

    /// The surface interaction at parameter `t`: the normal points from the nearest point of
    /// the major circle to the hit, the hit is projected onto the surface, and (u, v) are as
    /// documented on [`Torus`].
    pub fn interaction(&self, ray: &Ray, t: f32) -> SurfaceInteraction {
        let q = ray.at(t) - self.center;
        let rho = (q.x * q.x + q.z * q.z).sqrt();
        // the direction away from the y axis; on the axis (not on a ring torus), any
        let (ct, st) = if rho > 0.0 { (q.x / rho, -q.z / rho) } else { (1.0, 0.0) };
        let across = Vec3::new(ct, 0.0, -st);
        let ring = across * self.major_radius;
        let n = (q - ring).try_normalize().unwrap_or(across);
        let p = self.center + ring + n * self.minor_radius;
        let tau = std::f32::consts::TAU;
        let theta = st.atan2(ct);
        let phi = n.y.atan2(n.dot(across));
        let wrap = |a: f32| {
            let u = a / tau;
            if u < 0.0 {
                u + 1.0
            } else {
                u
            }
        };
        let uv = Vec2::new(wrap(theta), wrap(phi));
        // p = c + (R + r cos phi) across(theta) + r sin phi y: dp/dtheta along (-sin, 0, -cos)
        let tangent = Vec3::new(-st, 0.0, -ct);
        // n x tangent = dp/dphi / r: the bitangent runs where v grows
        let bitangent = n.cross(tangent);
        let arm = self.major_radius + self.minor_radius * n.dot(across);
        let dpduv = [tangent * (tau * arm), bitangent * (tau * self.minor_radius)];
        let dnduv = [tangent * (tau * n.dot(across)), bitangent * tau];
        let si = oriented(ray, p, (n, n), uv, (tangent, 1.0));
        SurfaceInteraction { dpduv, dnduv, ..si }
    }
}

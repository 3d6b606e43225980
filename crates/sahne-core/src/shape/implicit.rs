//! What the implicit surfaces ([`super::PolySurface`], [`super::Superellipsoid`],
//! [`super::Blob`]) share: the ray re-expressed in f64 from a point near the object, with a
//! unit direction (so that the function along it has coefficients of the object's size, not of
//! the origin's distance), the part of the line inside a box, and the surface interaction of a
//! normal given as a gradient.

use glam::{DVec3, Vec2, Vec3};

use super::oriented;
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Frame;

/// A ray's line as `p + s dir` in f64: `dir` unit, `p` the point of the line closest to the
/// anchor the line was made for; `t = shift + s / len` maps back to the ray's own parameter.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Line {
    /// The point of the line closest to the anchor (in the anchor's space).
    pub p: DVec3,
    /// The unit direction.
    pub dir: DVec3,
    /// The ray parameter of `p`.
    pub shift: f64,
    /// The length of the ray's direction.
    pub len: f64,
}

impl Line {
    /// The line of `ray` relative to `anchor` (the anchor becomes the origin of `p`); `None`
    /// for a zero or non-finite direction.
    pub fn new(ray: &Ray, anchor: DVec3) -> Option<Line> {
        let o = ray.origin.as_dvec3() - anchor;
        let d = ray.dir.as_dvec3();
        let len = d.length();
        if len <= 0.0 || !len.is_finite() || !o.is_finite() {
            return None;
        }
        let dir = d / len;
        let shift = -o.dot(dir) / len;
        Some(Line { p: o + d * shift, dir, shift, len })
    }

    /// The distance `s` along the line of ray parameter `t`.
    #[inline]
    pub fn s_of(&self, t: f64) -> f64 {
        (t - self.shift) * self.len
    }

    /// The ray parameter of distance `s`.
    #[inline]
    pub fn t_of(&self, s: f64) -> f64 {
        self.shift + s / self.len
    }

    /// The point at distance `s`.
    #[inline]
    pub fn at(&self, s: f64) -> DVec3 {
        self.p + self.dir * s
    }

    /// The interval of `s` in which the line is inside the box `[lo, hi]` (slabs, per axis);
    /// `None` when it misses the box.
    pub fn box_interval(&self, lo: DVec3, hi: DVec3) -> Option<(f64, f64)> {
        let (mut s0, mut s1) = (f64::NEG_INFINITY, f64::INFINITY);
        for i in 0..3 {
            if self.dir[i] == 0.0 {
                // parallel to this slab: inside it throughout, or never
                if self.p[i] < lo[i] || self.p[i] > hi[i] {
                    return None;
                }
                continue;
            }
            let (a, b) = ((lo[i] - self.p[i]) / self.dir[i], (hi[i] - self.p[i]) / self.dir[i]);
            s0 = s0.max(a.min(b));
            s1 = s1.min(a.max(b));
        }
        (s0 <= s1).then_some((s0, s1))
    }

    /// The interval of `s` that ray parameters in `(lo, hi)` map to, clipped to `(a, b)`.
    pub fn clip(&self, (a, b): (f64, f64), lo: f64, hi: f64) -> Option<(f64, f64)> {
        let (s0, s1) = (a.max(self.s_of(lo)), b.min(self.s_of(hi)));
        (s0 < s1).then_some((s0, s1))
    }
}

/// The surface interaction at ray parameter `t` of a surface whose outward normal there is
/// along `grad` (a gradient of the implicit function, pointing to where it grows outwards); a
/// zero or non-finite gradient (a singular point) falls back to facing the ray. The surface has
/// no (u, v) parametrisation: uv is zero and the tangent is the normal's frame's `x`.
pub(crate) fn gradient_interaction(ray: &Ray, t: f32, grad: DVec3) -> SurfaceInteraction {
    let p = ray.at(t);
    let n = grad.as_vec3().try_normalize().unwrap_or_else(|| {
        let g = grad.normalize_or_zero().as_vec3();
        g.try_normalize().unwrap_or(-ray.dir.normalize_or(Vec3::Y))
    });
    let f = Frame::from_z(n);
    oriented(ray, p, (n, n), Vec2::ZERO, (f.x, crate::geometry::bitangent_sign(n, f.x, f.y)))
}

use glam::{DVec3, Vec2, Vec3};

use super::{oriented, LineRoots};
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Bounds3;

/// A truncated cone, POV-Ray's `cone` (and, with equal radii, its `cylinder`): the points whose
/// height `z` along the axis from `base` to `cap` lies in `[0, h]` (`h = |cap - base|`) and
/// whose distance from the axis is at most `r(z) = base_radius + (cap_radius - base_radius) z /
/// h`, closed by two flat caps unless `open` (then only the side is there, and the shape is not
/// a closed solid). Either radius may be 0 (a pointed cone), not both.
///
/// The local frame is `(axis_u, axis_v, axis)`, right-handed, with `axis = (cap - base) / h`.
/// (u, v) on the side: u the angle around the axis over 2 pi, from `axis_u` towards `axis_v`
/// (for an axis along +y, from +x towards -z as on spheres), v = z / h. On a cap: the local
/// (x, y) across the cap, mapped from `[-r, r]` to `[0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cone {
    /// The centre of the base, world space.
    pub base: Vec3,
    /// The radius at the base, >= 0.
    pub base_radius: f32,
    /// The centre of the cap end, world space, not equal to `base`.
    pub cap: Vec3,
    /// The radius at the cap end, >= 0; not both radii 0.
    pub cap_radius: f32,
    /// Whether the two flat ends are left out.
    pub open: bool,
    /// The unit axis, `(cap - base) / h`.
    pub axis: Vec3,
    /// The first unit axis across the axis.
    pub axis_u: Vec3,
    /// `axis x axis_u`, the second unit axis across.
    pub axis_v: Vec3,
    /// The height `h = |cap - base|` > 0.
    pub height: f32,
}

/// The surface parts of a cone, as [`Cone::interaction`] tells them apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Part {
    Side,
    Base,
    Cap,
}

impl Cone {
    /// The cone from `base` (radius `base_radius`) to `cap` (radius `cap_radius`); `None` when
    /// the two points coincide, a radius is negative or not finite, or both are 0.
    pub fn new(
        base: Vec3,
        base_radius: f32,
        cap: Vec3,
        cap_radius: f32,
        open: bool,
    ) -> Option<Self> {
        let d = cap - base;
        let height = d.length();
        let radii_ok = base_radius >= 0.0
            && cap_radius >= 0.0
            && base_radius.is_finite()
            && cap_radius.is_finite()
            && base_radius.max(cap_radius) > 0.0;
        if !(height > 0.0 && height.is_finite() && radii_ok && base.is_finite()) {
            return None;
        }
        let axis = d / height;
        // axis_u: the projection of +x (or +z for an axis near x) across the axis, so that an
        // axis along +y gets +x and -z as on spheres
        let reference = if axis.x.abs() < 0.9 { Vec3::X } else { Vec3::Z };
        let axis_u = (reference - axis * axis.dot(reference)).normalize();
        let axis_v = axis.cross(axis_u);
        Some(Cone { base, base_radius, cap, cap_radius, open, axis, axis_u, axis_v, height })
    }

    /// A cylinder: the cone with equal radii `radius` > 0.
    pub fn cylinder(base: Vec3, cap: Vec3, radius: f32, open: bool) -> Option<Self> {
        Cone::new(base, radius, cap, radius, open)
    }

    /// World-space bounds: tight, the union of the two end circles' bounds.
    pub fn bounds(&self) -> Bounds3 {
        let e = (Vec3::ONE - self.axis * self.axis).max(Vec3::ZERO).sqrt();
        let (eb, ec) = (e * self.base_radius, e * self.cap_radius);
        Bounds3::new(self.base - eb, self.base + eb)
            .union(Bounds3::new(self.cap - ec, self.cap + ec))
    }

    /// The slope `dr/dz` of the radius along the axis.
    fn slope(&self) -> f64 {
        (self.cap_radius as f64 - self.base_radius as f64) / self.height as f64
    }

    /// The ray in the local frame (f64), its direction not normalised.
    fn local_ray(&self, ray: &Ray) -> (DVec3, DVec3) {
        // dot products in f64, so that a far origin keeps its digits
        let (u, v, w) = (self.axis_u.as_dvec3(), self.axis_v.as_dvec3(), self.axis.as_dvec3());
        let local = |a: DVec3| DVec3::new(a.dot(u), a.dot(v), a.dot(w));
        (local(ray.origin.as_dvec3() - self.base.as_dvec3()), local(ray.dir.as_dvec3()))
    }

    /// The quadratic `a t^2 + 2 b t + c` of `x^2 + y^2 - r(z)^2` along the local line.
    fn side_quadratic(&self, o: DVec3, d: DVec3) -> (f64, f64, f64) {
        let k = self.slope();
        let r0 = self.base_radius as f64 + k * o.z;
        let a = d.x * d.x + d.y * d.y - k * k * d.z * d.z;
        let b = o.x * d.x + o.y * d.y - k * r0 * d.z;
        let c = o.x * o.x + o.y * o.y - r0 * r0;
        (a, b, c)
    }

    /// The roots of the side's quadratic, ascending (both, even outside the height range);
    /// `None` when there are none. A linear equation (`a` = 0) gives its one root twice.
    fn side_roots(&self, o: DVec3, d: DVec3) -> Option<(f64, f64)> {
        let (a, b, c) = self.side_quadratic(o, d);
        if a == 0.0 {
            if b == 0.0 {
                return None;
            }
            let t = -c / (2.0 * b);
            return Some((t, t));
        }
        let disc = b * b - a * c;
        if disc < 0.0 {
            return None;
        }
        // the root of the larger magnitude first, the other from the product c / a (no
        // cancellation: "Numerical Recipes", 3rd ed., section 5.6)
        let q = -(b + disc.sqrt().copysign(b));
        let (t0, t1) = if q == 0.0 { (0.0, 0.0) } else { (q / a, c / q) };
        Some(if t0 < t1 { (t0, t1) } else { (t1, t0) })
    }

    /// The interval of the local line inside the closed solid, if it meets it. The solid is
    /// convex (a half-cone cut by a slab), so this is one interval: the part of `{x^2 + y^2 <=
    /// r(z)^2}` (one or two intervals of the line: the double cone) inside the slab `0 <= z <=
    /// h`, where `r(z) >= 0` keeps one nappe.
    fn interval(&self, o: DVec3, d: DVec3) -> Option<(f64, f64)> {
        let h = self.height as f64;
        // the slab
        let (s0, s1) = if d.z == 0.0 {
            if o.z < 0.0 || o.z > h {
                return None;
            }
            (f64::NEG_INFINITY, f64::INFINITY)
        } else {
            let (a, b) = (-o.z / d.z, (h - o.z) / d.z);
            (a.min(b), a.max(b))
        };
        let (a, _, c) = self.side_quadratic(o, d);
        let pieces: [(f64, f64); 2] = match self.side_roots(o, d) {
            None if c <= 0.0 && a <= 0.0 => [(f64::NEG_INFINITY, f64::INFINITY), (1.0, 0.0)],
            None => return None,
            Some((t0, t1)) if a > 0.0 => [(t0, t1), (1.0, 0.0)],
            Some((t0, _)) if a == 0.0 => {
                // linear: the inside is the half line where the value falls
                let (_, b, _) = self.side_quadratic(o, d);
                if b > 0.0 {
                    [(f64::NEG_INFINITY, t0), (1.0, 0.0)]
                } else {
                    [(t0, f64::INFINITY), (1.0, 0.0)]
                }
            }
            Some((t0, t1)) => [(f64::NEG_INFINITY, t0), (t1, f64::INFINITY)],
        };
        // keep the longest piece inside the slab: the other can only be the apex's point
        let mut best: Option<(f64, f64)> = None;
        for (p0, p1) in pieces {
            let (q0, q1) = (p0.max(s0), p1.min(s1));
            if q0 <= q1 && best.is_none_or(|(b0, b1)| q1 - q0 > b1 - b0) {
                best = Some((q0, q1));
            }
        }
        let (t0, t1) = best?;
        (t0.is_finite() && t1.is_finite()).then_some((t0, t1))
    }

    /// The parameters where the side's surface (within the height range) meets the line.
    fn open_roots(&self, o: DVec3, d: DVec3) -> ([f64; 2], usize) {
        let mut out = [0.0; 2];
        let mut n = 0;
        let h = self.height as f64;
        if let Some((t0, t1)) = self.side_roots(o, d) {
            let roots: &[f64] = if t0 == t1 { &[t0] } else { &[t0, t1] };
            for &t in roots {
                let z = o.z + t * d.z;
                if (0.0..=h).contains(&z) {
                    out[n] = t;
                    n += 1;
                }
            }
        }
        (out, n)
    }

    /// Every parameter `t` (any sign) at which the infinite line `ray.origin + t ray.dir`
    /// crosses the surface, ascending. For a closed
    /// cone: none or two (where the line enters and leaves; a tangent line gives the same
    /// point twice). For an `open` cone, which is not a closed solid, the side's crossings
    /// only: 0, 1 or 2.
    pub fn line_roots(&self, ray: &Ray) -> LineRoots {
        let (o, d) = self.local_ray(ray);
        if self.open {
            let (r, n) = self.open_roots(o, d);
            return LineRoots::from_f64(r[..n].iter().copied());
        }
        match self.interval(o, d) {
            Some((t0, t1)) => LineRoots::from_f64([t0, t1]),
            None => LineRoots::EMPTY,
        }
    }

    /// The closest hit in `(0, t_max)`.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<f32> {
        self.line_roots(ray).iter().copied().find(|&t| t > 0.0 && t < t_max)
    }

    /// How many times the segment `(0, t_max)` of the ray crosses the surface.
    pub fn crossings(&self, ray: &Ray, t_max: f32) -> u32 {
        self.line_roots(ray).iter().filter(|&&t| t > 0.0 && t < t_max).count() as u32
    }

    /// Whether `p` lies inside the closed solid (its surface included). An open cone answers
    /// for the solid its caps would close.
    pub fn contains(&self, p: Vec3) -> bool {
        let q = p - self.base;
        let z = q.dot(self.axis);
        if !(0.0..=self.height).contains(&z) {
            return false;
        }
        let r = self.base_radius + (self.cap_radius - self.base_radius) * (z / self.height);
        let (x, y) = (q.dot(self.axis_u), q.dot(self.axis_v));
        x * x + y * y <= r * r
    }

    /// The part a point of the surface lies on: the nearest one (never an end of radius 0).
    fn part(&self, x: f32, y: f32, z: f32) -> Part {
        if self.open {
            return Part::Side;
        }
        let k = self.slope() as f32;
        let rho = (x * x + y * y).sqrt();
        let r = self.base_radius + k * z;
        // distance to the side along its normal: (rho - r) cos(atan k)
        let side = (rho - r).abs() / (1.0 + k * k).sqrt();
        // an end of radius 0 is a point, not a part
        let gone = |r: f32| if r > 0.0 { 0.0 } else { f32::INFINITY };
        let base = z.abs() + gone(self.base_radius);
        let cap = (self.height - z).abs() + gone(self.cap_radius);
        if side <= base && side <= cap {
            Part::Side
        } else if base <= cap {
            Part::Base
        } else {
            Part::Cap
        }
    }

    /// The surface interaction at parameter `t`: the outward normal of the part nearest to the
    /// hit point (side or either cap), with (u, v) as documented on [`Cone`].
    pub fn interaction(&self, ray: &Ray, t: f32) -> SurfaceInteraction {
        let p = ray.at(t);
        let q = p - self.base;
        let (x, y, z) = (q.dot(self.axis_u), q.dot(self.axis_v), q.dot(self.axis));
        let (eu, ev, ew) = (self.axis_u, self.axis_v, self.axis);
        let part = self.part(x, y, z);
        match part {
            Part::Side => {
                let k = self.slope() as f32;
                let rho = (x * x + y * y).sqrt();
                let phi = y.atan2(x);
                // the radial direction; on the axis (a pointed tip), any
                let (c, s) = if rho > 0.0 { (x / rho, y / rho) } else { (1.0, 0.0) };
                let radial = eu * c + ev * s;
                let tangent = ev * c - eu * s;
                // the gradient of x^2 + y^2 - r(z)^2 over 2 r: (radial, -k), normalised
                let scale = 1.0 / (1.0 + k * k).sqrt();
                let n = (radial - ew * k) * scale;
                let u = phi / std::f32::consts::TAU;
                let uv = Vec2::new(if u < 0.0 { u + 1.0 } else { u }, z / self.height);
                // p(u, v) = base + r(z) (cos phi eu + sin phi ev) + z ew, z = v h, phi = 2 pi u
                let r = self.base_radius + k * z;
                let tau = std::f32::consts::TAU;
                let dpduv = [tangent * (tau * r), (radial * k + ew) * self.height];
                let dnduv = [tangent * (tau * scale), Vec3::ZERO];
                // n x tangent = (k c, k s, 1) scale: along +axis, where v grows
                let si = oriented(ray, p, (n, n), uv, (tangent, 1.0));
                SurfaceInteraction { dpduv, dnduv, ..si }
            }
            Part::Base | Part::Cap => {
                let (n, r, sign) = match part {
                    Part::Base => (-ew, self.base_radius, -1.0),
                    _ => (ew, self.cap_radius, 1.0),
                };
                let uv = Vec2::new(0.5 + 0.5 * x / r, 0.5 + 0.5 * y / r);
                // u along eu, v along ev; n x eu is +ev on the cap end, -ev on the base
                let si = oriented(ray, p, (n, n), uv, (eu, sign));
                SurfaceInteraction { dpduv: [eu * (2.0 * r), ev * (2.0 * r)], ..si }
            }
        }
    }
}

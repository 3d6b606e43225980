use glam::{Vec2, Vec3};

use super::oriented;
use super::{LineRoots, RayQuery};
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Bounds3;

/// A sphere of `radius` > 0 around `center`. (u, v): u is the longitude, 0 at +x and growing
/// towards -z (counter-clockwise seen from +y), v the latitude, 0 at the south pole (-y) and 1 at
/// the north pole.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    /// The centre.
    pub center: Vec3,
    /// The radius.
    pub radius: f32,
}

impl Sphere {
    /// World-space bounds.
    pub fn bounds(&self) -> Bounds3 {
        Bounds3::new(self.center - Vec3::splat(self.radius), self.center + Vec3::splat(self.radius))
    }

    /// The roots of |o + t d - c|^2 = r^2 that may lie ahead of the ray's origin, in increasing
    /// order: none (the ray misses, or starts outside and points away), one (it touches), or two
    /// (see [`Sphere::all_roots`]).
    #[inline]
    pub fn roots(&self, ray: &Ray) -> Roots {
        let f = ray.origin - self.center;
        if f.dot(f) > self.radius * self.radius && f.dot(ray.dir) >= 0.0 {
            return Roots::None;
        }
        self.all_roots(ray)
    }

    /// All real roots of |o + t d - c|^2 = r^2 in increasing order, also those behind the
    /// origin: none (the line misses), one (it touches), or two. This is the paper's quadratic,
    /// solved in the numerically robust form of Haines et al., "Precision Improvements for
    /// Ray/Sphere Intersection", Ray Tracing Gems ch. 7: the discriminant comes from the distance
    /// of the line to the centre, and the smaller root from `c / q`, which avoids cancellation.
    #[inline]
    pub fn all_roots(&self, ray: &Ray) -> Roots {
        let f = ray.origin - self.center;
        let d = ray.dir;
        let a = d.dot(d);
        let b = -f.dot(d); // half of the usual -b
        let l = f + (b / a) * d; // from the centre to the closest point of the line
        let r2 = self.radius * self.radius;
        let disc = a * (r2 - l.dot(l));
        if disc < 0.0 {
            return Roots::None;
        }
        let c = f.dot(f) - r2;
        if disc == 0.0 {
            return Roots::One(b / a);
        }
        let q = b + disc.sqrt().copysign(b);
        let (t0, t1) = (c / q, q / a);
        if t0 < t1 {
            Roots::Two(t0, t1)
        } else {
            Roots::Two(t1, t0)
        }
    }

    /// Every parameter where the ray's line crosses the sphere, of any sign, ascending: none,
    /// a tangent root twice, or the two roots of [`Sphere::all_roots`]. The interval query of constructive solid geometry.
    #[inline]
    pub fn line_roots(&self, ray: &Ray) -> LineRoots {
        match self.all_roots(ray) {
            Roots::None => LineRoots::EMPTY,
            Roots::One(t) => LineRoots::from_slice(&[t, t]),
            Roots::Two(t0, t1) => LineRoots::from_slice(&[t0, t1]),
        }
    }

    /// True when `p` lies inside the sphere or on it.
    #[inline]
    pub fn contains(&self, p: Vec3) -> bool {
        (p - self.center).length_squared() <= self.radius * self.radius
    }

    /// The closest root in `(0, t_max)`.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<f32> {
        let valid = |t: f32| t > 0.0 && t < t_max;
        match self.roots(ray) {
            Roots::None => None,
            Roots::One(t) => valid(t).then_some(t),
            Roots::Two(t0, t1) => {
                if valid(t0) {
                    Some(t0)
                } else {
                    valid(t1).then_some(t1)
                }
            }
        }
    }

    /// The closest root in `(0, t_max)` for a prepared ray: as [`Sphere::intersect`], with an
    /// early exit when the ray starts outside and points away, and the ray's `1 / |dir|^2`
    /// computed once for all the spheres it meets.
    #[inline]
    pub fn intersect_query(&self, q: &RayQuery, t_max: f32) -> Option<f32> {
        let f = q.ray.origin - self.center;
        let d = q.ray.dir;
        let b = -f.dot(d);
        let r2 = self.radius * self.radius;
        let c = f.dot(f) - r2;
        if c > 0.0 && b <= 0.0 {
            return None;
        }
        let l = f + (b * q.inv_len2) * d;
        let a = d.dot(d);
        let disc = a * (r2 - l.dot(l));
        if disc < 0.0 {
            return None;
        }
        let q_inv_len2 = q.inv_len2;
        let q = b + disc.sqrt().copysign(b);
        let (t0, t1) = (c / q, q * q_inv_len2);
        let (t0, t1) = if t0 < t1 { (t0, t1) } else { (t1, t0) };
        if t0 > 0.0 && t0 < t_max {
            Some(t0)
        } else {
            (t1 > 0.0 && t1 < t_max).then_some(t1)
        }
    }

    /// The surface interaction at parameter `t`; (u, v) only when `want_uv`.
    pub fn interaction(&self, ray: &Ray, t: f32, want_uv: bool) -> SurfaceInteraction {
        let p = ray.at(t);
        let n = (p - self.center).normalize();
        // project onto the sphere: the hit point is then exact to the last bits
        let p = self.center + n * self.radius;
        let si = oriented(ray, p, (n, n), Vec2::ZERO, (sphere_dpdu(n), 1.0));
        if !want_uv {
            return si;
        }
        let dpduv = sphere_partials(n, self.radius);
        // n = (p - c) / r: the normal turns as the point moves, over r
        let dnduv = dpduv.map(|d| d / self.radius);
        SurfaceInteraction { uv: sphere_uv(n), dpduv, dnduv, ..si }
    }
}

/// dp/du and dp/dv of [`sphere_uv`]'s coordinates on a sphere of radius `r` at unit normal `n`:
/// with longitude `phi = 2 pi u` and latitude `theta = pi (v - 1/2)`, `p = c + r (cos theta cos
/// phi, sin theta, -cos theta sin phi)`, so `dp/du = 2 pi r (n.z, 0, -n.x)` and `dp/dv = pi r
/// (-n.x n.y / cos theta, cos theta, -n.z n.y / cos theta)`. Zero at the poles, where the
/// longitude is undefined.
fn sphere_partials(n: Vec3, r: f32) -> [Vec3; 2] {
    let cos_theta = (n.x * n.x + n.z * n.z).sqrt();
    if cos_theta.is_nan() || cos_theta <= 1e-6 {
        return [Vec3::ZERO; 2];
    }
    let tau = std::f32::consts::TAU;
    let dpdu = tau * r * Vec3::new(n.z, 0.0, -n.x);
    let dpdv = std::f32::consts::PI
        * r
        * Vec3::new(-n.x * n.y / cos_theta, cos_theta, -n.z * n.y / cos_theta);
    [dpdu, dpdv]
}

/// The unit tangent along increasing u (longitude, towards -z from +x) at unit normal `n`:
/// d/du of `(cos 2 pi u, _, -sin 2 pi u)` is along `(n.z, 0, -n.x)`; at the poles, where the
/// longitude is undefined, any tangent. The bitangent `n x dpdu` points north (increasing v),
/// so its sign is +1.
fn sphere_dpdu(n: Vec3) -> Vec3 {
    crate::geometry::orthogonal_tangent(n, Vec3::new(n.z, 0.0, -n.x))
}

/// The (u, v) of a point on the unit sphere, as documented on [`Sphere`].
pub(crate) fn sphere_uv(n: Vec3) -> Vec2 {
    let u = (-n.z).atan2(n.x) / std::f32::consts::TAU;
    let u = if u < 0.0 { u + 1.0 } else { u };
    let v = 0.5 + n.y.clamp(-1.0, 1.0).asin() / std::f32::consts::PI;
    Vec2::new(u, v)
}

/// The real roots of a ray-sphere quadratic.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Roots {
    /// The ray's line misses the sphere.
    None,
    /// The line touches the sphere at one point.
    One(f32),
    /// The line enters and leaves, at the two parameters in increasing order.
    Two(f32, f32),
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::spawn_ray;
    use crate::shape::testutil::{dir, unit, vec3};
    use proptest::prelude::*;

    fn unit_sphere() -> Sphere {
        Sphere { center: Vec3::ZERO, radius: 1.0 }
    }

    #[test]
    fn quadratic_has_no_root_when_the_ray_misses() {
        let r = Ray::new(Vec3::new(0.0, 2.0, 5.0), -Vec3::Z);
        assert_eq!(unit_sphere().roots(&r), Roots::None);
        assert_eq!(unit_sphere().intersect(&r, f32::INFINITY), None);
    }

    #[test]
    fn quadratic_has_one_root_when_the_ray_touches() {
        let r = Ray::new(Vec3::new(0.0, 1.0, 5.0), -Vec3::Z);
        match unit_sphere().roots(&r) {
            Roots::One(t) => assert!((t - 5.0).abs() < 1e-5),
            other => panic!("expected one root, got {other:?}"),
        }
    }

    #[test]
    fn quadratic_has_two_roots_when_the_ray_passes_through() {
        let r = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z);
        assert_eq!(unit_sphere().roots(&r), Roots::Two(4.0, 6.0));
        assert_eq!(unit_sphere().intersect(&r, f32::INFINITY), Some(4.0));
        assert_eq!(unit_sphere().intersect(&r, 3.0), None);
    }

    #[test]
    fn ray_from_inside_sphere_hits_far_side() {
        let r = Ray::new(Vec3::ZERO, Vec3::X);
        assert_eq!(unit_sphere().intersect(&r, f32::INFINITY), Some(1.0));
        let si = unit_sphere().interaction(&r, 1.0, true);
        assert!(!si.front_face);
        assert_eq!(si.ng, Vec3::X);
    }

    #[test]
    fn uv_runs_from_south_to_north_pole() {
        assert!((sphere_uv(-Vec3::Y).y).abs() < 1e-6);
        assert!((sphere_uv(Vec3::Y).y - 1.0).abs() < 1e-6);
        assert!((sphere_uv(Vec3::X).x).abs() < 1e-6);
        assert!((sphere_uv(-Vec3::Z).x - 0.25).abs() < 1e-6);
    }

    proptest! {
        #[test]
        fn ray_aimed_at_surface_point_hits_it_at_expected_t(
            c in vec3(50.0), r in 0.01f32..20.0, u in 0.0f32..1.0, v in 0.0f32..1.0,
            dist in 0.1f32..100.0, w in dir(),
        ) {
            let s = Sphere { center: c, radius: r };
            let n = unit(u, v);
            let target = c + n * r;
            // come from the outside half-space of the target point
            let w = if w.dot(n) < 0.0 { -w } else { w };
            prop_assume!(w.dot(n) > 0.05);
            let origin = target + w * (dist * r);
            let ray = Ray::new(origin, (target - origin).normalize());
            let t = s.intersect(&ray, f32::INFINITY);
            prop_assert!(t.is_some());
            let expected = (target - origin).length();
            prop_assert!((t.unwrap() - expected).abs() <= 2e-4 * expected.max(r).max(c.abs().max_element()));
        }

        #[test]
        fn ray_spawned_outward_never_hits_the_sphere_again(
            c in vec3(50.0), r in 0.01f32..20.0, u in 0.0f32..1.0, v in 0.0f32..1.0, w in dir(),
        ) {
            let s = Sphere { center: c, radius: r };
            let n = unit(u, v);
            let w = if w.dot(n) < 0.0 { -w } else { w };
            prop_assume!(w.dot(n) > 1e-3);
            let ray = spawn_ray(c + n * r, n, w);
            prop_assert_eq!(s.intersect(&ray, f32::INFINITY), None);
        }

        #[test]
        fn ray_from_inside_always_hits_once(
            c in vec3(50.0), r in 0.01f32..20.0, f in 0.0f32..0.99, a in dir(), w in dir(),
        ) {
            let s = Sphere { center: c, radius: r };
            let ray = Ray::new(c + a * (f * r), w);
            let t = s.intersect(&ray, f32::INFINITY);
            prop_assert!(t.is_some());
            prop_assert!(!s.interaction(&ray, t.unwrap(), false).front_face);
            let tq = s.intersect_query(&RayQuery::new(ray), f32::INFINITY).unwrap();
            prop_assert!((tq - t.unwrap()).abs() <= 1e-5 * tq.max(1.0));
        }
    }
}

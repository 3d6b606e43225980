use glam::{Vec2, Vec3};

use super::{oriented, LineRoots};
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Frame;

/// The infinite plane through `point` with unit `normal`. (u, v) are planar coordinates in the
/// plane's own frame ([`Frame::from_z`] of the normal), in scene length units from `point`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    /// A point of the plane.
    pub point: Vec3,
    /// The unit normal.
    pub normal: Vec3,
}

impl Plane {
    /// The hit parameter in `(0, t_max)`, if any.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<f32> {
        plane_t(self.point, self.normal, ray, t_max)
    }

    /// The parameter where the ray's line crosses the plane, of any sign (none when the line
    /// is parallel to it). As a solid, a plane is the half-space
    /// behind it (see [`Plane::contains`]).
    #[inline]
    pub fn line_roots(&self, ray: &Ray) -> LineRoots {
        let denom = ray.dir.dot(self.normal);
        if denom == 0.0 {
            return LineRoots::EMPTY;
        }
        LineRoots::from_slice(&[(self.point - ray.origin).dot(self.normal) / denom])
    }

    /// True when `p` lies in the half-space behind the plane (opposite its normal) or on it:
    /// POV-Ray's inside of a plane, for constructive solid geometry.
    #[inline]
    pub fn contains(&self, p: Vec3) -> bool {
        (p - self.point).dot(self.normal) <= 0.0
    }

    /// The surface interaction at parameter `t`.
    pub fn interaction(&self, ray: &Ray, t: f32) -> SurfaceInteraction {
        let p = ray.at(t);
        let n = self.normal;
        let si = oriented(ray, p, (n, n), planar_uv(n, p - self.point), planar_tangent(n));
        SurfaceInteraction { dpduv: planar_partials(n), ..si }
    }
}

/// The parameter where a ray meets the plane `(p - point) . n = 0`, in `(0, t_max)`.
#[inline]
pub(crate) fn plane_t(point: Vec3, n: Vec3, ray: &Ray, t_max: f32) -> Option<f32> {
    let denom = ray.dir.dot(n);
    if denom == 0.0 {
        return None;
    }
    let t = (point - ray.origin).dot(n) / denom;
    (t > 0.0 && t < t_max).then_some(t)
}

/// The tangent frame of [`planar_uv`]'s coordinates: u runs along the frame's `x`, v along its
/// `y`; the sign says whether `y` is `n x x`.
pub(crate) fn planar_tangent(n: Vec3) -> (Vec3, f32) {
    let f = Frame::from_z(n);
    (f.x, crate::geometry::bitangent_sign(n, f.x, f.y))
}

/// dp/du and dp/dv of [`planar_uv`]'s coordinates: the frame's unit `x` and `y`.
pub(crate) fn planar_partials(n: Vec3) -> [Vec3; 2] {
    let f = Frame::from_z(n);
    [f.x, f.y]
}

/// Coordinates of the offset `d` in the frame of the plane with normal `n`.
pub(crate) fn planar_uv(n: Vec3, d: Vec3) -> Vec2 {
    let f = Frame::from_z(n);
    Vec2::new(d.dot(f.x), d.dot(f.y))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::spawn_ray;
    use crate::shape::testutil::{dir, vec3};
    use proptest::prelude::*;

    #[test]
    fn ray_parallel_to_plane_misses() {
        let p = Plane { point: Vec3::ZERO, normal: Vec3::Y };
        assert_eq!(p.intersect(&Ray::new(Vec3::Y, Vec3::X), f32::INFINITY), None);
        assert_eq!(p.intersect(&Ray::new(Vec3::Y, -Vec3::Y), f32::INFINITY), Some(1.0));
    }

    proptest! {
        #[test]
        fn ray_aimed_at_plane_point_hits_it(n in dir(), q in vec3(10.0), o in vec3(10.0)) {
            let plane = Plane { point: Vec3::ZERO, normal: n };
            let target = q - n * q.dot(n);
            let d = target - o;
            prop_assume!(d.normalize().dot(n).abs() > 0.05 && d.length() > 0.1);
            let t = plane.intersect(&Ray::new(o, d.normalize()), f32::INFINITY);
            prop_assert!(t.is_some());
            prop_assert!((t.unwrap() - d.length()).abs() < 1e-3 * d.length().max(1.0));
        }

        #[test]
        fn spawned_ray_leaves_plane_for_good(n in dir(), q in vec3(10.0), w in dir()) {
            let plane = Plane { point: Vec3::ZERO, normal: n };
            prop_assume!(w.dot(n).abs() > 1e-3);
            let p = q - n * q.dot(n);
            prop_assert_eq!(plane.intersect(&spawn_ray(p, n, w), f32::INFINITY), None);
        }
    }
}

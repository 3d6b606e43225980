use glam::Vec3;

use super::oriented;
use super::plane::{planar_tangent, planar_uv, plane_t};
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Bounds3;

/// A flat disc (the paper's "daire", circle) or ring: the points of the plane through `center`
/// with unit `normal` whose distance `r` from the centre has `inner_radius <= r <= radius`.
/// (u, v) are planar coordinates as for [`super::Plane`], measured from the centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disc {
    /// The centre.
    pub center: Vec3,
    /// The unit normal.
    pub normal: Vec3,
    /// The outer radius, > 0.
    pub radius: f32,
    /// The inner radius, in `[0, radius)`: 0 for a full disc.
    pub inner_radius: f32,
}

impl Disc {
    /// World-space bounds: tight, from the extent of the circle along each axis.
    pub fn bounds(&self) -> Bounds3 {
        let n = self.normal;
        let e = self.radius * (Vec3::ONE - n * n).max(Vec3::ZERO).sqrt();
        Bounds3::new(self.center - e, self.center + e)
    }

    /// The hit parameter in `(0, t_max)`, if any.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<f32> {
        let t = plane_t(self.center, self.normal, ray, t_max)?;
        let r2 = (ray.at(t) - self.center).length_squared();
        (r2 <= self.radius * self.radius && r2 >= self.inner_radius * self.inner_radius)
            .then_some(t)
    }

    /// The surface interaction at parameter `t`.
    pub fn interaction(&self, ray: &Ray, t: f32) -> SurfaceInteraction {
        let p = ray.at(t);
        let n = self.normal;
        let si = oriented(ray, p, (n, n), planar_uv(n, p - self.center), planar_tangent(n));
        SurfaceInteraction { dpduv: super::plane::planar_partials(n), ..si }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::testutil::{dir, unit};
    use proptest::prelude::*;

    #[test]
    fn ring_lets_rays_through_its_hole() {
        let d = Disc { center: Vec3::ZERO, normal: Vec3::Z, radius: 2.0, inner_radius: 1.0 };
        let down = -Vec3::Z;
        assert_eq!(d.intersect(&Ray::new(Vec3::new(0.0, 0.0, 3.0), down), 10.0), None);
        assert_eq!(d.intersect(&Ray::new(Vec3::new(1.5, 0.0, 3.0), down), 10.0), Some(3.0));
        assert_eq!(d.intersect(&Ray::new(Vec3::new(2.5, 0.0, 3.0), down), 10.0), None);
    }

    proptest! {
        #[test]
        fn disc_points_lie_inside_bounds_and_are_hit(
            n in dir(), u in 0.0f32..1.0, v in 0.0f32..1.0, f in 0.0f32..0.999, w in dir(),
        ) {
            let disc = Disc { center: Vec3::new(1.0, 2.0, 3.0), normal: n, radius: 1.5, inner_radius: 0.0 };
            // a point of the disc: a direction in its plane, scaled
            let a = unit(u, v);
            let inplane = (a - n * a.dot(n)).normalize_or_zero();
            prop_assume!(inplane != Vec3::ZERO);
            let target = disc.center + inplane * (f * disc.radius);
            let b = disc.bounds();
            prop_assert!(b.min.cmple(target + 1e-4).all() && b.max.cmpge(target - 1e-4).all());
            prop_assume!(w.dot(n).abs() > 0.05);
            let origin = target + w * 3.0;
            let t = disc.intersect(&Ray::new(origin, -w), f32::INFINITY);
            prop_assert!(t.is_some());
            prop_assert!((t.unwrap() - 3.0).abs() < 1e-3);
        }
    }
}

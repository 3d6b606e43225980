use glam::{Vec2, Vec3};

use super::{oriented, LineRoots};
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Bounds3;

/// An axis-aligned box (the format's `box`; `box` is a Rust keyword). (u, v) run from 0 to 1
/// across each face, along the two axes that span it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AaBox {
    /// The lower corner.
    pub min: Vec3,
    /// The upper corner, greater than `min` on every axis.
    pub max: Vec3,
}

impl AaBox {
    /// World-space bounds: the box itself.
    pub fn bounds(&self) -> Bounds3 {
        Bounds3 { min: self.min, max: self.max }
    }

    /// The parameters where the ray's line enters and leaves the box, if it meets it.
    #[inline]
    pub fn interval(&self, ray: &Ray, inv_dir: Vec3) -> Option<(f32, f32)> {
        let (near, far) = self.slabs(ray, inv_dir);
        let (t0, t1) = (near.max_element(), far.min_element());
        (t0 <= t1).then_some((t0, t1))
    }

    /// Per axis, the parameters where the ray's line enters and leaves the box's slab.
    #[inline]
    fn slabs(&self, ray: &Ray, inv_dir: Vec3) -> (Vec3, Vec3) {
        let t_lo = (self.min - ray.origin) * inv_dir;
        let t_hi = (self.max - ray.origin) * inv_dir;
        (t_lo.min(t_hi), t_lo.max(t_hi))
    }

    /// Every parameter where the ray's line crosses the box's surface, of any sign, ascending:
    /// none, or where it enters and leaves ([`AaBox::interval`]; an edge or corner grazed gives
    /// the same root twice).
    #[inline]
    pub fn line_roots(&self, ray: &Ray) -> LineRoots {
        match self.interval(ray, ray.dir.recip()) {
            Some((t0, t1)) => LineRoots::from_slice(&[t0, t1]),
            None => LineRoots::EMPTY,
        }
    }

    /// True when `p` lies inside the box or on its surface.
    #[inline]
    pub fn contains(&self, p: Vec3) -> bool {
        self.min.cmple(p).all() && p.cmple(self.max).all()
    }

    /// The closest hit in `(0, t_max)`: the entry point, or the exit point from inside.
    #[inline]
    pub fn intersect(&self, ray: &Ray, inv_dir: Vec3, t_max: f32) -> Option<f32> {
        let (t0, t1) = self.interval(ray, inv_dir)?;
        if t0 > 0.0 && t0 < t_max {
            Some(t0)
        } else if t1 > 0.0 && t1 < t_max {
            Some(t1)
        } else {
            None
        }
    }

    /// The surface interaction at parameter `t`: the face is the slab the ray crosses there,
    /// where it enters the box or, if `t` is nearer its exit, where it leaves it. (Not the face
    /// nearest the hit point: on a box thin on an axis the point's rounding error is as large as
    /// the box, and would turn the normal.)
    pub fn interaction(&self, ray: &Ray, t: f32) -> SurfaceInteraction {
        let p = ray.at(t);
        let size = self.max - self.min;
        let rel = (p - self.min) / size; // 0..1 inside the box
        let (near, far) = self.slabs(ray, ray.dir.recip());
        let (t0, t1) = (near.max_element(), far.min_element());
        // the entry is the last slab entered (its face turned against the ray), the exit the
        // first slab left (turned along it)
        let entering = (t - t0).abs() <= (t - t1).abs();
        let axis =
            (0..3).find(|&i| if entering { near[i] >= t0 } else { far[i] <= t1 }).unwrap_or(2);
        let along = if ray.dir[axis] >= 0.0 { 1.0 } else { -1.0 };
        let sign = if entering { -along } else { along };
        let mut n = Vec3::ZERO;
        n[axis] = sign;
        let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
        let uv = Vec2::new(rel[a].clamp(0.0, 1.0), rel[b].clamp(0.0, 1.0));
        // u runs along axis a, v along axis b, and n x e_a = sign e_b (e_axis x e_a = e_b)
        let mut dpdu = Vec3::ZERO;
        dpdu[a] = 1.0;
        let mut dpduv = [Vec3::ZERO; 2];
        dpduv[0][a] = size[a];
        dpduv[1][b] = size[b];
        SurfaceInteraction { dpduv, ..oriented(ray, p, (n, n), uv, (dpdu, sign)) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::spawn_ray;
    use crate::shape::testutil::{dir, vec3};
    use proptest::prelude::*;

    fn cube() -> AaBox {
        AaBox { min: Vec3::splat(-1.0), max: Vec3::splat(1.0) }
    }

    #[test]
    fn box_face_normal_and_uv() {
        let r = Ray::new(Vec3::new(0.5, 0.0, 5.0), -Vec3::Z);
        let t = cube().intersect(&r, r.dir.recip(), f32::INFINITY).unwrap();
        assert_eq!(t, 4.0);
        let si = cube().interaction(&r, t);
        assert_eq!(si.ng, Vec3::Z);
        assert!(si.front_face);
        assert!((si.uv - Vec2::new(0.75, 0.5)).length() < 1e-6);
    }

    proptest! {
        #[test]
        fn ray_from_inside_box_hits_from_behind(o in vec3(0.99), w in dir()) {
            let r = Ray::new(o, w);
            let t = cube().intersect(&r, w.recip(), f32::INFINITY);
            prop_assert!(t.is_some());
            let si = cube().interaction(&r, t.unwrap());
            prop_assert!(!si.front_face);
            prop_assert!(si.p.abs().max_element() > 0.999);
        }

        #[test]
        fn ray_spawned_off_a_face_outwards_escapes(o in vec3(0.99), w in dir(), out in dir()) {
            let r = Ray::new(o, w);
            let t = cube().intersect(&r, w.recip(), f32::INFINITY).unwrap();
            let si = cube().interaction(&r, t);
            let out = if out.dot(si.ng) < 0.0 { -out } else { out };
            prop_assume!(out.dot(si.ng) > 1e-3);
            let s = spawn_ray(si.p, si.ng, out);
            prop_assert_eq!(cube().intersect(&s, out.recip(), f32::INFINITY), None);
        }

        #[test]
        fn a_box_thin_as_a_hair_is_hit_on_the_face_turned_to_the_ray(
            c in -100.0f32..100.0,
            aim in vec3(0.99),
            from in vec3(20.0),
            up in any::<bool>(),
        ) {
            // 1e-5 of the magnitude thick (POV-Ray's flat boxes): the hit point's error is
            // about as large as the box's thickness
            let h = 5e-6 * c.abs().max(1.0);
            let b = AaBox {
                min: Vec3::new(-10.0, -10.0, c - h),
                max: Vec3::new(10.0, 10.0, c + h),
            };
            let side = if up { 1.0 } else { -1.0 };
            let o = Vec3::new(from.x, from.y, c + side * (1.0 + from.z.abs()));
            let target = Vec3::new(10.0 * aim.x, 10.0 * aim.y, c);
            let r = Ray::new(o, (target - o).normalize());
            let t = b.intersect(&r, r.dir.recip(), f32::INFINITY);
            prop_assert!(t.is_some());
            let si = b.interaction(&r, t.unwrap());
            prop_assert_eq!(si.ng, side * Vec3::Z);
            prop_assert!(si.front_face);
        }
    }
}

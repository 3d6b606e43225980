//! The shapes that enclose a volume, seen as solids: every crossing of a ray's whole line with
//! the surface, and whether a point is inside. Constructive solid geometry ([`super::Csg`]) is
//! built on these two questions alone, so a new closed shape takes part in it by one arm in each
//! of the two matches below (and nowhere else).

use glam::Vec3;

use super::sweep::Swept;
use super::{LineRoots, Shape};
use crate::geometry::Ray;

impl Shape {
    /// Every parameter `t`, of any sign, where the ray's infinite line crosses the closed
    /// surface, in ascending order; a tangent root counts
    /// twice or not at all, so that the inside state flips at each root. `None` for a shape
    /// that encloses no volume (a disc, a triangle). The ray's direction need not be unit.
    #[inline]
    pub fn line_roots(&self, ray: &Ray) -> Option<LineRoots> {
        match self {
            Shape::Sphere(s) => Some(s.line_roots(ray)),
            Shape::AaBox(b) => Some(b.line_roots(ray)),
            Shape::Plane(p) => Some(p.line_roots(ray)),
            Shape::Transformed(t) => t.line_roots(ray),
            // an open cylinder or cone encloses no volume
            Shape::Cone(c) if !c.open => Some(c.line_roots(ray)),
            Shape::Torus(t) => Some(t.line_roots(ray)),
            Shape::Poly(p) => Some(p.line_roots(ray)),
            Shape::Superellipsoid(s) => Some(s.line_roots(ray)),
            Shape::Blob(b) => Some(b.line_roots(ray)),
            // an open sor or prism encloses no volume; a lathe always does (see `Lathe`)
            Shape::Sor(s) if !s.open => Some(s.line_roots(ray)),
            Shape::Prism(p) if !p.open => Some(p.line_roots(ray)),
            Shape::Lathe(l) => Some(l.line_roots(ray)),
            Shape::Sor(_) | Shape::Prism(_) => None,
            Shape::Cone(_) | Shape::Csg(_) | Shape::Disc(_) | Shape::Triangle(_) => None,
        }
    }

    /// What the walk of a [`super::Csg`] needs of a leaf when the result has no surface outside
    /// the ray parameters `(lo, hi)`: the crossings there and the state at `lo`, for the shapes
    /// whose roots cost less over a part of the line (polynomial surfaces); `None` for the
    /// others (their [`Shape::line_roots`] is read) and for an infinite interval.
    #[inline]
    pub(crate) fn line_roots_within(
        &self,
        ray: &Ray,
        lo: f64,
        hi: f64,
    ) -> Option<(bool, LineRoots)> {
        match self {
            Shape::Poly(p) => p.line_roots_within(ray, lo, hi),
            Shape::Transformed(t) => match &t.shape {
                Shape::Poly(p) => p.line_roots_within(&t.object_ray(ray), lo, hi),
                _ => None,
            },
            _ => None,
        }
    }

    /// Whether the point `p` (world space) lies inside the closed shape (POV-Ray's inside of a
    /// plane is the half-space opposite its normal). `None` for a shape that encloses no volume.
    #[inline]
    pub fn contains(&self, p: Vec3) -> Option<bool> {
        match self {
            Shape::Sphere(s) => Some(s.contains(p)),
            Shape::AaBox(b) => Some(b.contains(p)),
            Shape::Plane(pl) => Some(pl.contains(p)),
            Shape::Transformed(t) => t.contains(p),
            Shape::Cone(c) if !c.open => Some(c.contains(p)),
            Shape::Torus(t) => Some(t.contains(p)),
            Shape::Poly(s) => Some(s.contains(p)),
            Shape::Superellipsoid(s) => Some(s.contains(p)),
            Shape::Blob(b) => Some(b.contains(p)),
            Shape::Sor(s) if !s.open => Some(s.contains(p)),
            Shape::Prism(pr) if !pr.open => Some(pr.contains(p)),
            Shape::Lathe(l) => Some(l.contains(p)),
            Shape::Sor(_) | Shape::Prism(_) => None,
            Shape::Cone(_) | Shape::Csg(_) | Shape::Disc(_) | Shape::Triangle(_) => None,
        }
    }

    /// True when the shape encloses a volume, so that it can be a leaf of a [`super::Csg`].
    pub fn is_closed(&self) -> bool {
        self.contains(Vec3::ZERO).is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Transform;
    use crate::shape::testutil::{dir, vec3};
    use crate::shape::{AaBox, Disc, Plane, Sphere, Transformed};
    use proptest::prelude::*;

    fn solids() -> Vec<Shape> {
        let xf = Transform::from_srt(Vec3::new(1.0, 2.0, 0.5), Vec3::new(0.3, 0.2, 0.1), Vec3::X)
            .unwrap();
        vec![
            Shape::Sphere(Sphere { center: Vec3::new(0.2, 0.1, 0.0), radius: 1.3 }),
            Shape::AaBox(AaBox { min: Vec3::new(-1.0, -0.5, -2.0), max: Vec3::new(1.0, 1.5, 0.5) }),
            Shape::Plane(Plane { point: Vec3::new(0.0, 0.3, 0.0), normal: Vec3::Y }),
            Shape::Transformed(Box::new(Transformed::new(
                Shape::AaBox(AaBox { min: Vec3::splat(-1.0), max: Vec3::splat(1.0) }),
                xf,
            ))),
        ]
    }

    #[test]
    fn discs_and_triangles_are_not_solids() {
        let d = Shape::Disc(Disc {
            center: Vec3::ZERO,
            normal: Vec3::Y,
            radius: 1.0,
            inner_radius: 0.0,
        });
        assert!(!d.is_closed());
        assert_eq!(d.line_roots(&Ray::new(Vec3::Y, -Vec3::Y)), None);
        assert!(solids().iter().all(Shape::is_closed));
    }

    #[test]
    fn the_inside_of_a_plane_is_the_side_opposite_its_normal() {
        let p = Shape::Plane(Plane { point: Vec3::ZERO, normal: Vec3::Y });
        assert_eq!(p.contains(-Vec3::Y), Some(true));
        assert_eq!(p.contains(Vec3::Y), Some(false));
        let t = p.line_roots(&Ray::new(Vec3::new(0.0, 2.0, 0.0), Vec3::new(0.0, -0.5, 0.0)));
        assert_eq!(t.unwrap().as_slice(), &[4.0]);
    }

    proptest! {
        #[test]
        fn the_inside_state_flips_exactly_at_the_line_roots(o in vec3(4.0), d in dir()) {
            let ray = Ray::new(o, d * 1.7);
            for s in solids() {
                let roots = s.line_roots(&ray).unwrap();
                let roots = roots.as_slice();
                prop_assert!(roots.windows(2).all(|w| w[0] <= w[1]));
                // between and beyond the roots, the point's state must follow the parity of the
                // roots passed; the far ends fix the state at t = -inf (outside unless unbounded)
                let far = |r: f32| 50.0 * (1.0 + r.abs());
                let (lo, hi) = match roots {
                    [] => (-50.0, 50.0),
                    [a, .., b] => (a - far(*a), b + far(*b)),
                    [a] => (a - far(*a), a + far(*a)),
                };
                let mut ts = vec![lo];
                for w in roots.windows(2) {
                    if w[1] - w[0] > 1e-2 {
                        ts.push(0.5 * (w[0] + w[1]));
                    }
                }
                ts.push(hi);
                let start = s.contains(ray.at(lo)).unwrap();
                if s.bounds().is_some() {
                    prop_assert!(!start);
                }
                for t in ts {
                    let passed = roots.iter().filter(|&&r| r < t).count();
                    let expected = start ^ (passed % 2 == 1);
                    prop_assert_eq!(s.contains(ray.at(t)).unwrap(), expected, "{:?} at {}", s, t);
                }
            }
        }
    }
}

use glam::{Vec2, Vec3};

use super::{Mesh, RayQuery, Shape};
use crate::geometry::{orthogonal_tangent, Ray, SurfaceInteraction};
use crate::math::{Bounds3, Transform};

/// A shape seen through an affine transform that could not be folded into the shape's own
/// parameters (a non-uniformly scaled sphere, a rotated box). Rays are mapped into object space;
/// an affine map keeps the ray parameter, so `t` is the same in both spaces.
#[derive(Clone, Debug, PartialEq)]
pub struct Transformed {
    /// The shape in object space.
    pub shape: Shape,
    /// Object to world.
    pub world_from_object: Transform,
    /// World to object.
    pub object_from_world: Transform,
}

impl Transformed {
    /// Wraps `shape` under `world_from_object`.
    pub fn new(shape: Shape, world_from_object: Transform) -> Self {
        Transformed { shape, object_from_world: world_from_object.inverse(), world_from_object }
    }

    /// World-space bounds, `None` when the shape is unbounded.
    pub fn bounds(&self) -> Option<Bounds3> {
        self.shape.bounds().map(|b| self.world_from_object.bounds(&b))
    }

    pub(crate) fn object_ray(&self, ray: &Ray) -> Ray {
        Ray::new(self.object_from_world.point(ray.origin), self.object_from_world.vector(ray.dir))
    }

    /// The closest hit in `(0, t_max)`.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<(f32, Vec2)> {
        self.shape.intersect(&RayQuery::new(self.object_ray(ray)), t_max)
    }

    /// Every parameter where the ray's line crosses the closed surface, of any sign, ascending
    /// (the ray mapped into object space keeps `t`); `None` when the shape is not closed.
    #[inline]
    pub fn line_roots(&self, ray: &Ray) -> Option<super::LineRoots> {
        self.shape.line_roots(&self.object_ray(ray))
    }

    /// Whether the world-space point `p` lies inside the closed shape; `None` when the shape is
    /// not closed.
    #[inline]
    pub fn contains(&self, p: Vec3) -> Option<bool> {
        self.shape.contains(self.object_from_world.point(p))
    }

    /// Crossings of the segment `(0, t_max)` with the surface.
    pub fn crossings(&self, ray: &Ray, t_max: f32) -> u32 {
        self.shape.crossings(&RayQuery::new(self.object_ray(ray)), t_max)
    }

    /// The surface interaction, mapped back to world space.
    pub fn interaction(
        &self,
        ray: &Ray,
        t: f32,
        uv: Vec2,
        meshes: &[Mesh],
        want_uv: bool,
    ) -> SurfaceInteraction {
        let local = self.shape.interaction(&self.object_ray(ray), t, uv, meshes, want_uv);
        let w = &self.world_from_object;
        let ng = w.normal(local.ng).normalize();
        let ns = w.normal(local.ns).normalize();
        // tangents are surface directions: they map by the linear part itself; a mirroring map
        // turns the bitangent's side of ns x dpdu over ((Ma) x (Mb) = det(M) M^-T (a x b))
        let mirror = if w.linear.determinant() < 0.0 { -1.0 } else { 1.0 };
        // the normal's partials through n = N n' / |N n'| (N the normals' map): the part of
        // N dn' across n, over |N n'|
        let dnduv = if local.dnduv == [Vec3::ZERO; 2] {
            local.dnduv
        } else {
            let len = w.normal(local.ns).length();
            local.dnduv.map(|d| {
                let m = w.normal(d);
                (m - ns * ns.dot(m)) / len
            })
        };
        SurfaceInteraction {
            p: w.point(local.p),
            ng,
            ns,
            uv: local.uv,
            front_face: ray.dir.dot(ng) < 0.0,
            vertex_color: local.vertex_color,
            dpdu: orthogonal_tangent(ns, w.vector(local.dpdu)),
            bitangent_sign: local.bitangent_sign * mirror,
            dpduv: local.dpduv.map(|d| w.vector(d)),
            dnduv,
            footprint: local.footprint,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::testutil::{dir, vec3};
    use crate::shape::{AaBox, Sphere};
    use glam::Vec3;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn transformed_shape_matches_inverse_transformed_ray(
            s in (0.2f32..3.0, 0.2f32..3.0, 0.2f32..3.0), r in vec3(3.0), tr in vec3(5.0),
            o in vec3(20.0), d in dir(),
        ) {
            let xf = Transform::from_srt(Vec3::new(s.0, s.1, s.2), r, tr).unwrap();
            for inner in [
                Shape::Sphere(Sphere { center: Vec3::new(0.1, 0.2, 0.0), radius: 1.0 }),
                Shape::AaBox(AaBox { min: Vec3::splat(-1.0), max: Vec3::new(1.0, 0.5, 2.0) }),
            ] {
                let t = Transformed::new(inner.clone(), xf);
                let ray = Ray::new(o, d);
                let world = t.intersect(&ray, f32::INFINITY);
                let local_ray = Ray::new(xf.inverse().point(o), xf.inverse().vector(d));
                let local = inner.intersect(&RayQuery::new(local_ray), f32::INFINITY);
                prop_assert_eq!(world.is_some(), local.is_some());
                if let (Some((tw, _)), Some((tl, _))) = (world, local) {
                    prop_assert!((tw - tl).abs() < 1e-4 * tw.max(1.0));
                    // the hit point lies on the transformed surface
                    let si = t.interaction(&ray, tw, Vec2::ZERO, &[], true);
                    prop_assert!((si.p - ray.at(tw)).length() < 1e-3 * tw.max(1.0));
                    prop_assert!(t.bounds().unwrap().contains(si.p.clamp(si.p - 1e-3, si.p + 1e-3)) ||
                        (t.bounds().unwrap().min - 1e-3).cmple(si.p).all() && (t.bounds().unwrap().max + 1e-3).cmpge(si.p).all());
                }
            }
        }
    }
}

//! The shapes of the scene format, as one closed enum (see `STYLE.md`, dispatch).
//!
//! Every shape answers the same three questions: its `bounds`, its closest `intersect`ion with a
//! ray in `(0, t_max)`, and the [`SurfaceInteraction`] at a hit. `intersect` accepts rays with a
//! non-unit direction, so that transformed shapes can intersect the ray mapped into object space
//! (an affine map keeps the ray parameter `t`).

mod aabox;
mod blob;
mod cone;
mod csg;
mod disc;
mod implicit;
#[cfg(test)]
mod implicit_tests;
mod lathe;
mod line_roots;
mod plane;
mod poly;
mod poly_surface;
mod prism;
mod sample;
mod solid;
mod solid_cone;
#[cfg(test)]
mod solid_tests;
mod sor;
mod sphere;
mod spline;
mod superellipsoid;
mod sweep;
#[cfg(test)]
mod sweep_tests;
#[cfg(test)]
mod tangent_tests;
mod torus;
mod transformed;
mod triangle;

pub use aabox::AaBox;
pub use blob::{Blob, BlobComponent};
pub use csg::{Csg, CsgError, CsgLeaf, CsgOp, CsgTree};
pub use disc::Disc;
pub use lathe::Lathe;
pub use line_roots::{LineRoots, MAX_LINE_ROOTS};
pub use plane::Plane;
pub use poly_surface::{poly_exponents, poly_len, PolySurface, MAX_POLY_ORDER};
pub use prism::{Prism, Sweep};
pub use sample::SurfaceSample;
pub use solid_cone::Cone;
pub use sor::Sor;
pub use sphere::Sphere;
pub use spline::{Segment, SplineKind, SweepError};
pub use superellipsoid::Superellipsoid;
pub use torus::Torus;
pub use transformed::Transformed;
pub use triangle::{Mesh, Triangle};

use glam::Vec2;

use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Bounds3;
use sweep::Swept;

/// A ray prepared for intersection: its reciprocal direction for slab tests and the shear
/// constants of the watertight triangle test, computed once per ray.
#[derive(Clone, Copy, Debug)]
pub struct RayQuery {
    /// The ray.
    pub ray: Ray,
    /// `1 / ray.dir`, per component.
    pub inv_dir: glam::Vec3,
    /// `1 / |dir|^2`.
    pub inv_len2: f32,
    pub(crate) k: [usize; 3],
    pub(crate) shear: glam::Vec3,
}

impl RayQuery {
    /// Prepares `ray`.
    #[inline]
    pub fn new(ray: Ray) -> Self {
        let mut q = RayQuery::for_quadrics(ray);
        let d = ray.dir;
        let a = d.abs();
        // the axis along which the direction is largest becomes z; x and y follow it in cyclic
        // order, swapped when the direction points down that axis (to keep the winding)
        let kz = if a.x > a.y && a.x > a.z {
            0
        } else if a.y > a.z {
            1
        } else {
            2
        };
        const NEXT: [[usize; 2]; 3] = [[1, 2], [2, 0], [0, 1]];
        let [mut kx, mut ky] = NEXT[kz];
        if d[kz] < 0.0 {
            std::mem::swap(&mut kx, &mut ky);
        }
        let iz = q.inv_dir[kz];
        q.k = [kx, ky, kz];
        q.shear = glam::Vec3::new(-d[kx] * iz, -d[ky] * iz, iz);
        q
    }

    /// Prepares `ray` for every shape but triangles: the shear of the triangle test is left out
    /// (a triangle test with this query is wrong). For scenes without triangles.
    #[inline]
    pub fn for_quadrics(ray: Ray) -> Self {
        let d = ray.dir;
        RayQuery {
            ray,
            inv_dir: d.recip(),
            inv_len2: 1.0 / d.length_squared(),
            k: [0, 1, 2],
            shear: glam::Vec3::ZERO,
        }
    }
}

/// A shape of the scene format, in world space.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A sphere.
    Sphere(Sphere),
    /// A disc or ring (the paper's "daire").
    Disc(Disc),
    /// An infinite plane: unbounded, kept outside the BVH.
    Plane(Plane),
    /// A triangle, alone or from a mesh.
    Triangle(Triangle),
    /// An axis-aligned box.
    AaBox(AaBox),
    /// A truncated cone or a cylinder, capped or open.
    Cone(Cone),
    /// A torus around the y axis.
    Torus(Torus),
    /// A polynomial surface (POV-Ray's `quadric`, `cubic`, `quartic`, `poly`): unbounded,
    /// kept outside the BVH (boxed: its coefficients are many).
    Poly(Box<PolySurface>),
    /// A superellipsoid in the cube `[-1, 1]^3`.
    Superellipsoid(Superellipsoid),
    /// A blob (boxed: it holds its components).
    Blob(Box<Blob>),
    /// A surface of revolution about the y axis (POV-Ray's `sor`).
    Sor(Box<Sor>),
    /// A spline curve turned about the y axis (POV-Ray's `lathe`).
    Lathe(Box<Lathe>),
    /// A spline outline swept along the y axis (POV-Ray's `prism`).
    Prism(Box<Prism>),
    /// A shape under a transform that could not be folded into its parameters.
    Transformed(Box<Transformed>),
    /// Constructive solid geometry over closed shapes, each with its own material.
    Csg(Box<Csg>),
}

impl Shape {
    /// World-space bounds; `None` for unbounded shapes (planes).
    pub fn bounds(&self) -> Option<Bounds3> {
        match self {
            Shape::Sphere(s) => Some(s.bounds()),
            Shape::Disc(d) => Some(d.bounds()),
            Shape::Plane(_) => None,
            Shape::Triangle(t) => Some(t.bounds()),
            Shape::AaBox(b) => Some(b.bounds()),
            Shape::Cone(c) => Some(c.bounds()),
            Shape::Torus(t) => Some(t.bounds()),
            Shape::Poly(_) => None,
            Shape::Superellipsoid(s) => Some(s.bounds()),
            Shape::Blob(b) => Some(b.bounds()),
            Shape::Sor(s) => Some(s.bounds()),
            Shape::Lathe(l) => Some(l.bounds()),
            Shape::Prism(p) => Some(p.bounds()),
            Shape::Transformed(t) => t.bounds(),
            Shape::Csg(c) => c.bounds(),
        }
    }

    /// The closest hit in `(0, t_max)`: the ray parameter and shape-specific parameters (a
    /// triangle's barycentrics, the leaf of a [`Csg`] hit).
    #[inline(always)]
    pub fn intersect(&self, q: &RayQuery, t_max: f32) -> Option<(f32, Vec2)> {
        match self {
            Shape::Sphere(s) => s.intersect_query(q, t_max).map(|t| (t, Vec2::ZERO)),
            Shape::Disc(d) => d.intersect(&q.ray, t_max).map(|t| (t, Vec2::ZERO)),
            Shape::Plane(p) => p.intersect(&q.ray, t_max).map(|t| (t, Vec2::ZERO)),
            Shape::Triangle(t) => t.intersect(q, t_max),
            Shape::AaBox(b) => b.intersect(&q.ray, q.inv_dir, t_max).map(|t| (t, Vec2::ZERO)),
            Shape::Cone(c) => c.intersect(&q.ray, t_max).map(|t| (t, Vec2::ZERO)),
            Shape::Torus(t) => t.intersect(&q.ray, t_max).map(|t| (t, Vec2::ZERO)),
            Shape::Poly(p) => p.intersect(&q.ray, t_max).map(|t| (t, Vec2::ZERO)),
            Shape::Superellipsoid(s) => s.intersect(&q.ray, t_max).map(|t| (t, Vec2::ZERO)),
            Shape::Blob(b) => b.intersect(&q.ray, t_max).map(|t| (t, Vec2::ZERO)),
            Shape::Sor(s) => s.intersect(&q.ray, t_max).map(|t| (t, Vec2::ZERO)),
            Shape::Lathe(l) => l.intersect(&q.ray, t_max).map(|t| (t, Vec2::ZERO)),
            Shape::Prism(p) => p.intersect(&q.ray, t_max).map(|t| (t, Vec2::ZERO)),
            Shape::Transformed(t) => t.intersect(&q.ray, t_max),
            Shape::Csg(c) => c.intersect(&q.ray, t_max),
        }
    }

    /// How many times the segment `(0, t_max)` of the ray crosses the surface: 0, 1, or 2 for a
    /// closed shape the segment passes through (up to 4 for a torus, more for the swept shapes). The shadow term multiplies one k_t per crossing.
    #[inline]
    pub fn crossings(&self, q: &RayQuery, t_max: f32) -> u32 {
        let inside = |t: f32| (t > 0.0 && t < t_max) as u32;
        match self {
            Shape::Sphere(s) => match s.roots(&q.ray) {
                sphere::Roots::None => 0,
                sphere::Roots::One(t) => inside(t),
                sphere::Roots::Two(a, b) => inside(a) + inside(b),
            },
            Shape::AaBox(b) => {
                b.interval(&q.ray, q.inv_dir).map_or(0, |(t0, t1)| inside(t0) + inside(t1))
            }
            Shape::Cone(c) => c.crossings(&q.ray, t_max),
            Shape::Torus(t) => t.crossings(&q.ray, t_max),
            Shape::Poly(p) => p.crossings(&q.ray, t_max),
            Shape::Superellipsoid(s) => s.crossings(&q.ray, t_max),
            Shape::Blob(b) => b.crossings(&q.ray, t_max),
            Shape::Sor(s) => s.crossings(&q.ray, t_max),
            Shape::Lathe(l) => l.crossings(&q.ray, t_max),
            Shape::Prism(p) => p.crossings(&q.ray, t_max),
            Shape::Transformed(t) => t.crossings(&q.ray, t_max),
            Shape::Csg(c) => c.crossings(&q.ray, t_max),
            _ => self.intersect(q, t_max).is_some() as u32,
        }
    }

    /// The surface interaction at a hit found by [`Shape::intersect`]. Texture coordinates are
    /// computed only when `want_uv` is set (they cost trigonometry on spheres); otherwise `uv`
    /// may be zero.
    pub fn interaction(
        &self,
        ray: &Ray,
        t: f32,
        uv: Vec2,
        meshes: &[Mesh],
        want_uv: bool,
    ) -> SurfaceInteraction {
        match self {
            Shape::Sphere(s) => s.interaction(ray, t, want_uv),
            Shape::Disc(d) => d.interaction(ray, t),
            Shape::Plane(p) => p.interaction(ray, t),
            Shape::Triangle(tri) => tri.interaction(ray, t, uv, meshes),
            Shape::AaBox(b) => b.interaction(ray, t),
            Shape::Cone(c) => c.interaction(ray, t),
            Shape::Torus(tor) => tor.interaction(ray, t),
            Shape::Poly(p) => p.interaction(ray, t),
            Shape::Superellipsoid(s) => s.interaction(ray, t),
            Shape::Blob(b) => b.interaction(ray, t),
            Shape::Sor(s) => s.interaction(ray, t),
            Shape::Lathe(l) => l.interaction(ray, t),
            Shape::Prism(p) => p.interaction(ray, t),
            Shape::Transformed(tr) => tr.interaction(ray, t, uv, meshes, want_uv),
            Shape::Csg(c) => c.interaction(ray, t, uv, meshes, want_uv),
        }
    }
}

/// Fills in `front_face` and returns the interaction, given the outward geometric normal and
/// the tangent frame (`dpdu` unit and orthogonal to `ns`, and the bitangent's sign).
#[inline]
pub(crate) fn oriented(
    ray: &Ray,
    p: glam::Vec3,
    (ng, ns): (glam::Vec3, glam::Vec3),
    uv: Vec2,
    (dpdu, bitangent_sign): (glam::Vec3, f32),
) -> SurfaceInteraction {
    SurfaceInteraction {
        p,
        ng,
        ns,
        uv,
        front_face: ray.dir.dot(ng) < 0.0,
        vertex_color: crate::math::Rgb::WHITE,
        dpdu,
        bitangent_sign,
        dpduv: [glam::Vec3::ZERO; 2],
        dnduv: [glam::Vec3::ZERO; 2],
        footprint: crate::texture::UvFootprint::NONE,
    }
}

#[cfg(test)]
pub(crate) mod testutil {
    use glam::Vec3;
    use proptest::prelude::*;

    /// A unit vector from two numbers in [0, 1).
    pub fn unit(u: f32, v: f32) -> Vec3 {
        let z = 1.0 - 2.0 * u;
        let r = (1.0 - z * z).max(0.0).sqrt();
        let phi = std::f32::consts::TAU * v;
        Vec3::new(r * phi.cos(), r * phi.sin(), z)
    }

    pub fn vec3(range: f32) -> impl Strategy<Value = Vec3> {
        (-range..range, -range..range, -range..range).prop_map(|(x, y, z)| Vec3::new(x, y, z))
    }

    pub fn dir() -> impl Strategy<Value = Vec3> {
        (0.0f32..1.0, 0.0f32..1.0).prop_map(|(u, v)| unit(u, v))
    }
}

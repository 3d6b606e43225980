//! Rays, hits and surface interactions, and the one rule for offsetting secondary rays.

use glam::{Vec2, Vec3};

mod differential;
pub use differential::{PointDifferentials, RayDifferential};

/// A ray `origin + t * dir` for `t` in `[0, t_max]`. Rays made by the renderer have unit `dir`;
/// shapes accept any non-zero `dir`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// Where the ray starts.
    pub origin: Vec3,
    /// Its direction.
    pub dir: Vec3,
}

impl Ray {
    /// A ray from `origin` along `dir`.
    pub fn new(origin: Vec3, dir: Vec3) -> Self {
        Ray { origin, dir }
    }

    /// The point at parameter `t`.
    #[inline]
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + t * self.dir
    }
}

/// Relative size of the offset that lifts a secondary ray's origin off its surface.
const SPAWN_EPSILON: f32 = 1e-4;

/// The one offset rule: a point `p` on a surface with normal `n` moved off the surface to the
/// side that `dir` leaves towards, by an amount that grows with the magnitude of `p` (floating
/// point error grows with it). Every secondary ray (reflected, refracted, shadow) starts here,
/// so that no surface shadows or hits itself.
#[inline]
pub fn offset_point(p: Vec3, n: Vec3, dir: Vec3) -> Vec3 {
    let scale = SPAWN_EPSILON * p.abs().max_element().max(1.0);
    let offset = n * scale;
    if dir.dot(n) >= 0.0 {
        p + offset
    } else {
        p - offset
    }
}

/// A ray leaving the surface point `p` (geometric normal `ng`) in direction `dir`.
#[inline]
pub fn spawn_ray(p: Vec3, ng: Vec3, dir: Vec3) -> Ray {
    Ray::new(offset_point(p, ng, dir), dir)
}

/// A ray from the surface point `p` towards `target`: returns the ray (unit direction) and the
/// distance to stop at, shortened so that a surface lying at `target` is not counted.
#[inline]
pub fn spawn_ray_to(p: Vec3, ng: Vec3, target: Vec3) -> (Ray, f32) {
    let d = target - p;
    let dist = d.length();
    let dir = d / dist;
    let origin = offset_point(p, ng, dir);
    let t_max = (target - origin).length() * (1.0 - SPAWN_EPSILON);
    (Ray::new(origin, dir), t_max)
}

/// The closest hit of a ray: small, turned into a [`SurfaceInteraction`] only when shading needs
/// one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Ray parameter of the hit.
    pub t: f32,
    /// Index of the primitive hit, in the scene's primitive order.
    pub prim: u32,
    /// Shape-specific parameters of the hit (barycentrics for triangles, unused otherwise).
    pub uv: Vec2,
}

/// Everything shading needs to know about a surface point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceInteraction {
    /// The point, in world space.
    pub p: Vec3,
    /// The geometric normal (unit), on the outside of closed shapes.
    pub ng: Vec3,
    /// The shading normal (unit, interpolated for meshes), on the same side as `ng`.
    pub ns: Vec3,
    /// Texture coordinates.
    pub uv: Vec2,
    /// True when the ray arrived on the side that `ng` points to (from outside).
    pub front_face: bool,
    /// A colour the surface's own vertices give, multiplying the material's colour (meshes with
    /// vertex colours; white elsewhere).
    pub vertex_color: crate::math::Rgb,
    /// The unit tangent: the direction of dp/du (increasing `uv.x`) made orthogonal to `ns`;
    /// for meshes with glTF's `TANGENT` attribute, that attribute interpolated and made
    /// orthogonal to `ns`. Where dp/du is undefined (a sphere's poles, a triangle whose texture
    /// coordinates are degenerate) any unit vector orthogonal to `ns`.
    pub dpdu: Vec3,
    /// +1 or -1: the bitangent (the direction of increasing `uv.y`, Sahne's v up, which is the
    /// normal map's +y) is `bitangent_sign * ns x dpdu` (glTF's `TANGENT.w`; -1 where the
    /// texture is mirrored).
    pub bitangent_sign: f32,
    /// dp/du and dp/dv: how the point moves per unit of `uv.x` and of `uv.y`, world space, not
    /// normalised (pbrt-v4's `dpdu`, `dpdv`). Zero where unknown (then texture lookups here
    /// have no footprint).
    pub dpduv: [Vec3; 2],
    /// dn/du and dn/dv of the shading normal (its unnormalised interpolation for meshes): how
    /// curved surfaces spread reflected and refracted ray differentials. Zero for flat shapes.
    pub dnduv: [Vec3; 2],
    /// The texture footprint of the pixel at this point, once ray differentials gave it; none
    /// (point lookups) otherwise.
    pub footprint: crate::texture::UvFootprint,
}

impl SurfaceInteraction {
    /// The unit bitangent `bitangent_sign * ns x dpdu`: with `dpdu` and `ns`, the tangent
    /// space of normal maps (glTF 2.0, `material.normalTexture`).
    #[inline]
    pub fn bitangent(&self) -> Vec3 {
        self.ns.cross(self.dpdu) * self.bitangent_sign
    }
}

/// A unit tangent for unit normal `n`: `t` made orthogonal to `n` (Gram-Schmidt) and
/// normalised; where that is not possible (`t` zero, parallel to `n` or not finite), the `x`
/// axis of [`crate::math::Frame::from_z`] of `n`.
#[inline]
pub fn orthogonal_tangent(n: Vec3, t: Vec3) -> Vec3 {
    match (t - n * n.dot(t)).try_normalize() {
        Some(x) => x,
        None => crate::math::Frame::from_z(n).x,
    }
}

/// The sign of a tangent frame: +1 when `dpdv` lies on the side of `n x dpdu` (or is
/// degenerate), -1 otherwise.
#[inline]
pub fn bitangent_sign(n: Vec3, dpdu: Vec3, dpdv: Vec3) -> f32 {
    if n.cross(dpdu).dot(dpdv) < 0.0 {
        -1.0
    } else {
        1.0
    }
}

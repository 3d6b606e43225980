use glam::{Vec2, Vec3, Vec4};

use super::{oriented, RayQuery};
use crate::geometry::{bitangent_sign, orthogonal_tangent, Ray, SurfaceInteraction};
use crate::math::Bounds3;

/// Shading data of a triangle mesh: per-corner normals, texture coordinates and colours, indexed
/// per triangle. Positions live in the [`Triangle`]s themselves. Empty `normals` means flat
/// shading, empty `uvs` barycentric texture coordinates, empty `colors` white, empty `tangents`
/// tangents from the texture coordinates.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// World-space vertex normals (unit).
    pub normals: Vec<Vec3>,
    /// Vertex texture coordinates.
    pub uvs: Vec<Vec2>,
    /// Vertex colours (linear RGB), multiplying the material's colour; or empty.
    pub colors: Vec<crate::math::Rgb>,
    /// For each triangle, the indices of its three corners into `normals` and `uvs`.
    pub indices: Vec<[u32; 3]>,
    /// World-space vertex tangents (glTF's `TANGENT`): xyz along increasing u, w = +1 or -1 the
    /// sign of the bitangent (see [`SurfaceInteraction::bitangent_sign`]); or empty.
    pub tangents: Vec<[f32; 4]>,
}

/// A triangle in world space, with the mesh and index that hold its shading data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Triangle {
    /// The corners, counter-clockwise seen from the front.
    pub p: [Vec3; 3],
    /// Index of the mesh in the scene's mesh list.
    pub mesh: u32,
    /// Index of the triangle in its mesh.
    pub index: u32,
}

impl Triangle {
    /// World-space bounds.
    pub fn bounds(&self) -> Bounds3 {
        Bounds3::from_points(self.p)
    }

    /// Twice the area is `|e1 x e2|`; zero-area triangles are never hit.
    pub fn area(&self) -> f32 {
        0.5 * (self.p[1] - self.p[0]).cross(self.p[2] - self.p[0]).length()
    }

    /// Watertight ray-triangle intersection (Woop, Benthin and Wald, "Watertight Ray/Triangle
    /// Intersection", JCGT 2(1), 2013): edge functions in a sheared space where the ray is the
    /// +z axis, recomputed in f64 when one is exactly zero, so a ray through an edge or a vertex
    /// shared by several triangles hits at least one of them. Returns t and the barycentric
    /// coordinates (b1, b2) of corners 1 and 2.
    #[inline]
    pub fn intersect(&self, q: &RayQuery, t_max: f32) -> Option<(f32, Vec2)> {
        let [kx, ky, kz] = q.k;
        let s = q.shear;
        let o = q.ray.origin;
        let a = self.p[0] - o;
        let b = self.p[1] - o;
        let c = self.p[2] - o;
        let (ax, ay) = (a[kx] + s.x * a[kz], a[ky] + s.y * a[kz]);
        let (bx, by) = (b[kx] + s.x * b[kz], b[ky] + s.y * b[kz]);
        let (cx, cy) = (c[kx] + s.x * c[kz], c[ky] + s.y * c[kz]);
        let mut u = cx * by - cy * bx;
        let mut v = ax * cy - ay * cx;
        let mut w = bx * ay - by * ax;
        if u == 0.0 || v == 0.0 || w == 0.0 {
            let f =
                |p: f32, q: f32, r: f32, s: f32| (p as f64 * q as f64 - r as f64 * s as f64) as f32;
            u = f(cx, by, cy, bx);
            v = f(ax, cy, ay, cx);
            w = f(bx, ay, by, ax);
        }
        if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
            return None;
        }
        let det = u + v + w;
        if det == 0.0 {
            return None;
        }
        let (az, bz, cz) = (s.z * a[kz], s.z * b[kz], s.z * c[kz]);
        let t_scaled = u * az + v * bz + w * cz;
        let inside = if det < 0.0 {
            t_scaled < 0.0 && t_scaled > t_max * det
        } else {
            t_scaled > 0.0 && t_scaled < t_max * det
        };
        if !inside {
            return None;
        }
        let inv = 1.0 / det;
        Some((t_scaled * inv, Vec2::new(v * inv, w * inv)))
    }

    /// The surface interaction at a hit with barycentrics `bary` = (b1, b2).
    pub fn interaction(
        &self,
        ray: &Ray,
        _t: f32,
        bary: Vec2,
        meshes: &[Mesh],
    ) -> SurfaceInteraction {
        let [p0, p1, p2] = self.p;
        let b0 = 1.0 - bary.x - bary.y;
        let p = b0 * p0 + bary.x * p1 + bary.y * p2;
        let mut ng = (p1 - p0).cross(p2 - p0).normalize();
        let mut ns = ng;
        let mut uv = bary;
        let mut vertex_color = crate::math::Rgb::WHITE;
        // the corners' texture coordinates: barycentric ones unless the mesh has its own
        let mut corner_uv = [Vec2::ZERO, Vec2::X, Vec2::Y];
        let mut vertex_tangent = None;
        let mut corner_n = None;
        if let Some(mesh) = meshes.get(self.mesh as usize) {
            if let Some(&[i0, i1, i2]) = mesh.indices.get(self.index as usize) {
                let (i0, i1, i2) = (i0 as usize, i1 as usize, i2 as usize);
                if !mesh.normals.is_empty() {
                    let n = b0 * mesh.normals[i0]
                        + bary.x * mesh.normals[i1]
                        + bary.y * mesh.normals[i2];
                    corner_n = Some([mesh.normals[i0], mesh.normals[i1], mesh.normals[i2]]);
                    if let Some(n) = n.try_normalize() {
                        ns = n;
                        // the vertex normals say where the outside is
                        if ng.dot(ns) < 0.0 {
                            ng = -ng;
                        }
                    }
                }
                if !mesh.uvs.is_empty() {
                    uv = b0 * mesh.uvs[i0] + bary.x * mesh.uvs[i1] + bary.y * mesh.uvs[i2];
                    corner_uv = [mesh.uvs[i0], mesh.uvs[i1], mesh.uvs[i2]];
                }
                if let (Some(t0), Some(t1), Some(t2)) =
                    (mesh.tangents.get(i0), mesh.tangents.get(i1), mesh.tangents.get(i2))
                {
                    let t =
                        Vec4::from(*t0) * b0 + Vec4::from(*t1) * bary.x + Vec4::from(*t2) * bary.y;
                    vertex_tangent = Some(t);
                }
                if !mesh.colors.is_empty() {
                    vertex_color =
                        mesh.colors[i0] * b0 + mesh.colors[i1] * bary.x + mesh.colors[i2] * bary.y;
                }
            }
        }
        let partials =
            solve_uv(self.p, corner_uv).filter(|d| d[0].cross(d[1]).length_squared() > 0.0);
        let (dpdu, dpdv) = match partials {
            Some(d) => (d[0], d[1]),
            None => frame_partials(self.p),
        };
        // the normal's partials: the same solve over the corners' normals (pbrt-v4, section
        // 6.5.3), where there are some and the texture coordinates allow it
        let dnduv = match (partials, corner_n) {
            (Some(_), Some(n)) => solve_uv(n, corner_uv).unwrap_or([Vec3::ZERO; 2]),
            _ => [Vec3::ZERO; 2],
        };
        let tangent = match vertex_tangent {
            // glTF's tangents, where they are a direction off the normal
            Some(t) if (t.truncate() - ns * ns.dot(t.truncate())).length_squared() > 0.0 => {
                let sign = if t.w < 0.0 { -1.0 } else { 1.0 };
                (orthogonal_tangent(ns, t.truncate()), sign)
            }
            _ => (orthogonal_tangent(ns, dpdu), bitangent_sign(ns, dpdu, dpdv)),
        };
        let dpduv = partials.unwrap_or([Vec3::ZERO; 2]);
        SurfaceInteraction { vertex_color, dpduv, dnduv, ..oriented(ray, p, (ng, ns), uv, tangent) }
    }
}

/// dp/du and dp/dv of the triangle with corners `p` and texture coordinates `uv`, from
/// `p_i - p_2 = (u_i - u_2) dp/du + (v_i - v_2) dp/dv` for i = 0, 1 solved by Cramer's rule
/// (pbrt-v4, `Triangle::InteractionFromIntersection`, section 6.5.3). Solved for any per-corner quantity `q` (positions, or the normals for their partials):
/// `None` where the texture coordinates are degenerate or the result is not finite.
fn solve_uv(q: [Vec3; 3], uv: [Vec2; 3]) -> Option<[Vec3; 2]> {
    let (duv02, duv12) = (uv[0] - uv[2], uv[1] - uv[2]);
    let (dq02, dq12) = (q[0] - q[2], q[1] - q[2]);
    let det = duv02.x * duv12.y - duv02.y * duv12.x;
    if det == 0.0 {
        return None;
    }
    let inv = 1.0 / det;
    let dqdu = (dq02 * duv12.y - dq12 * duv02.y) * inv;
    let dqdv = (dq12 * duv02.x - dq02 * duv12.x) * inv;
    (dqdu.is_finite() && dqdv.is_finite()).then_some([dqdu, dqdv])
}

/// A tangent frame of the triangle's plane: the fallback where the solve fails.
fn frame_partials(p: [Vec3; 3]) -> (Vec3, Vec3) {
    let n = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero();
    let f = crate::math::Frame::from_z(if n == Vec3::ZERO { Vec3::Z } else { n });
    (f.x, f.y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::testutil::{dir, vec3};
    use proptest::prelude::*;

    fn tri(p: [Vec3; 3]) -> Triangle {
        Triangle { p, mesh: u32::MAX, index: 0 }
    }

    #[test]
    fn ray_through_triangle_centre_hits_with_barycentrics() {
        let t = tri([Vec3::ZERO, Vec3::X, Vec3::Y]);
        let centre = (Vec3::X + Vec3::Y) / 3.0;
        let q = RayQuery::new(Ray::new(centre + Vec3::Z * 2.0, -Vec3::Z));
        let (hit_t, b) = t.intersect(&q, f32::INFINITY).unwrap();
        assert!((hit_t - 2.0).abs() < 1e-6);
        assert!((b - Vec2::splat(1.0 / 3.0)).length() < 1e-6);
        let si = t.interaction(&q.ray, hit_t, b, &[]);
        assert_eq!(si.ng, Vec3::Z);
        assert!(si.front_face);
    }

    #[test]
    fn ray_outside_edges_misses() {
        let t = tri([Vec3::ZERO, Vec3::X, Vec3::Y]);
        let q = RayQuery::new(Ray::new(Vec3::new(0.8, 0.8, 1.0), -Vec3::Z));
        assert_eq!(t.intersect(&q, f32::INFINITY), None);
    }

    #[test]
    fn ray_through_shared_edge_hits_one_of_two_triangles() {
        let a = tri([Vec3::ZERO, Vec3::X, Vec3::Y]);
        let b = tri([Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y]);
        let q = RayQuery::new(Ray::new(Vec3::new(0.5, 0.5, 1.0), -Vec3::Z));
        assert!(a.intersect(&q, 10.0).is_some() || b.intersect(&q, 10.0).is_some());
    }

    proptest! {
        #[test]
        fn ray_aimed_at_random_triangle_point_hits_it(
            p0 in vec3(10.0), p1 in vec3(10.0), p2 in vec3(10.0),
            u in 0.01f32..0.98, v in 0.01f32..0.98, w in dir(), dist in 0.5f32..20.0,
        ) {
            let t = tri([p0, p1, p2]);
            let n = (p1 - p0).cross(p2 - p0);
            prop_assume!(n.length() > 0.5);
            let n = n.normalize();
            prop_assume!(u + v < 0.98);
            prop_assume!(w.dot(n).abs() > 0.1);
            let target = p0 + u * (p1 - p0) + v * (p2 - p0);
            let origin = target + w * dist;
            let q = RayQuery::new(Ray::new(origin, -w));
            let hit = t.intersect(&q, f32::INFINITY);
            prop_assert!(hit.is_some());
            let (ht, b) = hit.unwrap();
            prop_assert!((ht - dist).abs() < 1e-3 * dist.max(10.0));
            prop_assert!((b - Vec2::new(u, v)).length() < 1e-2);
        }
    }
}

//! Every shape's tangent frame: `dpdu` unit and orthogonal to `ns`, and pointing where the
//! texture coordinates grow: a step along `dpdu` increases u (and hardly v), a step along the
//! bitangent increases v (and hardly u). The steps are taken by shooting a second ray at the
//! stepped point, so the check uses nothing but `intersect` and the shapes' own (u, v).

use glam::{Vec2, Vec3};
use proptest::prelude::*;

use super::testutil::{dir, unit};
use super::{
    AaBox, Cone, Disc, Mesh, Plane, RayQuery, Shape, Sphere, Torus, Transformed, Triangle,
};
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Transform;

/// The hit of the ray from `origin` towards `target`, with its interaction.
fn hit(shape: &Shape, meshes: &[Mesh], origin: Vec3, target: Vec3) -> Option<SurfaceInteraction> {
    let ray = Ray::new(origin, (target - origin).normalize());
    let (t, uv) = shape.intersect(&RayQuery::new(ray), f32::INFINITY)?;
    Some(shape.interaction(&ray, t, uv, meshes, true))
}

/// The change of (u, v) for a step of length `h` along `d` from `si`, found by a ray shot
/// down the normal at the stepped point; u and v wrap (the seams of spheres, cones and tori:
/// a small step never moves a coordinate by half its range otherwise).
fn uv_step(shape: &Shape, meshes: &[Mesh], si: &SurfaceInteraction, d: Vec3, h: f32) -> Vec2 {
    let q = si.p + d * h;
    let si2 = hit(shape, meshes, q + si.ns * (4.0 * h), q).expect("the stepped point is hit");
    let du = si2.uv - si.uv;
    du.map(|c| if c.abs() > 0.5 { c - c.round() } else { c })
}

/// Checks the frame at the hit of `origin -> target`; `None` when the ray missed.
fn check_frame(shape: &Shape, meshes: &[Mesh], origin: Vec3, target: Vec3, h: f32) {
    let Some(si) = hit(shape, meshes, origin, target) else { return };
    assert!((si.dpdu.length() - 1.0).abs() < 1e-4, "{shape:?}: |dpdu| = {}", si.dpdu.length());
    assert!(si.dpdu.dot(si.ns).abs() < 1e-4, "{shape:?}: dpdu . ns = {}", si.dpdu.dot(si.ns));
    assert!(si.bitangent_sign == 1.0 || si.bitangent_sign == -1.0);
    let b = si.bitangent();
    assert!((b.length() - 1.0).abs() < 1e-4 && b.dot(si.ns).abs() < 1e-4);
    let along_u = uv_step(shape, meshes, &si, si.dpdu, h);
    let along_v = uv_step(shape, meshes, &si, b, h);
    // along dpdu v stays put (to first order); the bitangent is orthogonal to dpdu, which is
    // not dp/dv where (u, v) are skewed, so only its v must grow
    assert!(along_u.x > 0.0 && along_u.y.abs() < 0.05 * along_u.x, "{shape:?}: {along_u}");
    assert!(along_v.y > 0.0, "{shape:?}: {along_v}");
}

/// True when a ray from far along `a` towards the origin meets the unit cube far from its
/// edges (and the unit sphere far from its poles).
fn away_from_edges(a: Vec3) -> bool {
    let m = a.abs().max_element();
    let mut others = a.abs().to_array();
    others.sort_by(f32::total_cmp);
    others[1] < 0.8 * m && a.y.abs() < 0.9
}

fn triangle_mesh(uvs: Vec<Vec2>, tangents: Vec<[f32; 4]>) -> Vec<Mesh> {
    vec![Mesh { uvs, tangents, indices: vec![[0, 1, 2]], ..Mesh::default() }]
}

const TRI: [Vec3; 3] =
    [Vec3::new(-1.0, -1.0, 0.2), Vec3::new(2.0, -0.5, -0.3), Vec3::new(0.0, 2.0, 0.1)];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn every_shape_has_a_unit_tangent_along_increasing_u_and_a_bitangent_along_v(
        a in dir(), w in dir(), s in 0.3f32..1.0, k in 0.0f32..1.0,
        scale in (0.4f32..2.0, 0.4f32..2.0, 0.4f32..2.0), rot in (0.0f32..6.0, 0.0f32..6.0),
        mirror in any::<bool>(), uv_flip in any::<bool>(),
    ) {
        // a point in the middle of a face, lit from the side it faces
        let sphere = Shape::Sphere(Sphere { center: Vec3::new(0.5, -0.2, 0.1), radius: 1.3 });
        // away from the poles, where u is undefined
        prop_assume!(a.y.abs() < 0.9);
        let p = Vec3::new(0.5, -0.2, 0.1) + a * 1.3;
        let side = if w.dot(a) < 0.0 { -w } else { w };
        prop_assume!(side.dot(a) > 0.2);
        check_frame(&sphere, &[], p + side * 3.0, p, 1e-3);

        let n = unit(k, s);
        for shape in [
            Shape::Plane(Plane { point: Vec3::new(0.1, 0.2, 0.3), normal: n }),
            Shape::Disc(Disc { center: Vec3::new(0.1, 0.2, 0.3), normal: n, radius: 2.0, inner_radius: 0.0 }),
        ] {
            let inplane = (a - n * a.dot(n)).normalize_or_zero() * 0.5;
            let p = Vec3::new(0.1, 0.2, 0.3) + inplane;
            let side = if w.dot(n) < 0.0 { -w } else { w };
            if side.dot(n) > 0.2 {
                check_frame(&shape, &[], p + side * 3.0, p, 1e-3);
            }
        }

        let cube = Shape::AaBox(AaBox { min: Vec3::splat(-1.0), max: Vec3::splat(1.0) });
        if away_from_edges(a) {
            check_frame(&cube, &[], a * 10.0, a * 0.3, 1e-3);
        }

        // a triangle with its own texture coordinates, mirrored or not
        let v = if uv_flip { -1.0 } else { 1.0 };
        let uvs = vec![Vec2::new(0.1, 0.2), Vec2::new(0.9, 0.3 * v), Vec2::new(0.3, 0.8 * v)];
        let meshes = triangle_mesh(uvs, Vec::new());
        let tri = Shape::Triangle(Triangle { p: TRI, mesh: 0, index: 0 });
        let c = (TRI[0] + TRI[1] + TRI[2]) / 3.0;
        let n = (TRI[1] - TRI[0]).cross(TRI[2] - TRI[0]).normalize();
        let side = if w.dot(n) < 0.0 { -w } else { w };
        if side.dot(n) > 0.2 {
            check_frame(&tri, &meshes, c + side * 3.0, c, 1e-3);
        }

        // a transformed sphere and box, the map mirroring or not
        let sx = if mirror { -scale.0 } else { scale.0 };
        let xf = Transform::from_srt(Vec3::new(sx, scale.1, scale.2), Vec3::new(rot.0, rot.1, 0.3), Vec3::new(0.2, 0.0, -0.4)).unwrap();
        for inner in [
            Shape::Sphere(Sphere { center: Vec3::ZERO, radius: 1.0 }),
            Shape::AaBox(AaBox { min: Vec3::splat(-1.0), max: Vec3::splat(1.0) }),
        ] {
            let t = Shape::Transformed(Box::new(Transformed::new(inner, xf)));
            // aim from outside at an object-space point inside, away from the box's edges
            if away_from_edges(a) {
                check_frame(&t, &[], xf.point(a * 8.0), xf.point(a * 0.6), 1e-3);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn cones_and_tori_have_a_unit_tangent_along_u_and_a_bitangent_along_v(
        axis in dir(), f in 0.2f32..0.8, phi in 0.0f32..std::f32::consts::TAU, r0 in 0.3f32..1.5, r1 in 0.0f32..1.5,
        theta in 0.0f32..std::f32::consts::TAU, psi in 0.0f32..std::f32::consts::TAU, minor in 0.1f32..0.9,
    ) {
        let base = Vec3::new(0.3, -0.2, 0.1);
        let c = Cone::new(base, r0, base + axis * 2.0, r1, false).unwrap();
        let shape = Shape::Cone(c);
        // the side, away from the seam's neighbourhood being a problem (u wraps in uv_step)
        let k = (r1 - r0) / c.height;
        let radial = c.axis_u * phi.cos() + c.axis_v * phi.sin();
        let p = base + radial * (r0 + (r1 - r0) * f) + axis * (f * c.height);
        let n = (radial - axis * k).normalize();
        check_frame(&shape, &[], p + n * 0.5, p, 1e-3);
        // both caps, half-way out from the axis
        check_frame(&shape, &[], base + radial * (0.5 * r0) - axis, base + radial * (0.5 * r0), 1e-3);
        if r1 > 0.3 {
            let top = base + axis * c.height + radial * (0.5 * r1);
            check_frame(&shape, &[], top + axis, top, 1e-3);
        }
        // a torus, aimed from just off the tube so that no other part of it is in the way
        let tor = Torus { center: Vec3::new(0.1, 0.2, -0.3), major_radius: 1.0, minor_radius: minor };
        let across = Vec3::new(theta.cos(), 0.0, -theta.sin());
        let n = across * psi.cos() + Vec3::Y * psi.sin();
        let p = tor.center + across + n * minor;
        check_frame(&Shape::Torus(tor), &[], p + n * (0.2 * minor), p, 1e-4);
    }
}

#[test]
fn a_mesh_tangent_attribute_is_kept_and_its_sign_is_the_bitangent_sign() {
    let uvs = vec![Vec2::new(0.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(0.0, 1.0)];
    let p = [Vec3::ZERO, Vec3::X, Vec3::Y];
    let tri = Shape::Triangle(Triangle { p, mesh: 0, index: 0 });
    // a tangent at 30 degrees from +x, slightly off the plane: it is made orthogonal to z
    let (s, c) = 30f32.to_radians().sin_cos();
    for w in [1.0, -1.0] {
        let t = [c, s, 0.3, w];
        let meshes = triangle_mesh(uvs.clone(), vec![t; 3]);
        let si =
            hit(&tri, &meshes, Vec3::new(0.25, 0.25, 2.0), Vec3::new(0.25, 0.25, 0.0)).unwrap();
        assert!((si.dpdu - Vec3::new(c, s, 0.0)).length() < 1e-5, "{}", si.dpdu);
        assert_eq!(si.bitangent_sign, w);
        assert!((si.bitangent() - Vec3::new(-s, c, 0.0) * w).length() < 1e-5);
    }
    // without the attribute, the tangent follows the texture coordinates: u along +x
    let meshes = triangle_mesh(uvs, Vec::new());
    let si = hit(&tri, &meshes, Vec3::new(0.25, 0.25, 2.0), Vec3::new(0.25, 0.25, 0.0)).unwrap();
    assert!((si.dpdu - Vec3::X).length() < 1e-6 && si.bitangent_sign == 1.0);
}

#[test]
fn a_triangle_with_degenerate_texture_coordinates_still_has_a_unit_tangent() {
    let meshes = triangle_mesh(vec![Vec2::splat(0.5); 3], Vec::new());
    let tri = Shape::Triangle(Triangle { p: TRI, mesh: 0, index: 0 });
    let c = (TRI[0] + TRI[1] + TRI[2]) / 3.0;
    let n = (TRI[1] - TRI[0]).cross(TRI[2] - TRI[0]).normalize();
    let si = hit(&tri, &meshes, c + n * 2.0, c).unwrap();
    assert!((si.dpdu.length() - 1.0).abs() < 1e-5 && si.dpdu.dot(si.ns).abs() < 1e-5);
    assert!(si.dpdu.is_finite());
}

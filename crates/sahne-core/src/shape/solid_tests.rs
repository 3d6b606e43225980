//! Cones, cylinders and tori against brute force: the inside state along a line, sampled
//! finely with `contains`, must toggle exactly at `line_roots`; hits agree with analytic
//! answers; normals are unit and outward; bounds hold every hit.

use glam::Vec3;
use proptest::prelude::*;

use super::testutil::{dir, vec3};
use super::{Cone, RayQuery, Shape, Torus};
use crate::geometry::{spawn_ray, Ray};

/// Marches the line finely across `[t0, t1]` and checks that `contains` agrees with the
/// parity of the roots (inside between the first and second root, and so on), except within
/// `tol` of a root. Returns how many samples were checked.
pub(super) fn march_agrees(
    roots: &[f32],
    ray: &Ray,
    contains: impl Fn(Vec3) -> bool,
    (t0, t1): (f32, f32),
    tol: f32,
) -> Result<u32, TestCaseError> {
    let steps = 2000;
    let mut checked = 0;
    for i in 0..=steps {
        let t = t0 + (t1 - t0) * i as f32 / steps as f32;
        if roots.iter().any(|r| (r - t).abs() < tol) {
            continue;
        }
        let inside = roots.iter().filter(|&&r| r < t).count() % 2 == 1;
        prop_assert_eq!(contains(ray.at(t)), inside, "t = {}, roots {:?}", t, roots);
        checked += 1;
    }
    Ok(checked)
}

fn cone_strategy() -> impl Strategy<Value = Cone> {
    (vec3(3.0), vec3(3.0), 0.0f32..2.0, 0.0f32..2.0, 0u8..3).prop_filter_map(
        "a degenerate cone",
        |(b, c, r0, r1, kind)| {
            // kind 0: a cylinder, 1: a pointed cone, 2: any frustum
            let (r0, r1) = match kind {
                0 => (r0.max(0.05), r0.max(0.05)),
                1 => (r0.max(0.05), 0.0),
                _ => (r0, r1),
            };
            if (c - b).length() < 0.1 || r0.max(r1) < 0.05 {
                return None;
            }
            Cone::new(b, r0, c, r1, false)
        },
    )
}

fn grown(s: &Shape, by: f32) -> crate::math::Bounds3 {
    let b = s.bounds().unwrap();
    crate::math::Bounds3 { min: b.min - Vec3::splat(by), max: b.max + Vec3::splat(by) }
}

/// A point on the side of `c` at height fraction `f` and angle `phi`, with its outward normal.
fn side_point(c: &Cone, f: f32, phi: f32) -> (Vec3, Vec3) {
    let z = f * c.height;
    let r = c.base_radius + (c.cap_radius - c.base_radius) * f;
    let radial = c.axis_u * phi.cos() + c.axis_v * phi.sin();
    let k = (c.cap_radius - c.base_radius) / c.height;
    (c.base + radial * r + c.axis * z, (radial - c.axis * k).normalize())
}

#[test]
fn a_cylinder_along_y_is_hit_on_its_side_and_caps() {
    let c = Cone::cylinder(Vec3::ZERO, Vec3::new(0.0, 2.0, 0.0), 1.0, false).unwrap();
    let side = Ray::new(Vec3::new(0.0, 1.0, 5.0), -Vec3::Z);
    assert_eq!(c.line_roots(&side).as_slice(), &[4.0, 6.0]);
    let si = c.interaction(&side, c.intersect(&side, f32::INFINITY).unwrap());
    assert!((si.ng - Vec3::Z).length() < 1e-6 && si.front_face);
    let down = Ray::new(Vec3::new(0.5, 5.0, 0.0), -Vec3::Y);
    assert_eq!(c.intersect(&down, f32::INFINITY), Some(3.0));
    assert!((c.interaction(&down, 3.0).ng - Vec3::Y).length() < 1e-6);
    let open = Cone::cylinder(Vec3::ZERO, Vec3::new(0.0, 2.0, 0.0), 1.0, true).unwrap();
    assert_eq!(open.intersect(&down, f32::INFINITY), None);
    // seen from inside through the open end, the side's inner face
    let slant = Ray::new(Vec3::new(0.0, 3.0, 0.0), Vec3::new(1.0, -2.0, 0.0));
    let t = open.intersect(&slant, f32::INFINITY).unwrap();
    assert!((slant.at(t) - Vec3::new(1.0, 1.0, 0.0)).length() < 1e-5);
    assert!(!open.interaction(&slant, t).front_face);
}

#[test]
fn hits_near_the_tip_of_a_pointed_cone_lie_on_its_side() {
    // far from the origin, where f32 rounding of the hit point is larger than its distance to
    // the tip's plane: the normal must still be the side's, never a missing end's
    let at = Vec3::splat(100.0);
    for (r0, r1, tip, normal) in
        [(1.0, 0.0, 1.0, Vec3::new(1.0, 1.0, 0.0)), (0.0, 1.0, 0.0, Vec3::new(1.0, -1.0, 0.0))]
    {
        let c = Cone::new(at, r0, at + Vec3::Y, r1, false).unwrap();
        for k in 2..7 {
            let y = tip + (0.5 - tip) * 10f32.powi(-k);
            let r = Ray::new(at + Vec3::new(5.0, y, 0.0), -Vec3::X);
            let Some(t) = c.intersect(&r, f32::INFINITY) else { continue };
            let si = c.interaction(&r, t);
            assert!((si.ng - normal.normalize()).length() < 1e-2, "y {y}: {}", si.ng);
            assert!(si.uv.is_finite() && si.dpdu.is_finite(), "y {y}: {:?}", si.uv);
        }
    }
}

#[test]
fn cone_and_torus_constructors_refuse_degenerate_shapes() {
    assert!(Cone::new(Vec3::ONE, 1.0, Vec3::ONE, 1.0, false).is_none());
    assert!(Cone::new(Vec3::ZERO, 0.0, Vec3::Y, 0.0, false).is_none());
    assert!(Cone::new(Vec3::ZERO, -1.0, Vec3::Y, 1.0, false).is_none());
    assert!(Cone::new(Vec3::ZERO, 0.0, Vec3::Y, 1.0, false).is_some());
}

#[test]
fn a_torus_seen_edge_on_gives_its_four_analytic_roots() {
    let t = Torus { center: Vec3::ZERO, major_radius: 2.0, minor_radius: 0.5 };
    let r = Ray::new(Vec3::new(-10.0, 0.0, 0.0), Vec3::X);
    let roots = t.line_roots(&r);
    let n = roots.len();
    assert_eq!(n, 4);
    for (got, want) in roots.iter().zip([7.5, 8.5, 11.5, 12.5]) {
        assert!((got - want).abs() < 1e-5, "{roots:?}");
    }
    assert_eq!(t.intersect(&r, f32::INFINITY), Some(roots[0]));
    assert_eq!(Shape::Torus(t).crossings(&RayQuery::new(r), 10.0), 2);
    // through the hole, along the axis: nothing
    assert!(t.line_roots(&Ray::new(Vec3::new(0.0, 5.0, 0.0), -Vec3::Y)).is_empty());
}

#[test]
fn rays_grazing_the_top_of_the_tube_hit_just_below_and_miss_just_above() {
    let t = Torus { center: Vec3::ZERO, major_radius: 2.0, minor_radius: 0.5 };
    for (y, want) in [(0.5 * (1.0 - 1e-4), 4), (0.5 * (1.0 + 1e-4), 0)] {
        let r = Ray::new(Vec3::new(-10.0, y, 0.0), Vec3::X);
        let roots = t.line_roots(&r);
        let n = roots.len();
        assert_eq!(n, want, "y = {y}: {roots:?}");
        if n == 4 {
            let s = (0.25f32 - y * y).sqrt();
            for (got, x) in roots.iter().zip([-2.0 - s, -2.0 + s, 2.0 - s, 2.0 + s]) {
                assert!((got - 10.0 - x).abs() < 1e-4, "{roots:?}");
            }
        }
    }
}

#[test]
fn an_edge_on_grid_of_rays_has_no_speckles() {
    // rays along +z across the torus's silhouette: the line (x, y, z) comes within
    // d of the major circle, d = |y| for |x| <= R and sqrt((|x| - R)^2 + y^2) beyond
    let tor = Torus { center: Vec3::ZERO, major_radius: 1.0, minor_radius: 0.25 };
    let (big, r) = (1.0f32, 0.25f32);
    let mut mismatches = Vec::new();
    let mut hits = 0;
    for i in 0..400 {
        for j in 0..60 {
            let x = -1.3 + 2.6 * (i as f32 + 0.5) / 400.0;
            let y = -0.3 + 0.6 * (j as f32 + 0.5) / 60.0;
            let d = if x.abs() <= big { y.abs() } else { ((x.abs() - big).powi(2) + y * y).sqrt() };
            if (d - r).abs() < 1e-4 {
                continue;
            }
            let ray = Ray::new(Vec3::new(x, y, -20.0), Vec3::Z);
            let hit = tor.intersect(&ray, f32::INFINITY).is_some();
            hits += hit as u32;
            if hit != (d < r) {
                mismatches.push((x, y));
            }
        }
    }
    assert!(
        mismatches.is_empty(),
        "{} wrong: {:?}",
        mismatches.len(),
        &mismatches[..5.min(mismatches.len())]
    );
    assert!(hits > 1000);
}

proptest! {
    #[test]
    fn cone_line_roots_toggle_the_inside_state(c in cone_strategy(), o in vec3(6.0), d in dir()) {
        let ray = Ray::new(o, d);
        let roots = c.line_roots(&ray);
    let n = roots.len();
        prop_assert!(n == 0 || n == 2);
        prop_assert!(roots[..n].windows(2).all(|w| w[0] <= w[1]));
        march_agrees(&roots[..n], &ray, |p| c.contains(p), (-20.0, 20.0), 2e-3)?;
    }

    #[test]
    fn cone_hit_from_outside_is_at_the_aimed_side_point(
        c in cone_strategy(), f in 0.02f32..0.98, phi in 0.0f32..std::f32::consts::TAU, w in dir(), dist in 0.1f32..30.0,
    ) {
        let (target, n) = side_point(&c, f, phi);
        let w = if w.dot(n) < 0.0 { -w } else { w };
        prop_assume!(w.dot(n) > 0.05);
        let origin = target + w * dist;
        let ray = Ray::new(origin, (target - origin) * 0.37); // not unit on purpose
        let t = c.intersect(&ray, f32::INFINITY);
        prop_assert!(t.is_some());
        let t = t.unwrap();
        prop_assert!((ray.at(t) - target).length() < 1e-4 * dist.max(1.0) * 4.0);
        let si = c.interaction(&ray, t);
        prop_assert!(si.front_face);
        // a hit point off by e turns the normal by about e / r where the side's radius is r:
        // near the tip of a thin cone f32's error in the point alone is worth degrees
        let r_here = c.base_radius + (c.cap_radius - c.base_radius) * f;
        let tol = 1e-3 + 2.0 * (si.p - target).length() / r_here;
        prop_assert!((si.ng - n).length() < tol, "{} vs {} (tolerance {})", si.ng, n, tol);
        prop_assert!((si.dpdu.length() - 1.0).abs() < 1e-4 && si.dpdu.dot(si.ns).abs() < 1e-4);
        prop_assert!(grown(&Shape::Cone(c), 1e-4).contains(si.p));
        // convex: a ray spawned outwards from the hit leaves it for good
        prop_assert_eq!(c.intersect(&spawn_ray(si.p, si.ng, w), f32::INFINITY), None);
    }

    #[test]
    fn cone_normals_are_unit_and_outward_from_inside_rays(
        c in cone_strategy(), a in 0.0f32..1.0, b in 0.0f32..1.0, s in 0.05f32..0.95, w in dir(),
    ) {
        // a point inside: on the axis, then towards the side
        let z = a * c.height;
        let r = c.base_radius + (c.cap_radius - c.base_radius) * a;
        let across = c.axis_u * (b * std::f32::consts::TAU).cos() + c.axis_v * (b * std::f32::consts::TAU).sin();
        let o = c.base + c.axis * z + across * (s * r);
        prop_assume!(c.contains(o));
        let ray = Ray::new(o, w);
        let t = c.intersect(&ray, f32::INFINITY);
        prop_assert!(t.is_some());
        let si = c.interaction(&ray, t.unwrap());
        prop_assert!(!si.front_face);
        prop_assert!((si.ng.length() - 1.0).abs() < 1e-5);
        prop_assert!(grown(&Shape::Cone(c), 1e-4).contains(si.p));
        prop_assert_eq!(Shape::Cone(c).crossings(&RayQuery::new(ray), f32::INFINITY), 1);
        // outward: a step along the normal leaves, a step against it enters, away from rims
        let q = si.p - c.base;
        let (hz, rho) = (q.dot(c.axis), (q - c.axis * q.dot(c.axis)).length());
        let rz = c.base_radius + (c.cap_radius - c.base_radius) * hz / c.height;
        let eps = 1e-3 * c.height.max(c.base_radius).max(c.cap_radius);
        let on_rim = (hz < 20.0 * eps || hz > c.height - 20.0 * eps) && rho > rz - 20.0 * eps;
        let near_tip = rho < 20.0 * eps;
        if !on_rim && !near_tip {
            prop_assert!(!c.contains(si.p + si.ng * eps));
            prop_assert!(c.contains(si.p - si.ng * eps));
        }
    }

    #[test]
    fn open_cone_roots_lie_on_the_side_within_its_height(c in cone_strategy(), o in vec3(6.0), d in dir()) {
        let open = Cone { open: true, ..c };
        let ray = Ray::new(o, d);
        let roots = open.line_roots(&ray);
    let n = roots.len();
        let closed_n = c.line_roots(&ray).len();
        prop_assert!(n <= 2 && (n == 0 || closed_n == 2));
        for &t in &roots[..n] {
            let q = ray.at(t) - c.base;
            let z = q.dot(c.axis);
            let rho = (q - c.axis * z).length();
            let rz = c.base_radius + (c.cap_radius - c.base_radius) * z / c.height;
            prop_assert!(z > -1e-3 && z < c.height + 1e-3 && (rho - rz).abs() < 1e-3);
        }
    }

    #[test]
    fn torus_line_roots_toggle_the_inside_state(
        big in 0.5f32..3.0, f in 0.05f32..0.95, ctr in vec3(2.0), o in vec3(8.0), d in dir(),
    ) {
        let tor = Torus { center: ctr, major_radius: big, minor_radius: f * big };
        let ray = Ray::new(o, d);
        let roots = tor.line_roots(&ray);
    let n = roots.len();
        prop_assert!(n % 2 == 0);
        prop_assert!(roots[..n].windows(2).all(|w| w[0] <= w[1]));
        march_agrees(&roots[..n], &ray, |p| tor.contains(p), (-25.0, 25.0), 2e-3)?;
    }

    #[test]
    fn torus_lines_aimed_close_to_the_tube_find_every_crossing(
        big in 0.5f32..3.0, f in 0.05f32..0.95, u in 0.0f32..1.0, v in 0.0f32..1.0,
        w in dir(), off in -1.0f32..1.0,
    ) {
        // lines through a point near the surface (inside or outside by up to 1% of r), in
        // every direction: grazing ones included
        let r = f * big;
        let (theta, phi) = (std::f32::consts::TAU * u, std::f32::consts::TAU * v);
        let across = Vec3::new(theta.cos(), 0.0, -theta.sin());
        let tube = across * phi.cos() + Vec3::Y * phi.sin();
        let p = across * big + tube * (r * (1.0 + 0.01 * off));
        let tor = Torus { center: Vec3::ZERO, major_radius: big, minor_radius: r };
        let ray = Ray::new(p - w * (4.0 * big), w);
        let roots = tor.line_roots(&ray);
    let n = roots.len();
        prop_assert!(n % 2 == 0);
        march_agrees(&roots[..n], &ray, |q| tor.contains(q), (0.0, 8.0 * big), 1e-3 * big)?;
    }

    #[test]
    fn torus_hits_have_outward_unit_normals_inside_the_bounds(
        big in 0.5f32..3.0, f in 0.05f32..0.95, ctr in vec3(2.0), o in vec3(8.0), d in dir(),
        far in prop::bool::ANY,
    ) {
        let tor = Torus { center: ctr, major_radius: big, minor_radius: f * big };
        // a far camera too: the quartic is set up near the torus, so no digits are lost
        let o = if far { ctr + (o - ctr).normalize_or(Vec3::X) * 1e4 } else { o };
        let ray = Ray::new(o, (ctr + d * big * 0.8 - o) * 3.0);
        let Some(t) = tor.intersect(&ray, f32::INFINITY) else { return Ok(()) };
        let si = tor.interaction(&ray, t);
        prop_assert!((si.p - ray.at(t)).length() < 1e-4 * t.max(1.0) * ray.dir.length());
        // the hit itself lies on the surface, to f32's precision at the origin's distance
        let q = ray.at(t) - ctr;
        let ring = Vec3::new(q.x, 0.0, q.z).normalize_or(Vec3::X) * big;
        let off_surface = ((q - ring).length() - tor.minor_radius).abs();
        prop_assert!(off_surface < 1e-5 * (o - ctr).length().max(1.0), "{}", off_surface);
        prop_assert!((si.ng.length() - 1.0).abs() < 1e-5);
        prop_assert!((si.dpdu.length() - 1.0).abs() < 1e-4 && si.dpdu.dot(si.ns).abs() < 1e-4);
        prop_assert!(grown(&Shape::Torus(tor), 1e-4).contains(si.p));
        let eps = 1e-3 * tor.minor_radius;
        prop_assert!(!tor.contains(si.p + si.ng * eps));
        prop_assert!(tor.contains(si.p - si.ng * eps));
        prop_assert_eq!(si.front_face, !tor.contains(ray.origin));
    }
}

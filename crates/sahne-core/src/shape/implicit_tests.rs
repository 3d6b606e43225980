//! Polynomial surfaces, superellipsoids and blobs against brute force and analytic answers:
//! the inside state along a line, sampled finely with `contains`, toggles exactly at
//! `line_roots`; known shapes written as these surfaces give the known shapes' crossings;
//! normals are unit and outward; hits lie in the bounds.

use glam::{DVec3, Vec3};
use proptest::prelude::*;

use super::solid_tests::march_agrees;
use super::testutil::{dir, unit, vec3};
use super::{
    poly_exponents, AaBox, Blob, BlobComponent, PolySurface, RayQuery, Shape, Sphere,
    Superellipsoid, Torus,
};
use crate::geometry::Ray;

/// The coefficients of `order` with the monomials `x^i y^j z^k` of `terms` set.
fn poly(order: u32, terms: &[([u8; 3], f64)]) -> PolySurface {
    let c: Vec<f64> = poly_exponents(order)
        .iter()
        .map(|e| terms.iter().filter(|(t, _)| t == e).map(|(_, c)| c).sum())
        .collect();
    PolySurface::new(order, &c).unwrap()
}

/// POV-Ray's objects/quartic/torus.pov: a torus of major radius sqrt(40), minor sqrt(12).
const TORUS_POV: [f64; 35] = [
    1.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 2.0, 0.0, -104.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 1.0, 0.0, 0.0, 2.0, 0.0, 56.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -104.0, 0.0, 784.0,
];

/// A few polynomial surfaces, closed and unbounded, of orders 2 to 6.
fn polys() -> Vec<PolySurface> {
    vec![
        // a hyperboloid of one sheet x^2 + y^2 - z^2 = 0.5
        poly(2, &[([2, 0, 0], 1.0), ([0, 2, 0], 1.0), ([0, 0, 2], -1.0), ([0, 0, 0], -0.5)]),
        // a cubic saddle-like surface: z^3 - 3 x^2 z + y - 0.2 = 0
        poly(3, &[([0, 0, 3], 1.0), ([2, 0, 1], -3.0), ([0, 1, 0], 1.0), ([0, 0, 0], -0.2)]),
        PolySurface::new(4, &TORUS_POV).unwrap(),
        // a sextic blobby box: x^6 + y^6 + z^6 = 1
        poly(6, &[([6, 0, 0], 1.0), ([0, 6, 0], 1.0), ([0, 0, 6], 1.0), ([0, 0, 0], -1.0)]),
    ]
}

/// As `march_agrees`, for a solid that may be unbounded: the state at `t0` is taken from
/// `contains` there and must flip at each root passed after it.
fn march_agrees_unbounded(
    roots: &[f32],
    ray: &Ray,
    contains: impl Fn(Vec3) -> bool,
    (t0, t1): (f32, f32),
    tol: f32,
) -> Result<(), TestCaseError> {
    let steps = 2000;
    let start = contains(ray.at(t0));
    prop_assume!(roots.iter().all(|r| (r - t0).abs() > tol));
    for i in 0..=steps {
        let t = t0 + (t1 - t0) * i as f32 / steps as f32;
        if roots.iter().any(|r| (r - t).abs() < tol) {
            continue;
        }
        let passed = roots.iter().filter(|&&r| r > t0 && r < t).count();
        prop_assert_eq!(
            contains(ray.at(t)),
            start ^ (passed % 2 == 1),
            "t = {}, roots {:?}",
            t,
            roots
        );
    }
    Ok(())
}

#[test]
fn the_monomials_follow_povrays_order() {
    let e = poly_exponents(4);
    assert_eq!(e.len(), 35);
    assert_eq!(&e[..5], &[[4, 0, 0], [3, 1, 0], [3, 0, 1], [3, 0, 0], [2, 2, 0]]);
    assert_eq!(e[9], [2, 0, 0]);
    assert_eq!(&e[30..], &[[0, 0, 4], [0, 0, 3], [0, 0, 2], [0, 0, 1], [0, 0, 0]]);
    assert_eq!(poly_exponents(2).len(), 10);
    assert!(PolySurface::new(4, &TORUS_POV[..34]).is_none());
    assert!(PolySurface::new(2, &[0.0; 10]).is_none());
}

#[test]
fn a_poly_torus_crosses_lines_where_the_torus_does() {
    let p = PolySurface::new(4, &TORUS_POV).unwrap();
    let tor = Torus { center: Vec3::ZERO, major_radius: 40f32.sqrt(), minor_radius: 12f32.sqrt() };
    let mut rng = crate::sampler::Rng::new(7, 8, 9);
    let mut found = 0;
    for _ in 0..500 {
        let o = unit(rng.next_f32(), rng.next_f32()) * 30.0;
        let target = unit(rng.next_f32(), rng.next_f32()) * 7.0;
        let ray = Ray::new(o, target - o);
        let (a, b) = (p.line_roots(&ray), tor.line_roots(&ray));
        assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
        for (x, y) in a.iter().zip(b.iter()) {
            assert!((x - y).abs() < 1e-4, "{a:?} vs {b:?}");
        }
        found += a.len();
    }
    assert!(found > 400);
}

proptest! {
    #[test]
    fn a_poly_sphere_is_the_sphere(o in vec3(6.0), d in dir(), c in vec3(2.0), r in 0.3f32..3.0) {
        // (x - c)^2 + ... - r^2, expanded
        let cd = c.as_dvec3();
        let k = cd.length_squared() - (r as f64).powi(2);
        let p = poly(2, &[
            ([2, 0, 0], 1.0), ([0, 2, 0], 1.0), ([0, 0, 2], 1.0),
            ([1, 0, 0], -2.0 * cd.x), ([0, 1, 0], -2.0 * cd.y), ([0, 0, 1], -2.0 * cd.z),
            ([0, 0, 0], k),
        ]);
        let s = Sphere { center: c, radius: r };
        let ray = Ray::new(o, d * 2.0);
        let (a, b) = (p.line_roots(&ray), s.line_roots(&ray));
        // a grazing line may lose its two close roots in one and not the other
        let graze = (o - c).cross(d).length() > r * 0.999;
        if !graze {
            prop_assert_eq!(a.len(), b.len());
            for (x, y) in a.iter().zip(b.iter()) {
                prop_assert!((x - y).abs() < 1e-4 * (1.0 + y.abs()), "{:?} vs {:?}", a, b);
            }
        }
        if let Some(t) = p.intersect(&ray, f32::INFINITY) {
            let si = p.interaction(&ray, t);
            prop_assert!((si.ng.length() - 1.0).abs() < 1e-5);
            prop_assert!((si.ng - (si.p - c).normalize()).length() < 1e-3);
        }
    }

    #[test]
    fn poly_line_roots_toggle_the_inside_state(i in 0usize..4, o in vec3(3.0), d in dir()) {
        let p = &polys()[i];
        let ray = Ray::new(o, d);
        let roots = p.line_roots(&ray);
        prop_assert!(roots.windows(2).all(|w| w[0] <= w[1]));
        march_agrees_unbounded(&roots, &ray, |q| p.contains(q), (-12.0, 12.0), 2e-3)?;
    }

    #[test]
    fn poly_normals_are_unit_and_outward(i in 0usize..4, o in vec3(3.0), d in dir()) {
        let p = &polys()[i];
        let ray = Ray::new(o, d);
        let Some(t) = p.intersect(&ray, f32::INFINITY) else { return Ok(()) };
        let si = p.interaction(&ray, t);
        prop_assert!((si.ng.length() - 1.0).abs() < 1e-5);
        prop_assert_eq!(si.front_face, si.ng.dot(ray.dir) < 0.0);
        // outward: the polynomial grows along the normal (a step that f32 can take at the hit:
        // a ray nearly along the hyperboloid's asymptote meets it far out)
        let g = p.gradient(si.p.as_dvec3());
        prop_assert!(g.as_vec3().normalize().dot(si.ng) > 0.999);
        let h = 1e-3 * (1.0 + si.p.length());
        prop_assert!(p.value((si.p + si.ng * h).as_dvec3()) > p.value((si.p - si.ng * h).as_dvec3()));
    }

    #[test]
    fn a_round_superellipsoid_is_the_unit_sphere(o in vec3(4.0), d in dir()) {
        let s = Superellipsoid::new(1.0, 1.0).unwrap();
        let sp = Sphere { center: Vec3::ZERO, radius: 1.0 };
        let ray = Ray::new(o, d * 0.7);
        let (a, b) = (s.line_roots(&ray), sp.line_roots(&ray));
        let graze = o.cross(d).length() > 0.999;
        if !graze {
            prop_assert_eq!(a.len(), b.len(), "{:?} vs {:?}", a, b);
            for (x, y) in a.iter().zip(b.iter()) {
                prop_assert!((x - y).abs() < 1e-4 * (1.0 + y.abs()), "{:?} vs {:?}", a, b);
            }
        }
    }

    #[test]
    fn a_square_superellipsoid_nears_the_cube(u in -0.7f32..0.7, v in -0.7f32..0.7, face in 0usize..6, w in dir()) {
        // aimed at a point of a face away from the edges, from outside that face
        let s = Superellipsoid::new(0.1, 0.1).unwrap();
        let cube = AaBox { min: Vec3::splat(-1.0), max: Vec3::splat(1.0) };
        let axis = face / 2;
        let sign = if face % 2 == 0 { 1.0 } else { -1.0 };
        let mut target = Vec3::ZERO;
        target[axis] = sign;
        target[(axis + 1) % 3] = u;
        target[(axis + 2) % 3] = v;
        let mut normal = Vec3::ZERO;
        normal[axis] = sign;
        let w = if w.dot(normal) < 0.0 { -w } else { w };
        prop_assume!(w.dot(normal) > 0.2);
        let ray = Ray::new(target + w * 5.0, -w);
        let t = s.intersect(&ray, f32::INFINITY);
        let tb = cube.intersect(&ray, RayQuery::new(ray).inv_dir, f32::INFINITY).unwrap();
        prop_assert!(t.is_some());
        // at e = n = 0.1 the face lies within a few hundredths of the cube's
        prop_assert!((t.unwrap() - tb).abs() < 0.05, "{:?} vs {}", t, tb);
        let si = s.interaction(&ray, t.unwrap());
        prop_assert!(si.ng.dot(normal) > 0.9, "{}", si.ng);
    }

    #[test]
    fn superellipsoid_line_roots_toggle_the_inside_state(
        e in 0.1f32..2.0, n in 0.1f32..2.0, o in vec3(2.0), d in dir(),
    ) {
        let s = Superellipsoid::new(e, n).unwrap();
        let ray = Ray::new(o, d);
        let roots = s.line_roots(&ray);
        prop_assert!(roots.len() % 2 == 0 && roots.windows(2).all(|w| w[0] <= w[1]));
        march_agrees(&roots, &ray, |q| s.contains(q), (-5.0, 5.0), 2e-3)?;
    }

    #[test]
    fn superellipsoid_lines_close_to_the_surface_find_every_crossing(
        e in 0.1f32..2.0, n in 0.1f32..2.0, u in 0.0f32..1.0, v in 0.0f32..1.0, w in dir(),
        off in -1.0f32..1.0,
    ) {
        // a point of the surface along a direction from the centre, moved by up to 1% in or
        // out, and lines through it in every direction: grazing ones included
        let s = Superellipsoid::new(e, n).unwrap();
        let dirn = unit(u, v).as_dvec3();
        let g = s.g_of(dirn) + 1.0; // the gauge is homogeneous: the surface is at dirn / G
        let p = (dirn / g * (1.0 + 0.01 * off as f64)).as_vec3();
        let ray = Ray::new(p - w * 3.0, w);
        let roots = s.line_roots(&ray);
        prop_assert!(roots.len() % 2 == 0);
        march_agrees(&roots, &ray, |q| s.contains(q), (0.0, 6.0), 1e-3)?;
        if let Some(t) = s.intersect(&ray, f32::INFINITY) {
            let si = s.interaction(&ray, t);
            prop_assert!((si.ng.length() - 1.0).abs() < 1e-5);
            let b = s.bounds();
            prop_assert!((b.min - 1e-4).cmple(si.p).all() && (b.max + 1e-4).cmpge(si.p).all());
        }
    }

    #[test]
    fn superellipsoid_normals_from_inside_point_out(e in 0.2f32..2.0, n in 0.2f32..2.0, w in dir(), f in 0.0f32..0.5) {
        let s = Superellipsoid::new(e, n).unwrap();
        let o = w.cross(Vec3::new(0.3, 0.5, 0.8)) * f;
        prop_assume!(s.contains(o));
        let ray = Ray::new(o, w);
        let t = s.intersect(&ray, f32::INFINITY);
        prop_assert!(t.is_some());
        let si = s.interaction(&ray, t.unwrap());
        prop_assert!(!si.front_face);
        prop_assert_eq!(Shape::Superellipsoid(s).crossings(&RayQuery::new(ray), f32::INFINITY), 1);
        let eps = 2e-3;
        prop_assert!(!s.contains(si.p + si.ng * eps) || s.contains(si.p - si.ng * eps));
        prop_assert!(s.contains(si.p - si.ng * eps));
    }
}

#[test]
fn non_convex_superellipsoids_find_the_crossings_of_most_lines() {
    // e or n > 2: the pieces are searched in parts, which can miss a close pair of crossings
    // in a thin sliver; most lines must agree with the march
    let mut rng = crate::sampler::Rng::new(11, 12, 13);
    let (mut agree, total) = (0, 300);
    for i in 0..total {
        let (e, n) = if i % 2 == 0 { (2.5, 1.0) } else { (0.7, 2.8) };
        let s = Superellipsoid::new(e, n).unwrap();
        let o = unit(rng.next_f32(), rng.next_f32()) * 3.0;
        let target = unit(rng.next_f32(), rng.next_f32()) * 0.6;
        let ray = Ray::new(o, (target - o).normalize());
        let roots = s.line_roots(&ray);
        let ok = roots.len() % 2 == 0
            && march_agrees(&roots, &ray, |q| s.contains(q), (0.0, 6.0), 1e-3).is_ok();
        agree += ok as u32;
    }
    assert!(agree >= 290, "{agree} of {total}");
}

fn blob_strategy() -> impl Strategy<Value = Blob> {
    let comp = (vec3(1.5), vec3(1.5), 0.3f32..1.5, -1.5f32..2.5, prop::bool::ANY).prop_map(
        |(a, b, r, k, cyl)| {
            let k = if k.abs() < 0.1 { 1.0 } else { k };
            if cyl && (a - b).length() > 0.1 {
                BlobComponent::Cylinder { base: a, cap: b, radius: r, strength: k }
            } else {
                BlobComponent::Sphere { center: a, radius: r, strength: k }
            }
        },
    );
    (prop::collection::vec(comp, 1..5), 0.2f32..0.9)
        .prop_filter_map("no positive component", |(c, t)| Blob::new(t, c))
}

#[test]
fn a_one_component_blob_is_a_sphere_of_the_documented_radius() {
    let (r, k, t) = (2.0f32, 1.5f32, 0.6f32);
    let c = Vec3::new(0.5, -0.2, 1.0);
    let b =
        Blob::new(t, vec![BlobComponent::Sphere { center: c, radius: r, strength: k }]).unwrap();
    let want = r * (1.0 - (t / k).sqrt()).sqrt();
    let ray = Ray::new(c + Vec3::new(0.0, 0.0, -10.0), Vec3::Z);
    let roots = b.line_roots(&ray);
    assert_eq!(roots.len(), 2, "{roots:?}");
    assert!((roots[0] - (10.0 - want)).abs() < 1e-4 && (roots[1] - (10.0 + want)).abs() < 1e-4);
    let si = b.interaction(&ray, roots[0]);
    assert!((si.ng + Vec3::Z).length() < 1e-4 && si.front_face);
    // a cylinder component is a capsule of that radius
    let cap = BlobComponent::Cylinder { base: c, cap: c + Vec3::X * 3.0, radius: r, strength: k };
    let b = Blob::new(t, vec![cap]).unwrap();
    for (x, want_t) in [(1.5, 10.0 - want), (-0.5 * want, 10.0 - (want * want * 0.75).sqrt())] {
        let ray = Ray::new(c + Vec3::new(x, 0.0, -10.0), Vec3::Z);
        let roots = b.line_roots(&ray);
        assert_eq!(roots.len(), 2, "{roots:?}");
        assert!((roots[0] - want_t).abs() < 1e-4, "{roots:?} vs {want_t}");
    }
    // no positive component, or a bad radius: no blob
    assert!(Blob::new(t, vec![BlobComponent::Sphere { center: c, radius: r, strength: -1.0 }])
        .is_none());
    assert!(Blob::new(t, vec![BlobComponent::Sphere { center: c, radius: 0.0, strength: 1.0 }])
        .is_none());
}

proptest! {
    #[test]
    fn blob_line_roots_toggle_the_inside_state(b in blob_strategy(), o in vec3(4.0), d in dir()) {
        let ray = Ray::new(o, d);
        let roots = b.line_roots(&ray);
        prop_assert!(roots.len() % 2 == 0 && roots.windows(2).all(|w| w[0] <= w[1]));
        march_agrees(&roots, &ray, |q| b.contains(q), (-8.0, 8.0), 2e-3)?;
    }

    #[test]
    fn blob_hits_have_outward_unit_normals_inside_the_bounds(b in blob_strategy(), o in vec3(4.0), d in dir()) {
        let ray = Ray::new(o, d * 1.3);
        let Some(t) = b.intersect(&ray, f32::INFINITY) else { return Ok(()) };
        let si = b.interaction(&ray, t);
        prop_assert!((si.ng.length() - 1.0).abs() < 1e-5);
        let bb = b.bounds();
        prop_assert!((bb.min - 1e-4).cmple(si.p).all() && (bb.max + 1e-4).cmpge(si.p).all());
        // outward: the field falls along the normal
        let p = si.p.as_dvec3();
        let n = si.ng.as_dvec3();
        prop_assert!(b.density(p + n * 1e-4) <= b.density(p - n * 1e-4) + 1e-9);
        prop_assert_eq!(si.front_face, !b.contains(ray.origin));
    }
}

#[test]
fn implicit_shapes_are_solids_through_the_shape_enum() {
    let shapes = [
        Shape::Poly(Box::new(polys().remove(2))),
        Shape::Superellipsoid(Superellipsoid::new(0.5, 1.5).unwrap()),
        Shape::Blob(Box::new(
            Blob::new(
                0.5,
                vec![BlobComponent::Sphere { center: Vec3::ZERO, radius: 1.0, strength: 1.0 }],
            )
            .unwrap(),
        )),
    ];
    let ray = Ray::new(Vec3::new(0.0, 0.01, -20.0), Vec3::Z);
    for s in &shapes {
        assert!(s.is_closed());
        assert!(s.contains(Vec3::new(0.0, 0.0, -20.0)) == Some(false), "{s:?}");
        let roots = s.line_roots(&ray).unwrap();
        assert!(!roots.is_empty(), "{s:?}");
        let hit = s.intersect(&RayQuery::new(ray), f32::INFINITY).unwrap().0;
        assert_eq!(hit, roots[0]);
        assert_eq!(s.crossings(&RayQuery::new(ray), f32::INFINITY) as usize, roots.len());
    }
    assert_eq!(shapes[0].bounds(), None);
    let _ = DVec3::ZERO;
}

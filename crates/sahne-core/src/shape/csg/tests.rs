use glam::{Vec2, Vec3};
use proptest::prelude::*;

use super::*;
use crate::math::Transform;
use crate::shape::testutil::{dir, vec3};
use crate::shape::{AaBox, Plane, RayQuery, Sphere, Transformed};

fn leaf(shape: Shape, material: u32) -> CsgTree {
    CsgTree::Leaf(CsgLeaf { shape, material, inverse: false, clip_only: false })
}

fn node(op: CsgOp, children: Vec<CsgTree>) -> CsgTree {
    CsgTree::Node { op, inverse: false, children }
}

fn sphere(c: Vec3, r: f32) -> Shape {
    Shape::Sphere(Sphere { center: c, radius: r })
}

fn cube(c: Vec3, h: f32) -> Shape {
    Shape::AaBox(AaBox { min: c - h, max: c + h })
}

/// The point-classification oracle: the operation's boolean formula on the leaves' `contains`.
fn oracle(tree: &CsgTree, p: Vec3) -> bool {
    match tree {
        CsgTree::Leaf(l) => l.shape.contains(p).unwrap() ^ l.inverse,
        CsgTree::Node { op, inverse, children } => {
            let mut v = children.iter().map(|c| oracle(c, p));
            let r = match op {
                CsgOp::Union | CsgOp::Merge => v.any(|x| x),
                CsgOp::Intersection => v.all(|x| x),
                CsgOp::Difference => v.next().unwrap() && !v.any(|x| x),
            };
            r ^ inverse
        }
    }
}

/// The leaves of `tree` in the order [`Csg::new`] numbers them.
fn leaves(tree: &CsgTree, out: &mut Vec<Shape>) {
    match tree {
        CsgTree::Leaf(l) => out.push(l.shape.clone()),
        CsgTree::Node { children, .. } => children.iter().for_each(|c| leaves(c, out)),
    }
}

fn leaf_strategy() -> impl Strategy<Value = CsgTree> {
    let shape = prop_oneof![
        4 => (vec3(1.5), 0.4f32..1.8).prop_map(|(c, r)| sphere(c, r)),
        4 => (vec3(1.5), vec3(1.0)).prop_map(|(c, h)| {
            Shape::AaBox(AaBox { min: c - h.abs() - 0.2, max: c + h.abs() + 0.2 })
        }),
        2 => (vec3(1.0), vec3(1.5), vec3(1.0)).prop_map(|(c, r, s)| {
            let xf = Transform::from_srt(s.abs() + 0.4, r, c).unwrap();
            Shape::Transformed(Box::new(Transformed::new(cube(Vec3::ZERO, 1.0), xf)))
        }),
        1 => (vec3(1.0), dir()).prop_map(|(p, n)| Shape::Plane(Plane { point: p, normal: n })),
        2 => (vec3(1.0), dir(), 0.3f32..1.2, 0.0f32..1.0).prop_map(|(b, a, r, r2)| {
            let cap = b + a * 1.5;
            Shape::Cone(crate::shape::Cone::new(b, r, cap, r * r2, false).unwrap())
        }),
        2 => (vec3(1.0), 0.8f32..1.5, 0.2f32..0.6).prop_map(|(c, big, small)| {
            Shape::Torus(crate::shape::Torus { center: c, major_radius: big, minor_radius: small })
        }),
    ];
    (shape, prop::bool::weighted(0.2)).prop_map(|(shape, inverse)| {
        CsgTree::Leaf(CsgLeaf { shape, material: 0, inverse, clip_only: false })
    })
}

/// Trees two operations deep of merges, intersections and differences (the operations whose
/// surface is where the oracle changes), some complemented.
fn tree_strategy() -> impl Strategy<Value = CsgTree> {
    leaf_strategy().prop_recursive(2, 12, 4, |inner| {
        let op =
            prop_oneof![Just(CsgOp::Merge), Just(CsgOp::Intersection), Just(CsgOp::Difference)];
        (op, prop::bool::weighted(0.2), prop::collection::vec(inner, 1..4))
            .prop_map(|(op, inverse, children)| CsgTree::Node { op, inverse, children })
    })
}

/// Numbers the leaves' materials 0, 1, ... in the order of [`leaves`].
fn number_materials(tree: &mut CsgTree, next: &mut u32) {
    match tree {
        CsgTree::Leaf(l) => {
            l.material = *next;
            *next += 1;
        }
        CsgTree::Node { children, .. } => {
            children.iter_mut().for_each(|c| number_materials(c, next))
        }
    }
}

const FAR: f32 = 50.0;

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]
    #[test]
    fn a_point_is_inside_the_result_where_the_oracle_says(tree in tree_strategy(), p in vec3(4.0)) {
        let csg = Csg::new(tree.clone()).unwrap();
        prop_assert_eq!(csg.contains(p), oracle(&tree, p));
    }

    #[test]
    fn the_first_hit_and_the_crossings_are_where_the_oracle_changes(
        mut tree in tree_strategy(), o in vec3(4.0), d in dir(), len in 0.5f32..2.0,
    ) {
        let mut next = 0;
        number_materials(&mut tree, &mut next);
        let csg = Csg::new(tree.clone()).unwrap();
        let ray = Ray::new(o, d * len);
        let mut shapes = Vec::new();
        leaves(&tree, &mut shapes);
        // every leaf root on the segment: between two of them the oracle is constant
        let mut roots: Vec<(f32, usize)> = Vec::new();
        for (i, s) in shapes.iter().enumerate() {
            let r = s.line_roots(&ray).unwrap();
            roots.extend(r.iter().filter(|&&t| t > 0.0 && t < FAR).map(|&t| (t, i)));
        }
        roots.sort_by(|a, b| a.0.total_cmp(&b.0));
        let gap = 2e-3;
        prop_assume!(roots.first().is_none_or(|r| r.0 > gap) && roots.last().is_none_or(|r| r.0 < FAR - gap));
        prop_assume!(roots.windows(2).all(|w| w[1].0 - w[0].0 > gap));
        let mut cuts = vec![0.0];
        cuts.extend(roots.iter().map(|r| r.0));
        cuts.push(FAR);
        let values: Vec<bool> = cuts.windows(2).map(|w| oracle(&tree, ray.at(0.5 * (w[0] + w[1])))).collect();
        let changes: Vec<usize> = (1..values.len()).filter(|&k| values[k] != values[k - 1]).collect();
        prop_assert_eq!(csg.crossings(&ray, FAR), changes.len() as u32);
        let hit = csg.intersect(&ray, FAR);
        match changes.first() {
            None => prop_assert_eq!(hit, None),
            Some(&k) => {
                let (t, uv) = hit.unwrap();
                let (expected, leaf) = roots[k - 1];
                prop_assert!((t - expected).abs() <= 1e-5 * expected.max(1.0), "{} vs {}", t, expected);
                // no change of the oracle before the hit, sampled finely away from the roots
                let v0 = values[0];
                for j in 1..64 {
                    let s = t * j as f32 / 64.0;
                    if roots.iter().all(|r| (r.0 - s).abs() > gap) {
                        prop_assert_eq!(oracle(&tree, ray.at(s)), v0);
                    }
                }
                prop_assert_eq!(csg.leaf_material(uv), Some(leaf as u32));
                // the normal points out of the result: against the ray where it enters
                let si = csg.interaction(&ray, t, uv, &[], false);
                let entering = !values[k - 1] && values[k];
                prop_assert_eq!(si.front_face, entering);
                prop_assert_eq!(ray.dir.dot(si.ng) < 0.0, entering);
                prop_assert!((si.p - ray.at(t)).length() < 1e-3 * t.max(1.0));
            }
        }
        // the nearest hit lies inside the bounds (when the tree is bounded)
        if let (Some(b), Some((t, _))) = (csg.bounds(), hit) {
            let p = ray.at(t);
            prop_assert!((b.min - 1e-3).cmple(p).all() && p.cmple(b.max + 1e-3).all());
        }
    }

    #[test]
    fn a_union_shows_the_nearest_surface_of_any_child(
        a in vec3(1.5), b in vec3(1.5), o in vec3(4.0), d in dir(),
    ) {
        let (sa, sb) = (sphere(a, 1.0), cube(b, 0.8));
        let csg = Csg::new(node(CsgOp::Union, vec![leaf(sa.clone(), 0), leaf(sb.clone(), 1)])).unwrap();
        let q = RayQuery::new(Ray::new(o, d));
        let near = |s: &Shape| s.intersect(&q, FAR).map(|h| h.0);
        let expected = match (near(&sa), near(&sb)) {
            (Some(x), Some(y)) => Some(x.min(y)),
            (x, y) => x.or(y),
        };
        // the sphere's own test and its line roots may differ in the last bit
        match (csg.intersect(&q.ray, FAR).map(|h| h.0), expected) {
            (Some(t), Some(e)) => prop_assert!((t - e).abs() <= 1e-5 * e.max(1.0), "{} vs {}", t, e),
            (t, e) => prop_assert_eq!(t, e),
        }
        let separate = sa.crossings(&q, FAR) + sb.crossings(&q, FAR);
        prop_assert_eq!(csg.crossings(&q.ray, FAR), separate);
    }
}

#[test]
fn a_sphere_minus_a_box_shows_the_box_face_turned_outwards_with_the_box_material() {
    // the unit sphere with the half z > 0.5 bitten off by a box
    let tree = node(
        CsgOp::Difference,
        vec![
            leaf(sphere(Vec3::ZERO, 1.0), 3),
            leaf(Shape::AaBox(AaBox { min: Vec3::new(-2.0, -2.0, 0.5), max: Vec3::splat(2.0) }), 7),
        ],
    );
    let csg = Csg::new(tree).unwrap();
    let ray = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z);
    let (t, uv) = csg.intersect(&ray, FAR).unwrap();
    assert!((t - 4.5).abs() < 1e-5, "{t}");
    assert_eq!(csg.leaf_material(uv), Some(7));
    let si = csg.interaction(&ray, t, uv, &[], false);
    // the box's face at z = 0.5 faces -z out of the box, and +z out of the result
    assert_eq!(si.ng, Vec3::Z);
    assert!(si.front_face);
    // the far side is the sphere's own surface
    let back = Ray::new(Vec3::new(0.0, 0.0, 0.4), -Vec3::Z);
    let (t, uv) = csg.intersect(&back, FAR).unwrap();
    assert!((t - 1.4).abs() < 1e-5);
    assert_eq!(csg.leaf_material(uv), Some(3));
    assert_eq!(csg.crossings(&ray, FAR), 2);
    // missing the sphere's kept part: nothing, though the box is crossed
    assert_eq!(csg.intersect(&Ray::new(Vec3::new(1.5, 0.0, 5.0), -Vec3::Z), FAR), None);
}

#[test]
fn a_clipped_sphere_is_open_where_the_clip_cuts_and_shows_its_inside() {
    // a sphere clipped by the box z < 0.5: seen from +z through the hole, the inside of the
    // far half shows (the ray meets the sphere's back, from within)
    let clip = CsgTree::Leaf(CsgLeaf {
        shape: Shape::AaBox(AaBox { min: Vec3::splat(-2.0), max: Vec3::new(2.0, 2.0, 0.5) }),
        material: 1,
        inverse: false,
        clip_only: true,
    });
    let csg =
        Csg::new(node(CsgOp::Intersection, vec![leaf(sphere(Vec3::ZERO, 1.0), 0), clip])).unwrap();
    let ray = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z);
    let (t, uv) = csg.intersect(&ray, FAR).unwrap();
    assert!((t - 6.0).abs() < 1e-5, "{t}");
    assert_eq!(csg.leaf_material(uv), Some(0));
    assert!(!csg.interaction(&ray, t, uv, &[], false).front_face);
    assert_eq!(csg.crossings(&ray, FAR), 1);
    // where the sphere is not cut, its front is drawn
    let low = Ray::new(Vec3::new(0.0, 0.0, -5.0), Vec3::Z);
    assert_eq!(csg.intersect(&low, FAR).map(|h| h.0), Some(4.0));
}

#[test]
fn a_union_inside_a_difference_keeps_its_inner_surfaces_and_a_merge_does_not() {
    // two overlapping spheres on the x axis, minus a thin slab far away
    let pair = |op| {
        let spheres = node(
            op,
            vec![leaf(sphere(Vec3::ZERO, 1.0), 0), leaf(sphere(Vec3::new(1.0, 0.0, 0.0), 1.0), 1)],
        );
        let slab = leaf(cube(Vec3::new(0.0, 10.0, 0.0), 0.5), 2);
        Csg::new(node(CsgOp::Difference, vec![spheres, slab])).unwrap()
    };
    let ray = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X);
    // the union's surfaces: enter 0 at -1, enter 1 at 0, leave 0 at 1, leave 1 at 2
    assert_eq!(pair(CsgOp::Union).crossings(&ray, FAR), 4);
    assert_eq!(pair(CsgOp::Merge).crossings(&ray, FAR), 2);
    let from_inside = Ray::new(Vec3::new(-0.5, 0.0, 0.0), Vec3::X);
    let (t, uv) = pair(CsgOp::Union).intersect(&from_inside, FAR).unwrap();
    assert_eq!((t, pair(CsgOp::Union).leaf_material(uv)), (0.5, Some(1)));
    let (t, uv) = pair(CsgOp::Merge).intersect(&from_inside, FAR).unwrap();
    assert_eq!((t, pair(CsgOp::Merge).leaf_material(uv)), (2.5, Some(1)));
}

#[test]
fn coincident_faces_are_out_of_a_merge_and_in_an_intersection() {
    let a = Shape::AaBox(AaBox { min: Vec3::new(-1.0, -1.0, -1.0), max: Vec3::new(0.0, 1.0, 1.0) });
    let b = Shape::AaBox(AaBox { min: Vec3::new(0.0, -1.0, -1.0), max: Vec3::new(1.0, 1.0, 1.0) });
    let ray = Ray::new(Vec3::new(-5.0, 0.1, 0.2), Vec3::X);
    let merge = Csg::new(node(CsgOp::Merge, vec![leaf(a.clone(), 0), leaf(b.clone(), 1)])).unwrap();
    assert_eq!(merge.crossings(&ray, FAR), 2);
    let same = Csg::new(node(CsgOp::Intersection, vec![leaf(a.clone(), 0), leaf(a, 1)])).unwrap();
    assert_eq!(same.intersect(&ray, FAR).map(|h| h.0), Some(4.0));
    assert_eq!(same.crossings(&ray, FAR), 2);
}

#[test]
fn an_inverse_sphere_is_hit_from_outside_on_its_near_side_facing_inwards() {
    let inv = CsgTree::Leaf(CsgLeaf {
        shape: sphere(Vec3::ZERO, 1.0),
        material: 0,
        inverse: true,
        clip_only: false,
    });
    let csg = Csg::new(node(CsgOp::Intersection, vec![inv])).unwrap();
    assert_eq!(csg.bounds(), None);
    // from outside the sphere the ray starts inside the complement: it leaves it at t = 4
    let ray = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z);
    let (t, uv) = csg.intersect(&ray, FAR).unwrap();
    assert_eq!(t, 4.0);
    let si = csg.interaction(&ray, t, uv, &[], false);
    assert_eq!(si.ng, -Vec3::Z);
    assert!(!si.front_face);
}

#[test]
fn bounds_follow_the_operations() {
    let a = leaf(cube(Vec3::ZERO, 1.0), 0);
    let b = leaf(cube(Vec3::new(1.0, 0.0, 0.0), 1.0), 0);
    let bounds = |op| Csg::new(node(op, vec![a.clone(), b.clone()])).unwrap().bounds().unwrap();
    assert_eq!(bounds(CsgOp::Intersection).min, Vec3::new(0.0, -1.0, -1.0));
    assert_eq!(bounds(CsgOp::Intersection).max, Vec3::new(1.0, 1.0, 1.0));
    assert_eq!(bounds(CsgOp::Difference).max, Vec3::new(1.0, 1.0, 1.0));
    assert_eq!(bounds(CsgOp::Merge).max, Vec3::new(2.0, 1.0, 1.0));
    let plane = leaf(Shape::Plane(Plane { point: Vec3::ZERO, normal: Vec3::Y }), 0);
    let with_plane = |op| Csg::new(node(op, vec![a.clone(), plane.clone()])).unwrap().bounds();
    assert_eq!(with_plane(CsgOp::Union), None);
    // the plane's half-space y <= 0 cuts the cube's box in two
    assert_eq!(
        with_plane(CsgOp::Intersection),
        Some(Bounds3::new(Vec3::splat(-1.0), Vec3::new(1.0, 0.0, 1.0)))
    );
}

#[test]
fn open_leaves_and_empty_operations_are_refused() {
    let disc = Shape::Disc(crate::shape::Disc {
        center: Vec3::ZERO,
        normal: Vec3::Y,
        radius: 1.0,
        inner_radius: 0.0,
    });
    assert_eq!(Csg::new(node(CsgOp::Merge, vec![leaf(disc, 0)])), Err(CsgError::OpenLeaf));
    assert_eq!(Csg::new(node(CsgOp::Merge, vec![])), Err(CsgError::NoChildren));
}

#[test]
fn a_tree_larger_than_the_stack_buffers_walks_the_same() {
    // 40 disjoint spheres along x: a merge of them is each sphere, 80 crossings
    let spheres: Vec<CsgTree> =
        (0..40).map(|i| leaf(sphere(Vec3::new(3.0 * i as f32, 0.0, 0.0), 1.0), i)).collect();
    let csg = Csg::new(node(CsgOp::Merge, spheres)).unwrap();
    assert!(csg.leaf_count() > 16);
    let ray = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X);
    assert_eq!(csg.crossings(&ray, 1000.0), 80);
    let (t, uv) = csg.intersect(&Ray::new(Vec3::new(30.5, 0.0, 0.0), Vec3::X), 1000.0).unwrap();
    assert_eq!((t, csg.leaf_material(uv)), (0.5, Some(10)));
    assert_eq!(csg.leaf_material(Vec2::new(99.0, 0.0)), None);
}

#[test]
fn a_line_that_crosses_more_than_the_stack_buffer_holds_walks_again_on_the_heap() {
    use crate::shape::{Prism, SplineKind, Sweep};
    // a comb of 10 teeth along x, moved along x by `dx`: a line along x crosses it 20 times
    let comb = |dx: f32| {
        let mut pts = vec![Vec2::new(dx, 0.0)];
        for i in 0..10 {
            let x = i as f32 + dx;
            pts.extend([Vec2::new(x, 1.0), Vec2::new(x + 0.5, 1.0), Vec2::new(x + 0.5, 0.0)]);
            pts.push(Vec2::new(x + 1.0, 0.0));
        }
        pts.extend([Vec2::new(10.0 + dx, -1.0), Vec2::new(dx, -1.0), Vec2::new(dx, 0.0)]);
        let p = Prism::new(SplineKind::Linear, Sweep::Linear, 0.0, 1.0, &pts, false).unwrap();
        leaf(Shape::Prism(Box::new(p)), 0)
    };
    let line = Ray::new(Vec3::new(-1.0, 0.5, 0.5), Vec3::X);
    let one = Csg::new(node(CsgOp::Union, vec![comb(0.0)])).unwrap();
    assert_eq!(one.crossings(&line, FAR), 20);
    // four combs a little apart in a union: 80 crossings of the line, more than the 64 the
    // stack buffer holds; a union shows every leaf's surface
    let combs = (0..4).map(|k| comb(0.1 * k as f32)).collect();
    let csg = Csg::new(node(CsgOp::Union, combs)).unwrap();
    assert_eq!(csg.crossings(&line, FAR), 80);
    assert_eq!(csg.intersect(&line, FAR).map(|h| h.0), one.intersect(&line, FAR).map(|h| h.0));
}

/// `shapesq.inc`'s helix: the quartic `-x z^3 / 6 + x z + y z^2 / 2 - y` clipped by the
/// cylinder `x^2 + y^2 < 1` (scaled by 2) and the planes `z = 0`, `z = sqrt 2`, placed by a
/// rotation and a translation (each leaf in world space, as the scene builder gives them).
fn helix(xf: Transform) -> CsgTree {
    use crate::shape::{poly_exponents, PolySurface};
    let terms = [([1u8, 0, 3], -1.0 / 6.0), ([1, 0, 1], 1.0), ([0, 1, 2], 0.5), ([0, 1, 0], -1.0)];
    let k: Vec<f64> = poly_exponents(4)
        .iter()
        .map(|e| terms.iter().find(|t| t.0 == *e).map_or(0.0, |t| t.1))
        .collect();
    let quartic = Shape::Poly(Box::new(PolySurface::new(4, &k).unwrap()));
    let mut c = vec![0.0; 10];
    (c[0], c[4], c[9]) = (1.0, 1.0, -1.0);
    let cyl = Shape::Poly(Box::new(PolySurface::new(2, &c).unwrap()));
    let scale2 = Transform::from_srt(Vec3::splat(2.0), Vec3::ZERO, Vec3::ZERO).unwrap();
    let world = |s: Shape, m: Transform| {
        let all = Transform {
            linear: xf.linear * m.linear,
            translation: xf.point(m.translation),
            inv_linear: m.inv_linear * xf.inv_linear,
        };
        Shape::Transformed(Box::new(Transformed::new(s, all)))
    };
    let plane = |p: Vec3, n: Vec3| {
        Shape::Plane(Plane { point: xf.point(p), normal: xf.normal(n).normalize() })
    };
    let clip =
        |shape| CsgTree::Leaf(CsgLeaf { shape, material: 0, inverse: false, clip_only: true });
    node(
        CsgOp::Intersection,
        vec![
            leaf(world(quartic, Transform::IDENTITY), 1),
            clip(world(cyl, scale2)),
            clip(plane(Vec3::new(0.0, 0.0, std::f32::consts::SQRT_2), Vec3::Z)),
            clip(plane(Vec3::ZERO, -Vec3::Z)),
        ],
    )
}

#[test]
fn a_quartic_clipped_by_a_cylinder_and_two_planes_is_bounded_and_hit_as_unbounded() {
    let xf = Transform::from_srt(Vec3::ONE, Vec3::new(-1.2, 0.3, 2.8), Vec3::new(0.5, -2.0, 5.0))
        .unwrap();
    let tree = helix(xf);
    let csg = Csg::new(tree.clone()).unwrap();
    let b = csg.bounds().expect("the clipped quartic is bounded");
    assert!(b.diagonal().max_element() < 6.0, "{b:?}");
    // the same tree without bounds walks every leaf's whole line, as before bounds were read
    let mut unbounded = csg.clone();
    unbounded.bounds = None;
    let mut rng = crate::sampler::Rng::new(13, 4, 21);
    let (mut hits, mut checked, mut changes) = (0, 0, 0);
    for _ in 0..3000 {
        // rays from around the solid towards points of its box
        let v = rng.next_vec2();
        let o = b.centroid() + crate::shape::testutil::unit(v.x, v.y) * 8.0;
        let w = rng.next_vec2();
        let target = b.min + b.diagonal() * Vec3::new(w.x, w.y, rng.next_f32());
        let ray = Ray::new(o, target - o);
        let (got, want) = (csg.intersect(&ray, FAR), unbounded.intersect(&ray, FAR));
        match (got, want) {
            (Some((t, uv)), Some((t2, uv2))) => {
                assert!((t - t2).abs() <= 1e-4 * t2.max(1.0), "{t} vs {t2}");
                assert_eq!(uv, uv2);
                let p = ray.at(t);
                assert!((b.min - 1e-4).cmple(p).all() && p.cmple(b.max + 1e-4).all(), "{p}");
                // the oracle changes across the hit (but where two crossings lie closer than the
                // step, as a thin part of the sheet gives)
                let e = 1e-4 * t;
                changes += (oracle(&tree, ray.at(t - e)) != oracle(&tree, ray.at(t + e))) as u32;
                hits += 1;
            }
            (None, None) => {}
            other => panic!("{other:?}"),
        }
        assert_eq!(csg.crossings(&ray, FAR), unbounded.crossings(&ray, FAR));
        checked += 1;
    }
    assert!(hits > 300 && checked == 3000, "{hits}");
    assert!(changes as f32 >= 0.99 * hits as f32, "{changes} of {hits}");
}

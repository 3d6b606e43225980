//! The 4-wide form of the BVH that queries traverse: each node holds the boxes of up to four
//! children side by side (one SIMD lane each), so one pass of vector arithmetic tests a ray
//! against all four. It is made by collapsing the binary tree that the SAH build produces: a
//! node takes its two children, then keeps opening the inner child with the largest surface
//! area until it has four (as in Wald, Benthin and Boulos, "Getting Rid of Packets", IEEE RT
//! 2008, and Dammertz et al., "Shallow Bounding Volume Hierarchies", EGSR 2008).

use arrayvec::ArrayVec;
use glam::{Vec3, Vec4};

use crate::math::{Bounds3, GAMMA_3};

/// The count of a child that is an inner node. A slot without a child is an empty leaf (count
/// 0): its box lies at infinity, where only some rays with an infinite `t_max` reach it, and
/// those find nothing in it.
const INNER: u32 = u32::MAX;
/// Deepest tree that queries can traverse (the build stays far below it).
pub(super) const MAX_DEPTH: usize = 64;
/// At most three siblings wait on the stack for every level above the current node.
const STACK: usize = 3 * MAX_DEPTH;

/// Up to four children: their boxes, lane by lane, and for each either an inner node
/// (`count == INNER`, at index `child`), a leaf of `count` primitives from `child` on, or
/// nothing (`count == 0`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Wide {
    min: [Vec4; 3],
    max: [Vec4; 3],
    child: [u32; 4],
    count: [u32; 4],
}

/// A child as the traversal sees it: where it is and whether it is a leaf.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Ref {
    pub child: u32,
    pub count: u32,
}

impl Wide {
    fn new() -> Wide {
        Wide { min: [Vec4::INFINITY; 3], max: [Vec4::INFINITY; 3], child: [0; 4], count: [0; 4] }
    }

    fn set(&mut self, lane: usize, b: Bounds3, r: Ref) {
        for axis in 0..3 {
            self.min[axis][lane] = b.min[axis];
            self.max[axis][lane] = b.max[axis];
        }
        self.child[lane] = r.child;
        self.count[lane] = r.count;
    }

    /// The children in use, with their boxes.
    pub(super) fn children(&self) -> impl Iterator<Item = (Bounds3, Ref)> + '_ {
        (0..4).filter(|&l| self.count[l] != 0).map(|l| {
            let b = Bounds3 {
                min: Vec3::new(self.min[0][l], self.min[1][l], self.min[2][l]),
                max: Vec3::new(self.max[0][l], self.max[1][l], self.max[2][l]),
            };
            (b, Ref { child: self.child[l], count: self.count[l] })
        })
    }

    /// The four slab tests at once: the entry distance of every lane, and a bit per lane whose
    /// box the ray meets in `[0, t_max]`. Lane for lane this is exactly
    /// [`Bounds3::hit_interval`] (the same operations in the same order, with the same choice
    /// when one operand is NaN), so the wide tree finds what the binary one would.
    #[inline(always)]
    fn hit(&self, ray: &WideRay, t_max: f32) -> (Vec4, u32) {
        let near = |a: Vec4, b: Vec4| a.min(b);
        let far = |a: Vec4, b: Vec4| a.max(b);
        let lo = |a: usize| (self.min[a] - ray.origin[a]) * ray.inv_dir[a];
        let hi = |a: usize| (self.max[a] - ray.origin[a]) * ray.inv_dir[a];
        let (lx, ly, lz, hx, hy, hz) = (lo(0), lo(1), lo(2), hi(0), hi(1), hi(2));
        let t0 = far(far(near(lx, hx), near(ly, hy)), far(near(lz, hz), Vec4::ZERO));
        let t1 = near(near(far(lx, hx), far(ly, hy)), far(lz, hz)) * (1.0 + 2.0 * GAMMA_3);
        let t1 = near(t1, Vec4::splat(t_max));
        (t0, t0.cmple(t1).bitmask())
    }
}

/// A ray's origin and reciprocal direction, each coordinate in all four lanes.
struct WideRay {
    origin: [Vec4; 3],
    inv_dir: [Vec4; 3],
}

impl WideRay {
    #[inline(always)]
    fn new(origin: Vec3, inv_dir: Vec3) -> WideRay {
        WideRay {
            origin: [0, 1, 2].map(|a| Vec4::splat(origin[a])),
            inv_dir: [0, 1, 2].map(|a| Vec4::splat(inv_dir[a])),
        }
    }
}

/// The binary tree the build makes, as the collapse reads it.
pub(super) trait Binary {
    /// The box of node `i`.
    fn bounds(&self, i: usize) -> Bounds3;
    /// The two children of node `i`, or `None` for a leaf.
    fn children(&self, i: usize) -> Option<(usize, usize)>;
    /// The first primitive and the count of leaf `i`.
    fn leaf(&self, i: usize) -> (u32, u32);
}

/// Wide levels collapsed first, on one thread; the subtrees below them are collapsed in parallel.
const TOP_LEVELS: usize = 4;

/// A subtree left for later by [`fill`]: binary inner node `node`, whose wide node belongs in
/// lane `lane` of wide node `parent`.
struct Pending {
    node: usize,
    parent: usize,
    lane: usize,
}

/// Collapses the binary tree rooted at node 0 into wide nodes, root first: the top
/// [`TOP_LEVELS`] levels, then each subtree below them, collapsed on its own (in parallel with
/// the others) and appended whole.
pub(super) fn collapse(tree: &(impl Binary + Sync), node_count: usize) -> Vec<Wide> {
    let mut out = Vec::with_capacity(node_count / 2 + 1);
    if node_count == 0 {
        return out;
    }
    out.push(Wide::new());
    if tree.children(0).is_none() {
        // a tree that is one leaf: the root holds it as its only child
        let (child, count) = tree.leaf(0);
        out[0].set(0, tree.bounds(0), Ref { child, count });
        return out;
    }
    let mut pending = Vec::new();
    fill(tree, 0, 0, &mut out, TOP_LEVELS, &mut pending);
    let subtrees = crate::par::map(&pending, |p| {
        let mut sub = vec![Wide::new()];
        fill(tree, p.node, 0, &mut sub, usize::MAX, &mut Vec::new());
        sub
    });
    for (p, sub) in pending.iter().zip(subtrees) {
        // the subtree's inner references count from its own root, which now sits at `base`
        let base = out.len() as u32;
        out[p.parent].child[p.lane] = base;
        out.extend(sub.into_iter().map(|mut n| {
            for lane in 0..4 {
                if n.count[lane] == INNER {
                    n.child[lane] += base;
                }
            }
            n
        }));
    }
    out
}

/// Fills wide node `w` with the (up to four) nearest descendants of binary inner node `i`, then
/// the wide nodes below them, `levels` deep: the inner descendants below that are left in
/// `pending` (their lane's child index to be set).
fn fill(
    tree: &impl Binary,
    i: usize,
    w: usize,
    out: &mut Vec<Wide>,
    levels: usize,
    pending: &mut Vec<Pending>,
) {
    let mut kids: ArrayVec<usize, 4> = ArrayVec::new();
    let (a, b) = tree.children(i).expect("an inner node");
    kids.extend([a, b]);
    while kids.len() < 4 {
        // open the inner child with the largest box: it is the likeliest to be entered
        let widest =
            (0..kids.len()).filter(|&k| tree.children(kids[k]).is_some()).max_by(|&x, &y| {
                let area = |k: usize| tree.bounds(kids[k]).surface_area();
                area(x).total_cmp(&area(y))
            });
        let Some(k) = widest else { break };
        let (a, b) = tree.children(kids[k]).expect("an inner node");
        kids[k] = a;
        kids.push(b);
    }
    for (lane, &k) in kids.iter().enumerate() {
        let r = match tree.children(k) {
            None => {
                let (child, count) = tree.leaf(k);
                Ref { child, count }
            }
            Some(_) if levels == 0 => {
                pending.push(Pending { node: k, parent: w, lane });
                Ref { child: 0, count: INNER }
            }
            Some(_) => {
                out.push(Wide::new());
                Ref { child: (out.len() - 1) as u32, count: INNER }
            }
        };
        out[w].set(lane, tree.bounds(k), r);
    }
    if levels == 0 {
        return;
    }
    for (lane, &k) in kids.iter().enumerate() {
        if out[w].count[lane] == INNER {
            fill(tree, k, out[w].child[lane] as usize, out, levels - 1, pending);
        }
    }
}

/// The closest hit: see [`super::Bvh::closest`].
#[inline]
pub(super) fn closest<H>(
    nodes: &[Wide],
    origin: Vec3,
    inv_dir: Vec3,
    mut t_max: f32,
    mut hit: impl FnMut(u32, f32) -> Option<(f32, H)>,
) -> Option<(f32, H)> {
    if nodes.is_empty() {
        return None;
    }
    let ray = WideRay::new(origin, inv_dir);
    let mut best = None;
    // children still to visit, each with the distance at which the ray enters its box
    let mut stack: ArrayVec<(Ref, f32), STACK> = ArrayVec::new();
    let mut cur = Ref { child: 0, count: INNER };
    loop {
        if cur.count != INNER {
            for i in cur.child..cur.child + cur.count {
                if let Some((t, h)) = hit(i, t_max) {
                    t_max = t;
                    best = Some((t, h));
                }
            }
        } else {
            let node = &nodes[cur.child as usize];
            let (t0, mut mask) = node.hit(&ray, t_max);
            // the children met, nearest first
            let mut met: ArrayVec<(Ref, f32), 4> = ArrayVec::new();
            while mask != 0 {
                let l = mask.trailing_zeros() as usize;
                mask &= mask - 1;
                let r = Ref { child: node.child[l], count: node.count[l] };
                if r.count == 0 {
                    continue;
                }
                let mut k = met.len();
                met.push((r, t0[l]));
                while k > 0 && met[k - 1].1 > met[k].1 {
                    met.swap(k - 1, k);
                    k -= 1;
                }
            }
            if let Some(&(first, _)) = met.first() {
                stack.extend(met[1..].iter().rev().copied());
                cur = first;
                continue;
            }
        }
        // pop the next child that may still hold a nearer hit: its box was entered before
        // t_max shrank, so it still is unless the entry now lies beyond t_max
        loop {
            let Some((next, t_enter)) = stack.pop() else { return best };
            if t_enter <= t_max {
                cur = next;
                break;
            }
        }
    }
}

/// Any hit: see [`super::Bvh::any`].
#[inline]
pub(super) fn any(
    nodes: &[Wide],
    origin: Vec3,
    inv_dir: Vec3,
    t_max: f32,
    mut hit: impl FnMut(u32, f32) -> bool,
) -> bool {
    if nodes.is_empty() {
        return false;
    }
    let ray = WideRay::new(origin, inv_dir);
    let mut stack: ArrayVec<Ref, STACK> = ArrayVec::new();
    let mut cur = Ref { child: 0, count: INNER };
    loop {
        if cur.count != INNER {
            if (cur.child..cur.child + cur.count).any(|i| hit(i, t_max)) {
                return true;
            }
        } else {
            let node = &nodes[cur.child as usize];
            let (_, mut mask) = node.hit(&ray, t_max);
            while mask != 0 {
                let l = mask.trailing_zeros() as usize;
                mask &= mask - 1;
                if node.count[l] != 0 {
                    stack.push(Ref { child: node.child[l], count: node.count[l] });
                }
            }
        }
        match stack.pop() {
            Some(next) => cur = next,
            None => return false,
        }
    }
}

/// Checks the wide tree: see [`super::Bvh::validate`].
pub(super) fn validate(nodes: &[Wide], bounds_in_order: &[Bounds3]) -> Result<(), String> {
    let count = bounds_in_order.len();
    if nodes.is_empty() {
        return if count == 0 { Ok(()) } else { Err("empty tree over primitives".into()) };
    }
    let inside = |inner: Bounds3, outer: Bounds3| {
        inner.is_empty() || (outer.min.cmple(inner.min).all() && outer.max.cmpge(inner.max).all())
    };
    let mut seen = vec![false; count];
    let mut stack = vec![(0usize, Bounds3 { min: Vec3::MIN, max: Vec3::MAX }, 0usize)];
    while let Some((i, outer, depth)) = stack.pop() {
        if depth >= MAX_DEPTH {
            return Err(format!("node {i} at depth {depth} is deeper than the traversal allows"));
        }
        let node = nodes.get(i).ok_or(format!("node {i} out of range"))?;
        for (b, r) in node.children() {
            if !inside(b, outer) {
                return Err(format!("a child of node {i} sticks out of its parent"));
            }
            if r.count == INNER {
                stack.push((r.child as usize, b, depth + 1));
                continue;
            }
            for p in r.child..r.child.saturating_add(r.count) {
                let p = p as usize;
                if p >= count || std::mem::replace(&mut seen[p], true) {
                    return Err(format!("primitive {p} out of range or in two leaves"));
                }
                if !inside(bounds_in_order[p], b) {
                    return Err(format!("primitive {p} sticks out of its leaf in node {i}"));
                }
            }
        }
    }
    match seen.iter().position(|s| !s) {
        Some(p) => Err(format!("primitive {p} is in no leaf")),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shape::testutil::{dir, vec3};
    use proptest::prelude::*;

    /// A coordinate that is often exactly on a slab plane (0 or 1) and a direction component
    /// that is often exactly 0, where the slab test meets 0 * inf = NaN.
    fn coord() -> impl Strategy<Value = f32> {
        prop_oneof![Just(0.0f32), Just(1.0f32), -3.0f32..3.0]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(512))]
        #[test]
        fn four_lanes_decide_as_the_scalar_slab_test(
            boxes in prop::collection::vec((vec3(2.0), vec3(1.0)), 4),
            o in (coord(), coord(), coord()),
            d in prop_oneof![dir(), (coord(), coord(), coord()).prop_map(|(x, y, z)| Vec3::new(x, y, z))],
            t_max in prop_oneof![Just(f32::INFINITY), 0.0f32..10.0],
        ) {
            let origin = Vec3::new(o.0, o.1, o.2);
            let inv_dir = d.recip();
            let mut node = Wide::new();
            let bounds: Vec<Bounds3> =
                boxes.iter().map(|&(c, e)| Bounds3::new(c, c + e.abs())).collect();
            for (lane, b) in bounds.iter().enumerate() {
                node.set(lane, *b, Ref { child: lane as u32, count: 1 });
            }
            let (t0, mask) = node.hit(&WideRay::new(origin, inv_dir), t_max);
            for (lane, b) in bounds.iter().enumerate() {
                let scalar = b.hit_interval(origin, inv_dir, t_max);
                prop_assert_eq!(mask >> lane & 1 == 1, scalar.is_some(), "lane {}", lane);
                if let Some((s0, _)) = scalar {
                    prop_assert_eq!(t0[lane].to_bits(), s0.to_bits());
                }
            }
        }
    }

    #[test]
    fn empty_lanes_are_not_entered_before_infinity() {
        let node = Wide::new();
        for d in [Vec3::ONE, -Vec3::ONE, Vec3::X, Vec3::new(-1.0, 0.0, 2.0)] {
            let ray = WideRay::new(Vec3::ZERO, d.recip());
            assert_eq!(node.hit(&ray, 1e30).1, 0, "direction {d}");
            let (t0, mask) = node.hit(&ray, f32::INFINITY);
            assert!(mask == 0 || t0.cmpeq(Vec4::INFINITY).all(), "direction {d}");
        }
    }

    /// A node's two children, or the first primitive and count of a leaf.
    type Kids = Result<(usize, usize), (u32, u32)>;

    /// A binary tree given by its nodes.
    struct Tree(Vec<(Bounds3, Kids)>);

    impl Binary for Tree {
        fn bounds(&self, i: usize) -> Bounds3 {
            self.0[i].0
        }
        fn children(&self, i: usize) -> Option<(usize, usize)> {
            self.0[i].1.ok()
        }
        fn leaf(&self, i: usize) -> (u32, u32) {
            self.0[i].1.err().unwrap()
        }
    }

    #[test]
    fn collapse_gathers_four_children_and_keeps_lone_leaves() {
        let b = |x: f32, w: f32| Bounds3::new(Vec3::new(x, 0.0, 0.0), Vec3::new(x + w, 1.0, 1.0));
        // a root over two inner nodes over two leaves each: one wide node with four leaves
        let tree = Tree(vec![
            (b(0.0, 4.0), Ok((1, 4))),
            (b(0.0, 2.0), Ok((2, 3))),
            (b(0.0, 1.0), Err((0, 1))),
            (b(1.0, 1.0), Err((1, 2))),
            (b(2.0, 2.0), Ok((5, 6))),
            (b(2.0, 1.0), Err((3, 1))),
            (b(3.0, 1.0), Err((4, 1))),
        ]);
        let nodes = collapse(&tree, tree.0.len());
        assert_eq!(nodes.len(), 1);
        let leaves: Vec<Ref> = nodes[0].children().map(|(_, r)| r).collect();
        assert_eq!(leaves.len(), 4);
        assert!(leaves.iter().all(|r| r.count > 0 && r.count != INNER));
        let bounds = [b(0.0, 1.0), b(1.0, 1.0), b(1.0, 1.0), b(2.0, 1.0), b(3.0, 1.0)];
        validate(&nodes, &bounds).unwrap();
        // a tree that is a single leaf
        let single = Tree(vec![(b(0.0, 1.0), Err((0, 1)))]);
        let nodes = collapse(&single, 1);
        assert_eq!(nodes.len(), 1);
        validate(&nodes, &[b(0.0, 1.0)]).unwrap();
        assert!(closest(
            &nodes,
            Vec3::new(0.5, 0.5, -1.0),
            Vec3::new(1e30, 1e30, 1.0),
            10.0,
            |i, _| { Some((1.0, i)) }
        )
        .is_some());
        // a primitive outside its leaf is found
        assert!(validate(&nodes, &[b(5.0, 1.0)]).is_err());
    }

    /// A complete binary tree of `2^depth` one-primitive leaves along x, node 0 the root.
    fn complete(depth: u32) -> Tree {
        fn node(nodes: &mut Vec<(Bounds3, Kids)>, first: u32, n: u32) -> usize {
            let me = nodes.len();
            let b = Bounds3::new(
                Vec3::new(first as f32, 0.0, 0.0),
                Vec3::new((first + n) as f32, 1.0, 1.0),
            );
            nodes.push((b, Err((first, 1))));
            if n > 1 {
                let l = node(nodes, first, n / 2);
                let r = node(nodes, first + n / 2, n / 2);
                nodes[me].1 = Ok((l, r));
            }
            me
        }
        let mut nodes = Vec::new();
        node(&mut nodes, 0, 1 << depth);
        Tree(nodes)
    }

    /// The wide tree from wide node `w` down, lane by lane, with the inner nodes' indices left
    /// out: two trees that differ only in where their nodes are stored read the same.
    fn shape(nodes: &[Wide], w: usize, out: &mut Vec<(Bounds3, Option<(u32, u32)>)>) {
        for (b, r) in nodes[w].children() {
            if r.count == INNER {
                out.push((b, None));
                shape(nodes, r.child as usize, out);
            } else {
                out.push((b, Some((r.child, r.count))));
            }
        }
    }

    #[test]
    fn subtrees_collapsed_apart_make_the_tree_collapsed_in_one_go() {
        let tree = complete(12);
        let nodes = collapse(&tree, tree.0.len());
        let mut whole = vec![Wide::new()];
        fill(&tree, 0, 0, &mut whole, usize::MAX, &mut Vec::new());
        assert_eq!(nodes.len(), whole.len());
        let (mut a, mut b) = (Vec::new(), Vec::new());
        shape(&nodes, 0, &mut a);
        shape(&whole, 0, &mut b);
        assert_eq!(a, b);
        let leaves: Vec<Bounds3> = (0..1 << 12)
            .map(|i| {
                Bounds3::new(Vec3::new(i as f32, 0.0, 0.0), Vec3::new(i as f32 + 1.0, 1.0, 1.0))
            })
            .collect();
        validate(&nodes, &leaves).unwrap();
        // deeper than the levels collapsed first: some subtrees were left for later
        let mut pending = Vec::new();
        fill(&tree, 0, 0, &mut vec![Wide::new()], TOP_LEVELS, &mut pending);
        assert!(!pending.is_empty());
    }
}

//! A binned-SAH bounding volume hierarchy in a flat, depth-first node array.
//!
//! The build follows Wald, "On fast Construction of SAH-based Bounding Volume Hierarchies"
//! (IEEE RT 2007): centroids are binned into 16 bins per axis and the split with the lowest
//! surface area heuristic cost is taken, or a leaf when that is cheaper. The hierarchy is
//! independent of what it bounds: it is built from a list of boxes, returns the order in which the
//! caller must store its primitives, and queries call back with primitive indices in that order.

use glam::{UVec3, Vec3, Vec3A, Vec4};

use super::wide::{self, Wide};
use crate::math::Bounds3;

// the quick build for a first preview: `Bvh::build_quick_with`
mod quick;

const BINS: usize = 16;
const MAX_LEAF: usize = 8;
/// Cost of visiting a node, relative to intersecting one primitive.
const TRAVERSAL_COST: f32 = 1.0;
/// Deeper than this, nodes split at the median of their primitives, so the tree's depth stays
/// within the traversal stack whatever the input.
const SAH_DEPTH_LIMIT: usize = 40;
/// Nodes with more primitives than this bin only along their longest axis.
const SINGLE_AXIS_ABOVE: usize = 4096;
/// Subtrees with more primitives than this are built on another thread.
#[cfg(feature = "parallel")]
const PARALLEL_THRESHOLD: usize = 8192;

/// A node: a box and either two children (`count == 0`, the first child right after this node,
/// the second at `index + offset`) or a leaf of `count` primitives from `offset` on.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Node {
    min: Vec3,
    offset: u32,
    max: Vec3,
    count: u32,
}

impl Node {
    fn bounds(&self) -> Bounds3 {
        Bounds3 { min: self.min, max: self.max }
    }
}

/// A primitive as the build sees it: its box as two 16-byte vectors (so that unions and
/// centroids are single vector instructions), with the primitive's index kept in the bits of the
/// fourth lane of `lo`. No result is read from that lane, but the vector arithmetic computes it:
/// the bits are offset by [`INDEX_BITS`] so that they make an ordinary float, never a subnormal
/// one (which costs the processor a hundred cycles per operation).
#[derive(Clone, Copy)]
struct Item {
    lo: Vec4,
    hi: Vec4,
}

/// The bits of 2.0: indices from 0 to [`MAX_PRIMITIVES`] are stored as the floats from 2.0 up.
const INDEX_BITS: u32 = 0x4000_0000;
/// The most primitives a hierarchy holds (the float with the largest bits is `f32::MAX`).
const MAX_PRIMITIVES: usize = (0x7F7F_FFFF - INDEX_BITS) as usize;

impl Item {
    fn new(b: Bounds3, index: u32) -> Item {
        let w = f32::from_bits(INDEX_BITS + index);
        Item { lo: b.min.extend(w), hi: b.max.extend(0.0) }
    }

    fn index(&self) -> u32 {
        self.lo.w.to_bits() - INDEX_BITS
    }

    #[inline(always)]
    fn aabb(&self) -> Aabb {
        Aabb { lo: Vec3A::from_vec4(self.lo), hi: Vec3A::from_vec4(self.hi) }
    }

    #[inline(always)]
    fn centroid(&self) -> Vec3A {
        (Vec3A::from_vec4(self.lo) + Vec3A::from_vec4(self.hi)) * 0.5
    }
}

/// A box in 16-byte vectors, for the build's unions.
#[derive(Clone, Copy)]
struct Aabb {
    lo: Vec3A,
    hi: Vec3A,
}

impl Aabb {
    const EMPTY: Aabb = Aabb { lo: Vec3A::INFINITY, hi: Vec3A::NEG_INFINITY };

    #[inline(always)]
    fn union(self, o: Aabb) -> Aabb {
        Aabb { lo: self.lo.min(o.lo), hi: self.hi.max(o.hi) }
    }

    #[inline(always)]
    fn grow(self, p: Vec3A) -> Aabb {
        Aabb { lo: self.lo.min(p), hi: self.hi.max(p) }
    }

    /// Half the surface area of a box that is not empty.
    #[inline(always)]
    fn half_area(&self) -> f32 {
        let d = self.hi - self.lo;
        d.x * d.y + d.y * d.z + d.z * d.x
    }

    fn bounds(&self) -> Bounds3 {
        Bounds3 { min: self.lo.into(), max: self.hi.into() }
    }
}

/// A bounding volume hierarchy over primitives given by their boxes. It is built as a binary
/// tree and queried as a 4-wide one, whose nodes test four child boxes at once.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Bvh {
    nodes: Vec<Wide>,
}

impl Bvh {
    /// Builds the hierarchy over `bounds` (one box per primitive). Returns it together with the
    /// order of the primitives: the caller stores primitive `order[i]` at position `i`, and
    /// queries report positions.
    pub fn build(bounds: &[Bounds3]) -> (Bvh, Vec<u32>) {
        Bvh::build_with(bounds.len(), |i| bounds[i])
    }

    /// As [`Bvh::build`], with the box of primitive `i` given by `bounds(i)` for `i` in
    /// `0..count`.
    ///
    /// # Panics
    /// When `count` is above `MAX_PRIMITIVES` (about a billion, beyond any memory).
    pub fn build_with(
        count: usize,
        bounds: impl Fn(usize) -> Bounds3 + Sync + Send,
    ) -> (Bvh, Vec<u32>) {
        assert!(count <= MAX_PRIMITIVES, "a BVH holds at most {MAX_PRIMITIVES} primitives");
        let mut items = crate::par::map_indices(count, |i| Item::new(bounds(i), i as u32));
        let mut binary = Vec::with_capacity(2 * items.len().max(1));
        if !items.is_empty() {
            let nb = NodeBounds::of(&items);
            #[cfg(feature = "parallel")]
            build_top(&mut items, nb, 0, 0).flatten_into(&mut binary);
            #[cfg(not(feature = "parallel"))]
            build_node(&mut items, nb, 0, 0, &mut binary);
        }
        let order = crate::par::map(&items, Item::index);
        drop(items);
        let nodes = wide::collapse(&BinaryTree(&binary), binary.len());
        (Bvh { nodes }, order)
    }

    /// The number of (4-wide) nodes.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The box around everything, empty for an empty hierarchy.
    pub fn bounds(&self) -> Bounds3 {
        self.nodes.first().map_or(Bounds3::EMPTY, |root| {
            root.children().fold(Bounds3::EMPTY, |u, (b, _)| u.union(b))
        })
    }

    /// The closest hit: `hit(i, t_max)` intersects primitive `i` and returns its hit parameter
    /// (and anything else) when it is nearer than `t_max`; the nearest result wins.
    #[inline]
    pub fn closest<H>(
        &self,
        origin: Vec3,
        inv_dir: Vec3,
        t_max: f32,
        hit: impl FnMut(u32, f32) -> Option<(f32, H)>,
    ) -> Option<(f32, H)> {
        wide::closest(&self.nodes, origin, inv_dir, t_max, hit)
    }

    /// Any hit: true as soon as `hit(i, t_max)` says primitive `i` blocks the ray.
    #[inline]
    pub fn any(
        &self,
        origin: Vec3,
        inv_dir: Vec3,
        t_max: f32,
        hit: impl FnMut(u32, f32) -> bool,
    ) -> bool {
        wide::any(&self.nodes, origin, inv_dir, t_max, hit)
    }

    /// Checks the structure: every primitive position in `0..count` is in exactly one leaf, the
    /// children's boxes lie inside their parent's, every primitive's box inside its leaf's, and
    /// no path is deeper than the traversal allows.
    pub fn validate(&self, bounds_in_order: &[Bounds3]) -> Result<(), String> {
        wide::validate(&self.nodes, bounds_in_order)
    }
}

/// The binary nodes of the build, as the collapse into wide nodes reads them.
struct BinaryTree<'a>(&'a [Node]);

impl wide::Binary for BinaryTree<'_> {
    fn bounds(&self, i: usize) -> Bounds3 {
        self.0[i].bounds()
    }

    fn children(&self, i: usize) -> Option<(usize, usize)> {
        let n = &self.0[i];
        (n.count == 0).then(|| (i + 1, i + n.offset as usize))
    }

    fn leaf(&self, i: usize) -> (u32, u32) {
        (self.0[i].offset, self.0[i].count)
    }
}

/// Boxes of a node's items and of their centroids.
#[derive(Clone, Copy)]
struct NodeBounds {
    bounds: Aabb,
    centroids: Aabb,
}

impl NodeBounds {
    fn of(items: &[Item]) -> Self {
        items.iter().fold(NodeBounds { bounds: Aabb::EMPTY, centroids: Aabb::EMPTY }, |nb, i| {
            NodeBounds {
                bounds: nb.bounds.union(i.aabb()),
                centroids: nb.centroids.grow(i.centroid()),
            }
        })
    }
}

/// Builds the subtree over `items` (which sit at positions `base..` of the final order) and
/// appends its nodes, depth first, to `out`.
fn build_node(items: &mut [Item], nb: NodeBounds, base: usize, depth: usize, out: &mut Vec<Node>) {
    let me = out.len();
    out.push(leaf_node(&nb, base, items.len()));
    if let Some(split) = choose_split(items, &nb, depth) {
        build_children(items, split, me, base, depth, out);
    }
}

/// Makes node `me` of `out` (over `items`, split as `choose_split` said) an inner node, with
/// its two subtrees appended after it.
fn build_children(
    items: &mut [Item],
    (mid, lb, rb): (usize, NodeBounds, NodeBounds),
    me: usize,
    base: usize,
    depth: usize,
    out: &mut Vec<Node>,
) {
    let (left, right) = items.split_at_mut(mid);
    build_node(left, lb, base, depth + 1, out);
    out[me].count = 0;
    out[me].offset = (out.len() - me) as u32;
    build_node(right, rb, base + mid, depth + 1, out);
}

/// The node over `count` items from position `base` on, as a leaf.
fn leaf_node(nb: &NodeBounds, base: usize, count: usize) -> Node {
    let bounds = nb.bounds.bounds();
    Node { min: bounds.min, offset: base as u32, max: bounds.max, count: count as u32 }
}

/// The top of a tree built in parallel: the subtrees of both sides of a large enough split are
/// built at once, each into its own list, and the lists are joined once at the end
/// ([`Part::flatten_into`]), not copied up level by level.
#[cfg(feature = "parallel")]
enum Part {
    /// A subtree built by [`build_node`], depth first.
    Nodes(Vec<Node>),
    /// An inner node over two parts.
    Split(Node, Box<(Part, Part)>),
}

#[cfg(feature = "parallel")]
impl Part {
    /// Appends the part's nodes to `out` in the order [`build_node`] gives.
    fn flatten_into(self, out: &mut Vec<Node>) {
        match self {
            Part::Nodes(nodes) => out.extend_from_slice(&nodes),
            Part::Split(node, parts) => {
                let me = out.len();
                out.push(Node { count: 0, ..node });
                let (left, right) = *parts;
                left.flatten_into(out);
                out[me].offset = (out.len() - me) as u32;
                right.flatten_into(out);
            }
        }
    }
}

/// [`build_node`], with the subtrees of splits whose smaller side holds more than
/// [`PARALLEL_THRESHOLD`] items built on two threads.
#[cfg(feature = "parallel")]
fn build_top(items: &mut [Item], nb: NodeBounds, base: usize, depth: usize) -> Part {
    let node = leaf_node(&nb, base, items.len());
    let Some(split) = choose_split(items, &nb, depth) else {
        return Part::Nodes(vec![node]);
    };
    let (mid, lb, rb) = split;
    if mid.min(items.len() - mid) > PARALLEL_THRESHOLD {
        let (left, right) = items.split_at_mut(mid);
        let parts = rayon::join(
            || build_top(left, lb, base, depth + 1),
            || build_top(right, rb, base + mid, depth + 1),
        );
        return Part::Split(node, Box::new(parts));
    }
    let mut nodes = vec![node];
    build_children(items, split, 0, base, depth, &mut nodes);
    Part::Nodes(nodes)
}

/// Partitions `items` for a split and returns the size of the left part with the bounds of both
/// parts, or `None` for a leaf.
fn choose_split(
    items: &mut [Item],
    nb: &NodeBounds,
    depth: usize,
) -> Option<(usize, NodeBounds, NodeBounds)> {
    let n = items.len();
    if n <= 1 {
        return None;
    }
    let cb = nb.centroids;
    let extent = cb.hi - cb.lo;
    let median = |items: &mut [Item], axis: usize| {
        let mid = n / 2;
        items.select_nth_unstable_by(mid, |a, b| a.centroid()[axis].total_cmp(&b.centroid()[axis]));
        Some((mid, NodeBounds::of(&items[..mid]), NodeBounds::of(&items[mid..])))
    };
    if depth >= SAH_DEPTH_LIMIT || extent.max_element() <= 0.0 {
        // no spatial information left (or too deep): split in the middle, or stop when small
        return if n <= MAX_LEAF { None } else { median(items, cb.bounds().max_extent()) };
    }
    // the few huge nodes at the top bin only their longest axis (three times cheaper, and the
    // choice of axis hardly matters there); the many smaller ones below bin all three
    let axes = if n > SINGLE_AXIS_ABOVE { AxisChoice::Longest } else { AxisChoice::All };
    let split = best_binned_split(items, &cb, nb.bounds.bounds().surface_area(), axes);
    let axis = split.axis;
    if split.cost >= n as f32 && n <= MAX_LEAF {
        return None;
    }
    let scale = BINS as f32 / extent[axis];
    let lo = cb.lo[axis];
    // `bin(c) <= split.bin`, with bin(c) = min(floor((c - lo) * scale), BINS - 1) as in the
    // binning, and split.bin < BINS - 1: a float comparison (NaN goes left, as in bin 0)
    let next = (split.bin + 1) as f32;
    let (mid, lc, rc) = partition(items, |c| {
        let x = (c[axis] - lo) * scale;
        x < next || x.is_nan()
    });
    if mid == 0 || mid == n {
        return median(items, axis);
    }
    Some((
        mid,
        NodeBounds { bounds: split.left, centroids: lc },
        NodeBounds { bounds: split.right, centroids: rc },
    ))
}

/// Which axes a node's split considers.
#[derive(Clone, Copy)]
enum AxisChoice {
    All,
    Longest,
}

struct Split {
    axis: usize,
    /// The last bin on the left.
    bin: usize,
    cost: f32,
    left: Aabb,
    right: Aabb,
}

/// The split with the lowest SAH cost over the axes chosen (those with a non-zero centroid
/// extent), binning every item once for all of them. The cost is in units of primitive
/// intersections.
fn best_binned_split(items: &[Item], cb: &Aabb, parent_area: f32, axes: AxisChoice) -> Split {
    let extent = cb.hi - cb.lo;
    let scale =
        Vec3A::select(extent.cmpgt(Vec3A::ZERO), Vec3A::splat(BINS as f32) / extent, Vec3A::ZERO);
    let mut counts = [[0u32; BINS]; 3];
    let mut boxes = [[Aabb::EMPTY; BINS]; 3];
    let last = UVec3::splat(BINS as u32 - 1);
    let bins_of = |it: &Item| ((it.centroid() - cb.lo) * scale).as_uvec3().min(last);
    let mut add = |axis: usize, k: u32, b: Aabb| {
        let k = k as usize;
        counts[axis][k] += 1;
        boxes[axis][k] = boxes[axis][k].union(b);
    };
    // one loop for each choice, so that the axes are constants in it
    let axes = match axes {
        AxisChoice::All => {
            for it in items {
                let (bin, b) = (bins_of(it), it.aabb());
                add(0, bin.x, b);
                add(1, bin.y, b);
                add(2, bin.z, b);
            }
            0..3
        }
        AxisChoice::Longest => {
            let a = cb.bounds().max_extent();
            for it in items {
                add(a, bins_of(it)[a], it.aabb());
            }
            a..a + 1
        }
    };
    let mut best =
        Split { axis: 0, bin: 0, cost: f32::INFINITY, left: Aabb::EMPTY, right: Aabb::EMPTY };
    let inv_area = 1.0 / parent_area.max(f32::MIN_POSITIVE);
    for axis in axes {
        if extent[axis] <= 0.0 {
            continue;
        }
        let (counts, boxes) = (&counts[axis], &boxes[axis]);
        // the non-empty bins in order: only the boundaries after them are candidates (past an
        // empty bin nothing changes), so small nodes sweep a few bins rather than all
        let mut full = [0usize; BINS];
        let mut m = 0;
        for (b, &c) in counts.iter().enumerate() {
            full[m] = b;
            m += (c > 0) as usize;
        }
        // sweep from the right, keeping the cost (half area times count) right of each of them
        let mut right_cost = [0.0f32; BINS];
        let (mut acc, mut acc_n) = (Aabb::EMPTY, 0);
        for j in (1..m).rev() {
            acc = acc.union(boxes[full[j]]);
            acc_n += counts[full[j]];
            right_cost[j] = acc.half_area() * acc_n as f32;
        }
        let (mut acc, mut acc_n) = (Aabb::EMPTY, 0);
        for j in 0..m.saturating_sub(1) {
            let b = full[j];
            acc = acc.union(boxes[b]);
            acc_n += counts[b];
            let cost = TRAVERSAL_COST
                + 2.0 * (acc.half_area() * acc_n as f32 + right_cost[j + 1]) * inv_area;
            if cost < best.cost {
                best.axis = axis;
                best.bin = b;
                best.cost = cost;
            }
        }
    }
    // the boxes of the two sides of the best split (unions are exact, so in any order)
    if best.cost < f32::INFINITY {
        let bins = &boxes[best.axis];
        best.left = bins[..=best.bin].iter().fold(Aabb::EMPTY, |a, &b| a.union(b));
        best.right = bins[best.bin + 1..].iter().fold(Aabb::EMPTY, |a, &b| a.union(b));
    }
    best
}

/// Moves the items whose centroid `left` accepts to the front; returns how many there are and
/// the centroid bounds of both parts.
fn partition(items: &mut [Item], left: impl Fn(Vec3A) -> bool) -> (usize, Aabb, Aabb) {
    let (mut lc, mut rc) = (Aabb::EMPTY, Aabb::EMPTY);
    let mut i = 0;
    for j in 0..items.len() {
        let c = items[j].centroid();
        if left(c) {
            lc = lc.grow(c);
            items.swap(i, j);
            i += 1;
        } else {
            rc = rc.grow(c);
        }
    }
    (i, lc, rc)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Ray;
    use crate::shape::testutil::{dir, vec3};
    use crate::shape::{RayQuery, Shape, Sphere, Triangle};
    use proptest::prelude::*;

    fn brute_force(shapes: &[Shape], q: &RayQuery) -> Option<f32> {
        shapes
            .iter()
            .filter_map(|s| s.intersect(q, f32::INFINITY).map(|h| h.0))
            .min_by(f32::total_cmp)
    }

    /// Up to `max - 1` small spheres and triangles in a box of side 20 (the quick build's tests
    /// use it too).
    pub(super) fn shapes_strategy(max: usize) -> impl Strategy<Value = Vec<Shape>> {
        prop::collection::vec(
            prop_oneof![
                (vec3(10.0), 0.05f32..2.0)
                    .prop_map(|(c, r)| Shape::Sphere(Sphere { center: c, radius: r })),
                (vec3(10.0), vec3(1.5), vec3(1.5)).prop_map(|(a, b, c)| Shape::Triangle(
                    Triangle { p: [a, a + b, a + c], mesh: u32::MAX, index: 0 }
                )),
            ],
            1..max,
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(128))]
        #[test]
        fn bvh_closest_hit_equals_brute_force_and_occluded_agrees(
            shapes in shapes_strategy(200), o in vec3(15.0), d in dir(),
        ) {
            let bounds: Vec<_> = shapes.iter().map(|s| s.bounds().unwrap()).collect();
            let (bvh, order) = Bvh::build(&bounds);
            let ordered: Vec<Shape> = order.iter().map(|&i| shapes[i as usize].clone()).collect();
            let ordered_bounds: Vec<_> = ordered.iter().map(|s| s.bounds().unwrap()).collect();
            prop_assert_eq!(bvh.validate(&ordered_bounds), Ok(()));
            let q = RayQuery::new(Ray::new(o, d));
            let got = bvh.closest(q.ray.origin, q.inv_dir, f32::INFINITY, |i, t_max| {
                ordered[i as usize].intersect(&q, t_max).map(|h| (h.0, i))
            });
            let want = brute_force(&shapes, &q);
            prop_assert_eq!(got.map(|g| g.0), want);
            let blocked = bvh.any(q.ray.origin, q.inv_dir, f32::INFINITY, |i, t_max| {
                ordered[i as usize].intersect(&q, t_max).is_some()
            });
            prop_assert_eq!(blocked, want.is_some());
        }
    }

    /// A closed UV sphere of triangles around the origin.
    fn tessellated_sphere(n: usize) -> (Vec<Shape>, Vec<Vec3>) {
        let mut verts = Vec::new();
        for i in 0..=n {
            let theta = std::f32::consts::PI * i as f32 / n as f32;
            for j in 0..2 * n {
                let phi = std::f32::consts::PI * j as f32 / n as f32;
                verts.push(Vec3::new(
                    theta.sin() * phi.cos(),
                    theta.cos(),
                    theta.sin() * phi.sin(),
                ));
            }
        }
        let at = |i: usize, j: usize| verts[i * 2 * n + j % (2 * n)];
        let mut tris = Vec::new();
        for i in 0..n {
            for j in 0..2 * n {
                let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
                for p in [[a, b, c], [a, c, d]] {
                    if (p[1] - p[0]).cross(p[2] - p[0]).length() > 0.0 {
                        tris.push(Shape::Triangle(Triangle { p, mesh: u32::MAX, index: 0 }));
                    }
                }
            }
        }
        (tris, verts)
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]
        #[test]
        fn rays_from_inside_a_closed_tessellated_sphere_always_hit(
            o in vec3(0.5), d in dir(), vertex in 0usize..10_000, aim_at_vertex in any::<bool>(),
        ) {
            let (tris, verts) = tessellated_sphere(12);
            let bounds: Vec<_> = tris.iter().map(|s| s.bounds().unwrap()).collect();
            let (bvh, order) = Bvh::build(&bounds);
            let ordered: Vec<Shape> = order.iter().map(|&i| tris[i as usize].clone()).collect();
            let dir = if aim_at_vertex { (verts[vertex % verts.len()] - o).normalize() } else { d };
            let q = RayQuery::new(Ray::new(o, dir));
            let hit = bvh.closest(q.ray.origin, q.inv_dir, f32::INFINITY, |i, t_max| {
                ordered[i as usize].intersect(&q, t_max).map(|h| (h.0, i))
            });
            let brute = tris.iter().any(|t| t.intersect(&q, f32::INFINITY).is_some());
            prop_assert!(brute, "brute force: ray from {o:?} along {dir:?} escaped");
            prop_assert!(hit.is_some(), "ray from {o:?} along {dir:?} escaped");
        }
    }

    #[test]
    fn many_identical_boxes_still_build_a_shallow_valid_tree() {
        let b = Bounds3::new(Vec3::ZERO, Vec3::ONE);
        let bounds = vec![b; 10_000];
        let (bvh, order) = Bvh::build(&bounds);
        let ordered: Vec<_> = order.iter().map(|&i| bounds[i as usize]).collect();
        bvh.validate(&ordered).unwrap();
    }

    #[cfg(feature = "parallel")]
    #[test]
    fn the_parallel_build_makes_the_serial_build_s_tree() {
        // boxes on a jittered grid, many more than the threshold of a parallel split
        let n = 40 * PARALLEL_THRESHOLD;
        let mut rng = crate::sampler::Rng::new(3, 0, 0);
        let items: Vec<Item> = (0..n)
            .map(|i| {
                let c = Vec3::new((i % 200) as f32, (i / 200 % 200) as f32, (i / 40_000) as f32)
                    + Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32());
                let r = 0.1 + rng.next_f32();
                Item::new(Bounds3::new(c - Vec3::splat(r), c + Vec3::splat(r)), i as u32)
            })
            .collect();
        let nb = NodeBounds::of(&items);
        let (mut serial_items, mut parallel_items) = (items.clone(), items);
        let mut serial = Vec::new();
        build_node(&mut serial_items, nb, 0, 0, &mut serial);
        let mut parallel = Vec::new();
        let top = build_top(&mut parallel_items, nb, 0, 0);
        assert!(matches!(top, Part::Split(..)), "the build went parallel");
        top.flatten_into(&mut parallel);
        assert_eq!(parallel, serial);
        let order = |items: &[Item]| items.iter().map(Item::index).collect::<Vec<_>>();
        assert_eq!(order(&parallel_items), order(&serial_items));
    }

    #[test]
    fn empty_hierarchy_has_no_hits() {
        let (bvh, order) = Bvh::build(&[]);
        assert!(order.is_empty());
        assert!(bvh.closest::<()>(Vec3::ZERO, Vec3::ONE, 1.0, |_, _| None).is_none());
        assert!(!bvh.any(Vec3::ZERO, Vec3::ONE, 1.0, |_, _| true));
        bvh.validate(&[]).unwrap();
    }
}

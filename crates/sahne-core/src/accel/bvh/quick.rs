//! A quick build of the same hierarchy: primitives sorted along a Morton curve of their centroids
//! and split where their codes first differ (a linear BVH, Lauterbach et al., "Fast BVH
//! Construction on GPUs", Eurographics 2009). It takes a fraction of the binned-SAH build's time
//! and traces somewhat slower, which suits a scene that is rendered once at a low resolution
//! (the web viewer's first preview). Queries find the same closest hits either way.

use glam::Vec3;

use super::super::wide;
use super::{BinaryTree, Bvh, Node};
use crate::math::Bounds3;

/// Leaves hold at most this many primitives (those with equal codes split at the middle).
const LEAF: usize = 4;
/// Bits of a centroid's code per axis.
const BITS: u32 = 10;

/// `x` in 0..1024 with two zero bits after each of its ten bits.
fn spread(x: u32) -> u32 {
    let mut x = x & 0x3ff;
    x = (x | (x << 16)) & 0x0300_00ff;
    x = (x | (x << 8)) & 0x0300_f00f;
    x = (x | (x << 4)) & 0x030c_30c3;
    (x | (x << 2)) & 0x0924_9249
}

/// The 30-bit Morton code of `p` in the box `lo .. lo + 1 / scale`.
fn morton(p: Vec3, lo: Vec3, scale: Vec3) -> u32 {
    let max = ((1 << BITS) - 1) as f32;
    // NaN becomes 0 in the cast
    let q = ((p - lo) * scale * max).clamp(Vec3::ZERO, Vec3::splat(max));
    (spread(q.x as u32) << 2) | (spread(q.y as u32) << 1) | spread(q.z as u32)
}

impl Bvh {
    /// As [`Bvh::build_with`], built the quick way (a linear BVH on Morton codes): a few times
    /// faster to build, somewhat slower to trace, with the same answers to every query.
    ///
    /// # Panics
    /// When `count` does not fit in a `u32`.
    pub fn build_quick_with(count: usize, bounds: impl Fn(usize) -> Bounds3) -> (Bvh, Vec<u32>) {
        assert!(count < u32::MAX as usize, "a BVH holds fewer than 2^32 primitives");
        let boxes: Vec<Bounds3> = (0..count).map(&bounds).collect();
        let centroids = boxes.iter().fold(Bounds3::EMPTY, |b, x| {
            let c = x.centroid();
            Bounds3 { min: b.min.min(c), max: b.max.max(c) }
        });
        let extent = centroids.max - centroids.min;
        let scale = Vec3::select(extent.cmpgt(Vec3::ZERO), extent.recip(), Vec3::ZERO);
        let mut keyed: Vec<(u32, u32)> = boxes
            .iter()
            .enumerate()
            .map(|(i, b)| (morton(b.centroid(), centroids.min, scale), i as u32))
            .collect();
        keyed.sort_unstable();
        let codes: Vec<u32> = keyed.iter().map(|k| k.0).collect();
        let order: Vec<u32> = keyed.into_iter().map(|k| k.1).collect();
        let mut nodes = Vec::with_capacity(2 * count / LEAF + 1);
        if count > 0 {
            build(&codes, &order, &boxes, 0, count, &mut nodes);
        }
        let nodes = wide::collapse(&BinaryTree(&nodes), nodes.len());
        (Bvh { nodes }, order)
    }
}

/// Appends the subtree over sorted positions `lo..hi` (depth first) and returns its box.
fn build(
    codes: &[u32],
    order: &[u32],
    boxes: &[Bounds3],
    lo: usize,
    hi: usize,
    out: &mut Vec<Node>,
) -> Bounds3 {
    let me = out.len();
    let node = |b: Bounds3, offset: usize, count: usize| Node {
        min: b.min,
        offset: offset as u32,
        max: b.max,
        count: count as u32,
    };
    if hi - lo <= LEAF {
        let b = order[lo..hi].iter().fold(Bounds3::EMPTY, |b, &i| b.union(boxes[i as usize]));
        out.push(node(b, lo, hi - lo));
        return b;
    }
    out.push(node(Bounds3::EMPTY, 0, 0));
    let (first, last) = (codes[lo], codes[hi - 1]);
    let mid = if first == last {
        (lo + hi) / 2
    } else {
        // the first position whose code has the highest bit in which the range's codes differ
        let bit = 31 - (first ^ last).leading_zeros();
        let prefix = last >> bit;
        lo + codes[lo..hi].partition_point(|&c| c >> bit < prefix)
    };
    let left = build(codes, order, boxes, lo, mid, out);
    let second = out.len();
    let right = build(codes, order, boxes, mid, hi, out);
    let b = left.union(right);
    // an inner node, its second child `offset` nodes on (the binned build's layout)
    out[me] = node(b, second - me, 0);
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Ray;
    use crate::shape::testutil::{dir, vec3};
    use crate::shape::{RayQuery, Shape};
    use proptest::prelude::*;

    #[test]
    fn codes_interleave_the_axes_bits() {
        assert_eq!(spread(0b11), 0b1001);
        assert_eq!(spread(0x3ff), 0x0924_9249);
        let (lo, s) = (Vec3::ZERO, Vec3::ONE);
        assert_eq!(morton(Vec3::ZERO, lo, s), 0);
        assert_eq!(morton(Vec3::ONE, lo, s), (1 << 30) - 1);
        // x is the highest bit of each triple
        assert_eq!(morton(Vec3::new(1.0, 0.0, 0.0), lo, s), 0x2492_4924);
        assert_eq!(morton(Vec3::new(f32::NAN, 2.0, -1.0), lo, s), 0x1249_2492);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(128))]
        #[test]
        fn quick_hierarchy_finds_the_binned_ones_closest_hits(
            shapes in super::super::tests::shapes_strategy(300),
            o in vec3(15.0), d in dir(),
        ) {
            let bounds: Vec<_> = shapes.iter().map(|s| s.bounds().unwrap()).collect();
            let q = RayQuery::new(Ray::new(o, d));
            let mut answers = Vec::new();
            for quick in [false, true] {
                let (bvh, order) = if quick {
                    Bvh::build_quick_with(bounds.len(), |i| bounds[i])
                } else {
                    Bvh::build(&bounds)
                };
                let ordered: Vec<Shape> = order.iter().map(|&i| shapes[i as usize].clone()).collect();
                let ordered_bounds: Vec<_> = ordered.iter().map(|s| s.bounds().unwrap()).collect();
                prop_assert_eq!(bvh.validate(&ordered_bounds), Ok(()));
                let mut sorted = order.clone();
                sorted.sort_unstable();
                prop_assert!(sorted.iter().enumerate().all(|(i, &k)| k == i as u32));
                let hit = bvh.closest(q.ray.origin, q.inv_dir, f32::INFINITY, |i, t_max| {
                    ordered[i as usize].intersect(&q, t_max).map(|h| (h.0, order[i as usize]))
                });
                let blocked = bvh.any(q.ray.origin, q.inv_dir, f32::INFINITY, |i, t_max| {
                    ordered[i as usize].intersect(&q, t_max).is_some()
                });
                answers.push((hit.map(|h| h.0), blocked));
            }
            prop_assert_eq!(answers[0], answers[1]);
        }
    }

    #[test]
    fn equal_centroids_and_an_empty_list_build_valid_trees() {
        let b = Bounds3::new(Vec3::ZERO, Vec3::ONE);
        let bounds = vec![b; 10_000];
        let (bvh, order) = Bvh::build_quick_with(bounds.len(), |i| bounds[i]);
        let ordered: Vec<_> = order.iter().map(|&i| bounds[i as usize]).collect();
        bvh.validate(&ordered).unwrap();
        let (bvh, order) = Bvh::build_quick_with(0, |_| b);
        assert!(order.is_empty() && bvh.node_count() == 0);
        assert!(!bvh.any(Vec3::ZERO, Vec3::ONE, 1.0, |_, _| true));
    }
}

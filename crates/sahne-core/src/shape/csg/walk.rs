//! The walk along a ray through a [`Csg`]: every leaf's crossings, in ascending `t`, each
//! group of equal `t` classified by the tree.
//!
//! At a group of crossings every node has a value before and after it (inside or not) and may
//! show a surface, bottom up:
//! - a leaf shows when its state changed (and it is not clip-only);
//! - a union shows whenever a child shows (it keeps the surfaces inside other children);
//! - any other operation shows a child's surface when the operation's own value changed with
//!   it, or, for a child that shows without changing (a union's inner surface below), when the
//!   operation depends on that child given the others (an intersection: the others all
//!   inside; a merge: all outside; a difference: the first inside and the rest outside, or the
//!   rest outside for the first).
//!
//! For one crossing at a time this is POV-Ray's rule (a child's hit is kept when it lies inside
//! every other operand of an intersection, and so on); for coincident crossings (two boxes that
//! share a face) the value change keeps the shared face out of a merge and in an intersection.

use glam::Vec2;

use super::{Csg, CsgOp, Node};
use crate::geometry::Ray;
use crate::shape::MAX_LINE_ROOTS;

/// A leaf's crossing with the ray.
#[derive(Clone, Copy, Debug, Default)]
struct Event {
    t: f32,
    leaf: u32,
}

/// What a node is at a group of crossings.
#[derive(Clone, Copy, Debug, Default)]
struct Value {
    before: bool,
    after: bool,
    /// The leaf whose surface the node shows, or `u32::MAX`.
    show: u32,
}

const NONE: u32 = u32::MAX;

/// Trees up to this many leaves (and twice as many nodes) walk in stack buffers; larger ones
/// allocate once per ray.
const STACK_LEAVES: usize = 16;

/// The crossings the stack buffer holds: four per leaf, as quadrics and tori give; a line that
/// crosses more (a lathe, a glyph) walks again in a buffer of [`MAX_LINE_ROOTS`] per leaf.
const STACK_EVENTS: usize = 4 * STACK_LEAVES;

/// The scratch space of one walk.
struct Scratch<'a> {
    events: &'a mut [Event],
    /// Per leaf: inside after the crossings passed so far.
    inside: &'a mut [bool],
    /// Per leaf: its state changed at the current group.
    flipped: &'a mut [bool],
    values: &'a mut [Value],
}

impl Csg {
    /// The closest surface of the result in `(0, t_max)`: its `t`, and in `uv.x` the index of
    /// the leaf it lies on (read back by [`Csg::interaction`] and [`Csg::leaf_material`]).
    // kept out of line: the walk must not weigh on the inlined tests of ordinary shapes
    #[inline(never)]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<(f32, Vec2)> {
        let mut hit = None;
        self.walk(ray, t_max, |t, leaf| {
            hit = Some((t, Vec2::new(leaf as f32, 0.0)));
            true
        });
        hit
    }

    /// How many times the segment `(0, t_max)` crosses the result's surface (clip-only
    /// surfaces are not surfaces), for the shadow term's k_t factors.
    // kept out of line: the walk must not weigh on the inlined tests of ordinary shapes
    #[inline(never)]
    pub fn crossings(&self, ray: &Ray, t_max: f32) -> u32 {
        let mut n = 0;
        self.walk(ray, t_max, |_, _| {
            n += 1;
            false
        });
        n
    }

    /// Calls `f` with the material of the leaf at each crossing of the result's surface in
    /// `(0, t_max)`, nearest first, until it returns true.
    // kept out of line: the walk must not weigh on the inlined tests of ordinary shapes
    #[inline(never)]
    pub fn for_each_crossing(&self, ray: &Ray, t_max: f32, mut f: impl FnMut(u32) -> bool) {
        self.walk(ray, t_max, |_, leaf| f(self.leaves[leaf as usize].material));
    }

    /// Visits the surfaces of the result in `(0, t_max)` in ascending `t` as `(t, leaf)` until
    /// `visit` returns true.
    fn walk(&self, ray: &Ray, t_max: f32, mut visit: impl FnMut(f32, u32) -> bool) {
        let (n, m) = (self.leaves.len(), self.nodes.len());
        if n <= STACK_LEAVES && m <= 2 * STACK_LEAVES {
            let mut events = [Event::default(); STACK_EVENTS];
            let mut inside = [false; STACK_LEAVES];
            let mut flipped = [false; STACK_LEAVES];
            let mut values = [Value::default(); 2 * STACK_LEAVES];
            let s = Scratch {
                events: &mut events,
                inside: &mut inside[..n],
                flipped: &mut flipped[..n],
                values: &mut values[..m],
            };
            if self.walk_in(ray, t_max, s, &mut visit) {
                return;
            }
        }
        {
            let mut events = vec![Event::default(); MAX_LINE_ROOTS * n];
            let (mut inside, mut flipped) = (vec![false; n], vec![false; n]);
            let mut values = vec![Value::default(); m];
            let s = Scratch {
                events: &mut events,
                inside: &mut inside,
                flipped: &mut flipped,
                values: &mut values,
            };
            // every leaf's crossings fit: the walk is done
            self.walk_in(ray, t_max, s, &mut visit);
        }
    }

    /// The walk in the scratch space `s`; false (nothing visited) when the crossings do not fit
    /// in its event buffer.
    fn walk_in(
        &self,
        ray: &Ray,
        t_max: f32,
        s: Scratch<'_>,
        visit: &mut impl FnMut(f32, u32) -> bool,
    ) -> bool {
        let mut count = 0;
        // the result has no surface outside its bounds: there, leaves that can isolate their
        // roots over a part of the line alone are asked for that part only
        let Some((lo, hi)) = self.window(ray, t_max) else { return true };
        for (i, leaf) in self.leaves.iter().enumerate() {
            let (mut inside, roots) = match leaf.shape.line_roots_within(ray, lo, hi) {
                Some(within) => within,
                None => {
                    let roots = leaf.shape.line_roots(ray).unwrap_or_default();
                    // a bounded solid is outside at t = -inf; an unbounded one is asked before
                    // its first crossing (or anywhere, if its surface never crosses the line)
                    let inside = leaf.unbounded && {
                        let t = roots.first().map_or(0.0, |&r| r - r.abs().max(1.0));
                        leaf.shape.contains(ray.at(t)).unwrap_or(false)
                    };
                    (inside, roots)
                }
            };
            for &t in roots.as_slice() {
                if t <= 0.0 {
                    inside = !inside;
                } else if t < t_max {
                    let Some(e) = s.events.get_mut(count) else {
                        // more crossings than the buffer holds, before anything was visited
                        return false;
                    };
                    *e = Event { t, leaf: i as u32 };
                    count += 1;
                }
            }
            s.inside[i] = inside;
        }
        let events = &mut s.events[..count];
        events.sort_unstable_by(|a, b| a.t.total_cmp(&b.t));
        let mut g = 0;
        while g < events.len() {
            let t = events[g].t;
            let mut end = g;
            while end < events.len() && events[end].t == t {
                let l = events[end].leaf as usize;
                s.inside[l] = !s.inside[l];
                s.flipped[l] = !s.flipped[l];
                end += 1;
            }
            let shown = self.classify(s.inside, s.flipped, s.values);
            for e in &events[g..end] {
                s.flipped[e.leaf as usize] = false;
            }
            if shown != NONE && visit(t, shown) {
                return true;
            }
            g = end;
        }
        true
    }

    /// The ray parameters `(lo, hi)` outside which the result shows no surface on the segment
    /// `(0, t_max)`: the segment's part inside the bounds, widened by a margin for rounding
    /// (infinite without bounds); `None` when the ray's line misses the bounds.
    fn window(&self, ray: &Ray, t_max: f32) -> Option<(f64, f64)> {
        let hi = t_max as f64;
        let Some(b) = self.bounds else { return Some((f64::NEG_INFINITY, hi)) };
        let (o, d) = (ray.origin.as_dvec3(), ray.dir.as_dvec3());
        let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
        for i in 0..3 {
            let (lo_i, hi_i) = (b.min[i] as f64, b.max[i] as f64);
            if d[i] == 0.0 {
                if o[i] < lo_i || o[i] > hi_i {
                    return None;
                }
                continue;
            }
            let (a, c) = ((lo_i - o[i]) / d[i], (hi_i - o[i]) / d[i]);
            t0 = t0.max(a.min(c));
            t1 = t1.min(a.max(c));
        }
        if t0.is_nan() || t1.is_nan() || t0 > t1 {
            return None;
        }
        let pad = 1e-4 * (t1 - t0) + 1e-6 * t0.abs().max(t1.abs()).max(1.0);
        let (lo, hi) = ((t0 - pad).max(0.0), (t1 + pad).min(hi));
        (lo < hi).then_some((lo, hi))
    }

    /// Evaluates every node at the current group of crossings; returns the leaf whose surface
    /// the root shows, or `NONE`.
    fn classify(&self, inside: &[bool], flipped: &[bool], values: &mut [Value]) -> u32 {
        for (i, node) in self.nodes.iter().enumerate() {
            values[i] = match *node {
                Node::Leaf(l) => {
                    let leaf = &self.leaves[l as usize];
                    let (after, f) = (inside[l as usize] ^ leaf.inverse, flipped[l as usize]);
                    let show = if f && !leaf.clip_only { l } else { NONE };
                    Value { before: after ^ f, after, show }
                }
                Node::Op { op, inverse, first, end } => {
                    let kids = &self.kids[first as usize..end as usize];
                    operation(op, inverse, kids, values)
                }
            };
        }
        values.last().map_or(NONE, |v| v.show)
    }
}

/// The value of `op` over the children's values picked by `side`.
fn value(op: CsgOp, kids: &[u32], values: &[Value], side: fn(&Value) -> bool) -> bool {
    op.combine(kids.iter().map(|&k| side(&values[k as usize])))
}

/// An operation node's [`Value`] from its children's (see the module doc).
fn operation(op: CsgOp, inverse: bool, kids: &[u32], values: &[Value]) -> Value {
    let before = value(op, kids, values, |v| v.before);
    let after = value(op, kids, values, |v| v.after);
    let changed = before != after;
    let mut show = NONE;
    for (j, &k) in kids.iter().enumerate() {
        let c = values[k as usize];
        if c.show == NONE {
            continue;
        }
        let shown = match op {
            CsgOp::Union => true,
            _ if c.before != c.after => changed,
            _ => depends_on(op, j, kids, values),
        };
        if shown {
            show = c.show;
            break;
        }
    }
    Value { before: before ^ inverse, after: after ^ inverse, show }
}

/// Whether `op`'s value follows child `j`'s, given the other children's values.
fn depends_on(op: CsgOp, j: usize, kids: &[u32], values: &[Value]) -> bool {
    let others = || kids.iter().enumerate().filter(move |&(i, _)| i != j);
    let after = |k: &u32| values[*k as usize].after;
    match op {
        CsgOp::Union => true,
        CsgOp::Intersection => others().all(|(_, k)| after(k)),
        CsgOp::Merge => others().all(|(_, k)| !after(k)),
        CsgOp::Difference if j == 0 => others().all(|(_, k)| !after(k)),
        CsgOp::Difference => after(&kids[0]) && others().all(|(i, k)| i == 0 || !after(k)),
    }
}

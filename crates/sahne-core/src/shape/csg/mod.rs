//! Constructive solid geometry: a tree of set operations (union, merge, intersection,
//! difference, and the complement `inverse` on any node or leaf) over closed shapes, each leaf
//! with its own material, as in POV-Ray's CSG objects ("POV-Ray 3.7 reference", section 2.4.4,
//! "Constructive Solid Geometry").
//!
//! A ray is classified against the solid by the method of Roth ("Ray casting for modeling
//! solids", Computer Graphics and Image Processing 18, 1982): every crossing of the ray's whole
//! line with every leaf is found ([`Shape::line_roots`]), so each leaf's inside state is known
//! from `t = -inf` on (outside for a bounded leaf); the crossings are then walked in ascending
//! `t`, and a crossing in `(0, t_max)` is a surface of the result where the tree says so (see
//! `walk.rs`). The result is one primitive in the BVH, bounded by the tree's bounds; its leaves
//! are not primitives of their own.

mod region;
mod walk;

#[cfg(test)]
mod tests;

use glam::{Vec2, Vec3};

use region::Region;

use super::{Mesh, Shape};
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Bounds3;

/// A set operation of a [`CsgTree`] node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CsgOp {
    /// Points inside any child; every child's whole surface is drawn, the parts inside other
    /// children too (POV-Ray's `union`).
    Union,
    /// Points inside any child, without the surfaces that lie inside other children (POV-Ray's
    /// `merge`).
    Merge,
    /// Points inside every child.
    Intersection,
    /// Points inside the first child and outside all the others.
    Difference,
}

impl CsgOp {
    /// Whether a point is inside the operation's result, from whether it is inside each
    /// operand, in order.
    fn combine(self, mut inside: impl Iterator<Item = bool>) -> bool {
        match self {
            CsgOp::Union | CsgOp::Merge => inside.any(|v| v),
            CsgOp::Intersection => inside.all(|v| v),
            CsgOp::Difference => inside.next().unwrap_or(false) && !inside.any(|v| v),
        }
    }
}

/// A leaf of a [`CsgTree`]: a closed shape (possibly [`super::Transformed`]) in world space.
#[derive(Clone, Debug, PartialEq)]
pub struct CsgLeaf {
    /// The solid, one for which [`Shape::is_closed`] holds.
    pub shape: Shape,
    /// Index into the scene's materials: what a hit on this leaf's surface shows.
    pub material: u32,
    /// The complement: the leaf's outside becomes its inside (its normals turn over).
    pub inverse: bool,
    /// The leaf bounds the solid but its surface is never drawn: where it cuts the solid the
    /// solid is open, and the rays go on to the surfaces behind (POV-Ray's `clipped_by`, made
    /// as an intersection with clip-only leaves).
    pub clip_only: bool,
}

/// A constructive solid geometry tree, as given to [`Csg::new`].
#[derive(Clone, Debug, PartialEq)]
pub enum CsgTree {
    /// A solid shape.
    Leaf(CsgLeaf),
    /// A set operation over children (at least one), possibly complemented.
    Node {
        /// The operation.
        op: CsgOp,
        /// The complement of the result.
        inverse: bool,
        /// The operands, in order (the first one is what a difference subtracts from).
        children: Vec<CsgTree>,
    },
}

/// Why a [`CsgTree`] cannot become a [`Csg`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CsgError {
    /// A leaf's shape encloses no volume (a disc, a triangle, a nested CSG).
    OpenLeaf,
    /// A node has no children.
    NoChildren,
}

impl std::fmt::Display for CsgError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            CsgError::OpenLeaf => "a CSG leaf must be a closed shape",
            CsgError::NoChildren => "a CSG operation needs at least one child",
        })
    }
}

impl std::error::Error for CsgError {}

/// A leaf as the walk reads it.
#[derive(Clone, Debug, PartialEq)]
struct Leaf {
    shape: Shape,
    material: u32,
    inverse: bool,
    clip_only: bool,
    /// The leaf's outward normal points into the result: an odd number of complements and
    /// subtracted positions lie on its path from the root.
    negated: bool,
    /// The leaf has no bounds (a plane), so its state at `t = -inf` must be asked.
    unbounded: bool,
}

/// A node of the flattened tree: a leaf or an operation over `kids[first..end]`.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Node {
    Leaf(u32),
    Op { op: CsgOp, inverse: bool, first: u32, end: u32 },
}

/// A constructive solid geometry shape: the tree of a [`CsgTree`], flattened with children
/// before their parents (the root last).
#[derive(Clone, Debug, PartialEq)]
pub struct Csg {
    leaves: Vec<Leaf>,
    nodes: Vec<Node>,
    kids: Vec<u32>,
    bounds: Option<Bounds3>,
}

impl Csg {
    /// Flattens `tree`, checking that every leaf is closed and every node has children.
    pub fn new(tree: CsgTree) -> Result<Csg, CsgError> {
        let mut csg = Csg { leaves: Vec::new(), nodes: Vec::new(), kids: Vec::new(), bounds: None };
        let (_, region) = csg.add(tree, false)?;
        // an empty solid holds nothing: a point keeps the BVH's arithmetic finite
        csg.bounds = region.bounds().map(|b| {
            if b.is_empty() {
                let p =
                    csg.leaves.iter().find_map(|l| l.shape.bounds()).map_or(Vec3::ZERO, |b| b.min);
                Bounds3 { min: p, max: p }
            } else {
                b
            }
        });
        Ok(csg)
    }

    /// Adds `tree` below its parent (`negated`: the parity of complements and subtracted
    /// positions above it); returns its node index and a convex region holding its solid.
    fn add(&mut self, tree: CsgTree, negated: bool) -> Result<(u32, Region), CsgError> {
        let (node, region) = match tree {
            CsgTree::Leaf(l) => {
                if !l.shape.is_closed() {
                    return Err(CsgError::OpenLeaf);
                }
                let bounds = l.shape.bounds();
                let region = Region::of_leaf(&l.shape, l.inverse);
                self.leaves.push(Leaf {
                    negated: negated ^ l.inverse,
                    unbounded: bounds.is_none(),
                    shape: l.shape,
                    material: l.material,
                    inverse: l.inverse,
                    clip_only: l.clip_only,
                });
                (Node::Leaf(self.leaves.len() as u32 - 1), region)
            }
            CsgTree::Node { op, inverse, children } => {
                if children.is_empty() {
                    return Err(CsgError::NoChildren);
                }
                let mut ids = Vec::with_capacity(children.len());
                let mut all = Vec::with_capacity(children.len());
                for (i, c) in children.into_iter().enumerate() {
                    let subtracted = op == CsgOp::Difference && i > 0;
                    let (id, b) = self.add(c, negated ^ inverse ^ subtracted)?;
                    ids.push(id);
                    all.push(b);
                }
                let first = self.kids.len() as u32;
                self.kids.extend(ids);
                let end = self.kids.len() as u32;
                let r = if inverse { Region::all() } else { op_region(op, all) };
                (Node::Op { op, inverse, first, end }, r)
            }
        };
        self.nodes.push(node);
        Ok((self.nodes.len() as u32 - 1, region))
    }

    /// World-space bounds: a union's or merge's is the union of its children's, an
    /// intersection's their overlap, a difference's its first child's; `None` when unbounded
    /// (an unbounded child of a union, a complement outside an intersection).
    pub fn bounds(&self) -> Option<Bounds3> {
        self.bounds
    }

    /// The number of leaves.
    pub fn leaf_count(&self) -> usize {
        self.leaves.len()
    }

    /// Whether the point `p` lies inside the result (the tree's value at `p`, clips bounding
    /// it as the operands of their intersection).
    pub fn contains(&self, p: Vec3) -> bool {
        let mut values = Vec::with_capacity(self.nodes.len());
        for node in &self.nodes {
            let v = match *node {
                Node::Leaf(l) => {
                    let leaf = &self.leaves[l as usize];
                    leaf.shape.contains(p).unwrap_or(false) ^ leaf.inverse
                }
                Node::Op { op, inverse, first, end } => {
                    let kids = &self.kids[first as usize..end as usize];
                    op.combine(kids.iter().map(|&k| values[k as usize])) ^ inverse
                }
            };
            values.push(v);
        }
        values.last().copied().unwrap_or(false)
    }

    /// The material of the leaf a hit found by [`Csg::intersect`] lies on (its `uv`).
    #[inline]
    pub fn leaf_material(&self, uv: Vec2) -> Option<u32> {
        self.leaves.get(uv.x as usize).map(|l| l.material)
    }

    /// The surface interaction at a hit found by [`Csg::intersect`] (`uv.x` names the leaf):
    /// the leaf's, with the normals turned over where the leaf is subtracted or complemented,
    /// so that they point out of the result.
    pub fn interaction(
        &self,
        ray: &Ray,
        t: f32,
        uv: Vec2,
        meshes: &[Mesh],
        want_uv: bool,
    ) -> SurfaceInteraction {
        debug_assert!((uv.x as usize) < self.leaves.len(), "a CSG hit names its leaf");
        let Some(leaf) = self.leaves.get(uv.x as usize).or(self.leaves.first()) else {
            unreachable!("a CSG has at least one leaf")
        };
        let si = leaf.shape.interaction(ray, t, Vec2::ZERO, meshes, want_uv);
        if !leaf.negated {
            return si;
        }
        // the bitangent is sign * (ns x dpdu): with ns turned over, the sign keeps its direction
        SurfaceInteraction {
            ng: -si.ng,
            ns: -si.ns,
            front_face: !si.front_face,
            bitangent_sign: -si.bitangent_sign,
            dnduv: si.dnduv.map(|d| -d),
            ..si
        }
    }
}

/// The region of an operation over its children's regions `r` (see `region.rs`).
fn op_region(op: CsgOp, r: Vec<Region>) -> Region {
    match op {
        CsgOp::Union | CsgOp::Merge => {
            let boxes =
                r.iter().try_fold(Bounds3::EMPTY, |acc, c| c.bounds().map(|c| acc.union(c)));
            boxes.map_or_else(Region::all, Region::of_box)
        }
        CsgOp::Difference => r.into_iter().next().unwrap_or_default(),
        CsgOp::Intersection => r.into_iter().fold(Region::all(), Region::meet),
    }
}

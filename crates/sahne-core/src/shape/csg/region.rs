//! The bounds of a CSG tree whose leaves are unbounded: each subtree is enclosed in a convex
//! region, an intersection of half-spaces, and the box of the root's region is its bounds.
//!
//! A plane is its half-space; a quadric without cross terms whose squared terms are all
//! non-negative (an infinite cylinder `x^2 + y^2 < r^2`, an elliptic one, a slab `x^2 < r^2`)
//! is confined to a slab along each squared axis, mapped to world space through its transform;
//! a bounded leaf is its box. An intersection's region is the meet of its children's, a
//! difference's its first child's, a union's the box of its children's boxes when all are
//! bounded. The box of a region is found by enumerating the vertices of the polytope (every
//! three planes' common point that satisfies all the half-spaces; "Computational Geometry",
//! de Berg et al., 3rd ed., section 11 on convex polytopes), inside a far box that tells an
//! unbounded region (a vertex on the far box) from a bounded one. So POV-Ray's quartics clipped
//! by a cylinder and two planes (`shapesq.inc`'s helix) become finite primitives of the BVH.

use glam::DVec3;

use crate::math::Bounds3;
use crate::shape::{poly_exponents, Plane, PolySurface, Shape};

/// A half-space `n . p <= d`, in world space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct HalfSpace {
    n: DVec3,
    d: f64,
}

/// A convex region holding a subtree's solid: the meet of its half-spaces (none: all space).
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Region {
    planes: Vec<HalfSpace>,
}

/// Past this distance from the origin a region counts as unbounded (the far box's half-size);
/// f32 scenes have nothing there.
const FAR: f64 = 1e12;

/// The general (not axis-aligned) half-spaces kept of a region: each three of them are tried
/// as a vertex, so their count is kept small (dropping some only loosens the bounds).
const MAX_GENERAL: usize = 24;

impl Region {
    /// All space: no constraint.
    pub fn all() -> Region {
        Region::default()
    }

    /// The six half-spaces of a box.
    pub fn of_box(b: Bounds3) -> Region {
        let mut planes = Vec::with_capacity(6);
        for i in 0..3 {
            let e = DVec3::AXES[i];
            planes.push(HalfSpace { n: e, d: b.max[i] as f64 });
            planes.push(HalfSpace { n: -e, d: -(b.min[i] as f64) });
        }
        Region { planes }
    }

    /// The region of a leaf's solid (`inverse`: its complement).
    pub fn of_leaf(shape: &Shape, inverse: bool) -> Region {
        if let Some(b) = shape.bounds() {
            return if inverse { Region::all() } else { Region::of_box(b) };
        }
        match shape {
            Shape::Plane(p) => Region { planes: vec![plane_half_space(p, inverse)] },
            Shape::Poly(p) if !inverse => quadric_slabs(p, &Identity),
            Shape::Transformed(t) if !inverse => match &t.shape {
                Shape::Poly(p) => quadric_slabs(p, &t.object_from_world),
                _ => Region::all(),
            },
            _ => Region::all(),
        }
    }

    /// The meet of two regions.
    pub fn meet(mut self, o: Region) -> Region {
        self.planes.extend(o.planes);
        self
    }

    /// The smallest box holding the region; `None` when it is unbounded. An empty region gives
    /// an empty box.
    pub fn bounds(&self) -> Option<Bounds3> {
        let (planes, general) = self.reduced();
        let mut lo = DVec3::splat(f64::INFINITY);
        let mut hi = DVec3::splat(f64::NEG_INFINITY);
        let n = planes.len();
        for i in 0..n {
            for j in i + 1..n {
                for k in j + 1..n {
                    let Some(v) = vertex(planes[i], planes[j], planes[k]) else { continue };
                    if planes.iter().all(|h| satisfies(h, v)) {
                        lo = lo.min(v);
                        hi = hi.max(v);
                    }
                }
            }
        }
        if lo.cmpgt(hi).any() {
            return Some(Bounds3::EMPTY);
        }
        if lo.min_element() <= -0.5 * FAR || hi.max_element() >= 0.5 * FAR {
            return None;
        }
        // a box's own faces come back exactly; the other vertices are exact to f64 rounding
        // and the leaves' roots are f32: a margin keeps a crossing on a face inside the box
        let pad = if general {
            1e-5 * (hi - lo).max_element().max(lo.abs().max(hi.abs()).max_element()) + 1e-6
        } else {
            0.0
        };
        Some(Bounds3::new((lo - pad).as_vec3(), (hi + pad).as_vec3()))
    }

    /// The half-spaces to enumerate: the tightest one per axis direction (a box), the far box
    /// where none is given, and at most [`MAX_GENERAL`] others (true when there are any).
    fn reduced(&self) -> (Vec<HalfSpace>, bool) {
        let mut axis = [FAR; 6];
        let mut general = Vec::new();
        for h in &self.planes {
            let len = h.n.length();
            if !(len > 0.0 && len.is_finite() && h.d.is_finite()) {
                continue;
            }
            let (n, d) = (h.n / len, h.d / len);
            match axis_of(n) {
                Some(a) => axis[a] = axis[a].min(d),
                None if general.len() < MAX_GENERAL => general.push(HalfSpace { n, d }),
                None => {}
            }
        }
        let mut out: Vec<HalfSpace> = (0..6)
            .map(|a| {
                let e = DVec3::AXES[a / 2];
                HalfSpace { n: if a % 2 == 0 { e } else { -e }, d: axis[a] }
            })
            .collect();
        let any = !general.is_empty();
        out.extend(general);
        (out, any)
    }
}

/// The index (0..6: +x, -x, +y, -y, +z, -z) of a unit normal along an axis.
fn axis_of(n: DVec3) -> Option<usize> {
    (0..3).find_map(|i| {
        let rest = n.length_squared() - n[i] * n[i];
        (rest == 0.0).then_some(2 * i + (n[i] < 0.0) as usize)
    })
}

/// Whether `v` lies in `h`, to a rounding margin relative to the numbers involved.
fn satisfies(h: &HalfSpace, v: DVec3) -> bool {
    h.n.dot(v) <= h.d + 1e-9 * (h.d.abs() + v.abs().max_element() + 1.0)
}

/// The common point of three planes `n . p = d` (Cramer's rule), if they meet in one point.
fn vertex(a: HalfSpace, b: HalfSpace, c: HalfSpace) -> Option<DVec3> {
    let bc = b.n.cross(c.n);
    let det = a.n.dot(bc);
    if det.abs() < 1e-12 {
        return None;
    }
    let v = (bc * a.d + c.n.cross(a.n) * b.d + a.n.cross(b.n) * c.d) / det;
    v.is_finite().then_some(v)
}

/// A plane's solid, `(p - point) . n <= 0`, or its complement.
fn plane_half_space(p: &Plane, inverse: bool) -> HalfSpace {
    let n = p.normal.as_dvec3();
    let d = n.dot(p.point.as_dvec3());
    if inverse {
        HalfSpace { n: -n, d: -d }
    } else {
        HalfSpace { n, d }
    }
}

/// An affine map from world to object space, as the rows of its linear part and its offset.
trait ObjectFromWorld {
    /// Row `i` of the linear part and the `i`-th offset: `object_i = row . world + offset`.
    fn row(&self, i: usize) -> (DVec3, f64);
}

struct Identity;

impl ObjectFromWorld for Identity {
    fn row(&self, i: usize) -> (DVec3, f64) {
        (DVec3::AXES[i], 0.0)
    }
}

impl ObjectFromWorld for crate::math::Transform {
    fn row(&self, i: usize) -> (DVec3, f64) {
        let r = self.linear.row(i).as_dvec3();
        (r, self.translation[i] as f64)
    }
}

/// The slabs a quadric without cross terms confines its solid to (see the module doc): with
/// `Q = sum a_i x_i^2 + b_i x_i + c`, `a_i >= 0`, and `b_i = 0` where `a_i = 0`, `Q < 0` gives
/// `a_i (x_i + b_i / 2 a_i)^2 < R = sum b_j^2 / 4 a_j - c` for each squared axis.
fn quadric_slabs(p: &PolySurface, m: &impl ObjectFromWorld) -> Region {
    if p.order() != 2 {
        return Region::all();
    }
    let (mut a, mut b, mut c) = ([0.0f64; 3], [0.0f64; 3], 0.0f64);
    for (e, &k) in poly_exponents(2).iter().zip(p.coefficients()) {
        let sum = e[0] + e[1] + e[2];
        let axis = e.iter().position(|&x| x > 0);
        match (sum, axis) {
            (0, _) => c = k,
            (1, Some(i)) => b[i] = k,
            (2, Some(i)) if e[i] == 2 => a[i] = k,
            // a cross term: the region is not read
            _ if k != 0.0 => return Region::all(),
            _ => {}
        }
    }
    if (0..3).any(|i| a[i] < 0.0 || (a[i] == 0.0 && b[i] != 0.0)) {
        return Region::all();
    }
    let r: f64 =
        (0..3).filter(|&i| a[i] > 0.0).map(|i| b[i] * b[i] / (4.0 * a[i])).sum::<f64>() - c;
    let mut planes = Vec::new();
    for i in (0..3).filter(|&i| a[i] > 0.0) {
        let half = (r.max(0.0) / a[i]).sqrt();
        let centre = -b[i] / (2.0 * a[i]);
        // centre - half <= row . p + offset <= centre + half
        let (row, off) = m.row(i);
        planes.push(HalfSpace { n: row, d: centre + half - off });
        planes.push(HalfSpace { n: -row, d: -(centre - half - off) });
    }
    Region { planes }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Transform;
    use crate::shape::Transformed;
    use glam::Vec3;

    fn cylinder_z() -> PolySurface {
        // x^2 + y^2 - 1
        let mut k = vec![0.0; 10];
        k[0] = 1.0;
        k[4] = 1.0;
        k[9] = -1.0;
        PolySurface::new(2, &k).unwrap()
    }

    fn plane(n: Vec3, d: f32) -> Shape {
        Shape::Plane(Plane { point: n * d, normal: n })
    }

    #[test]
    fn a_cylinder_between_two_planes_is_bounded_by_its_box() {
        let r = Region::of_leaf(&Shape::Poly(Box::new(cylinder_z())), false)
            .meet(Region::of_leaf(&plane(Vec3::Z, 1.5), false))
            .meet(Region::of_leaf(&plane(-Vec3::Z, 0.0), false));
        let b = r.bounds().unwrap();
        let want = Bounds3::new(Vec3::new(-1.0, -1.0, 0.0), Vec3::new(1.0, 1.0, 1.5));
        assert!((b.min - want.min).abs().max_element() < 1e-3, "{b:?}");
        assert!((b.max - want.max).abs().max_element() < 1e-3, "{b:?}");
        assert!(b.min.cmple(want.min).all() && b.max.cmpge(want.max).all(), "{b:?}");
    }

    #[test]
    fn a_cylinder_alone_or_one_plane_is_unbounded() {
        let cyl = Region::of_leaf(&Shape::Poly(Box::new(cylinder_z())), false);
        assert_eq!(cyl.bounds(), None);
        assert_eq!(cyl.meet(Region::of_leaf(&plane(Vec3::Z, 1.0), false)).bounds(), None);
        // a complemented cylinder confines nothing
        let inv = Region::of_leaf(&Shape::Poly(Box::new(cylinder_z())), true)
            .meet(Region::of_leaf(&plane(Vec3::Z, 1.0), false))
            .meet(Region::of_leaf(&plane(-Vec3::Z, 1.0), false));
        assert_eq!(inv.bounds(), None);
    }

    #[test]
    fn a_transformed_cylinder_clipped_by_planes_holds_its_points() {
        let xf = Transform::from_srt(
            Vec3::splat(2.0),
            Vec3::new(0.4, -0.3, 1.1),
            Vec3::new(1.0, -2.0, 3.0),
        )
        .unwrap();
        let cyl =
            Shape::Transformed(Box::new(Transformed::new(Shape::Poly(Box::new(cylinder_z())), xf)));
        let (p0, p1) = (
            Plane { point: xf.point(Vec3::ZERO), normal: -xf.normal(Vec3::Z).normalize() },
            Plane { point: xf.point(Vec3::Z), normal: xf.normal(Vec3::Z).normalize() },
        );
        let r = Region::of_leaf(&cyl, false)
            .meet(Region::of_leaf(&Shape::Plane(p0), false))
            .meet(Region::of_leaf(&Shape::Plane(p1), false));
        let b = r.bounds().unwrap();
        // the box is finite, of the solid's size, and holds every point of the solid
        assert!(b.diagonal().max_element() < 10.0, "{b:?}");
        let mut rng = crate::sampler::Rng::new(7, 1, 2);
        let mut inside = 0;
        for _ in 0..4000 {
            let v = rng.next_vec2();
            let w = rng.next_f32();
            let q = b.min - 2.0 + (b.diagonal() + 4.0) * Vec3::new(v.x, v.y, w);
            if cyl.contains(q) == Some(true) && p0.contains(q) && p1.contains(q) {
                inside += 1;
                assert!(b.min.cmple(q).all() && b.max.cmpge(q).all(), "{q} outside {b:?}");
            }
        }
        assert!(inside > 100, "{inside}");
    }

    #[test]
    fn disjoint_half_spaces_give_an_empty_box() {
        let r = Region::of_leaf(&plane(Vec3::X, -1.0), false)
            .meet(Region::of_leaf(&plane(-Vec3::X, -1.0), false))
            .meet(Region::of_box(Bounds3::new(Vec3::splat(-5.0), Vec3::splat(5.0))));
        assert!(r.bounds().unwrap().is_empty());
    }
}

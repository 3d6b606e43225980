use glam::Vec3;

/// `gamma(3) = 3 eps / (1 - 3 eps)`, the bound on the relative error of three float operations
/// (Higham; pbrt-v4 section 6.8).
/// Bound on the relative rounding error of three floating-point operations (gamma(3) of
/// "Physically Based Rendering", section 6.8.1).
pub const GAMMA_3: f32 = 3.0 * (f32::EPSILON * 0.5) / (1.0 - 3.0 * (f32::EPSILON * 0.5));

/// An axis-aligned box `[min, max]`; empty when any `min` component exceeds `max`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds3 {
    /// The lower corner.
    pub min: Vec3,
    /// The upper corner.
    pub max: Vec3,
}

impl Default for Bounds3 {
    fn default() -> Self {
        Bounds3::EMPTY
    }
}

impl Bounds3 {
    /// The empty box: the identity of [`Bounds3::union`].
    pub const EMPTY: Bounds3 =
        Bounds3 { min: Vec3::splat(f32::INFINITY), max: Vec3::splat(f32::NEG_INFINITY) };

    /// The box spanned by two corners, in any order.
    pub fn new(a: Vec3, b: Vec3) -> Self {
        Bounds3 { min: a.min(b), max: a.max(b) }
    }

    /// The smallest box holding every point.
    pub fn from_points(points: impl IntoIterator<Item = Vec3>) -> Self {
        points.into_iter().fold(Bounds3::EMPTY, Bounds3::grow)
    }

    /// True when the box holds no point.
    pub fn is_empty(&self) -> bool {
        self.min.cmpgt(self.max).any()
    }

    /// The box grown to hold `p`.
    pub fn grow(self, p: Vec3) -> Self {
        Bounds3 { min: self.min.min(p), max: self.max.max(p) }
    }

    /// The smallest box holding both.
    pub fn union(self, o: Bounds3) -> Self {
        Bounds3 { min: self.min.min(o.min), max: self.max.max(o.max) }
    }

    /// The centre point.
    pub fn centroid(&self) -> Vec3 {
        0.5 * (self.min + self.max)
    }

    /// `max - min`.
    pub fn diagonal(&self) -> Vec3 {
        self.max - self.min
    }

    /// The surface area, 0 for an empty box.
    pub fn surface_area(&self) -> f32 {
        if self.is_empty() {
            return 0.0;
        }
        let d = self.diagonal();
        2.0 * (d.x * d.y + d.y * d.z + d.z * d.x)
    }

    /// The axis (0, 1, 2) along which the box is longest.
    pub fn max_extent(&self) -> usize {
        let d = self.diagonal();
        if d.x > d.y && d.x > d.z {
            0
        } else if d.y > d.z {
            1
        } else {
            2
        }
    }

    /// True when `p` lies inside or on the box.
    pub fn contains(&self, p: Vec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }

    /// The eight corners.
    pub fn corners(&self) -> [Vec3; 8] {
        let (a, b) = (self.min, self.max);
        [
            Vec3::new(a.x, a.y, a.z),
            Vec3::new(b.x, a.y, a.z),
            Vec3::new(a.x, b.y, a.z),
            Vec3::new(b.x, b.y, a.z),
            Vec3::new(a.x, a.y, b.z),
            Vec3::new(b.x, a.y, b.z),
            Vec3::new(a.x, b.y, b.z),
            Vec3::new(b.x, b.y, b.z),
        ]
    }

    /// Slab test (Kay and Kajiya 1986): the parametric interval `[t0, t1]` where the ray
    /// `origin + t * dir` (with `inv_dir = 1 / dir`) is inside the box, clipped to `[0, t_max]`.
    #[inline]
    pub fn hit_interval(&self, origin: Vec3, inv_dir: Vec3, t_max: f32) -> Option<(f32, f32)> {
        let t_lo = (self.min - origin) * inv_dir;
        let t_hi = (self.max - origin) * inv_dir;
        // plain comparisons compile to single min/max instructions; a NaN (0 * inf, a ray in
        // the plane of a face) picks the other operand, which keeps the test conservative
        let near = |a: f32, b: f32| if a < b { a } else { b };
        let far = |a: f32, b: f32| if a > b { a } else { b };
        let t0 =
            far(far(near(t_lo.x, t_hi.x), near(t_lo.y, t_hi.y)), far(near(t_lo.z, t_hi.z), 0.0));
        // the exit grows by 2 gamma(3) so that a ray through a corner or an edge, where the two
        // parameters are equal in exact arithmetic, is not lost to rounding (Ize, "Robust BVH
        // Ray Traversal", JCGT 2(2), 2013)
        let t1 = near(near(far(t_lo.x, t_hi.x), far(t_lo.y, t_hi.y)), far(t_lo.z, t_hi.z))
            * (1.0 + 2.0 * GAMMA_3);
        let t1 = near(t1, t_max);
        (t0 <= t1).then_some((t0, t1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn union_with_empty_is_identity() {
        let b = Bounds3::new(Vec3::ZERO, Vec3::ONE);
        assert_eq!(b.union(Bounds3::EMPTY), b);
        assert!(Bounds3::EMPTY.is_empty());
        assert_eq!(Bounds3::EMPTY.surface_area(), 0.0);
    }

    #[test]
    fn slab_test_finds_entry_and_exit() {
        let b = Bounds3::new(Vec3::splat(-1.0), Vec3::splat(1.0));
        let o = Vec3::new(0.0, 0.0, 5.0);
        let d = Vec3::new(0.0, 0.0, -1.0);
        let (t0, t1) = b.hit_interval(o, d.recip(), f32::INFINITY).unwrap();
        assert!((t0 - 4.0).abs() < 1e-6 && (t1 - 6.0).abs() < 1e-5);
        assert!(b.hit_interval(o, d.recip(), 3.0).is_none());
        assert!(b.hit_interval(Vec3::new(3.0, 0.0, 5.0), d.recip(), 100.0).is_none());
    }
}

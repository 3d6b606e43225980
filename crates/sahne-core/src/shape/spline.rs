//! Planar curves of POV-Ray's four spline kinds, as segments of cubic polynomials in a
//! parameter `s` in [0, 1]: the profiles of [`super::Lathe`] and the outlines of
//! [`super::Prism`]. The rules for which points are control points follow POV-Ray's lathe and
//! prism ("POV-Ray 3.7 reference", sections 2.4.1.6 "Lathe" and 2.4.1.9 "Prism"): a linear
//! spline joins consecutive points; a quadratic spline's segment from `P[i+1]` to `P[i+2]`
//! takes its starting slope from `P[i]`; a cubic spline is the Catmull-Rom spline through
//! `P[i+1]` and `P[i+2]` with slopes `(P[i+2] - P[i]) / 2` and `(P[i+3] - P[i+1]) / 2`; a Bezier
//! spline takes four points per segment (Bernstein form).

use glam::DVec2;

use super::poly::roots_in;

/// The interpolation of a spline's points.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SplineKind {
    /// Straight segments between consecutive points.
    Linear,
    /// Quadratic segments through the points; the first point of a curve only sets the slope.
    Quadratic,
    /// Catmull-Rom cubics through the points; the first and last points only set slopes.
    Cubic,
    /// Cubic Bezier segments of four points each (two ends, two control points).
    Bezier,
}

/// Why points make no curve of a sweep (a [`super::Sor`], [`super::Lathe`] or
/// [`super::Prism`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SweepError {
    /// Fewer points than the kind needs.
    TooFewPoints {
        /// The least count.
        need: usize,
        /// The count given.
        got: usize,
    },
    /// A Bezier spline's point count is not a multiple of 4.
    BezierCount(usize),
    /// A coordinate or height is not finite.
    NotFinite,
    /// A surface of revolution's heights do not increase strictly from the second point to the
    /// next-to-last, or its first (last) point has the height of the point two places on (back).
    HeightsNotIncreasing,
    /// A prism's two heights are equal.
    FlatPrism,
}

impl std::fmt::Display for SweepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SweepError::TooFewPoints { need, got } => {
                write!(f, "needs at least {need} points, has {got}")
            }
            SweepError::BezierCount(n) => {
                write!(f, "a bezier spline takes 4 points per segment, {n} is not a multiple of 4")
            }
            SweepError::NotFinite => write!(f, "a point or height is not finite"),
            SweepError::HeightsNotIncreasing => {
                write!(
                    f,
                    "the heights (y) must increase strictly from the second point to the \
                     next-to-last, and the first and last differ from the point two places on"
                )
            }
            SweepError::FlatPrism => write!(f, "the two heights must differ"),
        }
    }
}

impl std::error::Error for SweepError {}

/// One segment of a planar curve: `p(s) = sum_k (x[k], y[k]) s^k`, `s` in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// The first coordinate's coefficients, constant term first.
    pub x: [f64; 4],
    /// The second coordinate's coefficients, constant term first.
    pub y: [f64; 4],
}

impl Segment {
    /// The segment of `kind` through the points it takes (2 for linear, 3 for quadratic, 4 for
    /// cubic and Bezier), with POV-Ray's coefficients for each kind.
    pub fn new(kind: SplineKind, p: &[DVec2]) -> Segment {
        let [d, c, b, a] = match kind {
            SplineKind::Linear => [p[0], p[1] - p[0], DVec2::ZERO, DVec2::ZERO],
            SplineKind::Quadratic => {
                [p[1], 0.5 * (p[2] - p[0]), 0.5 * p[0] - p[1] + 0.5 * p[2], DVec2::ZERO]
            }
            SplineKind::Cubic => [
                p[1],
                0.5 * (p[2] - p[0]),
                p[0] - 2.5 * p[1] + 2.0 * p[2] - 0.5 * p[3],
                -0.5 * p[0] + 1.5 * p[1] - 1.5 * p[2] + 0.5 * p[3],
            ],
            SplineKind::Bezier => [
                p[0],
                3.0 * (p[1] - p[0]),
                3.0 * p[2] - 6.0 * p[1] + 3.0 * p[0],
                p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0],
            ],
        };
        Segment { x: [d.x, c.x, b.x, a.x], y: [d.y, c.y, b.y, a.y] }
    }

    /// The point at `s`.
    #[inline]
    pub fn at(&self, s: f64) -> DVec2 {
        DVec2::new(horner(&self.x, s), horner(&self.y, s))
    }

    /// The derivative `dp/ds` at `s`.
    #[inline]
    pub fn tangent(&self, s: f64) -> DVec2 {
        let d = |c: &[f64; 4]| c[1] + s * (2.0 * c[2] + s * 3.0 * c[3]);
        DVec2::new(d(&self.x), d(&self.y))
    }

    /// The tight bounds of the segment: its ends and the extremes of each coordinate.
    pub fn bounds(&self) -> (DVec2, DVec2) {
        let (mut lo, mut hi) = (self.at(0.0).min(self.at(1.0)), self.at(0.0).max(self.at(1.0)));
        for axis in 0..2 {
            let c = if axis == 0 { &self.x } else { &self.y };
            let (r, n) = roots_in(&[c[1], 2.0 * c[2], 3.0 * c[3]], 0.0, 1.0);
            for &s in &r[..n] {
                let p = self.at(s);
                lo = lo.min(p);
                hi = hi.max(p);
            }
        }
        (lo, hi)
    }

    /// How many times the half-line from `p` towards +x crosses the segment (the crossings
    /// at parameters in [0, 1] where the second coordinate passes `p.y`, at or right of `p.x`).
    pub fn crossings_right_of(&self, p: DVec2) -> usize {
        let c = [self.y[0] - p.y, self.y[1], self.y[2], self.y[3]];
        let (r, n) = roots_in(&c, 0.0, 1.0);
        r[..n].iter().filter(|&&s| horner(&self.x, s) >= p.x).count()
    }
}

/// `c[0] + c[1] s + c[2] s^2 + c[3] s^3`.
#[inline]
pub(crate) fn horner(c: &[f64; 4], s: f64) -> f64 {
    ((c[3] * s + c[2]) * s + c[1]) * s + c[0]
}

/// Whether `p` is inside the curves by the even-odd rule: an odd count of crossings of the
/// half-line from `p` towards +x. `bounds` are the segments' [`Segment::bounds`], to skip the
/// segments the half-line cannot meet.
pub(crate) fn inside_even_odd(segments: &[Segment], bounds: &[(DVec2, DVec2)], p: DVec2) -> bool {
    let meets = |(lo, hi): &(DVec2, DVec2)| hi.x >= p.x && lo.y <= p.y && hi.y >= p.y;
    let n: usize = segments
        .iter()
        .zip(bounds)
        .filter(|(_, b)| meets(b))
        .map(|(s, _)| s.crossings_right_of(p))
        .sum();
    n % 2 == 1
}

/// The union of bounds (`None` when there are none).
pub(crate) fn bounds_of(bounds: &[(DVec2, DVec2)]) -> Option<(DVec2, DVec2)> {
    bounds.iter().copied().reduce(|(a, b), (c, d)| (a.min(c), b.max(d)))
}

fn check_finite(points: &[DVec2]) -> Result<(), SweepError> {
    if points.iter().all(|p| p.is_finite()) {
        Ok(())
    } else {
        Err(SweepError::NotFinite)
    }
}

/// The segments of one open or closed curve through `points`, as a lathe's profile takes them:
/// `n - 1` linear, `n - 2` quadratic, `n - 3` cubic or `n / 4` Bezier segments.
pub fn curve_segments(kind: SplineKind, points: &[DVec2]) -> Result<Vec<Segment>, SweepError> {
    check_finite(points)?;
    let n = points.len();
    let (need, width, step) = match kind {
        SplineKind::Linear => (2, 2, 1),
        SplineKind::Quadratic => (3, 3, 1),
        SplineKind::Cubic => (4, 4, 1),
        SplineKind::Bezier => (4, 4, 4),
    };
    if n < need {
        return Err(SweepError::TooFewPoints { need, got: n });
    }
    if kind == SplineKind::Bezier && n % 4 != 0 {
        return Err(SweepError::BezierCount(n));
    }
    Ok((0..=n - width).step_by(step).map(|i| Segment::new(kind, &points[i..i + width])).collect())
}

/// Whether two points of an outline are the same point (POV-Ray closes a prism's sub-curve
/// where a point repeats its first point to within 1e-10).
fn same(a: DVec2, b: DVec2) -> bool {
    (a - b).abs().max_element() < 1e-10
}

/// The segments of a prism's outline: one or more sub-curves, each ending where its first
/// point (for quadratic and cubic splines, its first point after the slope point) repeats;
/// after a closed quadratic sub-curve the next begins with its own slope point, after a cubic
/// one a trailing slope point is skipped first (POV-Ray's prism). Bezier segments take four
/// points each, in order. A last sub-curve that does not come back to its start is closed by a
/// straight segment, so the outline always bounds a region.
pub fn outline_segments(kind: SplineKind, points: &[DVec2]) -> Result<Vec<Segment>, SweepError> {
    check_finite(points)?;
    let n = points.len();
    let need = match kind {
        SplineKind::Linear => 3,
        SplineKind::Quadratic => 4,
        SplineKind::Cubic => 5,
        SplineKind::Bezier => 4,
    };
    if n < need {
        return Err(SweepError::TooFewPoints { need, got: n });
    }
    if kind == SplineKind::Bezier && n % 4 != 0 {
        return Err(SweepError::BezierCount(n));
    }
    let mut out = Vec::new();
    // (where the current sub-curve starts, where its last segment ended)
    let mut open: Option<(DVec2, DVec2)> = None;
    let mut i = 0;
    while i + 1 < n {
        let (width, start_at) = match kind {
            SplineKind::Linear => (2, 0),
            SplineKind::Quadratic => (3, 1),
            SplineKind::Cubic => (4, 1),
            SplineKind::Bezier => (4, 0),
        };
        if i + width > n {
            break;
        }
        let seg = Segment::new(kind, &points[i..i + width]);
        let first = open.map_or(points[i + start_at], |(f, _)| f);
        let end = seg.at(1.0);
        out.push(seg);
        // the point that ends this segment, among the points
        let end_index = match kind {
            SplineKind::Linear => i + 1,
            SplineKind::Quadratic | SplineKind::Cubic => i + 2,
            SplineKind::Bezier => i + 3,
        };
        if same(points[end_index], first) {
            open = None;
            i += match kind {
                SplineKind::Linear => 2,
                SplineKind::Quadratic => 3,
                SplineKind::Cubic => 4,
                SplineKind::Bezier => 4,
            };
        } else {
            open = Some((first, end));
            i += if kind == SplineKind::Bezier { 4 } else { 1 };
        }
    }
    if let Some((first, end)) = open {
        out.push(Segment::new(SplineKind::Linear, &[end, first]));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bs(s: &[Segment]) -> Vec<(DVec2, DVec2)> {
        s.iter().map(Segment::bounds).collect()
    }

    fn pts(p: &[[f64; 2]]) -> Vec<DVec2> {
        p.iter().map(|&[x, y]| DVec2::new(x, y)).collect()
    }

    #[test]
    fn each_kind_passes_through_its_points_and_bezier_through_its_ends() {
        let p = pts(&[[0.0, 0.0], [1.0, 0.5], [2.0, 2.0], [3.0, 2.5], [4.0, 2.0]]);
        for (kind, through) in [
            (SplineKind::Linear, &p[..]),
            (SplineKind::Quadratic, &p[1..]),
            (SplineKind::Cubic, &p[1..4]),
        ] {
            let segs = curve_segments(kind, &p).unwrap();
            assert_eq!(segs.len(), through.len() - 1, "{kind:?}");
            for (s, w) in segs.iter().zip(through.windows(2)) {
                assert!((s.at(0.0) - w[0]).length() < 1e-12 && (s.at(1.0) - w[1]).length() < 1e-12);
            }
        }
        let b = curve_segments(SplineKind::Bezier, &p[..4]).unwrap();
        assert_eq!(b.len(), 1);
        assert!((b[0].at(0.0) - p[0]).length() < 1e-12 && (b[0].at(1.0) - p[3]).length() < 1e-12);
        // the Bezier's start tangent is 3 (P1 - P0)
        assert!((b[0].tangent(0.0) - 3.0 * (p[1] - p[0])).length() < 1e-12);
        // a Catmull-Rom segment's slope at its start is (P2 - P0) / 2
        let c = curve_segments(SplineKind::Cubic, &p).unwrap();
        assert!((c[0].tangent(0.0) - 0.5 * (p[2] - p[0])).length() < 1e-12);
        assert_eq!(curve_segments(SplineKind::Bezier, &p), Err(SweepError::BezierCount(5)));
        assert_eq!(
            curve_segments(SplineKind::Cubic, &p[..3]),
            Err(SweepError::TooFewPoints { need: 4, got: 3 })
        );
    }

    #[test]
    fn an_outline_of_two_squares_has_a_hole_by_the_even_odd_rule() {
        let p = pts(&[
            [-2.0, -2.0],
            [2.0, -2.0],
            [2.0, 2.0],
            [-2.0, 2.0],
            [-2.0, -2.0],
            [-1.0, -1.0],
            [1.0, -1.0],
            [1.0, 1.0],
            [-1.0, 1.0],
            [-1.0, -1.0],
        ]);
        let segs = outline_segments(SplineKind::Linear, &p).unwrap();
        assert_eq!(segs.len(), 8);
        assert!(!inside_even_odd(&segs, &bs(&segs), DVec2::ZERO));
        assert!(inside_even_odd(&segs, &bs(&segs), DVec2::new(1.5, 0.3)));
        assert!(!inside_even_odd(&segs, &bs(&segs), DVec2::new(2.5, 0.3)));
        // an unclosed outline gets its closing segment
        let tri = outline_segments(SplineKind::Linear, &p[..3]).unwrap();
        assert_eq!(tri.len(), 3);
        assert!(inside_even_odd(&tri, &bs(&tri), DVec2::new(1.0, -0.5)));
        assert!(!inside_even_odd(&tri, &bs(&tri), DVec2::new(-1.0, 0.5)));
    }

    #[test]
    fn a_cubic_outline_skips_its_slope_points_between_sub_curves() {
        // POV-Ray's prism1 cubic outline: one slope point, ten points, the repeat of the first
        // and one trailing slope point
        let p = pts(&[
            [-0.2, -1.0],
            [0.2, -1.0],
            [0.2, 0.2],
            [1.0, -0.2],
            [1.0, 0.2],
            [0.2, 1.0],
            [-0.2, 1.0],
            [-1.0, 0.2],
            [-1.0, -0.2],
            [-0.2, 0.2],
            [-0.2, -1.0],
            [0.2, -1.0],
            [0.2, 0.2],
        ]);
        let segs = outline_segments(SplineKind::Cubic, &p).unwrap();
        assert_eq!(segs.len(), 10);
        assert!((segs[9].at(1.0) - p[1]).length() < 1e-12);
        assert!(inside_even_odd(&segs, &bs(&segs), DVec2::new(0.0, 0.0)));
        assert!(!inside_even_odd(&segs, &bs(&segs), DVec2::new(0.6, -0.8)));
        let q = outline_segments(SplineKind::Quadratic, &p[1..]).unwrap();
        assert_eq!(q.len(), 10);
    }

    #[test]
    fn segment_bounds_reach_the_extremes_between_the_ends() {
        // a Bezier arch from (0, 0) to (1, 0) through control points at height 1: top 0.75
        let s = Segment::new(
            SplineKind::Bezier,
            &pts(&[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]]),
        );
        let (lo, hi) = s.bounds();
        assert!((hi.y - 0.75).abs() < 1e-12 && lo.y == 0.0 && lo.x == 0.0 && hi.x == 1.0);
    }
}

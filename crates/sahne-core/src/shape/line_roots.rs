//! The crossings of a ray's whole line with a closed surface: the interval query of
//! constructive solid geometry ([`super::Csg`]).

use std::ops::Deref;

/// The most crossings one shape reports for one line. A solid of revolution or a swept spline
/// (a lathe of many segments, a glyph's outline) crosses a line many times; past this count the
/// farthest crossings are dropped in pairs, so the inside state still flips at each root kept.
pub const MAX_LINE_ROOTS: usize = 32;

/// Every parameter `t`, of any sign, where a line crosses a closed surface, ascending once
/// [`LineRoots::sort`] has run (the shapes return them sorted). A tangent root counts twice or
/// not at all, so the inside state flips at each root. Reads as a slice of `f32`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineRoots {
    t: [f32; MAX_LINE_ROOTS],
    len: usize,
}

impl Default for LineRoots {
    fn default() -> Self {
        Self::EMPTY
    }
}

impl LineRoots {
    /// No crossing.
    pub const EMPTY: Self = Self { t: [0.0; MAX_LINE_ROOTS], len: 0 };

    /// The roots in `ts`, in their order; past [`MAX_LINE_ROOTS`] an even count is kept.
    pub fn from_slice(ts: &[f32]) -> Self {
        Self::from_f64(ts.iter().map(|&t| t as f64))
    }

    /// The roots `ts`, computed in `f64`, in their order; past [`MAX_LINE_ROOTS`] an even count
    /// is kept, so the inside state still flips at each root kept.
    pub fn from_f64(ts: impl IntoIterator<Item = f64>) -> Self {
        let mut out = Self::EMPTY;
        let mut overflow = false;
        for t in ts {
            overflow |= !out.push(t as f32);
        }
        if overflow {
            out.len = MAX_LINE_ROOTS & !1;
        }
        out
    }

    /// Appends a root; false (and nothing kept) when the list is full.
    #[inline]
    pub fn push(&mut self, t: f32) -> bool {
        if self.len == MAX_LINE_ROOTS {
            return false;
        }
        self.t[self.len] = t;
        self.len += 1;
        true
    }

    /// Sorts the roots in ascending order (total order: a NaN, which no shape should give,
    /// sorts last).
    pub fn sort(&mut self) {
        self.t[..self.len].sort_unstable_by(f32::total_cmp);
    }

    /// The roots as a slice.
    #[inline]
    pub fn as_slice(&self) -> &[f32] {
        &self.t[..self.len]
    }
}

impl Deref for LineRoots {
    type Target = [f32];
    #[inline]
    fn deref(&self) -> &[f32] {
        self.as_slice()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_read_back_as_pushed_and_sort_ascending() {
        let mut r = LineRoots::EMPTY;
        assert!(r.is_empty());
        for t in [3.0, -1.0, 2.0] {
            assert!(r.push(t));
        }
        r.sort();
        assert_eq!(r.as_slice(), &[-1.0, 2.0, 3.0]);
    }

    #[test]
    fn a_full_list_refuses_more_and_an_overlong_slice_keeps_an_even_count() {
        let ts: Vec<f32> = (0..MAX_LINE_ROOTS + 3).map(|i| i as f32).collect();
        let r = LineRoots::from_slice(&ts);
        assert_eq!(r.len() % 2, 0);
        assert_eq!(r.len(), MAX_LINE_ROOTS);
        let mut full = r;
        assert!(!full.push(1.0));
        assert_eq!(full.len(), MAX_LINE_ROOTS);
    }
}

//! Transparency that varies over a surface: POV-Ray's colour maps whose entries have filter
//! and transmit (`[0.3 rgbt <1, 1, 1, 0.8>]`). The value of a solid pattern is looked up in a
//! map of (transparency, filter share) pairs, interpolated linearly between entries as the
//! colours of the same map are.

use std::sync::Arc;

use glam::Vec3;

use super::pattern::{between, SolidPattern};

/// A map from a pattern's value to a surface's transparency and filter share.
#[derive(Clone, Debug, PartialEq)]
pub struct SeeThrough {
    /// The pattern (its colours are not read here: the surface's colour is its own texture).
    pub pattern: Arc<SolidPattern>,
    /// `(value, transparency k_t, filter share)`, values ascending, k_t and the share in
    /// [0, 1]; below the first value and above the last, their entries.
    pub map: Vec<(f32, f32, f32)>,
}

impl SeeThrough {
    /// `(k_t, filter share)` at world point `p`; opaque for an empty map.
    pub fn at(&self, p: Vec3) -> (f32, f32) {
        let v = self.pattern.shaped(self.pattern.to_pattern.transform_point3(p));
        match between(&self.map, v, |e| e.0) {
            Some(((a, b), t)) => (a.1 + (b.1 - a.1) * t, a.2 + (b.2 - a.2) * t),
            None => (0.0, 0.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::{grey, Pattern};

    #[test]
    fn transparency_follows_the_pattern_between_its_entries() {
        let pattern = Arc::new(grey(Pattern::Gradient(Vec3::X)));
        let s = SeeThrough { pattern, map: vec![(0.2, 0.0, 0.0), (0.6, 0.8, 0.5)] };
        assert_eq!(s.at(Vec3::new(0.1, 0.0, 0.0)), (0.0, 0.0));
        let (kt, f) = s.at(Vec3::new(0.4, 3.0, 0.0));
        assert!((kt - 0.4).abs() < 1e-6 && (f - 0.25).abs() < 1e-6, "{kt} {f}");
        assert_eq!(s.at(Vec3::new(0.9, 0.0, 0.0)), (0.8, 0.5));
        assert_eq!(SeeThrough { map: vec![], ..s }.at(Vec3::ZERO), (0.0, 0.0));
    }
}

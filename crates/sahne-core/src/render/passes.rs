//! The one progressive pass schedule: which samples each pass adds to every pixel.

use std::ops::Range;

/// The most samples a pass adds to a pixel. Passes double the samples so far (1, 1, 2, 4, 8)
/// until they reach this size, then stay at it:
/// - doubling gives a first picture after one sample and costs few passes (each pass ends with
///   an error estimate, a progress report and, on a stream, one frame of the whole image);
/// - the cap bounds the work past a stopping point: a render that stops when its estimated error
///   is low enough does at most `max(2x, 16 spp)` more than needed, and a viewer gets a new frame
///   at least every 16 samples;
/// - at 16 samples a pass, its fixed costs (one scan of the film, one frame) are below 1% of
///   rendering it, since one sample of a pixel costs more than scanning it.
pub const MAX_PASS_SAMPLES: u32 = 16;

/// The passes of a render of `total` samples per pixel: 1, 1, 2, 4, 8, 16, 16, ... samples each
/// (see [`MAX_PASS_SAMPLES`]), the last one cut to end at `total`. Every front end renders by
/// this schedule, so they show the same frames, and any sequence of its passes ends in the same
/// image as one pass of all samples (see `film`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Passes {
    total: u32,
}

impl Passes {
    /// The schedule for `total` samples per pixel (at least 1).
    pub fn new(total: u32) -> Self {
        Passes { total: total.max(1) }
    }

    /// Samples per pixel at the end of the last pass.
    pub fn total(&self) -> u32 {
        self.total
    }

    /// The sample indices of each pass, in order: `0..1, 1..2, 2..4, ...`, ending at `total`.
    pub fn ranges(&self) -> impl Iterator<Item = Range<u32>> {
        let total = self.total;
        let mut done = 0u32;
        std::iter::from_fn(move || {
            if done >= total {
                return None;
            }
            let size = done.clamp(1, MAX_PASS_SAMPLES);
            let end = done.saturating_add(size).min(total);
            let range = done..end;
            done = end;
            Some(range)
        })
    }

    /// The samples per pixel after each pass: `1, 2, 4, 8, 16, 32, 48, ...`, ending at `total`.
    pub fn ends(&self) -> Vec<u32> {
        self.ranges().map(|r| r.end).collect()
    }

    /// How many passes.
    pub fn len(&self) -> usize {
        self.ranges().count()
    }

    /// Never true: a schedule has at least one pass.
    pub fn is_empty(&self) -> bool {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_double_then_stay_at_the_cap_and_end_at_the_total() {
        assert_eq!(Passes::new(1).ends(), vec![1]);
        assert_eq!(Passes::new(0).ends(), vec![1], "at least one sample");
        assert_eq!(Passes::new(3).ends(), vec![1, 2, 3]);
        assert_eq!(Passes::new(16).ends(), vec![1, 2, 4, 8, 16]);
        assert_eq!(Passes::new(70).ends(), vec![1, 2, 4, 8, 16, 32, 48, 64, 70]);
        assert_eq!(Passes::new(70).len(), 9);
    }

    #[test]
    fn the_ranges_cover_every_sample_once_in_order() {
        for total in [1, 2, 5, 17, 100, 1024] {
            let mut next = 0;
            for r in Passes::new(total).ranges() {
                assert_eq!(r.start, next);
                assert!(r.end > r.start && r.len() as u32 <= MAX_PASS_SAMPLES);
                next = r.end;
            }
            assert_eq!(next, total);
        }
    }
}

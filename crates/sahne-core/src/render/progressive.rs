//! Rendering onto a film: a tile's pass continues its pixels' running sums, and a pass of the
//! whole image does so for every tile, in parallel.

use std::ops::Range;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

use crate::film::{luminance, Film, Tile, TileSums};
use crate::integrator::{CatcherSample, Integrator, RayStats};
use crate::scene::Scene;

use super::{pixel_sample_seen, RenderSettings, RenderStats};

/// How a pixel's samples are spread over it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Strata {
    /// One jittered grid of all `settings.samples` samples, sample `k` in cell `k`: the one-pass
    /// image, which any sequence of passes ends in, to the bit. Before the last pass the cells
    /// filled are the grid's first rows, so a pass's picture leans to the pixels' tops.
    #[default]
    Whole,
    /// Each pass a jittered grid of its own samples (sample `k` of pass `s0..s1` in cell
    /// `k - s0` of `s1 - s0`; a pass of one sample in cell `k % 2` of 2, so that the passes 0..1
    /// and 1..2 make one grid of 2): the image is evenly sampled after every pass from the
    /// second on, for renders that may stop at any pass (a noise target, a time limit). Not the
    /// `Whole` image.
    PerPass,
}

impl Strata {
    /// The cell of sample `k` of the pass `samples`, and the cells of its grid.
    #[inline]
    pub(crate) fn cell(
        self,
        k: u32,
        samples: &Range<u32>,
        settings: &RenderSettings,
    ) -> (u32, u32) {
        match self {
            Strata::Whole => (k, settings.samples),
            // a grid of one cell is the pixel's centre: a pass of one sample takes a cell of
            // two instead, so that the first two passes together make one jittered grid
            Strata::PerPass if samples.len() == 1 => (k % 2, 2),
            Strata::PerPass => (k - samples.start, samples.end - samples.start),
        }
    }
}

/// Adds samples `samples` of every pixel of `tile.tile` onto its sums (placed by `strata`), one
/// after the other in sample order, so that the sums are the same f32 additions as one pass
/// from sample 0. The squared luminance of each sample (its catcher's ratio taken from it
/// alone, [`crate::integrator::Sample::flattened`]) goes to `squares`, its coverage to `alpha`,
/// its shadow catcher's terms to `catcher` (made on the first); a sample that is NaN or
/// infinite is left out of all (it counts as black and uncovered).
///
/// `cancel` is read before each row: `None` when it was raised before the last row began, and
/// the sums are then continued only in part (throw them away). Panics (a caller's bug) when
/// `samples` does not begin at `tile.samples` or the vectors are not the tile's size.
pub fn render_onto(
    scene: &Scene,
    integrator: &impl Integrator,
    settings: &RenderSettings,
    tile: &mut TileSums,
    samples: Range<u32>,
    strata: Strata,
    cancel: &AtomicBool,
) -> Option<RayStats> {
    assert_eq!(samples.start, tile.samples, "a pass continues where the sums end");
    assert!(tile.is_well_formed(), "the sums are the tile's size");
    let rows = continue_rows(scene, integrator, settings, tile, samples.clone(), strata, cancel);
    let (stats, done) = rows;
    (done == tile.tile.height()).then(|| {
        tile.samples = samples.end;
        stats
    })
}

/// Continues the sums of the rows of `t.tile`, top to bottom, until `cancel` is raised; the rows
/// done and the rays cast. `t.samples` is left to the caller.
pub(super) fn continue_rows(
    scene: &Scene,
    integrator: &impl Integrator,
    settings: &RenderSettings,
    t: &mut TileSums,
    samples: Range<u32>,
    strata: Strata,
    cancel: &AtomicBool,
) -> (RayStats, u32) {
    let mut stats = RayStats::default();
    let tile = t.tile;
    let width = tile.width() as usize;
    let mut rows = 0;
    for (row, y) in (tile.y0..tile.y1).enumerate() {
        if cancel.load(Ordering::Relaxed) {
            break;
        }
        let at = row * width;
        for (i, x) in (at..at + width).zip(tile.x0..tile.x1) {
            for k in samples.clone() {
                let cell = strata.cell(k, &samples, settings);
                let (ray, mut rng) = pixel_sample_seen(scene, settings, x, y, k, cell);
                let Some(ray) = ray else {
                    // black and opaque, as POV-Ray leaves a fisheye's corners
                    t.alpha[i] += 1.0;
                    continue;
                };
                let s = integrator.sample(scene, ray, &mut rng, &mut stats);
                // a NaN or infinity from a degenerate surface must not spread over the image
                if s.is_finite() {
                    t.sums[i] += s.rgb;
                    t.alpha[i] += s.alpha;
                    let y = luminance(s.flattened());
                    t.squares[i] += y * y;
                    if let Some(c) = &s.catcher {
                        if t.catcher.is_empty() {
                            t.catcher = vec![CatcherSample::default(); t.sums.len()];
                        }
                        t.catcher[i].add(c);
                    }
                }
            }
        }
        rows += 1;
    }
    (stats, rows)
}

/// What [`render_pass`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PassOutcome {
    /// Rays cast and tiles rendered in this call.
    pub stats: RenderStats,
    /// Whether every tile of the film now holds the pass: false when `cancel` stopped it (then
    /// each tile holds the pass entirely or not at all, and calling again with the same range
    /// renders only the tiles that lack it).
    pub complete: bool,
}

/// Adds samples `samples` (placed by `strata`) to every pixel of `film`, tile by tile (`settings.tile_size`), on all
/// threads of the current rayon pool when the `parallel` feature is on. A tile that already
/// holds the pass (`samples.end` samples) is skipped. `on_tile` gets each tile's new sums and
/// rays once the film holds them, from any thread. When `cancel` becomes true, tiles stop
/// within a row and keep what they had.
pub fn render_pass(
    scene: &Scene,
    integrator: &impl Integrator,
    settings: &RenderSettings,
    film: &mut Film,
    samples: Range<u32>,
    strata: Strata,
    cancel: &AtomicBool,
    on_tile: &(dyn Fn(TileSums, RayStats) + Sync),
) -> PassOutcome {
    let tiles = Tile::grid(film.width(), film.height(), settings.tile_size);
    let film = Mutex::new(film);
    let lock = || film.lock().unwrap_or_else(|e| e.into_inner());
    // Some(rays) for a tile rendered now, Some(0) for one that had the pass, None for one left
    let work = |tile: &Tile| -> Option<Option<u64>> {
        let mut sums = lock().tile_sums(tile)?;
        if sums.samples >= samples.end {
            return Some(None);
        }
        if sums.samples != samples.start {
            return None;
        }
        let range = samples.clone();
        let stats = render_onto(scene, integrator, settings, &mut sums, range, strata, cancel)?;
        lock().store(&sums).then_some(())?;
        on_tile(sums, stats);
        Some(Some(stats.rays))
    };
    #[cfg(feature = "parallel")]
    let done: Vec<Option<Option<u64>>> = {
        use rayon::prelude::*;
        tiles.par_iter().map(work).collect()
    };
    #[cfg(not(feature = "parallel"))]
    let done: Vec<Option<Option<u64>>> = tiles.iter().map(work).collect();
    let mut outcome = PassOutcome { complete: true, ..PassOutcome::default() };
    for d in done {
        match d {
            Some(Some(rays)) => {
                outcome.stats.rays += rays;
                outcome.stats.tiles += 1;
            }
            Some(None) => {}
            None => outcome.complete = false,
        }
    }
    outcome
}

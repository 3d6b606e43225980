//! Rendering pass by pass until the samples, a noise target or a time limit say stop.

use std::ops::Range;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

use sahne_core::film::{Film, Tile};
use sahne_core::render::{render_pass, Passes, RenderStats, Strata};
use sahne_scene::Built;

use crate::progress::Progress;

/// When to stop before the last pass.
#[derive(Clone, Copy, Debug, Default)]
pub struct Stop {
    /// Stop after the pass where the film's estimated relative error is under this.
    pub noise: Option<f64>,
    /// Stop when this much time has passed, within the pass.
    pub time: Option<Duration>,
}

/// Why the render stopped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stopped {
    /// Every pass is in; no target was asked for.
    Samples,
    /// The estimated error fell under the target after a pass.
    Noise(f64),
    /// Every pass is in, and the error is still over the target.
    Cap(f64),
    /// The time was up.
    Time(Duration),
}

impl Stopped {
    /// The summary's words for it (empty when there is nothing to say).
    pub fn describe(&self, cap: u32) -> String {
        match self {
            Stopped::Samples => String::new(),
            Stopped::Noise(t) => format!(" (under the target {:.2}%)", t * 100.0),
            Stopped::Cap(t) => {
                format!(" (over the target {:.2}% at the most samples, {cap})", t * 100.0)
            }
            Stopped::Time(d) => format!(
                " (stopped by --time after {:.1} s: the image is that of the samples completed)",
                d.as_secs_f64()
            ),
        }
    }
}

/// Renders `built` by the core's pass schedule onto a film, stopping as `stop` says, on the
/// current rayon pool. Without a target the film ends as one pass of all samples would, to the
/// bit; with one, each pass is stratified by itself (`Strata::PerPass`), so that the image is
/// evenly sampled wherever it stops.
pub fn render_converging(built: &Built, stop: &Stop, quiet: bool) -> (Film, RenderStats, Stopped) {
    let s = &built.settings;
    let passes = Passes::new(s.samples);
    let strata =
        if stop.noise.is_some() || stop.time.is_some() { Strata::PerPass } else { Strata::Whole };
    let tiles = Tile::grid(s.width, s.height, s.tile_size).len();
    // the bar counts tile-samples, so its ETA follows the passes' growing sizes
    let progress = Progress::new(tiles * passes.total() as usize, quiet);
    let mut film = Film::new(s.width, s.height);
    let mut stats = RenderStats::default();
    let cancel = AtomicBool::new(false);
    let mut stopped = Stopped::Samples;
    std::thread::scope(|scope| {
        let (done_tx, done_rx) = mpsc::channel::<()>();
        if let Some(limit) = stop.time {
            let cancel = &cancel;
            scope.spawn(move || {
                // woken early (disconnected) when the render ends first
                if let Err(mpsc::RecvTimeoutError::Timeout) = done_rx.recv_timeout(limit) {
                    cancel.store(true, Ordering::Relaxed);
                }
            });
        }
        for pass in passes.ranges() {
            let size = pass.len();
            let tick = |_, _| progress.tick_by(size);
            let out = pass_onto(built, &mut film, pass, strata, &cancel, &tick);
            stats.rays += out.stats.rays;
            stats.tiles += out.stats.tiles;
            if !out.complete {
                stopped = Stopped::Time(stop.time.unwrap_or_default());
                break;
            }
            if let Some(target) = stop.noise {
                if film.relative_error().is_some_and(|e| e < target) {
                    stopped = Stopped::Noise(target);
                    break;
                }
                stopped = Stopped::Cap(target);
            }
        }
        drop(done_tx);
    });
    progress.finish();
    (film, stats, stopped)
}

/// One pass of `built` onto `film`.
fn pass_onto(
    built: &Built,
    film: &mut Film,
    pass: Range<u32>,
    strata: Strata,
    cancel: &AtomicBool,
    on_tile: &(dyn Fn(sahne_core::film::TileSums, sahne_core::integrator::RayStats) + Sync),
) -> sahne_core::render::PassOutcome {
    let s = &built.settings;
    render_pass(&built.scene, &built.integrator, s, film, pass, strata, cancel, on_tile)
}

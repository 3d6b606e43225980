//! Rendering pass by pass until the samples, a noise target or a time limit say stop.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

use sahne_batch::task::{converge_with, Ended};
use sahne_core::film::{Film, Tile};
use sahne_core::render::{Passes, RenderStats, Strata};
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

/// Renders `built` by the core's pass schedule onto a film ([`sahne_batch::task::converge_with`]),
/// stopping as `stop` says, on the current rayon pool. Without a target the film ends as one
/// pass of all samples would, to the bit; with one, each pass is stratified by itself
/// (`Strata::PerPass`), so that the image is evenly sampled wherever it stops.
pub fn render_converging(built: &Built, stop: &Stop, quiet: bool) -> (Film, RenderStats, Stopped) {
    let s = &built.settings;
    let passes = Passes::new(s.samples);
    let strata =
        if stop.noise.is_some() || stop.time.is_some() { Strata::PerPass } else { Strata::Whole };
    let tiles = Tile::grid(s.width, s.height, s.tile_size).len();
    // the bar counts tile-samples, so its ETA follows the passes' growing sizes
    let progress = Progress::new(tiles * passes.total() as usize, quiet);
    let cancel = AtomicBool::new(false);
    let done = std::thread::scope(|scope| {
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
        let done = converge_with(built, stop.noise, strata, &cancel, &|n| progress.tick_by(n));
        drop(done_tx);
        done
    });
    progress.finish();
    let target = stop.noise.unwrap_or_default();
    let stopped = match done.ended {
        Ended::Samples => Stopped::Samples,
        Ended::Noise => Stopped::Noise(target),
        Ended::Cap => Stopped::Cap(target),
        Ended::Cancelled => Stopped::Time(stop.time.unwrap_or_default()),
    };
    (done.film, done.stats, stopped)
}

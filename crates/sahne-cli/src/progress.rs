//! Progress while rendering: a bar with ETA on a terminal, plain lines otherwise. It counts
//! units of work: tiles, or tile-samples for a render in passes.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

/// Reports finished units of work.
pub struct Progress {
    bar: Option<ProgressBar>,
    plain: bool,
    total: usize,
    done: AtomicUsize,
    last_percent: Mutex<usize>,
    start: Instant,
}

impl Progress {
    /// Progress over `total` units; `quiet` shows nothing.
    pub fn new(total: usize, quiet: bool) -> Self {
        let tty = std::io::stderr().is_terminal();
        let bar = (!quiet && tty).then(|| {
            let b = ProgressBar::new(total as u64);
            let style = ProgressStyle::with_template(
                "{spinner} rendering [{bar:40}] {percent:>3}% {elapsed_precise} ETA {eta}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> ");
            b.set_style(style);
            b
        });
        Progress {
            bar,
            plain: !quiet && !tty,
            total,
            done: AtomicUsize::new(0),
            last_percent: Mutex::new(0),
            start: Instant::now(),
        }
    }

    /// One more unit (a tile) is done.
    pub fn tick(&self) {
        self.tick_by(1);
    }

    /// `n` more units are done (a tile's pass of `n` samples).
    pub fn tick_by(&self, n: usize) {
        let done = self.done.fetch_add(n, Ordering::Relaxed) + n;
        if let Some(b) = &self.bar {
            b.inc(n as u64);
        } else if self.plain {
            let percent = done * 100 / self.total.max(1);
            let mut last = self.last_percent.lock().unwrap_or_else(|e| e.into_inner());
            if percent / 10 > *last / 10 || done == self.total {
                *last = percent;
                eprintln!("rendering: {percent:>3}% ({:.1} s)", self.start.elapsed().as_secs_f64());
            }
        }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

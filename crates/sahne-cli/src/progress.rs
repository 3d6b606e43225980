//! Progress while rendering: a bar with ETA on a terminal, plain lines otherwise.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

/// Reports finished tiles.
pub struct Progress {
    bar: Option<ProgressBar>,
    plain: bool,
    total: usize,
    done: AtomicUsize,
    last_percent: Mutex<usize>,
    start: Instant,
}

impl Progress {
    /// Progress over `total` tiles; `quiet` shows nothing.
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

    /// One more tile is done.
    pub fn tick(&self) {
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some(b) = &self.bar {
            b.inc(1);
        } else if self.plain {
            let percent = done * 100 / self.total.max(1);
            let mut last = self.last_percent.lock().unwrap_or_else(|e| e.into_inner());
            if percent / 10 > *last / 10 || done == self.total {
                *last = percent;
                eprintln!(
                    "rendering: {percent:>3}% ({done}/{} tiles, {:.1} s)",
                    self.total,
                    self.start.elapsed().as_secs_f64()
                );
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

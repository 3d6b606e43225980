//! `sahne batch`: a job file's catalogue, on this machine or on a NATS farm.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::sync::Mutex;

use anyhow::anyhow;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use sahne_batch::job::Job;
use sahne_batch::local::{run_local, Event, RunOptions};
use sahne_batch::report::{Report, Status};
use sahne_batch::state::State;

use crate::input::with_threads;
use crate::{bad_input, Failure};

/// Arguments of `sahne batch`.
#[derive(Args, Debug)]
pub struct BatchArgs {
    /// The job file (TOML; see docs/batch.md).
    pub job: PathBuf,
    /// Render every file again, even those that are up to date.
    #[arg(long)]
    pub force: bool,
    /// Where to write the JSON report (default: JOB.report.json beside the job file).
    #[arg(long, value_name = "FILE")]
    pub report: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=1024))]
    pub threads: Option<u64>,
    /// Print nothing but errors and the summary.
    #[arg(short, long)]
    pub quiet: bool,
    #[command(flatten)]
    pub farm: crate::farm::FarmArgs,
}

/// Runs the job; the exit code says whether every file was made.
pub fn run(args: BatchArgs) -> Result<(), Failure> {
    let job = Job::read(&args.job).map_err(bad_input)?;
    let state = State::open(&State::path_for(&args.job));
    let bar = JobBar::new(args.quiet);
    let tell = |e: Event| bar.tell(e);
    let opts = RunOptions { force: args.force };
    let report = match args.farm.url() {
        Some(_) => crate::farm::submit_job(&args.farm, &job, &state, opts, &tell)?,
        None => {
            with_threads(args.threads.map(|t| t as usize), || run_local(&job, &state, opts, &tell))?
        }
    };
    bar.finish();
    finish(&report, args.report.unwrap_or_else(|| report_path(&args.job)), args.quiet)
}

/// `DIR/NAME.report.json` for the job file `DIR/NAME.toml`.
fn report_path(job: &std::path::Path) -> PathBuf {
    let name = job.file_stem().map_or("job".into(), |s| s.to_string_lossy().into_owned());
    job.with_file_name(format!("{name}.report.json"))
}

/// Writes the report, prints the failures and the summary, and turns failures into the exit
/// code: 2 when every failure is the input's, 1 otherwise.
fn finish(report: &Report, path: PathBuf, quiet: bool) -> Result<(), Failure> {
    let json = serde_json::to_vec_pretty(report).map_err(|e| anyhow!("the report: {e}"))?;
    crate::render::write_atomically(&path, &json)?;
    for f in report.failures() {
        eprintln!("failed: {f}");
    }
    if !quiet || report.failed > 0 {
        eprintln!("{} (report: {})", report.summary(), path.display());
    }
    if report.failed == 0 {
        return Ok(());
    }
    let message = anyhow!("{} of the job's files failed", report.failed);
    let all_input =
        report.entries.iter().filter(|e| e.status == Status::Failed).all(|e| e.bad_input);
    Err(if all_input { bad_input(message) } else { Failure::Other(message) })
}

/// One bar for the whole job: files done of those known, failures, ETA.
pub struct JobBar {
    bar: Option<ProgressBar>,
    plain: bool,
    counts: Mutex<(usize, usize, usize)>,
}

impl JobBar {
    /// A bar on a terminal, lines otherwise; none when `quiet`.
    pub fn new(quiet: bool) -> Self {
        let tty = std::io::stderr().is_terminal();
        let bar = (!quiet && tty).then(|| {
            let b = ProgressBar::new(0);
            let style = ProgressStyle::with_template(
                "{spinner} [{bar:40}] {pos}/{len} files {msg} {elapsed_precise} ETA {eta}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> ");
            b.set_style(style);
            b
        });
        JobBar { bar, plain: !quiet && !tty, counts: Mutex::new((0, 0, 0)) }
    }

    /// Takes in one event of the runner.
    pub fn tell(&self, e: Event) {
        let mut c = self.counts.lock().unwrap_or_else(|e| e.into_inner());
        match e {
            Event::Planned(n) => {
                c.0 += n;
                if let Some(b) = &self.bar {
                    b.set_length(c.0 as u64);
                }
            }
            Event::Finished(entry) => {
                c.1 += 1;
                if entry.status == Status::Failed {
                    c.2 += 1;
                }
                if let Some(b) = &self.bar {
                    b.inc(1);
                    if c.2 > 0 {
                        b.set_message(format!("({} failed)", c.2));
                    }
                } else if self.plain {
                    let what = if entry.path.is_empty() { &entry.product } else { &entry.path };
                    let status = format!("{:?}", entry.status).to_lowercase();
                    eprintln!("[{}/{}] {status} {what} ({:.1} s)", c.1, c.0, entry.seconds);
                }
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

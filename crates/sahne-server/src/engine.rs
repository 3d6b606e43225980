//! Where CPU work runs: dedicated render threads, never the async runtime's threads. A request
//! first takes a slot ([`Engine::admit`]; none free answers 429 at once), then hands its work to
//! the threads ([`Engine::run`] for a check, [`Engine::render`] for a render) and waits for it
//! within the time limit. The threads serve the jobs in turn, a unit at a time (see
//! [`crate::schedule`]), so a big render shares them with small ones. The work gets a cancel
//! flag, which is raised when the time runs out or when the request's future is dropped (the
//! client went away): [`CancelGuard`] raises it in its `Drop`.

use std::panic::AssertUnwindSafe;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;
use std::time::Duration;

use axum::http::StatusCode;
use serde::Serialize;
use tokio::sync::{oneshot, OwnedSemaphorePermit, Semaphore};

use crate::error::{panic_message, ApiError};
use crate::job::{Prepare, RenderJob, Sink};
use crate::schedule::{BuildPermits, OneShot, Scheduler};

/// Counters of what the engine did since the server started, as `GET /api/stats` shows them.
#[derive(Debug, Default)]
pub(crate) struct Stats {
    /// Jobs (renders, checks, streams) handed to the pool.
    pub started: AtomicU64,
    /// Jobs that ran to their end.
    pub finished: AtomicU64,
    /// Jobs that stopped early because their cancel flag was raised.
    pub cancelled: AtomicU64,
    /// Requests answered 503 because their job passed the time limit.
    pub timed_out: AtomicU64,
    /// Requests refused with 429 because every slot was taken.
    pub rejected: AtomicU64,
    /// Requests whose client went away before the answer was ready.
    pub abandoned: AtomicU64,
    /// Jobs that panicked (bugs).
    pub panicked: AtomicU64,
    /// Jobs running or waiting in the pool now.
    pub active: AtomicU64,
    /// Streams cancelled because their client stopped reading.
    pub stalled: AtomicU64,
}

/// A copy of [`Stats`] for JSON.
#[derive(Debug, Serialize)]
pub(crate) struct StatsSnapshot {
    started: u64,
    finished: u64,
    cancelled: u64,
    timed_out: u64,
    rejected: u64,
    abandoned: u64,
    panicked: u64,
    active: u64,
    stalled: u64,
    slots: usize,
    threads: usize,
}

/// The render threads with their scheduler, slots and counters.
pub(crate) struct Engine {
    pool: rayon::ThreadPool,
    scheduler: Arc<Scheduler>,
    builds: Arc<BuildPermits>,
    slots: Arc<Semaphore>,
    slot_count: usize,
    max_time: Duration,
    stats: Arc<Stats>,
}

/// A taken slot: the right to run one job. Given back when the job ends (not when the request
/// is answered), so a job that is still winding down after a time-out keeps its slot.
pub(crate) struct Ticket {
    _permit: OwnedSemaphorePermit,
}

impl Engine {
    /// `threads` render threads, `slots` concurrent jobs, each allowed `max_time`, and at most
    /// `builds` scenes parsed and built at once.
    pub(crate) fn new(
        threads: usize,
        slots: usize,
        builds: usize,
        max_time: Duration,
    ) -> anyhow::Result<Self> {
        let threads = threads.max(1);
        // a rayon pool, so that a build's own parallel steps stay on these threads (they run
        // on the thread of the build, as the others are busy with their own units)
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("sahne-render-{i}"))
            .build()?;
        let scheduler = Arc::new(Scheduler::default());
        for _ in 0..threads {
            let s = scheduler.clone();
            pool.spawn(move || s.work());
        }
        let slot_count = slots.max(1);
        Ok(Engine {
            pool,
            scheduler,
            builds: BuildPermits::new(builds),
            slots: Arc::new(Semaphore::new(slot_count)),
            slot_count,
            max_time,
            stats: Arc::default(),
        })
    }

    /// Takes a free slot, or answers 429 at once when there is none.
    pub(crate) fn admit(&self) -> Result<Ticket, ApiError> {
        match self.slots.clone().try_acquire_owned() {
            Ok(permit) => Ok(Ticket { _permit: permit }),
            Err(_) => {
                self.stats.rejected.fetch_add(1, Ordering::Relaxed);
                Err(ApiError::new(
                    StatusCode::TOO_MANY_REQUESTS,
                    "busy",
                    format!(
                        "the server is already running {} renders, its limit; try again shortly",
                        self.slot_count
                    ),
                )
                .with("limit", self.slot_count)
                .retry_after(1))
            }
        }
    }

    /// The time limit of one job.
    pub(crate) fn max_time(&self) -> Duration {
        self.max_time
    }

    /// The counters.
    pub(crate) fn stats(&self) -> &Arc<Stats> {
        &self.stats
    }

    /// The counters, copied.
    pub(crate) fn snapshot(&self) -> StatsSnapshot {
        let s = &*self.stats;
        let get = |a: &AtomicU64| a.load(Ordering::Relaxed);
        StatsSnapshot {
            started: get(&s.started),
            finished: get(&s.finished),
            cancelled: get(&s.cancelled),
            timed_out: get(&s.timed_out),
            rejected: get(&s.rejected),
            abandoned: get(&s.abandoned),
            panicked: get(&s.panicked),
            active: get(&s.active),
            stalled: get(&s.stalled),
            slots: self.slot_count,
            threads: self.pool.current_num_threads(),
        }
    }

    /// Starts `work` on the pool without waiting for it. `work` returns `None` when it stopped
    /// because the flag was raised. The returned receiver has its result (an `Err` holds the
    /// message of a panic).
    pub(crate) fn spawn<T: Send + 'static>(
        &self,
        ticket: Ticket,
        cancel: Arc<AtomicBool>,
        work: impl FnOnce(&AtomicBool) -> Option<T> + Send + 'static,
    ) -> oneshot::Receiver<Result<Option<T>, String>> {
        let (tx, rx) = oneshot::channel();
        let stats = self.stats.clone();
        stats.started.fetch_add(1, Ordering::Relaxed);
        stats.active.fetch_add(1, Ordering::Relaxed);
        self.scheduler.submit(OneShot::new(
            Box::new(move || {
                let _slot = ticket;
                let result = std::panic::catch_unwind(AssertUnwindSafe(|| work(&cancel)));
                let counter = match &result {
                    Ok(Some(_)) => &stats.finished,
                    Ok(None) => &stats.cancelled,
                    Err(_) => &stats.panicked,
                };
                counter.fetch_add(1, Ordering::Relaxed);
                stats.active.fetch_sub(1, Ordering::Relaxed);
                // the request may be gone; then nobody wants the result
                let _ = tx.send(result.map_err(|p| panic_message(&*p)));
            }),
            Some(self.builds.clone()),
        ));
        rx
    }

    /// Starts a render on the threads without waiting for it: `prepare` builds the scene (at
    /// most the engine's number of builds at once), then the passes go into `sink`.
    pub(crate) fn render(
        &self,
        ticket: Ticket,
        cancel: Arc<AtomicBool>,
        prepare: Prepare,
        sink: Box<dyn Sink>,
    ) {
        let job = RenderJob::new(
            ticket,
            cancel,
            prepare,
            sink,
            self.stats.clone(),
            self.builds.clone(),
            Arc::downgrade(&self.scheduler),
        );
        self.scheduler.submit(job);
    }

    /// Wakes the render threads: a job may have work ready (a stream's client read its queue).
    pub(crate) fn notify(&self) {
        self.scheduler.notify();
    }

    /// Runs `work` on the pool and waits for it within the time limit. Dropping the returned
    /// future (the client went away) cancels the work.
    pub(crate) async fn run<T: Send + 'static>(
        &self,
        ticket: Ticket,
        work: impl FnOnce(&AtomicBool) -> Option<T> + Send + 'static,
    ) -> Result<T, ApiError> {
        let mut guard = CancelGuard::new(self.stats.clone());
        let rx = self.spawn(ticket, guard.flag(), work);
        let outcome = tokio::time::timeout(self.max_time, rx).await;
        match outcome {
            Ok(Ok(Ok(Some(value)))) => {
                guard.disarm();
                Ok(value)
            }
            Ok(Ok(Ok(None))) => {
                guard.disarm();
                Err(ApiError::internal("a job stopped as cancelled while its request waited"))
            }
            Ok(Ok(Err(panic))) => {
                guard.disarm();
                Err(ApiError::internal(&format!("a render job panicked: {panic}")))
            }
            Ok(Err(_)) => {
                guard.disarm();
                Err(ApiError::internal("a render job ended without an answer"))
            }
            Err(_) => {
                guard.timed_out();
                Err(self.timeout_error())
            }
        }
    }

    /// Waits, within the time limit, for the answer a job sends through `rx`; past the limit
    /// the job is cancelled and the answer is 503. Dropping the returned future (the client
    /// went away) cancels the job through `guard`.
    pub(crate) async fn answer<T>(
        &self,
        mut guard: CancelGuard,
        rx: oneshot::Receiver<Result<T, ApiError>>,
    ) -> Result<T, ApiError> {
        match tokio::time::timeout(self.max_time, rx).await {
            Ok(Ok(answer)) => {
                guard.disarm();
                answer
            }
            Ok(Err(_)) => {
                guard.disarm();
                Err(ApiError::internal("a render job ended without an answer"))
            }
            Err(_) => {
                guard.timed_out();
                Err(self.timeout_error())
            }
        }
    }

    /// The 503 answer for a job past the time limit.
    pub(crate) fn timeout_error(&self) -> ApiError {
        self.stats.timed_out.fetch_add(1, Ordering::Relaxed);
        ApiError::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "timeout",
            format!(
                "the render took longer than this server's limit of {:.1} s and was stopped; \
                 ask for fewer pixels or samples",
                self.max_time.as_secs_f64()
            ),
        )
        .with("limit_seconds", self.max_time.as_secs_f64())
    }
}

/// Raises a job's cancel flag when dropped, unless disarmed: a request future that is dropped
/// before its answer is ready (the client closed the connection) stops its render this way.
pub(crate) struct CancelGuard {
    flag: Arc<AtomicBool>,
    stats: Arc<Stats>,
    armed: bool,
}

impl CancelGuard {
    /// A guard over a new, lowered flag.
    pub(crate) fn new(stats: Arc<Stats>) -> Self {
        CancelGuard { flag: Arc::new(AtomicBool::new(false)), stats, armed: true }
    }

    /// The flag, for the job to watch.
    pub(crate) fn flag(&self) -> Arc<AtomicBool> {
        self.flag.clone()
    }

    /// The job ended and its answer was taken: nothing to cancel.
    pub(crate) fn disarm(&mut self) {
        self.armed = false;
    }

    /// The time ran out: raises the flag now; not counted as a client that went away.
    pub(crate) fn timed_out(&mut self) {
        self.flag.store(true, Ordering::Relaxed);
        self.armed = false;
    }
}

impl Drop for Engine {
    fn drop(&mut self) {
        // the threads leave their loops once their unit ends; the pool then winds down
        self.scheduler.stop();
    }
}

impl Drop for CancelGuard {
    fn drop(&mut self) {
        if self.armed {
            self.flag.store(true, Ordering::Relaxed);
            self.stats.abandoned.fetch_add(1, Ordering::Relaxed);
        }
    }
}

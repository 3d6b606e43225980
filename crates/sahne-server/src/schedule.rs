//! The render threads' scheduler: jobs take turns, one unit of work (a scene to build, a tile
//! of a pass) at a time, so that one big render cannot make a small one wait for it.
//!
//! The running jobs stand in a ring. A free thread walks the ring from where the last one
//! stopped and takes one unit from the first job that has one ready; the job goes to the back of
//! the ring. With two jobs on one thread the units alternate: a 16 x 16 render waits for one
//! tile of a 4096 x 4096 one, not for all of it. A job with nothing ready now (its pass's last
//! tiles are being rendered, its client is not reading) is passed over, and threads with nothing
//! to take sleep until a job has news (or, at the latest, [`POLL`]).

use std::collections::VecDeque;
use std::panic::AssertUnwindSafe;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::Duration;

/// One unit of a job's work, run on a render thread outside every lock.
pub(crate) type Unit = Box<dyn FnOnce() + Send>;

/// What a job answers when a thread asks it for work.
pub(crate) enum Take {
    /// This unit; the job stays in the ring.
    Run(Unit),
    /// Nothing now, maybe later: the job stays in the ring.
    Wait,
    /// Nothing ever again: the job leaves the ring.
    Finished,
}

/// Work that the scheduler hands out in units.
pub(crate) trait Job: Send + Sync {
    /// Claims the next unit, if one is ready. Called with the scheduler's lock held, so it must
    /// be quick and must not call back into the scheduler.
    fn take(self: Arc<Self>) -> Take;
}

/// The longest a thread with nothing to do sleeps before it asks the jobs again: a job can
/// become ready without telling (a stream's client read its queue), and is then served within
/// this time.
pub(crate) const POLL: Duration = Duration::from_millis(20);

/// The ring of jobs and the threads' bell.
#[derive(Default)]
pub(crate) struct Scheduler {
    ring: Mutex<Ring>,
    bell: Condvar,
}

#[derive(Default)]
struct Ring {
    jobs: VecDeque<Arc<dyn Job>>,
    stop: bool,
}

impl Scheduler {
    fn lock(&self) -> MutexGuard<'_, Ring> {
        self.ring.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Puts a job at the back of the ring.
    pub(crate) fn submit(&self, job: Arc<dyn Job>) {
        self.lock().jobs.push_back(job);
        self.bell.notify_all();
    }

    /// A job may have work ready now: wakes the sleeping threads. Taking the lock first means a
    /// thread that just found nothing is already asleep, so it cannot miss the news.
    pub(crate) fn notify(&self) {
        drop(self.lock());
        self.bell.notify_all();
    }

    /// Lets the threads end once they finish their unit.
    pub(crate) fn stop(&self) {
        self.lock().stop = true;
        self.bell.notify_all();
    }

    /// The next unit to run, or `None` when the scheduler stops.
    fn next(&self) -> Option<Unit> {
        let mut ring = self.lock();
        loop {
            if ring.stop {
                return None;
            }
            for _ in 0..ring.jobs.len() {
                let Some(job) = ring.jobs.pop_front() else { break };
                match job.clone().take() {
                    Take::Run(unit) => {
                        ring.jobs.push_back(job);
                        return Some(unit);
                    }
                    Take::Wait => ring.jobs.push_back(job),
                    Take::Finished => {}
                }
            }
            ring = self.bell.wait_timeout(ring, POLL).unwrap_or_else(|e| e.into_inner()).0;
        }
    }

    /// A render thread's life: units until the scheduler stops. A unit that panics is a bug of
    /// the job, which reports it itself; the thread goes on.
    pub(crate) fn work(&self) {
        while let Some(unit) = self.next() {
            let _ = std::panic::catch_unwind(AssertUnwindSafe(unit));
        }
    }
}

/// Builds that may run at the same time, over all jobs: parsing and building are where a
/// hostile file takes its memory, so they are bounded apart from the renders.
pub(crate) struct BuildPermits {
    running: AtomicUsize,
    max: usize,
}

impl BuildPermits {
    /// At most `max` (at least 1) builds at once.
    pub(crate) fn new(max: usize) -> Arc<Self> {
        Arc::new(BuildPermits { running: AtomicUsize::new(0), max: max.max(1) })
    }

    pub(crate) fn try_take(&self) -> bool {
        self.running
            .fetch_update(Ordering::AcqRel, Ordering::Acquire, |n| (n < self.max).then_some(n + 1))
            .is_ok()
    }

    pub(crate) fn give_back(&self) {
        self.running.fetch_sub(1, Ordering::AcqRel);
    }
}

/// A job of one unit (a check): runs once, then leaves the ring. With permits, it waits for
/// one (it parses and builds a scene) and gives it back when done.
pub(crate) struct OneShot {
    unit: Mutex<Option<Unit>>,
    permits: Option<Arc<BuildPermits>>,
}

impl OneShot {
    /// The job that runs `unit`, when one of `permits` is free (at once without them).
    pub(crate) fn new(unit: Unit, permits: Option<Arc<BuildPermits>>) -> Arc<Self> {
        Arc::new(OneShot { unit: Mutex::new(Some(unit)), permits })
    }
}

impl Job for OneShot {
    fn take(self: Arc<Self>) -> Take {
        let mut slot = self.unit.lock().unwrap_or_else(|e| e.into_inner());
        if slot.is_none() {
            return Take::Finished;
        }
        let permits = self.permits.clone();
        if permits.as_ref().is_some_and(|p| !p.try_take()) {
            return Take::Wait;
        }
        let Some(unit) = slot.take() else { return Take::Finished };
        Take::Run(Box::new(move || {
            // given back even when the unit panics
            struct GiveBack(Option<Arc<BuildPermits>>);
            impl Drop for GiveBack {
                fn drop(&mut self) {
                    if let Some(p) = &self.0 {
                        p.give_back();
                    }
                }
            }
            let _back = GiveBack(permits);
            unit();
        }))
    }
}

#[cfg(test)]
mod tests {
    use std::sync::atomic::{AtomicUsize, Ordering};

    use super::*;

    /// A job of `units` units that records, in `log`, its name for each unit run.
    struct Counted {
        name: char,
        left: AtomicUsize,
        log: Arc<Mutex<String>>,
    }

    impl Job for Counted {
        fn take(self: Arc<Self>) -> Take {
            if self.left.load(Ordering::Relaxed) == 0 {
                return Take::Finished;
            }
            self.left.fetch_sub(1, Ordering::Relaxed);
            let me = self.clone();
            Take::Run(Box::new(move || me.log.lock().unwrap().push(me.name)))
        }
    }

    #[test]
    fn jobs_take_turns_unit_by_unit() {
        let s = Arc::new(Scheduler::default());
        let log = Arc::new(Mutex::new(String::new()));
        let job = |name, units| {
            Arc::new(Counted { name, left: AtomicUsize::new(units), log: log.clone() })
        };
        s.submit(job('B', 6));
        s.submit(job('s', 2));
        let (done_tx, done_rx) = std::sync::mpsc::channel();
        s.submit(OneShot::new(Box::new(move || done_tx.send(()).unwrap()), None));
        let worker = {
            let s = s.clone();
            std::thread::spawn(move || s.work())
        };
        done_rx.recv_timeout(Duration::from_secs(5)).unwrap();
        let deadline = std::time::Instant::now() + Duration::from_secs(5);
        while log.lock().unwrap().len() < 8 && std::time::Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(1));
        }
        s.stop();
        worker.join().unwrap();
        // the small job's two units come among the big one's first, not after all six
        assert_eq!(*log.lock().unwrap(), "BsBsBBBB");
    }
}

//! A render as a job of the scheduler: first one unit that parses and builds the scene, then
//! the core's pass schedule, one unit per tile per pass, each continuing the film's sums
//! (`sahne_core::render::render_onto`). `/api/render` and `/api/render/stream` are the same job
//! with a different [`Sink`], so the stream's last frame is the `/api/render` image.

use std::ops::Range;
use std::panic::AssertUnwindSafe;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard, Weak};
use std::time::{Duration, Instant};

use axum::http::StatusCode;
use sahne_core::film::{Film, Tile, TileSums};
use sahne_core::render::{render_onto, Passes, RenderStats, Strata};
use sahne_scene::Built;

use crate::engine::{Stats, Ticket};
use crate::error::{panic_message, ApiError};
use crate::schedule::{BuildPermits, Job, Scheduler, Take, Unit};

/// What a render tells its request. Called with the job's lock held, one call at a time.
pub(crate) trait Sink: Send {
    /// The scene was built: the render begins. `false`: nobody listens any more.
    fn start(&mut self, built: &Built, passes: &Passes, tiles: usize) -> bool;
    /// A tile holds one more pass (`pass` counts from 0). `false`: nobody listens any more.
    fn tile(&mut self, pass: usize, sums: &TileSums) -> bool;
    /// Whether the sink can take more tiles now (a stream's queue has room).
    fn ready(&mut self) -> bool;
    /// The last pass is in: the image is the film's. `started` is when the job began.
    fn done(&mut self, film: Film, stats: RenderStats, started: Instant);
    /// The job failed before or while rendering (a refused scene, a bug).
    fn failed(&mut self, error: ApiError);
}

/// Turns a scene sent with a request into a built scene, or the answer refusing it.
pub(crate) type Prepare = Box<dyn FnOnce() -> Result<Built, ApiError> + Send>;

/// The render job.
pub(crate) struct RenderJob {
    state: Mutex<State>,
    cancel: Arc<AtomicBool>,
    stats: Arc<Stats>,
    builds: Arc<BuildPermits>,
    scheduler: Weak<Scheduler>,
    started: Instant,
    rays: AtomicU64,
}

enum Phase {
    /// Waiting for a build permit.
    Queued(Prepare),
    /// Its build unit runs.
    Building,
    /// Passes over the tiles.
    Rendering(Box<Render>),
    /// Over; the ticket is given back.
    Over,
}

struct State {
    phase: Phase,
    sink: Box<dyn Sink>,
    /// The render slot, held until the job is over.
    ticket: Option<Ticket>,
}

/// The film and where the passes are.
struct Render {
    built: Arc<Built>,
    film: Film,
    passes: Vec<Range<u32>>,
    tiles: Arc<Vec<Tile>>,
    pass: usize,
    next_tile: usize,
    in_flight: usize,
    tiles_done: usize,
    /// Since when the sink has refused tiles, if it does.
    stalled_since: Option<Instant>,
}

/// How a job ended, for the counters.
enum End {
    Finished,
    Cancelled,
    Panicked,
}

impl RenderJob {
    /// The job of building with `prepare` and rendering into `sink`; `cancel` stops it.
    pub(crate) fn new(
        ticket: Ticket,
        cancel: Arc<AtomicBool>,
        prepare: Prepare,
        sink: Box<dyn Sink>,
        stats: Arc<Stats>,
        builds: Arc<BuildPermits>,
        scheduler: Weak<Scheduler>,
    ) -> Arc<Self> {
        stats.started.fetch_add(1, Ordering::Relaxed);
        stats.active.fetch_add(1, Ordering::Relaxed);
        Arc::new(RenderJob {
            state: Mutex::new(State { phase: Phase::Queued(prepare), sink, ticket: Some(ticket) }),
            cancel,
            stats,
            builds,
            scheduler,
            started: Instant::now(),
            rays: AtomicU64::new(0),
        })
    }

    fn lock(&self) -> MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Ends the job: counts it, gives its slot back, and wakes the threads (the ring changed).
    fn end(&self, state: &mut State, how: End) {
        if matches!(state.phase, Phase::Over) {
            return;
        }
        state.phase = Phase::Over;
        state.ticket = None;
        let counter = match how {
            End::Finished => &self.stats.finished,
            End::Cancelled => &self.stats.cancelled,
            End::Panicked => &self.stats.panicked,
        };
        counter.fetch_add(1, Ordering::Relaxed);
        self.stats.active.fetch_sub(1, Ordering::Relaxed);
    }

    fn wake(&self) {
        if let Some(s) = self.scheduler.upgrade() {
            s.notify();
        }
    }

    /// The build unit: prepares the scene, then sets up the film and the passes.
    fn build(self: Arc<Self>, prepare: Prepare) {
        let result = std::panic::catch_unwind(AssertUnwindSafe(prepare));
        self.builds.give_back();
        let mut state = self.lock();
        match result {
            Ok(Ok(built)) => {
                if self.cancel.load(Ordering::Relaxed) {
                    self.end(&mut state, End::Cancelled);
                } else {
                    let s = built.settings;
                    let passes = Passes::new(s.samples);
                    let tiles = Tile::grid(s.width, s.height, s.tile_size);
                    if state.sink.start(&built, &passes, tiles.len()) {
                        state.phase = Phase::Rendering(Box::new(Render {
                            film: Film::new(s.width, s.height),
                            built: Arc::new(built),
                            passes: passes.ranges().collect(),
                            tiles: Arc::new(tiles),
                            pass: 0,
                            next_tile: 0,
                            in_flight: 0,
                            tiles_done: 0,
                            stalled_since: None,
                        }));
                    } else {
                        self.end(&mut state, End::Cancelled);
                    }
                }
            }
            Ok(Err(refused)) => {
                state.sink.failed(refused);
                self.end(&mut state, End::Finished);
            }
            Err(panic) => {
                let message = format!("a render job panicked: {}", panic_message(&*panic));
                state.sink.failed(ApiError::internal(&message));
                self.end(&mut state, End::Panicked);
            }
        }
        drop(state);
        self.wake();
    }

    /// A tile unit: continues `sums` by the pass's samples, then puts them into the film.
    fn tile(self: Arc<Self>, built: Arc<Built>, mut sums: TileSums, samples: Range<u32>) {
        let b = &*built;
        let rendered = std::panic::catch_unwind(AssertUnwindSafe(|| {
            let s = &b.settings;
            render_onto(&b.scene, &b.integrator, s, &mut sums, samples, Strata::Whole, &self.cancel)
        }));
        drop(built);
        let mut guard = self.lock();
        let state = &mut *guard;
        let end = match (&mut state.phase, rendered) {
            (Phase::Rendering(r), Ok(rendered)) => {
                r.in_flight -= 1;
                if let Some(rays) = rendered {
                    self.rays.fetch_add(rays.rays, Ordering::Relaxed);
                    r.film.store(&sums);
                    r.tiles_done += 1;
                    if !state.sink.tile(r.pass, &sums) {
                        self.cancel.store(true, Ordering::Relaxed);
                    }
                }
                if self.cancel.load(Ordering::Relaxed) {
                    (r.in_flight == 0).then_some(End::Cancelled)
                } else if r.next_tile == r.tiles.len() && r.in_flight == 0 {
                    // the pass is complete: on to the next, or the end
                    r.pass += 1;
                    r.next_tile = 0;
                    (r.pass == r.passes.len()).then(|| {
                        let film = std::mem::replace(&mut r.film, Film::new(0, 0));
                        let rays = self.rays.load(Ordering::Relaxed);
                        let stats = RenderStats { rays, tiles: r.tiles_done };
                        state.sink.done(film, stats, self.started);
                        End::Finished
                    })
                } else {
                    None
                }
            }
            (_, Ok(_)) => None,
            (_, Err(panic)) => {
                let message = format!("a render job panicked: {}", panic_message(&*panic));
                state.sink.failed(ApiError::internal(&message));
                Some(End::Panicked)
            }
        };
        if let Some(how) = end {
            self.end(state, how);
        }
        drop(guard);
        self.wake();
    }
}

impl Job for RenderJob {
    fn take(self: Arc<Self>) -> Take {
        let mut guard = self.lock();
        let state = &mut *guard;
        let cancelled = self.cancel.load(Ordering::Relaxed);
        match &state.phase {
            Phase::Over => return Take::Finished,
            Phase::Building => return Take::Wait,
            Phase::Queued(_) if cancelled => {
                self.end(state, End::Cancelled);
                return Take::Finished;
            }
            Phase::Queued(_) => {
                if !self.builds.try_take() {
                    return Take::Wait;
                }
                let Phase::Queued(prepare) = std::mem::replace(&mut state.phase, Phase::Building)
                else {
                    return Take::Wait;
                };
                drop(guard);
                return Take::Run(Box::new(move || self.build(prepare)));
            }
            Phase::Rendering(_) => {}
        }
        let ready = state.sink.ready();
        let Phase::Rendering(r) = &mut state.phase else { return Take::Wait };
        if cancelled {
            if r.in_flight > 0 {
                return Take::Wait;
            }
            self.end(state, End::Cancelled);
            return Take::Finished;
        }
        if r.next_tile == r.tiles.len() {
            return Take::Wait;
        }
        if !ready {
            // a client that stopped reading: give its slot back after a while
            let since = *r.stalled_since.get_or_insert_with(Instant::now);
            if since.elapsed() > STALL_LIMIT {
                self.cancel.store(true, Ordering::Relaxed);
                self.stats.stalled.fetch_add(1, Ordering::Relaxed);
                let why = "the client stopped reading the stream; its render was stopped";
                state.sink.failed(ApiError::new(StatusCode::REQUEST_TIMEOUT, "stalled", why));
            }
            return Take::Wait;
        }
        r.stalled_since = None;
        let tile = r.tiles[r.next_tile];
        // the grid is the film's own, so its tiles always fit and have one count
        let Some(sums) = r.film.tile_sums(&tile) else { return Take::Wait };
        r.next_tile += 1;
        r.in_flight += 1;
        let samples = r.passes[r.pass].clone();
        let built = r.built.clone();
        drop(guard);
        let unit: Unit = Box::new(move || self.tile(built, sums, samples));
        Take::Run(unit)
    }
}

/// How long a sink may refuse tiles ([`Sink::ready`] false) before its job is cancelled: a
/// stream whose client stopped reading frees its slot after this.
pub(crate) const STALL_LIMIT: Duration = Duration::from_secs(5);

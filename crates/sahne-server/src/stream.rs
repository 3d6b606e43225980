//! `POST /api/render/stream`: a progressive render as server-sent events. The image is
//! rendered by the core's pass schedule (`sahne_core::render::Passes`: 1, 2, 4, 8, 16, 32, 48,
//! ... samples up to `samples`); as each tile gets a pass it is sent with the mean of all its
//! samples so far, so a viewer shows a noisy image at once and a clean one at the end. It is the
//! same job as `/api/render` with another sink, so the last pass's tiles are, byte for byte, the
//! pixels of the `/api/render` PNG.
//!
//! Events: `start` (size and tile count), `tile` (one per tile per pass), then `done` (stats) or
//! `error` (the render failed or ran out of time). A scene that does not parse or build is
//! answered before the stream starts, as a plain JSON error with its status.

use std::convert::Infallible;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use axum::extract::{Request, State};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use base64::Engine as _;
use serde_json::{json, Value};
use tokio::sync::mpsc;
use tokio::time::Instant as TokioInstant;

use sahne_core::film::{Film, TileSums};
use sahne_core::render::{Passes, RenderStats};
use sahne_scene::Built;

use crate::api::query;
use crate::engine::CancelGuard;
use crate::error::ApiError;
use crate::input::read_scene;
use crate::job::{Prepare, Sink};
use crate::prepare::build;
use crate::AppState;

/// What the render job tells the request.
enum Msg {
    /// The scene built; the stream starts with this event.
    Start(Value),
    /// A tile event's data.
    Tile(String),
    /// The last event: stats.
    Done(Value),
    /// The job failed: before the stream started, the answer; after, an `error` event.
    Refused(ApiError),
}

/// Tile events waiting to be sent: past this many the job hands out no more tiles until the
/// client reads, so a slow client slows its render down instead of filling the memory (and a
/// client that stops reading has its job cancelled, see `job::STALL_LIMIT`).
const QUEUE: usize = 64;

/// Where the stream's job puts its events. The channel itself is unbounded, so a message is
/// never lost and a render thread never blocks on it; `queued` counts what the request has not
/// taken yet, which [`Sink::ready`] bounds.
struct StreamSink {
    tx: mpsc::UnboundedSender<Msg>,
    queued: Arc<AtomicUsize>,
    /// Exposure and tone map of the scene: the tiles are what the PNG shows.
    display: sahne_core::film::tone::Display,
    /// The reading's warnings (a POV-Ray scene's), put here by the job's preparation.
    warnings: Arc<Mutex<Vec<Value>>>,
}

impl StreamSink {
    fn send(&self, msg: Msg) -> bool {
        self.queued.fetch_add(1, Ordering::Relaxed);
        self.tx.send(msg).is_ok()
    }
}

impl Sink for StreamSink {
    fn start(&mut self, built: &Built, passes: &Passes, tiles: usize) -> bool {
        self.display = built.display;
        let s = &built.settings;
        // a poisoned lock is a panic elsewhere, already answered; the stream goes on without
        let warnings = self.warnings.lock().map(|w| w.clone()).unwrap_or_default();
        self.send(Msg::Start(json!({
            "width": s.width, "height": s.height, "samples": s.samples,
            "tiles": tiles, "passes": passes.ends(), "warnings": warnings,
        })))
    }

    fn tile(&mut self, pass: usize, t: &TileSums) -> bool {
        let tile = t.tile;
        let data = json!({
            "x0": tile.x0, "y0": tile.y0, "x1": tile.x1, "y1": tile.y1,
            "samples": t.samples, "pass": pass,
            "rgba": base64::engine::general_purpose::STANDARD.encode(t.rgba8_shown(&self.display)),
        });
        self.send(Msg::Tile(data.to_string()))
    }

    fn ready(&mut self) -> bool {
        self.queued.load(Ordering::Relaxed) < QUEUE && !self.tx.is_closed()
    }

    fn done(&mut self, film: Film, stats: RenderStats, started: Instant) {
        self.send(Msg::Done(json!({
            "width": film.width(), "height": film.height(),
            "samples": film.sample_range().1, "tiles": stats.tiles, "rays": stats.rays,
            "millis": started.elapsed().as_millis() as u64,
        })));
    }

    fn failed(&mut self, error: ApiError) {
        self.send(Msg::Refused(error));
    }
}

/// `POST /api/render/stream`.
pub(crate) async fn stream_handler(State(state): State<Arc<AppState>>, req: Request) -> Response {
    match start(state, req).await {
        Ok(res) => res,
        Err(e) => e.into_response(),
    }
}

async fn start(state: Arc<AppState>, req: Request) -> Result<Response, ApiError> {
    let q = query(&req)?;
    if q.format.is_some() {
        return Err(ApiError::bad_request("bad_query", "the stream sends RGBA tiles; no `format`"));
    }
    let ticket = state.engine.admit()?;
    let input = read_scene(req, &state.limits).await?;
    let limits = state.limits.clone();
    let deadline = TokioInstant::now() + state.engine.max_time();
    let guard = CancelGuard::new(state.engine.stats().clone());
    let (tx, mut rx) = mpsc::unbounded_channel::<Msg>();
    let queued = Arc::new(AtomicUsize::new(0));
    let warnings = Arc::new(Mutex::new(Vec::new()));
    let found = warnings.clone();
    let prepare: Prepare = Box::new(move || {
        build(&input, &q, &limits).map(|(built, w)| {
            if let Ok(mut slot) = found.lock() {
                *slot = w;
            }
            built
        })
    });
    let sink = StreamSink { tx, queued: queued.clone(), display: Default::default(), warnings };
    state.engine.render(ticket, guard.flag(), prepare, Box::new(sink));
    // wait for the first message, so that a refused scene gets its own status, not a stream
    let first = match tokio::time::timeout_at(deadline, rx.recv()).await {
        Ok(Some(Msg::Start(v))) => v,
        Ok(Some(Msg::Refused(e))) => {
            let mut guard = guard;
            guard.disarm();
            return Err(e);
        }
        Ok(Some(_)) => return Err(ApiError::internal("a stream did not begin with `start`")),
        Ok(None) => {
            let mut guard = guard;
            guard.disarm();
            return Err(ApiError::internal("a stream job ended without an answer"));
        }
        Err(_) => {
            let mut guard = guard;
            guard.timed_out();
            return Err(state.engine.timeout_error());
        }
    };
    queued.fetch_sub(1, Ordering::Relaxed);
    let events = Events { rx, queued, guard, deadline, state, first: Some(first), over: false };
    let stream = futures_util::stream::unfold(events, |mut ev| async move {
        let event = ev.next().await?;
        Some((Ok::<_, Infallible>(event), ev))
    });
    Ok(Sse::new(stream).keep_alive(KeepAlive::default()).into_response())
}

/// The stream's state. Dropping it (the client went away) drops the guard, which cancels the
/// render; the job also stops when it can no longer send.
struct Events {
    rx: mpsc::UnboundedReceiver<Msg>,
    queued: Arc<AtomicUsize>,
    guard: CancelGuard,
    deadline: TokioInstant,
    state: Arc<AppState>,
    first: Option<Value>,
    over: bool,
}

impl Events {
    async fn next(&mut self) -> Option<Event> {
        if self.over {
            return None;
        }
        if let Some(v) = self.first.take() {
            return Some(Event::default().event("start").data(v.to_string()));
        }
        let msg = tokio::time::timeout_at(self.deadline, self.rx.recv()).await;
        if let Ok(Some(_)) = msg {
            // room in the queue again: the job may hand out tiles
            self.queued.fetch_sub(1, Ordering::Relaxed);
            self.state.engine.notify();
        }
        match msg {
            Ok(Some(Msg::Tile(data))) => Some(Event::default().event("tile").data(data)),
            Ok(Some(Msg::Done(v))) => {
                self.over = true;
                self.guard.disarm();
                Some(Event::default().event("done").data(v.to_string()))
            }
            Ok(Some(Msg::Refused(e))) => {
                self.over = true;
                self.guard.disarm();
                Some(error_event(&e))
            }
            Ok(Some(Msg::Start(_))) => {
                self.over = true;
                self.guard.disarm();
                Some(error_event(&ApiError::internal("a stream sent `start` twice")))
            }
            Ok(None) => {
                self.over = true;
                self.guard.disarm();
                Some(error_event(&ApiError::internal("a stream job ended without `done`")))
            }
            Err(_) => {
                self.over = true;
                self.guard.timed_out();
                Some(error_event(&self.state.engine.timeout_error()))
            }
        }
    }
}

/// An `error` event: the JSON body the same failure would have as a plain answer, plus its
/// status.
fn error_event(e: &ApiError) -> Event {
    let mut body = e.body();
    body["status"] = e.status().as_u16().into();
    Event::default().event("error").data(body.to_string())
}

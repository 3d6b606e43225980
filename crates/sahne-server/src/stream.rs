//! `POST /api/render/stream`: a progressive render as server-sent events. The image is
//! rendered in passes of growing sample counts (1, 4, 16, ... up to `samples`); after each
//! pass every tile is sent with the average of all its samples so far, so a viewer shows a
//! noisy image at once and a clean one at the end.
//!
//! Events: `start` (size and tile count), `tile` (one per tile per pass), then `done` (stats) or
//! `error` (the render failed or ran out of time). A scene that does not parse or build is
//! answered before the stream starts, as a plain JSON error with its status.

use std::convert::Infallible;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use axum::extract::{Request, State};
use axum::response::sse::{Event, KeepAlive, Sse};
use axum::response::{IntoResponse, Response};
use base64::Engine as _;
use rayon::prelude::*;
use serde_json::{json, Value};
use tokio::sync::mpsc;
use tokio::time::Instant as TokioInstant;

use sahne_core::film::Tile;
use sahne_core::math::Rgb;
use sahne_core::render::render_tile_cancellable;
use sahne_scene::Built;

use crate::api::query;
use crate::engine::CancelGuard;
use crate::error::ApiError;
use crate::input::read_scene;
use crate::prepare::prepare;
use crate::AppState;

/// What the render job tells the request.
enum Msg {
    /// The scene built; the stream starts with this event.
    Start(Value),
    /// A tile event's data.
    Tile(String),
    /// The last event: stats.
    Done(Value),
    /// The scene was refused before the stream started.
    Refused(ApiError),
}

/// Tiles of a pass waiting to be sent; few, so a slow client slows the render down instead of
/// filling the memory.
const QUEUE: usize = 64;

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
    let input = read_scene(req, state.limits.max_request_bytes).await?;
    let ticket = state.engine.admit()?;
    let limits = state.limits.clone();
    let deadline = TokioInstant::now() + state.engine.max_time();
    let guard = CancelGuard::new(state.engine.stats().clone());
    let (tx, mut rx) = mpsc::channel::<Msg>(QUEUE);
    let done = state.engine.spawn(ticket, guard.flag(), move |cancel| {
        let desc = match prepare(&input, &q, &limits) {
            Ok(d) => d,
            Err(e) => return tx.blocking_send(Msg::Refused(e)).ok(),
        };
        let built = match sahne_scene::build(desc, &input.assets, &input.file) {
            Ok(b) => b,
            Err(e) => return tx.blocking_send(Msg::Refused(ApiError::scene(&e))).ok(),
        };
        progressive(&built, cancel, &tx)
    });
    // wait for the first message, so that a refused scene gets its own status, not a stream
    let first = match tokio::time::timeout_at(deadline, rx.recv()).await {
        Ok(Some(Msg::Start(v))) => v,
        Ok(Some(Msg::Refused(e))) => return Err(e),
        Ok(Some(_)) => return Err(ApiError::internal("a stream did not begin with `start`")),
        Ok(None) => return Err(finished_without_answer(done).await),
        Err(_) => {
            let mut guard = guard;
            guard.timed_out();
            return Err(state.engine.timeout_error());
        }
    };
    let events = Events { rx, guard, deadline, state, first: Some(first), over: false };
    let stream = futures_util::stream::unfold(events, |mut ev| async move {
        let event = ev.next().await?;
        Some((Ok::<_, Infallible>(event), ev))
    });
    Ok(Sse::new(stream).keep_alive(KeepAlive::default()).into_response())
}

/// The job ended without a message: it panicked (the message is in its result) or was
/// cancelled.
async fn finished_without_answer(
    done: tokio::sync::oneshot::Receiver<Result<Option<()>, String>>,
) -> ApiError {
    match done.await {
        Ok(Err(panic)) => ApiError::internal(&format!("a stream job panicked: {panic}")),
        _ => ApiError::internal("a stream job ended without an answer"),
    }
}

/// The stream's state. Dropping it (the client went away) drops the guard, which cancels the
/// render; the job also stops when it can no longer send.
struct Events {
    rx: mpsc::Receiver<Msg>,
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
        match tokio::time::timeout_at(self.deadline, self.rx.recv()).await {
            Ok(Some(Msg::Tile(data))) => Some(Event::default().event("tile").data(data)),
            Ok(Some(Msg::Done(v))) => {
                self.over = true;
                self.guard.disarm();
                Some(Event::default().event("done").data(v.to_string()))
            }
            Ok(Some(Msg::Start(_) | Msg::Refused(_))) => {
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

/// The sample counts after each pass: 1, 4, 16, ... and finally `samples`.
fn passes(samples: u32) -> Vec<u32> {
    let mut out = Vec::new();
    let mut n = 1u32;
    while n < samples {
        out.push(n);
        n = n.saturating_mul(4);
    }
    out.push(samples.max(1));
    out
}

/// Renders `built` pass by pass, sending tiles through `tx`. `None` when cancelled or when the
/// client is gone.
fn progressive(built: &Built, cancel: &AtomicBool, tx: &mpsc::Sender<Msg>) -> Option<()> {
    let started = Instant::now();
    let settings = &built.settings;
    let tiles = Tile::grid(settings.width, settings.height, settings.tile_size);
    let passes = passes(settings.samples);
    let start = json!({
        "width": settings.width, "height": settings.height, "samples": settings.samples,
        "tiles": tiles.len(), "passes": passes,
    });
    tx.blocking_send(Msg::Start(start)).ok()?;
    let sums: Vec<Mutex<Vec<Rgb>>> =
        tiles.iter().map(|t| Mutex::new(vec![Rgb::BLACK; t.area()])).collect();
    let rays = AtomicU64::new(0);
    let mut from = 0;
    for (pass, &to) in passes.iter().enumerate() {
        let job = TilePass { built, from, to, pass, rays: &rays };
        let sent = tiles.par_iter().zip(&sums).try_for_each(|(tile, sum)| {
            let data = job.run(*tile, sum, cancel)?;
            tx.blocking_send(Msg::Tile(data)).ok()
        });
        if sent.is_none() {
            // a full stop: the client is gone or the time is up
            cancel.store(true, Ordering::Relaxed);
            return None;
        }
        from = to;
    }
    let done = json!({
        "width": settings.width, "height": settings.height, "samples": settings.samples,
        "tiles": tiles.len(), "rays": rays.load(Ordering::Relaxed),
        "millis": started.elapsed().as_millis() as u64,
    });
    tx.blocking_send(Msg::Done(done)).ok()
}

/// One pass over one tile: samples `from..to`, added to the tile's sums.
struct TilePass<'a> {
    built: &'a Built,
    from: u32,
    to: u32,
    pass: usize,
    rays: &'a AtomicU64,
}

impl TilePass<'_> {
    /// Renders and returns the tile event's JSON: the tile's bounds, the samples its pixels
    /// now average, and their sRGB RGBA8 bytes in base64, row by row. `None` when `cancel` was
    /// raised (it is read before each row).
    fn run(&self, tile: Tile, sum: &Mutex<Vec<Rgb>>, cancel: &AtomicBool) -> Option<String> {
        let b = self.built;
        let samples = self.from..self.to;
        let out =
            render_tile_cancellable(&b.scene, &b.integrator, &b.settings, tile, samples, cancel)?;
        self.rays.fetch_add(out.stats.rays, Ordering::Relaxed);
        let mut sum = sum.lock().ok()?;
        let mut rgba = Vec::with_capacity(tile.area() * 4);
        let inv = 1.0 / self.to as f32;
        for (acc, s) in sum.iter_mut().zip(&out.sums) {
            *acc += *s;
            let [r, g, b] = (*acc * inv).to_srgb8();
            rgba.extend_from_slice(&[r, g, b, 255]);
        }
        let data = json!({
            "x0": tile.x0, "y0": tile.y0, "x1": tile.x1, "y1": tile.y1,
            "samples": self.to, "pass": self.pass,
            "rgba": base64::engine::general_purpose::STANDARD.encode(&rgba),
        });
        Some(data.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_grow_by_four_and_end_at_the_sample_count() {
        assert_eq!(passes(1), vec![1]);
        assert_eq!(passes(4), vec![1, 4]);
        assert_eq!(passes(10), vec![1, 4, 10]);
        assert_eq!(passes(64), vec![1, 4, 16, 64]);
    }
}

//! `POST /api/render` (a scene in, an image out) and `POST /api/check` (a scene in, its
//! problems or a summary out).

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Instant;

use axum::extract::{Query, Request, State};
use axum::http::{header, HeaderMap, HeaderValue};
use axum::response::{IntoResponse, Response};
use axum::Json;
use serde_json::{json, Value};

use sahne_core::film::{Film, TileSums};
use sahne_core::render::{Passes, RenderStats};
use tokio::sync::oneshot;

use crate::engine::CancelGuard;
use crate::error::{problem_json, ApiError};
use crate::input::read_scene;
use crate::job::{Prepare, Sink};
use crate::prepare::{build, limit_problems, prepare, RenderQuery};
use crate::AppState;

/// The image formats `/api/render` answers with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum ImageKind {
    Png,
    Exr,
}

impl ImageKind {
    fn media_type(self) -> &'static str {
        match self {
            ImageKind::Png => "image/png",
            ImageKind::Exr => "image/x-exr",
        }
    }

    fn extension(self) -> &'static str {
        match self {
            ImageKind::Png => "png",
            ImageKind::Exr => "exr",
        }
    }

    /// `format=` wins; else `Accept` asking for EXR; else PNG.
    fn choose(query: Option<&str>, headers: &HeaderMap) -> Result<ImageKind, ApiError> {
        match query.map(str::to_ascii_lowercase).as_deref() {
            Some("png") => return Ok(ImageKind::Png),
            Some("exr") => return Ok(ImageKind::Exr),
            Some(other) => {
                return Err(ApiError::bad_request(
                    "bad_query",
                    format!("format `{other}` is not one of `png`, `exr`"),
                ))
            }
            None => {}
        }
        let accept = headers.get(header::ACCEPT).and_then(|v| v.to_str().ok()).unwrap_or("");
        let wants_exr = accept.split(',').any(|m| {
            let m = m.split(';').next().unwrap_or("").trim().to_ascii_lowercase();
            m == "image/x-exr" || m == "image/exr" || m == "image/aces"
        });
        Ok(if wants_exr { ImageKind::Exr } else { ImageKind::Png })
    }
}

/// The query string, parsed; its errors answer 400.
pub(crate) fn query(req: &Request) -> Result<RenderQuery, ApiError> {
    Query::<RenderQuery>::try_from_uri(req.uri())
        .map(|q| q.0)
        .map_err(|e| ApiError::bad_request("bad_query", e.body_text()))
}

/// `POST /api/render`.
pub(crate) async fn render_handler(State(state): State<Arc<AppState>>, req: Request) -> Response {
    match render_image(state, req).await {
        Ok(res) => res,
        Err(e) => e.into_response(),
    }
}

async fn render_image(state: Arc<AppState>, req: Request) -> Result<Response, ApiError> {
    let q = query(&req)?;
    let kind = ImageKind::choose(q.format.as_deref(), req.headers())?;
    // the slot first: a body is only read into memory for a request that will be served
    let ticket = state.engine.admit()?;
    let input = read_scene(req, &state.limits).await?;
    if let Some(farm) = &state.farm {
        let started = Instant::now();
        let bytes =
            crate::farm::render(&state, farm, ticket, input, q, kind == ImageKind::Exr).await?;
        return Ok(image_response(kind, bytes, RenderStats::default(), started));
    }
    let limits = state.limits.clone();
    let (tx, rx) = oneshot::channel();
    let guard = CancelGuard::new(state.engine.stats().clone());
    let warned = Arc::new(AtomicUsize::new(0));
    let counted = warned.clone();
    let prepare: Prepare = Box::new(move || {
        build(&input, &q, &limits).map(|(built, warnings)| {
            counted.store(warnings.len(), Ordering::Relaxed);
            built
        })
    });
    let sink =
        ImageSink { kind, answer: Some(tx), display: Default::default(), transparent: false };
    state.engine.render(ticket, guard.flag(), prepare, Box::new(sink));
    let (bytes, stats, started) = state.engine.answer(guard, rx).await?;
    let mut res = image_response(kind, bytes, stats, started);
    // a POV-Ray scene's warnings, counted (`/api/check` gives their texts)
    let warnings = warned.load(Ordering::Relaxed) as u64;
    res.headers_mut().insert("x-sahne-warnings", HeaderValue::from(warnings));
    Ok(res)
}

/// The answer of a render: the encoded image, its stats and when it began.
type ImageAnswer = Result<(Vec<u8>, RenderStats, Instant), ApiError>;

/// Where `/api/render`'s job puts its image: encoded when the last pass is in.
struct ImageSink {
    kind: ImageKind,
    answer: Option<oneshot::Sender<ImageAnswer>>,
    /// Exposure and tone map of the scene, for 8-bit output.
    display: sahne_core::film::tone::Display,
    /// The scene's background is transparent: the image carries an alpha channel.
    transparent: bool,
}

impl ImageSink {
    fn listened(&self) -> bool {
        self.answer.as_ref().is_some_and(|a| !a.is_closed())
    }

    fn send(&mut self, answer: ImageAnswer) {
        if let Some(tx) = self.answer.take() {
            // the request may be gone; then nobody wants the image
            let _ = tx.send(answer);
        }
    }
}

impl Sink for ImageSink {
    fn start(&mut self, built: &sahne_scene::Built, _: &Passes, _: usize) -> bool {
        self.display = built.display;
        self.transparent = built.transparent;
        self.listened()
    }

    fn tile(&mut self, _: usize, _: &TileSums) -> bool {
        self.listened()
    }

    fn ready(&mut self) -> bool {
        true
    }

    fn done(&mut self, film: Film, stats: RenderStats, started: Instant) {
        // as the CLI writes it (an alpha channel where the background is transparent)
        let format = match self.kind {
            ImageKind::Png => sahne_io::ImageFormat::Png,
            ImageKind::Exr => sahne_io::ImageFormat::Exr,
        };
        let encoded = format.encode_film(film, self.transparent, &self.display);
        let answer = encoded
            .map(|bytes| (bytes, stats, started))
            .map_err(|e| ApiError::internal(&format!("encoding a rendered image failed: {e}")));
        self.send(answer);
    }

    fn failed(&mut self, error: ApiError) {
        self.send(Err(error));
    }
}

fn image_response(
    kind: ImageKind,
    bytes: Vec<u8>,
    stats: RenderStats,
    started: Instant,
) -> Response {
    let mut res = bytes.into_response();
    let h = res.headers_mut();
    h.insert(header::CONTENT_TYPE, HeaderValue::from_static(kind.media_type()));
    h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
    let disposition = format!("inline; filename=\"render.{}\"", kind.extension());
    if let Ok(v) = HeaderValue::from_str(&disposition) {
        h.insert(header::CONTENT_DISPOSITION, v);
    }
    h.insert("x-sahne-rays", HeaderValue::from(stats.rays));
    h.insert("x-sahne-tiles", HeaderValue::from(stats.tiles as u64));
    h.insert("x-sahne-millis", HeaderValue::from(started.elapsed().as_millis() as u64));
    res
}

/// `POST /api/check`: 200 with `ok: true` and a summary, or `ok: false` and every problem.
/// Errors of the request itself (media type, size, a full server) answer as everywhere else.
pub(crate) async fn check_handler(State(state): State<Arc<AppState>>, req: Request) -> Response {
    match check(state, req).await {
        Ok(v) => Json(v).into_response(),
        Err(e) => e.into_response(),
    }
}

async fn check(state: Arc<AppState>, req: Request) -> Result<Value, ApiError> {
    let q = query(&req)?;
    let ticket = state.engine.admit()?;
    let input = read_scene(req, &state.limits).await?;
    let limits = state.limits.clone();
    state
        .engine
        .run(ticket, move |_cancel| {
            // limits are reported as warnings here, not as failures: the scene itself is fine
            let unlimited = crate::config::Limits {
                max_pixels: u64::MAX,
                max_side: u32::MAX,
                max_samples: u32::MAX,
                max_depth: u32::MAX,
                ..limits.clone()
            };
            let (desc, mut warnings) = match prepare(&input, &q, &unlimited) {
                Ok(p) => (p.desc, p.warnings),
                Err(e) if e.status().is_client_error() => return Some(Ok(not_ok(&e))),
                Err(e) => return Some(Err(e)),
            };
            warnings
                .extend(limit_problems(&desc, &limits).iter().map(|e| e.body()["error"].clone()));
            let models = sahne_scene::Models::new();
            let (assets, file) = (&input.assets, &input.file);
            let built =
                sahne_scene::build_summarized(desc, assets, file, &models, false, &limits.scene);
            Some(Ok(match built {
                Ok((_, summary)) => {
                    let mut summary = serde_json::to_value(summary).unwrap_or_default();
                    summary["assets"] = input.assets.names().into();
                    json!({ "ok": true, "summary": summary, "warnings": warnings })
                }
                Err(e) => {
                    let errors: Vec<Value> = e.problems.iter().map(problem_json).collect();
                    json!({ "ok": false, "errors": errors, "text": e.to_string() })
                }
            }))
        })
        .await?
}

/// `ok: false` for a scene refused before building (parse errors, a path outside the folder).
fn not_ok(e: &ApiError) -> Value {
    let body = e.body();
    let errors = match body.get("errors") {
        Some(list) => list.clone(),
        None => {
            let err = &body["error"];
            json!([{
                "message": err["message"],
                "path": err.get("path").cloned().unwrap_or(Value::Null),
                "line": err.get("line").cloned().unwrap_or(Value::Null),
                "column": err.get("column").cloned().unwrap_or(Value::Null),
            }])
        }
    };
    let text = body["error"].get("text").cloned().unwrap_or(body["error"]["message"].clone());
    json!({ "ok": false, "errors": errors, "text": text })
}

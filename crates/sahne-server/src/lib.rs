//! Sahne's render server: serves the web app (built into the binary from `web/`) and an HTTP
//! API that checks and renders scenes sent to it. Renders run on a dedicated rayon pool, never
//! on the async runtime's threads; limits on size, pixels, samples, time and concurrency keep
//! one request from taking the machine. The API is described in `docs/api.md`.
//!
//! ```
//! # #[tokio::main(flavor = "current_thread")]
//! # async fn main() -> anyhow::Result<()> {
//! use sahne_server::{bind, ServerConfig};
//!
//! // port 0: any free port, on 127.0.0.1 as always unless told otherwise
//! let config = ServerConfig { addr: "127.0.0.1:0".parse()?, threads: 1, ..Default::default() };
//! let server = bind(&config).await?;
//! let url = format!("http://{}/healthz", server.local_addr());
//! let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
//! let running = tokio::spawn(server.run_until(async move { let _ = stopped.await; }));
//! assert_eq!(reqwest::get(&url).await?.text().await?, "ok");
//! stop.send(()).ok();
//! running.await??;
//! # Ok(())
//! # }
//! ```
#![deny(missing_docs)]

mod api;
mod config;
mod engine;
mod error;
mod farm;
mod input;
mod job;
mod pov;
mod prepare;
mod schedule;
mod stall;
mod stream;
mod web;

use std::future::Future;
use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

use anyhow::Context as _;
use axum::extract::{DefaultBodyLimit, State};
use axum::http::{HeaderName, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use serde_json::json;
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::cors::{Any, CorsLayer};

pub use config::{Limits, ServerConfig};

use engine::Engine;
use error::ApiError;

/// What every handler shares.
pub(crate) struct AppState {
    engine: Engine,
    limits: Limits,
    /// The farm that renders `/api/render`'s pictures, when there is one.
    farm: Option<sahne_batch::farm::Farm>,
}

/// How long in-flight requests may go on after a shutdown is asked for.
const SHUTDOWN_GRACE: Duration = Duration::from_secs(5);

/// The server's routes, with their render pool and limits (renders on this machine: a farm is
/// opened by [`bind`]). Fails only when the render threads cannot be started.
pub fn router(config: &ServerConfig) -> anyhow::Result<Router> {
    router_with(config, None)
}

fn router_with(
    config: &ServerConfig,
    farm: Option<sahne_batch::farm::Farm>,
) -> anyhow::Result<Router> {
    let limits = config.limits.clone();
    let engine = Engine::new(
        config.render_threads(),
        limits.max_concurrent_renders,
        config.concurrent_builds(),
        limits.max_render_time,
    )
    .context("cannot start the render threads")?;
    let state = Arc::new(AppState { engine, limits, farm });
    let body_limit = state.limits.max_request_bytes;
    Ok(Router::new()
        .route("/healthz", get(|| async { "ok" }))
        .route("/api/stats", get(stats_handler))
        .route("/api/render", post(api::render_handler))
        .route("/api/render/stream", post(stream::stream_handler))
        .route("/api/check", post(api::check_handler))
        .route("/api/scenes", get(web::scenes_handler))
        .route("/api/scenes/{name}", get(web::scene_handler))
        .route("/api/scene-files/{*path}", get(web::scene_file_handler))
        .fallback(web::static_handler)
        .method_not_allowed_fallback(method_not_allowed)
        .with_state(state)
        .layer(DefaultBodyLimit::max(body_limit))
        .layer(CatchPanicLayer::custom(error::panic_response))
        .layer(axum::middleware::map_response(isolation_headers))
        .layer(cors()))
}

/// Any page may call the API and load the web app's files: a shop's page on its own origin
/// renders on this server with `<sahne-viewer server="...">`.
fn cors() -> CorsLayer {
    use axum::http::{header, HeaderName, Method};
    CorsLayer::new()
        .allow_origin(Any)
        .allow_methods([Method::GET, Method::POST])
        .allow_headers([header::CONTENT_TYPE])
        .expose_headers(
            ["x-sahne-rays", "x-sahne-tiles", "x-sahne-millis"].map(HeaderName::from_static),
        )
}

/// A server bound to its address, not yet answering.
pub struct Server {
    listener: stall::StallListener,
    router: Router,
    addr: SocketAddr,
}

/// Binds `config.addr` and sets up the routes (connecting to the farm first, if there is one).
pub async fn bind(config: &ServerConfig) -> anyhow::Result<Server> {
    let farm = match &config.farm {
        Some(c) => Some(sahne_batch::farm::Farm::open(c).await?),
        None => None,
    };
    let router = router_with(config, farm)?;
    let listener = tokio::net::TcpListener::bind(config.addr)
        .await
        .with_context(|| format!("cannot listen on {}", config.addr))?;
    let addr = listener.local_addr().context("cannot read the address listened on")?;
    Ok(Server { listener: stall::StallListener::new(listener), router, addr })
}

impl Server {
    /// The address it listens on (with the real port when port 0 was asked for).
    pub fn local_addr(&self) -> SocketAddr {
        self.addr
    }

    /// Answers requests until Ctrl-C (or, on Unix, SIGTERM).
    pub async fn run(self) -> anyhow::Result<()> {
        self.run_until(stop_signal()).await
    }

    /// Answers requests until `shutdown` completes, then lets requests in flight finish for a
    /// few seconds; renders still running after that are cancelled.
    pub async fn run_until(
        self,
        shutdown: impl Future<Output = ()> + Send + 'static,
    ) -> anyhow::Result<()> {
        let (tx, mut rx) = tokio::sync::watch::channel(false);
        let graceful = async move {
            shutdown.await;
            let _ = tx.send(true);
        };
        let server = axum::serve(self.listener, self.router).with_graceful_shutdown(graceful);
        let grace = async move {
            let _ = rx.wait_for(|stop| *stop).await;
            tokio::time::sleep(SHUTDOWN_GRACE).await;
        };
        tokio::select! {
            r = async { server.await } => r.context("the server failed"),
            () = grace => {
                log::warn!("requests still running {SHUTDOWN_GRACE:?} after shutdown were dropped");
                Ok(())
            }
        }
    }
}

/// Completes on Ctrl-C or SIGTERM. Without a signal handler (rare) it never completes; the
/// process can still be killed.
async fn stop_signal() {
    let ctrl_c = async {
        if tokio::signal::ctrl_c().await.is_err() {
            std::future::pending::<()>().await;
        }
    };
    #[cfg(unix)]
    let term = async {
        use tokio::signal::unix::{signal, SignalKind};
        match signal(SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        () = ctrl_c => {}
        () = term => {}
    }
}

/// Binds, prints `Sahne is serving on http://ADDR/` (the one line this crate prints, for the
/// person who started it), and answers requests until Ctrl-C.
pub async fn serve(config: ServerConfig) -> anyhow::Result<()> {
    let server = bind(&config).await?;
    println!("Sahne is serving on http://{}/", server.local_addr());
    server.run().await
}

/// [`serve`] on a new tokio runtime, for callers without one (the `sahne serve` command).
pub fn serve_blocking(config: ServerConfig) -> anyhow::Result<()> {
    tokio::runtime::Builder::new_multi_thread()
        .enable_all()
        .thread_name("sahne-http")
        .build()
        .context("cannot start the async runtime")?
        .block_on(serve(config))
}

/// `GET /api/stats`: what the render pool did so far, and the limits.
async fn stats_handler(State(state): State<Arc<AppState>>) -> Json<serde_json::Value> {
    let l = &state.limits;
    Json(json!({
        "renders": state.engine.snapshot(),
        "limits": {
            "max_request_bytes": l.max_request_bytes,
            "max_pixels": l.max_pixels,
            "max_side": l.max_side,
            "max_samples": l.max_samples,
            "max_depth": l.max_depth,
            "max_render_seconds": l.max_render_time.as_secs_f64(),
            "max_concurrent_renders": l.max_concurrent_renders,
            "max_concurrent_builds": l.max_concurrent_builds,
            "max_upload_seconds": l.max_upload_time.as_secs_f64(),
        },
        "web_files": web::web_file_count(),
    }))
}

async fn method_not_allowed() -> Response {
    ApiError::new(
        StatusCode::METHOD_NOT_ALLOWED,
        "method_not_allowed",
        "wrong method for this path",
    )
    .into_response()
}

/// Cross-origin isolation on every answer (the page, its workers and its wasm need it for
/// `SharedArrayBuffer`), and no content sniffing.
async fn isolation_headers(mut res: Response) -> Response {
    let h = res.headers_mut();
    for (name, value) in [
        ("cross-origin-opener-policy", "same-origin"),
        ("cross-origin-embedder-policy", "require-corp"),
        ("cross-origin-resource-policy", "same-origin"),
        ("x-content-type-options", "nosniff"),
    ] {
        h.insert(HeaderName::from_static(name), HeaderValue::from_static(value));
    }
    res
}

//! How the server is set up: where it listens, how many render threads it has, and the limits
//! that keep one request from taking the machine.

use std::net::SocketAddr;
use std::time::Duration;

/// Everything the server is configured with. [`ServerConfig::default`] listens on
/// `127.0.0.1:8080`, never on all interfaces; a caller who wants that says so in `addr`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ServerConfig {
    /// Address to listen on. Port 0 picks a free port.
    pub addr: SocketAddr,
    /// Render threads (one rayon pool shared by all renders); 0 takes one per core.
    pub threads: usize,
    /// What a single request may ask for.
    pub limits: Limits,
    /// Render `/api/render`'s pictures on the farm behind this NATS server (`docs/farm.md`)
    /// instead of on this machine's threads, which then only check the scenes sent.
    pub farm: Option<sahne_batch::farm::Connect>,
}

/// Limits on requests. A request over one of them is refused before anything is rendered
/// (413 for its size, 422 for what it asks), except the time limit, which stops a render
/// that runs too long (503).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Largest request body in bytes, scene and assets together (413 above it).
    pub max_request_bytes: usize,
    /// Largest image in pixels, width × height (422 above it).
    pub max_pixels: u64,
    /// Largest width or height in pixels (422 above it).
    pub max_side: u32,
    /// Most samples per pixel (422 above it).
    pub max_samples: u32,
    /// Deepest ray tree, `render.max_depth` (422 above it): a Whitted ray tree with mirrors
    /// and glass doubles at each level, and a render checks its cancel flag only between rows
    /// of pixels, so one row must stay short.
    pub max_depth: u32,
    /// Longest a render (or a check) may take, building the scene included; past it the
    /// render is cancelled and the request answered 503.
    pub max_render_time: Duration,
    /// Renders and checks that may run at the same time; one more is refused at once with
    /// 429, so nothing waits in a hidden queue. A request takes its slot before its body is
    /// read, so at most this many bodies (each at most `max_request_bytes`) are in memory.
    pub max_concurrent_renders: usize,
    /// Scenes that may be parsed and built at the same time (0: half the render threads, at
    /// least 1). Parsing and building is where a hostile file spends its memory; renders and
    /// checks past this number wait their turn (they keep their slot).
    pub max_concurrent_builds: usize,
    /// Longest a client may take to send its request body, once its headers are in (408 past
    /// it): a client that sends slowly cannot hold a slot for long.
    pub max_upload_time: Duration,
    /// What the scene's readers may allocate (`sahne_io::Limits`: image pixels, glTF
    /// instances, triangles, accessor elements, problems collected), the same defaults as the
    /// CLI and the wasm module.
    pub scene: sahne_io::Limits,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_request_bytes: 64 << 20,
            max_pixels: 4096 * 4096,
            max_side: 8192,
            max_samples: 1024,
            max_depth: 16,
            max_render_time: Duration::from_secs(120),
            max_concurrent_renders: 4,
            max_concurrent_builds: 0,
            max_upload_time: Duration::from_secs(30),
            scene: sahne_io::Limits::DEFAULT,
        }
    }
}

impl Default for ServerConfig {
    fn default() -> Self {
        ServerConfig {
            addr: SocketAddr::from(([127, 0, 0, 1], 8080)),
            threads: 0,
            limits: Limits::default(),
            farm: None,
        }
    }
}

impl ServerConfig {
    /// The number of render threads: `threads`, or one per core when it is 0.
    pub fn render_threads(&self) -> usize {
        if self.threads > 0 {
            self.threads
        } else {
            std::thread::available_parallelism().map_or(1, |n| n.get())
        }
    }

    /// The number of concurrent builds: `limits.max_concurrent_builds`, or half the render
    /// threads (at least 1) when it is 0.
    pub fn concurrent_builds(&self) -> usize {
        match self.limits.max_concurrent_builds {
            0 => (self.render_threads() / 2).max(1),
            n => n,
        }
    }
}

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
    /// 429, so nothing waits in a hidden queue.
    pub max_concurrent_renders: usize,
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
        }
    }
}

impl Default for ServerConfig {
    fn default() -> Self {
        ServerConfig {
            addr: SocketAddr::from(([127, 0, 0, 1], 8080)),
            threads: 0,
            limits: Limits::default(),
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
}

//! `sahne serve`: the web app and the HTTP render API.

use std::net::SocketAddr;
use std::time::Duration;

use clap::Args;
use sahne_server::{Limits, ServerConfig};

use crate::Failure;

/// Arguments of `sahne serve`.
#[derive(Args, Debug)]
pub struct ServeArgs {
    /// Address to listen on (127.0.0.1 keeps it on this machine; port 0 picks a free one).
    #[arg(long, default_value = "127.0.0.1:8080")]
    pub addr: SocketAddr,
    /// Render threads (default: all cores).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Largest request body in bytes (scene and assets).
    #[arg(long)]
    pub max_request_bytes: Option<usize>,
    /// Largest image, in pixels (width x height).
    #[arg(long)]
    pub max_pixels: Option<u64>,
    /// Most samples per pixel.
    #[arg(long)]
    pub max_samples: Option<u32>,
    /// Longest render, in seconds.
    #[arg(long)]
    pub max_render_seconds: Option<u64>,
    /// Most renders at once; more are refused at once with 429.
    #[arg(long)]
    pub max_concurrent: Option<usize>,
    /// Deepest ray tree a scene may ask for (`render.max_depth`).
    #[arg(long)]
    pub max_depth: Option<u32>,
    #[command(flatten)]
    pub limits: crate::limits::LimitArgs,
    /// With --nats: `/api/render`'s pictures are rendered by the farm's workers (scenes are
    /// still checked here, within these limits).
    #[command(flatten)]
    pub farm: crate::farm::FarmArgs,
}

/// Serves until interrupted.
pub fn run(a: ServeArgs) -> Result<(), Failure> {
    let d = Limits::default();
    let limits = Limits {
        max_request_bytes: a.max_request_bytes.unwrap_or(d.max_request_bytes),
        max_pixels: a.max_pixels.unwrap_or(d.max_pixels),
        max_samples: a.max_samples.unwrap_or(d.max_samples),
        max_render_time: a.max_render_seconds.map_or(d.max_render_time, Duration::from_secs),
        max_concurrent_renders: a.max_concurrent.unwrap_or(d.max_concurrent_renders),
        max_depth: a.max_depth.unwrap_or(d.max_depth),
        scene: a.limits.limits(),
        ..d
    };
    let farm = a.farm.url().map(|_| a.farm.connect());
    sahne_server::serve_blocking(ServerConfig { addr: a.addr, threads: a.threads, limits, farm })?;
    Ok(())
}

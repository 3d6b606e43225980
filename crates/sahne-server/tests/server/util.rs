//! A real server on 127.0.0.1 (port 0) for each test, and small scenes.

use std::net::SocketAddr;
pub use std::time::{Duration, Instant};

pub use reqwest::multipart::{Form, Part};
pub use reqwest::StatusCode;
pub use sahne_server::ServerConfig;
pub use serde_json::Value;

/// A running server; stops when dropped (its runtime goes with the test).
pub struct TestServer {
    pub addr: SocketAddr,
    pub client: reqwest::Client,
    _stop: tokio::sync::oneshot::Sender<()>,
}

impl TestServer {
    pub fn url(&self, path: &str) -> String {
        format!("http://{}{path}", self.addr)
    }

    /// The counters of `GET /api/stats`.
    pub async fn stats(&self) -> Value {
        let v: Value =
            self.client.get(self.url("/api/stats")).send().await.unwrap().json().await.unwrap();
        v["renders"].clone()
    }

    /// Waits (at most `limit`) until the stats satisfy `ok`; returns the last stats.
    pub async fn wait_for(&self, limit: Duration, ok: impl Fn(&Value) -> bool) -> Value {
        let start = Instant::now();
        loop {
            let s = self.stats().await;
            if ok(&s) || start.elapsed() > limit {
                return s;
            }
            tokio::time::sleep(Duration::from_millis(25)).await;
        }
    }

    /// POSTs `body` as TOML to `path`.
    pub async fn post_toml(&self, path: &str, body: &str) -> reqwest::Response {
        self.client
            .post(self.url(path))
            .header("content-type", "application/toml")
            .body(body.to_string())
            .send()
            .await
            .unwrap()
    }
}

/// A test configuration: one render thread, default limits.
pub fn config() -> ServerConfig {
    ServerConfig { addr: "127.0.0.1:0".parse().unwrap(), threads: 1, ..Default::default() }
}

pub async fn start() -> TestServer {
    start_with(config()).await
}

pub async fn start_with(config: ServerConfig) -> TestServer {
    let server = sahne_server::bind(&config).await.unwrap();
    let addr = server.local_addr();
    assert!(addr.ip().is_loopback());
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    tokio::spawn(server.run_until(async move {
        let _ = stopped.await;
    }));
    let client = reqwest::Client::builder().timeout(Duration::from_secs(60)).build().unwrap();
    TestServer { addr, client, _stop: stop }
}

/// A lit sphere in front of the default camera, on a black background.
pub fn sphere_scene(width: u32, height: u32, samples: u32) -> String {
    format!(
        r#"version = 1

[render]
width = {width}
height = {height}
samples = {samples}

[[objects]]
type = "sphere"
center = [0, 0, -3]
radius = 1
material = {{ color = [0.8, 0.2, 0.2] }}

[[lights]]
type = "point"
position = [5, 5, 5]
"#
    )
}

/// The same scene with a mirror and a glass sphere: slow at large sizes (for time-outs and
/// cancellation).
pub fn slow_scene(width: u32, height: u32, samples: u32) -> String {
    format!(
        r#"version = 1

[render]
width = {width}
height = {height}
samples = {samples}
max_depth = 12

[[objects]]
type = "sphere"
center = [-0.6, 0, -3]
radius = 1
material = {{ reflection = 0.8, transparency = 0.2, ior = 1.5 }}

[[objects]]
type = "sphere"
center = [0.6, 0, -3]
radius = 1
material = {{ reflection = 0.5, transparency = 0.5, ior = 1.3 }}

[[objects]]
type = "plane"
normal = [0, 1, 0]
point = [0, -1, 0]
material = {{ reflection = 0.5 }}

[[lights]]
type = "area"
position = [0, 5, 0]
u = [1, 0, 0]
v = [0, 0, 1]
samples = [8, 8]
"#
    )
}

pub const BAD_RADIUS: &str =
    "version = 1\n[[objects]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = -2\n";

pub fn assert_isolated(res: &reqwest::Response) {
    let h = res.headers();
    assert_eq!(h["cross-origin-opener-policy"], "same-origin");
    assert_eq!(h["cross-origin-embedder-policy"], "require-corp");
    assert_eq!(h["cross-origin-resource-policy"], "same-origin");
}

pub async fn json_error(res: reqwest::Response, status: StatusCode, code: &str) -> Value {
    assert_eq!(res.status(), status);
    assert!(res.headers()["content-type"].to_str().unwrap().starts_with("application/json"));
    let v: Value = res.json().await.unwrap();
    assert_eq!(v["error"]["code"], code, "{v}");
    assert!(v["error"]["message"].as_str().is_some_and(|m| !m.is_empty()), "{v}");
    v
}

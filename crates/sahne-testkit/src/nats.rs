//! A real NATS server with JetStream for the farm's tests, on a free port of 127.0.0.1 with its
//! store in a folder of the test's.

use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// A `nats-server -js` of the test's; stopped when dropped.
pub struct NatsServer {
    child: Option<Child>,
    args: Vec<String>,
    /// Its port on 127.0.0.1.
    pub port: u16,
    /// Its JetStream store.
    pub store: PathBuf,
}

/// Whether the farm's tests can run: `nats-server` is installed. Without it they are skipped
/// with a notice, unless `SAHNE_REQUIRE_NATS` is set (as `./dev test` sets it, having
/// installed it): then its absence is a failure.
pub fn available() -> bool {
    let found =
        Command::new("nats-server").arg("--version").output().is_ok_and(|o| o.status.success());
    if !found {
        assert!(std::env::var_os("SAHNE_REQUIRE_NATS").is_none(), "nats-server is not installed");
        eprintln!("nats-server is not installed: the farm's tests are skipped");
    }
    found
}

/// A free port of 127.0.0.1 (free when asked; taken by the server soon after).
fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0").and_then(|l| l.local_addr()).map_or(0, |a| a.port())
}

impl NatsServer {
    /// Starts a server with its store in `store`, on a free port.
    pub fn start(store: &Path) -> NatsServer {
        Self::start_with(store, &[])
    }

    /// As [`NatsServer::start`], with more of `nats-server`'s arguments (`--user`, `--pass`).
    pub fn start_with(store: &Path, args: &[&str]) -> NatsServer {
        let args = args.iter().map(|a| a.to_string()).collect();
        let mut s = NatsServer { child: None, args, port: free_port(), store: store.to_path_buf() };
        s.restart();
        s
    }

    /// The URL to reach it by.
    pub fn url(&self) -> String {
        format!("nats://127.0.0.1:{}", self.port)
    }

    /// Stops it (SIGTERM, then waits), keeping its store.
    pub fn stop(&mut self) {
        if let Some(mut c) = self.child.take() {
            let _ = Command::new("kill").arg("-TERM").arg(c.id().to_string()).status();
            let _ = c.wait();
        }
    }

    /// Starts it again on the same port and store, and waits until it takes connections.
    pub fn restart(&mut self) {
        self.stop();
        std::fs::create_dir_all(&self.store).expect("the store's folder");
        let child = Command::new("nats-server")
            .args(["-js", "-a", "127.0.0.1", "-p", &self.port.to_string(), "-sd"])
            .arg(&self.store)
            .args(&self.args)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("nats-server starts");
        self.child = Some(child);
        let start = Instant::now();
        while TcpStream::connect(("127.0.0.1", self.port)).is_err() {
            assert!(start.elapsed() < Duration::from_secs(20), "nats-server did not start");
            std::thread::sleep(Duration::from_millis(50));
        }
    }
}

impl Drop for NatsServer {
    fn drop(&mut self) {
        if let Some(mut c) = self.child.take() {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

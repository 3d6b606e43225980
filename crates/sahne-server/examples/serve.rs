//! Runs the server without the CLI, for trying the API and the web app:
//! `cargo run -p sahne-server --example serve -- [ADDR] [THREADS]`
//! (default `127.0.0.1:8080`, one thread per core).

fn main() -> anyhow::Result<()> {
    let mut args = std::env::args().skip(1);
    let mut config = sahne_server::ServerConfig::default();
    if let Some(addr) = args.next() {
        config.addr = addr.parse()?;
    }
    if let Some(threads) = args.next() {
        config.threads = threads.parse()?;
    }
    sahne_server::serve_blocking(config)
}

//! Sharing the render threads: a big render does not starve small ones, a stream client that
//! stops reading loses its slot, and parallel hostile posts do not grow the memory unbounded.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;

use tokio::io::{AsyncReadExt, AsyncWriteExt};

use crate::util::*;

/// Sends `body` to `path` over a raw connection (kept open by the caller), with a small
/// receive buffer so that a caller who stops reading stalls the server's writes soon.
async fn raw_post(s: &TestServer, path: &str, body: &str) -> tokio::net::TcpStream {
    let socket = tokio::net::TcpSocket::new_v4().unwrap();
    socket.set_recv_buffer_size(4096).unwrap();
    let mut tcp = socket.connect(s.addr).await.unwrap();
    let head = format!(
        "POST {path} HTTP/1.1\r\nHost: {}\r\nContent-Type: application/toml\r\n\
         Content-Length: {}\r\n\r\n",
        s.addr,
        body.len()
    );
    tcp.write_all(head.as_bytes()).await.unwrap();
    tcp.write_all(body.as_bytes()).await.unwrap();
    tcp
}

/// The resident memory of this process (the server runs in it), in bytes.
fn rss() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
        .map_or(0, |kb| kb * 1024)
}

#[tokio::test]
async fn a_small_render_gets_its_picture_while_a_big_one_runs() {
    let s = start().await;
    // within the default limits; alone it takes minutes on one thread
    let big = raw_post(&s, "/api/render", &sphere_scene(4096, 4096, 16)).await;
    let st = s.wait_for(Duration::from_secs(10), |st| st["active"] == 1).await;
    assert_eq!(st["active"], 1, "{st}");
    // let it build and start its tiles
    tokio::time::sleep(Duration::from_millis(300)).await;
    for _ in 0..3 {
        let asked = Instant::now();
        let res = s.post_toml("/api/render", &sphere_scene(16, 16, 1)).await;
        assert_eq!(res.status(), StatusCode::OK);
        let img = sahne_io::decode_texture(&res.bytes().await.unwrap()).unwrap();
        assert_eq!((img.width, img.height), (16, 16));
        let took = asked.elapsed();
        assert!(took < Duration::from_secs(3), "the small render waited {took:?}");
        let asked = Instant::now();
        let res = s.client.get(s.url("/healthz")).send().await.unwrap();
        assert_eq!(res.status(), StatusCode::OK);
        let took = asked.elapsed();
        assert!(took < Duration::from_millis(100), "/healthz took {took:?}");
    }
    // the counters follow the answers within moments
    let st = s.wait_for(Duration::from_secs(5), |st| st["finished"] == 3).await;
    assert_eq!((st["finished"].as_u64(), st["active"].as_u64()), (Some(3), Some(1)), "{st}");
    drop(big);
    let st = s.wait_for(Duration::from_secs(20), |st| st["active"] == 0).await;
    assert_eq!(st["cancelled"], 1, "{st}");
}

#[tokio::test]
async fn a_stream_client_that_stops_reading_loses_its_slot() {
    let mut cfg = config();
    cfg.limits.max_concurrent_renders = 1;
    let s = start_with(cfg).await;
    let mut tcp = raw_post(&s, "/api/render/stream", &sphere_scene(4096, 4096, 16)).await;
    // read the start of the answer, then stop reading with the connection open
    let mut head = vec![0u8; 512];
    let n = tcp.read(&mut head).await.unwrap();
    assert!(String::from_utf8_lossy(&head[..n]).starts_with("HTTP/1.1 200"));
    let stopped = Instant::now();
    let res = s.post_toml("/api/render", &sphere_scene(16, 16, 1)).await;
    json_error(res, StatusCode::TOO_MANY_REQUESTS, "busy").await;
    let st = s.wait_for(Duration::from_secs(20), |st| st["active"] == 0).await;
    let freed = stopped.elapsed();
    assert_eq!(st["active"], 0, "{st}");
    assert!(freed < Duration::from_secs(12), "the slot came back after {freed:?}");
    assert_eq!(st["cancelled"], 1, "{st}");
    let res = s.post_toml("/api/render", &sphere_scene(16, 16, 1)).await;
    assert_eq!(res.status(), StatusCode::OK, "the slot is free again");
    drop(tcp);
}

/// A valid scene of `n` spheres, about 60 bytes each: big to parse and build.
fn many_spheres(n: usize) -> String {
    let mut s = String::from("version = 1\n[render]\nwidth = 16\nheight = 16\n");
    for i in 0..n {
        let (x, z) = (i % 100, i / 100);
        s.push_str(&format!(
            "[[objects]]\ntype = \"sphere\"\ncenter = [{x}, 0, -{z}]\nradius = 0.4\n"
        ));
    }
    s
}

/// Posts `body` to `path` from `clients` clients at once, sampling this process's resident
/// memory meanwhile; the statuses (`None` for a connection closed under a refused upload) and
/// the peak memory's growth over what it was before.
async fn posts_at_once(
    s: &TestServer,
    clients: usize,
    body: &'static [u8],
) -> (Vec<Option<StatusCode>>, u64) {
    let base = rss();
    let peak = Arc::new(AtomicU64::new(base));
    let sampling = Arc::new(AtomicBool::new(true));
    let sampler = {
        let (peak, sampling) = (peak.clone(), sampling.clone());
        std::thread::spawn(move || {
            while sampling.load(Ordering::Relaxed) {
                peak.fetch_max(rss(), Ordering::Relaxed);
                std::thread::sleep(Duration::from_millis(5));
            }
        })
    };
    let mut tasks = Vec::new();
    for i in 0..clients {
        let client = s.client.clone();
        let url = s.url(if i % 2 == 0 { "/api/check" } else { "/api/render" });
        tasks.push(tokio::spawn(async move {
            let res =
                client.post(url).header("content-type", "application/toml").body(body).send().await;
            match res {
                Ok(r) => {
                    let status = r.status();
                    let _ = r.bytes().await;
                    Some(status)
                }
                Err(_) => None,
            }
        }));
    }
    let mut statuses = Vec::new();
    for t in tasks {
        statuses.push(t.await.unwrap());
    }
    sampling.store(false, Ordering::Relaxed);
    sampler.join().unwrap();
    (statuses, peak.load(Ordering::Relaxed).saturating_sub(base))
}

#[tokio::test]
async fn parallel_big_posts_keep_the_memory_under_the_bound() {
    const BODY: usize = 4 << 20;
    let mut cfg = config();
    cfg.limits.max_request_bytes = BODY;
    let slots = cfg.limits.max_concurrent_renders as u64;
    let s = start_with(cfg).await;
    let text = many_spheres(60_000);
    assert!(text.len() < BODY && text.len() > BODY / 2, "{}", text.len());
    let body: &'static [u8] = Box::leak(text.into_bytes().into_boxed_slice());
    // what one such post costs alone (its body, its parse and build)
    let (alone, one) = posts_at_once(&s, 1, body).await;
    assert_eq!(alone, vec![Some(StatusCode::OK)]);
    const CLIENTS: usize = 96;
    let (statuses, grown) = posts_at_once(&s, CLIENTS, body).await;
    for status in statuses.iter().flatten() {
        assert!(*status == StatusCode::OK || *status == StatusCode::TOO_MANY_REQUESTS, "{status}");
    }
    assert!(statuses.contains(&Some(StatusCode::OK)), "some were served: {statuses:?}");
    // the documented bound (docs/limits.md): one build at a time, and the bodies of the admitted
    // requests only; 96 bodies read at once would be 384 MB
    let bound = one + slots * BODY as u64 * 2 + (32 << 20);
    assert!(grown < bound, "grew {} MB, bound {} MB", grown >> 20, bound >> 20);
    let asked = Instant::now();
    let res = s.client.get(s.url("/healthz")).send().await.unwrap();
    assert_eq!(res.status(), StatusCode::OK);
    assert!(asked.elapsed() < Duration::from_millis(100));
}

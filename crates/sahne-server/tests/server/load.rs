//! Time limits, full servers, parallel clients and clients that go away.

use tokio::io::AsyncWriteExt;

use crate::util::*;

#[tokio::test]
async fn a_render_past_the_time_limit_is_cancelled_and_answered_503() {
    let mut cfg = config();
    cfg.limits.max_render_time = Duration::from_millis(300);
    let s = start_with(cfg).await;
    let started = Instant::now();
    let res = s.post_toml("/api/render", &slow_scene(2048, 2048, 4)).await;
    let v = json_error(res, StatusCode::SERVICE_UNAVAILABLE, "timeout").await;
    assert!(started.elapsed() < Duration::from_secs(10), "answered when the time was up");
    assert_eq!(v["error"]["limit_seconds"], 0.3);
    let stats = s.wait_for(Duration::from_secs(20), |st| st["active"] == 0).await;
    assert_eq!(stats["timed_out"], 1, "{stats}");
    assert_eq!(stats["cancelled"], 1, "the render stopped early: {stats}");
    assert_eq!(stats["abandoned"], 0, "{stats}");
}

#[tokio::test]
async fn many_parallel_requests_are_all_answered_and_the_server_stays_healthy() {
    let mut cfg = config();
    cfg.limits.max_concurrent_renders = 2;
    let s = start_with(cfg).await;
    let mut tasks = Vec::new();
    for i in 0..12 {
        let client = s.client.clone();
        let url = s.url(if i % 3 == 0 { "/api/check" } else { "/api/render" });
        tasks.push(tokio::spawn(async move {
            let res = client
                .post(url)
                .header("content-type", "application/toml")
                .body(sphere_scene(96, 64, 2))
                .send()
                .await
                .unwrap();
            let status = res.status();
            if status == StatusCode::TOO_MANY_REQUESTS {
                assert_eq!(res.headers()["retry-after"], "1");
                let v: Value = res.json().await.unwrap();
                assert_eq!(v["error"]["code"], "busy");
            } else {
                res.bytes().await.unwrap();
            }
            status
        }));
    }
    let mut ok = 0;
    for t in tasks {
        let status = t.await.unwrap();
        assert!(status == StatusCode::OK || status == StatusCode::TOO_MANY_REQUESTS, "{status}");
        ok += (status == StatusCode::OK) as u32;
    }
    assert!(ok >= 1);
    let res = s.client.get(s.url("/healthz")).send().await.unwrap();
    assert_eq!(res.status(), StatusCode::OK);
    let st = s.wait_for(Duration::from_secs(10), |st| st["active"] == 0).await;
    assert_eq!(st["started"].as_u64().unwrap() + st["rejected"].as_u64().unwrap(), 12, "{st}");
    assert_eq!(st["finished"].as_u64().unwrap(), ok as u64, "{st}");
}

/// Starts a long render over a raw connection and waits until it runs.
async fn start_long_render(s: &TestServer) -> tokio::net::TcpStream {
    let body = slow_scene(2048, 2048, 8);
    let mut tcp = tokio::net::TcpStream::connect(s.addr).await.unwrap();
    let head = format!(
        "POST /api/render HTTP/1.1\r\nHost: {}\r\nContent-Type: application/toml\r\n\
         Content-Length: {}\r\n\r\n",
        s.addr,
        body.len()
    );
    tcp.write_all(head.as_bytes()).await.unwrap();
    tcp.write_all(body.as_bytes()).await.unwrap();
    let st = s.wait_for(Duration::from_secs(10), |st| st["active"] == 1).await;
    assert_eq!(st["active"], 1, "{st}");
    tcp
}

#[tokio::test]
async fn a_full_server_answers_429_at_once() {
    let mut cfg = config();
    cfg.limits.max_concurrent_renders = 1;
    let s = start_with(cfg).await;
    let tcp = start_long_render(&s).await;
    let asked = Instant::now();
    let res = s.post_toml("/api/render", &sphere_scene(8, 6, 1)).await;
    json_error(res, StatusCode::TOO_MANY_REQUESTS, "busy").await;
    let res = s.post_toml("/api/check", &sphere_scene(8, 6, 1)).await;
    json_error(res, StatusCode::TOO_MANY_REQUESTS, "busy").await;
    assert!(asked.elapsed() < Duration::from_secs(3), "not queued: {:?}", asked.elapsed());
    drop(tcp);
    let st = s.wait_for(Duration::from_secs(20), |st| st["active"] == 0).await;
    assert_eq!(st["active"], 0, "{st}");
    // the slot is free again
    let res = s.post_toml("/api/render", &sphere_scene(8, 6, 1)).await;
    assert_eq!(res.status(), StatusCode::OK);
}

#[tokio::test]
async fn a_client_that_disconnects_cancels_its_render() {
    let s = start().await;
    let tcp = start_long_render(&s).await;
    drop(tcp);
    let st =
        s.wait_for(Duration::from_secs(20), |st| st["cancelled"] == 1 && st["active"] == 0).await;
    assert_eq!(st["abandoned"], 1, "{st}");
    assert_eq!(st["cancelled"], 1, "{st}");
    assert_eq!(st["finished"], 0, "{st}");
    assert_eq!(st["timed_out"], 0, "{st}");
}

//! The progressive render as server-sent events.

use crate::util::*;

/// The events of a stream's text: (name, data).
fn events_of(text: &str) -> Vec<(String, Value)> {
    text.split("\n\n")
        .filter_map(|block| {
            let mut name = None;
            let mut data = None;
            for line in block.lines() {
                if let Some(n) = line.strip_prefix("event: ") {
                    name = Some(n.to_string());
                } else if let Some(d) = line.strip_prefix("data: ") {
                    data = Some(serde_json::from_str(d).unwrap());
                }
            }
            Some((name?, data?))
        })
        .collect()
}

#[tokio::test]
async fn the_stream_sends_start_tiles_of_each_pass_and_done() {
    let s = start().await;
    let res = s.post_toml("/api/render/stream", &sphere_scene(40, 20, 4)).await;
    assert_eq!(res.status(), StatusCode::OK);
    assert!(res.headers()["content-type"].to_str().unwrap().starts_with("text/event-stream"));
    let events = events_of(&res.text().await.unwrap());
    let (first, start) = &events[0];
    assert_eq!(first, "start");
    assert_eq!(start["width"], 40);
    assert_eq!(start["passes"], serde_json::json!([1, 2, 4]));
    let tiles = start["tiles"].as_u64().unwrap() as usize;
    let tile_events: Vec<&Value> =
        events.iter().filter(|(n, _)| n == "tile").map(|(_, v)| v).collect();
    assert_eq!(tile_events.len(), tiles * 3);
    let mut covered = 0;
    for t in &tile_events {
        let area = (t["x1"].as_u64().unwrap() - t["x0"].as_u64().unwrap())
            * (t["y1"].as_u64().unwrap() - t["y0"].as_u64().unwrap());
        use base64::Engine as _;
        let rgba =
            base64::engine::general_purpose::STANDARD.decode(t["rgba"].as_str().unwrap()).unwrap();
        assert_eq!(rgba.len() as u64, area * 4);
        if t["samples"] == 4 {
            covered += area;
        }
    }
    assert_eq!(covered, 40 * 20, "the last pass covers the image");
    let (last, done) = events.last().unwrap();
    assert_eq!(last, "done");
    assert!(done["rays"].as_u64().unwrap() >= 40 * 20 * 4);

    // a bad scene is refused before the stream starts
    let res = s.post_toml("/api/render/stream", BAD_RADIUS).await;
    json_error(res, StatusCode::BAD_REQUEST, "scene").await;
}

#[tokio::test]
async fn a_stream_whose_client_goes_away_is_cancelled() {
    let s = start().await;
    let res = s.post_toml("/api/render/stream", &slow_scene(2048, 2048, 8)).await;
    assert_eq!(res.status(), StatusCode::OK);
    let mut res = res;
    let first = res.chunk().await.unwrap().unwrap();
    assert!(String::from_utf8_lossy(&first).contains("event: start"));
    drop(res);
    let st =
        s.wait_for(Duration::from_secs(20), |st| st["cancelled"] == 1 && st["active"] == 0).await;
    assert_eq!(st["cancelled"], 1, "{st}");
    assert_eq!(st["abandoned"], 1, "{st}");
}

#[tokio::test]
async fn a_stream_past_the_time_limit_ends_with_an_error_event() {
    let mut cfg = config();
    cfg.limits.max_render_time = Duration::from_millis(500);
    let s = start_with(cfg).await;
    let res = s.post_toml("/api/render/stream", &slow_scene(2048, 2048, 8)).await;
    assert_eq!(res.status(), StatusCode::OK);
    let text = res.text().await.unwrap();
    assert!(text.starts_with("event: start"), "{}", &text[..text.len().min(200)]);
    let last = text.trim_end().rsplit("\n\n").next().unwrap();
    assert!(last.starts_with("event: error"), "{last}");
    let data: Value = serde_json::from_str(last.split("data: ").nth(1).unwrap()).unwrap();
    assert_eq!(data["status"], 503);
    assert_eq!(data["error"]["code"], "timeout");
    let st = s.wait_for(Duration::from_secs(20), |st| st["active"] == 0).await;
    assert_eq!((st["timed_out"].as_u64(), st["cancelled"].as_u64()), (Some(1), Some(1)), "{st}");
}

#[tokio::test]
async fn the_last_streamed_frame_is_the_render_image_byte_for_byte() {
    use base64::Engine as _;
    let s = start().await;
    // jittered samples over 5 passes (1, 2, 4, 5... see the core's schedule), an odd size
    let scene = slow_scene(45, 29, 9);
    let res = s.post_toml("/api/render/stream", &scene).await;
    assert_eq!(res.status(), StatusCode::OK);
    let events = events_of(&res.text().await.unwrap());
    assert_eq!(events[0].1["passes"], serde_json::json!([1, 2, 4, 8, 9]));
    let mut frame = vec![0u8; 45 * 29 * 3];
    let mut last_pass = vec![0u8; 45 * 29];
    for (_, t) in events.iter().filter(|(n, _)| n == "tile") {
        let (x0, y0) = (t["x0"].as_u64().unwrap() as usize, t["y0"].as_u64().unwrap() as usize);
        let x1 = t["x1"].as_u64().unwrap() as usize;
        let rgba =
            base64::engine::general_purpose::STANDARD.decode(t["rgba"].as_str().unwrap()).unwrap();
        for (i, px) in rgba.chunks_exact(4).enumerate() {
            let (x, y) = (x0 + i % (x1 - x0), y0 + i / (x1 - x0));
            frame[(y * 45 + x) * 3..][..3].copy_from_slice(&px[..3]);
            last_pass[y * 45 + x] = t["pass"].as_u64().unwrap() as u8;
        }
    }
    assert!(last_pass.iter().all(|&p| p == 4), "every pixel's last tile is of the last pass");
    let res = s.post_toml("/api/render", &scene).await;
    assert_eq!(res.status(), StatusCode::OK);
    let png = image::load_from_memory(&res.bytes().await.unwrap()).unwrap().to_rgb8();
    assert_eq!(png.dimensions(), (45, 29));
    assert_eq!(png.as_raw(), &frame, "the stream's last frame is the /api/render image");
    assert!(frame.iter().any(|&b| b > 0), "not a black picture");
}

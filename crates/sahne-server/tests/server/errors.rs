//! Requests that are wrong or too big, and what they are answered.

use crate::util::*;

#[tokio::test]
async fn wrong_or_missing_content_types_and_bad_queries_are_refused() {
    let s = start().await;
    let res = s
        .client
        .post(s.url("/api/render"))
        .header("content-type", "image/png")
        .body("x")
        .send()
        .await
        .unwrap();
    json_error(res, StatusCode::UNSUPPORTED_MEDIA_TYPE, "unsupported_media_type").await;
    let res = s.client.post(s.url("/api/check")).body("x").send().await.unwrap();
    json_error(res, StatusCode::UNSUPPORTED_MEDIA_TYPE, "unsupported_media_type").await;

    let res = s.post_toml("/api/render?sample=4", &sphere_scene(8, 6, 1)).await;
    json_error(res, StatusCode::BAD_REQUEST, "bad_query").await;
    // a bad value is the format's to refuse, as for the CLI, named by its query key
    let res = s.post_toml("/api/render?width=0", &sphere_scene(8, 6, 1)).await;
    let v = json_error(res, StatusCode::BAD_REQUEST, "scene").await;
    assert_eq!(v["error"]["path"], "?width=", "{v}");
    assert!(v["error"]["message"].as_str().unwrap().starts_with("must be between 1 and"), "{v}");

    let res = s
        .client
        .post(s.url("/api/render"))
        .header("content-type", "application/toml")
        .body(vec![0xff, 0xfe, 0x00])
        .send()
        .await
        .unwrap();
    json_error(res, StatusCode::BAD_REQUEST, "not_utf8").await;

    let form = Form::new().text("notscene", "x");
    let res = s.client.post(s.url("/api/render")).multipart(form).send().await.unwrap();
    json_error(res, StatusCode::BAD_REQUEST, "missing_scene").await;
}

#[tokio::test]
async fn unknown_paths_and_wrong_methods_answer_json() {
    let s = start().await;
    let res = s.client.get(s.url("/api/nothing")).send().await.unwrap();
    json_error(res, StatusCode::NOT_FOUND, "not_found").await;
    let res = s.client.get(s.url("/api/render")).send().await.unwrap();
    json_error(res, StatusCode::METHOD_NOT_ALLOWED, "method_not_allowed").await;
    let res = s.client.get(s.url("/no/such/file.js")).send().await.unwrap();
    assert_eq!(res.status(), StatusCode::NOT_FOUND);
}

#[tokio::test]
async fn a_request_over_the_size_limit_is_a_413() {
    let mut cfg = config();
    cfg.limits.max_request_bytes = 1024;
    let s = start_with(cfg).await;
    let mut big = sphere_scene(8, 6, 1);
    big.push_str(&format!("# {}\n", "x".repeat(4096)));
    let res = s.post_toml("/api/render", &big).await;
    let v = json_error(res, StatusCode::PAYLOAD_TOO_LARGE, "too_large").await;
    assert_eq!(v["error"]["limit"], 1024);

    // a form over the limit, as a streamed body with no length announced
    let form = Form::new()
        .part("scene", Part::text(sphere_scene(8, 6, 1)).mime_str("application/toml").unwrap())
        .part("big.obj", Part::stream(vec![b'#'; 8192]));
    let res = s.client.post(s.url("/api/render")).multipart(form).send().await.unwrap();
    json_error(res, StatusCode::PAYLOAD_TOO_LARGE, "too_large").await;

    // the server is fine afterwards
    let res = s.post_toml("/api/render", &sphere_scene(8, 6, 1)).await;
    assert_eq!(res.status(), StatusCode::OK);
}

#[tokio::test]
async fn too_many_pixels_samples_or_depth_are_a_422() {
    let s = start().await;
    let res = s.post_toml("/api/render?width=5000&height=5000", &sphere_scene(8, 6, 1)).await;
    let v = json_error(res, StatusCode::UNPROCESSABLE_ENTITY, "too_many_pixels").await;
    assert_eq!(v["error"]["limit"], 4096 * 4096);
    let res = s.post_toml("/api/render?width=10000&height=1", &sphere_scene(8, 6, 1)).await;
    json_error(res, StatusCode::UNPROCESSABLE_ENTITY, "too_many_pixels").await;
    let res = s.post_toml("/api/render?samples=5000", &sphere_scene(8, 6, 1)).await;
    json_error(res, StatusCode::UNPROCESSABLE_ENTITY, "too_many_samples").await;
    let deep = sphere_scene(8, 6, 1).replace("samples = 1", "samples = 1\nmax_depth = 40");
    let res = s.post_toml("/api/render", &deep).await;
    json_error(res, StatusCode::UNPROCESSABLE_ENTITY, "too_deep").await;
    let res = s.post_toml("/api/render/stream?samples=5000", &sphere_scene(8, 6, 1)).await;
    json_error(res, StatusCode::UNPROCESSABLE_ENTITY, "too_many_samples").await;
}

/// A scene with an OBJ mesh of two triangles, sent with it.
fn two_triangles() -> Form {
    let scene = "version = 1\n[render]\nwidth = 16\nheight = 12\n\n[[objects]]\ntype = \"mesh\"\n\
                 file = \"quad.obj\"\n\n[[lights]]\ntype = \"point\"\nposition = [0, 0, 5]\n";
    let obj = "v -1 -1 -3\nv 1 -1 -3\nv 1 1 -3\nv -1 1 -3\nf 1 2 3\nf 1 3 4\n";
    Form::new()
        .part("scene", Part::text(scene).mime_str("application/toml").unwrap())
        .part("quad.obj", Part::bytes(obj.as_bytes().to_vec()))
}

#[tokio::test]
async fn the_readers_limits_of_the_config_are_the_ones_applied() {
    // by default the mesh renders
    let s = start().await;
    let res = s.client.post(s.url("/api/render")).multipart(two_triangles()).send().await.unwrap();
    assert_eq!(res.status(), StatusCode::OK);

    // lowered (as `sahne serve --limit max_triangles=1` does), the same request is refused with
    // the reader's message, which names the limit
    let mut cfg = config();
    cfg.limits.scene.max_triangles = 1;
    let s = start_with(cfg).await;
    let res = s.client.post(s.url("/api/render")).multipart(two_triangles()).send().await.unwrap();
    let v = json_error(res, StatusCode::BAD_REQUEST, "scene").await;
    let msg = v["error"]["message"].as_str().unwrap();
    assert!(msg.contains("max_triangles") && msg.contains("over the limit of 1"), "{v}");
    let res = s.client.post(s.url("/api/check")).multipart(two_triangles()).send().await.unwrap();
    let v: Value = res.json().await.unwrap();
    assert_eq!(v["ok"], false, "{v}");
    assert!(v.to_string().contains("max_triangles"), "{v}");

    // fewer problems collected: the count of the rest is still told
    let mut cfg = config();
    cfg.limits.scene.max_problems = 2;
    let s = start_with(cfg).await;
    let bad = sphere_scene(8, 6, 1)
        + &"[[objects]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = -1\n".repeat(4);
    let res = s.post_toml("/api/check", &bad).await;
    let v: Value = res.json().await.unwrap();
    assert_eq!(v["errors"].as_array().map(Vec::len), Some(2), "{v}");
    assert!(v.to_string().contains("2 more"), "{v}");
}

#[tokio::test]
async fn a_raised_server_limit_admits_what_the_default_refuses() {
    let s = start().await;
    let res =
        s.post_toml("/api/render?width=1&height=1&samples=5000", &sphere_scene(8, 6, 1)).await;
    json_error(res, StatusCode::UNPROCESSABLE_ENTITY, "too_many_samples").await;

    let mut cfg = config();
    cfg.limits.max_samples = 8192;
    let s = start_with(cfg).await;
    let res =
        s.post_toml("/api/render?width=1&height=1&samples=5000", &sphere_scene(8, 6, 1)).await;
    assert_eq!(res.status(), StatusCode::OK);
    // every sample was traced: at least a camera ray each
    let rays: u64 = res.headers()["x-sahne-rays"].to_str().unwrap().parse().unwrap();
    assert!(rays >= 5000, "{rays} rays");
}

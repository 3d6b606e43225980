//! The web app, the example scenes and the defaults.

use crate::util::*;

#[tokio::test]
async fn example_scenes_are_listed_served_and_valid() {
    let s = start().await;
    let res = s.client.get(s.url("/api/scenes")).send().await.unwrap();
    assert_eq!(res.status(), StatusCode::OK);
    let list: Value = res.json().await.unwrap();
    let scenes = list["scenes"].as_array().unwrap();
    let on_disk = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes"))
        .map(|d| d.flatten().filter(|e| e.path().extension().is_some_and(|x| x == "toml")).count())
        .unwrap_or(0);
    assert_eq!(scenes.len(), on_disk);
    let mut assets = Vec::new();
    for a in list["assets"].as_array().unwrap() {
        let res = s.client.get(s.url(a["url"].as_str().unwrap())).send().await.unwrap();
        assert_eq!(res.status(), StatusCode::OK);
        assets.push((a["path"].as_str().unwrap().to_string(), res.bytes().await.unwrap().to_vec()));
    }
    for sc in scenes {
        let res = s.client.get(s.url(sc["url"].as_str().unwrap())).send().await.unwrap();
        assert_eq!(res.status(), StatusCode::OK);
        let text = res.text().await.unwrap();
        assert_eq!(text, sc["text"].as_str().unwrap());
        let mut form = Form::new().part("scene", Part::text(text).file_name("example.toml"));
        for (path, bytes) in &assets {
            form = form.part(path.clone(), Part::bytes(bytes.clone()));
        }
        let res = s.client.post(s.url("/api/check")).multipart(form).send().await.unwrap();
        let v: Value = res.json().await.unwrap();
        assert_eq!(v["ok"], true, "{}: {v}", sc["name"]);
    }
    let res = s.client.get(s.url("/api/scenes/no-such-scene")).send().await.unwrap();
    json_error(res, StatusCode::NOT_FOUND, "not_found").await;
}

#[tokio::test]
async fn the_web_app_is_served_with_isolation_headers_and_wasm_as_application_wasm() {
    let s = start().await;
    let res = s.client.get(s.url("/")).send().await.unwrap();
    assert_eq!(res.status(), StatusCode::OK);
    assert_eq!(res.headers()["content-type"], "text/html; charset=utf-8");
    assert_isolated(&res);
    let etag = res.headers().get("etag").cloned();
    if let Some(etag) = etag {
        let res = s.client.get(s.url("/")).header("if-none-match", etag).send().await.unwrap();
        assert_eq!(res.status(), StatusCode::NOT_MODIFIED);
    }
    let web = concat!(env!("CARGO_MANIFEST_DIR"), "/../../web");
    let wasm = std::fs::read_dir(format!("{web}/pkg")).ok().and_then(|d| {
        d.flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .find(|n| n.ends_with(".wasm"))
    });
    match wasm {
        Some(name) => {
            let res = s.client.get(s.url(&format!("/pkg/{name}"))).send().await.unwrap();
            assert_eq!(res.status(), StatusCode::OK);
            assert_eq!(res.headers()["content-type"], "application/wasm");
            assert_isolated(&res);
            let bytes = res.bytes().await.unwrap();
            assert_eq!(bytes[..4], *b"\0asm");
        }
        None => eprintln!("web/pkg has no .wasm (web/build.sh not run): not checked"),
    }
    // API answers carry the headers too
    let res = s.client.get(s.url("/healthz")).send().await.unwrap();
    assert_isolated(&res);
}

#[tokio::test]
async fn the_product_viewer_its_demo_and_its_models_are_served() {
    let s = start().await;
    let get = |path: &str| s.client.get(s.url(path)).send();
    let page = get("/viewer/").await.unwrap();
    assert_eq!(page.status(), StatusCode::OK);
    assert!(page.text().await.unwrap().contains("<sahne-viewer"));
    let script = get("/viewer/sahne-viewer.js").await.unwrap();
    assert_eq!(script.headers()["content-type"], "text/javascript; charset=utf-8");
    // the demo's models are built by web/build.sh (web/tools/make-models.mjs)
    let models = concat!(env!("CARGO_MANIFEST_DIR"), "/../../web/viewer/models");
    if !std::path::Path::new(models).join("shoe/shoe.gltf").is_file() {
        eprintln!("web/viewer/models not built (web/build.sh not run): not checked");
        return;
    }
    for (path, media) in [
        ("shoe/shoe.gltf", "model/gltf+json"),
        ("shoe/shoe.bin", "application/octet-stream"),
        ("shoe/upper-beach.png", "image/png"),
        ("phone/phone.glb", "model/gltf-binary"),
        ("chair/chair.glb", "model/gltf-binary"),
    ] {
        let res = get(&format!("/viewer/models/{path}")).await.unwrap();
        assert_eq!(res.status(), StatusCode::OK, "{path}");
        assert_eq!(res.headers()["content-type"], media, "{path}");
        assert_isolated(&res);
        let on_disk = std::fs::read(format!("{models}/{path}")).unwrap();
        assert_eq!(res.bytes().await.unwrap().to_vec(), on_disk, "{path}");
    }
    let demo = get("/viewer/demo/phone-screen.js").await.unwrap();
    assert_eq!(demo.status(), StatusCode::OK);
}

#[test]
fn the_default_config_binds_loopback_only() {
    let cfg = ServerConfig::default();
    assert!(cfg.addr.ip().is_loopback());
    assert_eq!(cfg.addr.port(), 8080);
}

#[tokio::test]
async fn pages_of_other_origins_may_call_the_api() {
    let s = start().await;
    let origin = "https://shop.example";
    // the browser's preflight for a POST with a JSON body
    let res = s
        .client
        .request(reqwest::Method::OPTIONS, s.url("/api/render"))
        .header("Origin", origin)
        .header("Access-Control-Request-Method", "POST")
        .header("Access-Control-Request-Headers", "content-type")
        .send()
        .await
        .unwrap();
    assert!(res.status().is_success(), "{}", res.status());
    let h = res.headers();
    assert_eq!(h["access-control-allow-origin"], "*");
    assert!(h["access-control-allow-methods"].to_str().unwrap().contains("POST"));
    assert!(h["access-control-allow-headers"].to_str().unwrap().contains("content-type"));
    // the render itself, with the statistics headers readable by the page
    let scene = "version = 1\n[render]\nwidth = 4\nheight = 3\n[[objects]]\ntype = \"sphere\"\n\
                 center = [0, 0, -3]\nradius = 1\n";
    let res = s
        .client
        .post(s.url("/api/render"))
        .header("Origin", origin)
        .header("Content-Type", "application/toml")
        .body(scene)
        .send()
        .await
        .unwrap();
    assert_eq!(res.status(), StatusCode::OK);
    assert_eq!(res.headers()["access-control-allow-origin"], "*");
    assert!(res.headers()["access-control-expose-headers"]
        .to_str()
        .unwrap()
        .contains("x-sahne-rays"));
}

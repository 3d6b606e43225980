//! POV-Ray scenes (`text/x-povray`): rendered as their conversion is, errors located, includes
//! only from the files sent and POV-Ray's include folder.

use crate::util::*;

/// A red sphere left of centre and a white light, in POV-Ray's left-handed frame.
const RED_SPHERE: &str = r#"// a test scene
#warning "a warning from the scene"
camera { location <0, 0, -5> look_at <0, 0, 0> }
light_source { <5, 5, -5> color rgb <1, 1, 1> }
sphere { <-1, 0, 0>, 1 pigment { color rgb <1, 0, 0> } }
"#;

async fn post_pov(s: &TestServer, path: &str, body: &str) -> reqwest::Response {
    s.client
        .post(s.url(path))
        .header("content-type", "text/x-povray")
        .body(body.to_string())
        .send()
        .await
        .unwrap()
}

fn pixels(png: &[u8]) -> sahne_core::film::Image {
    sahne_io::decode_texture(png).unwrap()
}

#[tokio::test]
async fn a_pov_scene_renders_as_its_conversion_does() {
    let s = start().await;
    let res = post_pov(&s, "/api/render?width=40&height=30", RED_SPHERE).await;
    assert_eq!(res.status(), StatusCode::OK);
    assert_eq!(res.headers()["content-type"], "image/png");
    assert_eq!(res.headers()["x-sahne-warnings"], "1");
    let png = res.bytes().await.unwrap().to_vec();
    let img = pixels(&png);
    assert_eq!((img.width, img.height), (40, 30));
    // POV-Ray's x is to the right: the sphere is left of centre, the right side is background
    let left = img.get(12, 15);
    assert!(left.r > 0.2 && left.g < 0.05 && left.b < 0.05, "the red sphere: {left:?}");
    let right = img.get(32, 15);
    assert!(right.r < 0.01, "the black background: {right:?}");

    // the same scene converted here and sent as TOML: the same bytes
    let opts = sahne_pov::Options { image_size: Some((40, 30)), ..Default::default() };
    let converted = sahne_pov::read_str(RED_SPHERE, "scene.pov", &opts)
        .and_then(|r| sahne_pov::scene::convert(&r))
        .unwrap();
    let toml_text = toml::to_string(&converted.desc).unwrap();
    let res = s.post_toml("/api/render?width=40&height=30", &toml_text).await;
    assert_eq!(res.status(), StatusCode::OK);
    assert_eq!(res.headers()["x-sahne-warnings"], "0");
    assert_eq!(res.bytes().await.unwrap().to_vec(), png, "the .pov and its TOML differ");

    // and `sahne render` of the same file, when the binary is at hand (SAHNE_BIN)
    if let Some(bin) = std::env::var_os("SAHNE_BIN") {
        let dir = std::env::temp_dir().join(format!("sahne-server-pov-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let (scene, out) = (dir.join("red.pov"), dir.join("red.png"));
        std::fs::write(&scene, RED_SPHERE).unwrap();
        let status = std::process::Command::new(bin)
            .args(["render", "--quiet", "--width", "40", "--height", "30", "-o"])
            .arg(&out)
            .arg(&scene)
            .status()
            .unwrap();
        assert!(status.success());
        let cli = std::fs::read(&out).unwrap();
        assert_eq!(pixels(&cli).pixels, img.pixels, "the server and `sahne render` differ");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[tokio::test]
async fn a_pov_file_in_a_form_is_told_by_its_name_and_checked_with_warnings() {
    let s = start().await;
    let form = Form::new().part("scene", Part::text(RED_SPHERE).file_name("red.pov"));
    let res = s.client.post(s.url("/api/check")).multipart(form).send().await.unwrap();
    assert_eq!(res.status(), StatusCode::OK);
    let v: Value = res.json().await.unwrap();
    assert_eq!(v["ok"], true, "{v}");
    assert_eq!(v["summary"]["objects"], 1, "{v}");
    let w = &v["warnings"][0];
    assert_eq!(w["code"], "pov", "{v}");
    assert_eq!(w["line"], 2, "{v}");
    assert_eq!(w["file"], "red.pov", "{v}");
    assert!(w["message"].as_str().unwrap().contains("a warning from the scene"), "{v}");
}

#[tokio::test]
async fn a_bad_pov_scene_answers_400_with_its_line_and_column() {
    let s = start().await;
    let bad =
        "camera { location <0, 0, -5> }\nsphere { <0, 0, 0>, 1 pigment { colour rgb <1, 0, 0> }\n";
    let res = post_pov(&s, "/api/render", bad).await;
    let v = json_error(res, StatusCode::BAD_REQUEST, "pov").await;
    assert_eq!(v["error"]["file"], "scene.pov", "{v}");
    assert!(v["error"]["line"].as_u64().is_some(), "{v}");
    assert!(v["error"]["column"].as_u64().is_some(), "{v}");
    let text = v["error"]["text"].as_str().unwrap();
    let at = format!("scene.pov:{}:{}:", v["error"]["line"], v["error"]["column"]);
    assert!(text.starts_with(&at), "{text}");

    let res = post_pov(&s, "/api/check", bad).await;
    assert_eq!(res.status(), StatusCode::OK);
    let v: Value = res.json().await.unwrap();
    assert_eq!(v["ok"], false, "{v}");
    assert!(v["errors"][0]["line"].as_u64().is_some(), "{v}");
}

#[tokio::test]
async fn includes_outside_the_include_folder_are_refused() {
    let s = start().await;
    let root = std::path::Path::new(sahne_pov::SYSTEM_INCLUDE_DIR);
    let climb = format!("{}/../../../../etc/passwd", sahne_pov::SYSTEM_INCLUDE_DIR);
    for name in ["/etc/passwd", "../../../../../etc/passwd", climb.as_str(), "Cargo.toml"] {
        let scene = format!("#include \"{name}\"\nsphere {{ 0, 1 }}\n");
        let res = post_pov(&s, "/api/render", &scene).await;
        let v = json_error(res, StatusCode::BAD_REQUEST, "pov").await;
        assert_eq!(v["error"]["line"], 1, "{name}: {v}");
        assert!(v["error"]["message"].as_str().unwrap().contains("not found"), "{name}: {v}");
    }

    // a file sent with the scene is found; one from the include folder too, when there is one
    let form = Form::new()
        .part("scene", Part::text("#include \"parts/ball.inc\"\n").file_name("s.pov"))
        .part("parts/ball.inc", Part::text("sphere { 0, 1 pigment { color rgb 1 } }"));
    let res = s.client.post(s.url("/api/check")).multipart(form).send().await.unwrap();
    let v: Value = res.json().await.unwrap();
    assert_eq!(v["ok"], true, "{v}");
    assert_eq!(v["summary"]["objects"], 1, "{v}");
    if root.join("colors.inc").is_file() {
        let scene = "#include \"colors.inc\"\nsphere { 0, 1 pigment { color Red } }\n";
        let res = post_pov(&s, "/api/check", scene).await;
        let v: Value = res.json().await.unwrap();
        assert_eq!(v["ok"], true, "{v}");
    }
}

#[tokio::test]
async fn a_pov_scene_streams_with_its_warnings_in_the_start_event() {
    let s = start().await;
    let res = post_pov(&s, "/api/render/stream?width=16&height=12", RED_SPHERE).await;
    assert_eq!(res.status(), StatusCode::OK);
    let text = res.text().await.unwrap();
    let start = text
        .split("\n\n")
        .find(|b| b.starts_with("event: start"))
        .and_then(|b| b.lines().find_map(|l| l.strip_prefix("data: ")))
        .unwrap_or_else(|| panic!("no start event: {}", &text[..text.len().min(300)]));
    let start: Value = serde_json::from_str(start).unwrap();
    assert_eq!(start["width"], 16, "{start}");
    assert_eq!(start["warnings"][0]["code"], "pov", "{start}");
    assert_eq!(start["warnings"][0]["line"], 2, "{start}");
    assert!(text.contains("event: done"), "the stream ends");

    let res = post_pov(&s, "/api/render/stream", "sphere { <0, 0, 0> 1 }}").await;
    json_error(res, StatusCode::BAD_REQUEST, "pov").await;
}

//! Rendering and checking scenes, with and without assets.

use crate::util::*;

#[tokio::test]
async fn healthz_answers_ok() {
    let s = start().await;
    let res = s.client.get(s.url("/healthz")).send().await.unwrap();
    assert_eq!(res.status(), StatusCode::OK);
    assert_eq!(res.text().await.unwrap(), "ok");
}

#[tokio::test]
async fn render_returns_a_png_of_the_asked_size_with_a_lit_sphere() {
    let s = start().await;
    let res = s.post_toml("/api/render", &sphere_scene(32, 24, 1)).await;
    assert_eq!(res.status(), StatusCode::OK);
    assert_eq!(res.headers()["content-type"], "image/png");
    assert!(res.headers().contains_key("x-sahne-rays"));
    let png = res.bytes().await.unwrap();
    let img = sahne_io::decode_texture(&png).unwrap();
    assert_eq!((img.width, img.height), (32, 24));
    let centre = img.get(16, 12);
    assert!(centre.r > 0.05 && centre.r > centre.b, "the red sphere, lit: {centre:?}");
    assert_eq!(img.get(0, 0).r, 0.0, "the black background");

    // the query overrides the scene's size and samples
    let res =
        s.post_toml("/api/render?width=16&height=12&samples=2", &sphere_scene(32, 24, 1)).await;
    assert_eq!(res.status(), StatusCode::OK);
    let img = sahne_io::decode_texture(&res.bytes().await.unwrap()).unwrap();
    assert_eq!((img.width, img.height), (16, 12));
}

#[tokio::test]
async fn render_answers_exr_by_query_or_accept_and_takes_json_scenes() {
    let s = start().await;
    let exr_magic = [0x76, 0x2f, 0x31, 0x01];
    let res = s.post_toml("/api/render?format=exr", &sphere_scene(8, 6, 1)).await;
    assert_eq!(res.status(), StatusCode::OK);
    assert_eq!(res.headers()["content-type"], "image/x-exr");
    assert_eq!(res.bytes().await.unwrap()[..4], exr_magic);

    let json = r#"{"version": 1, "render": {"width": 8, "height": 6},
        "objects": [{"type": "sphere", "center": [0, 0, -3], "radius": 1}],
        "lights": [{"type": "point", "position": [5, 5, 5]}]}"#;
    let res = s
        .client
        .post(s.url("/api/render"))
        .header("content-type", "application/json")
        .header("accept", "image/x-exr")
        .body(json)
        .send()
        .await
        .unwrap();
    assert_eq!(res.status(), StatusCode::OK);
    assert_eq!(res.bytes().await.unwrap()[..4], exr_magic);

    let res = s.post_toml("/api/render?format=gif", &sphere_scene(8, 6, 1)).await;
    json_error(res, StatusCode::BAD_REQUEST, "bad_query").await;
}

#[tokio::test]
async fn check_summarizes_a_good_scene_and_locates_every_problem_of_a_bad_one() {
    let s = start().await;
    let res = s.post_toml("/api/check", &sphere_scene(32, 24, 1)).await;
    assert_eq!(res.status(), StatusCode::OK);
    let v: Value = res.json().await.unwrap();
    assert_eq!(v["ok"], true, "{v}");
    let sum = &v["summary"];
    assert_eq!(sum["objects"], 1);
    assert_eq!(sum["lights"], 1);
    assert_eq!(sum["triangles"], 0);
    assert_eq!(sum["width"], 32);
    assert_eq!(sum["bounds"]["min"][2].as_f64().unwrap(), -4.0);
    assert_eq!(v["warnings"].as_array().unwrap().len(), 0);

    let res = s.post_toml("/api/check", BAD_RADIUS).await;
    assert_eq!(res.status(), StatusCode::OK);
    let v: Value = res.json().await.unwrap();
    assert_eq!(v["ok"], false, "{v}");
    let e = &v["errors"][0];
    assert_eq!(e["path"], "objects[0].radius");
    assert_eq!(e["line"], 5);
    assert_eq!(e["column"], 10);
    assert!(e["message"].as_str().unwrap().contains("positive"), "{e}");

    // a scene over the limits is fine, with a warning
    let res = s.post_toml("/api/check?samples=100000", &sphere_scene(32, 24, 1)).await;
    let v: Value = res.json().await.unwrap();
    assert_eq!(v["ok"], true);
    assert_eq!(v["warnings"][0]["code"], "too_many_samples", "{v}");
}

#[tokio::test]
async fn render_of_a_bad_scene_is_a_400_naming_line_column_and_key_path() {
    let s = start().await;
    let res = s.post_toml("/api/render", BAD_RADIUS).await;
    let v = json_error(res, StatusCode::BAD_REQUEST, "scene").await;
    assert_eq!(v["error"]["path"], "objects[0].radius");
    assert_eq!(v["error"]["line"], 5);
    assert_eq!(v["error"]["column"], 10);
    assert!(v["error"]["text"].as_str().unwrap().starts_with("scene.toml:5:10: objects[0].radius"));
    assert_eq!(v["errors"].as_array().unwrap().len(), 1);

    let res = s.post_toml("/api/render", "version = 1\n[[objects]]\ntype = \"cube\"\n").await;
    let v = json_error(res, StatusCode::BAD_REQUEST, "scene").await;
    assert!(v["error"]["message"].as_str().unwrap().contains("sphere"), "lists valid types: {v}");
}

#[tokio::test]
async fn assets_come_only_from_the_request_and_paths_may_not_leave_the_scene_folder() {
    let s = start().await;
    let mesh_scene = |file: &str| {
        format!(
            "version = 1\n[render]\nwidth = 16\nheight = 12\n\n[[objects]]\ntype = \"mesh\"\n\
             file = \"{file}\"\n\n[[lights]]\ntype = \"point\"\nposition = [0, 0, 5]\n"
        )
    };
    // a traversal in the scene: a clear 400 naming the key, and nothing read
    for file in ["../../etc/passwd", "/etc/passwd", "meshes/../../x.obj"] {
        let res = s.post_toml("/api/render", &mesh_scene(file)).await;
        let v = json_error(res, StatusCode::BAD_REQUEST, "path_outside").await;
        assert_eq!(v["error"]["path"], "objects[0].file", "{v}");
        assert_eq!(
            (v["error"]["line"].as_u64(), v["error"]["column"].as_u64()),
            (Some(8), Some(8))
        );
        assert!(v["error"]["message"].as_str().unwrap().contains("files sent with it"), "{v}");
        assert!(!v.to_string().contains("root:"), "{v}");
        let res = s.post_toml("/api/check", &mesh_scene(file)).await;
        let v: Value = res.json().await.unwrap();
        assert_eq!(v["ok"], false);
        assert_eq!(v["errors"][0]["path"], "objects[0].file", "{v}");
    }
    let json = r#"{"version": 1, "objects": [{"type": "mesh", "file": "../secret.obj"}]}"#;
    let res = s
        .client
        .post(s.url("/api/render"))
        .header("content-type", "application/json")
        .body(json)
        .send()
        .await
        .unwrap();
    let v = json_error(res, StatusCode::BAD_REQUEST, "path_outside").await;
    assert_eq!(v["error"]["path"], "objects[0].file", "{v}");

    // a file the request did not send is not looked for on the server
    let res = s.post_toml("/api/render", &mesh_scene("Cargo.obj")).await;
    let v = json_error(res, StatusCode::BAD_REQUEST, "scene").await;
    assert!(v["error"]["message"].as_str().unwrap().contains("sent"), "{v}");

    // a traversal in an asset part's name
    let form = Form::new()
        .part("scene", Part::text(mesh_scene("a.obj")).mime_str("application/toml").unwrap())
        .part("../../etc/passwd", Part::bytes(b"v 0 0 0".to_vec()));
    let res = s.client.post(s.url("/api/render")).multipart(form).send().await.unwrap();
    json_error(res, StatusCode::BAD_REQUEST, "path_outside").await;

    // the mesh sent with the scene is used (the part named as browsers name it, not RFC 5987)
    let obj = "v -1 -1 -3\nv 1 -1 -3\nv 0 1 -3\nf 1 2 3\n";
    let form = Form::new()
        .percent_encode_noop()
        .part("scene", Part::text(mesh_scene("meshes/tri.obj")).file_name("tri-scene.toml"))
        .part("meshes/tri.obj", Part::bytes(obj.as_bytes().to_vec()));
    let res = s.client.post(s.url("/api/render")).multipart(form).send().await.unwrap();
    assert_eq!(res.status(), StatusCode::OK);
    let img = sahne_io::decode_texture(&res.bytes().await.unwrap()).unwrap();
    assert!(img.get(8, 6).r > 0.0, "the triangle is lit");
    assert_eq!(img.get(0, 0).r, 0.0);
}

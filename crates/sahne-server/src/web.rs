//! Files built into the binary: the web app from `web/` (served at `/`) and the example scenes
//! from `scenes/` (listed at `GET /api/scenes`). `build.rs` lists them.

use std::collections::HashMap;
use std::sync::OnceLock;

use axum::extract::Path;
use axum::http::{header, HeaderMap, HeaderValue, Method, StatusCode, Uri};
use axum::response::{IntoResponse, Response};
use axum::Json;
use serde_json::{json, Value};

use crate::error::ApiError;

/// A file built into the binary.
pub(crate) struct EmbeddedFile {
    /// `/`-separated path relative to its folder.
    pub path: &'static str,
    /// Its bytes.
    pub bytes: &'static [u8],
    /// A strong ETag (quoted content hash).
    pub etag: &'static str,
}

include!(concat!(env!("OUT_DIR"), "/embedded.rs"));

fn index(files: &'static [EmbeddedFile]) -> HashMap<&'static str, &'static EmbeddedFile> {
    files.iter().map(|f| (f.path, f)).collect()
}

fn web_files() -> &'static HashMap<&'static str, &'static EmbeddedFile> {
    static MAP: OnceLock<HashMap<&'static str, &'static EmbeddedFile>> = OnceLock::new();
    MAP.get_or_init(|| index(WEB_FILES))
}

fn scene_files() -> &'static HashMap<&'static str, &'static EmbeddedFile> {
    static MAP: OnceLock<HashMap<&'static str, &'static EmbeddedFile>> = OnceLock::new();
    MAP.get_or_init(|| index(SCENE_FILES))
}

/// How many files of the web app are built in.
pub(crate) fn web_file_count() -> usize {
    WEB_FILES.len()
}

/// The media type of a file, by its extension. `.wasm` must be `application/wasm`, or
/// `WebAssembly.instantiateStreaming` refuses it.
pub(crate) fn media_type(path: &str) -> &'static str {
    let ext = path.rsplit_once('.').map(|(_, e)| e.to_ascii_lowercase()).unwrap_or_default();
    match ext.as_str() {
        "html" | "htm" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "css" => "text/css; charset=utf-8",
        "wasm" => "application/wasm",
        "json" | "map" => "application/json",
        "webmanifest" => "application/manifest+json",
        "svg" => "image/svg+xml",
        "png" => "image/png",
        "jpg" | "jpeg" => "image/jpeg",
        "gif" => "image/gif",
        "webp" => "image/webp",
        "ico" => "image/x-icon",
        "woff" => "font/woff",
        "woff2" => "font/woff2",
        "txt" | "obj" => "text/plain; charset=utf-8",
        "toml" => "application/toml",
        "gltf" => "model/gltf+json",
        "glb" => "model/gltf-binary",
        "md" => "text/markdown; charset=utf-8",
        _ => "application/octet-stream",
    }
}

/// Answers with an embedded file: its media type, an ETag, and 304 when the client has it.
fn file_response(file: &EmbeddedFile, method: &Method, headers: &HeaderMap) -> Response {
    let fresh = headers
        .get(header::IF_NONE_MATCH)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|v| v.split(',').any(|t| t.trim() == file.etag || t.trim() == "*"));
    let mut res = if fresh {
        StatusCode::NOT_MODIFIED.into_response()
    } else if method == Method::HEAD {
        let mut r = ().into_response();
        r.headers_mut().insert(header::CONTENT_LENGTH, HeaderValue::from(file.bytes.len()));
        r
    } else {
        file.bytes.into_response()
    };
    let h = res.headers_mut();
    h.insert(header::CONTENT_TYPE, HeaderValue::from_static(media_type(file.path)));
    h.insert(header::ETAG, HeaderValue::from_static(file.etag));
    // always revalidate: the ETag makes that cheap, and a rebuilt server never serves stale JS
    h.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-cache"));
    res
}

/// Shown at `/` when the web app was not built into this server.
const NO_WEB_APP: &str = "<!doctype html><meta charset=utf-8><title>Sahne</title>\
<h1>Sahne render server</h1><p>The web app was not built into this server: run \
<code>web/build.sh</code>, then build the server again. The HTTP API works: see \
<code>docs/api.md</code> (<code>POST /api/render</code>, <code>POST /api/check</code>, \
<code>GET /api/scenes</code>).</p>";

/// Every path that no route takes: a file of the web app, or 404.
pub(crate) async fn static_handler(method: Method, uri: Uri, headers: HeaderMap) -> Response {
    let path = uri.path().trim_start_matches('/');
    if path == "api" || path.starts_with("api/") {
        return ApiError::new(StatusCode::NOT_FOUND, "not_found", format!("no API at `/{path}`"))
            .into_response();
    }
    if method != Method::GET && method != Method::HEAD {
        return ApiError::new(
            StatusCode::METHOD_NOT_ALLOWED,
            "method_not_allowed",
            "the web app's files are read with GET",
        )
        .into_response();
    }
    let path = percent_decode(path);
    let wanted =
        if path.is_empty() || path.ends_with('/') { format!("{path}index.html") } else { path };
    if let Some(file) = web_files().get(wanted.as_str()) {
        return file_response(file, &method, &headers);
    }
    if wanted == "index.html" {
        let mut res = NO_WEB_APP.into_response();
        res.headers_mut()
            .insert(header::CONTENT_TYPE, HeaderValue::from_static(media_type("x.html")));
        return res;
    }
    (StatusCode::NOT_FOUND, "not found\n").into_response()
}

/// `%20` and friends in a request path; anything malformed stays as it is.
pub(crate) fn percent_decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let hex = |c: u8| (c as char).to_digit(16);
        if b[i] == b'%' && i + 2 < b.len() {
            if let (Some(h), Some(l)) = (hex(b[i + 1]), hex(b[i + 2])) {
                out.push((h * 16 + l) as u8);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    String::from_utf8(out).unwrap_or_else(|_| s.to_string())
}

/// An example scene: a `.toml` or `.json` file of `scenes/`.
fn is_scene(path: &str) -> bool {
    path.ends_with(".toml") || path.ends_with(".json")
}

/// A scene's name: its path without the extension.
fn scene_name(path: &str) -> &str {
    path.rsplit_once('.').map_or(path, |(stem, _)| stem)
}

/// The title of a scene: its first comment line (`# Title: A room` or `# A room`).
fn scene_title(text: &str) -> Option<String> {
    let first = text.lines().map(str::trim).find(|l| !l.is_empty())?;
    let comment = first.strip_prefix('#')?.trim();
    let title = match comment.get(..6) {
        Some(p) if p.eq_ignore_ascii_case("title:") => comment[6..].trim(),
        _ => comment,
    };
    (!title.is_empty()).then(|| title.to_string())
}

/// `GET /api/scenes`: every example scene with its text, and the other files of `scenes/`
/// (meshes, textures) that scenes may use.
pub(crate) async fn scenes_handler() -> Json<Value> {
    let mut scenes = Vec::new();
    let mut assets = Vec::new();
    for f in SCENE_FILES {
        let text = std::str::from_utf8(f.bytes).ok();
        match text {
            Some(text) if is_scene(f.path) => {
                let name = scene_name(f.path);
                let format = if f.path.ends_with(".json") { "json" } else { "toml" };
                scenes.push(json!({
                    "name": name, "file": f.path, "title": scene_title(text), "format": format,
                    "url": format!("/api/scenes/{name}"), "text": text,
                }));
            }
            _ => assets.push(json!({
                "path": f.path, "url": format!("/api/scene-files/{}", f.path), "bytes": f.bytes.len(),
            })),
        }
    }
    Json(json!({ "scenes": scenes, "assets": assets }))
}

/// `GET /api/scenes/{name}`: the scene's text (`name` with or without its extension).
pub(crate) async fn scene_handler(Path(name): Path<String>, headers: HeaderMap) -> Response {
    let files = scene_files();
    let found = [format!("{name}.toml"), format!("{name}.json"), name.clone()]
        .into_iter()
        .find_map(|p| files.get(p.as_str()).filter(|f| is_scene(f.path)));
    match found {
        Some(f) => file_response(f, &Method::GET, &headers),
        None => {
            ApiError::new(StatusCode::NOT_FOUND, "not_found", format!("no example scene `{name}`"))
                .into_response()
        }
    }
}

/// `GET /api/scene-files/{*path}`: any file of `scenes/`, such as a mesh a scene uses.
pub(crate) async fn scene_file_handler(Path(path): Path<String>, headers: HeaderMap) -> Response {
    match scene_files().get(path.as_str()) {
        Some(f) => file_response(f, &Method::GET, &headers),
        None => {
            ApiError::new(StatusCode::NOT_FOUND, "not_found", format!("no scene file `{path}`"))
                .into_response()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn titles_come_from_the_first_comment() {
        assert_eq!(scene_title("# Title: A room\nversion = 1").as_deref(), Some("A room"));
        assert_eq!(scene_title("\n# Three spheres\n").as_deref(), Some("Three spheres"));
        assert_eq!(scene_title("version = 1\n# late"), None);
    }

    #[test]
    fn wasm_and_scripts_get_their_media_types() {
        assert_eq!(media_type("pkg/sahne_wasm_bg.wasm"), "application/wasm");
        assert_eq!(media_type("worker.js"), "text/javascript; charset=utf-8");
        assert_eq!(media_type("INDEX.HTML"), "text/html; charset=utf-8");
    }

    #[test]
    fn percent_escapes_are_decoded() {
        assert_eq!(percent_decode("a%20b.png"), "a b.png");
        assert_eq!(percent_decode("100%"), "100%");
        assert_eq!(percent_decode("%zz"), "%zz");
    }
}

//! Reading a scene from a request: a TOML, JSON or POV-Ray body chosen by `Content-Type`, or a
//! `multipart/form-data` form with a part `scene` and one part per asset, named by the path the
//! scene uses for it. Assets come only from the request, never from the server's files (a
//! POV-Ray scene's `#include`s may also come from POV-Ray's standard include folder: see
//! [`crate::pov`]).

use axum::body::Bytes;
use axum::extract::{FromRequest, Multipart, Request};
use axum::http::{header, HeaderMap, StatusCode};
use sahne_io::{AssetResolver, IoError, MemoryResolver};
use sahne_scene::Format;

use crate::config::Limits;
use crate::error::ApiError;

/// The language of a sent scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum InputFormat {
    /// A scene document in Sahne's format (TOML or JSON).
    Scene(Format),
    /// POV-Ray's scene description language, converted by `sahne-pov`.
    Pov,
}

impl InputFormat {
    /// The format named by a media type (`text/x-povray` or `application/x-povray` for
    /// POV-Ray), if it names one.
    fn from_media_type(media: &str) -> Option<InputFormat> {
        match media {
            "text/x-povray" | "application/x-povray" | "text/x-pov" => Some(InputFormat::Pov),
            _ => Format::from_media_type(media).map(InputFormat::Scene),
        }
    }

    /// A form part's format: its media type, then its file name (`.pov`), then its text.
    fn detect(media: Option<&str>, name: Option<&str>, text: &str) -> InputFormat {
        if let Some(f) = media.and_then(InputFormat::from_media_type) {
            return f;
        }
        if name.is_some_and(|n| n.to_ascii_lowercase().ends_with(".pov")) {
            return InputFormat::Pov;
        }
        InputFormat::Scene(Format::detect(media, name, text))
    }

    /// The file name used in messages when the request gives none.
    fn default_file(self) -> &'static str {
        match self {
            InputFormat::Scene(f) => f.default_file(),
            InputFormat::Pov => "scene.pov",
        }
    }
}

/// A scene as sent, not yet parsed.
pub(crate) struct SceneInput {
    /// The scene document.
    pub text: String,
    /// TOML, JSON or POV-Ray.
    pub format: InputFormat,
    /// The name used in messages (`scene.toml`, or the name of the uploaded file).
    pub file: String,
    /// The files sent with it.
    pub assets: SentFiles,
}

/// The files sent with a scene, looked up by the scene's relative paths. `a/../b` finds `b`;
/// a path that leaves the scene's folder, or an absolute one, is refused.
#[derive(Default)]
pub(crate) struct SentFiles {
    files: MemoryResolver,
    names: Vec<String>,
}

impl SentFiles {
    /// Adds the file at `path` (already checked by [`relative_path`]).
    fn insert(&mut self, path: String, bytes: Vec<u8>) {
        self.names.push(path.clone());
        self.files.insert(path, bytes);
    }

    /// The paths sent, in the order they came.
    pub(crate) fn names(&self) -> &[String] {
        &self.names
    }

    /// The file sent at `path` (relative to the scene's folder), if any.
    pub(crate) fn get(&self, path: &str) -> Option<Vec<u8>> {
        let rel = relative_path(path).ok()?;
        self.files.load(&rel).ok()
    }
}

impl AssetResolver for SentFiles {
    fn load(&self, path: &str) -> Result<Vec<u8>, IoError> {
        let rel = relative_path(path).map_err(|_| IoError::OutsideRoot { path: path.into() })?;
        self.files.load(&rel)
    }
}

/// `path` made plain (`.` and empty segments dropped, `..` applied), or why it is refused:
/// absolute, Windows-style, or leaving the scene's folder.
pub(crate) fn relative_path(path: &str) -> Result<String, &'static str> {
    if path.is_empty() {
        return Err("is empty");
    }
    if path.starts_with('/') || path.contains('\\') || path.contains('\0') {
        return Err("must be a relative path with `/` separators");
    }
    let mut parts: Vec<&str> = Vec::new();
    for (i, seg) in path.split('/').enumerate() {
        match seg {
            "" | "." => {}
            ".." => {
                if parts.pop().is_none() {
                    return Err("leaves the scene's folder");
                }
            }
            s if i == 0 && s.ends_with(':') => return Err("must be a relative path"),
            s => parts.push(s),
        }
    }
    if parts.is_empty() {
        return Err("names no file");
    }
    Ok(parts.join("/"))
}

/// The media type of a `Content-Type` value, without parameters, in lower case.
fn media_type(value: &str) -> String {
    value.split(';').next().unwrap_or("").trim().to_ascii_lowercase()
}

const ACCEPTED: &str = "application/toml (or text/x-toml), application/json, text/x-povray, \
                        or multipart/form-data with a part `scene`";

/// Reads the scene and its files from `req`, within the size and time limits.
pub(crate) async fn read_scene(req: Request, limits: &Limits) -> Result<SceneInput, ApiError> {
    let time = limits.max_upload_time;
    match tokio::time::timeout(time, read_body(req, limits.max_request_bytes)).await {
        Ok(read) => read,
        Err(_) => Err(ApiError::new(
            StatusCode::REQUEST_TIMEOUT,
            "slow_upload",
            format!(
                "the request body took longer than this server's limit of {:.1} s to arrive",
                time.as_secs_f64()
            ),
        )
        .with("limit_seconds", time.as_secs_f64())),
    }
}

/// Reads the scene and its files from `req`, within `max_bytes`.
async fn read_body(req: Request, max_bytes: usize) -> Result<SceneInput, ApiError> {
    check_length(req.headers(), max_bytes)?;
    let Some(ct) = req.headers().get(header::CONTENT_TYPE) else {
        return Err(unsupported(format!("the request has no Content-Type; send {ACCEPTED}")));
    };
    let media = media_type(ct.to_str().unwrap_or(""));
    if media == "multipart/form-data" {
        return read_multipart(req, max_bytes).await;
    }
    let Some(format) = InputFormat::from_media_type(&media) else {
        return Err(unsupported(format!("Content-Type `{media}` is not a scene; send {ACCEPTED}")));
    };
    let bytes = Bytes::from_request(req, &())
        .await
        .map_err(|e| body_error(e.status(), &e.body_text(), max_bytes))?;
    let text = utf8(bytes.to_vec(), "the request body")?;
    let file = format.default_file().to_string();
    Ok(SceneInput { text, format, file, assets: SentFiles::default() })
}

/// 413 before reading a body whose announced length is over the limit.
fn check_length(headers: &HeaderMap, max_bytes: usize) -> Result<(), ApiError> {
    let announced = headers
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    match announced {
        Some(n) if n > max_bytes as u64 => Err(too_large(max_bytes).with("length", n)),
        _ => Ok(()),
    }
}

async fn read_multipart(req: Request, max_bytes: usize) -> Result<SceneInput, ApiError> {
    let mut form = Multipart::from_request(req, &())
        .await
        .map_err(|e| ApiError::bad_request("bad_multipart", e.body_text()))?;
    let mut scene: Option<(String, InputFormat, String)> = None;
    let mut assets = SentFiles::default();
    loop {
        let field = form.next_field().await.map_err(|e| multipart_error(&e, max_bytes))?;
        let Some(field) = field else { break };
        let name = field_name(&field);
        let file_name = field.file_name().map(str::to_string);
        let media = field.content_type().map(media_type);
        let bytes = field.bytes().await.map_err(|e| multipart_error(&e, max_bytes))?;
        if name == "scene" {
            if scene.is_some() {
                return Err(ApiError::bad_request(
                    "bad_multipart",
                    "the form has two parts `scene`",
                ));
            }
            let text = utf8(bytes.to_vec(), "the part `scene`")?;
            let format = InputFormat::detect(media.as_deref(), file_name.as_deref(), &text);
            let file = display_name(file_name.as_deref(), format);
            scene = Some((text, format, file));
        } else {
            let path = relative_path(&name).map_err(|why| {
                ApiError::bad_request(
                    "path_outside",
                    format!(
                        "asset part `{name}` {why}: parts are named by the path the scene uses, \
                         relative to the scene's folder and inside it"
                    ),
                )
                .with("path", name.clone())
            })?;
            assets.insert(path, bytes.to_vec());
        }
    }
    let Some((text, format, file)) = scene else {
        return Err(ApiError::bad_request(
            "missing_scene",
            "the form has no part named `scene`; put the scene document there and each asset \
             in a part named by its relative path",
        ));
    };
    Ok(SceneInput { text, format, file, assets })
}

/// A part's name: `name="..."` as browsers and curl send it, or `name*=utf-8''...` (RFC 5987,
/// percent-encoded) as some clients do for names with `/`.
fn field_name(field: &axum::extract::multipart::Field<'_>) -> String {
    if let Some(n) = field.name() {
        return n.to_string();
    }
    let disposition =
        field.headers().get(header::CONTENT_DISPOSITION).and_then(|v| v.to_str().ok());
    let extended = disposition.and_then(|d| {
        d.split(';').map(str::trim).find_map(|p| p.strip_prefix("name*=")).map(|v| {
            let v = v.trim_matches('"');
            let v = match v.get(..7) {
                Some(p) if p.eq_ignore_ascii_case("utf-8''") => &v[7..],
                _ => v,
            };
            crate::web::percent_decode(v)
        })
    });
    extended.unwrap_or_default()
}

/// The uploaded file's own name (its last segment only) for messages, or `scene.toml`.
fn display_name(file_name: Option<&str>, format: InputFormat) -> String {
    let base = file_name.and_then(|n| n.rsplit(['/', '\\']).next()).filter(|n| !n.is_empty());
    base.map_or_else(|| format.default_file().to_string(), str::to_string)
}

fn utf8(bytes: Vec<u8>, what: &str) -> Result<String, ApiError> {
    String::from_utf8(bytes)
        .map_err(|e| ApiError::bad_request("not_utf8", format!("{what} is not UTF-8 text ({e})")))
}

fn unsupported(message: String) -> ApiError {
    ApiError::new(StatusCode::UNSUPPORTED_MEDIA_TYPE, "unsupported_media_type", message)
}

fn too_large(max_bytes: usize) -> ApiError {
    ApiError::new(
        StatusCode::PAYLOAD_TOO_LARGE,
        "too_large",
        format!("the request is larger than this server's limit of {max_bytes} bytes"),
    )
    .with("limit", max_bytes)
}

fn body_error(status: StatusCode, text: &str, max_bytes: usize) -> ApiError {
    if status == StatusCode::PAYLOAD_TOO_LARGE {
        too_large(max_bytes)
    } else {
        ApiError::bad_request("bad_body", format!("cannot read the request body: {text}"))
    }
}

fn multipart_error(e: &axum::extract::multipart::MultipartError, max_bytes: usize) -> ApiError {
    if e.status() == StatusCode::PAYLOAD_TOO_LARGE {
        too_large(max_bytes)
    } else {
        ApiError::bad_request("bad_multipart", format!("cannot read the form: {}", e.body_text()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_paths_are_made_plain_and_escapes_refused() {
        assert_eq!(relative_path("./meshes//a.obj").unwrap(), "meshes/a.obj");
        assert_eq!(relative_path("meshes/../a.obj").unwrap(), "a.obj");
        assert!(relative_path("../../etc/passwd").is_err());
        assert!(relative_path("a/../../b").is_err());
        assert!(relative_path("/etc/passwd").is_err());
        assert!(relative_path("C:/x.obj").is_err());
        assert!(relative_path("..\\x.obj").is_err());
        assert!(relative_path("").is_err());
        assert!(relative_path("./").is_err());
    }

    #[test]
    fn a_parts_format_comes_from_its_media_type_then_its_name_then_its_text() {
        let media = media_type("Application/JSON; charset=utf-8");
        assert_eq!(Format::detect(Some(&media), Some("a.toml"), ""), Format::Json);
        assert_eq!(Format::detect(None, Some("a.JSON"), ""), Format::Json);
        assert_eq!(Format::detect(Some("application/octet-stream"), None, "{}"), Format::Json);
        assert_eq!(Format::detect(Some("application/octet-stream"), None, "a = 1"), Format::Toml);
    }

    #[test]
    fn povray_is_told_by_its_media_type_or_its_file_name() {
        assert_eq!(InputFormat::from_media_type("text/x-povray"), Some(InputFormat::Pov));
        let toml = InputFormat::Scene(Format::Toml);
        assert_eq!(InputFormat::from_media_type("text/x-toml"), Some(toml));
        assert_eq!(InputFormat::detect(None, Some("Balls.POV"), "sphere {}"), InputFormat::Pov);
        assert_eq!(InputFormat::detect(Some("text/x-toml"), Some("a.pov"), ""), toml);
        assert_eq!(InputFormat::detect(None, Some("a.toml"), "a = 1"), toml);
    }

    #[test]
    fn sent_files_refuse_paths_outside_the_scene_folder() {
        let mut f = SentFiles::default();
        f.insert("m/a.obj".into(), b"v 0 0 0".to_vec());
        assert_eq!(f.load("m/x/../a.obj").unwrap(), b"v 0 0 0");
        assert!(matches!(f.load("../../etc/passwd"), Err(IoError::OutsideRoot { .. })));
        assert!(matches!(f.load("b.obj"), Err(IoError::NotFound { .. })));
    }
}

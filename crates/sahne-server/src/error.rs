//! Error answers: every error is JSON `{"error": {"code", "message", ...}}` with the status
//! that says whose fault it is. Scene errors add `"errors"`, every problem of the scene. Bugs
//! answer 500 with a log id and nothing else: the details (which may name files of the server)
//! go only to the log.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::OnceLock;

use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use serde_json::{json, Map, Value};

use sahne_scene::{Problem, SceneError};

/// An answer that is not the one asked for.
#[derive(Debug)]
pub(crate) struct ApiError {
    status: StatusCode,
    error: Map<String, Value>,
    errors: Option<Vec<Value>>,
    retry_after: Option<u32>,
}

impl ApiError {
    /// An error with a status, a stable machine-readable `code` and a message for people.
    pub(crate) fn new(status: StatusCode, code: &str, message: impl Into<String>) -> Self {
        let mut error = Map::new();
        error.insert("code".into(), code.into());
        error.insert("message".into(), message.into().into());
        ApiError { status, error, errors: None, retry_after: None }
    }

    /// 400: the request itself is wrong.
    pub(crate) fn bad_request(code: &str, message: impl Into<String>) -> Self {
        Self::new(StatusCode::BAD_REQUEST, code, message)
    }

    /// 422: the scene is fine but asks for more than this server allows.
    pub(crate) fn limit(code: &str, message: impl Into<String>) -> Self {
        Self::new(StatusCode::UNPROCESSABLE_ENTITY, code, message)
    }

    /// Adds a field to the `error` object.
    pub(crate) fn with(mut self, key: &str, value: impl Into<Value>) -> Self {
        self.error.insert(key.into(), value.into());
        self
    }

    /// Sets the `errors` list (every problem, as [`problem_json`] gives them).
    pub(crate) fn with_errors(mut self, errors: Vec<Value>) -> Self {
        self.errors = Some(errors);
        self
    }

    /// Asks the client to try again after `seconds` (the `Retry-After` header).
    pub(crate) fn retry_after(mut self, seconds: u32) -> Self {
        self.retry_after = Some(seconds);
        self
    }

    /// 400 for a scene with problems: the first one as `error` (plus `text`, all of them as
    /// the CLI prints them), and all of them as `errors`.
    pub(crate) fn scene(err: &SceneError) -> Self {
        let errors: Vec<Value> = err.problems.iter().map(problem_json).collect();
        let mut e = Self::bad_request("scene", err.to_string());
        if let Some(Value::Object(first)) = errors.first() {
            e.error.extend(first.clone());
        }
        e.error.insert("code".into(), "scene".into());
        // every problem as `file:line:col: path: message` lines, as the CLI prints them
        e.error.insert("text".into(), err.to_string().into());
        e.errors = Some(errors);
        e
    }

    /// 500 for a bug: logs `detail` under a fresh id and answers with the id only.
    pub(crate) fn internal(detail: &str) -> Self {
        let id = log_id();
        log::error!("[{id}] internal error: {detail}");
        Self::new(
            StatusCode::INTERNAL_SERVER_ERROR,
            "internal",
            format!("internal error; the server's log has the details under id {id}"),
        )
        .with("log_id", id)
    }

    /// The status this error answers with.
    pub(crate) fn status(&self) -> StatusCode {
        self.status
    }

    /// The JSON body.
    pub(crate) fn body(&self) -> Value {
        let mut body = json!({ "error": self.error });
        if let Some(errors) = &self.errors {
            body["errors"] = Value::Array(errors.clone());
        }
        body
    }
}

/// One scene problem as JSON: `message`, `path`, `line`, `column` (the last two may be null).
pub(crate) fn problem_json(p: &Problem) -> Value {
    json!({ "message": p.message, "path": p.path, "line": p.line, "column": p.column })
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let mut res = (self.status, axum::Json(self.body())).into_response();
        if let Some(s) = self.retry_after {
            res.headers_mut().insert(header::RETRY_AFTER, HeaderValue::from(s));
        }
        res
    }
}

/// A short id that is unique within this server's life and unlikely to repeat across
/// restarts: seconds at start-up, then a counter.
pub(crate) fn log_id() -> String {
    static START: OnceLock<u64> = OnceLock::new();
    static NEXT: AtomicU64 = AtomicU64::new(1);
    let start = *START.get_or_init(|| {
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs())
    });
    format!("{:08x}-{:04x}", start & 0xffff_ffff, NEXT.fetch_add(1, Ordering::Relaxed))
}

/// Answers a panic inside a handler: 500 with a log id; the panic's message goes to the log.
pub(crate) fn panic_response(panic: Box<dyn std::any::Any + Send + 'static>) -> Response {
    ApiError::internal(&format!("a request handler panicked: {}", panic_message(&*panic)))
        .into_response()
}

/// The text of a panic payload, where it has one.
pub(crate) fn panic_message(panic: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = panic.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = panic.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_answers_500_with_a_log_id_and_no_details() {
        let res = panic_response(Box::new("index out of bounds in /home/x/src/secret.rs"));
        assert_eq!(res.status(), StatusCode::INTERNAL_SERVER_ERROR);
        let body = ApiError::internal("panicked in /home/x/src/secret.rs").body().to_string();
        assert!(body.contains("log_id"), "{body}");
        assert!(!body.contains("secret"), "{body}");
    }

    #[test]
    fn log_ids_differ() {
        assert_ne!(log_id(), log_id());
    }
}

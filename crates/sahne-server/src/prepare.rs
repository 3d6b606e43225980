//! From a sent scene to a description ready to build: parse it with the query's overrides put in
//! before it is validated (`sahne_scene::parse_with_overrides`, as the CLI and the page do),
//! check the server's limits, and refuse file paths that leave the scene's folder. Runs on the
//! render pool (parsing a large document is CPU work).

use serde::Deserialize;
use serde_json::Value;

use sahne_scene::{Built, Format, OverrideSource, Overrides, SceneDesc};

use crate::config::Limits;
use crate::error::ApiError;
use crate::input::{relative_path, InputFormat, SceneInput};

/// What the query string of `/api/render`, `/api/render/stream` and `/api/check` may say.
/// Unknown keys are refused, so a misspelt `sample=` does not pass unnoticed.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RenderQuery {
    /// Overrides `render.width`.
    pub width: Option<u32>,
    /// Overrides `render.height`.
    pub height: Option<u32>,
    /// Overrides `render.samples`.
    pub samples: Option<u32>,
    /// Overrides `render.seed`.
    pub seed: Option<u64>,
    /// `png` or `exr` (only for `/api/render`).
    pub format: Option<String>,
}

/// A sent scene read: its description, and the warnings of its reading (a POV-Ray scene's
/// features read but not rendered, as JSON objects of [`crate::pov::warning_json`]).
pub(crate) struct Prepared {
    /// The scene, validated, with the query's overrides.
    pub desc: SceneDesc,
    /// The reader's warnings, in the order they were met.
    pub warnings: Vec<Value>,
}

/// Parses the scene (or converts a POV-Ray scene) and applies `query`; `Err` is the answer to
/// give.
pub(crate) fn prepare(
    input: &SceneInput,
    query: &RenderQuery,
    limits: &Limits,
) -> Result<Prepared, ApiError> {
    let (desc, warnings) = match input.format {
        InputFormat::Scene(format) => {
            // paths first: a traversal is named as such, whatever else is wrong with the scene
            check_paths(&input.text, format, &input.file)?;
            let desc = sahne_scene::parse_with_overrides(
                &input.text,
                format,
                &input.file,
                &query.overrides(),
                OverrideSource::Query,
                &limits.scene,
            )
            .map_err(|e| ApiError::scene(&e))?;
            (desc, Vec::new())
        }
        InputFormat::Pov => {
            let max_bytes = limits.max_request_bytes as u64;
            let (mut desc, warnings) =
                crate::pov::convert(&input.text, &input.file, &input.assets, query, max_bytes)?;
            sahne_scene::apply_overrides(
                &mut desc,
                &query.overrides(),
                OverrideSource::Query,
                &input.file,
            )
            .map_err(|e| ApiError::scene(&e))?;
            (desc, warnings.iter().map(crate::pov::warning_json).collect())
        }
    };
    check_limits(&desc, limits)?;
    Ok(Prepared { desc, warnings })
}

/// [`prepare`], then the scene built with the files sent with it, within the readers' limits:
/// what `/api/render` and its stream render, and the reading's warnings.
pub(crate) fn build(
    input: &SceneInput,
    query: &RenderQuery,
    limits: &Limits,
) -> Result<(Built, Vec<Value>), ApiError> {
    let Prepared { desc, warnings } = prepare(input, query, limits)?;
    let models = sahne_scene::Models::new();
    sahne_scene::build_with_limits(desc, &input.assets, &input.file, &models, false, &limits.scene)
        .map(|built| (built, warnings))
        .map_err(|e| ApiError::scene(&e))
}

impl RenderQuery {
    /// The query's overrides of `[render]` keys.
    fn overrides(&self) -> Overrides {
        Overrides {
            width: self.width,
            height: self.height,
            samples: self.samples,
            seed: self.seed,
            ..Overrides::default()
        }
    }
}

/// The limits that apply before rendering: 422 for the first one passed.
pub(crate) fn check_limits(desc: &SceneDesc, limits: &Limits) -> Result<(), ApiError> {
    limit_problems(desc, limits).into_iter().next().map_or(Ok(()), Err)
}

/// Every limit that `desc` passes, as 422 answers.
pub(crate) fn limit_problems(desc: &SceneDesc, limits: &Limits) -> Vec<ApiError> {
    let r = &desc.render;
    let mut out = Vec::new();
    let pixels = r.width as u64 * r.height as u64;
    let max_side = limits.max_side;
    if r.width > max_side || r.height > max_side || pixels > limits.max_pixels {
        out.push(
            ApiError::limit(
                "too_many_pixels",
                format!(
                    "{}x{} pixels is more than this server renders (at most {} pixels, and {} \
                     on a side)",
                    r.width, r.height, limits.max_pixels, max_side
                ),
            )
            .with("limit", limits.max_pixels)
            .with("requested", pixels),
        );
    }
    if r.samples > limits.max_samples {
        out.push(
            ApiError::limit(
                "too_many_samples",
                format!(
                    "{} samples per pixel is more than this server renders (at most {})",
                    r.samples, limits.max_samples
                ),
            )
            .with("limit", limits.max_samples)
            .with("requested", r.samples),
        );
    }
    if r.max_depth > limits.max_depth {
        out.push(
            ApiError::limit(
                "too_deep",
                format!(
                    "render.max_depth = {} is deeper than this server renders (at most {})",
                    r.max_depth, limits.max_depth
                ),
            )
            .with("limit", limits.max_depth)
            .with("requested", r.max_depth),
        );
    }
    out
}

/// Refuses every `file` in the document that is absolute or leaves the scene's folder, naming
/// its key path and position: the server never reads its own files for a scene, and says so
/// clearly. Reads the document loosely (any keys), so the check does not depend on the rest of
/// the scene being valid; a document that does not even parse is left to the parser's message.
fn check_paths(text: &str, format: Format, file: &str) -> Result<(), ApiError> {
    let tree: Option<Value> = match format {
        Format::Toml => toml::from_str(text).ok(),
        Format::Json => serde_json::from_str(text).ok(),
    };
    let Some(tree) = tree else { return Ok(()) };
    let mut bad = Vec::new();
    walk(&tree, String::new(), &mut bad);
    let Some((path, value, why)) = bad.into_iter().next() else { return Ok(()) };
    let message = format!(
        "`{value}` {why}: a scene sent to the server can only use the files sent with it, by \
         paths relative to the scene's folder and inside it"
    );
    let (line, column) = match position_of(text, &value) {
        Some((l, c)) => (Value::from(l), Value::from(c)),
        None => (Value::Null, Value::Null),
    };
    let where_ = match (line.as_u64(), column.as_u64()) {
        (Some(l), Some(c)) => format!("{file}:{l}:{c}"),
        _ => file.to_string(),
    };
    Err(ApiError::bad_request("path_outside", message.clone())
        .with("path", path.clone())
        .with("line", line)
        .with("column", column)
        .with("text", format!("{where_}: {path}: {message}")))
}

/// Line and column of the first quoted occurrence of `value` (where its string starts).
fn position_of(text: &str, value: &str) -> Option<(u32, u32)> {
    let offset = ['"', '\'']
        .iter()
        .find_map(|q| text.find(&format!("{q}{value}{q}")))
        .or_else(|| text.find(value))?;
    Some(sahne_scene::line_col(text, offset))
}

fn walk(v: &Value, at: String, bad: &mut Vec<(String, String, &'static str)>) {
    match v {
        Value::Object(map) => {
            for (k, child) in map {
                let here = if at.is_empty() { k.clone() } else { format!("{at}.{k}") };
                match child {
                    Value::String(s) if k == "file" => {
                        if let Err(why) = relative_path(s) {
                            bad.push((here, s.clone(), why));
                        }
                    }
                    _ => walk(child, here, bad),
                }
            }
        }
        Value::Array(items) => {
            for (i, child) in items.iter().enumerate() {
                walk(child, format!("{at}[{i}]"), bad);
            }
        }
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn walk_names_the_key_path_of_a_file_that_leaves_the_folder() {
        let tree = serde_json::json!({
            "objects": [{ "type": "sphere" }, { "type": "mesh", "file": "../../etc/passwd" }],
            "materials": { "wood": { "color": { "type": "image", "file": "ok/wood.png" } } },
        });
        let mut bad = Vec::new();
        walk(&tree, String::new(), &mut bad);
        assert_eq!(bad.len(), 1);
        assert_eq!(bad[0].0, "objects[1].file");
        assert_eq!(bad[0].1, "../../etc/passwd");
    }
}

//! What serde, reading a scene, accepts: the keys of a table, the words of an enum, the keys a
//! table requires and the defaults it fills in. Found by reading probe values and taking the
//! lists serde's messages give (the same lists the parser's "unknown key" and "valid values"
//! messages name), so the schema cannot list what the parser does not read.

use serde::de::DeserializeOwned;
use serde::Serialize;
use serde_json::{json, Map, Value};

use super::{EditorKind, KeySchema, Section};

/// The names serde's message lists after "expected" for `probe` read as `T`: the fields of a
/// struct (probe: a table with an unknown key first) or the words of an enum (probe: an unknown
/// word). The parser's "unknown key" and "valid values" messages come from the same lists.
pub(crate) fn accepted<T: DeserializeOwned>(probe: Value) -> Vec<String> {
    let Err(e) = serde_json::from_value::<T>(probe) else { return Vec::new() };
    let msg = e.to_string();
    let Some((_, rest)) = msg.split_once("expected") else { return Vec::new() };
    rest.split('`').skip(1).step_by(2).map(str::to_string).collect()
}

/// A key no section has: it comes first, so serde refuses it before anything else.
pub(crate) const NO_KEY: &str = "?";

/// The keys struct `T` accepts; `tag` is put first for a `type`-tagged table.
#[cfg(test)]
pub(crate) fn keys_of<T: DeserializeOwned>(tag: Option<&str>) -> Vec<String> {
    let mut m = Map::new();
    if let Some(t) = tag {
        m.insert("type".into(), json!(t));
    }
    // a number: a table read through a buffer (its `type` not first) keeps it
    m.insert(NO_KEY.into(), json!(0));
    accepted::<T>(Value::Object(m))
}

/// The words enum `T` accepts.
pub(crate) fn words_of<T: DeserializeOwned>() -> Vec<String> {
    accepted::<T>(json!(NO_KEY))
}

/// A value of `kind` that serde reads, to find which keys a table requires; not a default.
pub(crate) fn probe_value(kind: &EditorKind) -> Value {
    match kind {
        EditorKind::Vec3 | EditorKind::Dir | EditorKind::Color | EditorKind::Texture => {
            json!([1.0, 1.0, 1.0])
        }
        EditorKind::Int2 => json!([1, 1]),
        EditorKind::Vec3List => json!([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]),
        EditorKind::Vec2List => json!([[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]]),
        EditorKind::Bool => json!(false),
        EditorKind::Text | EditorKind::Material => json!(NO_KEY),
        EditorKind::Words(w) => json!(w.first()),
        EditorKind::Colors | EditorKind::Transform | EditorKind::Table => json!({}),
        EditorKind::Names => json!([]),
        EditorKind::Num
        | EditorKind::Pos
        | EditorKind::Int
        | EditorKind::Unit
        | EditorKind::Scale => json!(1),
    }
}

/// The keys `kinds` of a table read as `T` (after `tag` as its `type`), with the defaults serde
/// fills in: keys serde reports missing are required (given a probe value, without a default),
/// and the others take what `T` serialises for them when absent (`null` when it writes nothing).
pub(crate) fn section_of<T: DeserializeOwned + Serialize>(
    tag: Option<&str>,
    kinds: &[(&'static str, EditorKind)],
) -> Section {
    let mut table = Map::new();
    if let Some(t) = tag {
        table.insert("type".into(), json!(t));
    }
    let mut required = Vec::new();
    // each round adds the key serde reports missing; bounded by the number of keys
    let read = loop {
        match serde_json::from_value::<T>(Value::Object(table.clone())) {
            Ok(t) => break serde_json::to_value(t).ok(),
            Err(e) => {
                let msg = e.to_string();
                let missing = msg
                    .strip_prefix("missing field `")
                    .and_then(|r| r.split('`').next())
                    .and_then(|k| kinds.iter().find(|(key, _)| *key == k));
                match missing {
                    Some((key, kind)) if !table.contains_key(*key) => {
                        table.insert((*key).into(), probe_value(kind));
                        required.push(*key);
                    }
                    _ => break None,
                }
            }
        }
    };
    let read = read.unwrap_or(Value::Null);
    kinds
        .iter()
        .map(|(key, kind)| {
            let required = required.contains(key);
            let default =
                if required { Value::Null } else { read.get(*key).cloned().unwrap_or(Value::Null) };
            KeySchema { key, kind: kind.clone(), default, required, image: false }
        })
        .collect()
}

/// The `type` words of a `type`-tagged table.
pub(crate) fn words_of_tagged<T: DeserializeOwned>() -> Vec<String> {
    accepted::<T>(json!({ "type": NO_KEY }))
}

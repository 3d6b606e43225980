//! Reading a scene document: a fast typed pass, and, only when that fails, a second pass that
//! looks at every part on its own so that all problems of the file are reported at once.

use std::collections::BTreeSet;

use sahne_io::Limits;
use serde::de::DeserializeOwned;
use serde_json::Value;

use crate::desc::{
    CameraDesc, EnvironmentDesc, LightDesc, MaterialDesc, ObjectDesc, RenderDesc, SceneDesc,
};
use crate::error::{KeyPath, Problem, SceneError, Seg, MAX_PROBLEMS};
use crate::format::Format;
use crate::locate::{line_col, LineIndex, Locator};
use crate::overrides::{OverrideSource, Overrides};
use crate::validate::{nearest, newer_version, validate, Problems, FORMAT_VERSION};

/// The top-level keys, checked for unknown ones by the slow path (the schema lists the same).
pub(crate) const TOP_KEYS: [&str; 7] =
    ["version", "render", "camera", "materials", "objects", "lights", "environment"];

/// Parses and validates a scene document. `file` names it in messages. Within
/// [`Limits::DEFAULT`] (at most its `max_problems` problems are collected).
pub fn parse(text: &str, format: Format, file: &str) -> Result<SceneDesc, SceneError> {
    parse_with_limits(text, format, file, &Limits::DEFAULT)
}

/// As [`parse`], collecting at most `limits.max_problems` problems in full (the rest are only
/// counted, in [`SceneError::more`]).
pub fn parse_with_limits(
    text: &str,
    format: Format,
    file: &str,
    limits: &Limits,
) -> Result<SceneDesc, SceneError> {
    parse_with_overrides(text, format, file, &Overrides::default(), OverrideSource::Cli, limits)
}

/// Parses a scene document, puts `overrides` in place of its keys, and only then validates it:
/// the one path of every front end. A problem with an overridden value is reported first, under
/// the name `source` gives the override (`--samples`, `?samples=`, `overrides.samples`) and
/// without a line (the value is not in the file); the file's own problems follow, located.
pub fn parse_with_overrides(
    text: &str,
    format: Format,
    file: &str,
    overrides: &Overrides,
    source: OverrideSource,
    limits: &Limits,
) -> Result<SceneDesc, SceneError> {
    // at least one problem is told, and at most MAX_PROBLEMS are shown
    let cap = limits.max_problems.max(1);
    let fast = match format {
        Format::Json => fast_json(text),
        Format::Toml => fast_toml(text),
    };
    let from = Overridden { overrides, source };
    match fast {
        Some(mut desc) => {
            overrides.apply(&mut desc);
            let known: BTreeSet<String> = desc.materials.keys().cloned().collect();
            let (problems, first) = from.split(validate(&desc, &known));
            if problems.0.is_empty() && first.is_empty() {
                Ok(desc)
            } else {
                Err(located(text, format, file, problems, first, 0, cap.min(MAX_PROBLEMS)))
            }
        }
        None => {
            let e = diagnose(text, format, file, cap, &from);
            if e.problems.is_empty() && e.more == 0 {
                // the document reads as a table but not as a scene (a key given twice, which
                // the table keeps once): the typed reader's own error says where
                return Err(typed_error(text, format, file));
            }
            Err(e)
        }
    }
}

/// The typed reader's error for `text`, located: for documents that only it refuses.
fn typed_error(text: &str, format: Format, file: &str) -> SceneError {
    match format {
        Format::Json => match serde_json::from_str::<SceneDesc>(text) {
            Err(e) => syntax_error(file, e.line(), e.column(), &json_message(&e)),
            Ok(_) => SceneError::single(file, "", "the scene could not be read".to_string()),
        },
        Format::Toml => match toml::from_str::<SceneDesc>(text) {
            Err(e) => {
                let (line, col) = e.span().map_or((0, 0), |s| line_col(text, s.start));
                syntax_error(file, line as usize, col as usize, e.message())
            }
            Ok(_) => SceneError::single(file, "", "the scene could not be read".to_string()),
        },
    }
}

/// Puts `overrides` into a description made without a document (a glTF model's studio scene,
/// a program's), and validates it as [`parse_with_overrides`] would: the overrides' problems
/// first, under their names, then the description's own (with key paths, without lines).
pub fn apply_overrides(
    desc: &mut SceneDesc,
    overrides: &Overrides,
    source: OverrideSource,
    file: &str,
) -> Result<(), SceneError> {
    overrides.apply(desc);
    let known: BTreeSet<String> = desc.materials.keys().cloned().collect();
    let from = Overridden { overrides, source };
    let (own, mut problems) = from.split(validate(desc, &known));
    problems.extend(own.0.into_iter().map(|(path, message)| Problem {
        path: path.to_string(),
        message,
        line: None,
        column: None,
    }));
    if problems.is_empty() {
        return Ok(());
    }
    let more = problems.len().saturating_sub(MAX_PROBLEMS);
    problems.truncate(MAX_PROBLEMS);
    Err(SceneError { file: file.to_string(), problems, more })
}

/// The overrides of one parse, and how to name them.
struct Overridden<'a> {
    overrides: &'a Overrides,
    source: OverrideSource,
}

impl Overridden<'_> {
    /// Validation's problems split into the file's own and those with an overridden value
    /// (named as the user typed it, unlocated).
    fn split(&self, found: Problems) -> (Problems, Vec<Problem>) {
        let mut own = Problems::default();
        let mut first = Vec::new();
        for (path, message) in found.0 {
            match self.overrides.spelling(&path, self.source) {
                Some(name) => first.push(Problem { path: name, message, line: None, column: None }),
                None => own.0.push((path, message)),
            }
        }
        (own, first)
    }
}

// The typed passes and the slow path are functions of their own (`inline(never)`, and
// web/build.sh keeps wasm-opt from inlining them back): a browser's engine optimizes a
// WebAssembly function as a whole, so one large `parse` would be optimized in full, on a core
// the render workers need, as soon as the editor had loaded a few scenes. Apart, only the pass
// that runs often is optimized: the JSON one while editing. (Figures: docs/benchmarks.md,
// "Figures behind the code's shape".)

/// The typed pass over JSON text: `None` when it does not read as a scene.
#[inline(never)]
fn fast_json(text: &str) -> Option<SceneDesc> {
    if text.len() > crate::split::PARALLEL_ABOVE {
        crate::split::parse_json(text).or_else(|| serde_json::from_str(text).ok())
    } else {
        serde_json::from_str(text).ok()
    }
}

/// The typed pass over TOML text.
#[inline(never)]
fn fast_toml(text: &str) -> Option<SceneDesc> {
    toml::from_str(text).ok()
}

/// Turns problems with key paths into a sorted [`SceneError`] of at most `show` problems with
/// lines and columns,
/// after the problems `first` (the overrides', which have no place in the text); `dropped`
/// problems were found beyond those given, and count among the `more`.
///
/// Each step is linear or n log n in the problems and the text: the document is indexed once
/// ([`Locator`]), the problems are sorted by their offsets, and only those shown get a line and
/// a column ([`LineIndex`]).
#[inline(never)]
fn located(
    text: &str,
    format: Format,
    file: &str,
    problems: Problems,
    mut first: Vec<Problem>,
    dropped: usize,
    show: usize,
) -> SceneError {
    let mut locator = Locator::new(text, format);
    let mut list = by_position(&mut locator, problems.0);
    list.dedup_by(|a, b| a.1 == b.1 && a.2 == b.2);
    let room = show.saturating_sub(first.len());
    let more = (first.len() + list.len()).saturating_sub(show) + dropped;
    first.truncate(show);
    let lines = LineIndex::new(text);
    let shown = list.into_iter().take(room).map(|(offset, path, message)| {
        let (line, column) = offset.map(|o| lines.line_col(o)).unzip();
        Problem { path: path.to_string(), message, line, column }
    });
    first.extend(shown);
    SceneError { file: file.to_string(), problems: first, more }
}

/// The problems with their offsets in the text, sorted by them (stably: problems at one place
/// keep the order they were found in); those that cannot be located go last.
fn by_position(
    locator: &mut Locator,
    problems: Vec<(KeyPath, String)>,
) -> Vec<(Option<usize>, KeyPath, String)> {
    let mut list: Vec<_> = problems
        .into_iter()
        .map(|(path, message)| (locator.locate(&path.0), path, message))
        .collect();
    list.sort_by_key(|(o, _, _)| o.unwrap_or(usize::MAX));
    list
}

/// The problems the slow path collects, kept to at most twice `cap`: whenever that many are
/// held, the `cap` that come first in the text are kept and the rest only counted (so a file
/// with a problem in each of a million entries is reported in bounded memory, each problem
/// costing a logarithmic share of a sort).
struct Kept<'t> {
    text: &'t str,
    format: Format,
    cap: usize,
    dropped: usize,
    locator: Option<Locator<'t>>,
}

impl<'t> Kept<'t> {
    fn new(text: &'t str, format: Format, cap: usize) -> Self {
        Kept { text, format, cap, dropped: 0, locator: None }
    }

    fn trim(&mut self, problems: &mut Problems) {
        if problems.0.len() < 2 * self.cap {
            return;
        }
        let (text, format) = (self.text, self.format);
        let locator = self.locator.get_or_insert_with(|| Locator::new(text, format));
        let mut list = by_position(locator, std::mem::take(&mut problems.0));
        self.dropped += list.len() - self.cap;
        list.truncate(self.cap);
        problems.0 = list.into_iter().map(|(_, path, message)| (path, message)).collect();
    }
}

/// The slow path: the document as a generic value, then each part deserialized on its own.
#[inline(never)]
fn diagnose(text: &str, format: Format, file: &str, cap: usize, from: &Overridden) -> SceneError {
    let root: Value = match format {
        Format::Json => match serde_json::from_str(text) {
            Ok(v) => v,
            Err(e) => return syntax_error(file, e.line(), e.column(), &json_message(&e)),
        },
        Format::Toml => match toml::from_str::<toml::Table>(text) {
            Ok(t) => serde_json::to_value(t).unwrap_or(Value::Null),
            Err(e) => {
                let (line, col) = e.span().map_or((0, 0), |s| line_col(text, s.start));
                return syntax_error(file, line as usize, col as usize, e.message());
            }
        },
    };
    let mut problems = Problems::default();
    let mut kept = Kept::new(text, format, cap);
    let show = cap.min(MAX_PROBLEMS);
    let root_path = KeyPath::root();
    let Some(obj) = root.as_object() else {
        problems.0.push((
            root_path,
            "a scene must be a table of keys (version, render, objects, ...)".into(),
        ));
        return located(text, format, file, problems, Vec::new(), 0, show);
    };
    for key in obj.keys().filter(|k| !TOP_KEYS.contains(&k.as_str())) {
        problems.0.push((root_path.key(key), unknown_key_message(key, &TOP_KEYS)));
        kept.trim(&mut problems);
    }
    let version = match obj.get("version") {
        None => {
            problems.0.push((
                root_path.key("version"),
                format!(
                    "missing required key `version` (this Sahne reads version {FORMAT_VERSION})"
                ),
            ));
            FORMAT_VERSION
        }
        Some(v) => match v.as_u64() {
            Some(n) if n > FORMAT_VERSION as u64 => {
                // a newer file may use keys this Sahne does not know: say only that
                let p = Problems(vec![(
                    root_path.key("version"),
                    newer_version(n.min(u32::MAX as u64) as u32),
                )]);
                return located(text, format, file, p, Vec::new(), 0, show);
            }
            Some(n) => n as u32,
            None => {
                problems.0.push((
                    root_path.key("version"),
                    format!("must be the integer {FORMAT_VERSION}, found {v}"),
                ));
                FORMAT_VERSION
            }
        },
    };
    let mut desc = SceneDesc {
        version,
        render: part::<RenderDesc>(obj.get("render"), &root_path.key("render"), &mut problems)
            .unwrap_or_default(),
        camera: part::<CameraDesc>(obj.get("camera"), &root_path.key("camera"), &mut problems)
            .unwrap_or_default(),
        materials: Default::default(),
        objects: Vec::new(),
        lights: Vec::new(),
        environment: obj.get("environment").and_then(|v| {
            part::<EnvironmentDesc>(Some(v), &root_path.key("environment"), &mut problems)
        }),
    };
    let mut known = BTreeSet::new();
    if let Some(mats) = table(obj.get("materials"), &root_path.key("materials"), &mut problems) {
        for (name, m) in mats {
            known.insert(name.clone());
            if let Some(m) =
                part::<MaterialDesc>(Some(m), &root_path.key("materials").key(name), &mut problems)
            {
                desc.materials.insert(name.clone(), m);
            }
            kept.trim(&mut problems);
        }
    }
    // the file's index of each entry read: entries that cannot be read are left out of `desc`,
    // so validation's indices are mapped back to the file's
    let (mut object_at, mut light_at) = (Vec::new(), Vec::new());
    for (key, is_objects) in [("objects", true), ("lights", false)] {
        let Some(items) = list(obj.get(key), &root_path.key(key), &mut problems) else { continue };
        for (i, item) in items.iter().enumerate() {
            let path = root_path.key(key).index(i);
            if is_objects {
                tagged::<ObjectDesc>(item, &path, &mut problems, object_variant, |d| {
                    desc.objects.push(d);
                    object_at.push(i);
                });
            } else {
                tagged::<LightDesc>(item, &path, &mut problems, light_variant, |d| {
                    desc.lights.push(d);
                    light_at.push(i);
                });
            }
            kept.trim(&mut problems);
        }
    }
    from.overrides.apply(&mut desc);
    let mut validated = validate(&desc, &known);
    for (path, _) in &mut validated.0 {
        to_file_index(path, "objects", &object_at);
        to_file_index(path, "lights", &light_at);
    }
    let (found, first) = from.split(validated);
    problems.0.extend(found.0);
    located(text, format, file, problems, first, kept.dropped, show)
}

/// Rewrites `key[i]...` in `path` to `key[at[i]]...`: from an index into the entries read to
/// the entry's index in the file.
fn to_file_index(path: &mut KeyPath, key: &str, at: &[usize]) {
    if let [Seg::Key(k), Seg::Index(i), ..] = path.0.as_mut_slice() {
        if k == key {
            if let Some(&file_index) = at.get(*i) {
                *i = file_index;
            }
        }
    }
}

/// Deserializes an entry tagged by `type`. serde reads such entries through a buffer that loses
/// the path inside them, so on failure the entry is read again as its variant's own struct
/// (through `variant`), which gives the key path of the problem.
fn tagged<T: DeserializeOwned>(
    item: &Value,
    path: &KeyPath,
    p: &mut Problems,
    variant: fn(&str, &Value, &KeyPath, &mut Problems) -> bool,
    mut keep: impl FnMut(T),
) {
    if let Ok(t) = serde_json::from_value::<T>(item.clone()) {
        keep(t);
        return;
    }
    if let Some(kind) = item.get("type").and_then(Value::as_str) {
        let mut rest = item.clone();
        if let Some(map) = rest.as_object_mut() {
            map.remove("type");
        }
        if variant(kind, &rest, path, p) {
            return;
        }
    }
    let _ = part::<T>(Some(item), path, p);
}

fn object_variant(kind: &str, v: &Value, path: &KeyPath, p: &mut Problems) -> bool {
    use crate::desc::*;
    let v = Some(v);
    match kind {
        "sphere" => part::<SphereDesc>(v, path, p).is_none(),
        "disc" => part::<DiscDesc>(v, path, p).is_none(),
        "plane" => part::<PlaneDesc>(v, path, p).is_none(),
        "triangle" => part::<TriangleDesc>(v, path, p).is_none(),
        "box" => part::<BoxDesc>(v, path, p).is_none(),
        "cylinder" => part::<CylinderDesc>(v, path, p).is_none(),
        "cone" => part::<ConeDesc>(v, path, p).is_none(),
        "torus" => part::<TorusDesc>(v, path, p).is_none(),
        "poly" => part::<PolyDesc>(v, path, p).is_none(),
        "superellipsoid" => part::<SuperellipsoidDesc>(v, path, p).is_none(),
        "blob" => part::<BlobDesc>(v, path, p).is_none(),
        "sor" => part::<SorDesc>(v, path, p).is_none(),
        "lathe" => part::<LatheDesc>(v, path, p).is_none(),
        "prism" => part::<PrismDesc>(v, path, p).is_none(),
        "mesh" => part::<MeshDesc>(v, path, p).is_none(),
        "csg" => v.is_some_and(|v| csg_variant(v, path, p)),
        _ => false,
    }
}

/// The problems of a `csg` entry: its own keys, then each child as an object of its own (with
/// its `inverse` and `clip_only` taken out), so that a problem deep in a child has the child's key path.
fn csg_variant(v: &Value, path: &KeyPath, p: &mut Problems) -> bool {
    let before = p.0.len();
    let mut own = v.clone();
    let children = own.as_object_mut().and_then(|m| m.remove("children"));
    if let Some(m) = own.as_object_mut() {
        m.insert("children".into(), Value::Array(Vec::new()));
    }
    let _ = part::<crate::desc::CsgDesc>(Some(&own), path, p);
    let at = path.key("children");
    match children {
        None => p.0.push((at, "missing required key `children`".into())),
        Some(Value::Array(items)) => {
            for (i, item) in items.iter().enumerate() {
                let child = at.index(i);
                let mut item = item.clone();
                if let Some(m) = item.as_object_mut() {
                    for key in ["inverse", "clip_only"] {
                        match m.remove(key) {
                            None | Some(Value::Bool(_)) => {}
                            Some(other) => p.0.push((
                                child.key(key),
                                format!("must be true or false, found {}", kind_of(&other)),
                            )),
                        }
                    }
                }
                tagged::<ObjectDesc>(&item, &child, p, object_variant, |_| {});
            }
        }
        Some(other) => {
            p.0.push((at, format!("must be an array of tables, found {}", kind_of(&other))))
        }
    }
    p.0.len() > before
}

fn light_variant(kind: &str, v: &Value, path: &KeyPath, p: &mut Problems) -> bool {
    use crate::desc::*;
    let v = Some(v);
    match kind {
        "point" => part::<PointLightDesc>(v, path, p).is_none(),
        "directional" => part::<DirectionalLightDesc>(v, path, p).is_none(),
        "spot" => part::<SpotLightDesc>(v, path, p).is_none(),
        "area" => part::<AreaLightDesc>(v, path, p).is_none(),
        _ => false,
    }
}

fn syntax_error(file: &str, line: usize, column: usize, message: &str) -> SceneError {
    let mut e = SceneError::single(file, "", format!("syntax error: {message}"));
    if line > 0 {
        e.problems[0].line = Some(line as u32);
        e.problems[0].column = Some(column as u32);
    }
    e
}

/// serde_json's message without its " at line L column C" tail (the position is given apart).
fn json_message(e: &serde_json::Error) -> String {
    let s = e.to_string();
    match s.rfind(" at line ") {
        Some(i) => s[..i].to_string(),
        None => s,
    }
}

fn table<'a>(
    v: Option<&'a Value>,
    path: &KeyPath,
    p: &mut Problems,
) -> Option<&'a serde_json::Map<String, Value>> {
    let v = v?;
    let t = v.as_object();
    if t.is_none() {
        p.0.push((path.clone(), format!("must be a table, found {}", kind_of(v))));
    }
    t
}

fn list<'a>(v: Option<&'a Value>, path: &KeyPath, p: &mut Problems) -> Option<&'a Vec<Value>> {
    let v = v?;
    let a = v.as_array();
    if a.is_none() {
        p.0.push((path.clone(), format!("must be an array of tables, found {}", kind_of(v))));
    }
    a
}

fn kind_of(v: &Value) -> &'static str {
    match v {
        Value::Null => "nothing",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "a table",
    }
}

/// Deserializes one part of the document, recording its problem (with the full key path).
fn part<T: DeserializeOwned>(v: Option<&Value>, path: &KeyPath, p: &mut Problems) -> Option<T> {
    part_without(v?, path, p, MAX_UNKNOWN_ROUNDS)
}

/// How many tables of one part may have their unknown keys reported all together (each such
/// table costs one more reading of the part): past that, one unknown key per table.
const MAX_UNKNOWN_ROUNDS: usize = 8;

/// [`part`] of `v`. Where serde stops at an unknown key, every unknown key of that table is
/// reported (from the valid keys serde names), and the part is read again without them, for
/// its other problems, at most `rounds` more times.
fn part_without<T: DeserializeOwned>(
    v: &Value,
    path: &KeyPath,
    p: &mut Problems,
    rounds: usize,
) -> Option<T> {
    match serde_path_to_error::deserialize::<_, T>(v) {
        Ok(t) => Some(t),
        Err(e) => {
            let mut full = path.clone();
            // the value the error is about, to tell a bad `type` of a table from a bad word
            let mut at = Some(v);
            let mut inside = Vec::new();
            for seg in e.path().iter() {
                match seg {
                    serde_path_to_error::Segment::Seq { index } => {
                        full.0.push(Seg::Index(*index));
                        inside.push(Seg::Index(*index));
                        at = at.and_then(|v| v.get(*index));
                    }
                    serde_path_to_error::Segment::Map { key } => {
                        full.0.push(Seg::Key(key.clone()));
                        inside.push(Seg::Key(key.clone()));
                        at = at.and_then(|v| v.get(key));
                    }
                    serde_path_to_error::Segment::Enum { .. }
                    | serde_path_to_error::Segment::Unknown => {}
                }
            }
            let msg = e.into_inner().to_string();
            let unknown = unknown_field(&msg);
            if let Some((key, _)) = &unknown {
                // the path may end at the unknown key itself: its table is one up
                if inside.last() == Some(&Seg::Key(key.clone())) {
                    inside.pop();
                    full.0.pop();
                    at = value_at(v, &inside);
                }
            }
            if let (Some((_, valid)), Some(Value::Object(table))) = (unknown, at) {
                if rounds > 0 {
                    let valid: Vec<&str> = valid.iter().map(String::as_str).collect();
                    let unknown: Vec<String> =
                        table.keys().filter(|k| !valid.contains(&k.as_str())).cloned().collect();
                    let mut meant = Vec::new();
                    for k in &unknown {
                        p.0.push((full.key(k), unknown_key_message(k, &valid)));
                        meant.extend(nearest(k, valid.iter().copied()));
                    }
                    let mut rest = v.clone();
                    let Some(Value::Object(t)) = value_at_mut(&mut rest, &inside) else {
                        return None;
                    };
                    t.retain(|k, _| !unknown.contains(k));
                    let before = p.0.len();
                    // read again for the part's other problems; with a problem told, the part is
                    // not read (as for any other problem)
                    let _ = part_without::<T>(&rest, path, p, rounds - 1);
                    // a key said to be meant (`radus`: did you mean `radius`?) is not missing too
                    let mut i = before;
                    while i < p.0.len() {
                        let (at, message) = &p.0[i];
                        let told = *at == full
                            && meant
                                .iter()
                                .any(|m| *message == format!("missing required key `{m}`"));
                        if told {
                            p.0.remove(i);
                        } else {
                            i += 1;
                        }
                    }
                    return None;
                }
            }
            // (a table's own `type` key keeps the words "unknown type")
            let word =
                at.is_some_and(Value::is_string) && full.0.last() != Some(&Seg::Key("type".into()));
            let (extra, message) = friendly(&msg, word);
            if let Some(k) = extra {
                if full.0.last() != Some(&Seg::Key(k.clone())) {
                    full.0.push(Seg::Key(k));
                }
            }
            p.0.push((full, message));
            None
        }
    }
}

/// The value at `path` inside `v`.
fn value_at<'v>(v: &'v Value, path: &[Seg]) -> Option<&'v Value> {
    path.iter().try_fold(v, |v, seg| match seg {
        Seg::Index(i) => v.get(*i),
        Seg::Key(k) => v.get(k.as_str()),
    })
}

/// The value at `path` inside `v`, to change.
fn value_at_mut<'v>(v: &'v mut Value, path: &[Seg]) -> Option<&'v mut Value> {
    path.iter().try_fold(v, |v, seg| match seg {
        Seg::Index(i) => v.get_mut(*i),
        Seg::Key(k) => v.get_mut(k.as_str()),
    })
}

/// serde's "unknown field `k`, expected one of `a`, `b`": the key and the valid keys.
fn unknown_field(msg: &str) -> Option<(String, Vec<String>)> {
    let rest = msg.strip_prefix("unknown field ")?;
    let names: Vec<String> = rest.split('`').skip(1).step_by(2).map(str::to_string).collect();
    let (key, valid) = names.split_first()?;
    Some((key.clone(), valid.to_vec()))
}

/// Rewrites serde's messages in the words of the format; returns a key to add to the path
/// where the message is about a key of the table at the path. `word`: the value at the path is
/// a string (an unknown variant is then a bad value of the key, not a bad `type` of a table).
fn friendly(msg: &str, word: bool) -> (Option<String>, String) {
    let ticked =
        |s: &str| -> Vec<String> { s.split('`').skip(1).step_by(2).map(str::to_string).collect() };
    if let Some((key, valid)) = unknown_field(msg) {
        let valid: Vec<&str> = valid.iter().map(String::as_str).collect();
        return (Some(key.clone()), unknown_key_message(&key, &valid));
    }
    if let Some(rest) = msg.strip_prefix("unknown variant ") {
        let names = ticked(rest);
        if let Some((kind, valid)) = names.split_first() {
            let what = if word { "value" } else { "type" };
            let mut m = format!("unknown {what} `{kind}`; valid {what}s: {}", valid.join(", "));
            if let Some(n) = nearest(kind, valid.iter().map(String::as_str)) {
                m.push_str(&format!(" (did you mean `{n}`?)"));
            }
            return ((!word).then(|| "type".into()), m);
        }
    }
    if let Some(rest) = msg.strip_prefix("missing field ") {
        let names = ticked(rest);
        if let Some(k) = names.first() {
            let what = if k == "type" { "missing `type`" } else { "missing required key" };
            return (None, format!("{what} `{k}`"));
        }
    }
    if let Some(rest) = msg.strip_prefix("invalid type: ") {
        if let Some((found, expected)) = rest.split_once(", expected ") {
            return (None, format!("expected {expected}, found {found}"));
        }
    }
    (None, msg.to_string())
}

fn unknown_key_message(key: &str, valid: &[&str]) -> String {
    match nearest(key, valid.iter().copied()) {
        Some(n) => format!("unknown key `{key}`; did you mean `{n}`?"),
        None if valid.is_empty() => format!("unknown key `{key}`"),
        None => format!("unknown key `{key}`; valid keys: {}", valid.join(", ")),
    }
}

//! Finds where a key path stands in the source text, so that every problem (not only the
//! parser's first) gets a line and column. Only run when there are problems.

use std::collections::HashMap;

use toml::de::{DeTable, DeValue};

use crate::error::Seg;
use crate::Format;

/// The byte offset of the value at `path`, or of the deepest container on the way to it that
/// exists (for a missing key, the table that lacks it).
#[cfg(test)]
pub fn locate(text: &str, format: Format, path: &[Seg]) -> Option<usize> {
    Locator::new(text, format).locate(path)
}

/// Finds many key paths in one text: the document is read once, and each table or array on the
/// way to a path is indexed the first time a path goes through it, so that locating every
/// problem of a file costs time in proportion to the file, not to the file times the problems.
pub(crate) struct Locator<'t> {
    kind: Kind<'t>,
}

enum Kind<'t> {
    /// The TOML document with its spans (none when it does not parse), and where it starts.
    Toml(Option<(DeValue<'t>, usize)>),
    Json(JsonIndex<'t>),
}

impl<'t> Locator<'t> {
    /// A locator for `text`.
    pub fn new(text: &'t str, format: Format) -> Self {
        let kind = match format {
            Format::Toml => Kind::Toml(DeTable::parse(text).ok().map(|doc| {
                let start = doc.span().start;
                (DeValue::Table(doc.into_inner()), start)
            })),
            Format::Json => Kind::Json(JsonIndex::new(text.as_bytes())),
        };
        Locator { kind }
    }

    /// As [`locate`].
    pub fn locate(&mut self, path: &[Seg]) -> Option<usize> {
        match &mut self.kind {
            Kind::Toml(doc) => {
                let (root, start) = doc.as_ref()?;
                Some(locate_toml(root, *start, path))
            }
            Kind::Json(index) => index.locate(path),
        }
    }
}

/// 1-based line and column (in characters) of a byte offset.
pub fn line_col(text: &str, offset: usize) -> (u32, u32) {
    LineIndex::new(text).line_col(offset)
}

/// Where each line of a text starts, found once, so that each position is then a binary search
/// and a count of the characters before it on its line.
pub(crate) struct LineIndex<'t> {
    text: &'t str,
    starts: Vec<usize>,
}

impl<'t> LineIndex<'t> {
    /// The lines of `text`.
    pub fn new(text: &'t str) -> Self {
        let newlines = text.bytes().enumerate().filter(|&(_, b)| b == b'\n').map(|(i, _)| i + 1);
        LineIndex { text, starts: std::iter::once(0).chain(newlines).collect() }
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (u32, u32) {
        let offset = offset.min(self.text.len());
        let line = self.starts.partition_point(|&s| s <= offset);
        let start = self.starts[line - 1];
        let before = &self.text.as_bytes()[start..offset];
        let col = String::from_utf8_lossy(before).chars().count() + 1;
        (line as u32, col as u32)
    }
}

fn locate_toml(root: &DeValue, start: usize, path: &[Seg]) -> usize {
    let mut best = start;
    let mut cur = root;
    for seg in path {
        let next = match (seg, cur) {
            // a table's keys compare by their text alone (not their spans): a lookup, not a scan
            (Seg::Key(k), DeValue::Table(t)) => t.get(k.as_str()),
            (Seg::Index(i), DeValue::Array(a)) => a.get(*i),
            _ => None,
        };
        let Some(v) = next else { break };
        best = v.span().start;
        cur = v.get_ref();
    }
    best
}

/// A JSON text's objects and arrays, each indexed (its keys, or its elements' positions) the
/// first time a path goes through it. The maps are only looked up, never iterated, so their
/// order does not reach any result.
struct JsonIndex<'t> {
    b: &'t [u8],
    objects: HashMap<usize, Option<HashMap<String, usize>>>,
    arrays: HashMap<usize, Option<Vec<usize>>>,
}

impl<'t> JsonIndex<'t> {
    fn new(b: &'t [u8]) -> Self {
        JsonIndex { b, objects: HashMap::new(), arrays: HashMap::new() }
    }

    fn locate(&mut self, path: &[Seg]) -> Option<usize> {
        let b = self.b;
        let mut pos = skip_ws(b, 0);
        for seg in path {
            let next = match (seg, b.get(pos)) {
                (Seg::Key(k), Some(b'{')) => self
                    .objects
                    .entry(pos)
                    .or_insert_with(|| object_keys(b, pos))
                    .as_ref()
                    .and_then(|keys| keys.get(k.as_str()).copied()),
                (Seg::Index(i), Some(b'[')) => self
                    .arrays
                    .entry(pos)
                    .or_insert_with(|| array_elements(b, pos))
                    .as_ref()
                    .and_then(|elements| elements.get(*i).copied()),
                _ => None,
            };
            match next {
                Some(p) => pos = p,
                None => break,
            }
        }
        Some(pos)
    }
}

/// The keys of the object at `obj` (on its `{`) with the positions of their values; the first
/// of a key written twice. `None` when it is not well formed.
fn object_keys(b: &[u8], obj: usize) -> Option<HashMap<String, usize>> {
    let mut keys = HashMap::new();
    let mut pos = skip_ws(b, obj + 1);
    while b.get(pos) == Some(&b'"') {
        let end = string_end(b, pos)?;
        let raw = &b[pos + 1..end - 1];
        // most keys hold no escape, and are their own text
        let name = match (raw.contains(&b'\\'), std::str::from_utf8(raw)) {
            (false, Ok(s)) => s.to_string(),
            _ => serde_json::from_slice(&b[pos..end]).ok()?,
        };
        pos = skip_ws(b, end);
        if b.get(pos) != Some(&b':') {
            return None;
        }
        let value = skip_ws(b, pos + 1);
        keys.entry(name).or_insert(value);
        pos = skip_ws(b, skip_value(b, value)?);
        if b.get(pos) != Some(&b',') {
            break;
        }
        pos = skip_ws(b, pos + 1);
    }
    Some(keys)
}

/// The positions of the elements of the array at `arr` (on its `[`).
fn array_elements(b: &[u8], arr: usize) -> Option<Vec<usize>> {
    let mut out = Vec::new();
    let mut pos = skip_ws(b, arr + 1);
    while b.get(pos).is_some_and(|&c| c != b']') {
        out.push(pos);
        pos = skip_ws(b, skip_value(b, pos)?);
        if b.get(pos) != Some(&b',') {
            break;
        }
        pos = skip_ws(b, pos + 1);
    }
    Some(out)
}

fn skip_ws(b: &[u8], mut pos: usize) -> usize {
    while pos < b.len() && b[pos].is_ascii_whitespace() {
        pos += 1;
    }
    pos
}

/// End of the string starting at `pos` (on its opening quote), and its raw content.
fn string_end(b: &[u8], pos: usize) -> Option<usize> {
    let mut i = pos + 1;
    while i < b.len() {
        match b[i] {
            b'\\' => i += 2,
            b'"' => return Some(i + 1),
            _ => i += 1,
        }
    }
    None
}

/// Position just after the JSON value starting at `pos`.
fn skip_value(b: &[u8], pos: usize) -> Option<usize> {
    match b.get(pos)? {
        b'"' => string_end(b, pos),
        b'{' | b'[' => {
            let mut depth = 0usize;
            let mut i = pos;
            while i < b.len() {
                match b[i] {
                    b'"' => {
                        i = string_end(b, i)?;
                        continue;
                    }
                    b'{' | b'[' => depth += 1,
                    b'}' | b']' => {
                        depth -= 1;
                        if depth == 0 {
                            return Some(i + 1);
                        }
                    }
                    _ => {}
                }
                i += 1;
            }
            None
        }
        _ => {
            let mut i = pos;
            while i < b.len() && !matches!(b[i], b',' | b'}' | b']') && !b[i].is_ascii_whitespace()
            {
                i += 1;
            }
            Some(i)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn path(p: &[&str]) -> Vec<Seg> {
        p.iter()
            .map(|s| s.parse::<usize>().map(Seg::Index).unwrap_or_else(|_| Seg::Key(s.to_string())))
            .collect()
    }

    #[test]
    fn json_paths_are_found_at_their_values() {
        let text = "{\n \"version\": 1,\n \"objects\": [\n  {\"type\": \"sphere\", \"radius\": -2},\n  {\"a\": {\"b\": [1, 2]}, \"radius\": 3}\n ]\n}";
        let at = |p: &[&str]| line_col(text, locate(text, Format::Json, &path(p)).unwrap());
        assert_eq!(at(&["objects", "0", "radius"]), (4, 32));
        assert_eq!(at(&["objects", "1", "radius"]), (5, 34));
        assert_eq!(at(&["objects", "1", "missing"]), (5, 3));
    }

    #[test]
    fn toml_paths_are_found_at_their_values() {
        let text = "version = 1\n\n[[objects]]\ntype = \"sphere\"\n\n[[objects]]\ntype = \"sphere\"\nradius = -2\n";
        let at = |p: &[&str]| line_col(text, locate(text, Format::Toml, &path(p)).unwrap());
        assert_eq!(at(&["objects", "1", "radius"]), (8, 10));
        assert_eq!(at(&["version"]), (1, 11));
    }
}

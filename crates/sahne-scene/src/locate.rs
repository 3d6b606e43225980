//! Finds where a key path stands in the source text, so that every problem (not only the
//! parser's first) gets a line and column. Only run when there are problems.

use toml::de::{DeTable, DeValue};

use crate::error::Seg;
use crate::Format;

/// The byte offset of the value at `path`, or of the deepest container on the way to it that
/// exists (for a missing key, the table that lacks it).
pub fn locate(text: &str, format: Format, path: &[Seg]) -> Option<usize> {
    match format {
        Format::Json => locate_json(text.as_bytes(), path),
        Format::Toml => locate_toml(text, path),
    }
}

/// 1-based line and column (in characters) of a byte offset.
pub fn line_col(text: &str, offset: usize) -> (u32, u32) {
    let offset = offset.min(text.len());
    let before = &text.as_bytes()[..offset];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let start = before.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
    let col = String::from_utf8_lossy(&before[start..]).chars().count() + 1;
    (line as u32, col as u32)
}

fn locate_toml(text: &str, path: &[Seg]) -> Option<usize> {
    let doc = DeTable::parse(text).ok()?;
    let mut best = doc.span().start;
    let root = DeValue::Table(doc.into_inner());
    let mut cur = &root;
    for seg in path {
        let next = match (seg, cur) {
            (Seg::Key(k), DeValue::Table(t)) => {
                t.iter().find(|(key, _)| key.get_ref().as_ref() == k.as_str()).map(|(_, v)| v)
            }
            (Seg::Index(i), DeValue::Array(a)) => a.get(*i),
            _ => None,
        };
        let Some(v) = next else { break };
        best = v.span().start;
        cur = v.get_ref();
    }
    Some(best)
}

fn locate_json(b: &[u8], path: &[Seg]) -> Option<usize> {
    let mut pos = skip_ws(b, 0);
    for seg in path {
        let next = match (seg, b.get(pos)) {
            (Seg::Key(k), Some(b'{')) => find_key(b, pos, k),
            (Seg::Index(i), Some(b'[')) => find_index(b, pos, *i),
            _ => None,
        };
        match next {
            Some(p) => pos = p,
            None => break,
        }
    }
    Some(pos)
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

fn find_key(b: &[u8], obj: usize, key: &str) -> Option<usize> {
    let mut pos = skip_ws(b, obj + 1);
    while b.get(pos) == Some(&b'"') {
        let end = string_end(b, pos)?;
        let name: String = serde_json::from_slice(&b[pos..end]).ok()?;
        pos = skip_ws(b, end);
        if b.get(pos) != Some(&b':') {
            return None;
        }
        let value = skip_ws(b, pos + 1);
        if name == key {
            return Some(value);
        }
        pos = skip_ws(b, skip_value(b, value)?);
        if b.get(pos) != Some(&b',') {
            return None;
        }
        pos = skip_ws(b, pos + 1);
    }
    None
}

fn find_index(b: &[u8], arr: usize, index: usize) -> Option<usize> {
    let mut pos = skip_ws(b, arr + 1);
    for _ in 0..index {
        pos = skip_ws(b, skip_value(b, pos)?);
        if b.get(pos) != Some(&b',') {
            return None;
        }
        pos = skip_ws(b, pos + 1);
    }
    (b.get(pos) != Some(&b']')).then_some(pos)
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

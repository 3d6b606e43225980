//! Reading a large JSON scene on all threads: the `objects` array, which holds nearly all of a
//! big file, is cut into runs of whole entries that are deserialized in parallel, and the rest
//! of the document is deserialized with `objects: []`. The result is exactly what one
//! `serde_json::from_str` of the whole text gives; whenever the shortcut cannot be sure of that
//! (escapes in the array, no or an unusual `objects` key, any error), it gives way and the caller
//! reads the file as one piece.
//!
//! Finding entry boundaries needs to know, at any byte, whether it lies inside a string and how
//! deeply it is nested. Without backslashes a byte lies inside a string when an odd number of
//! quotes precede it, so each piece of the array is scanned once, in parallel, counting its
//! quotes and its bracket depth both for an even and for an odd number of quotes before it; the
//! pieces' states then follow from each other in a short serial pass.

use serde::de::DeserializeOwned;

use crate::desc::{ObjectDesc, SceneDesc};

/// Documents smaller than this are read in one piece.
pub(crate) const PARALLEL_ABOVE: usize = 4 << 20;
/// The least bytes of entries one parallel run reads.
const RUN_BYTES: usize = 1 << 20;

/// The scene, read with the `objects` array in parallel runs; `None` when that does not apply.
pub(crate) fn parse_json(text: &str) -> Option<SceneDesc> {
    let b = text.as_bytes();
    let open = objects_array(b)?;
    let pieces = sahne_core::par::threads().max(1) * 4;
    let size = ((b.len() - open) / pieces).max(RUN_BYTES);
    let starts: Vec<usize> = (open + 1..b.len()).step_by(size).collect();
    let scans = sahne_core::par::map(&starts, |&s| scan(&b[s..(s + size).min(b.len())]));
    if scans.iter().any(|s| s.backslash) {
        return None;
    }
    // the state at the start of every piece, and the end of the array
    let (mut odd, mut depth) = (false, 1i64);
    let mut cuts = Vec::new(); // commas between entries where runs begin
    let mut close = None;
    for (&s, scan) in starts.iter().zip(&scans) {
        let piece = &b[s..(s + size).min(b.len())];
        if s > open + 1 {
            if let Some(c) = at_level(piece, odd, depth, true) {
                match c {
                    Mark::Comma(i) => cuts.push(s + i),
                    Mark::Close(i) => {
                        close = Some(s + i);
                        break;
                    }
                }
            }
        }
        let (d, min) =
            if odd { (scan.depth_odd, scan.min_odd) } else { (scan.depth_even, scan.min_even) };
        if depth + min <= 0 {
            // the array closes in this piece
            let Some(Mark::Close(i)) = at_level(piece, odd, depth, false) else { return None };
            close = Some(s + i);
            break;
        }
        depth += d;
        odd ^= scan.quotes % 2 == 1;
    }
    // at most one cut per piece, each before the close
    let close = close?;
    // runs of entries between the cuts
    let mut bounds = vec![open + 1];
    for &c in &cuts {
        bounds.push(c + 1);
    }
    let runs: Vec<(usize, usize)> = bounds
        .iter()
        .enumerate()
        .map(|(k, &a)| (a, if k + 1 < bounds.len() { bounds[k + 1] - 1 } else { close }))
        .collect();
    // a run of nothing means a comma too many (`[a, ]`), which JSON does not allow
    if runs.len() > 1 && runs.iter().any(|&(a, z)| b[a..z].iter().all(u8::is_ascii_whitespace)) {
        return None;
    }
    let parsed: Vec<Option<Vec<ObjectDesc>>> =
        sahne_core::par::map(&runs, |&(a, z)| entries(&text[a..z]));
    let mut rest = String::with_capacity(open + 2 + (b.len() - close));
    rest.push_str(&text[..open]);
    rest.push_str("[]");
    rest.push_str(&text[close + 1..]);
    let mut desc: SceneDesc = from_str(&rest)?;
    if !desc.objects.is_empty() {
        return None;
    }
    // the runs joined in the first one's memory: growing a large block remaps its pages rather
    // than copying them, and each run is freed once moved (on all threads), so the entries are
    // not held twice
    let total = parsed.iter().flatten().map(Vec::len).sum::<usize>();
    let mut runs = parsed.into_iter();
    let mut objects = runs.next()??;
    objects.reserve_exact(total - objects.len());
    for run in runs {
        sahne_core::par::append(&mut objects, run?);
    }
    desc.objects = objects;
    Some(desc)
}

/// The entries of a run, `entry, entry, ..., entry` with any white space, read where they lie
/// in the document; `None` unless the run is exactly that (a comma too many or too few, an
/// entry that is not an object's).
fn entries(run: &str) -> Option<Vec<ObjectDesc>> {
    let mut out = Vec::new();
    let mut pos = 0;
    loop {
        let mut stream = serde_json::Deserializer::from_str(&run[pos..]).into_iter();
        let entry: ObjectDesc = stream.next()?.ok()?;
        let end = pos + stream.byte_offset();
        if out.is_empty() {
            // room for as many entries as the first one's size suggests, and half as many more:
            // memory reserved but never written costs nothing, and the list is not regrown
            out.reserve(run.len() / end.max(1) * 3 / 2 + 1);
        }
        out.push(entry);
        let rest = run[end..].trim_start();
        match rest.as_bytes().first() {
            None => return Some(out),
            Some(b',') => pos = run.len() - rest.len() + 1,
            Some(_) => return None,
        }
    }
}

fn from_str<T: DeserializeOwned>(s: &str) -> Option<T> {
    serde_json::from_str(s).ok()
}

/// The position of the `[` that opens the value of the top-level key `objects`, found by an exact
/// scan of the document up to it; `None` when the document is not an object with such a key
/// written plainly, or when the array would be small.
fn objects_array(b: &[u8]) -> Option<usize> {
    let (mut depth, mut i) = (0usize, 0usize);
    while i < b.len() {
        match b[i] {
            b'"' => {
                let start = i + 1;
                let end = start + string_end(&b[start..])?;
                i = end + 1;
                if depth == 1 && &b[start..end] == b"objects" {
                    let mut j = i;
                    while j < b.len() && b[j].is_ascii_whitespace() {
                        j += 1;
                    }
                    if b.get(j) != Some(&b':') {
                        continue; // a string value "objects", not the key
                    }
                    j += 1;
                    while j < b.len() && b[j].is_ascii_whitespace() {
                        j += 1;
                    }
                    let big = b.len() - j >= PARALLEL_ABOVE / 2;
                    return (b.get(j) == Some(&b'[') && big).then_some(j);
                }
                continue;
            }
            b'{' | b'[' => depth += 1,
            b'}' | b']' => depth = depth.checked_sub(1)?,
            _ => {}
        }
        i += 1;
    }
    None
}

/// The offset of the quote that ends a string whose text begins at `b[0]`.
fn string_end(b: &[u8]) -> Option<usize> {
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'\\' => i += 2,
            b'"' => return Some(i),
            _ => i += 1,
        }
    }
    None
}

/// One piece's structure, for either parity of the quotes before it.
#[derive(Debug, Default, PartialEq)]
struct Scan {
    quotes: usize,
    /// The change of depth over the piece when it starts outside a string (an even number of
    /// quotes before it), and the lowest depth reached, relative to its start.
    depth_even: i64,
    min_even: i64,
    /// The same when it starts inside a string.
    depth_odd: i64,
    min_odd: i64,
    backslash: bool,
}

fn scan(piece: &[u8]) -> Scan {
    let mut s = Scan::default();
    // depth[0]: counted where the quotes so far in the piece are even, depth[1]: where odd
    let (mut depth, mut min, mut odd) = ([0i64; 2], [0i64; 2], 0usize);
    for &c in piece {
        match c {
            b'"' => {
                s.quotes += 1;
                odd ^= 1;
            }
            b'{' | b'[' => depth[odd] += 1,
            b'}' | b']' => {
                depth[odd] -= 1;
                min[odd] = min[odd].min(depth[odd]);
            }
            b'\\' => s.backslash = true,
            _ => {}
        }
    }
    // outside strings are the bytes after an even number of quotes when the piece starts
    // outside, and after an odd number when it starts inside
    (s.depth_even, s.min_even, s.depth_odd, s.min_odd) = (depth[0], min[0], depth[1], min[1]);
    s
}

/// A byte of the array's own level: a comma between entries, or the bracket that closes it.
#[derive(Debug, PartialEq)]
enum Mark {
    Comma(usize),
    Close(usize),
}

/// The first comma (when `commas`) or closing bracket of the array's level in `piece`, which
/// starts inside a string when `odd`, at `depth` (1 = among the array's entries).
fn at_level(piece: &[u8], mut odd: bool, mut depth: i64, commas: bool) -> Option<Mark> {
    for (i, &c) in piece.iter().enumerate() {
        match c {
            b'"' => odd = !odd,
            _ if odd => {}
            b'{' | b'[' => depth += 1,
            b'}' | b']' => {
                depth -= 1;
                if depth == 0 {
                    return Some(Mark::Close(i));
                }
            }
            b',' if commas && depth == 1 => return Some(Mark::Comma(i)),
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scene of `n` spheres with names that hold brackets, commas and quotes' neighbours.
    fn big_scene(n: usize, name: &str) -> String {
        let mut s = String::from(
            r#"{"version": 1, "render": {"width": 64, "height": 48}, "materials": {"m": {"color": [1, 0, 0]}}, "objects": ["#,
        );
        for i in 0..n {
            if i > 0 {
                s.push_str(", ");
            }
            let x = i as f64 * 0.001;
            s.push_str(&format!(
                r#"{{"type": "sphere", "name": "{name}{i}", "center": [{x}, {}, -{x}], "radius": 0.25, "material": "m"}}"#,
                i % 7
            ));
            if i % 1000 == 0 {
                s.push_str(&format!(
                    r#", {{"type": "box", "min": [0, 0, {x}], "max": [1, 1, 1], "material": {{"color": [0.5, 0.5, 0.5]}}, "transform": {{"rotate": [0, {i}, 0]}}}}"#
                ));
            }
        }
        s.push_str(r#"], "lights": [{"type": "point", "position": [1, 2, 3]}]}"#);
        s
    }

    #[test]
    fn the_parallel_read_equals_the_whole_read() {
        for name in ["s", "a ] b } c [ { , ", "x\\u0041"] {
            let text = big_scene(60_000, name);
            assert!(text.len() > PARALLEL_ABOVE);
            let whole: SceneDesc = serde_json::from_str(&text).unwrap();
            match parse_json(&text) {
                Some(fast) => assert_eq!(fast, whole, "{name}"),
                // a backslash in the array: the shortcut gives way
                None => assert!(name.contains('\\')),
            }
        }
    }

    #[test]
    fn a_small_or_unusual_document_is_left_to_the_whole_read() {
        assert!(parse_json(&big_scene(10, "s")).is_none());
        let text = big_scene(60_000, "s");
        // a broken entry deep inside: no result (the caller reports the error)
        let broken = text.replacen(r#""radius": 0.25"#, r#""radius": 0.25,,"#, 30_000);
        assert!(parse_json(&broken).is_none());
        // a comma after the last entry
        let trailing = text.replacen(r#"}], "lights""#, r#"}, ], "lights""#, 1);
        assert!(parse_json(&trailing).is_none());
        assert!(serde_json::from_str::<SceneDesc>(&trailing).is_err());
        // `objects` twice
        let twice = text.replacen(r#""lights""#, r#""objects": [], "lights""#, 1);
        assert!(parse_json(&twice).is_none());
        assert!(serde_json::from_str::<SceneDesc>(&twice).is_err());
        // the array not closed
        let open = &text[..text.len() - 60];
        assert!(parse_json(open).is_none());
    }

    #[test]
    fn a_run_is_entries_between_single_commas() {
        let e = r#"{"type": "sphere", "center": [0, 0, 0], "radius": 1}"#;
        let two = entries(&format!(" {e},\n  {e} ")).expect("two entries");
        assert_eq!(two.len(), 2);
        assert_eq!(two, serde_json::from_str::<Vec<ObjectDesc>>(&format!("[{e}, {e}]")).unwrap());
        for bad in
            [format!("{e} {e}"), format!("{e},"), format!("{e},, {e}"), " ".into(), "1".into()]
        {
            assert!(entries(&bad).is_none(), "{bad}");
        }
    }

    #[test]
    fn pieces_scan_both_ways_and_the_level_is_found() {
        let s = scan(br#"{"a": [1, "]"]}, "#);
        assert_eq!((s.quotes, s.depth_even, s.min_even, s.backslash), (4, 0, 0, false));
        assert_eq!(at_level(br#""x", {"a": [1, 2]}, {"#, false, 1, true), Some(Mark::Comma(3)));
        assert_eq!(at_level(br#"x", {"a": 1}]"#, true, 1, true), Some(Mark::Comma(2)));
        assert_eq!(at_level(br#"{"a": 1}]"#, false, 1, true), Some(Mark::Close(8)));
        assert_eq!(at_level(br#"1, 2]"#, false, 1, false), Some(Mark::Close(4)));
        assert_eq!(objects_array(br#"{"objects": "#), None);
    }
}

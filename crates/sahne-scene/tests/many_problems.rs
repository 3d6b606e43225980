//! Files with thousands of problems or keys are reported in linear time: located once each
//! against an index of the document, sorted, and at most `MAX_PROBLEMS` shown with the count of
//! the rest. The classes of the fuzz findings `scene_*-m*`, rebuilt here.

use std::time::{Duration, Instant};

use sahne_io::Limits;
use sahne_scene::{parse, parse_with_limits, Format, SceneError, MAX_PROBLEMS};

/// The error for `text`, which must come within `secs` seconds: the quadratic reports took
/// 12 to 30 s in a release build for these sizes, many times that in a test build.
fn error_within(secs: u64, text: &str, format: Format) -> SceneError {
    let t = Instant::now();
    let e = parse(text, format, "many").unwrap_err();
    assert!(t.elapsed() < Duration::from_secs(secs), "took {:?}", t.elapsed());
    e
}

fn unknown_keys_toml(n: usize) -> String {
    let mut s = String::from("version = 1\n");
    for i in 0..n {
        s.push_str(&format!("k{i} = {i}\n"));
    }
    s
}

fn unknown_keys_json(n: usize) -> String {
    let keys: Vec<String> = (0..n).map(|i| format!("\"k{i}\":{i}")).collect();
    format!("{{\"version\":1,{}}}", keys.join(","))
}

#[test]
fn five_thousand_unknown_toml_keys_are_reported_fast_sorted_and_capped() {
    let e = error_within(4, &unknown_keys_toml(5000), Format::Toml);
    assert_eq!(e.problems.len(), MAX_PROBLEMS);
    assert_eq!(e.more, 5000 - MAX_PROBLEMS);
    for (i, p) in e.problems.iter().enumerate() {
        assert_eq!(p.path, format!("k{i}"));
        // at the key's value
        let col = format!("k{i} = ").len() as u32 + 1;
        assert_eq!((p.line, p.column), (Some(i as u32 + 2), Some(col)), "{p}");
        assert!(p.message.starts_with(&format!("unknown key `k{i}`")), "{p}");
    }
}

#[test]
fn five_thousand_unknown_json_keys_on_one_line_are_reported_fast_with_columns() {
    let text = unknown_keys_json(5000);
    let e = error_within(4, &text, Format::Json);
    assert_eq!(e.problems.len(), MAX_PROBLEMS);
    assert_eq!(e.more, 5000 - MAX_PROBLEMS, "{e}");
    let p = &e.problems[3];
    assert_eq!(p.path, "k3");
    // the column of the value of "k3"
    let col = text.find("\"k3\":").unwrap() + "\"k3\":".len() + 1;
    assert_eq!((p.line, p.column), (Some(1), Some(col as u32)));
}

#[test]
fn thirty_thousand_top_level_toml_keys_answer_fast() {
    let e = error_within(8, &unknown_keys_toml(30_000), Format::Toml);
    assert_eq!(e.problems.len() + e.more, 30_000);
    assert_eq!(e.problems[0].path, "k0");
}

#[test]
fn three_thousand_objects_with_a_typo_get_their_suggestions_and_lines_fast() {
    let mut s = String::from("version = 1\n");
    for i in 0..3000 {
        s.push_str(&format!(
            "[[objects]]\ntype = \"sphere\"\ncenter = [{i}, 0, -5]\nradus = 0.5\n"
        ));
    }
    let e = error_within(6, &s, Format::Toml);
    assert_eq!(e.problems.len(), MAX_PROBLEMS);
    assert_eq!(e.more, 3000 - MAX_PROBLEMS);
    for (i, p) in e.problems.iter().enumerate() {
        assert_eq!(p.path, format!("objects[{i}].radus"));
        assert_eq!(p.line, Some(5 + 4 * i as u32), "{p}");
        assert!(p.message.contains("did you mean `radius`?"), "{p}");
    }
}

#[test]
fn problems_past_the_collection_limit_are_counted_not_kept() {
    let text = unknown_keys_toml(5000);
    let tight = Limits { max_problems: 100, ..Limits::DEFAULT };
    let e = parse_with_limits(&text, Format::Toml, "many", &tight).unwrap_err();
    assert_eq!(e.problems.len(), MAX_PROBLEMS);
    assert_eq!(e.more, 5000 - MAX_PROBLEMS, "the rest are still counted");
    // those kept are the first in the file, not the first in the order of the keys' names
    let paths: Vec<&str> = e.problems.iter().map(|p| p.path.as_str()).collect();
    let first: Vec<String> = (0..MAX_PROBLEMS).map(|i| format!("k{i}")).collect();
    assert_eq!(paths, first);
    assert!(e.to_string().ends_with(&format!("... and {} more problems", 5000 - MAX_PROBLEMS)));
}

#[test]
fn a_limit_below_the_shown_count_shows_that_many() {
    // as `--limit max_problems=3`: the slow path (unknown keys) and validation (the typed pass
    // reads the document) both tell the first three and count the rest
    let tight = Limits { max_problems: 3, ..Limits::DEFAULT };
    let e = parse_with_limits(&unknown_keys_toml(50), Format::Toml, "many", &tight).unwrap_err();
    let paths: Vec<&str> = e.problems.iter().map(|p| p.path.as_str()).collect();
    assert_eq!(paths, ["k0", "k1", "k2"]);
    assert_eq!(e.more, 47);
    let mut text = String::from("version = 1\n");
    for _ in 0..10 {
        text.push_str("[[objects]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = -1\n");
    }
    let e = parse_with_limits(&text, Format::Toml, "many", &tight).unwrap_err();
    assert_eq!((e.problems.len(), e.more), (3, 7), "{e}");
    // no limit below one: a file with problems always tells one
    let none = Limits { max_problems: 0, ..Limits::DEFAULT };
    let e = parse_with_limits(&text, Format::Toml, "many", &none).unwrap_err();
    assert_eq!((e.problems.len(), e.more), (1, 9), "{e}");
}

#[test]
fn many_objects_with_a_validation_problem_are_capped_too() {
    // the typed pass succeeds, validation finds a problem in every object
    let objects: Vec<String> = (0..4000)
        .map(|i| format!("{{\"type\":\"sphere\",\"center\":[{i},0,0],\"radius\":-1}}"))
        .collect();
    let text = format!("{{\"version\":1,\"objects\":[\n{}\n]}}", objects.join(",\n"));
    let e = error_within(6, &text, Format::Json);
    assert_eq!(e.problems.len() + e.more, 4000);
    assert_eq!(e.problems[1].path, "objects[1].radius");
    assert_eq!(e.problems[1].line, Some(3));
}

/// The findings themselves, when `../shared/fuzz-findings` is beside the repository: each
/// scene there is answered quickly. Adds cases only.
#[test]
fn the_shared_scene_findings_when_present_are_answered_quickly() {
    let dir =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/fuzz-findings");
    let Ok(entries) = std::fs::read_dir(&dir) else { return };
    let mut paths: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    paths.sort();
    for path in paths {
        let name = path.to_string_lossy().to_string();
        let Some(format) = Format::from_path(&name) else { continue };
        let text = std::fs::read_to_string(&path).unwrap();
        let t = Instant::now();
        let _ = parse(&text, format, &name);
        assert!(t.elapsed() < Duration::from_secs(6), "{name}: {:?}", t.elapsed());
    }
}

#[test]
fn every_unknown_key_of_a_table_is_told_with_the_tables_other_problems() {
    let text = "version = 1\n[render]\nwidth = 8\nwidht = 9\nsamplez = 2\n\n[[objects]]\n\
                type = \"sphere\"\nradus = 1\ncolour = 2\n";
    let e = parse(text, Format::Toml, "s.toml").unwrap_err();
    let told: Vec<(&str, Option<u32>)> =
        e.problems.iter().map(|p| (p.path.as_str(), p.line)).collect();
    assert_eq!(
        told,
        [
            ("render.widht", Some(4)),
            ("render.samplez", Some(5)),
            ("objects[0]", Some(7)),
            ("objects[0].radus", Some(9)),
            ("objects[0].colour", Some(10)),
        ],
        "{e}"
    );
    assert!(e.problems[1].message.contains("did you mean `samples`?"), "{e}");
    // `center` is missing; `radius` is not said to be: `radus` was taken for it
    assert_eq!(e.problems[2].message, "missing required key `center`", "{e}");
    assert!(e.problems[3].message.contains("did you mean `radius`?"), "{e}");
}

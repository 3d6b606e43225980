//! Overrides are applied before validation, once, and their problems are named as the user
//! typed them.

use sahne_io::Limits;
use sahne_scene::{parse_with_overrides, Format, OverrideSource, Overrides};

const SCENE: &str = "version = 1\n[render]\nsamples = 4\n[[objects]]\ntype = \"sphere\"\ncenter = [0, 0, -3]\nradius = 1\n";

fn parse(text: &str, o: &Overrides, source: OverrideSource) -> Result<u32, String> {
    parse_with_overrides(text, Format::Toml, "s.toml", o, source, &Limits::DEFAULT)
        .map(|d| d.render.samples)
        .map_err(|e| e.to_string())
}

#[test]
fn an_out_of_range_override_is_named_by_each_front_ends_spelling() {
    let o = Overrides { samples: Some(0), ..Overrides::default() };
    let cli = parse(SCENE, &o, OverrideSource::Cli).unwrap_err();
    assert_eq!(cli, "s.toml:--samples: must be at least 1");
    let query = parse(SCENE, &o, OverrideSource::Query).unwrap_err();
    assert_eq!(query, "s.toml:?samples=: must be at least 1");
    let js = parse(SCENE, &o, OverrideSource::Js).unwrap_err();
    assert_eq!(js, "s.toml:overrides.samples: must be at least 1");
}

#[test]
fn an_override_replaces_a_bad_value_of_the_file_before_it_is_checked() {
    let bad = SCENE.replace("samples = 4", "samples = 0");
    assert!(parse(&bad, &Overrides::default(), OverrideSource::Cli).is_err());
    let o = Overrides { samples: Some(9), ..Overrides::default() };
    assert_eq!(parse(&bad, &o, OverrideSource::Cli), Ok(9));
}

#[test]
fn a_file_with_its_own_problems_reports_the_overrides_first_and_its_own_located() {
    let bad = SCENE.replace("radius = 1", "radius = 1\nradios = 2");
    let o = Overrides { width: Some(1 << 20), ..Overrides::default() };
    let e = parse(&bad, &o, OverrideSource::Cli).unwrap_err();
    let lines: Vec<&str> = e.lines().collect();
    assert_eq!(lines.len(), 2, "{e}");
    assert!(lines[0].starts_with("s.toml:--width: must be between 1 and 32768"), "{e}");
    assert!(lines[1].starts_with("s.toml:8:10: objects[0].radios: unknown key"), "{e}");
}

#[test]
fn a_problem_of_a_key_not_overridden_keeps_its_place_in_the_file() {
    let bad = SCENE.replace("samples = 4", "samples = 0");
    let o = Overrides { width: Some(8), ..Overrides::default() };
    assert_eq!(
        parse(&bad, &o, OverrideSource::Query).unwrap_err(),
        "s.toml:3:11: render.samples: must be at least 1"
    );
}

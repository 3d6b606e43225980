//! `--animation` and `--animation-time` of `sahne render` and `sahne turntable`, and the
//! animations `sahne check` lists, on the small animated files the testkit writes.

use std::path::PathBuf;
use std::process::{Command, Output};

use sahne_testkit::animated;

fn sahne(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sahne")).args(args).output().expect("run sahne")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sahne-anim-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The node-animations triangle, written once per test into its own file.
fn triangle(name: &str) -> String {
    let p = tmp(name);
    animated::write_node_animations(&p).unwrap();
    p.to_string_lossy().into_owned()
}

/// Renders `model` small and quick with `extra` flags; the image's bytes.
fn render(model: &str, out: &str, extra: &[&str]) -> Vec<u8> {
    let mut args = vec!["render", model, "-o", out, "--width", "40", "--samples", "1", "--quiet"];
    args.extend_from_slice(extra);
    let o = sahne(&args);
    assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
    std::fs::read(out).unwrap()
}

#[test]
fn an_unknown_animation_is_bad_input_that_names_the_files_animations() {
    let model = triangle("names.gltf");
    let out = tmp("names.png");
    let o = sahne(&["render", &model, "-o", out.to_str().unwrap(), "--animation", "jump"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    let e = text(&o.stderr);
    assert!(e.contains("no animation `jump`"), "{e}");
    for n in ["`slide`", "`spin`", "`hold`", "`curve`", "`squash`"] {
        assert!(e.contains(n), "{n} missing: {e}");
    }
    assert!(!out.exists(), "no image is written");
    // an index past the last one is refused too, and a model without animations says so
    let o = sahne(&["render", &model, "-o", out.to_str().unwrap(), "--animation", "5"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    let cube = tmp("cube.gltf");
    sahne_testkit::models::write_variant_cube(&cube, &[("red", [1.0, 0.0, 0.0])]).unwrap();
    let o =
        sahne(&["render", cube.to_str().unwrap(), "-o", out.to_str().unwrap(), "--animation", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("the file has no animations"), "{}", text(&o.stderr));
}

#[test]
fn an_animation_time_without_an_animation_is_a_usage_error() {
    let model = triangle("time.gltf");
    let o = sahne(&["render", &model, "--animation-time", "1"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains("--animation"), "{}", text(&o.stderr));
    let o = sahne(&["render", &model, "--animation", "slide", "--animation-time", "soon"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
}

#[test]
fn time_zero_of_an_animation_that_differs_from_the_rest_pose_gives_another_image() {
    let model = triangle("squash.gltf");
    let (a, b) = (tmp("rest.png"), tmp("squash0.png"));
    let rest = render(&model, a.to_str().unwrap(), &[]);
    // `squash` stretches the triangle twice as wide at t = 0
    let posed =
        render(&model, b.to_str().unwrap(), &["--animation", "squash", "--animation-time", "0"]);
    assert_ne!(rest, posed);
    // and --animation alone is time 0
    let again = render(&model, b.to_str().unwrap(), &["--animation", "4"]);
    assert_eq!(posed, again);
}

#[test]
fn the_same_animation_flags_give_the_same_bytes() {
    let model = triangle("same.gltf");
    let out = tmp("same.png");
    let flags = ["--animation", "spin", "--animation-time", "0.5"];
    let first = render(&model, out.to_str().unwrap(), &flags);
    let second = render(&model, out.to_str().unwrap(), &flags);
    assert_eq!(first, second);
    let other =
        render(&model, out.to_str().unwrap(), &["--animation", "spin", "--animation-time", "0.25"]);
    assert_ne!(first, other, "another time is another picture");
}

#[test]
fn check_lists_the_animations_with_their_durations_and_channels() {
    let model = triangle("check.gltf");
    let o = sahne(&["check", &model]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    assert!(s.contains("animations: 5"), "{s}");
    assert!(s.contains("0 `slide`: 2.000 s, 1 channel (translation)"), "{s}");
    assert!(s.contains("1 `spin`: 1.000 s, 1 channel (rotation)"), "{s}");
    assert!(s.contains("4 `squash`: 1.000 s, 1 channel (scale)"), "{s}");
    let skin = tmp("skin.gltf");
    animated::write_two_joint_skin(&skin).unwrap();
    let o = sahne(&["check", skin.to_str().unwrap()]);
    assert!(
        text(&o.stdout).contains("0 `bend`: 1.000 s, 1 channel (rotation)"),
        "{}",
        text(&o.stdout)
    );
}

#[test]
fn a_turntable_of_an_animation_pose_records_it_in_its_layout() {
    let model = tmp("turn.gltf");
    animated::write_morph_triangle(&model).unwrap();
    let out = tmp("turn");
    let args = |t: &str| {
        sahne(&[
            "turntable",
            model.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--frames",
            "1",
            "--width",
            "24",
            "--samples",
            "1",
            "--quiet",
            "--animation",
            "grow",
            "--animation-time",
            t,
        ])
    };
    let o = args("1");
    assert!(o.status.success(), "{}", text(&o.stderr));
    let layout: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("sheet.json")).unwrap()).unwrap();
    assert_eq!(layout["animation"], "grow");
    assert_eq!(layout["animation_time"], 1.0);
    let grown = std::fs::read(out.join("frame_000.png")).unwrap();
    assert!(args("0").status.success());
    let flat = std::fs::read(out.join("frame_000.png")).unwrap();
    assert_ne!(grown, flat, "the morph target at weight 1 is another picture than at 0");
}

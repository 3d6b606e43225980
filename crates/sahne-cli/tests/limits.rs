//! `--limit KEY=VALUE` changes the readers' limits: a lowered one refuses what the defaults
//! accept, and a later, raised one accepts it again.

use std::path::Path;
use std::process::{Command, Output};

fn sahne(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sahne")).args(args).output().expect("run sahne")
}

fn mesh_scene() -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes/mesh.toml");
    p.to_string_lossy().into_owned()
}

#[test]
fn a_lowered_limit_refuses_the_mesh_and_a_raised_one_accepts_it() {
    let scene = mesh_scene();
    assert_eq!(sahne(&["check", &scene]).status.code(), Some(0));
    let low = sahne(&["check", &scene, "--limit", "max_triangles=100"]);
    assert_eq!(low.status.code(), Some(2));
    let err = String::from_utf8_lossy(&low.stderr);
    assert!(err.contains("over the limit of 100") && err.contains("max_triangles"), "{err}");
    let raised =
        sahne(&["check", &scene, "--limit", "max_triangles=100", "--limit", "max_triangles=8000"]);
    assert_eq!(raised.status.code(), Some(0), "{}", String::from_utf8_lossy(&raised.stderr));
}

#[test]
fn an_unknown_limit_is_refused_with_the_list_of_limits() {
    let o = sahne(&["check", &mesh_scene(), "--limit", "max_tris=1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("max_triangles"));
}

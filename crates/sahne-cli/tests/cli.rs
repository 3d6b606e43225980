//! The `sahne` binary end to end: good scenes render, and each error class of the format gives
//! exit code 2 and a message that names the key path.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn sahne(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sahne")).args(args).output().expect("run sahne")
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sahne-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Writes `text` as a scene file and returns the result of checking it.
fn check_text(name: &str, text: &str) -> Output {
    let p = tmp(name);
    std::fs::write(&p, text).unwrap();
    sahne(&["check", p.to_str().unwrap()])
}

#[test]
fn renders_the_example_scenes_to_png_and_exr() {
    for name in ["paper", "area", "textures", "mesh"] {
        let scene = repo().join(format!("scenes/{name}.toml"));
        let out = tmp(&format!("{name}.png"));
        let o = sahne(&[
            "render",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--width",
            "64",
            "--height",
            "48",
            "--samples",
            "1",
        ]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let img = image::open(&out).unwrap();
        assert_eq!((img.width(), img.height()), (64, 48));
        let last = stderr(&o).lines().last().unwrap_or_default().to_string();
        assert!(last.contains("64x48") && last.contains("Mrays/s"), "{last}");
    }
    let exr = tmp("paper.exr");
    let scene = repo().join("scenes/paper.toml");
    let o = sahne(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        exr.to_str().unwrap(),
        "--width",
        "16",
        "--height",
        "12",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).is_empty(), "--quiet prints nothing: {}", stderr(&o));
    assert_eq!(&std::fs::read(&exr).unwrap()[..4], &[0x76, 0x2f, 0x31, 0x01]);
}

#[test]
fn threads_do_not_change_the_bytes() {
    let scene = repo().join("scenes/area.toml");
    let (a, b) = (tmp("t1.png"), tmp("t2.png"));
    for (out, t) in [(&a, "1"), (&b, "2")] {
        let o = sahne(&[
            "render",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--width",
            "48",
            "--height",
            "32",
            "--threads",
            t,
            "-q",
        ]);
        assert!(o.status.success());
    }
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

#[test]
fn check_prints_a_summary() {
    let o = sahne(&["check", repo().join("scenes/mesh.toml").to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(s.contains("triangles:  7680"), "{s}");
    assert!(s.contains("lights:     2") && s.contains("bounds:"), "{s}");
}

const GOOD: &str = "version = 1\n[[objects]]\ntype = \"sphere\"\ncenter = [0, 0, -3]\nradius = 1\n";

/// Each error class of the format: the file, a line and column, and the key path.
#[test]
fn each_error_class_exits_2_naming_the_key_path() {
    let cases: &[(&str, &str, &str)] = &[
        ("unknown_key.toml", &GOOD.replace("radius = 1", "radius = 1\nradiu = 2"), ":6:9: objects[0].radiu: unknown key `radiu`; did you mean `radius`?"),
        ("wrong_type.toml", &GOOD.replace("radius = 1", "radius = \"big\""), ":5:10: objects[0].radius: expected f64, found string \"big\""),
        ("missing.toml", &GOOD.replace("radius = 1\n", ""), "objects[0]: missing required key `radius`"),
        ("undefined_material.toml", &GOOD.replace("radius = 1", "radius = 1\nmaterial = \"rde\"\n[materials.red]\ndiffuse = 1"), "objects[0].material: material `rde` is not defined in [materials]; did you mean `red`?"),
        ("radius.toml", &GOOD.replace("radius = 1", "radius = -2"), ":5:10: objects[0].radius: must be positive, found -2"),
        ("normal.toml", "version = 1\n[[objects]]\ntype = \"plane\"\nnormal = [0, 0, 0]\n", ":4:10: objects[0].normal: must not be the zero vector"),
        ("nan.toml", &GOOD.replace("radius = 1", "radius = nan"), ":5:10: objects[0].radius: must be a finite number, found NaN"),
        ("inf.toml", &GOOD.replace("[0, 0, -3]", "[0, inf, -3]"), "objects[0].center: must hold finite numbers"),
        ("type.toml", &GOOD.replace("\"sphere\"", "\"spere\""), "objects[0].type: unknown type `spere`; valid types: sphere, disc, plane, triangle, box, cylinder, cone, torus, poly, superellipsoid, blob, sor, lathe, prism, mesh, csg (did you mean `sphere`?)"),
        ("version.toml", &GOOD.replace("version = 1", "version = 2"), ":1:11: version: this scene is format version 2, newer than this Sahne reads"),
        ("no_version.toml", &GOOD.replace("version = 1\n", ""), "version: missing required key `version`"),
        ("syntax.toml", "version = 1\n[[objects]\n", ":2:"),
        ("syntax.json", "{\"version\": 1,\n \"objects\": [}", "syntax.json:2:"),
        ("mesh.toml", "version = 1\n[[objects]]\ntype = \"mesh\"\nfile = \"nowhere.obj\"\n", "objects[0].file: cannot read `nowhere.obj`"),
        ("outside.toml", "version = 1\n[[objects]]\ntype = \"mesh\"\nfile = \"../../etc/passwd.obj\"\n", "is outside the scene's folder"),
        ("json_radius.json", "{\"version\": 1, \"objects\": [\n {\"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 0}]}", ":2:52: objects[0].radius: must be positive, found 0"),
    ];
    for (file, text, expected) in cases {
        let o = check_text(file, text);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{file}: {err}");
        assert!(err.contains(expected), "{file}: expected `{expected}` in:\n{err}");
        assert!(err.contains(file), "{file}: the message names the file: {err}");
        assert!(!err.contains("panicked"), "{file}: {err}");
    }
}

#[test]
fn all_problems_of_a_file_are_reported_at_once() {
    let text = "version = 1\n[render]\nwidht = 10\n[[objects]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = -1\n\
                [[objects]]\ntype = \"disc\"\ncenter = [0, 0, 0]\nnormal = [0, 0, 0]\nradius = 1\nmaterial = \"none\"\n\
                [[lights]]\ntype = \"point\"\nposition = \"here\"\n";
    let o = check_text("many.toml", text);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2));
    for part in [
        "render.widht",
        "objects[0].radius",
        "objects[1].normal",
        "objects[1].material",
        "lights[0].position",
    ] {
        assert!(err.contains(part), "`{part}` missing in:\n{err}");
    }
    // sorted by position in the file
    let lines: Vec<&str> = err.lines().collect();
    assert!(
        lines[0].contains("render.widht") && lines.last().unwrap().contains("lights[0]"),
        "{err}"
    );
}

#[test]
fn bad_arguments_exit_2_and_keep_an_older_image() {
    let scene = repo().join("scenes/paper.toml");
    let o = sahne(&["render", scene.to_str().unwrap(), "-o", tmp("x.jpg").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("must end in .png or .exr"));
    assert_eq!(sahne(&["render", scene.to_str().unwrap(), "--width", "0"]).status.code(), Some(2));
    assert_eq!(sahne(&["render", "missing.toml"]).status.code(), Some(2));
    assert_eq!(sahne(&["frobnicate"]).status.code(), Some(2));
    // an error in the scene leaves the earlier image as it was
    let out = tmp("keep.png");
    std::fs::write(&out, b"earlier image").unwrap();
    let bad = tmp("bad.toml");
    std::fs::write(&bad, "version = 1\n[[objects]]\ntype = \"sphere\"\n").unwrap();
    let o = sahne(&["render", bad.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read(&out).unwrap(), b"earlier image");
    let help = sahne(&["render", "--help"]);
    assert!(String::from_utf8_lossy(&help.stdout).contains("Examples:"));
}

#[test]
fn raytree_json_has_kind_depth_color_and_children() {
    let scene = repo().join("scenes/paper.toml");
    let o = Command::new(env!("CARGO_BIN_EXE_sahne"))
        .args([
            "raytree",
            scene.to_str().unwrap(),
            "--pixel",
            "30,36",
            "--width",
            "80",
            "--height",
            "60",
            "--samples",
            "1",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["kind"], "primary");
    assert_eq!(v["depth"], 1);
    assert_eq!(v["color"].as_array().unwrap().len(), 3);
    assert!(v["children"].as_array().unwrap().iter().any(|c| c["kind"] == "refracted"));
    let o = sahne(&["raytree", scene.to_str().unwrap(), "--pixel", "9000,1"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn serve_answers_on_the_address_it_prints() {
    use std::io::{BufRead, BufReader, Read, Write};
    let mut child = Command::new(env!("CARGO_BIN_EXE_sahne"))
        .args(["serve", "--addr", "127.0.0.1:0", "--threads", "1"])
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap()).read_line(&mut line).unwrap();
    let addr = line
        .trim()
        .trim_start_matches("Sahne is serving on http://")
        .trim_end_matches('/')
        .to_string();
    let get = |path: &str| {
        let mut s = std::net::TcpStream::connect(&addr).unwrap();
        write!(s, "GET {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n").unwrap();
        let mut out = String::new();
        s.read_to_string(&mut out).unwrap();
        out
    };
    let health = get("/healthz");
    let page = get("/");
    let _ = child.kill();
    let _ = child.wait();
    assert!(health.starts_with("HTTP/1.1 200") && health.ends_with("ok"), "{health}");
    assert!(
        page.starts_with("HTTP/1.1 200") && page.contains("text/html"),
        "{}",
        &page[..page.len().min(300)]
    );
}

//! The fuzz findings' classes through the binary, as a user meets them: `sahne check FILE` and
//! `sahne render FILE --width 16 --height 16` answer with a located error (exit 2) or a picture,
//! never a panic, an abort or minutes of work. The files are made here (the findings folder,
//! `../shared/fuzz-findings`, is not part of a clone); when it is there its files are tried too.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("sahne-findings-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `sahne check` and `sahne render` on `path`; each must exit with 0 or 2 (no panic: 101;
/// no abort: a signal), quickly. Returns the two results.
fn both(path: &Path) -> [Output; 2] {
    let out = path.with_extension("out.png");
    let p = path.to_str().unwrap();
    let runs = [
        vec!["check", p],
        vec!["render", p, "--width", "16", "--height", "16", "-o", out.to_str().unwrap()],
    ];
    runs.map(|args| {
        let t = Instant::now();
        let o = Command::new(env!("CARGO_BIN_EXE_sahne")).args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        assert!(matches!(o.status.code(), Some(0 | 2)), "{args:?}: {:?}\n{err}", o.status);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert!(t.elapsed() < Duration::from_secs(20), "{args:?}: {:?}", t.elapsed());
        o
    })
}

fn refused(path: &Path, expect: &[&str]) {
    let name = path.file_name().unwrap().to_string_lossy().to_string();
    for o in both(path) {
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        for e in expect {
            assert!(err.contains(e), "`{e}` not in: {err}");
        }
        assert!(err.contains(&name), "names the file: {err}");
    }
}

fn write(name: &str, bytes: &[u8]) -> PathBuf {
    let p = dir().join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

#[test]
fn a_gltf_dag_of_a_billion_instances_is_refused_by_check_and_render() {
    let mut nodes: Vec<String> =
        (0..30).map(|i| format!("{{\"children\": [{0}, {0}]}}", i + 1)).collect();
    nodes.push("{\"mesh\": 0}".into());
    let doc = format!(
        r#"{{"asset": {{"version": "2.0"}}, "scene": 0, "scenes": [{{"nodes": [0]}}], "nodes": [{}],
        "meshes": [{{"primitives": [{{"attributes": {{"POSITION": 0}}}}]}}],
        "accessors": [{{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}}],
        "bufferViews": [{{"buffer": 0, "byteLength": 36}}],
        "buffers": [{{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}}]}}"#,
        nodes.join(", ")
    );
    refused(&write("dag.gltf", doc.as_bytes()), &["max_gltf_instances"]);
}

#[test]
fn a_sparse_accessor_of_three_billion_elements_is_refused_by_check_and_render() {
    let doc = r#"{"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "accessors": [{"componentType": 5126, "count": 3000000000, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1], "sparse": {"count": 1, "indices": {"bufferView": 0, "componentType": 5125}, "values": {"bufferView": 1}}}], "bufferViews": [{"buffer": 0, "byteLength": 4}, {"buffer": 0, "byteOffset": 4, "byteLength": 12}], "buffers": [{"byteLength": 16, "uri": "data:application/octet-stream;base64,AAAAAAAAgD8AAIA/AACAPw=="}]}"#;
    refused(&write("sparse.gltf", doc.as_bytes()), &["max_unbacked_elements"]);
}

#[test]
fn a_scene_with_a_decompression_bomb_texture_is_refused_naming_the_texture() {
    // a PNG whose header claims 16000 x 16000 pixels
    let mut png = Vec::new();
    image::RgbImage::new(1, 1)
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .unwrap();
    png[16..20].copy_from_slice(&16000u32.to_be_bytes());
    png[20..24].copy_from_slice(&16000u32.to_be_bytes());
    let mut c = !0u32;
    for &b in &png[12..29] {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 { 0xEDB8_8320 ^ (c >> 1) } else { c >> 1 };
        }
    }
    png[29..33].copy_from_slice(&(!c).to_be_bytes());
    write("bomb.png", &png);
    let scene = "version = 1\n[materials.m]\ncolor = { type = \"image\", file = \"bomb.png\" }\n[[objects]]\ntype = \"sphere\"\ncenter = [0, 0, -3]\nradius = 1\nmaterial = \"m\"\n";
    // `check` builds the scene too: both refuse the texture before decoding it
    refused(&write("bomb.toml", scene.as_bytes()), &["bomb.png", "max_image_pixels"]);
}

#[test]
fn a_scene_of_five_thousand_unknown_keys_is_reported_with_the_count_of_the_rest() {
    let mut s = String::from("version = 1\n");
    for i in 0..5000 {
        s.push_str(&format!("k{i} = {i}\n"));
    }
    let path = write("keys.toml", s.as_bytes());
    for o in both(&path) {
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("keys.toml:2:6: k0: unknown key `k0`"), "{err}");
        assert!(err.contains("... and 4980 more problems"), "{err}");
    }
}

/// The findings themselves, when `../shared/fuzz-findings` is beside the repository (copied,
/// so that the texture bomb's scene finds its image). Adds cases only.
#[test]
fn the_shared_findings_when_present_answer_with_an_error_or_a_picture() {
    let shared = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/fuzz-findings");
    let Ok(entries) = std::fs::read_dir(&shared) else { return };
    let mut paths: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
    paths.sort();
    let d = dir().join("shared");
    std::fs::create_dir_all(&d).unwrap();
    for p in &paths {
        std::fs::copy(p, d.join(p.file_name().unwrap())).unwrap();
    }
    for p in paths {
        let name = p.file_name().unwrap().to_string_lossy().to_string();
        if [".toml", ".json", ".gltf", ".glb"].iter().any(|e| name.ends_with(e)) {
            both(&d.join(&name));
        }
    }
}

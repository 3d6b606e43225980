//! Broken glTF files, made tiny here, give errors that say what is wrong and where.

use sahne_io::gltf::import_gltf;
use sahne_io::{IoError, MemoryResolver};
use serde_json::{json, Value};

use sahne_testkit::models::base64;

/// One triangle: positions (36 bytes) then u16 indices (6 bytes, padded to 8).
fn triangle_bytes() -> Vec<u8> {
    let mut b = Vec::new();
    for v in [0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    for i in [0u16, 1, 2, 0] {
        b.extend_from_slice(&i.to_le_bytes());
    }
    b
}

/// A one-triangle glTF whose buffer is at `uri`.
fn triangle(uri: &str) -> Value {
    json!({
        "asset": { "version": "2.0" },
        "scene": 0,
        "scenes": [{ "nodes": [0] }],
        "nodes": [{ "mesh": 0 }],
        "meshes": [{ "primitives": [{ "attributes": { "POSITION": 0 }, "indices": 1 }] }],
        "buffers": [{ "uri": uri, "byteLength": 44 }],
        "bufferViews": [
            { "buffer": 0, "byteOffset": 0, "byteLength": 36 },
            { "buffer": 0, "byteOffset": 36, "byteLength": 6 }
        ],
        "accessors": [
            { "bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
              "min": [0, 0, 0], "max": [1, 1, 0] },
            { "bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR" }
        ]
    })
}

fn embedded() -> Value {
    triangle(&format!("data:application/octet-stream;base64,{}", base64(&triangle_bytes())))
}

fn load(doc: &Value) -> Result<sahne_io::gltf::Model, IoError> {
    let text = serde_json::to_vec(doc).unwrap();
    import_gltf(&text, "models/tiny.gltf", &MemoryResolver::new())
}

fn error(doc: &Value) -> String {
    match load(doc) {
        Ok(_) => panic!("loaded a broken file: {doc}"),
        Err(e) => e.to_string(),
    }
}

/// The document as a `.glb`: JSON chunk and binary chunk.
fn glb(mut doc: Value, bin: &[u8]) -> Vec<u8> {
    doc["buffers"][0].as_object_mut().unwrap().remove("uri");
    let mut json = serde_json::to_vec(&doc).unwrap();
    while json.len() % 4 != 0 {
        json.push(b' ');
    }
    let mut bin = bin.to_vec();
    while bin.len() % 4 != 0 {
        bin.push(0);
    }
    let total = 12 + 8 + json.len() + 8 + bin.len();
    let mut out = Vec::new();
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&bin);
    out
}

#[test]
fn the_tiny_fixtures_load_when_whole() {
    let m = load(&embedded()).unwrap();
    assert_eq!(m.triangle_count(), 1);
    let g = glb(triangle("x"), &triangle_bytes());
    let m = import_gltf(&g, "tiny.glb", &MemoryResolver::new()).unwrap();
    assert_eq!(m.triangle_count(), 1);
    let mut files = MemoryResolver::new();
    files.insert("models/tiny.bin", triangle_bytes());
    let text = serde_json::to_vec(&triangle("tiny.bin")).unwrap();
    assert_eq!(import_gltf(&text, "models/tiny.gltf", &files).unwrap().triangle_count(), 1);
}

#[test]
fn a_truncated_glb_is_an_error_naming_the_file() {
    let g = glb(triangle("x"), &triangle_bytes());
    for cut in [0, 4, 11, 12, 19, 40, g.len() - 30, g.len() - 1] {
        let e = import_gltf(&g[..cut], "tiny.glb", &MemoryResolver::new()).unwrap_err().to_string();
        assert!(e.starts_with("`tiny.glb`: "), "cut {cut}: {e}");
    }
    // a whole GLB container whose binary chunk is shorter than the buffer it holds
    let short = glb(triangle("x"), &triangle_bytes()[..20]);
    let e = import_gltf(&short, "tiny.glb", &MemoryResolver::new()).unwrap_err().to_string();
    assert!(e.contains("buffers[0]") && e.contains("byteLength 44"), "{e}");
}

#[test]
fn a_bad_accessor_index_is_an_error_naming_where_it_is() {
    let mut doc = embedded();
    doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = json!(7);
    let e = error(&doc);
    assert!(
        e.contains("tiny.gltf") && e.contains("meshes[0].primitives[0]") && e.contains("POSITION"),
        "{e}"
    );
}

#[test]
fn an_accessor_past_its_buffer_view_is_an_error() {
    let mut doc = embedded();
    doc["accessors"][0]["count"] = json!(300);
    let e = error(&doc);
    assert!(e.contains("accessors[0]") && e.contains("bufferViews[0]"), "{e}");
    let mut doc = embedded();
    doc["bufferViews"][1]["byteOffset"] = json!(4000);
    let e = error(&doc);
    assert!(e.contains("bufferViews[1]") && e.contains("past the end"), "{e}");
}

#[test]
fn an_index_past_the_vertices_is_an_error() {
    let mut bytes = triangle_bytes();
    bytes[38] = 9; // the second index becomes 9
    let doc = triangle(&format!("data:application/octet-stream;base64,{}", base64(&bytes)));
    let e = error(&doc);
    assert!(e.contains("meshes[0].primitives[0].indices") && e.contains("index 9"), "{e}");
}

#[test]
fn a_missing_buffer_is_an_error_naming_the_file_as_written_and_resolved() {
    let e = error(&triangle("missing%20part.bin"));
    assert!(e.contains("buffers[0]") && e.contains("missing%20part.bin"), "{e}");
    assert!(e.contains("models/missing part.bin"), "resolved beside the glTF file: {e}");
    let mut doc = embedded();
    doc["buffers"][0]["uri"] = json!("https://example.com/a.bin");
    assert!(error(&doc).contains("no URLs"));
    let mut doc = embedded();
    doc["buffers"][0]["uri"] = json!("data:application/octet-stream;base64,@@@");
    assert!(error(&doc).contains("base64"));
}

#[test]
fn an_unsupported_required_extension_is_an_error_naming_it() {
    let mut doc = embedded();
    doc["extensionsUsed"] = json!(["KHR_draco_mesh_compression", "KHR_texture_transform"]);
    doc["extensionsRequired"] = json!(["KHR_draco_mesh_compression", "KHR_texture_transform"]);
    let e = error(&doc);
    assert!(e.contains("`KHR_draco_mesh_compression`") && e.contains("does not support"), "{e}");
    assert!(
        !e.contains("`KHR_texture_transform`,"),
        "supported ones are not named as missing: {e}"
    );
    // required and supported, even where the glTF crate would refuse it
    let mut doc = embedded();
    doc["extensionsUsed"] = json!(["KHR_materials_variants"]);
    doc["extensionsRequired"] = json!(["KHR_materials_variants"]);
    assert!(load(&doc).is_ok());
    // optional and unsupported: a warning
    let mut doc = embedded();
    doc["extensionsUsed"] = json!(["EXT_mesh_gpu_instancing"]);
    let m = load(&doc).unwrap();
    assert!(m.warnings.iter().any(|w| w.contains("EXT_mesh_gpu_instancing")), "{:?}", m.warnings);
}

#[test]
fn wrong_accessor_types_and_node_cycles_are_errors() {
    let mut doc = embedded();
    doc["accessors"][0]["type"] = json!("VEC2");
    let e = error(&doc);
    assert!(e.contains("POSITION") && e.contains("Vec2"), "{e}");
    let mut doc = embedded();
    doc["nodes"] = json!([{ "mesh": 0, "children": [1] }, { "children": [0] }]);
    let e = error(&doc);
    assert!(e.contains("cycle"), "{e}");
}

#[test]
fn points_and_lines_are_skipped_with_a_warning_and_strips_are_converted() {
    let mut doc = embedded();
    doc["meshes"][0]["primitives"][0]["mode"] = json!(1);
    let m = load(&doc).unwrap();
    assert_eq!(m.triangle_count(), 0);
    assert!(m.warnings.iter().any(|w| w.contains("Lines")), "{:?}", m.warnings);
    let mut doc = embedded();
    doc["meshes"][0]["primitives"][0]["mode"] = json!(5);
    assert_eq!(load(&doc).unwrap().triangle_count(), 1);
}

#[test]
fn garbage_is_not_a_gltf_file() {
    for bytes in [&b""[..], b"glTF", b"{", b"not json at all", &[0xff, 0x00, 0x13]] {
        let e = import_gltf(bytes, "x.glb", &MemoryResolver::new()).unwrap_err();
        assert!(e.to_string().contains("x.glb"), "{e}");
    }
}

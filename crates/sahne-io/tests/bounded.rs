//! Every input bounded: the classes of the fuzz findings (`../shared/fuzz-findings`), each
//! rebuilt here so that the tests run without that folder, and each answered with an error that
//! names the file and the limit (or a model) before anything large is allocated.

use std::time::{Duration, Instant};

use sahne_io::gltf::{import_gltf, import_gltf_limited};
use sahne_io::{IoError, Limits, MemoryResolver};
use serde_json::{json, Value};

fn base64(bytes: &[u8]) -> String {
    const A: &[u8] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::new();
    for c in bytes.chunks(3) {
        let n = c.iter().enumerate().fold(0u32, |n, (i, &b)| n | (b as u32) << (16 - 8 * i));
        for k in 0..4 {
            s.push(if k <= c.len() { A[(n >> (18 - 6 * k) & 63) as usize] as char } else { '=' });
        }
    }
    s
}

fn data_uri(bytes: &[u8]) -> String {
    format!("data:application/octet-stream;base64,{}", base64(bytes))
}

/// One triangle (three f32 positions) in a data URI, with `nodes` as the scene's nodes.
fn triangle_doc(nodes: Value) -> Value {
    let pos: Vec<u8> =
        [0f32, 0., 0., 1., 0., 0., 0., 1., 0.].iter().flat_map(|v| v.to_le_bytes()).collect();
    json!({
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": nodes,
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "buffers": [{"byteLength": 36, "uri": data_uri(&pos)}]
    })
}

fn import(doc: &Value, limits: &Limits) -> Result<sahne_io::gltf::Model, IoError> {
    let bytes = serde_json::to_vec(doc).unwrap();
    import_gltf_limited(&bytes, "models/m.gltf", &MemoryResolver::new(), limits)
}

fn error(doc: &Value, limits: &Limits) -> String {
    match import(doc, limits) {
        Ok(_) => panic!("the file was accepted"),
        Err(e) => e.to_string(),
    }
}

/// `f` answers within `secs` seconds (generous: the bug classes took minutes or aborted).
fn quickly<T>(secs: u64, f: impl FnOnce() -> T) -> T {
    let t = Instant::now();
    let out = f();
    assert!(t.elapsed() < Duration::from_secs(secs), "took {:?}", t.elapsed());
    out
}

fn png(w: u32, h: u32) -> Vec<u8> {
    let img = image::RgbImage::from_fn(w, h, |x, y| image::Rgb([x as u8, y as u8, 7]));
    let mut out = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png).unwrap();
    out
}

#[test]
fn an_image_in_a_buffer_view_without_a_mime_type_is_a_located_error_not_a_panic() {
    let tex = png(2, 2);
    let mut doc = triangle_doc(json!([{"mesh": 0}]));
    let pos_len = 36;
    let mut bytes: Vec<u8> =
        [0f32, 0., 0., 1., 0., 0., 0., 1., 0.].iter().flat_map(|v| v.to_le_bytes()).collect();
    bytes.extend_from_slice(&tex);
    doc["buffers"] = json!([{"byteLength": bytes.len(), "uri": data_uri(&bytes)}]);
    doc["bufferViews"] = json!([{"buffer": 0, "byteLength": pos_len},
                                {"buffer": 0, "byteOffset": pos_len, "byteLength": tex.len()}]);
    doc["meshes"][0]["primitives"][0]["material"] = json!(0);
    doc["materials"] = json!([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]);
    doc["textures"] = json!([{"source": 0}]);
    // gltf-1: a buffer view and no mimeType
    doc["images"] = json!([{"bufferView": 1}]);
    let e = error(&doc, &Limits::DEFAULT);
    assert!(
        e.contains("models/m.gltf") && e.contains("images[0]") && e.contains("mimeType"),
        "{e}"
    );
    // gltf-2: neither a buffer view nor a uri
    doc["images"] = json!([{"name": "nothing"}]);
    let e = error(&doc, &Limits::DEFAULT);
    assert!(e.contains("images[0]") && e.contains("neither a uri nor a bufferView"), "{e}");
    // with its mimeType the same file loads, and its texture is decoded
    doc["images"] = json!([{"bufferView": 1, "mimeType": "image/png"}]);
    let model = import(&doc, &Limits::DEFAULT).unwrap();
    assert_eq!(model.images.iter().flatten().count(), 1);
}

#[test]
fn a_truncated_glb_header_is_an_error_naming_the_file() {
    // gltf-3: a GLB header that claims a 4-byte file and a chunk it does not hold
    let bytes = [0x67, 0x6c, 0x54, 0x46, 2, 0, 0, 0, 4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0];
    let e = import_gltf(&bytes, "cut.glb", &MemoryResolver::new()).unwrap_err().to_string();
    assert!(e.contains("cut.glb") && e.contains("length of 4 bytes"), "{e}");
    // cut anywhere in its header, or claiming more than it holds
    for cut in 0..12 {
        assert!(import_gltf(&bytes[..cut], "cut.glb", &MemoryResolver::new()).is_err());
    }
    let mut long = bytes;
    long[8] = 200;
    let e = import_gltf(&long, "cut.glb", &MemoryResolver::new()).unwrap_err().to_string();
    assert!(e.contains("cut.glb"), "{e}");
}

/// Nodes 0..n, each listing the next one twice, the last holding the triangle: 2^(n-1)
/// instances of it.
fn dag(n: usize) -> Value {
    let mut nodes: Vec<Value> = (0..n - 1).map(|i| json!({"children": [i + 1, i + 1]})).collect();
    nodes.push(json!({"mesh": 0}));
    triangle_doc(Value::Array(nodes))
}

#[test]
fn a_node_dag_that_expands_past_the_instance_limit_is_refused_before_it_is_built() {
    // gltf-m1: 31 nodes, 2^30 instances
    let e = quickly(5, || error(&dag(31), &Limits::DEFAULT));
    assert!(e.contains("models/m.gltf") && e.contains("max_gltf_instances"), "{e}");
    assert!(e.contains(&(2u64.pow(31) - 1).to_string()), "counts every instance: {e}");
    // a small DAG expands, each path an instance
    let model = import(&dag(5), &Limits::DEFAULT).unwrap();
    assert_eq!(model.parts.len(), 16);
    // and the limit is the caller's
    let tight = Limits { max_gltf_instances: 30, ..Limits::DEFAULT };
    assert!(error(&dag(5), &tight).contains("max_gltf_instances"));
    let tight = Limits { max_triangles: 15, ..Limits::DEFAULT };
    assert!(error(&dag(5), &tight).contains("max_triangles"));
}

#[test]
fn a_cycle_is_still_an_error_naming_the_node() {
    let doc = triangle_doc(json!([{"children": [1]}, {"children": [0], "mesh": 0}]));
    let e = error(&doc, &Limits::DEFAULT);
    assert!(e.contains("cycle"), "{e}");
}

/// A sparse-only accessor of `count` elements (gltf-m2, gltf-m3).
fn sparse(count: u64) -> Value {
    let mut bytes = 0u32.to_le_bytes().to_vec();
    bytes.extend([1f32, 1., 1.].iter().flat_map(|v| v.to_le_bytes()));
    let mut doc = triangle_doc(json!([{"mesh": 0}]));
    doc["accessors"] = json!([{"componentType": 5126, "count": count, "type": "VEC3",
        "min": [0, 0, 0], "max": [1, 1, 1],
        "sparse": {"count": 1, "indices": {"bufferView": 0, "componentType": 5125},
                   "values": {"bufferView": 1}}}]);
    doc["bufferViews"] = json!([{"buffer": 0, "byteLength": 4},
                                {"buffer": 0, "byteOffset": 4, "byteLength": 12}]);
    doc["buffers"] = json!([{"byteLength": 16, "uri": data_uri(&bytes)}]);
    doc
}

#[test]
fn sparse_accessors_claiming_millions_or_billions_of_elements_are_refused_before_allocating() {
    for count in [30_000_000u64, 3_000_000_000] {
        let e = quickly(5, || error(&sparse(count), &Limits::DEFAULT));
        assert!(e.contains("max_unbacked_elements") && e.contains(&count.to_string()), "{e}");
    }
    // the total of every accessor's elements is bounded as well
    let tight = Limits { max_accessor_elements: 2, ..Limits::DEFAULT };
    assert!(error(&sparse(3), &tight).contains("max_accessor_elements"));
    // within the limit the sparse accessor is read (its base is zeros, one element moved)
    let model = import(&sparse(3), &Limits::DEFAULT).unwrap();
    let p = &model.parts[0].mesh.positions;
    assert_eq!(p.len(), 3);
    assert_eq!(p[0].to_array(), [1.0, 1.0, 1.0]);
    assert_eq!(p[1].to_array(), [0.0, 0.0, 0.0]);
}

#[test]
fn a_sparse_part_past_its_buffer_view_is_an_error() {
    let mut doc = sparse(3);
    doc["accessors"][0]["sparse"]["count"] = json!(1000);
    let e = error(&doc, &Limits::DEFAULT);
    assert!(e.contains("do not fit in bufferViews[0]"), "{e}");
}

/// A PNG whose header claims `w` x `h` pixels (and holds the pixel data of a 1 x 1 image).
fn png_claiming(w: u32, h: u32) -> Vec<u8> {
    let mut bytes = png(1, 1);
    // IHDR's width and height are bytes 16..24; its CRC (over type and data) follows them
    bytes[16..20].copy_from_slice(&w.to_be_bytes());
    bytes[20..24].copy_from_slice(&h.to_be_bytes());
    let crc = crc32(&bytes[12..29]);
    bytes[29..33].copy_from_slice(&crc.to_be_bytes());
    bytes
}

/// CRC-32 (ISO 3309, as PNG uses it).
fn crc32(data: &[u8]) -> u32 {
    let mut c = !0u32;
    for &b in data {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 { 0xEDB8_8320 ^ (c >> 1) } else { c >> 1 };
        }
    }
    !c
}

#[test]
fn a_texture_claiming_too_many_pixels_is_refused_from_its_header_before_decoding() {
    // texture-m1: 16000 x 16000 pixels
    let bomb = png_claiming(16000, 16000);
    assert_eq!(sahne_io::image_dimensions(&bomb).unwrap(), (16000, 16000));
    let e = quickly(5, || sahne_io::decode_texture(&bomb)).unwrap_err().to_string();
    assert!(e.contains("16000 x 16000") && e.contains("max_image_pixels"), "{e}");
    let e = sahne_io::decode_texture_with_stats(&bomb).unwrap_err().to_string();
    assert!(e.contains("max_image_pixels"), "{e}");
    // the limit is the caller's, for PNG and JPEG alike
    let tight = Limits { max_image_pixels: 63, ..Limits::DEFAULT };
    assert!(sahne_io::decode_texture_with_limits(&png(8, 8), &tight).is_err());
    assert!(sahne_io::decode_texture_with_limits(&png(7, 9), &tight).is_ok());
    let mut jpeg = Vec::new();
    image::RgbImage::from_pixel(16, 16, image::Rgb([200, 100, 50]))
        .write_to(&mut std::io::Cursor::new(&mut jpeg), image::ImageFormat::Jpeg)
        .unwrap();
    let e = sahne_io::decode_texture_with_limits(&jpeg, &tight).unwrap_err().to_string();
    assert!(e.contains("16 x 16"), "{e}");
    assert_eq!(sahne_io::decode_texture(&jpeg).unwrap().width, 16);
}

#[test]
fn a_gltf_image_over_the_pixel_limit_is_an_error_naming_the_file_and_the_image() {
    let mut doc = triangle_doc(json!([{"mesh": 0}]));
    doc["meshes"][0]["primitives"][0]["material"] = json!(0);
    doc["materials"] = json!([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]);
    doc["textures"] = json!([{"source": 0}]);
    doc["images"] = json!([{"uri": format!("data:image/png;base64,{}", base64(&png(16, 16)))}]);
    let tight = Limits { max_image_pixels: 100, ..Limits::DEFAULT };
    let e = error(&doc, &tight);
    assert!(
        e.contains("models/m.gltf") && e.contains("images[0]") && e.contains("max_image_pixels"),
        "{e}"
    );
    assert!(import(&doc, &Limits::DEFAULT).is_ok());
}

#[test]
fn an_obj_over_the_triangle_limit_is_refused() {
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3 4\nf 1 2 3\n";
    assert_eq!(sahne_io::parse_obj(obj.as_bytes()).unwrap().indices.len(), 3);
    let tight = Limits { max_triangles: 2, ..Limits::DEFAULT };
    let e = sahne_io::parse_obj_with_limits(obj.as_bytes(), &tight).unwrap_err().to_string();
    assert!(e.contains("3") && e.contains("max_triangles"), "{e}");
}

#[test]
fn a_file_over_the_size_limit_is_refused_before_it_is_read() {
    let dir = std::env::temp_dir().join(format!("sahne-bounded-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("a.obj"), vec![b'#'; 1000]).unwrap();
    let tight = Limits { max_file_bytes: 999, ..Limits::DEFAULT };
    let r = sahne_io::DirResolver::with_limits(&dir, tight);
    let e = sahne_io::AssetResolver::load(&r, "a.obj").unwrap_err().to_string();
    let ok = sahne_io::read_file_with_limits(&dir.join("a.obj"), &Limits::DEFAULT);
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(e.contains("a.obj") && e.contains("max_file_bytes"), "{e}");
    assert_eq!(ok.unwrap().len(), 1000);
}

/// The findings themselves, when `../shared/fuzz-findings` is beside the repository: each is
/// answered (an error or a model) quickly. Adds cases only; the tests above stand without it.
#[test]
fn the_shared_findings_when_present_are_answered_quickly() {
    let dir =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/fuzz-findings");
    let Ok(entries) = std::fs::read_dir(&dir) else { return };
    let mut names: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    names.sort();
    for path in names {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let bytes = std::fs::read(&path).unwrap();
        if sahne_io::gltf::is_gltf_path(&name) {
            let r = quickly(5, || import_gltf(&bytes, &name, &MemoryResolver::new()));
            if let Err(e) = r {
                assert!(e.to_string().contains(&name), "{e}");
            }
        } else if name.ends_with(".png") {
            assert!(quickly(5, || sahne_io::decode_texture(&bytes)).is_err(), "{name}");
        }
    }
}

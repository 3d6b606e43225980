//! Small glTF models written by the tests themselves, with known parts: no sample model is
//! needed for them.

use std::path::Path;

/// Writes `path` (a `.gltf` with its buffer inline): a unit cube, one material per entry of
/// `variants` (name and base colour, linear RGB), the first the default, each the cube's
/// material in the variant of its name (`KHR_materials_variants`).
pub fn write_variant_cube(path: &Path, variants: &[(&str, [f32; 3])]) -> std::io::Result<()> {
    let mut positions: Vec<f32> = Vec::new();
    let mut normals: Vec<f32> = Vec::new();
    let mut indices: Vec<u16> = Vec::new();
    // each face: its normal axis and sign; four corners in counter-clockwise order seen from
    // outside
    for axis in 0..3 {
        for sign in [-1.0f32, 1.0] {
            let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
            let base = (positions.len() / 3) as u16;
            for (a, b) in [(-1.0f32, -1.0f32), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                let mut p = [0.0f32; 3];
                p[axis] = 0.5 * sign;
                p[u] = 0.5 * a * sign;
                p[v] = 0.5 * b;
                positions.extend_from_slice(&p);
                let mut n = [0.0f32; 3];
                n[axis] = sign;
                normals.extend_from_slice(&n);
            }
            indices.extend_from_slice(&[base, base + 1, base + 2, base, base + 2, base + 3]);
        }
    }
    let mut buffer: Vec<u8> = Vec::new();
    positions.iter().for_each(|f| buffer.extend_from_slice(&f.to_le_bytes()));
    normals.iter().for_each(|f| buffer.extend_from_slice(&f.to_le_bytes()));
    indices.iter().for_each(|i| buffer.extend_from_slice(&i.to_le_bytes()));
    let (pos_len, idx_len) = (positions.len() * 4, indices.len() * 2);
    let materials: Vec<String> = variants
        .iter()
        .map(|(name, c)| {
            format!(
                r#"{{"name":"{name}","pbrMetallicRoughness":{{"baseColorFactor":[{},{},{},1],"metallicFactor":0,"roughnessFactor":0.5}}}}"#,
                c[0], c[1], c[2]
            )
        })
        .collect();
    let mappings: Vec<String> =
        (0..variants.len()).map(|i| format!(r#"{{"material":{i},"variants":[{i}]}}"#)).collect();
    let names: Vec<String> = variants.iter().map(|(n, _)| format!(r#"{{"name":"{n}"}}"#)).collect();
    let json = format!(
        r#"{{"asset":{{"version":"2.0","generator":"sahne-testkit"}},
"extensionsUsed":["KHR_materials_variants"],
"extensions":{{"KHR_materials_variants":{{"variants":[{names}]}}}},
"scene":0,"scenes":[{{"nodes":[0]}}],"nodes":[{{"mesh":0,"name":"cube"}}],
"meshes":[{{"name":"cube","primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1}},"indices":2,"material":0,
"extensions":{{"KHR_materials_variants":{{"mappings":[{mappings}]}}}}}}]}}],
"materials":[{materials}],
"buffers":[{{"byteLength":{len},"uri":"data:application/octet-stream;base64,{data}"}}],
"bufferViews":[{{"buffer":0,"byteOffset":0,"byteLength":{pos_len}}},{{"buffer":0,"byteOffset":{pos_len},"byteLength":{pos_len}}},{{"buffer":0,"byteOffset":{idx_off},"byteLength":{idx_len}}}],
"accessors":[{{"bufferView":0,"componentType":5126,"count":24,"type":"VEC3","min":[-0.5,-0.5,-0.5],"max":[0.5,0.5,0.5]}},
{{"bufferView":1,"componentType":5126,"count":24,"type":"VEC3"}},
{{"bufferView":2,"componentType":5123,"count":36,"type":"SCALAR"}}]}}"#,
        names = names.join(","),
        mappings = mappings.join(","),
        materials = materials.join(","),
        len = buffer.len(),
        data = base64(&buffer),
        idx_off = 2 * pos_len,
    );
    std::fs::write(path, json)
}

/// Standard base64 (RFC 4648) with padding.
pub(crate) fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::new();
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for k in 0..4 {
            if k <= c.len() {
                out.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_is_rfc_4648s() {
        // RFC 4648 section 10
        for (plain, coded) in
            [("", ""), ("f", "Zg=="), ("fo", "Zm8="), ("foo", "Zm9v"), ("foobar", "Zm9vYmFy")]
        {
            assert_eq!(base64(plain.as_bytes()), coded);
        }
    }

    #[test]
    fn the_cube_imports_with_its_variants() {
        let path = std::env::temp_dir().join(format!("sahne-cube-{}.gltf", std::process::id()));
        write_variant_cube(&path, &[("red", [0.8, 0.1, 0.1]), ("blue", [0.1, 0.1, 0.8])]).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        std::fs::remove_file(&path).unwrap();
        let model =
            sahne_io::gltf::import_gltf(&bytes, "cube.gltf", &sahne_io::MemoryResolver::new())
                .unwrap();
        assert_eq!(model.variants, ["red", "blue"]);
        let b = model.bounds();
        assert!((b.max.x - 0.5).abs() < 1e-6 && (b.min.y + 0.5).abs() < 1e-6, "{b:?}");
        assert!(model.warnings.is_empty(), "{:?}", model.warnings);
    }
}

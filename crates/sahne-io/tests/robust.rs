//! Fuzzing the decoders with proptest: arbitrary and mutated input never panics.

use proptest::prelude::*;

const KNOT: &str = include_str!("../../../scenes/meshes/knot.obj");
const TILES: &[u8] = include_bytes!("../../../scenes/textures/tiles.png");

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn arbitrary_bytes_are_no_mesh_and_no_panic(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        let _ = sahne_io::parse_obj(&bytes);
        let _ = sahne_io::decode_texture(&bytes);
    }

    #[test]
    fn obj_lines_in_any_order_and_truncated_never_panic(cut in 0usize..4000, lines in prop::collection::vec("(v|vt|vn|f) [-0-9/. ]{0,24}", 0..30)) {
        let mut text = KNOT[..cut.min(KNOT.len())].to_string();
        for l in lines {
            text.push_str(&l);
            text.push('\n');
        }
        if let Ok(m) = sahne_io::parse_obj(text.as_bytes()) {
            prop_assert!(m.indices.iter().flatten().all(|&i| (i as usize) < m.positions.len()));
        }
    }

    #[test]
    fn truncated_or_corrupted_png_never_panics(cut in 0usize..4000, at in 0usize..4000, b in any::<u8>()) {
        let mut bytes = TILES[..cut.min(TILES.len())].to_vec();
        if !bytes.is_empty() {
            let i = at % bytes.len();
            bytes[i] = b;
        }
        let _ = sahne_io::decode_texture(&bytes);
    }
}

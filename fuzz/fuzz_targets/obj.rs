//! A Wavefront OBJ mesh, the whole path: read on its own, then as a scene's mesh (built and
//! rendered).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(mesh) = sahne_io::parse_obj(data) {
        assert!(mesh.indices.iter().flatten().all(|&i| (i as usize) < mesh.positions.len()));
    }
    let mut assets = sahne_fuzz::assets();
    assets.insert("fuzz.obj", data.to_vec());
    let text = sahne_fuzz::scene_with("fuzz.obj", false);
    sahne_fuzz::scene(&text, sahne_scene::Format::Toml, &assets);
});

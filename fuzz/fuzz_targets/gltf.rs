//! A glTF file (`.glb` when it starts with the GLB magic, `.gltf` otherwise), the whole path:
//! imported on its own, then as a scene's mesh (built and rendered).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let file = if data.starts_with(b"glTF") { "fuzz.glb" } else { "fuzz.gltf" };
    let mut assets = sahne_fuzz::assets();
    assets.insert(file, data.to_vec());
    if sahne_io::gltf::import_gltf(data, file, &assets).is_err() {
        return;
    }
    let text = sahne_fuzz::scene_with(file, false);
    sahne_fuzz::scene(&text, sahne_scene::Format::Toml, &assets);
});

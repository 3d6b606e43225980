//! A PNG or JPEG texture, the whole path: decoded on its own (as glTF images are, with their
//! statistics), then as a scene's image texture (built and rendered).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(t) = sahne_io::decode_texture_with_stats(data) {
        let (w, h) = (t.image.width as usize, t.image.height as usize);
        assert_eq!(t.image.pixels.len(), w * h);
    }
    let file = if data.starts_with(&[0xff, 0xd8]) { "fuzz.jpg" } else { "fuzz.png" };
    let mut assets = sahne_fuzz::assets();
    assets.insert(file, data.to_vec());
    let text = sahne_fuzz::scene_with(file, true);
    sahne_fuzz::scene(&text, sahne_scene::Format::Toml, &assets);
});

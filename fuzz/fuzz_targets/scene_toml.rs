//! A TOML scene, the whole path: parse, validate, build, and a tiny render.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        sahne_fuzz::scene(text, sahne_scene::Format::Toml, &sahne_fuzz::assets());
    }
});

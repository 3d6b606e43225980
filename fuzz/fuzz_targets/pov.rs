//! A POV-Ray scene, the whole path: the SDL reader (directives, macros, expressions), the
//! conversion to Sahne's scene, then as every scene: validate, build, and a tiny render.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    // fewer loop steps than a user gets, so that each input stays quick
    let opts = sahne_pov::Options { max_loop_steps: 20_000, ..Default::default() };
    let Ok(read) = sahne_pov::read_str(text, "fuzz.pov", &opts) else { return };
    let Ok(converted) = sahne_pov::scene::convert(&read) else { return };
    if let Ok(json) = serde_json::to_string(&converted.desc) {
        sahne_fuzz::scene(&json, sahne_scene::Format::Json, &sahne_fuzz::assets());
    }
});

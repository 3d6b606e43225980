//! The scene of the object tests (solids, implicit surfaces, sweeps): one object before a camera
//! at z = 10 looking at the origin, 41 x 31 pixels, written in TOML or in JSON.

// each test file uses some of these
#![allow(dead_code)]

use glam::Vec2;
use sahne_io::MemoryResolver;
use sahne_scene::{load, Built, Format, SceneError};

/// The TOML scene of `object` (the keys of one `[[objects]]` table).
pub fn toml_scene(object: &str) -> String {
    format!(
        "version = 1\n[render]\nwidth = 41\nheight = 31\n[camera]\nposition = [0, 0, 10]\n\
         look_at = [0, 0, 0]\nfov = 40\n[[objects]]\n{object}\n"
    )
}

/// The TOML scene of `object`, built.
pub fn load_toml(object: &str) -> Result<Built, SceneError> {
    load(&toml_scene(object), Format::Toml, "t.toml", &MemoryResolver::new())
}

/// The JSON scene of `object` (one JSON object), built.
pub fn load_json(object: &str) -> Result<Built, SceneError> {
    let text = format!(
        r#"{{"version": 1, "render": {{"width": 41, "height": 31}},
           "camera": {{"position": [0, 0, 10], "look_at": [0, 0, 0], "fov": 40}},
           "objects": [{object}]}}"#
    );
    load(&text, Format::Json, "t.json", &MemoryResolver::new())
}

/// The distance to the hit of the ray through pixel (x, y), if any.
pub fn hit_at(b: &Built, x: f32, y: f32) -> Option<f32> {
    let ray = b.scene.camera().generate_ray(Vec2::new(x, y), Vec2::ZERO);
    b.scene.intersect(&ray, f32::INFINITY).map(|h| h.t)
}

/// The distance to the hit of the ray through the centre of the image, if any.
pub fn centre_hit(b: &Built) -> Option<f32> {
    hit_at(b, 20.5, 15.5)
}

/// The one problem of a scene that must fail: (path, message, line).
pub fn problem(r: Result<Built, SceneError>) -> (String, String, Option<u32>) {
    let Err(e) = r else { panic!("the scene is refused") };
    assert_eq!(e.problems.len(), 1, "{:?}", e.problems);
    let p = &e.problems[0];
    (p.path.clone(), p.message.clone(), p.line)
}

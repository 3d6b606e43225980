//! What every fuzz target shares: the path a user's file takes through Sahne (parse, validate,
//! build with assets from memory, and a tiny render when the scene is accepted). A panic, an
//! abort, a timeout or an allocation past libFuzzer's limit anywhere on it is a finding.
#![deny(missing_docs)]

use std::sync::atomic::AtomicBool;

use sahne_io::MemoryResolver;
use sahne_scene::{Built, Format};

/// The repository's texture, a 3.8 KB PNG.
pub const TILES: &[u8] = include_bytes!("../../scenes/textures/tiles.png");

/// A small OBJ quad (two triangles, with texture coordinates and normals).
pub const QUAD: &str = "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 1 0\nf 1/1/1 2/2/1 3/3/1 4/4/1\n";

/// The assets a fuzzed scene may name: the repository's texture at its own path, and a small
/// quad standing in for the repository's 629 KB knot (so that each run stays fast).
pub fn assets() -> MemoryResolver {
    let mut m = MemoryResolver::new();
    m.insert("textures/tiles.png", TILES.to_vec());
    m.insert("meshes/knot.obj", QUAD.as_bytes().to_vec());
    m.insert("meshes/quad.obj", QUAD.as_bytes().to_vec());
    m
}

/// Parses, validates and builds the scene `text` (as a user's file would be), then renders it
/// at 4 x 4 pixels and 1 sample, at most 4 bounces deep.
pub fn scene(text: &str, format: Format, assets: &MemoryResolver) {
    let Ok(mut desc) = sahne_scene::parse(text, format, "fuzz") else { return };
    let r = &mut desc.render;
    (r.width, r.height, r.samples) = (4, 4, 1);
    r.max_depth = r.max_depth.min(4);
    if let Ok(built) = sahne_scene::build(desc, assets, "fuzz") {
        render(&built);
    }
}

/// Renders a built scene, checking that every pixel is a number.
pub fn render(built: &Built) {
    let cancel = AtomicBool::new(false);
    let done = sahne_core::render::render(
        &built.scene,
        &built.integrator,
        &built.settings,
        &cancel,
        &|_| {},
    );
    if let Some((image, _)) = done {
        assert!(image.pixels.iter().all(|p| !p.r.is_nan() && !p.g.is_nan() && !p.b.is_nan()));
    }
}

/// A scene that holds one asset named `file` (a mesh or an image texture), lit and seen.
pub fn scene_with(file: &str, texture: bool) -> String {
    let object = if texture {
        format!(
            "[materials.t]\ncolor = {{ type = \"image\", file = \"{file}\" }}\n\n[[objects]]\ntype = \"sphere\"\ncenter = [0, 0, -3]\nradius = 1\nmaterial = \"t\"\n"
        )
    } else {
        format!("[[objects]]\ntype = \"mesh\"\nfile = \"{file}\"\n")
    };
    format!("version = 1\n\n{object}\n[[lights]]\ntype = \"point\"\nposition = [2, 4, 3]\n")
}

/// A path-traced scene lit only by the environment image `file` (a sphere in front of it).
pub fn scene_with_environment(file: &str) -> String {
    format!(
        "version = 1\n\n[render]\nintegrator = \"path\"\n\n[environment]\nfile = \"{file}\"\n\n[[objects]]\ntype = \"sphere\"\ncenter = [0, 0, -3]\nradius = 1\n"
    )
}

//! The same scene, seed and settings give the same image at any thread count and tile size, and
//! the same scene in TOML and in JSON gives the same bytes.

use sahne_scene::Format;
use sahne_testkit::{load_scene, load_text, render_built, repo_root, to_rgb8};

fn bits(img: &sahne_core::film::Image) -> Vec<u32> {
    img.pixels.iter().flat_map(|p| [p.r.to_bits(), p.g.to_bits(), p.b.to_bits()]).collect()
}

#[test]
fn image_is_bit_identical_at_any_thread_count_and_tile_size() {
    let path = repo_root().join("scenes/paper.toml");
    let mut built = load_scene(&path, |d| {
        d.render.width = 96;
        d.render.height = 64;
        d.render.samples = 4;
    })
    .unwrap();
    let one = bits(&render_built(&built, 1));
    assert_eq!(one, bits(&render_built(&built, 2)), "1 vs 2 threads");
    assert_eq!(one, bits(&render_built(&built, 5)), "1 vs 5 threads");
    built.settings.tile_size = 7;
    assert_eq!(one, bits(&render_built(&built, 3)), "tile size 16 vs 7");
}

#[test]
fn toml_and_json_of_the_same_scene_give_the_same_bytes() {
    for name in ["paper", "area", "textures", "mesh"] {
        let path = repo_root().join(format!("scenes/{name}.toml"));
        let text = std::fs::read_to_string(&path).unwrap();
        let mut desc = sahne_scene::parse(&text, Format::Toml, name).unwrap();
        desc.render.width = 64;
        desc.render.height = 48;
        let toml_text = toml::to_string(&desc).unwrap();
        let json_text = serde_json::to_string_pretty(&desc).unwrap();
        let dir = repo_root().join("scenes");
        let a = render_built(&load_text(&toml_text, Format::Toml, &dir).unwrap(), 2);
        let b = render_built(&load_text(&json_text, Format::Json, &dir).unwrap(), 2);
        assert_eq!(to_rgb8(&a), to_rgb8(&b), "{name}: TOML and JSON differ");
        assert_eq!(bits(&a), bits(&b), "{name}: TOML and JSON differ in linear values");
    }
}

#[test]
fn a_different_seed_changes_a_jittered_render() {
    let path = repo_root().join("scenes/area.toml");
    let a = load_scene(&path, |d| {
        d.render.width = 48;
        d.render.height = 36;
    })
    .unwrap();
    let b = load_scene(&path, |d| {
        d.render.width = 48;
        d.render.height = 36;
        d.render.seed = 7;
    })
    .unwrap();
    assert_ne!(bits(&render_built(&a, 2)), bits(&render_built(&b, 2)));
}

//! Golden-image tests: the example scenes, rendered small, against their references.

use sahne_testkit::{check_golden, load_scene, render_built, repo_root};

fn golden(name: &str) {
    let path = repo_root().join("scenes").join(format!("{name}.toml"));
    let built = load_scene(&path, |d| {
        d.render.width = 128;
        d.render.height = 96;
        d.render.samples = d.render.samples.min(4);
    })
    .unwrap();
    let img = render_built(&built, 2);
    if let Err(e) = check_golden(name, &img) {
        panic!("{e}");
    }
}

#[test]
fn golden_paper_scene() {
    golden("paper");
}

#[test]
fn golden_area_light_scene() {
    golden("area");
}

#[test]
fn golden_textures_scene() {
    golden("textures");
}

#[test]
fn golden_mesh_scene() {
    golden("mesh");
}

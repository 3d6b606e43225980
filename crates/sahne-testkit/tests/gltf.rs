//! glTF models rendered: in the zero-configuration studio against golden references, with
//! material variants, and as `mesh` objects of scene files. The models come from
//! `shared/gltf/` beside the repository; without it these tests print a notice and pass.

use sahne_scene::desc::IntegratorDesc;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use sahne_core::film::Image;
use sahne_io::gltf::import_gltf;
use sahne_io::DirResolver;
use sahne_scene::studio::{studio, StudioOptions};
use sahne_scene::{build_with, Format, Models};
use sahne_testkit::{check_golden, compare_rgb8, load_text, render_built, to_rgb8};

use sahne_testkit::gltf_samples as samples;

/// Renders `model` (a path under the samples folder) in its studio at 96 x 96.
fn studio_render(dir: &Path, model: &str, adjust: impl FnOnce(&mut StudioOptions)) -> Image {
    let path = dir.join(model);
    let folder = path.parent().unwrap();
    let name = path.file_name().unwrap().to_string_lossy().into_owned();
    let assets = DirResolver::new(folder);
    let m = import_gltf(&std::fs::read(&path).unwrap(), &name, &assets).unwrap();
    let mut o = StudioOptions {
        width: 96,
        height: Some(96),
        samples: 1,
        // the golden images are of the paper's look (the path tracer's studio has its own tests)
        integrator: IntegratorDesc::Whitted,
        ..Default::default()
    };
    adjust(&mut o);
    let s = studio(&m, &name, &o).unwrap();
    let mut models = Models::new();
    models.insert(name.clone(), Arc::new(m));
    let built = build_with(s.desc, &assets, &name, &models).unwrap();
    render_built(&built, 2)
}

fn golden(name: &str, img: &Image) {
    if let Err(e) = check_golden(name, img) {
        panic!("{e}");
    }
}

#[test]
fn golden_gltf_box_in_the_studio() {
    let Some(dir) = samples() else { return };
    golden("gltf_box", &studio_render(&dir, "Box/glTF-Binary/Box.glb", |_| {}));
}

#[test]
fn golden_gltf_textured_and_vertex_coloured_boxes() {
    let Some(dir) = samples() else { return };
    golden("gltf_box_textured", &studio_render(&dir, "BoxTextured/glTF/BoxTextured.gltf", |_| {}));
    let colours = studio_render(&dir, "BoxVertexColors/glTF-Binary/BoxVertexColors.glb", |_| {});
    golden("gltf_box_vertex_colors", &colours);
}

#[test]
fn golden_gltf_texture_transform_test() {
    let Some(dir) = samples() else { return };
    let img = studio_render(&dir, "TextureTransformTest/glTF/TextureTransformTest.gltf", |o| {
        o.orbit = Some([0.0, 0.0]);
        o.no_floor = true;
    });
    golden("gltf_texture_transform", &img);
}

#[test]
fn golden_gltf_shoe_variants_differ_where_their_materials_do() {
    let Some(dir) = samples() else { return };
    let shoe = "MaterialsVariantsShoe/glTF/MaterialsVariantsShoe.gltf";
    let render = |v: &str| {
        studio_render(&dir, shoe, |o| {
            o.variant = Some(v.to_string());
            o.orbit = Some([90.0, 10.0]);
        })
    };
    let (midnight, beach) = (render("midnight"), render("beach"));
    golden("gltf_shoe_midnight", &midnight);
    golden("gltf_shoe_beach", &beach);
    let d = compare_rgb8(&to_rgb8(&midnight), &to_rgb8(&beach));
    assert!(d.fraction_over_one > 0.1 && d.max > 64, "the variants look alike: {d:?}");
    // the default materials are the first variant's
    let default = studio_render(&dir, shoe, |o| o.orbit = Some([90.0, 10.0]));
    assert!(compare_rgb8(&to_rgb8(&default), &to_rgb8(&midnight)).passes());
}

#[test]
fn golden_gltf_file_camera_and_lights_are_used() {
    let Some(dir) = samples() else { return };
    // the Duck brings its own camera; the lamp its own five point lights
    golden("gltf_duck_camera", &studio_render(&dir, "Duck/glTF-Binary/Duck.glb", |_| {}));
    let lamp = studio_render(&dir, "LightsPunctualLamp/glTF/LightsPunctualLamp.gltf", |_| {});
    let studio_lit = studio_render(&dir, "LightsPunctualLamp/glTF/LightsPunctualLamp.gltf", |o| {
        o.studio_only = true
    });
    assert!(!compare_rgb8(&to_rgb8(&lamp), &to_rgb8(&studio_lit)).passes());
}

/// A folder holding a copy of a sample model and a scene that uses it.
fn scene_dir(dir: &Path, model: &str, scene: &str) -> PathBuf {
    let tag = model.rsplit('/').next().unwrap_or(model);
    let out = std::env::temp_dir().join(format!("sahne-gltf-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(out.join("models")).unwrap();
    let src = dir.join(model);
    for e in std::fs::read_dir(src.parent().unwrap()).unwrap().flatten() {
        std::fs::copy(e.path(), out.join("models").join(e.file_name())).unwrap();
    }
    std::fs::write(out.join("scene.toml"), scene).unwrap();
    out
}

const SCENE_HEAD: &str = r#"
version = 1
[render]
width = 48
height = 48
background = [0.5, 0.5, 0.5]
[camera]
position = [0, 0.3, 0.6]
look_at = [0, 0.05, 0]
fov = 35
[[lights]]
type = "directional"
direction = [-1, -2, -1]
"#;

#[test]
fn a_mesh_object_takes_a_gltf_file_with_its_transform_materials_and_variant() {
    let Some(dir) = samples() else { return };
    let model = "MaterialsVariantsShoe/glTF/MaterialsVariantsShoe.gltf";
    let scene = |extra: &str| {
        format!(
            "{SCENE_HEAD}\n[[objects]]\ntype = \"mesh\"\nfile = \"models/MaterialsVariantsShoe.gltf\"\n{extra}\n"
        )
    };
    let folder = scene_dir(&dir, model, &scene(""));
    let load = |extra: &str| load_text(&scene(extra), Format::Toml, &folder);
    let plain = load("").unwrap();
    assert_eq!(plain.scene.objects()[0].triangles, 22700);
    let b = plain.scene.bounds();
    let moved = load("transform = { translate = [0, 1, 0], scale = 2 }").unwrap();
    let m = moved.scene.bounds();
    assert!((m.max.y - (2.0 * b.max.y + 1.0)).abs() < 1e-4, "{m:?} vs {b:?}");
    let street = render_built(&load("variant = \"street\"").unwrap(), 1);
    let beach = render_built(&load("variant = \"beach\"").unwrap(), 1);
    assert!(!compare_rgb8(&to_rgb8(&street), &to_rgb8(&beach)).passes());
    // the object's material overrides all of the file's
    let red = load("material = { color = [1, 0, 0] }").unwrap();
    assert_eq!(red.scene.materials().len(), 2, "the default and the override");
    let e = load("variant = \"winter\"").unwrap_err();
    assert!(e.contains("objects[0].variant") && e.contains("`midnight`"), "{e}");
    std::fs::remove_dir_all(&folder).unwrap();
}

#[test]
fn scene_errors_name_gltf_problems_by_key_path() {
    let Some(dir) = samples() else { return };
    let folder = scene_dir(&dir, "Box/glTF-Binary/Box.glb", SCENE_HEAD);
    let load = |obj: &str| {
        load_text(&format!("{SCENE_HEAD}\n[[objects]]\n{obj}\n"), Format::Toml, &folder)
    };
    let e = load("type = \"mesh\"\nfile = \"models/Box.obj\"\nvariant = \"x\"").unwrap_err();
    assert!(e.contains("objects[0].variant") && e.contains("glTF"), "{e}");
    let e = load("type = \"mesh\"\nfile = \"models/Box.fbx\"").unwrap_err();
    assert!(e.contains("objects[0].file") && e.contains(".glb"), "{e}");
    let e = load("type = \"mesh\"\nfile = \"models/Missing.glb\"").unwrap_err();
    assert!(e.contains("objects[0].file") && e.contains("Missing.glb"), "{e}");
    std::fs::write(
        folder.join("models/Cut.glb"),
        &std::fs::read(folder.join("models/Box.glb")).unwrap()[..700],
    )
    .unwrap();
    let e = load("type = \"mesh\"\nfile = \"models/Cut.glb\"").unwrap_err();
    assert!(e.contains("objects[0].file") && e.contains("Cut.glb"), "{e}");
    assert!(load("type = \"mesh\"\nfile = \"models/Box.glb\"").is_ok());
    std::fs::remove_dir_all(&folder).unwrap();
}

#[test]
fn the_quick_bvh_of_a_first_preview_gives_the_same_picture() {
    let Some(dir) = samples() else { return };
    for model in
        ["SheenChair/glTF/SheenChair.gltf", "MaterialsVariantsShoe/glTF/MaterialsVariantsShoe.gltf"]
    {
        let path = dir.join(model);
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let assets = DirResolver::new(path.parent().unwrap());
        let m = import_gltf(&std::fs::read(&path).unwrap(), &name, &assets).unwrap();
        let o = StudioOptions {
            width: 64,
            height: Some(48),
            samples: 1,
            integrator: IntegratorDesc::Whitted,
            ..Default::default()
        };
        let desc = studio(&m, &name, &o).unwrap().desc;
        let models = Models::from([(name.clone(), Arc::new(m))]);
        let binned = build_with(desc.clone(), &assets, &name, &models).unwrap();
        let quick = sahne_scene::build_quick_with(desc, &assets, &name, &models).unwrap();
        let (a, b) = (render_built(&binned, 2), render_built(&quick, 2));
        assert_eq!(a, b, "{model}: the quick BVH changed the picture");
        assert!(a.pixels.iter().any(|p| p.r != a.pixels[0].r), "{model}: the model shows");
    }
}

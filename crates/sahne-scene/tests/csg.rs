//! The `csg` object: read from TOML and JSON, its problems located at their keys, and built
//! into one primitive whose hits show the material of the leaf they lie on.

use sahne_core::geometry::Ray;
use sahne_core::material::Material;
use sahne_core::math::Vec3;
use sahne_core::texture::Texture;
use sahne_io::MemoryResolver;
use sahne_scene::{load, parse, Format};

/// A white unit sphere minus a red box that bites off the part with z > 0.5, seen from +z.
const BITE: &str = r#"
version = 1
[render]
width = 16
height = 16
ambient = [1, 1, 1]
[camera]
position = [0, 0, 5]
look_at = [0, 0, 0]
[materials.white]
color = [1, 1, 1]
[[objects]]
type = "csg"
name = "bitten"
operation = "difference"
material = "white"
[[objects.children]]
type = "sphere"
center = [0, 0, 0]
radius = 1
[[objects.children]]
type = "box"
min = [-2, -2, 0.5]
max = [2, 2, 2]
material = { color = [1, 0, 0], ambient = 1 }
"#;

fn color_at(built: &sahne_scene::Built, origin: Vec3, dir: Vec3) -> Option<(f32, [f32; 3])> {
    let s = &built.scene;
    let hit = s.intersect(&Ray::new(origin, dir), f32::INFINITY)?;
    let Material::Whitted(m) = s.material_at(&hit) else { panic!("a Whitted material") };
    let Texture::Constant(c) = &m.color else { panic!("a constant colour") };
    Some((hit.t, [c.r, c.g, c.b]))
}

#[test]
fn a_sphere_minus_a_box_shows_the_bite_in_the_box_material_at_its_depth() {
    let built = load(BITE, Format::Toml, "bite.toml", &MemoryResolver::new()).unwrap();
    assert_eq!(built.scene.primitive_count(), 1, "the csg is one primitive");
    let (t, c) = color_at(&built, Vec3::new(0.0, 0.0, 5.0), -Vec3::Z).unwrap();
    assert!((t - 4.5).abs() < 1e-4, "the bite's floor at z = 0.5, found t = {t}");
    assert_eq!(c, [1.0, 0.0, 0.0]);
    // beside the bite the sphere's own surface (below z = 0.5), in the csg's material
    let (t, c) = color_at(&built, Vec3::new(0.93, 0.0, 5.0), -Vec3::Z).unwrap();
    assert!((t - (5.0 - (1.0f32 - 0.93 * 0.93).sqrt())).abs() < 1e-3, "{t}");
    assert_eq!(c, [1.0, 1.0, 1.0]);
    // and the picture: red in the middle, white at the rim
    let (img, _) = sahne_core::render::render(
        &built.scene,
        &built.integrator,
        &built.settings,
        &Default::default(),
        &|_| {},
    )
    .unwrap();
    let mid = img.get(8, 8);
    assert!(mid.r > 0.9 && mid.g < 0.1 && mid.b < 0.1, "{mid:?}");
}

#[test]
fn the_same_csg_reads_from_json_with_nested_children_inverse_and_transforms() {
    // an intersection of a box with the inverse of a smaller sphere (a box with a hollow),
    // inside a difference moved by its transform
    let text = r#"{
      "version": 1,
      "camera": { "position": [0, 0, 5], "look_at": [0, 0, 0] },
      "objects": [{
        "type": "csg", "operation": "difference", "transform": { "translate": [0, 0, -1] },
        "children": [
          { "type": "csg", "operation": "intersection", "children": [
              { "type": "box", "min": [-1, -1, -1], "max": [1, 1, 1] },
              { "type": "sphere", "center": [0, 0, 0], "radius": 0.5, "inverse": true }
          ] },
          { "type": "box", "min": [-2, -2, 0], "max": [2, 2, 2],
            "material": { "color": [0, 1, 0] } }
        ]
      }]
    }"#;
    let built = load(text, Format::Json, "s.json", &MemoryResolver::new()).unwrap();
    // moved to z in [-2, 0] and cut at z = -1: the cut shows the hollow, whose far wall (the
    // sphere, turned inside out) is at z = -1.5
    let (t, c) = color_at(&built, Vec3::new(0.0, 0.0, 5.0), -Vec3::Z).unwrap();
    assert!((t - 6.5).abs() < 1e-4, "{t}");
    assert_eq!(c, [1.0, 1.0, 1.0]);
    let (t, c) = color_at(&built, Vec3::new(0.8, 0.0, 5.0), -Vec3::Z).unwrap();
    assert!((t - 6.0).abs() < 1e-4, "{t}");
    assert_eq!(c, [0.0, 1.0, 0.0]);
    // what it writes reads back, and writes the same
    let desc = parse(text, Format::Json, "s.json").unwrap();
    let written = serde_json::to_string(&desc).unwrap();
    assert!(written.contains(r#""inverse":true"#), "{written}");
    let again = parse(&written, Format::Json, "s.json").unwrap();
    assert_eq!(serde_json::to_string(&again).unwrap(), written);
}

#[test]
fn a_clip_only_child_cuts_a_hole_through_which_the_inside_shows() {
    let text = "version = 1\n[[objects]]\ntype = \"csg\"\noperation = \"intersection\"\n\
                [[objects.children]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1\n\
                [[objects.children]]\ntype = \"plane\"\nnormal = [0, 0, 1]\npoint = [0, 0, 0.5]\n\
                clip_only = true\nmaterial = { color = [0, 0, 1] }\n";
    let built = load(text, Format::Toml, "s.toml", &MemoryResolver::new()).unwrap();
    // through the cut at z = 0.5 onto the inside of the sphere's far half
    let (t, c) = color_at(&built, Vec3::new(0.0, 0.0, 5.0), -Vec3::Z).unwrap();
    assert!((t - 6.0).abs() < 1e-4, "{t}");
    assert_ne!(c, [0.0, 0.0, 1.0], "the clip's own surface is never drawn");
    // without clip_only the cut is a lid
    let lid = text.replace("clip_only = true\n", "");
    let built = load(&lid, Format::Toml, "s.toml", &MemoryResolver::new()).unwrap();
    let (t, c) = color_at(&built, Vec3::new(0.0, 0.0, 5.0), -Vec3::Z).unwrap();
    assert!((t - 4.5).abs() < 1e-4, "{t}");
    assert_eq!(c, [0.0, 0.0, 1.0]);
}

#[test]
fn shadow_rays_through_a_glass_merge_multiply_the_k_t_of_each_leaf_crossed() {
    let scene = |op: &str| {
        format!(
            "version = 1\n[[objects]]\ntype = \"csg\"\noperation = \"{op}\"\n\
             [[objects.children]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1\n\
             material = {{ transparency = 0.5 }}\n\
             [[objects.children]]\ntype = \"sphere\"\ncenter = [1, 0, 0]\nradius = 1\n\
             material = {{ transparency = 0.8 }}\n"
        )
    };
    let ray = Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X);
    let through = |op: &str| {
        let built = load(&scene(op), Format::Toml, "s.toml", &MemoryResolver::new()).unwrap();
        built.scene.transmittance(&ray, 20.0)
    };
    // a merge: into the first sphere and out of the second
    assert!((through("merge") - 0.5 * 0.8).abs() < 1e-6);
    // a union keeps the inner surfaces: both spheres' two crossings
    assert!((through("union") - 0.25 * 0.64).abs() < 1e-6);
    // the intersection: into the second, out of the first
    assert!((through("intersection") - 0.8 * 0.5).abs() < 1e-6);
}

#[test]
fn csg_problems_are_located_at_their_keys() {
    let base = |children: &str, op: &str| {
        format!("version = 1\n[[objects]]\ntype = \"csg\"\noperation = \"{op}\"\n{children}")
    };
    let sphere = "[[objects.children]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1\n";
    let disc = "[[objects.children]]\ntype = \"disc\"\ncenter = [0, 0, 0]\n\
                normal = [0, 1, 0]\nradius = 1\n";
    let problems = |text: &str| {
        let e = parse(text, Format::Toml, "s.toml").unwrap_err();
        e.problems.iter().map(|p| (p.path.clone(), p.line, p.message.clone())).collect::<Vec<_>>()
    };
    // a disc encloses no volume: at the child's `type`, on its line
    let found = problems(&base(&format!("{sphere}{disc}"), "difference"));
    assert_eq!(found.len(), 1, "{found:?}");
    assert_eq!(found[0].0, "objects[0].children[1].type");
    assert_eq!(found[0].1, Some(10));
    assert!(found[0].2.contains("closed solid") && found[0].2.contains("disc"), "{found:?}");
    // an unknown operation lists the valid ones
    let found = problems(&base(sphere, "xor"));
    assert_eq!(found[0].0, "objects[0].operation", "{found:?}");
    assert!(found[0].2.contains("merge") && found[0].2.contains("difference"), "{found:?}");
    // no children
    let found = problems(
        "version = 1\n[[objects]]\ntype = \"csg\"\noperation = \"merge\"\nchildren = []\n",
    );
    assert_eq!(found[0].0, "objects[0].children", "{found:?}");
    assert!(found[0].2.contains("at least one"), "{found:?}");
    // a problem deep inside a child keeps the child's path, in JSON too
    let json = r#"{"version": 1, "objects": [{"type": "csg", "operation": "merge", "children": [
        {"type": "sphere", "center": [0, 0, 0], "radius": 1},
        {"type": "csg", "operation": "union", "children": [
            {"type": "sphere", "center": [0, 0, 0], "radius": -1, "inverse": true}]}]}]}"#;
    let e = parse(json, Format::Json, "s.json").unwrap_err();
    assert_eq!(e.problems[0].path, "objects[0].children[1].children[0].radius", "{e}");
    assert_eq!(e.problems[0].line, Some(4), "{e}");
    // a misspelt key of a child, and an `inverse` that is not a boolean
    let json = r#"{"version": 1, "objects": [{"type": "csg", "operation": "merge", "children": [
        {"type": "sphere", "center": [0, 0, 0], "radus": 1, "inverse": 1}]}]}"#;
    let e = parse(json, Format::Json, "s.json").unwrap_err();
    let paths: Vec<&str> = e.problems.iter().map(|p| p.path.as_str()).collect();
    assert!(paths.contains(&"objects[0].children[0].radus"), "{e}");
    assert!(paths.contains(&"objects[0].children[0].inverse"), "{e}");
}

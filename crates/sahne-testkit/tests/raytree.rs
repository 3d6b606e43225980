//! The ray tree of a pixel adds up to that pixel's value in a 1-sample render.

use sahne_core::integrator::RayStats;
use sahne_core::raytree::{RayKind, RayNode};
use sahne_core::render::pixel_sample;
use sahne_testkit::{load_scene, render_built, repo_root};

fn check_sums(n: &RayNode) {
    assert_eq!(n.sum_of_parts(), n.color, "a {} ray at depth {}", n.kind.name(), n.depth);
    for c in &n.children {
        check_sums(c);
    }
}

fn kinds(n: &RayNode, out: &mut Vec<RayKind>) {
    out.push(n.kind);
    for c in &n.children {
        kinds(c, out);
    }
}

#[test]
fn ray_trees_add_up_to_the_pixels_of_a_one_sample_render() {
    let built = load_scene(&repo_root().join("scenes/paper.toml"), |d| {
        d.render.width = 160;
        d.render.height = 120;
        d.render.samples = 1;
    })
    .unwrap();
    let img = render_built(&built, 2);
    let mut seen = Vec::new();
    let mut blocked = false;
    for y in (0..120).step_by(3) {
        for x in (0..160).step_by(3) {
            let (ray, mut rng) = pixel_sample(&built.scene, &built.settings, x, y, 0);
            let (c, tree) = built.integrator.whitted().expect("a whitted scene").trace_tree(
                &built.scene,
                ray,
                &mut rng,
                &mut RayStats::default(),
            );
            assert_eq!(c, img.get(x, y), "pixel ({x}, {y})");
            assert_eq!(tree.color, img.get(x, y));
            check_sums(&tree);
            kinds(&tree, &mut seen);
            blocked |=
                tree.children.iter().any(|c| c.shadow.is_some_and(|s| s.transmittance == 0.0));
        }
    }
    // (a sphere shows no total internal reflection: a ray that entered by refraction leaves at
    // the angle it came in; the glass slab of the next test has it)
    for k in [RayKind::Primary, RayKind::Shadow, RayKind::Reflected, RayKind::Refracted] {
        assert!(seen.contains(&k), "no {} ray in the sampled pixels", k.name());
    }
    assert!(blocked, "some pixel lies in shadow");
    assert!(seen.iter().filter(|k| **k == RayKind::Primary).count() > 0);
}

#[test]
fn shadow_rays_through_glass_carry_its_transparency() {
    let built = load_scene(&repo_root().join("scenes/paper.toml"), |d| {
        d.render.width = 160;
        d.render.height = 120;
    })
    .unwrap();
    let mut found = false;
    for y in 60..120 {
        for x in 0..80 {
            let (ray, mut rng) = pixel_sample(&built.scene, &built.settings, x, y, 0);
            let (_, tree) = built.integrator.whitted().expect("a whitted scene").trace_tree(
                &built.scene,
                ray,
                &mut rng,
                &mut RayStats::default(),
            );
            for c in &tree.children {
                if let Some(s) = c.shadow {
                    // through the glass sphere (k_t 0.9): two crossings
                    if s.transmittance > 0.0 && s.transmittance < 1.0 {
                        assert!((s.transmittance - 0.81).abs() < 1e-6, "{}", s.transmittance);
                        assert_eq!(c.weight.r, s.transmittance);
                        found = true;
                    }
                }
            }
        }
    }
    assert!(found, "no shadow ray passed through the glass sphere");
}

#[test]
fn ray_tree_with_total_internal_reflection_adds_up() {
    // a camera inside a glass slab looking up past the critical angle, a lit red floor below
    let text = r#"
version = 1
[render]
width = 24
height = 24
max_depth = 6
background = [0, 0, 1]
[camera]
position = [0, 0, 0]
look_at = [0.87, 0.5, 0]
up = [0, 0, 1]
fov = 20
[[objects]]
type = "box"
min = [-100, -1, -100]
max = [100, 1, 100]
material = { color = [1, 1, 1], ambient = 0, diffuse = 0, reflection = 0.1, transparency = 0.9, ior = 1.5 }
[[objects]]
type = "plane"
point = [0, -0.5, 0]
normal = [0, 1, 0]
material = { color = [1, 0, 0], ambient = 0.2, diffuse = 0.8 }
[[lights]]
type = "point"
position = [0, 0.5, 0]
"#;
    let built = sahne_testkit::load_text(text, sahne_scene::Format::Toml, &repo_root()).unwrap();
    let img = render_built(&built, 1);
    let mut tir = 0;
    for y in 0..24 {
        for x in 0..24 {
            let (ray, mut rng) = pixel_sample(&built.scene, &built.settings, x, y, 0);
            let (c, tree) = built.integrator.whitted().expect("a whitted scene").trace_tree(
                &built.scene,
                ray,
                &mut rng,
                &mut RayStats::default(),
            );
            assert_eq!(c, img.get(x, y));
            check_sums(&tree);
            let mut k = Vec::new();
            kinds(&tree, &mut k);
            tir += k.iter().filter(|k| **k == RayKind::TotalInternalReflection).count();
        }
    }
    assert!(tir > 0, "the slab reflects totally");
}

#[test]
fn a_ray_trees_colour_is_its_pixel_in_a_gamma_space_scene_too() {
    // POV-Ray's assumed_gamma 2.2: the pixel is the tree's colour taken to linear
    let built = load_scene(&repo_root().join("scenes/paper.toml"), |d| {
        d.render.width = 80;
        d.render.height = 60;
        d.render.samples = 1;
        d.render.assumed_gamma = 2.2;
    })
    .unwrap();
    let img = render_built(&built, 2);
    let mut differs = 0;
    for y in (0..60).step_by(4) {
        for x in (0..80).step_by(4) {
            let (ray, mut rng) = pixel_sample(&built.scene, &built.settings, x, y, 0);
            let whitted = built.integrator.whitted().expect("a whitted scene");
            let (c, tree) =
                whitted.trace_tree(&built.scene, ray, &mut rng, &mut RayStats::default());
            assert_eq!(c, img.get(x, y), "pixel ({x}, {y})");
            differs += (tree.color != c) as u32;
        }
    }
    assert!(differs > 0, "the tree keeps the scene's colour space");
}

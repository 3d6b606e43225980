//! Known answers of the format's shading formula at chosen pixels.

use sahne_core::integrator::RayStats;
use sahne_core::math::Rgb;
use sahne_core::raytree::RayKind;
use sahne_core::render::pixel_sample;
use sahne_scene::Format;
use sahne_testkit::{load_text, render_built, repo_root};

fn scene(text: &str) -> sahne_scene::Built {
    load_text(text, Format::Toml, &repo_root()).unwrap()
}

fn close(a: Rgb, b: Rgb, tol: f32) -> bool {
    (a.r - b.r).abs() <= tol && (a.g - b.g).abs() <= tol && (a.b - b.b).abs() <= tol
}

const PLANE_UNDER_LIGHT: &str = r#"
version = 1
[render]
width = 33
height = 33
ambient = [0.5, 0.5, 0.5]
[camera]
position = [0, 4, 0]
look_at = [0, 0, 0]
up = [0, 0, -1]
fov = 90
[materials.m]
color = [0.8, 0.4, 0.2]
ambient = 0.1
diffuse = 0.6
[[objects]]
type = "plane"
normal = [0, 1, 0]
material = "m"
[[lights]]
type = "point"
position = [0, 2, 0]
intensity = 3
falloff = "inverse_square"
"#;

#[test]
fn diffuse_plane_under_point_light_follows_cosine_and_inverse_square() {
    let built = scene(PLANE_UNDER_LIGHT);
    let img = render_built(&built, 1);
    let c = Rgb::new(0.8, 0.4, 0.2);
    // the centre pixel looks straight down at the origin: N.L = 1, d = 2
    let expected = c * 0.1 * 0.5 + c * (0.6 * 1.0) * (3.0 / 4.0);
    assert!(close(img.get(16, 16), expected, 1e-5), "{:?} vs {expected:?}", img.get(16, 16));
    // pixel (32, 16): the centre of the last column, at x = 4 * tan(45 deg) * 32/33
    let x = 4.0 * 32.0 / 33.0;
    let d2 = x * x + 4.0f32;
    let cos = 2.0 / d2.sqrt();
    let expected = c * 0.05 + c * (0.6 * cos) * (3.0 / d2);
    assert!(close(img.get(32, 16), expected, 1e-4), "{:?} vs {expected:?}", img.get(32, 16));
}

#[test]
fn mirror_shows_the_background_times_kr() {
    let built = scene(
        r#"
version = 1
[render]
width = 9
height = 9
background = [0.2, 0.4, 0.8]
[camera]
position = [0, 0, 5]
look_at = [0, 0, 0]
fov = 10
[[objects]]
type = "plane"
normal = [0, 0.2, 1]
material = { color = [1, 1, 1], ambient = 0, diffuse = 0, reflection = 0.75 }
"#,
    );
    let img = render_built(&built, 1);
    let expected = Rgb::new(0.2, 0.4, 0.8) * 0.75;
    assert!(close(img.get(4, 4), expected, 1e-6), "{:?}", img.get(4, 4));
}

/// A camera inside a glass box looks up at its top face at `angle` degrees from the normal; a
/// red floor (lit by ambient light only) lies inside the box below the camera.
fn glass_box(angle: f32) -> sahne_scene::Built {
    let t = angle.to_radians();
    let look = [t.sin(), t.cos(), 0.0];
    scene(&format!(
        r#"
version = 1
[render]
width = 1
height = 1
max_depth = 5
background = [0, 0, 1]
[camera]
position = [0, 0, 0]
look_at = [{}, {}, {}]
up = [0, 0, 1]
fov = 1
[[objects]]
type = "box"
min = [-100, -1, -100]
max = [100, 1, 100]
material = {{ color = [1, 1, 1], ambient = 0, diffuse = 0, transparency = 1, ior = 1.5 }}
[[objects]]
type = "plane"
point = [0, -0.5, 0]
normal = [0, 1, 0]
material = {{ color = [1, 0, 0], ambient = 1, diffuse = 0 }}
"#,
        look[0], look[1], look[2]
    ))
}

#[test]
fn glass_refracts_below_the_critical_angle_and_reflects_totally_above_it() {
    // critical angle of glass (ior 1.5) to air: asin(1/1.5) = 41.8 degrees
    let out = glass_box(30.0);
    assert!(
        close(render_built(&out, 1).get(0, 0), Rgb::new(0.0, 0.0, 1.0), 1e-6),
        "escapes to the background"
    );
    let tir = glass_box(60.0);
    assert!(
        close(render_built(&tir, 1).get(0, 0), Rgb::new(1.0, 0.0, 0.0), 1e-6),
        "reflected down onto the red floor"
    );
    let (ray, mut rng) = pixel_sample(&tir.scene, &tir.settings, 0, 0, 0);
    let (_, tree) = tir.integrator.whitted().expect("a whitted scene").trace_tree(
        &tir.scene,
        ray,
        &mut rng,
        &mut RayStats::default(),
    );
    assert_eq!(tree.children[0].kind, RayKind::TotalInternalReflection);
    assert!(tree.hit.unwrap().inside);
}

#[test]
fn shadow_ray_through_a_glass_sphere_is_multiplied_by_kt_twice() {
    let text = PLANE_UNDER_LIGHT.replace("ambient = 0.1", "ambient = 0").replace("falloff = \"inverse_square\"", "")
        + "[[objects]]\ntype = \"sphere\"\ncenter = [0, 1, 0]\nradius = 0.5\nmaterial = { color = [1, 1, 1], ambient = 0, diffuse = 0, transparency = 0.5, ior = 1 }\n";
    let built = scene(&text);
    let img = render_built(&built, 1);
    let lit = Rgb::new(0.8, 0.4, 0.2) * 0.6 * 3.0;
    // pixel (16, 16) sees the sphere: the camera ray passes through it (kt 0.5 at each of its two
    // surfaces, ior 1) to the plane in its shadow, which the shadow ray reaches through the same
    // two surfaces: 0.5 * 0.5 for the camera ray, 0.5 * 0.5 for the shadow term
    let expected = lit * 0.25 * 0.25;
    assert!(close(img.get(16, 16), expected, 1e-4), "{:?} vs {expected:?}", img.get(16, 16));
}

#[test]
fn depth_limit_cuts_the_ray_tree() {
    let path = repo_root().join("scenes/paper.toml");
    for max_depth in [1, 2, 4] {
        let built = sahne_testkit::load_scene(&path, |d| {
            d.render.width = 80;
            d.render.height = 60;
            d.render.max_depth = max_depth;
        })
        .unwrap();
        // the centre of the glass sphere
        let (ray, mut rng) = pixel_sample(&built.scene, &built.settings, 30, 36, 0);
        let (_, tree) = built.integrator.whitted().expect("a whitted scene").trace_tree(
            &built.scene,
            ray,
            &mut rng,
            &mut RayStats::default(),
        );
        assert_eq!(tree.max_depth(), max_depth, "max_depth {max_depth}");
    }
}

/// A mirror sphere in front of a constant environment, under the Whitted integrator.
fn mirror_in_environment(visible: bool) -> sahne_scene::Built {
    scene(&format!(
        r#"
version = 1
[render]
width = 9
height = 9
background = [0, 0, 0]
[camera]
position = [0, 0, 5]
look_at = [0, 0, 0]
fov = 40
[environment]
color = [0.2, 0.4, 0.8]
visible = {visible}
[[objects]]
type = "sphere"
center = [0, 0, 0]
radius = 1
material = {{ color = [1, 1, 1], ambient = 0, diffuse = 0, reflection = 1 }}
"#
    ))
}

#[test]
fn whitted_rays_that_escape_see_the_environment_where_the_scene_has_one() {
    let sky = Rgb::new(0.2, 0.4, 0.8);
    for visible in [true, false] {
        let built = mirror_in_environment(visible);
        let img = render_built(&built, 1);
        // the mirror's centre reflects the environment behind the camera, always
        assert!(close(img.get(4, 4), sky, 1e-5), "mirror: {:?}", img.get(4, 4));
        // a corner sees past the sphere: the environment where it is visible, else the background
        let corner = if visible { sky } else { Rgb::BLACK };
        assert!(close(img.get(0, 0), corner, 1e-5), "visible {visible}: {:?}", img.get(0, 0));
    }
}

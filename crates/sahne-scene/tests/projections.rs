//! `camera.projection`: the wide projections read from TOML and JSON alike, built into the
//! camera they name, and refused with located errors when their angles make no camera.

use glam::{Vec2, Vec3};
use sahne_io::MemoryResolver;
use sahne_scene::{load, Built, Format, SceneError};

fn toml(projection: &str) -> Result<Built, SceneError> {
    let text = format!(
        "version = 1\n[render]\nwidth = 64\nheight = 48\n[camera]\nposition = [0, 0, 0]\n\
         look_at = [0, 0, -1]\nprojection = {projection}\n"
    );
    load(&text, Format::Toml, "p.toml", &MemoryResolver::new())
}

fn left_edge(b: &Built) -> Vec3 {
    b.scene.camera().generate_ray(Vec2::new(0.0, 24.0), Vec2::ZERO).dir
}

#[test]
fn a_panoramic_camera_looks_a_quarter_turn_left_at_its_left_edge() {
    let b = toml("{ type = \"panoramic\" }").unwrap();
    assert!((left_edge(&b) - -Vec3::X).length() < 1e-5, "{}", left_edge(&b));
    // the same from JSON
    let text = r#"{"version": 1, "render": {"width": 64, "height": 48},
        "camera": {"look_at": [0, 0, -1], "projection": {"type": "panoramic"}}}"#;
    let j = load(text, Format::Json, "p.json", &MemoryResolver::new()).unwrap();
    assert_eq!(left_edge(&j), left_edge(&b));
}

#[test]
fn a_spherical_camera_of_the_default_angles_looks_behind_at_its_edges() {
    let b = toml("{ type = \"spherical\" }").unwrap();
    assert!((left_edge(&b) - Vec3::Z).length() < 1e-5, "{}", left_edge(&b));
    // a fisheye of 180 degrees sees the horizon at the top of its circle and nothing beyond
    let f = toml("{ type = \"fisheye\", angle = 180 }").unwrap();
    let top = f.scene.camera().generate_ray(Vec2::new(32.0, 0.0), Vec2::ZERO).dir;
    assert!(top.z.abs() < 1e-5 && top.y > 0.999, "{top}");
    assert!(!f.scene.camera().sees(Vec2::new(0.5, 0.5)));
}

#[test]
fn bad_projections_are_located_errors() {
    let e = toml("{ type = \"fisheye\", angle = 400 }").unwrap_err();
    let p = &e.problems[0];
    assert_eq!(p.path.to_string(), "camera.projection.angle", "{p:?}");
    assert!(p.message.contains("(0, 360]"), "{}", p.message);
    assert_eq!(p.line, Some(8));
    let e = toml("{ type = \"cylinder\", length = 0 }").unwrap_err();
    assert_eq!(e.problems[0].path.to_string(), "camera.projection.length");
    let e = toml("{ type = \"pinhole\" }").unwrap_err();
    assert!(e.problems[0].message.contains("fisheye"), "{}", e.problems[0].message);
}

//! The `cylinder`, `cone` and `torus` objects: read from TOML and JSON alike, refused with
//! located errors when their values make no solid, and built where they are said to be.

use glam::Vec3;
use sahne_core::geometry::Ray;
use sahne_core::shape::Shape;
mod one_object;

use one_object::*;

#[test]
fn each_solid_reads_the_same_from_toml_and_json_and_is_hit_where_it_stands() {
    let cases = [
        (
            "type = \"cylinder\"\nbase = [0, -1, 0]\ncap = [0, 1, 0]\nradius = 1.5",
            r#"{"type": "cylinder", "base": [0, -1, 0], "cap": [0, 1, 0], "radius": 1.5}"#,
            10.0 - 1.5,
        ),
        (
            "type = \"cone\"\nbase = [0, 0, -1]\nbase_radius = 2\ncap = [0, 0, 1]\ncap_radius = 0\nopen = true",
            r#"{"type": "cone", "base": [0, 0, -1], "base_radius": 2, "cap": [0, 0, 1], "cap_radius": 0, "open": true}"#,
            // the apex, seen down the axis
            10.0 - 1.0,
        ),
        (
            // a torus turned to face the camera: the centre pixel looks through its hole
            "type = \"torus\"\nmajor_radius = 2\nminor_radius = 0.5\ncenter = [0, 0, 0]\ntransform = { rotate = [90, 0, 0] }",
            r#"{"type": "torus", "major_radius": 2, "minor_radius": 0.5, "transform": {"rotate": [90, 0, 0]}}"#,
            f32::NAN,
        ),
        (
            // the same torus moved aside by its major radius: the centre pixel meets the tube
            "type = \"torus\"\nmajor_radius = 2\nminor_radius = 0.5\ncenter = [2, 0, 0]\ntransform = { rotate = [90, 0, 0] }",
            r#"{"type": "torus", "major_radius": 2, "minor_radius": 0.5, "center": [2, 0, 0], "transform": {"rotate": [90, 0, 0]}}"#,
            f32::NAN,
        ),
    ];
    let mut through_hole = true;
    for (toml, json, want) in cases {
        let a = load_toml(toml).unwrap_or_else(|e| panic!("{toml}: {e:?}"));
        let b = load_json(json).unwrap_or_else(|e| panic!("{json}: {e:?}"));
        assert_eq!(a.scene.primitive(0), b.scene.primitive(0), "{toml}");
        let hit = centre_hit(&a);
        if want.is_nan() {
            // the two tori: first through the hole (nothing), then the tube, whose centre
            // circle passes through the origin: its near side is minor_radius in front of it
            if through_hole {
                assert_eq!(hit, None);
                through_hole = false;
            } else {
                let t = hit.expect("the tube is hit");
                assert!((t - (10.0 - 0.5)).abs() < 1e-3, "{t}");
            }
        } else {
            let t = hit.expect("the centre pixel hits the solid");
            assert!((t - want).abs() < 1e-3, "{toml}: {t} != {want}");
        }
    }
}

#[test]
fn a_cylinder_under_a_similarity_stays_a_cone_shape_and_a_squashed_torus_is_wrapped() {
    let cyl = load_toml(
        "type = \"cylinder\"\nbase = [0, 0, 0]\ncap = [0, 1, 0]\nradius = 1\ntransform = { scale = 2, rotate = [0, 0, 90] }",
    )
    .unwrap();
    let Shape::Cone(c) = &cyl.scene.primitive(0).shape else {
        panic!("{:?}", cyl.scene.primitive(0))
    };
    assert!((c.cap - Vec3::new(-2.0, 0.0, 0.0)).length() < 1e-5 && c.base_radius == 2.0);
    let tor = load_toml(
        "type = \"torus\"\nmajor_radius = 2\nminor_radius = 1\ntransform = { scale = [1, 0.5, 1] }",
    )
    .unwrap();
    assert!(matches!(tor.scene.primitive(0).shape, Shape::Transformed(_)));
    // a torus scaled uniformly and turned about y keeps its own parameters
    let tor = load_toml(
        "type = \"torus\"\nmajor_radius = 2\nminor_radius = 1\ntransform = { scale = 3, rotate = [0, 40, 0], translate = [1, 0, 0] }",
    )
    .unwrap();
    let Shape::Torus(t) = &tor.scene.primitive(0).shape else {
        panic!("{:?}", tor.scene.primitive(0))
    };
    assert_eq!((t.major_radius, t.minor_radius, t.center), (6.0, 3.0, Vec3::X));
    // a ray down -y at x = 1 + 6 (over the tube's centre circle) meets the tube's top
    let r = Ray::new(Vec3::new(7.0, 10.0, 0.0), -Vec3::Y);
    assert!((tor.scene.intersect(&r, f32::INFINITY).unwrap().t - 7.0).abs() < 1e-4);
}

#[test]
fn bad_values_are_refused_where_they_are() {
    let cases = [
        (
            "type = \"cylinder\"\nbase = [0, 0, 0]\ncap = [0, 1, 0]\nradius = 0",
            "objects[0].radius",
            "positive",
        ),
        (
            "type = \"cylinder\"\nbase = [1, 2, 3]\ncap = [1, 2, 3]\nradius = 1",
            "objects[0].cap",
            "differ from base",
        ),
        (
            "type = \"cone\"\nbase = [0, 0, 0]\nbase_radius = -1\ncap = [0, 1, 0]\ncap_radius = 1",
            "objects[0].base_radius",
            "negative",
        ),
        (
            "type = \"cone\"\nbase = [0, 0, 0]\nbase_radius = 0\ncap = [0, 1, 0]\ncap_radius = 0",
            "objects[0].cap_radius",
            "both be 0",
        ),
        (
            "type = \"torus\"\nmajor_radius = 1\nminor_radius = 1",
            "objects[0].minor_radius",
            "less than major_radius",
        ),
        (
            "type = \"torus\"\nmajor_radius = 1\nminor_radius = -0.5",
            "objects[0].minor_radius",
            "positive",
        ),
    ];
    for (object, path, words) in cases {
        let (p, msg, line) = problem(load_toml(object));
        assert_eq!(p, path, "{object}");
        assert!(msg.contains(words), "{object}: {msg}");
        // located: the key's line in the document
        let key = path.rsplit('.').next().unwrap();
        let want =
            toml_scene(object).lines().position(|l| l.starts_with(key)).map(|i| i as u32 + 1);
        assert_eq!(line, want, "{object}: {msg}");
    }
    // JSON too, and an unknown key is named
    let (p, msg, _) =
        problem(load_json(r#"{"type": "torus", "major_radius": 1, "minor_radius": 2}"#));
    assert_eq!(p, "objects[0].minor_radius", "{msg}");
    let (_, msg, _) = problem(load_toml(
        "type = \"cylinder\"\nbase = [0, 0, 0]\ncap = [0, 1, 0]\nradius = 1\nopened = true",
    ));
    assert!(msg.contains("opened"), "{msg}");
}

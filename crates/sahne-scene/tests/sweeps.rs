//! The `sor`, `lathe` and `prism` objects: read from TOML and JSON alike, refused with located
//! errors when their points make no solid, built where they are said to be, and taken as
//! closed solids by `csg`.

use sahne_core::shape::Shape;
mod one_object;

use one_object::*;

#[test]
fn each_sweep_reads_the_same_from_toml_and_json_and_is_hit_where_it_stands() {
    let cases = [
        (
            // a straight sor: the frustum r = 1 + y / 2 over y in [0, 1], turned to face the
            // camera by +90 degrees about x (its top, radius 1.5, towards +z)
            "type = \"sor\"\npoints = [[0.5, -1], [1, 0], [1.5, 1], [2, 2]]\ntransform = { rotate = [90, 0, 0] }",
            r#"{"type": "sor", "points": [[0.5, -1], [1, 0], [1.5, 1], [2, 2]], "transform": {"rotate": [90, 0, 0]}}"#,
            10.0 - 1.0,
        ),
        (
            // a lathe of a rectangle: the cylinder r = 1 over y in [-1, 1], seen from the side
            "type = \"lathe\"\npoints = [[0, -1], [1, -1], [1, 1], [0, 1]]",
            r#"{"type": "lathe", "points": [[0, -1], [1, -1], [1, 1], [0, 1]]}"#,
            10.0 - 1.0,
        ),
        (
            // a Bezier lathe: a bulge from (1, -1) to (1, 1) reaching r = 1 + 0.75 at y = 0
            "type = \"lathe\"\nspline = \"bezier\"\npoints = [[1, -1], [2, -1], [2, 1], [1, 1]]",
            r#"{"type": "lathe", "spline": "bezier", "points": [[1, -1], [2, -1], [2, 1], [1, 1]]}"#,
            10.0 - 1.75,
        ),
        (
            // a square prism from y = -1 to 1, its outline |x|, |z| <= 0.5
            "type = \"prism\"\nbottom = -1\ntop = 1\npoints = [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5], [-0.5, -0.5]]",
            r#"{"type": "prism", "bottom": -1, "top": 1, "points": [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5], [-0.5, -0.5]]}"#,
            10.0 - 0.5,
        ),
        (
            // a conic prism of the square from y = 1 to 2 turned by -90 degrees about x: its top
            // face (|x|, |z| <= 1 at y = 2) looks at the camera from z = 2
            "type = \"prism\"\nsweep = \"conic\"\nbottom = 1\ntop = 2\npoints = [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5], [-0.5, -0.5]]\ntransform = { rotate = [90, 0, 0] }",
            r#"{"type": "prism", "sweep": "conic", "bottom": 1, "top": 2, "points": [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5], [-0.5, -0.5]], "transform": {"rotate": [90, 0, 0]}}"#,
            10.0 - 2.0,
        ),
    ];
    for (toml, json, want) in cases {
        let a = load_toml(toml).unwrap_or_else(|e| panic!("{toml}: {e:?}"));
        let b = load_json(json).unwrap_or_else(|e| panic!("{json}: {e:?}"));
        assert_eq!(a.scene.primitive(0), b.scene.primitive(0), "{toml}");
        let t = hit_at(&a, 20.5, 15.5).expect("the centre pixel hits the solid");
        assert!((t - want).abs() < 1e-3, "{toml}: {t} != {want}");
        // and the corner pixel passes by
        assert_eq!(hit_at(&a, 0.5, 0.5), None, "{toml}");
    }
}

#[test]
fn sweeps_are_refused_with_the_point_or_key_at_fault() {
    let cases = [
        ("type = \"sor\"\npoints = [[1, 0], [1, 1], [1, 2]]", "objects[0].points", "at least 4"),
        (
            "type = \"sor\"\npoints = [[1, 0], [1, 1], [1, 0.5], [1, 2]]",
            "objects[0].points[2]",
            "increase strictly",
        ),
        (
            "type = \"lathe\"\nspline = \"bezier\"\npoints = [[1, 0], [1, 1], [1, 2], [1, 3], [1, 4]]",
            "objects[0].points",
            "multiple of 4",
        ),
        ("type = \"lathe\"\npoints = [[1, 0], [-1, 1]]", "objects[0].points[1]", ">= 0"),
        (
            "type = \"prism\"\nbottom = 1\ntop = 1\npoints = [[0, 0], [1, 0], [0, 1]]",
            "objects[0].top",
            "differ",
        ),
        (
            "type = \"prism\"\nsweep = \"conic\"\nbottom = -1\ntop = 1\npoints = [[0, 0], [1, 0], [0, 1]]",
            "objects[0].top",
            "one side of 0",
        ),
        ("type = \"prism\"\nbottom = 0\ntop = 1\npoints = [[0, 0], [1, 0]]", "objects[0].points", "at least 3"),
    ];
    for (object, path, words) in cases {
        let (p, msg, line) = problem(load_toml(object));
        assert_eq!(p, path, "{object}");
        assert!(msg.contains(words), "{object}: {msg}");
        let key = path.rsplit('.').next().unwrap().split('[').next().unwrap();
        let want =
            toml_scene(object).lines().position(|l| l.starts_with(key)).map(|i| i as u32 + 1);
        assert_eq!(line, want, "{object}: {msg}");
    }
    let (p, _, _) =
        problem(load_json(r#"{"type": "sor", "points": [[1, 0], [1, 1], [1, 1], [1, 2]]}"#));
    assert_eq!(p, "objects[0].points[2]");
    let (_, msg, _) =
        problem(load_toml("type = \"lathe\"\npoints = [[0, 0], [1, 1]]\nsplines = \"cubic\""));
    assert!(msg.contains("splines"), "{msg}");
}

#[test]
fn a_lathe_in_a_csg_difference_is_cut_and_an_open_sor_is_refused_there() {
    // the cylinder lathe minus the box over z > 0: the centre ray (down -z) would meet the
    // lathe's front at z = 1; the box takes that half away, so it meets the cut face z = 0
    let csg = r#"type = "csg"
operation = "difference"
children = [
  { type = "lathe", points = [[0, -1], [1, -1], [1, 1], [0, 1]] },
  { type = "box", min = [-2, -2, 0], max = [2, 2, 2] },
]"#;
    let b = load_toml(csg).unwrap_or_else(|e| panic!("{e:?}"));
    assert!(matches!(b.scene.primitive(0).shape, Shape::Csg(_)));
    let t = hit_at(&b, 20.5, 15.5).expect("the cut face");
    assert!((t - 10.0).abs() < 1e-3, "{t}");
    let open = r#"type = "csg"
operation = "union"
children = [{ type = "sor", points = [[1, 0], [1, 1], [1, 2], [1, 3]], open = true }]"#;
    let (p, msg, _) = problem(load_toml(open));
    assert_eq!(p, "objects[0].children[0].open");
    assert!(msg.contains("encloses no volume"), "{msg}");
}

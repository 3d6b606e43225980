//! The `poly`, `superellipsoid` and `blob` objects: read from TOML and JSON alike, refused with
//! located errors when their values make no solid, and built where they are said to be.

use sahne_core::shape::Shape;
mod one_object;

use one_object::*;

#[test]
fn each_implicit_solid_reads_the_same_from_toml_and_json_and_is_hit_where_it_stands() {
    let cases = [
        (
            // x^2 + y^2 + z^2 - 4: a sphere of radius 2
            "type = \"poly\"\norder = 2\ncoefficients = [1, 0, 0, 0, 1, 0, 0, 1, 0, -4]",
            r#"{"type": "poly", "order": 2, "coefficients": [1, 0, 0, 0, 1, 0, 0, 1, 0, -4]}"#,
            10.0 - 2.0,
        ),
        (
            // a near-cube of side 3: its face at z = 1.5 (the centre of the face is on it)
            "type = \"superellipsoid\"\nexponents = [0.2, 0.2]\ntransform = { scale = 1.5 }",
            r#"{"type": "superellipsoid", "exponents": [0.2, 0.2], "transform": {"scale": 1.5}}"#,
            10.0 - 1.5,
        ),
        (
            // one component of radius 2, strength 1, threshold 0.5625: radius 2 sqrt(1 - 0.75)
            "type = \"blob\"\nthreshold = 0.5625\ncomponents = [{ center = [0, 0, 0], radius = 2 }, { base = [5, 0, 0], cap = [6, 0, 0], radius = 1, strength = -1 }]",
            r#"{"type": "blob", "threshold": 0.5625, "components": [{"center": [0, 0, 0], "radius": 2}, {"base": [5, 0, 0], "cap": [6, 0, 0], "radius": 1, "strength": -1}]}"#,
            10.0 - 1.0,
        ),
    ];
    for (toml, json, want) in cases {
        let a = load_toml(toml).unwrap_or_else(|e| panic!("{toml}: {e:?}"));
        let b = load_json(json).unwrap_or_else(|e| panic!("{json}: {e:?}"));
        assert_eq!(a.scene.primitive(0), b.scene.primitive(0), "{toml}");
        let t = centre_hit(&a).expect("the centre pixel hits the solid");
        assert!((t - want).abs() < 1e-3, "{toml}: {t} != {want}");
    }
    let poly = load_toml(cases[0].0).unwrap();
    assert!(matches!(poly.scene.primitive(0).shape, Shape::Poly(_)));
}

#[test]
fn an_unbounded_poly_is_a_csg_leaf() {
    // the slab |z| < 1 as the quadric z^2 - 1, cut by a sphere of radius 3: the centre ray
    // meets the slab's face at z = 1
    let obj = "type = \"csg\"\noperation = \"intersection\"\nchildren = [{ type = \"poly\", order = 2, coefficients = [0, 0, 0, 0, 0, 0, 0, 1, 0, -1] }, { type = \"sphere\", center = [0, 0, 0], radius = 3 }]";
    let b = load_toml(obj).unwrap();
    let t = centre_hit(&b).unwrap();
    assert!((t - 9.0).abs() < 1e-3, "{t}");
}

#[test]
fn bad_values_are_refused_where_they_are() {
    let cases = [
        (
            "type = \"poly\"\norder = 2\ncoefficients = [1, 0, 0]",
            "objects[0].coefficients",
            "10 numbers",
        ),
        ("type = \"poly\"\norder = 1\ncoefficients = [1, 0, 0, 0]", "objects[0].order", "2 to 15"),
        (
            "type = \"poly\"\norder = 2\ncoefficients = [0, 0, 0, 0, 0, 0, 0, 0, 0, 0]",
            "objects[0].coefficients",
            "all be 0",
        ),
        ("type = \"superellipsoid\"\nexponents = [0.5, 0]", "objects[0].exponents[1]", "positive"),
        (
            "type = \"blob\"\nthreshold = -1\ncomponents = [{ center = [0, 0, 0], radius = 1 }]",
            "objects[0].threshold",
            "positive",
        ),
        (
            "type = \"blob\"\ncomponents = [{ center = [0, 0, 0], radius = 0 }]",
            "objects[0].components[0].radius",
            "positive",
        ),
        (
            "type = \"blob\"\ncomponents = [{ center = [0, 0, 0], radius = 1, strength = -2 }]",
            "objects[0].components",
            "positive strength",
        ),
        (
            "type = \"blob\"\ncomponents = [{ base = [0, 0, 0], radius = 1 }]",
            "objects[0].components[0]",
            "either `center`",
        ),
    ];
    for (object, path, words) in cases {
        let (p, msg, line) = problem(load_toml(object));
        assert_eq!(p, path, "{object}: {msg}");
        assert!(msg.contains(words), "{object}: {msg}");
        // located: on the object's lines of the document
        let first = toml_scene(object).lines().position(|l| l.starts_with("type")).unwrap() as u32;
        assert!(line.is_some_and(|l| l > first), "{object}: {msg} at {line:?}");
    }
    let (p, msg, _) = problem(load_json(r#"{"type": "superellipsoid", "exponents": [1, -1]}"#));
    assert_eq!(p, "objects[0].exponents[1]", "{msg}");
    let (_, msg, _) = problem(load_toml("type = \"superellipsoid\"\nexponent = [1, 1]"));
    assert!(msg.contains("exponent"), "{msg}");
}

//! The slow path (a file that does not read as a scene at once) reports each problem at the
//! index of its own entry, even after entries that could not be read at all.

use sahne_scene::{parse, Format};

const SPHERE: &str = "[[objects]]\ntype = \"sphere\"\ncenter = [0, 0, -3]\nradius = 1\n";

#[test]
fn problems_after_an_unreadable_object_keep_their_own_index() {
    let mut text = String::from("version = 1\n");
    text += SPHERE;
    // objects[1] cannot be read (a string for a number): the slow path leaves it out
    text += &SPHERE.replace("radius = 1", "radius = \"big\"");
    text += SPHERE;
    // objects[3] reads, and fails validation
    text += &SPHERE.replace("radius = 1", "radius = -2");
    text += "[[lights]]\ntype = \"point\"\nposition = \"up\"\n";
    text +=
        "[[lights]]\ntype = \"point\"\nposition = [0, 1, 0]\nintensity = 1\ncolor = [1, -1, 1]\n";
    let e = parse(&text, Format::Toml, "s.toml").unwrap_err();
    let paths: Vec<&str> = e.problems.iter().map(|p| p.path.as_str()).collect();
    assert_eq!(
        paths,
        ["objects[1].radius", "objects[3].radius", "lights[0].position", "lights[1].color"],
        "{e}"
    );
}

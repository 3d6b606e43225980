//! Layered "whitted" materials, texture maps and lists in patterns, and see-through maps: read
//! from TOML and JSON into the core's materials, and every wrong value reported where it is.

mod one_object;

use one_object::{load_json, load_toml, problem};
use sahne_core::material::{Layering, Material};
use sahne_core::math::Rgb;
use sahne_core::texture::{Colors, Texture};

const LAYERED: &str = r#"type = "sphere"
center = [0, 0, 0]
radius = 1
[objects.material]
color = [1, 0.5, 0]
layering = "blended"
[[objects.material.layers]]
ambient = 0.5
transparency = 0.5
filter = 0.2
[objects.material.layers.color]
type = "pattern"
pattern = "gradient"
texture_map = [[0, [1, 0, 0]], [1, { type = "checker", even = [1, 1, 1], odd = [0, 0, 0] }]]
see_through = [[0, 0, 0], [1, 0.8, 0.5]]
"#;

/// The material of the scene's one object.
fn whitted(b: &sahne_scene::Built) -> &sahne_core::material::WhittedMaterial {
    assert!(matches!(b.scene.materials().last(), Some(Material::Whitted(_))));
    b.scene.whitted_material_of(0)
}

#[test]
fn layers_texture_maps_and_see_through_maps_reach_the_core() {
    let b = load_toml(LAYERED).unwrap();
    let w = whitted(&b);
    assert_eq!(w.layering, Layering::Blended);
    assert_eq!(w.layers.len(), 1);
    let top = &w.layers[0];
    assert_eq!((top.ambient, top.transparency, top.filter), (0.5, 0.5, 0.2));
    let Texture::Pattern(p) = &top.color else { panic!("{:?}", top.color) };
    let Colors::TextureMap(map) = &p.colors else { panic!("{:?}", p.colors) };
    assert_eq!(map[0], (0.0, Texture::Constant(Rgb::new(1.0, 0.0, 0.0))));
    assert!(matches!(map[1].1, Texture::Checker { .. }));
    let s = top.see_through.as_ref().expect("a see-through map");
    assert_eq!(s.map, vec![(0.0, 0.0, 0.0), (1.0, 0.8, 0.5)]);
    assert!(w.see_through.is_none());
}

#[test]
fn the_same_layers_read_from_json() {
    let json = r#"{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": {
        "color": [1, 0.5, 0], "layering": "blended", "layers": [{"ambient": 0.5,
        "transparency": 0.5, "filter": 0.2, "color": {"type": "pattern", "pattern": "gradient",
        "texture_map": [[0, [1, 0, 0]], [1, {"type": "checker", "even": [1, 1, 1],
        "odd": [0, 0, 0]}]], "see_through": [[0, 0, 0], [1, 0.8, 0.5]]}}]}}"#;
    let (a, b) = (load_json(json).unwrap(), load_toml(LAYERED).unwrap());
    assert_eq!(whitted(&a), whitted(&b));
}

#[test]
fn a_checker_of_textures_takes_two() {
    let object = "type = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1\n\
                  [objects.material.color]\ntype = \"pattern\"\npattern = \"checker\"\n\
                  textures = [[1, 1, 1], { type = \"pattern\", pattern = \"onion\" }]\n";
    let b = load_toml(object).unwrap();
    let Texture::Pattern(p) = &whitted(&b).color else { panic!() };
    assert!(matches!(&p.colors, Colors::TextureList(l) if l.len() == 2));
    let three = object.replace("{ type", "[0, 0, 0], { type");
    let (path, msg, _) = problem(load_toml(&three));
    assert_eq!(path, "objects[0].material.color.textures");
    assert_eq!(msg, "must hold 2 entries, found 3");
}

#[test]
fn wrong_layers_and_maps_are_located() {
    let cases = [
        (
            LAYERED.replace("ambient = 0.5\n", "ambient = 0.5\nmodel = \"pbr\"\n"),
            "objects[0].material.layers[0].model",
            "a layer is a \"whitted\" material",
        ),
        (
            LAYERED.replace("[1, 0.8, 0.5]]", "[1, 1.5, 0.5]]"),
            "objects[0].material.layers[0].color.see_through[1]",
            "transparency and filter must be in [0, 1], found [1.0, 1.5, 0.5]",
        ),
        (
            LAYERED.replace("[[0, 0, 0], [1,", "[[0.5, 0, 0], [0.2,"),
            "objects[0].material.layers[0].color.see_through[1]",
            "values must ascend within [0, 1], found 0.2",
        ),
        (
            LAYERED.replace("texture_map =", "map = [[0, [1, 1, 1]]]\ntexture_map ="),
            "objects[0].material.layers[0].color.texture_map",
            "takes the place of `map`: give one of them",
        ),
        (
            LAYERED.replace("[0, [1, 0, 0]]", "[0, { type = \"image\", file = \"a.png\" }]"),
            "objects[0].material.layers[0].color.texture_map[0][1]",
            "must be a colour, a checker or a pattern: images are not read here",
        ),
        (
            LAYERED.replace("[0, [1, 0, 0]]", "[0, [1, -1, 0]]"),
            "objects[0].material.layers[0].color.texture_map[0][1]",
            "colour components must be >= 0, found [1.0, -1.0, 0.0]",
        ),
        (
            LAYERED.replace("layering = \"blended\"", "layering = \"mixed\""),
            "objects[0].material.layering",
            "",
        ),
    ];
    for (scene, want_path, want_msg) in cases {
        let (path, msg, line) = problem(load_toml(&scene));
        assert_eq!(path, want_path, "{msg}");
        assert!(msg.starts_with(want_msg), "{msg}");
        assert!(line.is_some(), "{path}: {msg}");
    }
}

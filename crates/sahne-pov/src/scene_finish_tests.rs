//! POV-Ray's finish and interior terms become the material keys that draw them: variable
//! reflection, its colour, exponent and metallic, the finish's metallic, `conserve_energy`,
//! the interior's fade, and filtered shadows.

use sahne_scene::desc::{MaterialDesc, ObjectDesc};
use sahne_scene::values::{ColorDesc, MaterialRef};

use super::super::super::{convert, Converted};
use crate::{read_str, Options};

fn conv(text: &str) -> Converted {
    convert(&read_str(text, "s.pov", &Options::default()).unwrap()).unwrap()
}

/// The material of a sphere with `texture` (the text inside its block).
fn material(texture: &str) -> MaterialDesc {
    let c = conv(&format!("sphere {{ 0, 1 {texture} }}"));
    let ObjectDesc::Sphere(s) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    let Some(MaterialRef::Inline(m)) = &s.material else { panic!("{:?}", s.material) };
    (**m).clone()
}

fn finish(items: &str) -> MaterialDesc {
    material(&format!("finish {{ {items} }}"))
}

#[test]
fn a_reflection_block_with_min_and_max_varies_with_the_angle() {
    let m = finish("reflection { 0.1, 0.9 falloff 2 exponent 1.5 }");
    assert_eq!(m.reflection, 0.9);
    assert_eq!(m.reflection_min, Some(ColorDesc([0.1; 3])));
    assert_eq!((m.reflection_falloff, m.reflection_exponent), (Some(2.0), Some(1.5)));
    assert!(!m.reflection_fresnel);
}

#[test]
fn one_amount_is_the_same_at_every_angle_unless_fresnel_makes_min_zero() {
    let m = finish("reflection { 0.8 }");
    assert_eq!((m.reflection, &m.reflection_min), (0.8, &None));
    let m = finish("reflection { 0.8 fresnel on }");
    assert_eq!((m.reflection, m.reflection_min), (0.8, Some(ColorDesc([0.0; 3]))));
    assert!(m.reflection_fresnel);
    let m = finish("reflection { 0, 1 fresnel off }");
    assert!(!m.reflection_fresnel);
    assert_eq!(m.reflection_min, Some(ColorDesc([0.0; 3])));
}

#[test]
fn a_coloured_reflection_keeps_its_channels() {
    let m = finish("reflection { <0, 1, 0>, <0, 0, 1> fresnel }");
    assert_eq!((m.reflection, m.reflection_color), (1.0, Some(ColorDesc([0.0, 0.0, 1.0]))));
    assert_eq!(m.reflection_min, Some(ColorDesc([0.0, 1.0, 0.0])));
    let m = finish("reflection rgb <0.5, 0.25, 0>");
    assert_eq!((m.reflection, m.reflection_color), (1.0, Some(ColorDesc([0.5, 0.25, 0.0]))));
    // a grey is Sahne's number
    let m = finish("reflection rgb 0.4");
    assert_eq!((m.reflection, m.reflection_color), (0.4, None));
}

#[test]
fn the_metallics_of_finish_and_reflection_tint_their_own_parts_by_the_angle() {
    let m = finish("specular 0.5 metallic reflection 0.3");
    assert_eq!((m.highlight_metallic, m.reflection_metallic), (Some(1.0), None));
    assert!(m.metallic_fresnel);
    // Sahne's own metallic (both, the same at every angle) is left alone
    assert_eq!(m.metallic, sahne_scene::values::NumberDesc::Value(0.0));
    let m = finish("reflection { 0.2, 0.4 metallic 0.5 }");
    assert_eq!((m.highlight_metallic, m.reflection_metallic), (None, Some(0.5)));
    let m = finish("metallic 0.25");
    assert_eq!(m.highlight_metallic, Some(0.25));
    let plain = finish("specular 0.5");
    assert!(!plain.metallic_fresnel && plain.highlight_metallic.is_none());
}

#[test]
fn conserve_energy_and_the_old_reflection_exponent_are_read() {
    let m = finish("reflection 0.5 conserve_energy reflection_exponent 2");
    assert!(m.conserve_energy);
    assert_eq!(m.reflection_exponent, Some(2.0));
    assert!(!finish("conserve_energy off").conserve_energy);
}

#[test]
fn a_bad_reflection_falloff_is_refused_where_it_stands() {
    let r = read_str(
        "sphere { 0, 1 finish { reflection { 0, 1 falloff 0 } } }",
        "s.pov",
        &Options::default(),
    )
    .unwrap();
    let e = convert(&r).unwrap_err();
    assert!(e.to_string().contains("s.pov:1:42"), "{e}");
}

#[test]
fn an_interior_fade_becomes_the_fade_keys_with_povrays_defaults() {
    let m = material("interior { ior 1.3 fade_distance 2 fade_power 1001 fade_color <1, 0.5, 0> }");
    assert_eq!((m.ior, m.fade_distance, m.fade_power), (Some(1.3), Some(2.0), Some(1001.0)));
    assert_eq!(m.fade_color, Some(ColorDesc([1.0, 0.5, 0.0])));
    // POV-Ray's fade power is 0 and its colour black unless given
    let m = material("interior { fade_distance 3 }");
    assert_eq!((m.fade_power, m.fade_color), (Some(0.0), Some(ColorDesc([0.0; 3]))));
    // without a fade distance there is no fade
    let m = material("interior { fade_power 2 }");
    assert_eq!((m.fade_distance, m.fade_power), (None, None));
}

#[test]
fn caustics_and_dispersion_are_read_and_warned_about() {
    let c = conv("sphere { 0, 1 interior { ior 1.5 caustics 1 dispersion 1.1 } }");
    let w: Vec<String> = c.warnings.iter().map(|w| w.to_string()).collect();
    assert!(w.iter().any(|w| w.contains("`caustics`")), "{w:?}");
    assert!(w.iter().any(|w| w.contains("`dispersion`")), "{w:?}");
}

#[test]
fn a_material_block_gives_its_texture_and_interior() {
    let m = material(
        "material { texture { pigment { rgbf <1, 1, 1, 1> } finish { reflection 0.5 } } \
         interior { ior 1.33 } }",
    );
    assert_eq!((m.reflection, m.ior, m.transparency), (0.5, Some(1.33), 1.0));
}

#[test]
fn transparent_surfaces_tint_their_shadows_as_povray_does() {
    assert!(material("pigment { rgbf <1, 0, 0, 0.5> }").filter_shadows);
    assert!(material("pigment { rgbt <1, 0, 0, 0.5> }").filter_shadows);
    // opaque ones cast a full shadow: nothing to tint
    assert!(!material("pigment { rgb <1, 0, 0> }").filter_shadows);
}

//! POV-Ray's `cylinder`, `cone` and `torus` become Sahne's objects of the same names, mirrored
//! into Sahne's right-handed space, with their `open`, textures and transforms.

use sahne_scene::desc::ObjectDesc;
use sahne_scene::values::{ColorDesc, MaterialRef, TextureDesc};

use super::super::{convert, Converted};
use crate::{read_str, Options};

fn conv(text: &str) -> Converted {
    convert(&read_str(text, "s.pov", &Options::default()).unwrap()).unwrap()
}

#[test]
fn a_cylinder_keeps_its_end_points_mirrored_its_radius_and_open() {
    let c = conv("cylinder { <1, 2, 3>, <1, 5, 3>, 0.5 }\ncylinder { 0, x, 1 open pigment { rgb <1, 0, 0> } }");
    let ObjectDesc::Cylinder(a) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    assert_eq!((a.base, a.cap, a.radius, a.open), ([1.0, 2.0, -3.0], [1.0, 5.0, -3.0], 0.5, false));
    let ObjectDesc::Cylinder(b) = &c.desc.objects[1] else { panic!("{:?}", c.desc.objects) };
    assert!(b.open);
    let Some(MaterialRef::Inline(m)) = &b.material else { panic!("{:?}", b.material) };
    assert_eq!(m.color, TextureDesc::Color(ColorDesc([1.0, 0.0, 0.0])));
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
}

#[test]
fn a_cone_keeps_both_radii_and_one_with_equal_radii_is_a_cylinder() {
    let c = conv("cone { <0, 0, 1>, 2, <0, 3, 1>, 0 open }\ncone { 0, 1, y, 1 }");
    let ObjectDesc::Cone(k) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    assert_eq!(k.base, [0.0, 0.0, -1.0]);
    assert_eq!((k.base_radius, k.cap, k.cap_radius, k.open), (2.0, [0.0, 3.0, -1.0], 0.0, true));
    assert!(matches!(&c.desc.objects[1], ObjectDesc::Cylinder(y) if y.radius == 1.0 && !y.open));
}

#[test]
fn a_torus_takes_its_radii_sturm_and_its_transform() {
    let c = conv("torus { 2, 0.5 sturm rotate x*90 translate <0, 0, 4> }");
    let ObjectDesc::Torus(t) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    assert_eq!((t.center, t.major_radius, t.minor_radius), ([0.0; 3], 2.0, 0.5));
    let srt = t.transform.as_ref().expect("the transform");
    // POV-Ray's translation along +z is Sahne's along -z
    assert_eq!(srt.translate, Some([0.0, 0.0, -4.0]));
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
}

#[test]
fn degenerate_solids_are_left_out_with_a_warning_and_bad_arguments_are_errors() {
    let c = conv("cylinder { y, y, 1 }\ncone { 0, 0, y, 0 }\ntorus { 1, 2 }\nsphere { 0, 1 }");
    let w: Vec<String> = c.warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(w.len(), 3, "{w:?}");
    assert!(w[0].starts_with("s.pov:1:1: warning: `cylinder` left out: its base and cap"), "{w:?}");
    assert!(w[1].starts_with("s.pov:2:1: warning: `cone` left out"), "{w:?}");
    assert!(w[2].starts_with("s.pov:3:1: warning: `torus` left out"), "{w:?}");
    assert_eq!(c.desc.objects.len(), 1);
    let read = read_str("torus { 1 }", "s.pov", &Options::default()).unwrap();
    let e = convert(&read).unwrap_err().to_string();
    assert_eq!(e, "s.pov:1:1: `torus` needs the minor radius");
}

#[test]
fn solids_inside_a_union_take_its_texture_and_transform() {
    let c =
        conv("union { cylinder { 0, y, 1 } torus { 1, 0.25 } translate x pigment { rgb 0.5 } }");
    assert_eq!(c.desc.objects.len(), 2);
    for o in &c.desc.objects {
        let common = o.common();
        assert_eq!(common.transform().and_then(|t| t.translate), Some([1.0, 0.0, 0.0]), "{o:?}");
        let Some(MaterialRef::Inline(m)) = common.material() else { panic!("{o:?}") };
        assert_eq!(m.color, TextureDesc::Color(ColorDesc([0.5; 3])));
    }
}

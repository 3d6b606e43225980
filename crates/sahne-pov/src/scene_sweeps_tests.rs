//! POV-Ray's `sor`, `lathe` and `prism` become Sahne's objects of the same names, with their
//! spline and sweep keywords, points, `open`, and the z mirror into Sahne's space.

use sahne_scene::desc::{ObjectDesc, SplineDesc, SweepDesc};

use super::super::{convert, Converted};
use crate::{read_str, Options};

fn conv(text: &str) -> Converted {
    convert(&read_str(text, "s.pov", &Options::default()).unwrap()).unwrap()
}

#[test]
fn a_sor_keeps_its_points_and_open_and_ignores_sturm() {
    let c = conv("sor { 4, <0.5, -1> <1, 0>, <1.5, 1> <2, 2> open sturm translate y }");
    let ObjectDesc::Sor(s) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    assert_eq!(s.points, vec![[0.5, -1.0], [1.0, 0.0], [1.5, 1.0], [2.0, 2.0]]);
    assert!(s.open);
    assert_eq!(s.transform.as_ref().and_then(|t| t.translate), Some([0.0, 1.0, 0.0]));
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
}

#[test]
fn a_lathe_takes_its_spline_keyword() {
    let c = conv(
        "lathe { bezier_spline 4, <1, 0>, <2, 0>, <2, 1>, <1, 1> }\nlathe { 2, <1, 0>, <1, 1> }",
    );
    let ObjectDesc::Lathe(l) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    assert_eq!((l.spline, l.points.len()), (SplineDesc::Bezier, 4));
    let ObjectDesc::Lathe(l) = &c.desc.objects[1] else { panic!("{:?}", c.desc.objects) };
    assert_eq!((l.spline, l.points.clone()), (SplineDesc::Linear, vec![[1.0, 0.0], [1.0, 1.0]]));
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
}

#[test]
fn a_prism_takes_its_keywords_and_heights_and_its_outline_is_mirrored_in_z() {
    let c = conv(
        "prism { conic_sweep quadratic_spline 0.25, 1, 5, <0, 0>, <1, 0>, <1, 2>, <0, 2>, <0, 0> open }",
    );
    let ObjectDesc::Prism(p) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    assert_eq!(
        (p.spline, p.sweep, p.bottom, p.top, p.open),
        (SplineDesc::Quadratic, SweepDesc::Conic, 0.25, 1.0, true)
    );
    // POV-Ray's <x, z> = <1, 2> is at z = -2 in Sahne's right-handed space
    assert_eq!(p.points[2], [1.0, -2.0]);
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
}

#[test]
fn bad_sweeps_are_left_out_with_a_warning_and_bad_syntax_is_an_error() {
    let c = conv("sor { 4, <1, 0>, <1, 1>, <1, 0.5>, <1, 2> }\nprism { 1, 1, 3, <0, 0>, <1, 0>, <0, 1> }\nsphere { 0, 1 }");
    let w: Vec<String> = c.warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(w.len(), 2, "{w:?}");
    assert!(
        w[0].starts_with("s.pov:1:1: warning: `sor` left out: points[2]: the heights"),
        "{w:?}"
    );
    assert!(w[1].starts_with("s.pov:2:1: warning: `prism` left out: top: must differ"), "{w:?}");
    assert_eq!(c.desc.objects.len(), 1);
    let read = read_str("lathe { 3, <1, 0>, <1, 1> }", "s.pov", &Options::default()).unwrap();
    let e = convert(&read).unwrap_err().to_string();
    assert_eq!(e, "s.pov:1:1: `lathe` needs a point");
}

#[test]
fn an_open_sor_is_left_out_of_a_csg_and_a_lathe_is_an_operand() {
    let c = conv("difference { lathe { 3, <0, 0>, <1, 0>, <1, 1> } sor { 4, <1, 0>, <1, 1>, <1, 2>, <1, 3> open } }");
    let ObjectDesc::Csg(k) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    assert_eq!(k.children.len(), 1);
    assert!(matches!(k.children[0].object, ObjectDesc::Lathe(_)));
    assert!(
        c.warnings.iter().any(|w| w.message.contains("encloses no volume")),
        "{:?}",
        c.warnings
    );
}

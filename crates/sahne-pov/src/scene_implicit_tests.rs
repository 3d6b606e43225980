//! POV-Ray's `quadric`, `cubic`, `quartic`, `poly`, `superellipsoid`, `blob` and
//! `bicubic_patch` become Sahne's `poly`, `superellipsoid`, `blob` and smooth triangles,
//! mirrored into Sahne's right-handed space.

use sahne_scene::desc::ObjectDesc;

use super::super::{convert, Converted};
use super::implicit::patch_triangles;
use crate::{read_str, Options};

fn conv(text: &str) -> Converted {
    convert(&read_str(text, "s.pov", &Options::default()).unwrap()).unwrap()
}

#[test]
fn a_quadric_becomes_a_poly_of_order_two_in_the_polys_order_mirrored_in_z() {
    // A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J
    let c = conv("quadric { <1, 2, 3>, <4, 5, 6>, <7, 8, 9>, 10 sturm }");
    let ObjectDesc::Poly(p) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    assert_eq!(p.order, 2);
    // x^2, xy, xz, x, y^2, yz, y, z^2, z, 1; the terms odd in z change sign in the mirror
    assert_eq!(p.coefficients, vec![1.0, 4.0, -5.0, 7.0, 2.0, -6.0, 8.0, 3.0, -9.0, 10.0]);
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
}

#[test]
fn cubic_quartic_and_poly_keep_their_coefficients_and_a_wrong_count_is_an_error() {
    let twenty: Vec<String> = (1..=20).map(|i| i.to_string()).collect();
    let c =
        conv(&format!("cubic {{ <{}> }}\npoly {{ 2, <1,0,0,0,1,0,0,1,0,-1> }}", twenty.join(",")));
    let ObjectDesc::Poly(p) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    assert_eq!((p.order, p.coefficients.len()), (3, 20));
    // the first coefficient is x^3's, as given
    assert_eq!(p.coefficients[0], 1.0);
    let ObjectDesc::Poly(q) = &c.desc.objects[1] else { panic!("{:?}", c.desc.objects) };
    assert_eq!(q.coefficients, vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, -1.0]);
    let e = read_str("quartic { <1, 2, 3> }", "s.pov", &Options::default())
        .map_err(|e| e.to_string())
        .and_then(|r| convert(&r).map(|_| ()).map_err(|e| e.to_string()))
        .unwrap_err();
    assert!(e.contains("needs 35 coefficients, found 3"), "{e}");
}

#[test]
fn a_superellipsoid_keeps_its_exponents_and_transform() {
    let c = conv("superellipsoid { <0.5, 0.25> scale 2 translate x }");
    let ObjectDesc::Superellipsoid(s) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    assert_eq!(s.exponents, [0.5, 0.25]);
    let t = s.transform.as_ref().unwrap();
    assert_eq!(t.translate, Some([1.0, 0.0, 0.0]));
}

#[test]
fn a_blob_reads_every_form_of_component_mirrored() {
    let c = conv(
        "blob { threshold 0.6 component 1, 2, <1, 2, 3>\n\
         sphere { <0, 1, 2>, 1.5, strength -2 }\n\
         cylinder { <0, 0, 1>, <1, 0, 1>, 0.5, 3 translate y }\n\
         sphere { 0, 1, 1 pigment { rgb 1 } } hierarchy on sturm pigment { rgb <1, 0, 0> } }",
    );
    let ObjectDesc::Blob(b) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    assert_eq!(b.threshold, 0.6);
    let k = &b.components;
    assert_eq!(k.len(), 4);
    assert_eq!((k[0].center, k[0].radius, k[0].strength), (Some([1.0, 2.0, -3.0]), 2.0, 1.0));
    assert_eq!((k[1].center, k[1].radius, k[1].strength), (Some([0.0, 1.0, -2.0]), 1.5, -2.0));
    assert_eq!((k[2].base, k[2].cap), (Some([0.0, 1.0, -1.0]), Some([1.0, 1.0, -1.0])));
    assert_eq!((k[2].radius, k[2].strength, k[2].center), (0.5, 3.0, None));
    // the last component's own pigment is the one warning
    assert_eq!(c.warnings.len(), 1, "{:?}", c.warnings);
    assert!(c.warnings[0].message.contains("own texture"), "{:?}", c.warnings);
    let c = conv("blob { sphere { 0, 1, -1 } }");
    assert!(c.desc.objects.is_empty());
    assert!(c.warnings[0].message.contains("positive strength"), "{:?}", c.warnings);
}

#[test]
fn a_bicubic_patch_is_a_grid_of_smooth_triangles_through_its_corners() {
    let pts = "<0,0,2>,<1,0,0>,<2,0,0>,<3,0,-2>,<0,1,0>,<1,1,0>,<2,1,0>,<3,1,0>,\
               <0,2,0>,<1,2,0>,<2,2,0>,<3,2,0>,<0,3,2>,<1,3,0>,<2,3,0>,<3,3,-2>";
    let c = conv(&format!("bicubic_patch {{ type 1 flatness 0.1 u_steps 2 v_steps 3 {pts} }}"));
    // 2^2 by 2^3 cells of two triangles
    assert_eq!(c.desc.objects.len(), 2 * 4 * 8, "{:?}", c.warnings);
    let corners: Vec<[f64; 3]> = c
        .desc
        .objects
        .iter()
        .flat_map(|o| match o {
            ObjectDesc::Triangle(t) => {
                assert!(t.normals.is_some());
                t.vertices.to_vec()
            }
            other => panic!("{other:?}"),
        })
        .collect();
    // the patch passes through its four corner control points (z mirrored)
    for want in [[0.0, 0.0, -2.0], [3.0, 0.0, 2.0], [0.0, 3.0, -2.0], [3.0, 3.0, 2.0]] {
        assert!(corners.iter().any(|p| p == &want), "{want:?}");
    }
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    // a flat patch: every normal is the plane's
    let mut flat = [[0.0; 3]; 16];
    for (i, p) in flat.iter_mut().enumerate() {
        *p = [(i % 4) as f64, (i / 4) as f64, 0.0];
    }
    let tris = patch_triangles(&flat, 4, 4);
    assert_eq!(tris.len(), 32);
    for (_, n) in tris {
        for n in n.unwrap() {
            assert!((n[2] - 1.0).abs() < 1e-12, "{n:?}");
        }
    }
}

#[test]
fn an_object_of_a_declared_poly_accepts_sturm() {
    let c = conv(
        "#declare Q = quadric { <1, 1, 0>, <0, 0, 0>, <0, 0, 0>, -1 }\n\
         object { Q sturm clipped_by { sphere { 0, 2 } } }",
    );
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    let ObjectDesc::Csg(k) = &c.desc.objects[0] else { panic!("{:?}", c.desc.objects) };
    assert!(matches!(k.children[0].object, ObjectDesc::Poly(_)) && k.children[1].clip_only);
}

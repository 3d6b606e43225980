use sahne_scene::desc::{LightDesc, MaterialDesc, ObjectDesc};
use sahne_scene::values::{ColorDesc, MaterialRef, NumberDesc, TextureDesc, TextureTableDesc};

use super::{convert, Converted};
use crate::{read_str, Options};

fn conv(text: &str) -> Converted {
    convert(&read_str(text, "s.pov", &Options::default()).unwrap()).unwrap()
}

fn near(a: [f64; 3], b: [f64; 3]) -> bool {
    (0..3).all(|i| (a[i] - b[i]).abs() < 1e-9)
}

#[test]
fn pov_ray_space_is_mirrored_in_z() {
    let c = conv("camera { location <0, 1, -5> look_at <0, 1, 0> }\nsphere { <1, 2, 3>, 0.5 }\nlight_source { <-4, 5, -6> color rgb 1 }");
    assert_eq!(c.desc.camera.position, [0.0, 1.0, 5.0]);
    assert_eq!(c.desc.camera.look_at, [0.0, 1.0, 0.0]);
    let ObjectDesc::Sphere(s) = &c.desc.objects[0] else { panic!() };
    assert_eq!(s.center, [1.0, 2.0, -3.0]);
    assert_eq!(s.radius, 0.5);
    let LightDesc::Point(l) = &c.desc.lights[0] else { panic!() };
    assert_eq!(l.position, [-4.0, 5.0, 6.0]);
}

#[test]
fn a_right_handed_camera_keeps_the_coordinates() {
    let c = conv("camera { location <0, 0, -5> right -x*4/3 look_at 0 }\nsphere { <1, 2, 3>, 1 }");
    let ObjectDesc::Sphere(s) = &c.desc.objects[0] else { panic!() };
    assert_eq!(s.center, [1.0, 2.0, 3.0]);
    assert_eq!(c.desc.camera.position, [0.0, 0.0, -5.0]);
}

#[test]
fn angle_sets_the_horizontal_view_and_right_the_aspect() {
    // right 4/3, angle 90: |direction| = 2/3, vertical fov = 2 atan(1 / (4/3)) = 73.74 degrees.
    let c = conv("camera { right x*4/3 angle 90 }");
    assert!((c.desc.camera.fov - 2.0 * (0.75f64).atan().to_degrees()).abs() < 1e-9);
    assert_eq!((c.desc.render.width, c.desc.render.height), (800, 600));
    // Without angle: |direction| = 1, vertical fov = 2 atan(1/2); a square right gives 800x800.
    let c = conv("camera { right x up y }");
    assert!((c.desc.camera.fov - 2.0 * (0.5f64).atan().to_degrees()).abs() < 1e-9);
    assert_eq!((c.desc.render.width, c.desc.render.height), (800, 800));
}

#[test]
fn wide_cameras_become_projections_with_their_angles_and_lengths() {
    use sahne_scene::desc::ProjectionDesc;
    let c = conv("camera { fisheye angle 360 right x*4/3 }");
    assert_eq!(c.desc.camera.projection, Some(ProjectionDesc::Fisheye { angle: 360.0 }));
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    let c = conv("camera { cylinder 3 up y*20 angle 200 }");
    let want = ProjectionDesc::Cylinder {
        angle: 200.0,
        horizontal: false,
        moving: true,
        length: Some(20.0),
    };
    assert_eq!(c.desc.camera.projection, Some(want));
    let c = conv("camera { spherical angle 300 100 }");
    let want = ProjectionDesc::Spherical { angle: 300.0, v_angle: 100.0 };
    assert_eq!(c.desc.camera.projection, Some(want));
    // defaults: POV-Ray's 90 degrees, 360 by 180 for the sphere
    let c = conv("camera { ultra_wide_angle }");
    assert_eq!(c.desc.camera.projection, Some(ProjectionDesc::UltraWide { angle: 90.0 }));
    let read = read_str("camera { cylinder 5 }", "s.pov", &Options::default()).unwrap();
    let e = convert(&read).unwrap_err().to_string();
    assert!(e.starts_with("s.pov:1:10: the cylinder camera's type is 1, 2, 3 or 4"), "{e}");
    let c = conv("camera { fisheye up y*2 }");
    assert!(c.warnings[0].to_string().contains("`up` of length 1"), "{:?}", c.warnings);
}

#[test]
fn a_camera_whose_up_lies_along_its_direction_is_right_handed() {
    // prism3a.pov: `up z` with the default direction z: up x direction is 0, which POV-Ray
    // does not take for its left-handed space (its picture is not mirrored)
    let c = conv("camera { location <-10, 10, -10> up z look_at 0 }\nsphere { <1, 2, 3>, 1 }");
    let ObjectDesc::Sphere(s) = &c.desc.objects[0] else { panic!() };
    assert_eq!(s.center, [1.0, 2.0, 3.0]);
}

#[test]
fn a_camera_looking_along_its_sky_keeps_its_right() {
    // straight down from above, sky y: up is direction x right = +z in POV-Ray's space, -z in
    // Sahne's (this camera gives POV-Ray's picture byte for byte)
    let c = conv("camera { location 22*y up y right x look_at 0 }");
    assert!(near(c.desc.camera.up, [0.0, 0.0, -22.0]), "{:?}", c.desc.camera.up);
}

#[test]
fn a_cameras_transforms_move_its_frame() {
    let c = conv("camera { location <0, 0, -5> look_at 0 rotate y*90 translate y }");
    assert!(near(c.desc.camera.position, [-5.0, 1.0, 0.0]), "{:?}", c.desc.camera.position);
    assert!(near(c.desc.camera.look_at, [0.0, 1.0, 0.0]), "{:?}", c.desc.camera.look_at);
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
}

#[test]
fn a_declared_camera_inside_a_camera_gives_its_items() {
    let c =
        conv("#declare Cam = camera { location <0, 0, -5> look_at 0 }\ncamera { Cam translate y }");
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    assert!(near(c.desc.camera.position, [0.0, 1.0, 5.0]), "{:?}", c.desc.camera.position);
}

#[test]
fn an_orthographic_view_without_right_or_up_grows_with_the_distance() {
    // POV-Ray's pictures: 4 units wide from 3 away, 2 with `direction z*2`, 2 with `right 2*x`
    let h = |cam: &str| conv(&format!("camera {{ orthographic {cam} }}")).desc.camera.view_height;
    let near = |a: Option<f64>, b: f64| (a.unwrap() - b).abs() < 1e-9;
    assert!(near(h("location 3*y look_at 0"), 3.0));
    assert!(near(h("location 3*y look_at 0 direction z*2"), 1.5));
    assert!(near(h("location 3*y look_at 0 right 2*x"), 1.0));
    assert!(near(h("location 3*y look_at 0 up 2*y"), 2.0));
}

#[test]
fn transforms_apply_in_order_in_pov_ray_space() {
    // +z rotated 90 degrees about y is +x in POV-Ray; then translated by y.
    let c = conv("triangle { <0, 0, 1>, <0, 0, 2>, <0, 1, 1> rotate y*90 translate y }");
    let ObjectDesc::Triangle(t) = &c.desc.objects[0] else { panic!() };
    assert!(near(t.vertices[0], [1.0, 1.0, 0.0]), "{:?}", t.vertices);
    assert!(near(t.vertices[1], [2.0, 1.0, 0.0]), "{:?}", t.vertices);
    // A sphere keeps its shape and carries the transform, mirrored: POV-Ray's point <0, 0, 1>
    // of the sphere goes where the triangle's did.
    let c = conv("sphere { <0, 0, 1>, 1 scale 2 rotate y*90 }");
    let ObjectDesc::Sphere(s) = &c.desc.objects[0] else { panic!() };
    let t = s.transform.as_ref().unwrap();
    let srt = crate::transform::Affine::scale(t.scale.unwrap().0)
        .then(&crate::transform::Affine::rotate(t.rotate.unwrap()))
        .then(&crate::transform::Affine::translate(t.translate.unwrap()));
    assert!(near(srt.point(s.center), [2.0, 0.0, 0.0]), "{:?}", srt.point(s.center));
}

#[test]
fn planes_keep_their_side_and_distance() {
    let c = conv("plane { y, -1 }\nplane { z, 2 }");
    let ObjectDesc::Plane(p) = &c.desc.objects[0] else { panic!() };
    assert_eq!((p.point, p.normal), ([0.0, -1.0, 0.0], [0.0, 1.0, 0.0]));
    let ObjectDesc::Plane(p) = &c.desc.objects[1] else { panic!() };
    assert_eq!((p.point, p.normal), ([0.0, 0.0, -2.0], [0.0, 0.0, -1.0]));
}

#[test]
fn pigment_and_finish_map_onto_the_whitted_material() {
    let c = conv(
        "sphere { 0, 1 pigment { color rgbt <1, 0.5, 0, 0.25> } \
         finish { ambient 0.2 diffuse 0.7 phong 0.9 phong_size 60 reflection { 0.3 } } \
         interior { ior 1.5 } }\n\
         box { 0, 1 texture { pigment { rgb <0, 1, 0> } finish { specular 0.5 roughness 0.01 metallic } } }\n\
         disc { 0, y, 1 }",
    );
    let mat = |i: usize| match &c.desc.objects[i] {
        ObjectDesc::Sphere(o) => o.material.clone(),
        ObjectDesc::Box(o) => o.material.clone(),
        ObjectDesc::Disc(o) => o.material.clone(),
        _ => None,
    };
    let Some(MaterialRef::Inline(m)) = mat(0) else { panic!() };
    assert_eq!(m.color, TextureDesc::Color(ColorDesc([1.0, 0.5, 0.0])));
    // a quarter transmitted: ambient and diffuse light three quarters of the surface
    assert!((m.ambient - 0.15).abs() < 1e-12 && (m.diffuse - 0.525).abs() < 1e-12, "{m:?}");
    assert_eq!((m.shininess, m.reflection), (60.0, 0.3));
    assert_eq!(
        (m.specular.clone(), m.transparency, m.filter, m.ior),
        (Some(NumberDesc::Value(0.9)), 0.25, 0.0, Some(1.5))
    );
    let Some(MaterialRef::Inline(m)) = mat(1) else { panic!() };
    assert_eq!(m.color, TextureDesc::Color(ColorDesc([0.0, 1.0, 0.0])));
    assert_eq!(m.specular, Some(NumberDesc::Value(0.5)));
    // POV-Ray's specular is Blinn's (N.H)^(1 / roughness): roughness 0.01 here
    assert!((m.shininess - 100.0).abs() < 1e-9, "{}", m.shininess);
    assert_eq!(m.highlight, sahne_scene::desc::HighlightDesc::Blinn);
    assert_eq!(m.highlight_metallic, Some(1.0));
    let Some(MaterialRef::Inline(m)) = mat(2) else { panic!() };
    assert_eq!(
        m.color,
        TextureDesc::Color(ColorDesc([0.0; 3])),
        "POV-Ray's default pigment is black"
    );
}

#[test]
fn unions_and_objects_pass_their_transform_and_texture_to_children() {
    let c = conv(
        "#declare Pair = union { sphere { <1, 0, 0>, 1 } sphere { <-1, 0, 0>, 1 pigment { rgb x } } }\n\
         object { Pair translate z*10 pigment { rgb y } }",
    );
    assert_eq!(c.desc.objects.len(), 2);
    let ObjectDesc::Sphere(s) = &c.desc.objects[0] else { panic!() };
    let t = s.transform.as_ref().unwrap();
    assert!(near(t.translate.unwrap(), [0.0, 0.0, -10.0]));
    let Some(MaterialRef::Inline(m)) = &s.material else { panic!() };
    assert_eq!(m.color, TextureDesc::Color(ColorDesc([0.0, 1.0, 0.0])));
}

#[test]
fn features_not_rendered_are_warnings_at_their_place() {
    let c = conv(
        "sphere { 0, 1 }\n  julia_fractal { 0, y, 1 }\nmedia { }\nsphere { 0, 1 normal { quilted 0.5 } }",
    );
    let w: Vec<String> = c.warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(
        w,
        [
            "s.pov:2:3: warning: `julia_fractal` is read but not rendered yet",
            "s.pov:3:1: warning: `media` is read but not rendered",
            "s.pov:4:24: warning: normal `quilted` is read but not rendered",
        ]
    );
    assert_eq!(c.desc.objects.len(), 2);
}

#[test]
fn noise_patterns_and_turbulence_render_with_one_warning_each() {
    let c = conv(
        "sphere { 0, 1 pigment { granite turbulence 0.5 octaves 3 } }\n\
         sphere { 0, 1 normal { bumps 0.4 scale 0.1 } }",
    );
    let w: Vec<String> = c.warnings.iter().map(|w| w.to_string()).collect();
    assert_eq!(w.len(), 2, "{w:?}");
    assert!(
        w[0].starts_with("s.pov:1:25: warning: noise is drawn with Sahne's own noise"),
        "{w:?}"
    );
    let m = |i: usize| match &c.desc.objects[i] {
        ObjectDesc::Sphere(s) => s.material.clone(),
        _ => panic!(),
    };
    let Some(MaterialRef::Inline(a)) = m(0) else { panic!() };
    let TextureDesc::Table(sahne_scene::values::TextureTableDesc::Pattern {
        pattern,
        turbulence,
        octaves,
        ..
    }) = &a.color
    else {
        panic!("{:?}", a.color)
    };
    assert_eq!(*pattern, sahne_scene::values::PatternName::Granite);
    assert_eq!((*turbulence, *octaves), (Some([0.5; 3]), Some(3)));
    let Some(MaterialRef::Inline(b)) = m(1) else { panic!() };
    assert_eq!(b.bump.as_ref().map(|b| b.amount), Some(0.4));
}

#[test]
fn bad_object_arguments_are_located_errors() {
    let read = read_str("\nsphere { <0, 0, 0>, \"big\" }", "s.pov", &Options::default()).unwrap();
    let e = convert(&read).unwrap_err();
    assert_eq!(e.to_string(), "s.pov:2:21: the radius: expected a float, found a string");
    let read = read_str("box { 0 }", "s.pov", &Options::default()).unwrap();
    assert_eq!(convert(&read).unwrap_err().to_string(), "s.pov:1:1: `box` needs the other corner");
}

#[test]
fn a_union_doubled_in_a_loop_stops_at_the_object_limit() {
    let text = "#declare B = sphere { 0, 1 }\n\
                #for (I, 1, 40) #declare B = union { object { B } object { B } } #end\n\
                object { B }";
    let read = crate::read_str(text, "d.pov", &crate::Options::default()).unwrap();
    let e = super::convert(&read).unwrap_err();
    assert!(e.to_string().contains("more than 1000000 objects"), "{e}");
}

#[test]
fn sample_scene_forms_convert_as_povray_draws_them() {
    let c = conv(
        "#declare L = light_source { <0, 5, 0> rgb 1 shadowless }\n\
         light_source { L translate x }\n\
         box { <0, 0, 0>, <1, 1, 0> pigment { rgb <-1, 0.5, 0> } finish { brilliance 0 } }\n\
         sphere { 0, 1 pigment { gradient x color_map { [0 red 1 blue 0.5] [1 green 1] } } }",
    );
    let LightDesc::Point(l) = &c.desc.lights[0] else { panic!() };
    assert!(l.shadowless && near(l.position, [1.0, 5.0, 0.0]), "{l:?}");
    // a flat box gets a hair of thickness; the negative red is drawn as 0, and warned
    let ObjectDesc::Box(b) = &c.desc.objects[0] else { panic!() };
    assert!(b.max[2] > b.min[2] && b.max[2] - b.min[2] < 1e-4, "{b:?}");
    let Some(MaterialRef::Inline(m)) = &b.material else { panic!() };
    assert_eq!(m.color, TextureDesc::Color(ColorDesc([0.0, 0.5, 0.0])));
    assert!(m.brilliance > 0.0 && m.brilliance < 1e-5);
    assert!(c.warnings[0].to_string().contains("negative colour components"), "{:?}", c.warnings);
    let ObjectDesc::Sphere(s) = &c.desc.objects[1] else { panic!() };
    let Some(MaterialRef::Inline(m)) = &s.material else { panic!() };
    let TextureDesc::Table(sahne_scene::values::TextureTableDesc::Pattern { map, .. }) = &m.color
    else {
        panic!()
    };
    let map = map.as_ref().unwrap();
    assert_eq!(map[0], (0.0, ColorDesc([1.0, 0.0, 0.5])));
    assert_eq!(map[1], (1.0, ColorDesc([0.0, 1.0, 0.0])));
}

#[test]
fn function_textures_and_open_operands_are_warned_not_refused() {
    let c = conv(
        "#declare F = function { x }\n\
         sphere { 0, 1 pigment { function { abs(z) } } normal { function { F(x, y, z) } 0.3 } }\n\
         difference { cylinder { 0, y, 1 open } sphere { 0, 0.5 } }\n\
         superellipsoid { 0.5 }",
    );
    let w: Vec<String> = c.warnings.iter().map(|w| w.to_string()).collect();
    assert!(w[0].contains("a function pigment is not rendered"), "{w:?}");
    assert!(w[1].contains("a function normal is not rendered"), "{w:?}");
    assert!(w[2].contains("an open `cylinder` in CSG or clipped is drawn with its caps"), "{w:?}");
    assert_eq!(c.desc.objects.len(), 3);
}

#[test]
fn a_finishs_emission_adds_to_its_ambient() {
    let c = conv("sphere { 0, 1 pigment { rgb 1 } finish { ambient 0.2 emission 0.5 } }");
    let ObjectDesc::Sphere(s) = &c.desc.objects[0] else { panic!() };
    let Some(MaterialRef::Inline(m)) = &s.material else { panic!() };
    assert!((m.ambient - 0.7).abs() < 1e-12, "{}", m.ambient);
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
}

fn material_of(c: &Converted, i: usize) -> MaterialDesc {
    let ObjectDesc::Sphere(s) = &c.desc.objects[i] else { panic!("{:?}", c.desc.objects[i]) };
    let Some(MaterialRef::Inline(m)) = &s.material else { panic!("{:?}", s.material) };
    (**m).clone()
}

#[test]
fn layered_textures_become_layers_lit_by_how_opaque_they_are() {
    // declared, and given in the object
    let c = conv(
        "#declare T = texture { pigment { rgb 1 } } texture { pigment { rgbt <0, 0, 1, 0.5> } \
         finish { ambient 0.4 diffuse 0.8 } }\nsphere { 0, 1 texture { T } }\n\
         sphere { 0, 1 texture { pigment { rgb 1 } } texture { pigment { rgbf <1, 0, 0, 0.25> } } }",
    );
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    let a = material_of(&c, 0);
    assert_eq!(a.color, TextureDesc::Color(ColorDesc([1.0; 3])));
    assert_eq!(a.layers.len(), 1);
    let top = &a.layers[0];
    assert_eq!(top.color, TextureDesc::Color(ColorDesc([0.0, 0.0, 1.0])));
    assert_eq!((top.transparency, top.filter), (0.5, 0.0));
    assert_eq!((top.ambient, top.diffuse), (0.2, 0.4));
    let b = material_of(&c, 1);
    assert_eq!((b.layers[0].transparency, b.layers[0].filter), (0.25, 1.0));
    assert_eq!(b.layering, sahne_scene::desc::LayeringDesc::Stacked);
}

#[test]
fn colour_maps_with_transmit_pigment_maps_and_texture_maps_convert() {
    let c = conv(
        "sphere { 0, 1 pigment { gradient x color_map { [0 rgb 1] [1 rgbt <0, 0, 0, 1>] } } }\n\
         sphere { 0, 1 pigment { gradient x pigment_map { [0 rgb 1] [1 onion scale 2] } scale 3 } }\n\
         sphere { 0, 1 texture { gradient x texture_map { [0.2 pigment { rgb 1 }] \
         [0.6 pigment { rgb <1, 0, 0> } finish { phong 1 }] } } }",
    );
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    let TextureDesc::Table(TextureTableDesc::Pattern { see_through, .. }) =
        material_of(&c, 0).color
    else {
        panic!()
    };
    assert_eq!(see_through, Some(vec![[0.0, 0.0, 0.0], [1.0, 1.0, 0.0]]));
    let TextureDesc::Table(TextureTableDesc::Pattern { texture_map: Some(map), matrix, .. }) =
        material_of(&c, 1).color
    else {
        panic!()
    };
    assert_eq!(map[0], (0.0, TextureDesc::Color(ColorDesc([1.0; 3]))));
    // the onion entry is scaled by its own 2 and the pigment's 3
    let TextureDesc::Table(TextureTableDesc::Pattern { matrix: Some(inner), .. }) = &map[1].1
    else {
        panic!("{:?}", map[1])
    };
    assert!((inner[0][0] - 6.0).abs() < 1e-9, "{inner:?}");
    assert!((matrix.unwrap()[0][0] - 3.0).abs() < 1e-9);
    let t = material_of(&c, 2);
    assert_eq!(t.layering, sahne_scene::desc::LayeringDesc::Blended);
    assert_eq!(t.layers.len(), 1);
    let TextureDesc::Table(TextureTableDesc::Pattern { see_through, texture_map, .. }) =
        &t.layers[0].color
    else {
        panic!()
    };
    assert_eq!(see_through, &Some(vec![[0.2, 1.0, 0.0], [0.6, 0.0, 0.0]]));
    assert_eq!(texture_map, &Some(vec![(0.0, TextureDesc::Color(ColorDesc([1.0, 0.0, 0.0])))]));
    assert!(t.layers[0].specular.is_some());
}

#[test]
fn a_normal_pattern_becomes_a_bump_moved_with_its_object() {
    let c = conv("sphere { 0, 1 normal { gradient x, 2 scale 0.5 } translate <1, 0, 0> }");
    let ObjectDesc::Sphere(s) = &c.desc.objects[0] else { panic!() };
    let Some(MaterialRef::Inline(m)) = &s.material else { panic!() };
    let b = m.bump.as_ref().expect("a bump");
    assert_eq!(b.amount, 2.0);
    let sahne_scene::values::TextureTableDesc::Pattern { matrix: Some(rows), vector, .. } =
        &b.pattern
    else {
        panic!("{:?}", b.pattern)
    };
    assert_eq!(*vector, Some([1.0, 0.0, 0.0]));
    // scaled by 0.5, then moved by x, then mirrored in z
    assert_eq!(*rows, [[0.5, 0.0, 0.0, 1.0], [0.0, 0.5, 0.0, 0.0], [0.0, 0.0, -0.5, 0.0]]);
}

#[test]
fn meshes_mesh2_polygons_and_smooth_triangles_become_triangles() {
    let c = conv(
        "mesh { triangle { <0, 0, 0>, <1, 0, 0>, <0, 1, 0> } smooth_triangle { <0, 0, 0>, y, <1, 0, 0>, y, <0, 0, 1>, y } translate x }\n\
         mesh2 { vertex_vectors { 4, <0, 0, 0>, <1, 0, 0>, <1, 1, 0>, <0, 1, 0> } face_indices { 2, <0, 1, 2>, <0, 2, 3> } }\n\
         polygon { 5, <0, 0>, <2, 0>, <2, 2>, <0, 2>, <0, 0> }",
    );
    let tris: Vec<&sahne_scene::desc::TriangleDesc> = c
        .desc
        .objects
        .iter()
        .map(|o| match o {
            ObjectDesc::Triangle(t) => t.as_ref(),
            other => panic!("{other:?}"),
        })
        .collect();
    assert_eq!(tris.len(), 2 + 2 + 2);
    // the mesh's transform moves its triangles; z is mirrored into Sahne's space
    assert_eq!(tris[0].vertices, [[1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [1.0, 1.0, 0.0]]);
    assert_eq!(tris[1].normals, Some([[0.0, 1.0, 0.0]; 3]));
    assert_eq!(tris[1].vertices[2], [1.0, 0.0, -1.0]);
    assert_eq!(tris[3].vertices, [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]]);
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    let e = convert(
        &read_str(
            "mesh2 { vertex_vectors { 1, <0, 0, 0> } face_indices { 1, <0, 1, 2> } }",
            "s.pov",
            &Options::default(),
        )
        .unwrap(),
    )
    .unwrap_err();
    assert!(e.to_string().contains("index 1 is outside the 1 entries"), "{e}");
}

#[test]
fn a_declared_sky_sphere_inside_another_gives_its_pigment() {
    let c = conv("#declare S = sky_sphere { pigment { rgb <0.1, 0.2, 0.3> } }\nsky_sphere { S }");
    assert_eq!(
        c.desc.render.background,
        sahne_scene::desc::BackgroundDesc::Color(ColorDesc([0.1, 0.2, 0.3]))
    );
    // a sky without a pigment changes nothing
    let c = conv("sky_sphere { }");
    assert_eq!(
        c.desc.render.background,
        sahne_scene::desc::BackgroundDesc::Color(ColorDesc([0.0; 3]))
    );
}

#[test]
fn spiral2_is_drawn_with_its_arms_and_no_warning() {
    let c = conv("sphere { 0, 1 pigment { spiral2 5 color_map { [0 rgb 0] [1 rgb 1] } } }");
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    let ObjectDesc::Sphere(s) = &c.desc.objects[0] else { panic!() };
    let Some(MaterialRef::Inline(m)) = &s.material else { panic!() };
    let TextureDesc::Table(sahne_scene::values::TextureTableDesc::Pattern {
        pattern, arms, ..
    }) = &m.color
    else {
        panic!("{:?}", m.color)
    };
    assert_eq!((*pattern, *arms), (sahne_scene::values::PatternName::Spiral2, Some(5.0)));
}

#[test]
fn a_declared_pigment_takes_the_map_and_transforms_written_after_it() {
    let c = conv(
        "#declare P = pigment { wood scale 2 }\n\
         sphere { 0, 1 pigment { P color_map { [0 rgb <1, 0, 0>] [1 rgbt <0, 0, 1, 0.5>] } scale 3 } }",
    );
    let TextureDesc::Table(TextureTableDesc::Pattern { map, see_through, matrix, .. }) =
        material_of(&c, 0).color
    else {
        panic!()
    };
    assert_eq!(map.map(|m| m.len()), Some(2));
    assert_eq!(see_through, Some(vec![[0.0, 0.0, 0.0], [1.0, 0.5, 0.0]]));
    assert!((matrix.unwrap()[0][0] - 6.0).abs() < 1e-9, "{matrix:?}");
}

#[test]
fn a_material_gives_its_texture_and_interior() {
    let c = conv(
        "#declare M = material { texture { pigment { rgbf <1, 0, 0, 0.9> } } interior { ior 1.5 } }\n\
         sphere { 0, 1 material { M } }",
    );
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    let m = material_of(&c, 0);
    assert_eq!(m.color, TextureDesc::Color(ColorDesc([1.0, 0.0, 0.0])));
    assert_eq!((m.transparency, m.filter, m.ior), (0.9, 1.0, Some(1.5)));
}

#[test]
fn hollow_is_read_without_a_warning() {
    let c = conv("sphere { 0, 1 hollow } sphere { 0, 1 hollow on pigment { rgb 1 } }");
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    assert_eq!(c.desc.objects.len(), 2);
}

#[test]
fn no_shadow_gives_the_object_and_its_parts_a_material_without_shadow() {
    let c = conv("union { sphere { 0, 1 } sphere { x, 1 pigment { rgb 1 } } no_shadow }");
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    assert!(material_of(&c, 0).no_shadow && material_of(&c, 1).no_shadow);
    assert!(!material_of(&conv("sphere { 0, 1 }"), 0).no_shadow);
    // not seen in mirrors, not seen by the camera: each its own flag, for all parts
    let c = conv("union { sphere { 0, 1 } sphere { x, 1 pigment { rgb 1 } } no_reflection }");
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
    let m = material_of(&c, 1);
    assert!(material_of(&c, 0).no_reflection && m.no_reflection && !m.no_image && !m.no_shadow);
    let m = material_of(&conv("sphere { 0, 1 no_image }"), 0);
    assert!(m.no_image && !m.no_reflection && !m.no_shadow);
}

#[test]
fn maps_sahne_cannot_read_and_negative_ambients_are_warnings() {
    let c = conv(
        "sphere { 0, 1 pigment { average pigment_map { [function { x } color_map { [0 rgb 0] \
         [1 rgb 1] }] } } }\n\
         sphere { 0, 1 texture { average texture_map { [pigment { rgb 1 }] } } }\n\
         sphere { 0, 1 finish { ambient -0.2 } }",
    );
    assert_eq!(c.desc.objects.len(), 3);
    assert_eq!(material_of(&c, 2).ambient, 0.0);
    let w: Vec<String> = c.warnings.iter().map(|w| w.to_string()).collect();
    assert!(w.iter().any(|w| w.contains("a negative ambient is drawn as 0")), "{w:?}");
    assert!(w.iter().any(|w| w.contains("pigment map with no entry")), "{w:?}");
}

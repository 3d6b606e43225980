use sahne_scene::desc::{AreaModelDesc, FadeDesc, LightDesc};

use super::super::{convert, Converted};
use crate::{read_str, Options};

fn conv(text: &str) -> Converted {
    convert(&read_str(text, "s.pov", &Options::default()).unwrap()).unwrap()
}

fn near(a: [f64; 3], b: [f64; 3]) -> bool {
    (0..3).all(|i| (a[i] - b[i]).abs() < 1e-9)
}

fn warnings(c: &Converted) -> Vec<String> {
    c.warnings.iter().map(|w| w.to_string()).collect()
}

#[test]
fn spot_parallel_and_area_lights_become_sahnes() {
    let c = conv(
        "light_source { <0, 10, 0> rgb 1 spotlight point_at <0, 0, 1> radius 10 falloff 20 }\n\
         light_source { <0, 10, 0> rgb 1 parallel point_at <1, 0, 0> }\n\
         light_source { <0, 10, 0> rgb 0.5 area_light x * 2, z, 4, 3 adaptive 1 jitter }\n\
         light_source { <1, 2, 3> rgb 1 spotlight translate <0, 0, 1> }",
    );
    let LightDesc::Spot(s) = &c.desc.lights[0] else { panic!("{:?}", c.desc.lights[0]) };
    assert_eq!((s.position, s.look_at), ([0.0, 10.0, 0.0], [0.0, 0.0, -1.0]));
    assert_eq!((s.angle, s.falloff_angle, s.tightness), (20.0, Some(10.0), 0.0));
    // a parallel light starts on the plane through its position
    let LightDesc::Directional(d) = &c.desc.lights[1] else { panic!() };
    assert!(near(d.direction, [1.0, -10.0, 0.0]), "{:?}", d.direction);
    assert_eq!(d.position, Some([0.0, 10.0, 0.0]));
    // POV-Ray's area light: its model, not jittered unless asked, its adaptive level
    let LightDesc::Area(a) = &c.desc.lights[2] else { panic!() };
    assert_eq!((a.u, a.v, a.samples), ([2.0, 0.0, 0.0], [0.0, 0.0, -1.0], [4, 3]));
    assert_eq!(a.adaptive, Some(1));
    assert_eq!(
        (a.model, a.jitter, a.circular, a.orient),
        (AreaModelDesc::Povray, true, false, false)
    );
    assert!(a.spot.is_none() && a.fade.is_none());
    // POV-Ray's default spot: point_at <0, 0, 1>, radius 30, falloff 45; moved with the light
    let LightDesc::Spot(s) = &c.desc.lights[3] else { panic!() };
    assert_eq!((s.position, s.look_at), ([1.0, 2.0, -4.0], [0.0, 0.0, -2.0]));
    assert_eq!((s.angle, s.falloff_angle), (45.0, Some(30.0)));
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
}

#[test]
fn a_spotlights_tightness_and_every_lights_fading_are_kept() {
    let c = conv(
        "light_source { <0, 5, 0> rgb 1 shadowless fade_distance 3 fade_power 2 }\n\
         light_source { <0, 5, 0> rgb 1 fade_distance 3 }\n\
         light_source { <0, 5, 0> rgb 1 spotlight tightness 20 fade_distance 3 fade_power 1 }\n\
         light_source { <0, 5, 0> rgb 1 parallel point_at 0 fade_distance 2 fade_power 2 }\n\
         light_source { <0, 5, 0> rgb 1 area_light x, z, 2, 2 fade_distance 4 fade_power 1 }",
    );
    let LightDesc::Point(a) = &c.desc.lights[0] else { panic!() };
    assert!(a.shadowless);
    assert_eq!(a.fade, Some(FadeDesc { distance: 3.0, power: 2.0 }));
    // POV-Ray's fade_power defaults to 0: no fading without it
    let LightDesc::Point(b) = &c.desc.lights[1] else { panic!() };
    assert!(!b.shadowless && b.fade.is_none());
    let LightDesc::Spot(s) = &c.desc.lights[2] else { panic!() };
    assert_eq!((s.tightness, s.fade), (20.0, Some(FadeDesc { distance: 3.0, power: 1.0 })));
    let LightDesc::Directional(d) = &c.desc.lights[3] else { panic!() };
    assert_eq!(d.fade, Some(FadeDesc { distance: 2.0, power: 2.0 }));
    let LightDesc::Area(a) = &c.desc.lights[4] else { panic!() };
    assert_eq!(a.fade, Some(FadeDesc { distance: 4.0, power: 1.0 }));
    assert!(c.warnings.is_empty(), "{:?}", c.warnings);
}

#[test]
fn a_cylinder_light_keeps_its_beam_with_povrays_defaults() {
    let c = conv(
        "light_source { <0, 10, 0> rgb 1 cylinder point_at <0, 0, 1> radius 2 falloff 3 tightness 5 }\n\
         light_source { <0, 10, 0> rgb 1 cylinder }\n\
         light_source { <0, 10, 0> rgb 1 cylinder radius 4 falloff 1 }",
    );
    let LightDesc::Cylinder(l) = &c.desc.lights[0] else { panic!("{:?}", c.desc.lights[0]) };
    assert_eq!((l.position, l.look_at), ([0.0, 10.0, 0.0], [0.0, 0.0, -1.0]));
    assert_eq!((l.radius, l.falloff_radius, l.tightness), (2.0, Some(3.0), 5.0));
    // measured defaults: radius 0.75, falloff 1, pointing at the origin
    let LightDesc::Cylinder(l) = &c.desc.lights[1] else { panic!() };
    assert_eq!((l.look_at, l.radius, l.falloff_radius), ([0.0; 3], 0.75, Some(1.0)));
    // a falloff inside the radius: a hard edge at the radius
    let LightDesc::Cylinder(l) = &c.desc.lights[2] else { panic!() };
    assert_eq!((l.radius, l.falloff_radius), (4.0, Some(4.0)));
    let e = convert(
        &read_str("light_source { 0 rgb 1 cylinder point_at 0 }", "s.pov", &Options::default())
            .unwrap(),
    );
    assert!(e.unwrap_err().to_string().contains("point_at is its position"));
}

#[test]
fn circular_oriented_and_spot_area_lights_convert_as_povray_draws_them() {
    let c = conv(
        "light_source { <0, 10, 0> rgb 1 area_light x*2, z*2, 5, 5 circular orient jitter off }\n\
         light_source { <0, 10, 0> rgb 1 spotlight point_at 0 radius 10 falloff 20 tightness 2\n\
                        area_light x, z, 3, 3 area_illumination on }\n\
         light_source { <0, 10, 0> rgb 1 area_light x*2, z, 3, 3 orient }",
    );
    let LightDesc::Area(a) = &c.desc.lights[0] else { panic!() };
    assert!(a.circular && a.orient && !a.jitter, "{a:?}");
    let LightDesc::Area(a) = &c.desc.lights[1] else { panic!() };
    assert_eq!(a.model, AreaModelDesc::Sahne);
    let s = a.spot.as_ref().unwrap();
    assert_eq!(
        (s.look_at, s.angle, s.falloff_angle, s.tightness),
        ([0.0; 3], 20.0, Some(10.0), 2.0)
    );
    // orient without circular: POV-Ray turns it off, and so do we, saying so
    let LightDesc::Area(a) = &c.desc.lights[2] else { panic!() };
    assert!(!a.orient);
    assert_eq!(
        warnings(&c),
        ["s.pov:4:1: warning: orient needs circular and axes of one length: not applied"]
    );
}

#[test]
fn looks_like_is_drawn_at_the_light_without_shadow_and_projected_through_is_warned() {
    let c = conv(
        "light_source { <0, 10, 0> rgb 1 media_interaction off media_attenuation on\n\
           looks_like { sphere { 0, 1 } } projected_through { sphere { 0, 1 } } translate x }",
    );
    assert_eq!(c.desc.lights.len(), 1);
    let [sahne_scene::desc::ObjectDesc::Sphere(s)] = &c.desc.objects[..] else {
        panic!("{:?}", c.desc.objects)
    };
    // moved to the light, then by the light's transforms
    let moved = s.transform.as_ref().and_then(|t| t.translate);
    assert!(moved.is_some_and(|t| near(t, [1.0, 10.0, 0.0])), "{:?}", s.transform);
    let Some(sahne_scene::values::MaterialRef::Inline(m)) = &s.material else { panic!() };
    assert!(m.no_shadow);
    let w = warnings(&c);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].contains("`projected_through` is read but not rendered"), "{w:?}");
}

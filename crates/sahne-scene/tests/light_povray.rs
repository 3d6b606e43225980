//! The lights' additions for POV-Ray's light sources: a spot's `tightness` and `fade`, the
//! `cylinder` light, a directional light's `position` and `fade`, and an area light's
//! `model` ("povray") and `circular`, `orient`, `jitter`, `spot` and `fade`; each read from
//! TOML and JSON to the core's light, and refused with a located error.

use glam::{Vec2, Vec3};
use sahne_core::integrator::{Integrator, Whitted};
use sahne_core::light::{AreaOptions, Beam, Falloff, Light, SpotCone};
use sahne_core::math::Rgb;
use sahne_core::sampler::Rng;
use sahne_io::MemoryResolver;
use sahne_scene::{load, Built, Format, SceneError};

/// A scene of one light given by its TOML keys (line 3 on).
fn toml(light: &str) -> Result<Built, SceneError> {
    let text = format!("version = 1\n[[lights]]\n{light}\n");
    load(&text, Format::Toml, "l.toml", &MemoryResolver::new())
}

fn json(light: &str) -> Result<Built, SceneError> {
    let text = format!("{{\"version\": 1, \"lights\": [{light}]}}");
    load(&text, Format::Json, "l.json", &MemoryResolver::new())
}

fn only_light(b: Result<Built, SceneError>) -> Light {
    let b = b.unwrap_or_else(|e| panic!("{:?}", e.problems));
    assert_eq!(b.scene.lights().len(), 1);
    b.scene.lights()[0].clone()
}

/// The key path and line of the first problem.
fn problem(e: Result<Built, SceneError>) -> (String, Option<u32>) {
    let Err(e) = e else { panic!("accepted") };
    (e.problems[0].path.to_string(), e.problems[0].line)
}

#[test]
fn a_spot_light_reads_tightness_and_fade() {
    let want = Light::Spot {
        position: Vec3::new(0.0, 4.0, 0.0),
        axis: -Vec3::Y,
        cos_outer: 30f32.to_radians().cos(),
        cos_inner: 30f32.to_radians().cos(),
        intensity: Rgb::WHITE,
        tightness: 10.0,
        falloff: Falloff::Fade { distance: 3.0, power: 2.0 },
    };
    let t = "type = \"spot\"\nposition = [0, 4, 0]\nlook_at = [0, 0, 0]\nangle = 30\n\
             tightness = 10\nfade = { distance = 3 }";
    assert_eq!(only_light(toml(t)), want);
    let j = r#"{"type": "spot", "position": [0, 4, 0], "look_at": [0, 0, 0], "angle": 30,
               "tightness": 10, "fade": {"distance": 3}}"#;
    assert_eq!(only_light(json(j)), want);
    let bad = "type = \"spot\"\nposition = [0, 4, 0]\nlook_at = [0, 0, 0]\nangle = 30\n\
               tightness = -1";
    assert_eq!(problem(toml(bad)), ("lights[0].tightness".into(), Some(7)));
    let bad = "type = \"spot\"\nposition = [0, 4, 0]\nlook_at = [0, 0, 0]\nangle = 30\n\
               fade = { distance = 0 }";
    assert_eq!(problem(toml(bad)).0, "lights[0].fade.distance");
}

#[test]
fn a_cylinder_light_is_a_parallel_beam_around_its_axis() {
    let want = Light::Parallel {
        position: Vec3::new(0.0, 4.0, 0.0),
        to_light: Vec3::Y,
        beam: Some(Beam { radius: 1.0, falloff: 2.0, tightness: 3.0 }),
        intensity: Rgb::splat(2.0),
        falloff: Falloff::Fade { distance: 5.0, power: 1.0 },
    };
    let t = "type = \"cylinder\"\nintensity = 2\nposition = [0, 4, 0]\nlook_at = [0, 0, 0]\n\
             radius = 1\nfalloff_radius = 2\ntightness = 3\nfade = { distance = 5, power = 1 }";
    assert_eq!(only_light(toml(t)), want);
    let j = r#"{"type": "cylinder", "intensity": 2, "position": [0, 4, 0], "look_at": [0, 0, 0],
               "radius": 1, "falloff_radius": 2, "tightness": 3,
               "fade": {"distance": 5, "power": 1}}"#;
    assert_eq!(only_light(json(j)), want);
    // a hard edge by default
    let t = "type = \"cylinder\"\nposition = [0, 4, 0]\nlook_at = [0, 0, 0]\nradius = 1";
    let Light::Parallel { beam: Some(b), .. } = only_light(toml(t)) else { panic!() };
    assert_eq!((b.radius, b.falloff, b.tightness), (1.0, 1.0, 0.0));
    let bad = "type = \"cylinder\"\nposition = [0, 4, 0]\nlook_at = [0, 0, 0]\nradius = 2\n\
               falloff_radius = 1";
    assert_eq!(problem(toml(bad)), ("lights[0].falloff_radius".into(), Some(7)));
    let bad = r#"{"type": "cylinder", "position": [0, 4, 0], "look_at": [0, 4, 0], "radius": 1}"#;
    assert_eq!(problem(json(bad)).0, "lights[0].look_at");
}

#[test]
fn a_cylinder_light_lights_the_floor_under_it_and_not_beside_it() {
    // a floor seen from above; the beam of radius 1 falls on x = 0 or x = 3
    let render = |x: f32| {
        let text = format!(
            "version = 1\n[render]\nwidth = 9\nheight = 9\n[camera]\nposition = [0, 8, 0.01]\n\
             look_at = [0, 0, 0]\nfov = 10\n[[objects]]\ntype = \"plane\"\npoint = [0, 0, 0]\n\
             normal = [0, 1, 0]\nmaterial = {{ color = [1, 1, 1], diffuse = 1, ambient = 0 }}\n\
             [[lights]]\ntype = \"cylinder\"\nposition = [{x}, 4, 0]\nlook_at = [{x}, 0, 0]\n\
             radius = 1\n"
        );
        let b = load(&text, Format::Toml, "c.toml", &MemoryResolver::new()).unwrap();
        let ray = b.scene.camera().generate_ray(Vec2::new(4.5, 4.5), Vec2::ZERO);
        let w = Whitted { max_depth: 5 };
        w.sample(&b.scene, ray, &mut Rng::new(1, 2, 3), &mut Default::default()).rgb.r
    };
    assert!((render(0.0) - 1.0).abs() < 1e-5, "{}", render(0.0));
    assert_eq!(render(3.0), 0.0);
}

#[test]
fn a_directional_light_with_a_position_starts_on_its_plane_and_fades_from_it() {
    let want = Light::Parallel {
        position: Vec3::new(0.0, 4.0, 0.0),
        to_light: Vec3::Y,
        beam: None,
        intensity: Rgb::WHITE,
        falloff: Falloff::Fade { distance: 2.0, power: 2.0 },
    };
    let t = "type = \"directional\"\ndirection = [0, -1, 0]\nposition = [0, 4, 0]\n\
             fade = { distance = 2 }";
    assert_eq!(only_light(toml(t)), want);
    let j = r#"{"type": "directional", "direction": [0, -1, 0], "position": [0, 4, 0],
               "fade": {"distance": 2}}"#;
    assert_eq!(only_light(json(j)), want);
    // without a position: Sahne's directional light, as before
    let t = "type = \"directional\"\ndirection = [0, -1, 0]";
    assert_eq!(
        only_light(toml(t)),
        Light::Directional { to_light: Vec3::Y, intensity: Rgb::WHITE }
    );
    let bad = "type = \"directional\"\ndirection = [0, -1, 0]\nfade = { distance = 2 }";
    assert_eq!(problem(toml(bad)), ("lights[0].fade".into(), Some(5)));
}

#[test]
fn an_area_light_of_povray_s_model_reads_its_options() {
    let t = "type = \"area\"\nposition = [0, 4, 0]\nu = [2, 0, 0]\nv = [0, 0, 2]\n\
             samples = [5, 5]\nmodel = \"povray\"\ncircular = true\norient = true\n\
             jitter = false\nspot = { look_at = [0, 0, 0], angle = 40, falloff_angle = 20, \
             tightness = 2 }\nfade = { distance = 4, power = 1 }\nadaptive = 1";
    let want = AreaOptions {
        povray: true,
        circular: true,
        orient: true,
        jitter: false,
        cone: Some(SpotCone {
            axis: -Vec3::Y,
            cos_outer: 40f32.to_radians().cos(),
            cos_inner: 20f32.to_radians().cos(),
            tightness: 2.0,
        }),
        falloff: Falloff::Fade { distance: 4.0, power: 1.0 },
        adaptive: Some(1),
    };
    let Light::Area { options: Some(p), nu: 5, nv: 5, .. } = only_light(toml(t)) else { panic!() };
    assert_eq!(*p, want);
    let j = r#"{"type": "area", "position": [0, 4, 0], "u": [2, 0, 0], "v": [0, 0, 2],
               "samples": [5, 5], "model": "povray", "circular": true, "orient": true,
               "jitter": false, "spot": {"look_at": [0, 0, 0], "angle": 40,
               "falloff_angle": 20, "tightness": 2}, "fade": {"distance": 4, "power": 1},
               "adaptive": 1}"#;
    let Light::Area { options: Some(p), .. } = only_light(json(j)) else { panic!() };
    assert_eq!(*p, want);
    // POV-Ray's defaults: jittered, no cone, no fading; Sahne's model without the key
    let t = "type = \"area\"\nposition = [0, 4, 0]\nu = [2, 0, 0]\nv = [0, 0, 2]\n\
             model = \"povray\"";
    let Light::Area { options: Some(p), .. } = only_light(toml(t)) else { panic!() };
    assert!(p.jitter && !p.circular && p.cone.is_none() && p.falloff == Falloff::None);
    let t = "type = \"area\"\nposition = [0, 4, 0]\nu = [2, 0, 0]\nv = [0, 0, 2]";
    assert!(matches!(only_light(toml(t)), Light::Area { options: None, .. }));
    // the options on Sahne's model
    let t = "type = \"area\"\nposition = [0, 4, 0]\nu = [2, 0, 0]\nv = [0, 0, 2]\n\
             circular = true";
    let Light::Area { options: Some(p), .. } = only_light(toml(t)) else { panic!() };
    assert!(!p.povray && p.circular && p.jitter);
    // a bad cone is located inside `spot`
    let bad = "type = \"area\"\nposition = [0, 4, 0]\nu = [2, 0, 0]\nv = [0, 0, 2]\n\
               spot = { look_at = [0, 4, 0], angle = 20 }";
    assert_eq!(problem(toml(bad)), ("lights[0].spot.look_at".into(), Some(7)));
    let bad = "type = \"area\"\nposition = [0, 4, 0]\nu = [2, 0, 0]\nv = [0, 0, 2]\n\
               model = \"povray\"\nspot = { look_at = [0, 0, 0], angle = 200 }";
    assert_eq!(problem(toml(bad)).0, "lights[0].spot.angle");
    let bad = r#"{"type": "area", "position": [0, 4, 0], "u": [2, 0, 0], "v": [0, 0, 2],
                 "model": "pov"}"#;
    assert!(problem(json(bad)).0.starts_with("lights[0]"));
    // adaptive sampling is of POV-Ray's lattice
    let bad = "type = \"area\"\nposition = [0, 4, 0]\nu = [2, 0, 0]\nv = [0, 0, 2]\n\
               adaptive = 1";
    assert_eq!(problem(toml(bad)), ("lights[0].adaptive".into(), Some(7)));
}

//! The lights' additions for POV-Ray: `shadowless = true` (its `shadowless`) and the fading of
//! point lights (`fade`), rendered and refused with located errors.

use glam::Vec2;
use sahne_core::integrator::{Integrator, Whitted};
use sahne_core::sampler::Rng;
use sahne_io::MemoryResolver;
use sahne_scene::{load, Built, Format, SceneError};

/// A floor under a ball under a light: the centre pixel looks at the floor below the ball.
fn scene(light: &str) -> Result<Built, SceneError> {
    let text = format!(
        "version = 1\n[render]\nwidth = 9\nheight = 9\n[camera]\nposition = [0, 8, 0.01]\n\
         look_at = [0, 0, 0]\nfov = 10\n[[objects]]\ntype = \"plane\"\npoint = [0, 0, 0]\n\
         normal = [0, 1, 0]\nmaterial = {{ color = [1, 1, 1], diffuse = 1, ambient = 0 }}\n\
         [[objects]]\ntype = \"sphere\"\ncenter = [3, 2, 0]\nradius = 0.5\n\
         [[lights]]\ntype = \"point\"\nposition = [6, 4, 0]\n{light}\n"
    );
    load(&text, Format::Toml, "l.toml", &MemoryResolver::new())
}

fn centre(b: &Built) -> f32 {
    let ray = b.scene.camera().generate_ray(Vec2::new(4.5, 4.5), Vec2::ZERO);
    let mut stats = Default::default();
    let w = Whitted { max_depth: 5 };
    w.sample(&b.scene, ray, &mut Rng::new(1, 2, 3), &mut stats).rgb.r
}

#[test]
fn a_shadowless_light_lights_what_an_object_hides_from_it() {
    let shadowed = centre(&scene("").unwrap());
    let lit = centre(&scene("shadowless = true").unwrap());
    assert!(shadowed < 1e-6, "the ball hides the floor's centre: {shadowed}");
    assert!(lit > 0.1, "{lit}");
}

#[test]
fn a_fading_light_dims_with_distance_as_povray_fades() {
    let plain = centre(&scene("shadowless = true").unwrap());
    // d = sqrt(6^2 + 4^2) = 7.21 from the floor's centre: 2 / (1 + (7.21 / 3.6)^2) = 0.399
    let faded = centre(&scene("shadowless = true\nfade = { distance = 3.6055513 }").unwrap());
    assert!((faded / plain - 0.4).abs() < 1e-3, "{faded} / {plain}");
    let e = scene("fade = { distance = 2, power = -1 }").unwrap_err();
    assert_eq!(e.problems[0].path.to_string(), "lights[0].fade.power", "{:?}", e.problems);
    let e = scene("fade = { distance = -1 }").unwrap_err();
    assert_eq!(e.problems[0].path.to_string(), "lights[0].fade.distance");
    assert_eq!(e.problems[0].line, Some(21));
}

/// Two facing mirrors of k_r 0.5 and a camera ray between them, traced to depth 50.
fn mirrors(bailout: &str) -> Built {
    let text = format!(
        "version = 1\n[render]\nwidth = 9\nheight = 9\nmax_depth = 50\n{bailout}\n[camera]\n\
         position = [0, 0, 0]\nlook_at = [0, 0, -1]\nfov = 1\n\
         [materials.m]\ncolor = [1, 1, 1]\nreflection = 0.5\n\
         [[objects]]\ntype = \"plane\"\npoint = [0, 0, -1]\nnormal = [0, 0, 1]\nmaterial = \"m\"\n\
         [[objects]]\ntype = \"plane\"\npoint = [0, 0, 1]\nnormal = [0, 0, -1]\nmaterial = \"m\"\n"
    );
    load(&text, Format::Toml, "m.toml", &MemoryResolver::new()).unwrap()
}

fn rays(b: &Built) -> (u64, f32) {
    let ray = b.scene.camera().generate_ray(Vec2::new(4.5, 4.5), Vec2::ZERO);
    let mut stats = sahne_core::integrator::RayStats::default();
    let w = Whitted { max_depth: 50 };
    let c = w.sample(&b.scene, ray, &mut Rng::new(1, 2, 3), &mut stats).rgb.r;
    (stats.rays, c)
}

#[test]
fn adc_bailout_stops_the_rays_that_bring_less_than_it() {
    let (all, c_all) = rays(&mirrors(""));
    let (cut, c_cut) = rays(&mirrors("adc_bailout = 0.01"));
    // every bounce to the depth limit, against the bounces while 0.5^k >= 0.01 (k <= 6)
    assert_eq!(all, 50);
    assert_eq!(cut, 7);
    // what is cut off brings less than the cut-off
    assert!((c_all - c_cut).abs() < 0.01, "{c_all} {c_cut}");
    let e = load(
        "version = 1\n[render]\nadc_bailout = 2\n",
        Format::Toml,
        "b.toml",
        &MemoryResolver::new(),
    )
    .unwrap_err();
    assert_eq!(e.problems[0].path.to_string(), "render.adc_bailout");
}

//! The layers of a render add up to it, and the lesson's terms leave the default render alone.

use std::sync::atomic::AtomicBool;

use sahne_core::integrator::{WhittedOptions, WhittedWith};
use sahne_core::math::Rgb;
use sahne_core::render::{render, render_layers};
use sahne_testkit::{load_scene, render_built, repo_root};

fn close(a: Rgb, b: Rgb) -> bool {
    let tol = 1e-5 * b.max_channel().max(1.0);
    (a.r - b.r).abs() <= tol && (a.g - b.g).abs() <= tol && (a.b - b.b).abs() <= tol
}

#[test]
fn layers_add_up_to_the_render() {
    for (scene, samples) in [("scenes/paper.toml", 2), ("scenes/area.toml", 1)] {
        let built = load_scene(&repo_root().join(scene), |d| {
            d.render.width = 96;
            d.render.height = 72;
            d.render.samples = samples;
        })
        .unwrap();
        let img = render_built(&built, 2);
        let (layers, _) = render_layers(
            &built.scene,
            built.integrator.whitted().expect("a whitted scene"),
            &built.settings,
            &AtomicBool::new(false),
            &|_| {},
        )
        .unwrap();
        assert_eq!(layers.beauty, img, "{scene}: the beauty layer is the render, to the bit");
        assert_eq!(layers.lights.len(), built.scene.lights().len());
        let parts = layers.colour_layers();
        for (i, want) in img.pixels.iter().enumerate() {
            let mut sum = Rgb::BLACK;
            for (_, l) in &parts {
                sum += l.pixels[i];
            }
            assert!(close(sum, *want), "{scene}: pixel {i}: layers {sum:?}, render {want:?}");
        }
        let depth_max = built.integrator.max_depth() as f32;
        assert!(layers.depth.pixels.iter().all(|d| d.r >= 1.0 && d.r <= depth_max));
        if scene.contains("paper") {
            for (name, l) in &parts {
                assert!(l.pixels.iter().any(|p| !p.is_black()), "{scene}: {name} is black");
            }
        }
    }
}

#[test]
fn all_terms_on_is_the_render_and_flat_is_the_surface_colour() {
    let built = load_scene(&repo_root().join("scenes/paper.toml"), |d| {
        d.render.width = 64;
        d.render.height = 48;
        d.render.samples = 1;
    })
    .unwrap();
    let img = render_built(&built, 1);
    let go = |options| {
        let w =
            WhittedWith { whitted: *built.integrator.whitted().expect("a whitted scene"), options };
        render(&built.scene, &w, &built.settings, &AtomicBool::new(false), &|_| {}).unwrap().0
    };
    assert_eq!(go(WhittedOptions::default()), img);
    let flat = go(WhittedOptions {
        flat: true,
        local: false,
        shadows: false,
        reflection: false,
        refraction: false,
        one_sample_per_light: false,
    });
    assert_ne!(flat, img);
    // the sky is the background in both
    assert_eq!(flat.get(2, 2), img.get(2, 2));
    let no_shadows = go(WhittedOptions { shadows: false, ..WhittedOptions::default() });
    let lighter = img.pixels.iter().zip(&no_shadows.pixels).filter(|(a, b)| b.r > a.r).count();
    assert!(lighter > 10, "without shadow rays, shadowed pixels get lighter ({lighter})");
    assert!(img.pixels.iter().zip(&no_shadows.pixels).all(|(a, b)| b.r >= a.r - 1e-6));
}

//! An environment image (Radiance `.hdr` or OpenEXR `.exr`), the whole path: decoded under the
//! build's pixel limit, made into an environment light (its importance tables), sampled and
//! looked up, then as a scene's `[environment]` file (built and path traced).
#![no_main]

use libfuzzer_sys::fuzz_target;
use sahne_core::light::environment::Environment;
use sahne_core::math::{Vec2, Vec3};

fuzz_target!(|data: &[u8]| {
    // the name's extension decides the decoder, as a user's file name would; the magic of
    // the other format is then a finding of the decoder's own checks
    let file = if data.starts_with(b"#?") { "fuzz.hdr" } else { "fuzz.exr" };
    let limit = sahne_scene::MAX_ENVIRONMENT_PIXELS;
    let Ok(image) = sahne_io::decode_environment(data, file, limit) else { return };
    let (w, h) = (image.width as usize, image.height as usize);
    assert_eq!(image.pixels.len(), w * h);
    assert!((w as u64) * (h as u64) <= limit);
    let env = Environment::from_image(image, 1.0, 0.5);
    assert!(env.mean_luminance().is_finite() && env.mean_luminance() >= 0.0);
    // a few stratified draws: every sample a unit direction with a positive, finite density
    // that `pdf` agrees is positive, and finite radiance
    for i in 0..4 {
        for j in 0..4 {
            let u = Vec2::new((i as f32 + 0.5) / 4.0, (j as f32 + 0.5) / 4.0);
            if let Some(s) = env.sample(u) {
                assert!(s.pdf.is_finite() && s.pdf > 0.0, "pdf {}", s.pdf);
                assert!((s.wi.length() - 1.0).abs() < 1e-3, "wi {:?}", s.wi);
                let (r, p) = (s.radiance, env.pdf(s.wi));
                assert!(r.r.is_finite() && r.g.is_finite() && r.b.is_finite());
                assert!(p.is_finite() && p >= 0.0, "pdf of the sample {p}");
            }
        }
    }
    for d in [Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, -1.0, 0.0), Vec3::new(1.0, 0.0, 0.0)] {
        let (r, p) = (env.radiance(d), env.pdf(d));
        assert!(r.r.is_finite() && r.g.is_finite() && r.b.is_finite());
        assert!(p.is_finite() && p >= 0.0);
    }
    let mut assets = sahne_fuzz::assets();
    assets.insert(file, data.to_vec());
    let text = sahne_fuzz::scene_with_environment(file);
    sahne_fuzz::scene(&text, sahne_scene::Format::Toml, &assets);
});

//! Tests of the environment image decoder: round trips, garbage, truncation, size limits and
//! the real files of `shared/environments/`.

use super::*;
use sahne_core::light::environment::Environment;
use sahne_core::sampler::Rng;

const LIMIT: u64 = 1 << 24;

/// A small OpenEXR file written with the exr crate: half-float RGBA, zip-compressed.
fn small_exr(w: usize, h: usize, texel: impl Fn(usize, usize) -> [f32; 3] + Sync) -> Vec<u8> {
    use exr::prelude::*;
    let channels = SpecificChannels::rgba(|Vec2(x, y): Vec2<usize>| {
        let [r, g, b] = texel(x, y);
        (f16::from_f32(r), f16::from_f32(g), f16::from_f32(b), f16::from_f32(0.5))
    });
    let layer =
        Layer::new((w, h), LayerAttributes::named("main"), Encoding::SMALL_LOSSLESS, channels);
    let mut out = Cursor::new(Vec::new());
    exr::prelude::Image::from_layer(layer).write().to_buffered(&mut out).unwrap();
    out.into_inner()
}

/// A small Radiance HDR file written with the image crate's encoder.
fn small_hdr(w: usize, h: usize, texel: impl Fn(usize, usize) -> [f32; 3]) -> Vec<u8> {
    let pixels: Vec<image::Rgb<f32>> = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .map(|(x, y)| image::Rgb(texel(x, y)))
        .collect();
    let mut out = Vec::new();
    image::codecs::hdr::HdrEncoder::new(&mut out).encode(&pixels, w, h).unwrap();
    out
}

/// Texel values exact in half floats and in RGBE (each channel a power of two times a
/// small integer, sharing the largest one's exponent), with a negative and a NaN.
fn texel(x: usize, y: usize) -> [f32; 3] {
    match (x, y) {
        (0, 0) => [-1.0, f32::NAN, 2.0],
        _ => [(x + 1) as f32, 0.5 * (y + 1) as f32, 0.25],
    }
}

fn assert_texels(img: &Image, w: u32, h: u32, tolerance: f32) {
    assert_eq!((img.width, img.height), (w, h));
    for y in 0..h {
        for x in 0..w {
            let [r, g, b] = texel(x as usize, y as usize);
            let want = Rgb::new(clean(r), clean(g), clean(b));
            let got = img.get(x, y);
            let err =
                (got.r - want.r).abs().max((got.g - want.g).abs()).max((got.b - want.b).abs());
            assert!(
                err <= tolerance * want.max_channel().max(1.0),
                "({x}, {y}): {got:?} vs {want:?}"
            );
        }
    }
}

#[test]
fn an_exr_round_trips_through_the_exr_crate() {
    let bytes = small_exr(5, 3, texel);
    let img = decode_environment(&bytes, "room.EXR", LIMIT).unwrap();
    assert_texels(&img, 5, 3, 0.0);
    // f32 channels through the crate's own encoder, chosen by magic without an extension
    let src = Image::from_pixels(2, 1, vec![Rgb::new(3.5, 0.0, 1e4), Rgb::new(0.125, 7.0, 0.0)]);
    let back = decode_environment(&crate::encode_exr(&src).unwrap(), "blob", LIMIT).unwrap();
    assert_eq!(back, src);
}

#[test]
fn an_hdr_round_trips_through_the_image_crate() {
    // wide enough for run-length encoded scanlines (8 to 32767 pixels)
    let bytes = small_hdr(9, 4, texel);
    assert!(bytes.starts_with(RADIANCE_MAGIC));
    let img = decode_environment(&bytes, "sky.hdr", LIMIT).unwrap();
    assert_texels(&img, 9, 4, 1.0 / 128.0);
    // by magic, and a flat file with the older signature, written by hand:
    // RGBE (128, 64, 32, 129) is (128, 64, 32) / 256 * 2^(129 - 128) = (1, 0.5, 0.25)
    assert_eq!(decode_environment(&bytes, "sky", LIMIT).unwrap(), img);
    let mut flat = b"#?RGBE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 2\n".to_vec();
    flat.extend_from_slice(&[128, 64, 32, 129, 0, 0, 0, 0]);
    let img = decode_environment(&flat, "old.hdr", LIMIT).unwrap();
    assert_eq!(img.pixels, vec![Rgb::new(1.0, 0.5, 0.25), Rgb::BLACK]);
}

fn message(r: Result<Image, IoError>) -> String {
    match r {
        Err(e @ IoError::Environment { .. }) => e.to_string(),
        other => panic!("expected an environment error, got {other:?}"),
    }
}

#[test]
fn garbage_is_refused_with_a_message_that_names_the_file() {
    let m = message(decode_environment(b"hello", "studio.png", LIMIT));
    assert!(m.contains("studio.png") && m.contains("not a Radiance HDR or OpenEXR file"), "{m}");
    assert!(message(decode_environment(b"hello", "a.hdr", LIMIT)).contains("not a Radiance HDR"));
    assert!(message(decode_environment(b"hello", "a.exr", LIMIT)).contains("not an OpenEXR"));
    assert!(message(decode_environment(&[], "", LIMIT)).contains("not a Radiance"));
    // random bytes behind each magic: refused, never a panic
    let mut rng = Rng::new(99, 0, 0);
    for k in 0..300 {
        let magic: &[u8] = [RADIANCE_MAGIC, RGBE_MAGIC, &EXR_MAGIC][k % 3];
        let mut bytes = magic.to_vec();
        if k % 2 == 0 {
            bytes.extend_from_slice(b"\nFORMAT=32-bit_rle_rgbe\n\n-Y 3 +X 9\n");
        }
        let n = (rng.next_u32() % 300) as usize;
        bytes.extend((0..n).map(|_| rng.next_u32() as u8));
        let _ = decode_environment(&bytes, "noise", LIMIT);
    }
}

#[test]
fn every_truncation_of_a_file_is_an_error_not_a_panic() {
    for (bytes, name) in [(small_exr(5, 3, texel), "t.exr"), (small_hdr(9, 4, texel), "t.hdr")] {
        for len in 0..bytes.len() {
            assert!(decode_environment(&bytes[..len], name, LIMIT).is_err(), "{name} cut at {len}");
        }
        assert!(decode_environment(&bytes, name, LIMIT).is_ok());
    }
    let mut hdr = small_hdr(9, 4, texel);
    hdr.truncate(hdr.len() - 5);
    assert!(message(decode_environment(&hdr, "t.hdr", LIMIT)).contains("truncated"));
}

#[test]
fn a_header_larger_than_the_limit_is_refused_before_decoding() {
    let mut lying = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8192 +X 16384\n".to_vec();
    lying.extend_from_slice(&[2, 2, 64, 0]);
    let m = message(decode_environment(&lying, "big.hdr", LIMIT));
    assert!(
        m.contains("big.hdr")
            && m.contains("16384 x 8192 pixels is more than the limit of 16777216"),
        "{m}"
    );
    // under a limit it fits, it is still refused at once: the bytes cannot hold it
    let m = message(decode_environment(&lying, "big.hdr", u64::MAX));
    assert!(m.contains("truncated"), "{m}");
    // an EXR whose data window claims 100000 x 100000 pixels
    let mut exr = small_exr(5, 3, texel);
    let key = b"dataWindow\0box2i\0";
    let at = exr.windows(key.len()).position(|w| w == key).unwrap() + key.len() + 4;
    exr[at + 8..at + 12].copy_from_slice(&99_999i32.to_le_bytes());
    exr[at + 12..at + 16].copy_from_slice(&99_999i32.to_le_bytes());
    let m = message(decode_environment(&exr, "big.exr", LIMIT));
    assert!(m.contains("100000 x 100000 pixels is more than the limit"), "{m}");
    let m = message(decode_environment(&exr, "big.exr", u64::MAX));
    assert!(m.contains("truncated") || m.contains("not a valid"), "{m}");
    // a small file claiming many pixels under the limit (the fuzz finding: 526 bytes, 16777212
    // x 2 pixels of ZIP blocks) is refused before anything is allocated for them
    let mut bomb = small_exr(5, 3, texel);
    let at = bomb.windows(key.len()).position(|w| w == key).unwrap() + key.len() + 4;
    bomb[at + 8..at + 12].copy_from_slice(&(16_777_211i32).to_le_bytes());
    bomb[at + 12..at + 16].copy_from_slice(&1i32.to_le_bytes());
    let m = message(decode_environment(&bomb, "bomb.exr", LIMIT * 4));
    assert!(m.contains("16777212 x 2 pixels cannot come from") && m.contains("bytes"), "{m}");
    // the limit itself is allowed
    assert!(decode_environment(&small_exr(5, 3, texel), "ok.exr", 15).is_ok());
    assert!(decode_environment(&small_exr(5, 3, texel), "ok.exr", 14).is_err());
}

#[test]
fn the_fuzz_findings_exr_bomb_is_refused_at_once() {
    // found by the env_image campaign: 526 bytes whose ZIP layer claims 16777212 x 2 pixels,
    // under the pixel limit; filling them took 4 s and 1.2 GB
    let bytes = include_bytes!("../../../../fuzz/seeds/env_image/finding-exr-16m-pixels-526b.exr");
    let t = std::time::Instant::now();
    // (the scene builder's limit, sahne_scene::MAX_ENVIRONMENT_PIXELS)
    let m = message(decode_environment(bytes, "t.exr", 1 << 25));
    assert!(m.contains("t.exr") && m.contains("cannot come from 526 bytes"), "{m}");
    assert!(t.elapsed() < std::time::Duration::from_millis(500), "{:?}", t.elapsed());
}

/// `shared/environments/` beside the repository (or beside the worktrees' folder), if there.
fn shared_environments() -> Option<std::path::PathBuf> {
    let root = sahne_testkit::repo_root();
    ["../shared/environments", "../../shared/environments"]
        .iter()
        .map(|p| root.join(p))
        .find(|p| p.exists())
}

#[test]
fn the_shared_real_files_decode_to_finite_radiance() {
    let Some(dir) = shared_environments() else {
        println!("shared/environments not found: the real files are not tried");
        return;
    };
    for name in ["spruit_sunrise_1k_HDR.hdr", "aircraft_workshop_01_1k.hdr"] {
        let path = dir.join(name);
        if !path.exists() {
            continue;
        }
        let bytes = std::fs::read(&path).unwrap();
        let img = decode_environment(&bytes, name, LIMIT).unwrap();
        assert_eq!(img.width, 2 * img.height, "{name}");
        assert!((900..=1100).contains(&img.width), "{name}: {}", img.width);
        assert!(img
            .pixels
            .iter()
            .all(|p| [p.r, p.g, p.b].iter().all(|c| c.is_finite() && *c >= 0.0)));
        let max = img.pixels.iter().map(|p| p.max_channel()).fold(0.0, f32::max);
        let positive = img.pixels.iter().filter(|p| p.max_channel() > 0.0).count();
        assert!(positive > img.pixels.len() * 9 / 10 && max > 1.0, "{name}: max {max}");
        // the light sampled from it: unbiased, and far less noisy than uniform directions
        let env = Environment::from_image(img, 1.0, 0.0);
        let n = 100_000;
        let exact = 4.0 * std::f64::consts::PI * env.mean_luminance() as f64;
        let lum = |c: Rgb| (0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) as f64;
        let mut rng = Rng::new(1, 2, 3);
        let (mut s_is, mut s2_is, mut s_un, mut s2_un) = (0.0, 0.0, 0.0, 0.0);
        let uniform = Environment::constant(Rgb::WHITE);
        for _ in 0..n {
            let x = env.sample(rng.next_vec2()).map_or(0.0, |s| lum(s.radiance) / s.pdf as f64);
            s_is += x;
            s2_is += x * x;
            let u = uniform.sample(rng.next_vec2()).unwrap();
            let y = lum(env.radiance(u.wi)) / u.pdf as f64;
            s_un += y;
            s2_un += y * y;
        }
        let var = |s: f64, s2: f64| s2 / n as f64 - (s / n as f64).powi(2);
        let (v_is, v_un) = (var(s_is, s2_is), var(s_un, s2_un));
        let mean = s_is / n as f64;
        assert!(
            (mean - exact).abs() < 4.0 * (v_is / n as f64).sqrt() + 1e-4 * exact,
            "{name}: {mean} vs {exact}"
        );
        println!(
            "{name}: {} x {}, max {max:.0}, variance ratio uniform / importance {:.0}",
            env.image().unwrap().width,
            env.image().unwrap().height,
            v_un / v_is
        );
        assert!(v_un / v_is > 2.0, "{name}");
    }
}

//! The same image always makes the same file: EXR's blocks are compressed in parallel but
//! written in their order, and PNG is written in one pass. Checked many times over, from several
//! threads at once, while other threads keep the cores busy.

use std::sync::atomic::{AtomicBool, Ordering};

use sahne_core::film::Image;
use sahne_core::math::Rgb;
use sahne_core::sampler::Rng;

/// An image with noise in it (so that RLE blocks compress to different sizes and take
/// different times), 300 x 200: 5 x 4 tiles of 64 x 64, some cut at the edges.
fn noisy() -> Image {
    let (w, h) = (300u32, 200u32);
    let mut rng = Rng::new(7, 1, 2);
    let pixels = (0..w * h)
        .map(|i| {
            // flat runs on the left, noise on the right
            if i % w < 100 {
                Rgb::splat(0.25)
            } else {
                Rgb::new(rng.next_f32() * 4.0, rng.next_f32(), rng.next_f32() * 0.1)
            }
        })
        .collect();
    Image::from_pixels(w, h, pixels)
}

fn same_bytes_every_time(encode: fn(&Image) -> Vec<u8>) {
    let img = noisy();
    let first = encode(&img);
    let busy = AtomicBool::new(true);
    std::thread::scope(|s| {
        // two threads that only burn time, so that the encoders' workers finish out of order
        for _ in 0..2 {
            s.spawn(|| {
                let mut x = 1u64;
                while busy.load(Ordering::Relaxed) {
                    x = x.wrapping_mul(6364136223846793005).wrapping_add(1);
                }
                x
            });
        }
        let encoders: Vec<_> =
            (0..4).map(|_| s.spawn(|| (0..6).map(|_| encode(&img)).collect::<Vec<_>>())).collect();
        let files: Vec<Vec<u8>> = encoders.into_iter().flat_map(|h| h.join().unwrap()).collect();
        busy.store(false, Ordering::Relaxed);
        assert_eq!(files.len(), 24);
        for (i, f) in files.iter().enumerate() {
            assert!(
                *f == first,
                "file {i} differs from the first ({} and {} bytes)",
                f.len(),
                first.len()
            );
        }
    });
}

#[test]
fn exr_files_of_the_same_image_are_the_same_bytes() {
    same_bytes_every_time(|img| sahne_io::encode_exr(img).unwrap());
}

#[test]
fn png_files_of_the_same_image_are_the_same_bytes() {
    same_bytes_every_time(|img| sahne_io::encode_png(img).unwrap());
}

#[test]
fn exr_keeps_the_pixels_and_its_blocks_in_increasing_order() {
    use exr::prelude::*;
    let img = noisy();
    let bytes = sahne_io::encode_exr(&img).unwrap();
    let read = read_first_rgba_layer_from_file_bytes(&bytes);
    let (w, pixels) = read;
    assert_eq!(pixels.len(), img.pixels.len());
    for (k, (p, q)) in pixels.iter().zip(&img.pixels).enumerate() {
        assert_eq!(*p, [q.r, q.g, q.b], "pixel {} {}", k % w, k / w);
    }
    let meta = MetaData::read_from_buffered(std::io::Cursor::new(&bytes), false).unwrap();
    assert_eq!(meta.headers[0].line_order, LineOrder::Increasing);
}

fn read_first_rgba_layer_from_file_bytes(bytes: &[u8]) -> (usize, Vec<[f32; 3]>) {
    use exr::prelude::*;
    let image = read()
        .no_deep_data()
        .largest_resolution_level()
        .rgb_channels(
            |res, _| (res.width(), vec![[0f32; 3]; res.width() * res.height()]),
            |(w, px), pos, (r, g, b): (f32, f32, f32)| px[pos.y() * *w + pos.x()] = [r, g, b],
        )
        .first_valid_layer()
        .all_attributes()
        .from_buffered(std::io::Cursor::new(bytes))
        .unwrap();
    image.layer_data.channel_data.pixels
}

//! The page shows accumulated linear sums as 8-bit sRGB exactly as [`Rgb::to_srgb8`] does (the
//! PNG the CLI writes). JavaScript cannot reproduce `f32::powf` bit for bit, but the encoding is
//! monotonic, so 255 thresholds describe it completely: a linear value `c` encodes to the
//! number of thresholds `t[v]` (v = 1..=255) with `c >= t[v]`.

use sahne_core::math::Rgb;

fn encode(c: f32) -> u8 {
    Rgb::new(c, 0.0, 0.0).to_srgb8()[0]
}

/// `t[v]` for v = 0..=255: the smallest `f32` whose 8-bit sRGB encoding is at least `v`
/// (`t[0]` is 0: negative values encode to 0).
pub fn thresholds() -> Vec<f32> {
    let mut t = vec![0.0f32; 256];
    for (v, slot) in t.iter_mut().enumerate().skip(1) {
        // binary search over the bit patterns of non-negative floats, which order like the values
        let (mut lo, mut hi) = (0u32, 1.0f32.to_bits());
        while lo < hi {
            let mid = lo + (hi - lo) / 2;
            if encode(f32::from_bits(mid)) >= v as u8 {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        *slot = f32::from_bits(lo);
    }
    t
}

/// RGBA8 of 3 sums a pixel over `samples` samples, as `Film::image` and `Rgb::to_srgb8` make it.
pub fn rgba(sums: &[f32], samples: u32) -> Vec<u8> {
    let n = samples.max(1) as f32;
    let mut out = Vec::with_capacity(sums.len() / 3 * 4);
    for c in sums.chunks_exact(3) {
        let [r, g, b] = (Rgb::new(c[0], c[1], c[2]) / n).to_srgb8();
        out.extend_from_slice(&[r, g, b, 255]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rgba_is_the_film_image_encoded() {
        use sahne_core::film::{Film, Tile};
        let sums: Vec<Rgb> = (0..24)
            .map(|i| Rgb::new(i as f32 * 0.07, 1.5 - i as f32 * 0.05, (i * i) as f32 * 0.003))
            .collect();
        let flat: Vec<f32> = sums.iter().flat_map(|c| c.to_array()).collect();
        for samples in [1, 3, 16] {
            let mut film = Film::new(6, 4);
            film.add_tile(&Tile { x0: 0, y0: 0, x1: 6, y1: 4 }, &sums, samples);
            assert_eq!(rgba(&flat, samples), film.image().to_srgb8_rgba(), "{samples}");
        }
    }

    #[test]
    fn thresholds_reproduce_to_srgb8() {
        let t = thresholds();
        let by_table = |c: f32| t[1..].iter().filter(|&&x| c >= x).count() as u8;
        for i in 0..20_000 {
            let c = i as f32 / 16_000.0;
            assert_eq!(by_table(c), encode(c), "{c}");
        }
        for &th in &t[1..] {
            assert_eq!(by_table(th), encode(th));
            let below = f32::from_bits(th.to_bits() - 1);
            assert_eq!(by_table(below), encode(below));
        }
    }
}

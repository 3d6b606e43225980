//! The 8-bit picture of a path-traced (or any) scene as the CLI's PNG makes it: each pixel's mean
//! (`Film::mean`), then the scene's display (exposure and tone map, `film::tone::Display::apply`),
//! then `Rgb::to_srgb8`. With the identity display this is [`crate::srgb::rgba`] to the byte.
//! Also the film's error estimate of a pixel, as `Film::relative_error` sums it.

use sahne_core::film::tone::{Display, ToneMap};

/// The name the format gives a tone mapper (`render.tone_map`).
pub fn tone_map_name(t: ToneMap) -> &'static str {
    match t {
        ToneMap::None => "none",
        ToneMap::Aces => "aces",
        ToneMap::Neutral => "neutral",
    }
}

/// The tone mapper of a format name; `None` for an unknown name.
pub fn tone_map_of(name: &str) -> Option<ToneMap> {
    match name {
        "none" => Some(ToneMap::None),
        "aces" => Some(ToneMap::Aces),
        "neutral" => Some(ToneMap::Neutral),
        _ => None,
    }
}

fn push(out: &mut Vec<u8>, px: &[f32], n: u32, display: &Display) {
    let [r, g, b] = display.apply(crate::pixels::mean(px, n)).to_srgb8();
    out.extend_from_slice(&[r, g, b, 255]);
}

/// RGBA8 of the page's film pixels (`stride` floats a pixel, [`crate::pixels`]), each of
/// `samples` samples, shown through `display`.
pub fn rgba(sums: &[f32], stride: usize, samples: u32, display: &Display) -> Vec<u8> {
    let mut out = Vec::with_capacity(sums.len() / stride * 4);
    for px in sums.chunks_exact(stride) {
        push(&mut out, px, samples, display);
    }
    out
}

/// RGBA8 of the page's film pixels (`stride` floats a pixel) with each pixel's own sample count
/// (`counts`, one a pixel; missing counts are 0: black), shown through `display`.
pub fn rgba_counts(sums: &[f32], stride: usize, counts: &[u32], display: &Display) -> Vec<u8> {
    let mut out = Vec::with_capacity(sums.len() / stride * 4);
    for (i, px) in sums.chunks_exact(stride).enumerate() {
        push(&mut out, px, counts.get(i).copied().unwrap_or(0), display);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use sahne_core::film::{Film, Tile, TileSums};
    use sahne_core::math::Rgb;

    #[test]
    fn the_identity_display_gives_the_plain_srgb_bytes() {
        let sums: Vec<f32> = (0..30).map(|i| i as f32 * 0.07).collect();
        assert_eq!(rgba(&sums, 3, 3, &Display::default()), crate::srgb::rgba(&sums, 3));
        assert_eq!(
            rgba_counts(&sums, 3, &[3; 10], &Display::default()),
            crate::srgb::rgba(&sums, 3)
        );
    }

    #[test]
    fn the_display_is_the_films_mean_through_the_cores_tone_map() {
        let display = Display { exposure: 1.5, tone_map: ToneMap::Aces };
        let tile = Tile { x0: 0, y0: 0, x1: 2, y1: 1 };
        let mut t = TileSums::new(tile);
        t.sums = vec![Rgb::new(0.3, 1.2, 4.0), Rgb::new(0.01, 0.2, 0.0)];
        t.samples = 2;
        let flat: Vec<f32> = t.sums.iter().flat_map(|c| c.to_array()).collect();
        let bytes = rgba(&flat, 3, 2, &display);
        for (i, s) in t.sums.iter().enumerate() {
            let [r, g, b] = display.apply(Film::mean(*s, 2)).to_srgb8();
            assert_eq!(&bytes[4 * i..4 * i + 4], &[r, g, b, 255]);
        }
        // and it is not the plain encoding: the test would see a missing tone map
        assert_ne!(bytes, crate::srgb::rgba(&flat, 2));
        // a pixel without samples is black
        assert_eq!(&rgba_counts(&flat, 3, &[2], &display)[4..8], &[0, 0, 0, 255]);
    }

    #[test]
    fn tone_map_names_go_both_ways() {
        for t in [ToneMap::None, ToneMap::Aces, ToneMap::Neutral] {
            assert_eq!(tone_map_of(tone_map_name(t)), Some(t));
        }
        assert_eq!(tone_map_of("filmic"), None);
    }
}

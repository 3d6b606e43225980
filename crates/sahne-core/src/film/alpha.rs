//! Coverage (alpha) in output: the film's colour is premultiplied by its coverage, as OpenEXR
//! keeps it; 8-bit PNG and canvases take straight alpha, so their colour is divided by the
//! coverage first (Porter and Duff, "Compositing Digital Images", SIGGRAPH 1984, section 2).

use super::tone::Display;
use super::Image;
use crate::math::Rgb;

/// The straight (un-premultiplied) colour of a pixel of premultiplied colour `c` and coverage
/// `alpha`: `c / alpha`, black where `alpha` is 0, `c` itself (to the bit) where it is 1.
#[inline]
pub fn straight(c: Rgb, alpha: f32) -> Rgb {
    if alpha >= 1.0 {
        c
    } else if alpha > 0.0 {
        c / alpha
    } else {
        Rgb::BLACK
    }
}

/// A pixel of premultiplied linear colour `c` and coverage `alpha` as 8-bit sRGB RGBA with
/// straight alpha: the colour divided by its coverage, shown through `display` (exposure and
/// tone map apply to the straight colour), sRGB-encoded ([`Rgb::to_srgb8`]); alpha rounded to
/// 0..=255. A fully covered pixel is exactly its colour's bytes with alpha 255.
#[inline]
pub fn straight_rgba8(c: Rgb, alpha: f32, display: &Display) -> [u8; 4] {
    let s = straight(c, alpha);
    let [r, g, b] = if display.is_identity() { s } else { display.apply(s) }.to_srgb8();
    let a = if alpha >= 1.0 { 255 } else { (alpha.max(0.0) * 255.0).round() as u8 };
    [r, g, b, a]
}

/// The image with each pixel's colour divided by its coverage (`alpha`, one value a pixel in
/// the image's order; black where nothing covers it): for straight-alpha output such as PNG.
pub fn unpremultiplied(img: &Image, alpha: &[f32]) -> Image {
    let pixels = img.pixels.iter().zip(alpha).map(|(&c, &a)| straight(c, a)).collect();
    Image { width: img.width, height: img.height, pixels }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_alpha_divides_by_coverage_and_leaves_full_coverage_alone() {
        let d = Display::default();
        let c = Rgb::new(0.2, 0.1, 0.05);
        assert_eq!(straight_rgba8(c, 1.0, &d), {
            let [r, g, b] = c.to_srgb8();
            [r, g, b, 255]
        });
        assert_eq!(straight_rgba8(c * 0.5, 0.5, &d)[..3], straight_rgba8(c, 1.0, &d)[..3]);
        assert_eq!(straight_rgba8(c * 0.5, 0.5, &d)[3], 128);
        assert_eq!(straight_rgba8(Rgb::BLACK, 0.0, &d), [0, 0, 0, 0]);
        let img = Image::from_pixels(2, 1, vec![c * 0.25, c]);
        assert_eq!(unpremultiplied(&img, &[0.25, 1.0]).pixels[1], c);
        let back = unpremultiplied(&img, &[0.25, 1.0]).pixels[0];
        assert!((back.r - c.r).abs() < 1e-6 && (back.b - c.b).abs() < 1e-6);
    }
}

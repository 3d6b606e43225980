//! A linear RGB image.

use crate::math::Rgb;

/// A linear RGB image, row-major from the top-left pixel.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width * height` pixels.
    pub pixels: Vec<Rgb>,
}

impl Image {
    /// A black image.
    pub fn new(width: u32, height: u32) -> Self {
        Image { width, height, pixels: vec![Rgb::BLACK; width as usize * height as usize] }
    }

    /// An image from its pixels; `pixels.len()` must be `width * height`.
    pub fn from_pixels(width: u32, height: u32, pixels: Vec<Rgb>) -> Self {
        assert_eq!(pixels.len(), width as usize * height as usize, "pixel count");
        Image { width, height, pixels }
    }

    /// The pixel at column `x`, row `y`.
    #[inline]
    pub fn get(&self, x: u32, y: u32) -> Rgb {
        self.pixels[y as usize * self.width as usize + x as usize]
    }

    /// 8-bit sRGB-encoded RGBA (alpha 255), clamped to [0, 1]: what PNG files and canvases take.
    pub fn to_srgb8_rgba(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.pixels.len() * 4);
        for p in &self.pixels {
            let [r, g, b] = p.to_srgb8();
            out.extend_from_slice(&[r, g, b, 255]);
        }
        out
    }
}

//! Images, tiles and the film that sums pixel samples (box filter).

use crate::math::Rgb;

pub mod tone;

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

/// A rectangle of pixels `[x0, x1) x [y0, y1)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Tile {
    /// First column.
    pub x0: u32,
    /// First row.
    pub y0: u32,
    /// One past the last column.
    pub x1: u32,
    /// One past the last row.
    pub y1: u32,
}

impl Tile {
    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.x1 - self.x0
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.y1 - self.y0
    }

    /// Number of pixels.
    pub fn area(&self) -> usize {
        self.width() as usize * self.height() as usize
    }

    /// The image cut into tiles of `size x size` pixels (smaller at the right and bottom edges),
    /// row by row from the top left.
    pub fn grid(width: u32, height: u32, size: u32) -> Vec<Tile> {
        let size = size.max(1);
        let mut tiles = Vec::new();
        for y0 in (0..height).step_by(size as usize) {
            for x0 in (0..width).step_by(size as usize) {
                tiles.push(Tile {
                    x0,
                    y0,
                    x1: (x0 + size).min(width),
                    y1: (y0 + size).min(height),
                });
            }
        }
        tiles
    }
}

/// Sums of samples per pixel; [`Film::image`] divides by the count (a box filter).
#[derive(Clone, Debug, PartialEq)]
pub struct Film {
    width: u32,
    height: u32,
    sums: Vec<Rgb>,
    counts: Vec<u32>,
}

impl Film {
    /// An empty film.
    pub fn new(width: u32, height: u32) -> Self {
        let n = width as usize * height as usize;
        Film { width, height, sums: vec![Rgb::BLACK; n], counts: vec![0; n] }
    }

    /// Adds the sample sums of `tile` (`sums` in tile row order), each pixel having had `samples`
    /// more samples.
    pub fn add_tile(&mut self, tile: &Tile, sums: &[Rgb], samples: u32) {
        debug_assert_eq!(sums.len(), tile.area());
        for (row, y) in (tile.y0..tile.y1).enumerate() {
            let dst = y as usize * self.width as usize + tile.x0 as usize;
            let src = row * tile.width() as usize;
            for i in 0..tile.width() as usize {
                self.sums[dst + i] += sums[src + i];
                self.counts[dst + i] += samples;
            }
        }
    }

    /// The image so far: the mean of each pixel's samples, black where there are none.
    pub fn image(&self) -> Image {
        let pixels = self.sums.iter().zip(&self.counts).map(|(s, &n)| Film::mean(*s, n)).collect();
        Image { width: self.width, height: self.height, pixels }
    }

    /// The pixel that `n` samples summing to `sum` give on a fresh film: exactly what
    /// [`Film::image`] shows after one [`Film::add_tile`] (black when `n` is 0).
    #[inline]
    pub fn mean(sum: Rgb, n: u32) -> Rgb {
        if n == 0 {
            Rgb::BLACK
        } else {
            (Rgb::BLACK + sum) / n as f32
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiles_cover_the_image_exactly_once() {
        let tiles = Tile::grid(37, 20, 16);
        assert_eq!(tiles.len(), 3 * 2);
        assert_eq!(tiles.iter().map(Tile::area).sum::<usize>(), 37 * 20);
        assert_eq!(tiles.last().unwrap(), &Tile { x0: 32, y0: 16, x1: 37, y1: 20 });
    }

    #[test]
    fn film_averages_samples() {
        let mut f = Film::new(2, 1);
        let t = Tile { x0: 0, y0: 0, x1: 2, y1: 1 };
        f.add_tile(&t, &[Rgb::splat(2.0), Rgb::splat(4.0)], 2);
        assert_eq!(f.image().pixels, vec![Rgb::splat(1.0), Rgb::splat(2.0)]);
    }
}

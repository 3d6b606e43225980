//! Images, tiles and the film: per pixel, the running sum of its samples, their count and the
//! running sum of their squared luminance (for the error estimate), with a box filter.
//!
//! The one rule that makes progressive rendering exact: a pixel's sum is only ever continued,
//! never added to another partial sum. A pass over a tile takes the film's sums for the tile
//! ([`Film::tile_sums`]), adds samples `k = s0..s1` onto them one by one, in order
//! (`render::render_onto`), and puts them back ([`Film::store`]). So after any sequence of passes
//! the sum is the same sequence of f32 additions as one pass over all samples, and the image is,
//! to the bit, the one-pass image.

mod estimate;
mod image;
mod tile;

pub use estimate::{luminance, relative_variance, RELATIVE_ERROR_EPSILON};
pub use image::Image;
pub use tile::Tile;

use crate::math::Rgb;

pub mod tone;

/// The running sums of one tile's pixels, all with the same number of samples: what one pass of
/// the tile renderer continues (`render::render_onto`). Made fresh with [`TileSums::new`], taken
/// from a film with [`Film::tile_sums`], given back with [`Film::store`]. A front end without a
/// whole film (a Web Worker) keeps these for its tiles.
#[derive(Clone, Debug, PartialEq)]
pub struct TileSums {
    /// Which pixels.
    pub tile: Tile,
    /// Sum of each pixel's samples (linear RGB), in tile row order.
    pub sums: Vec<Rgb>,
    /// Sum of each pixel's squared sample luminance ([`luminance`]), in tile row order.
    pub squares: Vec<f32>,
    /// How many samples each pixel's sums hold; the next pass begins at sample index `samples`.
    pub samples: u32,
}

impl TileSums {
    /// Sums of no samples.
    pub fn new(tile: Tile) -> Self {
        let n = tile.area();
        TileSums { tile, sums: vec![Rgb::BLACK; n], squares: vec![0.0; n], samples: 0 }
    }

    /// The tile's pixels as 8-bit sRGB RGBA (alpha 255), row by row: each the mean
    /// [`Film::mean`] encoded by [`Rgb::to_srgb8`], the same bytes as the PNG of the image.
    pub fn rgba8(&self) -> Vec<u8> {
        self.rgba8_shown(&tone::Display::default())
    }

    /// As [`TileSums::rgba8`], each mean shown through `display` (exposure and tone map) first:
    /// the same bytes as the PNG a front end writes for the image.
    pub fn rgba8_shown(&self, display: &tone::Display) -> Vec<u8> {
        let identity = display.is_identity();
        let mut out = Vec::with_capacity(self.sums.len() * 4);
        for s in &self.sums {
            let m = Film::mean(*s, self.samples);
            let [r, g, b] = if identity { m } else { display.apply(m) }.to_srgb8();
            out.extend_from_slice(&[r, g, b, 255]);
        }
        out
    }
}

/// Per pixel: the sum of its samples, their count, and the sum of their squared luminance.
/// [`Film::image`] divides each sum by its count (a box filter).
///
/// Memory: 20 bytes a pixel (41 MB at 1920x1080), of which the sums' 12 become the image's
/// pixels in [`Film::into_image`] without a copy.
#[derive(Clone, Debug, PartialEq)]
pub struct Film {
    width: u32,
    height: u32,
    sums: Vec<Rgb>,
    squares: Vec<f32>,
    counts: Vec<u32>,
    /// False once [`Film::add_tile`] added sums without squares: the error is then unknown.
    squares_known: bool,
}

impl Film {
    /// An empty film of `width x height` pixels.
    pub fn new(width: u32, height: u32) -> Self {
        let n = width as usize * height as usize;
        Film {
            width,
            height,
            sums: vec![Rgb::BLACK; n],
            squares: vec![0.0; n],
            counts: vec![0; n],
            squares_known: true,
        }
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Whether `tile` is a rectangle inside the film (possibly empty).
    pub fn holds(&self, tile: &Tile) -> bool {
        tile.x0 <= tile.x1 && tile.y0 <= tile.y1 && tile.x1 <= self.width && tile.y1 <= self.height
    }

    /// The index of each row's first pixel of `tile` in the film, with the row's length.
    fn rows(&self, tile: &Tile) -> impl Iterator<Item = (usize, usize)> + '_ {
        let (w, x0, len) = (self.width as usize, tile.x0 as usize, tile.width() as usize);
        (tile.y0..tile.y1).map(move |y| (y as usize * w + x0, len))
    }

    /// A copy of the sums of `tile`, for a pass to continue. `None` when the tile is not inside
    /// the film or its pixels do not all have the same number of samples (tiles that cut across
    /// those of earlier passes).
    pub fn tile_sums(&self, tile: &Tile) -> Option<TileSums> {
        if !self.holds(tile) {
            return None;
        }
        let first = self.counts.get(tile.y0 as usize * self.width as usize + tile.x0 as usize);
        let samples = if tile.area() == 0 { 0 } else { *first? };
        let mut out = TileSums {
            tile: *tile,
            sums: Vec::with_capacity(tile.area()),
            squares: Vec::with_capacity(tile.area()),
            samples,
        };
        for (start, len) in self.rows(tile) {
            if self.counts[start..start + len].iter().any(|&c| c != samples) {
                return None;
            }
            out.sums.extend_from_slice(&self.sums[start..start + len]);
            out.squares.extend_from_slice(&self.squares[start..start + len]);
        }
        Some(out)
    }

    /// Puts a tile's sums (continued by a pass) back into the film, replacing what its pixels
    /// held. Returns false, changing nothing, when the tile is not inside the film or its
    /// vectors are not the tile's size.
    pub fn store(&mut self, t: &TileSums) -> bool {
        if !self.holds(&t.tile) || t.sums.len() != t.tile.area() || t.squares.len() != t.sums.len()
        {
            return false;
        }
        let mut src = 0;
        let rows: Vec<(usize, usize)> = self.rows(&t.tile).collect();
        for (start, len) in rows {
            self.sums[start..start + len].copy_from_slice(&t.sums[src..src + len]);
            self.squares[start..start + len].copy_from_slice(&t.squares[src..src + len]);
            self.counts[start..start + len].fill(t.samples);
            src += len;
        }
        true
    }

    /// Adds sums made elsewhere (`sums` in tile row order), each pixel having had `samples` more
    /// samples. Adding partial sums rounds differently from continuing them (see the module
    /// docs), and without the squares the error estimate is no longer known
    /// ([`Film::relative_error`] is `None` from then on).
    pub fn add_tile(&mut self, tile: &Tile, sums: &[Rgb], samples: u32) {
        debug_assert_eq!(sums.len(), tile.area());
        self.squares_known = false;
        let rows: Vec<(usize, usize)> = self.rows(tile).collect();
        for (row, (start, len)) in rows.into_iter().enumerate() {
            let src = &sums[row * len..(row + 1) * len];
            for (i, s) in src.iter().enumerate() {
                self.sums[start + i] += *s;
                self.counts[start + i] += samples;
            }
        }
    }

    /// The image so far: the mean of each pixel's samples, black where there are none.
    pub fn image(&self) -> Image {
        let pixels = self.sums.iter().zip(&self.counts).map(|(s, &n)| Film::mean(*s, n)).collect();
        Image { width: self.width, height: self.height, pixels }
    }

    /// [`Film::image`], made in place of the sums (no second buffer).
    pub fn into_image(self) -> Image {
        let mut pixels = self.sums;
        for (p, &n) in pixels.iter_mut().zip(&self.counts) {
            *p = Film::mean(*p, n);
        }
        Image { width: self.width, height: self.height, pixels }
    }

    /// The 8-bit sRGB RGBA (alpha 255) of the pixels of `tile`, row by row, as
    /// [`TileSums::rgba8`] and the PNG of [`Film::image`] encode them; `None` when the tile is
    /// not inside the film.
    pub fn rgba8_rect(&self, tile: &Tile) -> Option<Vec<u8>> {
        if !self.holds(tile) {
            return None;
        }
        let mut out = Vec::with_capacity(tile.area() * 4);
        for (start, len) in self.rows(tile) {
            for i in start..start + len {
                let [r, g, b] = Film::mean(self.sums[i], self.counts[i]).to_srgb8();
                out.extend_from_slice(&[r, g, b, 255]);
            }
        }
        Some(out)
    }

    /// The fewest and the most samples a pixel has (`(0, 0)` for an empty film).
    pub fn sample_range(&self) -> (u32, u32) {
        let min = self.counts.iter().copied().min().unwrap_or(0);
        let max = self.counts.iter().copied().max().unwrap_or(0);
        (min, max)
    }

    /// The pixel that `n` samples summing to `sum` give: exactly what [`Film::image`] shows
    /// (black when `n` is 0).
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

    fn whole(w: u32, h: u32) -> Tile {
        Tile { x0: 0, y0: 0, x1: w, y1: h }
    }

    #[test]
    fn film_averages_samples() {
        let mut f = Film::new(2, 1);
        f.add_tile(&whole(2, 1), &[Rgb::splat(2.0), Rgb::splat(4.0)], 2);
        assert_eq!(f.image().pixels, vec![Rgb::splat(1.0), Rgb::splat(2.0)]);
        assert_eq!(f.relative_error(), None, "added sums carry no squares");
    }

    #[test]
    fn stored_sums_come_back_and_make_the_image() {
        let mut f = Film::new(4, 3);
        let t = Tile { x0: 1, y0: 1, x1: 3, y1: 3 };
        let mut s = f.tile_sums(&t).expect("inside, all at 0 samples");
        assert_eq!(s, TileSums::new(t));
        s.sums = vec![Rgb::splat(3.0), Rgb::splat(6.0), Rgb::splat(0.0), Rgb::new(3.0, 0.0, 9.0)];
        s.squares = vec![9.0; 4];
        s.samples = 3;
        assert!(f.store(&s));
        assert_eq!(f.tile_sums(&t), Some(s.clone()));
        let img = f.image();
        assert_eq!(img.get(1, 1), Rgb::splat(1.0));
        assert_eq!(img.get(2, 2), Rgb::new(1.0, 0.0, 3.0));
        assert_eq!(img.get(0, 0), Rgb::BLACK);
        assert_eq!(f.clone().into_image(), img);
        assert_eq!(f.sample_range(), (0, 3));
    }

    #[test]
    fn tiles_that_cut_across_different_counts_or_leave_the_film_are_refused() {
        let mut f = Film::new(4, 2);
        let left = Tile { x0: 0, y0: 0, x1: 2, y1: 2 };
        let mut s = TileSums::new(left);
        s.samples = 1;
        assert!(f.store(&s));
        assert!(f.tile_sums(&whole(4, 2)).is_none(), "half at 1 sample, half at 0");
        assert!(f.tile_sums(&Tile { x0: 2, y0: 0, x1: 5, y1: 2 }).is_none(), "past the edge");
        assert!(f.rgba8_rect(&Tile { x0: 3, y0: 0, x1: 2, y1: 1 }).is_none(), "inverted");
        let mut wrong = TileSums::new(left);
        wrong.sums.pop();
        assert!(!f.store(&wrong), "a vector of the wrong size");
    }

    #[test]
    fn the_rgba_of_a_rectangle_is_the_image_encoded() {
        let mut f = Film::new(3, 2);
        let mut s = TileSums::new(whole(3, 2));
        s.sums = (0..6).map(|i| Rgb::new(i as f32 * 0.3, 0.5, 2.0 - i as f32 * 0.4)).collect();
        s.samples = 2;
        assert!(f.store(&s));
        let encoded: Vec<u8> = f.image().to_srgb8_rgba();
        assert_eq!(f.rgba8_rect(&whole(3, 2)).unwrap(), encoded);
        assert_eq!(s.rgba8(), encoded);
        let right = Tile { x0: 1, y0: 1, x1: 3, y1: 2 };
        assert_eq!(f.rgba8_rect(&right).unwrap(), encoded[16..24].to_vec());
    }
}

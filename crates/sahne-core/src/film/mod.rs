//! Images, tiles and the film: per pixel, the running sum of its samples, their count, the
//! running sum of their squared luminance (for the error estimate) and of their coverage
//! (alpha), and where a shadow catcher was seen its terms ([`CatcherSample`]), with a box filter.
//!
//! The one rule that makes progressive rendering exact: a pixel's sum is only ever continued,
//! never added to another partial sum. A pass over a tile takes the film's sums for the tile
//! ([`Film::tile_sums`]), adds samples `k = s0..s1` onto them one by one, in order
//! (`render::render_onto`), and puts them back ([`Film::store`]). So after any sequence of passes
//! the sum is the same sequence of f32 additions as one pass over all samples, and the image is,
//! to the bit, the one-pass image.

mod alpha;
mod estimate;
mod image;
mod tile;

pub use alpha::{straight_rgba8, unpremultiplied};
pub use estimate::{luminance, relative_variance, RELATIVE_ERROR_EPSILON};
pub use image::Image;
pub use tile::Tile;

use crate::integrator::CatcherSample;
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
    /// Sum of each pixel's sample coverage (alpha, in [0, 1] each), without the catcher's
    /// part, in tile row order.
    pub alpha: Vec<f32>,
    /// Sums of each pixel's shadow-catcher terms, in tile row order; empty while no sample of
    /// the tile met a catcher (then all are zero).
    pub catcher: Vec<CatcherSample>,
    /// How many samples each pixel's sums hold; the next pass begins at sample index `samples`.
    pub samples: u32,
}

impl TileSums {
    /// Sums of no samples.
    pub fn new(tile: Tile) -> Self {
        let n = tile.area();
        TileSums {
            tile,
            sums: vec![Rgb::BLACK; n],
            squares: vec![0.0; n],
            alpha: vec![0.0; n],
            catcher: Vec::new(),
            samples: 0,
        }
    }

    /// The mean colour (premultiplied by coverage, linear) and mean coverage of pixel `i` of
    /// the tile (row order), as [`Film::pixel`].
    #[inline]
    pub fn pixel(&self, i: usize) -> (Rgb, f32) {
        Film::resolve(self.sums[i], self.alpha[i], self.catcher.get(i), self.samples)
    }

    /// True when the vectors are the tile's size (the catcher's may be empty).
    pub fn is_well_formed(&self) -> bool {
        let n = self.tile.area();
        self.sums.len() == n
            && self.squares.len() == n
            && self.alpha.len() == n
            && (self.catcher.is_empty() || self.catcher.len() == n)
    }

    /// The tile's pixels as 8-bit sRGB RGBA, row by row: each the mean [`Film::pixel`] encoded
    /// by [`straight_rgba8`] (alpha 255 where the pixel is fully covered, as every pixel is
    /// on an opaque background), the same bytes as the PNG of the image.
    pub fn rgba8(&self) -> Vec<u8> {
        self.rgba8_shown(&tone::Display::default())
    }

    /// As [`TileSums::rgba8`], each mean shown through `display` (exposure and tone map) first:
    /// the same bytes as the PNG a front end writes for the image.
    pub fn rgba8_shown(&self, display: &tone::Display) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.sums.len() * 4);
        for i in 0..self.sums.len() {
            let (m, a) = self.pixel(i);
            out.extend_from_slice(&straight_rgba8(m, a, display));
        }
        out
    }
}

/// Per pixel: the sum of its samples, their count, the sum of their squared luminance, the sum
/// of their coverage, and the sums of the shadow catcher's terms where a sample met one.
/// [`Film::image`] divides each sum by its count (a box filter).
///
/// Memory: 24 bytes a pixel (50 MB at 1920x1080), of which the sums' 12 become the image's
/// pixels in [`Film::into_image`] without a copy; 40 more in a scene with a shadow catcher.
#[derive(Clone, Debug, PartialEq)]
pub struct Film {
    width: u32,
    height: u32,
    sums: Vec<Rgb>,
    squares: Vec<f32>,
    alpha: Vec<f32>,
    /// Empty while no sample met a shadow catcher.
    catcher: Vec<CatcherSample>,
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
            alpha: vec![0.0; n],
            catcher: Vec::new(),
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
        let catcher = !self.catcher.is_empty();
        let mut out = TileSums {
            tile: *tile,
            sums: Vec::with_capacity(tile.area()),
            squares: Vec::with_capacity(tile.area()),
            alpha: Vec::with_capacity(tile.area()),
            catcher: Vec::with_capacity(if catcher { tile.area() } else { 0 }),
            samples,
        };
        for (start, len) in self.rows(tile) {
            if self.counts[start..start + len].iter().any(|&c| c != samples) {
                return None;
            }
            out.sums.extend_from_slice(&self.sums[start..start + len]);
            out.squares.extend_from_slice(&self.squares[start..start + len]);
            out.alpha.extend_from_slice(&self.alpha[start..start + len]);
            if catcher {
                out.catcher.extend_from_slice(&self.catcher[start..start + len]);
            }
        }
        Some(out)
    }

    /// Puts a tile's sums (continued by a pass) back into the film, replacing what its pixels
    /// held. Returns false, changing nothing, when the tile is not inside the film or its
    /// vectors are not the tile's size.
    pub fn store(&mut self, t: &TileSums) -> bool {
        if !self.holds(&t.tile) || !t.is_well_formed() {
            return false;
        }
        if !t.catcher.is_empty() && self.catcher.is_empty() {
            self.catcher = vec![CatcherSample::default(); self.sums.len()];
        }
        let mut src = 0;
        let rows: Vec<(usize, usize)> = self.rows(&t.tile).collect();
        for (start, len) in rows {
            self.sums[start..start + len].copy_from_slice(&t.sums[src..src + len]);
            self.squares[start..start + len].copy_from_slice(&t.squares[src..src + len]);
            self.alpha[start..start + len].copy_from_slice(&t.alpha[src..src + len]);
            if !t.catcher.is_empty() {
                self.catcher[start..start + len].copy_from_slice(&t.catcher[src..src + len]);
            } else if !self.catcher.is_empty() {
                self.catcher[start..start + len].fill(CatcherSample::default());
            }
            self.counts[start..start + len].fill(t.samples);
            src += len;
        }
        true
    }

    /// Adds sums made elsewhere (`sums` in tile row order), each pixel having had `samples` more
    /// samples. Adding partial sums rounds differently from continuing them (see the module
    /// docs), and without the squares the error estimate is no longer known
    /// ([`Film::relative_error`] is `None` from then on). The samples count as fully covered.
    pub fn add_tile(&mut self, tile: &Tile, sums: &[Rgb], samples: u32) {
        debug_assert_eq!(sums.len(), tile.area());
        self.squares_known = false;
        let rows: Vec<(usize, usize)> = self.rows(tile).collect();
        for (row, (start, len)) in rows.into_iter().enumerate() {
            let src = &sums[row * len..(row + 1) * len];
            for (i, s) in src.iter().enumerate() {
                self.sums[start + i] += *s;
                self.alpha[start + i] += samples as f32;
                self.counts[start + i] += samples;
            }
        }
    }

    /// The image so far: the mean of each pixel's samples (premultiplied by its coverage, see
    /// [`Film::alpha`]; a shadow catcher's part included), black where there are none.
    pub fn image(&self) -> Image {
        let pixels = (0..self.sums.len()).map(|i| self.pixel(i).0).collect();
        Image { width: self.width, height: self.height, pixels }
    }

    /// [`Film::image`], made in place of the sums (no second buffer).
    pub fn into_image(self) -> Image {
        let mut pixels = self.sums;
        for (i, (p, &n)) in pixels.iter_mut().zip(&self.counts).enumerate() {
            *p = Film::resolve(*p, 0.0, self.catcher.get(i), n).0;
        }
        Image { width: self.width, height: self.height, pixels }
    }

    /// The mean coverage (alpha in [0, 1]) of each pixel, row by row: 1 where every sample met
    /// something (every pixel, on an opaque background), 0 where all escaped to a transparent
    /// one, and 1 where there are no samples (as the opaque black of [`Film::image`]).
    pub fn alpha(&self) -> Vec<f32> {
        (0..self.sums.len()).map(|i| self.pixel(i).1).collect()
    }

    /// True when every pixel is fully covered ([`Film::alpha`] all 1): the picture needs no
    /// alpha channel.
    pub fn is_opaque(&self) -> bool {
        (0..self.sums.len()).all(|i| self.pixel(i).1 >= 1.0)
    }

    /// The mean colour (premultiplied, linear) and mean coverage of pixel `i` (row order).
    #[inline]
    pub fn pixel(&self, i: usize) -> (Rgb, f32) {
        Film::resolve(self.sums[i], self.alpha[i], self.catcher.get(i), self.counts[i])
    }

    /// A pixel's mean colour and coverage from its sums of `n` samples: `sum` and `alpha`
    /// without the catcher, and the catcher's terms ([`CatcherSample::colour`] and
    /// [`CatcherSample::alpha`] of their sums). Exactly [`Film::mean`] of `sum` without a
    /// catcher; coverage 1 when `n` is 0.
    #[inline]
    pub fn resolve(sum: Rgb, alpha: f32, catcher: Option<&CatcherSample>, n: u32) -> (Rgb, f32) {
        if n == 0 {
            return (Rgb::BLACK, 1.0);
        }
        match catcher {
            None => (Film::mean(sum, n), alpha / n as f32),
            Some(c) => (Film::mean(sum + c.colour(), n), (alpha + c.alpha()) / n as f32),
        }
    }

    /// The 8-bit sRGB RGBA of the pixels of `tile`, row by row, as [`TileSums::rgba8`] and the
    /// PNG of [`Film::image`] encode them (straight alpha); `None` when the tile is not inside
    /// the film.
    pub fn rgba8_rect(&self, tile: &Tile) -> Option<Vec<u8>> {
        if !self.holds(tile) {
            return None;
        }
        let mut out = Vec::with_capacity(tile.area() * 4);
        for (start, len) in self.rows(tile) {
            for i in start..start + len {
                let (m, a) = self.pixel(i);
                out.extend_from_slice(&straight_rgba8(m, a, &tone::Display::default()));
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
        s.alpha = vec![2.0; 6];
        s.samples = 2;
        assert!(f.store(&s));
        assert!(f.is_opaque());
        let encoded: Vec<u8> = f.image().to_srgb8_rgba();
        assert_eq!(f.rgba8_rect(&whole(3, 2)).unwrap(), encoded);
        assert_eq!(s.rgba8(), encoded);
        let right = Tile { x0: 1, y0: 1, x1: 3, y1: 2 };
        assert_eq!(f.rgba8_rect(&right).unwrap(), encoded[16..24].to_vec());
    }

    #[test]
    fn coverage_is_the_mean_alpha_and_the_bytes_carry_it_straight() {
        let mut f = Film::new(3, 1);
        let mut s = TileSums::new(whole(3, 1));
        // 4 samples: all covered, half covered (two samples of 0.4 each), none covered
        s.sums = vec![Rgb::splat(2.0), Rgb::splat(0.8), Rgb::BLACK];
        s.alpha = vec![4.0, 2.0, 0.0];
        s.samples = 4;
        assert!(f.store(&s));
        assert_eq!(f.alpha(), vec![1.0, 0.5, 0.0]);
        assert!(!f.is_opaque());
        assert_eq!(f.image().pixels[1], Rgb::splat(0.2), "premultiplied");
        let bytes = f.rgba8_rect(&whole(3, 1)).unwrap();
        let [r, g, b] = Rgb::splat(0.4).to_srgb8();
        assert_eq!(&bytes[4..8], &[r, g, b, 128], "straight colour, alpha 0.5");
        assert_eq!(&bytes[8..12], &[0, 0, 0, 0]);
        assert_eq!(s.rgba8(), bytes);
        assert_eq!(f.tile_sums(&whole(3, 1)), Some(s));
    }

    #[test]
    fn catcher_sums_make_the_shadow_ratio_of_the_whole_pixel() {
        let mut f = Film::new(2, 1);
        let mut s = TileSums::new(whole(2, 1));
        // pixel 0: 2 samples on the catcher, behind it grey 0.5; light 3 of 4 gets through
        // pixel 1: 1 sample on the model (colour 1, covered), 1 on the catcher, unshadowed
        s.sums = vec![Rgb::BLACK, Rgb::splat(1.0)];
        s.alpha = vec![2.0, 2.0];
        let c = |behind: f32, with: f32, without: f32| CatcherSample {
            behind: Rgb::splat(behind),
            with: Rgb::splat(with),
            without: Rgb::splat(without),
            matte: 0.0,
        };
        s.catcher = vec![c(1.0, 3.0, 4.0), c(0.5, 2.0, 2.0)];
        s.samples = 2;
        assert!(f.store(&s));
        assert_eq!(f.image().pixels, vec![Rgb::splat(0.375), Rgb::splat(0.75)]);
        assert_eq!(f.clone().into_image(), f.image());
        assert_eq!(f.alpha(), vec![1.0, 1.0]);
        // a tile stored back without catcher sums clears them
        let mut plain = TileSums::new(whole(2, 1));
        plain.alpha = vec![1.0; 2];
        plain.samples = 1;
        assert!(f.store(&plain));
        assert_eq!(f.image().pixels, vec![Rgb::BLACK; 2]);
    }
}

//! MIP pyramids of texture images (Williams, "Pyramidal Parametrics", SIGGRAPH 1983): each
//! level the area average of the one below at half its size, down to one texel, and the
//! bilinear lookup of one level that trilinear and EWA filtering are made of.
//!
//! Level 0 is the image itself and is never copied: a [`Grid`] reads it where it is (the
//! linear [`Image`] of colour slots, the stored bytes of data slots). Levels 1 and up are kept
//! in a [`Pyramid`].

use std::ops::{Add, Mul};

use glam::{Vec2, Vec4};

use super::Wrap;
use crate::film::Image;
use crate::math::Rgb;

/// A texel value that levels can average: linear colour, or four stored channels.
pub trait Texel: Copy + Add<Output = Self> + Mul<f32, Output = Self> + Send + Sync {
    /// The value of no texel (the start of a sum).
    const ZERO: Self;
}

impl Texel for Rgb {
    const ZERO: Self = Rgb::BLACK;
}

impl Texel for Vec4 {
    const ZERO: Self = Vec4::ZERO;
}

/// A rectangle of texels, rows from the top: one level of a pyramid.
pub trait Grid<T> {
    /// Width and height in texels, each at least 1.
    fn size(&self) -> (u32, u32);
    /// The texel at column `x < width`, row `y < height`.
    fn get(&self, x: u32, y: u32) -> T;
}

impl Grid<Rgb> for Image {
    #[inline]
    fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }
    #[inline]
    fn get(&self, x: u32, y: u32) -> Rgb {
        Image::get(self, x, y)
    }
}

/// The stored RGBA bytes of a data texture, read as level 0: each channel in [0, 255] (not
/// divided by 255, so that a bilinear lookup rounds exactly as [`super::TextureData::raw_at`]).
#[derive(Clone, Copy, Debug)]
pub struct RawGrid<'a> {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// `width * height` texels.
    pub texels: &'a [[u8; 4]],
}

impl Grid<Vec4> for RawGrid<'_> {
    #[inline]
    fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }
    #[inline]
    fn get(&self, x: u32, y: u32) -> Vec4 {
        let [r, g, b, a] = self.texels[y as usize * self.width as usize + x as usize];
        Vec4::new(r as f32, g as f32, b as f32, a as f32)
    }
}

/// One level above the image: its size and texels, rows from the top.
#[derive(Clone, Debug, PartialEq)]
pub struct Level<T> {
    /// Width in texels, at least 1.
    pub width: u32,
    /// Height in texels, at least 1.
    pub height: u32,
    /// `width * height` texels.
    pub texels: Vec<T>,
}

impl<T: Texel> Grid<T> for Level<T> {
    #[inline]
    fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }
    #[inline]
    fn get(&self, x: u32, y: u32) -> T {
        self.texels[y as usize * self.width as usize + x as usize]
    }
}

/// The levels above an image of `base` texels: level `k` (k >= 1) is `above[k - 1]`, of size
/// `max(1, floor(n / 2))` of the level below along each axis, until both sides are 1.
#[derive(Clone, Debug, PartialEq)]
pub struct Pyramid<T> {
    /// The size of level 0 (the image).
    pub base: (u32, u32),
    /// Levels 1, 2, ...: each the area average of the one below.
    pub above: Vec<Level<T>>,
}

/// The source texels and weights of output texel `i` when `n` texels shrink to
/// `max(1, floor(n / 2))`: a box filter over exactly the interval the output texel covers, so
/// that the mean is kept. An even `n` averages pairs; an odd `n > 1` spreads each output over
/// three texels with weights `((m - i) / n, m / n, (i + 1) / n)`, `m = (n - 1) / 2` (the exact
/// area weights of a box of width `n / m`; each source texel then weighs `m / n` in all, as
/// every output does `1`).
fn taps(n: u32, i: u32) -> [(u32, f32); 3] {
    if n <= 1 {
        [(0, 1.0), (0, 0.0), (0, 0.0)]
    } else if n % 2 == 0 {
        [(2 * i, 0.5), (2 * i + 1, 0.5), (2 * i, 0.0)]
    } else {
        let (m, nf) = ((n - 1) / 2, n as f32);
        [(2 * i, (m - i) as f32 / nf), (2 * i + 1, m as f32 / nf), (2 * i + 2, (i + 1) as f32 / nf)]
    }
}

/// The level above `g`: half its size (rounded down, at least 1) along each axis, every texel
/// the area average of the texels it covers (separable: along x, then along y).
pub fn downsample<T: Texel>(g: &impl Grid<T>) -> Level<T> {
    let (w, h) = g.size();
    let (w2, h2) = ((w / 2).max(1), (h / 2).max(1));
    let mut rows = Vec::with_capacity(w2 as usize * h as usize);
    for y in 0..h {
        for x in 0..w2 {
            let mut s = T::ZERO;
            for (sx, wt) in taps(w, x) {
                if wt > 0.0 {
                    s = s + g.get(sx, y) * wt;
                }
            }
            rows.push(s);
        }
    }
    let mut texels = Vec::with_capacity(w2 as usize * h2 as usize);
    for y in 0..h2 {
        for x in 0..w2 {
            let mut s = T::ZERO;
            for (sy, wt) in taps(h, y) {
                if wt > 0.0 {
                    s = s + rows[sy as usize * w2 as usize + x as usize] * wt;
                }
            }
            texels.push(s);
        }
    }
    Level { width: w2, height: h2, texels }
}

impl<T: Texel> Pyramid<T> {
    /// The pyramid above `image`: levels down to 1 x 1. Empty for an empty image.
    pub fn build(image: &impl Grid<T>) -> Pyramid<T> {
        let base = image.size();
        let mut above: Vec<Level<T>> = Vec::new();
        if base.0 == 0 || base.1 == 0 {
            return Pyramid { base, above };
        }
        let (mut w, mut h) = base;
        while w > 1 || h > 1 {
            let next = match above.last() {
                None => downsample(image),
                Some(l) => downsample(l),
            };
            (w, h) = (next.width, next.height);
            above.push(next);
        }
        Pyramid { base, above }
    }

    /// The number of levels, the image included.
    pub fn levels(&self) -> usize {
        1 + self.above.len()
    }
}

/// The bilinear lookup of level `g` at image coordinates `st` (after the texture's map; `(0, 0)`
/// the bottom-left corner, `(1, 1)` the top-right, texel centres at half-integers of the level's
/// size) with the wrap modes along s and t. `None` when `st` is not finite or the level empty.
/// The same arithmetic, in the same order, as the lookups of level 0 always had.
#[inline]
pub fn bilerp<T: Texel>(g: &impl Grid<T>, wrap: [Wrap; 2], st: Vec2) -> Option<T> {
    let (w, h) = g.size();
    let (w, h) = (w as i64, h as i64);
    if w == 0 || h == 0 {
        return None;
    }
    let [wu, wv] = wrap;
    let x = wu.apply(st.x) * w as f32 - 0.5;
    let y = (1.0 - wv.apply(st.y)) * h as f32 - 0.5;
    if !(x.is_finite() && y.is_finite()) {
        return None;
    }
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let texel = |i: i64, j: i64| g.get(wu.texel(i, w) as u32, wv.texel(j, h) as u32);
    let (i, j) = (x0 as i64, y0 as i64);
    let top = texel(i, j) * (1.0 - fx) + texel(i + 1, j) * fx;
    let bottom = texel(i, j + 1) * (1.0 - fx) + texel(i + 1, j + 1) * fx;
    Some(top * (1.0 - fy) + bottom * fy)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checker(w: u32, h: u32) -> Image {
        let px = (0..h)
            .flat_map(|y| {
                (0..w).map(move |x| if (x + y) % 2 == 0 { Rgb::WHITE } else { Rgb::BLACK })
            })
            .collect();
        Image::from_pixels(w, h, px)
    }

    fn mean<T: Texel>(g: &impl Grid<T>) -> T {
        let (w, h) = g.size();
        let mut s = T::ZERO;
        for y in 0..h {
            for x in 0..w {
                s = s + g.get(x, y);
            }
        }
        s * (1.0 / (w * h) as f32)
    }

    #[test]
    fn levels_halve_each_side_rounding_down_until_one_texel() {
        let p = Pyramid::build(&Image::new(37, 10));
        let sizes: Vec<(u32, u32)> = p.above.iter().map(|l| (l.width, l.height)).collect();
        assert_eq!(sizes, vec![(18, 5), (9, 2), (4, 1), (2, 1), (1, 1)]);
        assert_eq!(p.levels(), 6);
        assert_eq!(Pyramid::build(&Image::new(1, 1)).levels(), 1);
        assert_eq!(Pyramid::build(&Image::new(1, 8)).above.len(), 3);
    }

    #[test]
    fn a_constant_image_stays_the_same_constant_at_every_level() {
        let c = Rgb::new(0.3, 0.55, 0.9);
        let img = Image::from_pixels(13, 7, vec![c; 13 * 7]);
        for l in &Pyramid::build(&img).above {
            for t in &l.texels {
                assert!((t.r - c.r).abs() < 1e-6 && (t.g - c.g).abs() < 1e-6, "{t:?}");
                assert!((t.b - c.b).abs() < 1e-6, "{t:?}");
            }
        }
    }

    #[test]
    fn a_checkerboards_mean_is_kept_at_every_level_of_any_size() {
        for (w, h) in [(16, 16), (15, 9), (7, 64), (33, 1)] {
            let img = checker(w, h);
            let m0 = mean(&img);
            let p = Pyramid::build(&img);
            for (k, l) in p.above.iter().enumerate() {
                let m = mean(l);
                assert!((m.g - m0.g).abs() < 1e-5, "{w}x{h} level {}: {} vs {}", k + 1, m.g, m0.g);
            }
            // a power-of-two checker averages to exactly grey one level up
            if w % 2 == 0 && h % 2 == 0 {
                assert!(p.above[0].texels.iter().all(|t| (t.g - 0.5).abs() < 1e-6));
            }
        }
    }

    #[test]
    fn raw_levels_average_stored_bytes() {
        let texels = [[0, 10, 255, 255], [255, 30, 255, 0], [0, 50, 255, 255], [255, 70, 255, 0]];
        let g = RawGrid { width: 2, height: 2, texels: &texels };
        let p = Pyramid::build(&g);
        assert_eq!(p.above[0].texels, vec![Vec4::new(127.5, 40.0, 255.0, 127.5)]);
    }

    #[test]
    fn bilerp_interpolates_between_texel_centres_and_wraps() {
        let img = Image::from_pixels(2, 1, vec![Rgb::BLACK, Rgb::WHITE]);
        let at = |s: f32, wrap| bilerp(&img, [wrap, Wrap::Repeat], Vec2::new(s, 0.5)).unwrap().g;
        assert_eq!(at(0.25, Wrap::Repeat), 0.0);
        assert_eq!(at(0.5, Wrap::Repeat), 0.5);
        // between the last and the first texel: repeat blends, clamp keeps the edge
        assert_eq!(at(1.0, Wrap::Repeat), 0.5);
        assert_eq!(at(0.999, Wrap::Clamp), 1.0);
        assert!(bilerp(&img, [Wrap::Repeat; 2], Vec2::new(f32::NAN, 0.0)).is_none());
    }
}

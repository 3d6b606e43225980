//! Textures: what a material's colour is at a surface point.

use std::sync::Arc;

use glam::{Vec2, Vec3};

use crate::film::Image;
use crate::math::Rgb;

/// Keeps a floor lying exactly on a cube face of a checker on one colour (see the format).
const CHECKER_EPSILON: f32 = 1e-6;

/// A colour that may vary over a surface.
#[derive(Clone, Debug, PartialEq)]
pub enum Texture {
    /// One colour everywhere.
    Constant(Rgb),
    /// The format's 3D checker of cubes of side `scale`, in world space: `even` where
    /// `floor(x/scale + e) + floor(y/scale + e) + floor(z/scale + e)` is even, `e = 1e-6`.
    Checker {
        /// Colour of the even cubes.
        even: Rgb,
        /// Colour of the odd cubes.
        odd: Rgb,
        /// Side of a cube, > 0.
        scale: f32,
    },
    /// An image looked up with the surface's (u, v), tiled, bilinearly filtered in linear RGB.
    /// `v = 0` is the bottom row of the image, as in OBJ and most modelling tools.
    Image {
        /// Decoded texels, linear RGB.
        image: Arc<Image>,
        /// How many times the image repeats per unit of (u, v).
        scale: Vec2,
    },
}

impl Texture {
    /// True when [`Texture::eval`] reads the texture coordinates.
    pub fn needs_uv(&self) -> bool {
        matches!(self, Texture::Image { .. })
    }

    /// The colour at world point `p` with texture coordinates `uv`.
    #[inline]
    pub fn eval(&self, p: Vec3, uv: Vec2) -> Rgb {
        match self {
            Texture::Constant(c) => *c,
            Texture::Checker { even, odd, scale } => {
                let q = p / *scale + Vec3::splat(CHECKER_EPSILON);
                let sum = q.x.floor() as i64 + q.y.floor() as i64 + q.z.floor() as i64;
                if sum.rem_euclid(2) == 0 {
                    *even
                } else {
                    *odd
                }
            }
            Texture::Image { image, scale } => bilinear(image, uv * *scale),
        }
    }
}

fn bilinear(img: &Image, uv: Vec2) -> Rgb {
    let (w, h) = (img.width as i64, img.height as i64);
    if w == 0 || h == 0 {
        return Rgb::BLACK;
    }
    let x = uv.x.rem_euclid(1.0) * w as f32 - 0.5;
    let y = (1.0 - uv.y.rem_euclid(1.0)) * h as f32 - 0.5;
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let texel = |i: i64, j: i64| img.get(i.rem_euclid(w) as u32, j.rem_euclid(h) as u32);
    let (i, j) = (x0 as i64, y0 as i64);
    let top = texel(i, j) * (1.0 - fx) + texel(i + 1, j) * fx;
    let bottom = texel(i, j + 1) * (1.0 - fx) + texel(i + 1, j + 1) * fx;
    top * (1.0 - fy) + bottom * fy
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checker_is_even_at_origin_and_alternates() {
        let t = Texture::Checker { even: Rgb::WHITE, odd: Rgb::BLACK, scale: 1.0 };
        assert_eq!(t.eval(Vec3::new(0.5, 0.0, 0.5), Vec2::ZERO), Rgb::WHITE);
        assert_eq!(t.eval(Vec3::new(1.5, 0.0, 0.5), Vec2::ZERO), Rgb::BLACK);
        assert_eq!(t.eval(Vec3::new(-0.5, 0.0, 0.5), Vec2::ZERO), Rgb::BLACK);
        // a floor exactly on y = 0 does not flicker between y = -0 and y = +0
        assert_eq!(t.eval(Vec3::new(0.5, -1e-9, 0.5), Vec2::ZERO), Rgb::WHITE);
    }

    #[test]
    fn image_lookup_wraps_and_flips_v() {
        let img = Image::from_pixels(
            2,
            2,
            vec![Rgb::WHITE, Rgb::BLACK, Rgb::splat(0.5), Rgb::splat(0.25)],
        );
        let t = Texture::Image { image: Arc::new(img), scale: Vec2::ONE };
        // top-left texel is at v near 1
        assert_eq!(t.eval(Vec3::ZERO, Vec2::new(0.25, 0.75)), Rgb::WHITE);
        assert_eq!(t.eval(Vec3::ZERO, Vec2::new(1.25, -0.25)), Rgb::WHITE);
        assert_eq!(t.eval(Vec3::ZERO, Vec2::new(0.75, 0.25)), Rgb::splat(0.25));
    }
}

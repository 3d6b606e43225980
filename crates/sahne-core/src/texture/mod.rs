//! Textures: what a material's colour is at a surface point.

use std::sync::Arc;

use glam::{Affine2, Mat2, Vec2, Vec3};

use crate::film::Image;
use crate::math::Rgb;

mod data;
mod ewa;
mod filter;
mod mip;
pub mod noise;
mod pattern;
mod see_through;
pub use data::{TextureData, TextureSlot};
pub use ewa::MAX_ANISOTROPY;
pub use filter::{FilterMode, Filtering, PyramidRequests, Pyramids, UvFootprint};
pub use mip::{bilerp, downsample, Grid, Level, Pyramid, RawGrid, Texel};
#[cfg(test)]
pub(crate) use pattern::grey;
pub use pattern::{Colors, Pattern, SolidBump, SolidPattern, Turbulence, Wave, BUMP_SCALE};
pub use see_through::SeeThrough;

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
    /// A solid pattern of the point in 3D (POV-Ray's pattern pigments).
    Pattern(Arc<SolidPattern>),
    /// An image looked up through an affine map of (u, v) and per-axis wrap modes (glTF's
    /// samplers and `KHR_texture_transform`), bilinearly filtered in linear RGB. The same
    /// convention as [`Texture::Image`]: after the map, `v = 0` is the bottom row.
    MappedImage {
        /// Decoded texels, linear RGB.
        image: Arc<Image>,
        /// The map and wrap modes.
        map: UvMap,
    },
}

/// What an image lookup does with a coordinate outside [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Wrap {
    /// Tiles the image (the default).
    #[default]
    Repeat,
    /// Repeats the edge texels.
    Clamp,
    /// Tiles the image, every other copy mirrored.
    Mirror,
}

impl Wrap {
    /// The coordinate taken into [0, 1].
    #[inline]
    pub(crate) fn apply(self, x: f32) -> f32 {
        match self {
            Wrap::Repeat => x.rem_euclid(1.0),
            Wrap::Clamp => x.clamp(0.0, 1.0),
            Wrap::Mirror => {
                let t = x.rem_euclid(2.0);
                if t > 1.0 {
                    2.0 - t
                } else {
                    t
                }
            }
        }
    }

    /// A texel index taken into `0..n`.
    #[inline]
    pub(crate) fn texel(self, i: i64, n: i64) -> i64 {
        match self {
            Wrap::Repeat => i.rem_euclid(n),
            Wrap::Clamp => i.clamp(0, n - 1),
            Wrap::Mirror => {
                let t = i.rem_euclid(2 * n);
                if t >= n {
                    2 * n - 1 - t
                } else {
                    t
                }
            }
        }
    }
}

/// An affine map of texture coordinates, `uv' = matrix * uv`, and the wrap modes of the lookup
/// along u and v.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UvMap {
    /// The map from surface (u, v) to image (u, v).
    pub matrix: Affine2,
    /// Wrap modes along u and along v.
    pub wrap: [Wrap; 2],
}

impl Default for UvMap {
    fn default() -> Self {
        UvMap { matrix: Affine2::IDENTITY, wrap: [Wrap::Repeat; 2] }
    }
}

impl Texture {
    /// True when [`Texture::eval`] reads the texture coordinates.
    pub fn needs_uv(&self) -> bool {
        matches!(self, Texture::Image { .. } | Texture::MappedImage { .. })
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
            Texture::MappedImage { image, map } => mapped(image, map, uv),
            Texture::Pattern(pat) => pat.eval(p),
        }
    }

    /// The colour at `p`, `uv`, an image filtered over footprint `fp` with `f`'s pyramid of it
    /// (the texture's scale or map applied to the footprint too). Exactly [`Texture::eval`]
    /// without a footprint, without filtering, or for an image without a pyramid.
    #[inline]
    pub fn eval_filtered(&self, p: Vec3, uv: Vec2, fp: UvFootprint, f: &Filtering) -> Rgb {
        if fp.is_none() || f.mode == FilterMode::Bilinear {
            return self.eval(p, uv);
        }
        let (image, wrap, st, dst) = match self {
            Texture::Image { image, scale } => {
                (image, [Wrap::Repeat; 2], uv * *scale, fp.mapped(Mat2::from_diagonal(*scale)))
            }
            Texture::MappedImage { image, map } => {
                (image, map.wrap, map.matrix.transform_point2(uv), fp.mapped(map.matrix.matrix2))
            }
            _ => return self.eval(p, uv),
        };
        match f.pyramids.colour(image) {
            Some(pyr) => {
                filter::filtered(&**image, pyr, f.mode, wrap, st, dst).unwrap_or(Rgb::BLACK)
            }
            None => self.eval(p, uv),
        }
    }

    /// Asks for the pyramids of the images this texture reads.
    pub fn request_pyramids(&self, req: &mut PyramidRequests) {
        match self {
            Texture::Image { image, .. } | Texture::MappedImage { image, .. } => req.colour(image),
            Texture::Constant(_) | Texture::Checker { .. } | Texture::Pattern(_) => {}
        }
    }
}

pub(crate) fn mapped(img: &Image, map: &UvMap, uv: Vec2) -> Rgb {
    mip::bilerp(img, map.wrap, map.matrix.transform_point2(uv)).unwrap_or(Rgb::BLACK)
}

/// The bilinear lookup of `img` repeated in both directions (the format's `scale`d image).
fn bilinear(img: &Image, uv: Vec2) -> Rgb {
    mip::bilerp(img, [Wrap::Repeat; 2], uv).unwrap_or(Rgb::BLACK)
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

    #[test]
    fn mapped_image_applies_its_map_and_clamps_or_mirrors() {
        let img = Image::from_pixels(
            2,
            2,
            vec![Rgb::WHITE, Rgb::BLACK, Rgb::splat(0.5), Rgb::splat(0.25)],
        );
        let image = Arc::new(img);
        let shift = UvMap {
            matrix: Affine2::from_translation(Vec2::new(0.5, 0.0)),
            wrap: [Wrap::Repeat; 2],
        };
        let t = Texture::MappedImage { image: image.clone(), map: shift };
        assert!(t.needs_uv());
        // (0.25, 0.75) moves to (0.75, 0.75): the top-right texel
        assert_eq!(t.eval(Vec3::ZERO, Vec2::new(0.25, 0.75)), Rgb::BLACK);
        let clamp = UvMap { matrix: Affine2::IDENTITY, wrap: [Wrap::Clamp; 2] };
        let t = Texture::MappedImage { image: image.clone(), map: clamp };
        assert_eq!(t.eval(Vec3::ZERO, Vec2::new(-3.0, 5.0)), Rgb::WHITE);
        assert_eq!(t.eval(Vec3::ZERO, Vec2::new(7.0, -2.0)), Rgb::splat(0.25));
        let mirror = UvMap { matrix: Affine2::IDENTITY, wrap: [Wrap::Mirror; 2] };
        let t = Texture::MappedImage { image, map: mirror };
        // u = 1.25 mirrors back to 0.75
        assert_eq!(t.eval(Vec3::ZERO, Vec2::new(1.25, 0.75)), Rgb::BLACK);
    }
}

//! Elliptically weighted averaging of a pyramid's texels (Greene and Heckbert, "Creating Raster
//! Omnimax Images from Multiple Perspective Views Using the Elliptical Weighted Average Filter",
//! IEEE CG&A 1986; Heckbert's 1989 thesis, section 3.5): a Gaussian over the ellipse whose axes
//! are the footprint's two sides, on the level where the ellipse's minor axis spans one to two
//! texels, blended between two levels. The structure of pbrt-v4's `MIPMap` EWA lookup (Pharr,
//! Jakob and Humphreys, "Physically Based Rendering", 4th ed., section 10.4.4): at most
//! [`MAX_ANISOTROPY`] to one, a unit reconstruction filter added to the ellipse, the Gaussian
//! `exp(-2 r^2) - exp(-2)` of the ellipse's radius `r` in [0, 1).

use glam::Vec2;

use super::filter::{in_texels, level, UvFootprint};
use super::mip::{bilerp, Grid, Pyramid, Texel};
use super::Wrap;

/// The longest ratio of the ellipse's axes: a longer ellipse has its minor axis widened (and the
/// lookup moves up the pyramid), which bounds the texels one lookup reads.
pub const MAX_ANISOTROPY: f32 = 8.0;

/// The Gaussian's falloff: `exp(-ALPHA r^2)`.
const ALPHA: f32 = 2.0;

/// The EWA lookup at image coordinates `st` with footprint `dst` (both after the texture's map).
pub(crate) fn ewa<T: Texel, G: Grid<T>>(
    base: &G,
    pyramid: &Pyramid<T>,
    wrap: [Wrap; 2],
    st: Vec2,
    dst: UvFootprint,
) -> Option<T> {
    if !(st.is_finite() && dst.duvdx.is_finite() && dst.duvdy.is_finite()) {
        return bilerp(base, wrap, st);
    }
    // texel units of level 0, rows downwards (the image's t runs up)
    let (a, b) = in_texels(pyramid.base, dst);
    let (mut major, mut minor) = (Vec2::new(a.x, -a.y), Vec2::new(b.x, -b.y));
    if major.length_squared() < minor.length_squared() {
        std::mem::swap(&mut major, &mut minor);
    }
    let (long, mut short) = (major.length(), minor.length());
    if short * MAX_ANISOTROPY < long && short > 0.0 {
        let widen = long / (short * MAX_ANISOTROPY);
        minor *= widen;
        short *= widen;
    }
    // magnified (the whole footprint within a texel), or of no area (unknown, or seen exactly
    // edge-on): the finest level, bilinearly, never blurred more than the footprint
    if short == 0.0 || long <= 1.0 {
        return bilerp(base, wrap, st);
    }
    let lod = short.log2().max(0.0);
    let top = pyramid.above.len();
    if lod >= top as f32 {
        return bilerp(&level(base, pyramid, top), wrap, st);
    }
    let k = lod.floor();
    let f = lod - k;
    let k = k as usize;
    let lo = ewa_level(&level(base, pyramid, k), pyramid.base, wrap, st, major, minor)?;
    if f == 0.0 {
        return Some(lo);
    }
    let hi = ewa_level(&level(base, pyramid, k + 1), pyramid.base, wrap, st, major, minor)?;
    Some(lo * (1.0 - f) + hi * f)
}

/// The Gaussian-weighted average over one level of the ellipse with axes `major` and `minor`
/// (texels of level 0, of size `base`) centred at image coordinates `st`.
fn ewa_level<T: Texel>(
    g: &impl Grid<T>,
    base: (u32, u32),
    wrap: [Wrap; 2],
    st: Vec2,
    major: Vec2,
    minor: Vec2,
) -> Option<T> {
    let (w, h) = g.size();
    let scale = Vec2::new(w as f32 / base.0 as f32, h as f32 / base.1 as f32);
    let (d0, d1) = (major * scale, minor * scale);
    let [wu, wv] = wrap;
    let cx = wu.apply(st.x) * w as f32 - 0.5;
    let cy = (1.0 - wv.apply(st.y)) * h as f32 - 0.5;
    // the implicit ellipse A x^2 + B x y + C y^2 < 1 of axes d0 and d1, widened by one texel
    // (Heckbert 1989, eq. 3.10 with the reconstruction filter's unit variance)
    let mut ea = d0.y * d0.y + d1.y * d1.y + 1.0;
    let mut eb = -2.0 * (d0.x * d0.y + d1.x * d1.y);
    let mut ec = d0.x * d0.x + d1.x * d1.x + 1.0;
    let inv_f = 1.0 / (ea * ec - eb * eb * 0.25);
    if !inv_f.is_finite() {
        return bilerp(g, wrap, st);
    }
    ea *= inv_f;
    eb *= inv_f;
    ec *= inv_f;
    // the ellipse's bounding box
    let det = 4.0 * ea * ec - eb * eb;
    let inv_det = 1.0 / det;
    let (su, sv) = ((det * ec).sqrt(), (ea * det).sqrt());
    let (x0, x1) = ((cx - 2.0 * inv_det * su).ceil(), (cx + 2.0 * inv_det * su).floor());
    let (y0, y1) = ((cy - 2.0 * inv_det * sv).ceil(), (cy + 2.0 * inv_det * sv).floor());
    if !(x0.is_finite() && x1.is_finite() && y0.is_finite() && y1.is_finite()) {
        return bilerp(g, wrap, st);
    }
    let floor = (-ALPHA).exp();
    let (mut sum, mut weights) = (T::ZERO, 0.0f32);
    let (wi, hi) = (w as i64, h as i64);
    for y in y0 as i64..=y1 as i64 {
        let dy = y as f32 - cy;
        for x in x0 as i64..=x1 as i64 {
            let dx = x as f32 - cx;
            let r2 = ea * dx * dx + eb * dx * dy + ec * dy * dy;
            if r2 < 1.0 {
                let weight = (-ALPHA * r2).exp() - floor;
                sum = sum + g.get(wu.texel(x, wi) as u32, wv.texel(y, hi) as u32) * weight;
                weights += weight;
            }
        }
    }
    if weights > 0.0 {
        Some(sum * (1.0 / weights))
    } else {
        bilerp(g, wrap, st)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::film::Image;
    use crate::math::Rgb;

    /// Vertical stripes one texel wide, black and white, 64 x 64.
    fn stripes() -> Image {
        let px =
            (0..64 * 64).map(|i| if (i % 64) % 2 == 0 { Rgb::WHITE } else { Rgb::BLACK }).collect();
        Image::from_pixels(64, 64, px)
    }

    fn at(img: &Image, p: &Pyramid<Rgb>, st: Vec2, dx: Vec2, dy: Vec2) -> Rgb {
        let fp = UvFootprint { duvdx: dx / 64.0, duvdy: dy / 64.0 };
        ewa(img, p, [Wrap::Repeat; 2], st, fp).unwrap()
    }

    #[test]
    fn ewa_averages_across_a_long_footprint_and_stays_sharp_along_its_short_axis() {
        let img = stripes();
        let p = Pyramid::build(&img);
        let st = Vec2::new(10.5 / 64.0, 0.5);
        // long across the stripes: grey
        let across = at(&img, &p, st, Vec2::new(6.0, 0.0), Vec2::new(0.0, 1.0)).g;
        assert!((across - 0.5).abs() < 0.08, "{across}");
        // long along them (and one texel across): the stripe itself, nearly
        let along = at(&img, &p, st, Vec2::new(0.0, 6.0), Vec2::new(0.05, 0.0)).g;
        assert!(along > 0.7, "{along}");
        // the same footprint by trilinear blurs the stripe to grey
        let tri = super::super::filter::trilinear(
            &img,
            &p,
            [Wrap::Repeat; 2],
            st,
            UvFootprint { duvdx: Vec2::new(0.0, 6.0) / 64.0, duvdy: Vec2::new(0.05, 0.0) / 64.0 },
        )
        .unwrap()
        .g;
        assert!(tri < 0.6, "{tri}");
    }

    #[test]
    fn ewa_of_a_constant_is_the_constant_and_no_footprint_is_bilinear() {
        let c = Rgb::new(0.2, 0.4, 0.8);
        let img = Image::from_pixels(32, 16, vec![c; 32 * 16]);
        let p = Pyramid::build(&img);
        let fp = UvFootprint { duvdx: Vec2::new(0.3, 0.1), duvdy: Vec2::new(-0.02, 0.05) };
        let v = ewa(&img, &p, [Wrap::Clamp; 2], Vec2::new(0.7, 0.2), fp).unwrap();
        assert!((v.b - 0.8).abs() < 1e-5 && (v.r - 0.2).abs() < 1e-5, "{v:?}");
        let s = stripes();
        let ps = Pyramid::build(&s);
        let st = Vec2::new(10.3 / 64.0, 0.5);
        let none = ewa(&s, &ps, [Wrap::Repeat; 2], st, UvFootprint::NONE).unwrap();
        assert_eq!(Some(none), bilerp(&s, [Wrap::Repeat; 2], st));
    }
}

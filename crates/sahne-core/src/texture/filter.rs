//! Filtered image lookups: a texture's footprint on the surface (from ray differentials) picks
//! how much of its pyramid a lookup averages, so that a tiled floor far away shows its mean
//! colour instead of the noise of one texel per pixel.

use std::sync::Arc;

use glam::{Mat2, Vec2, Vec4};

use super::ewa::ewa;
use super::mip::{bilerp, Grid, Pyramid, RawGrid, Texel};
use super::Wrap;
use crate::film::Image;
use crate::math::Rgb;

/// How image textures are filtered when their footprint is known.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FilterMode {
    /// Level 0 only, bilinearly: what every lookup was before filtering (the finest level,
    /// equivalent to point sampling at the pixel's centre).
    Bilinear,
    /// Trilinear MIP mapping (Williams 1983): the level where the footprint's longer side is
    /// one texel, bilinear in the two levels around it.
    Trilinear,
    /// Elliptically weighted averaging (Heckbert 1989; Greene and Heckbert 1986) over the
    /// footprint's ellipse, on the level where its minor axis spans a few texels: sharp along
    /// the footprint's short axis at grazing angles, where trilinear blurs (the default).
    #[default]
    Ewa,
}

/// A lookup's footprint: how the surface's texture coordinates change per pixel, along the
/// image's x (`duvdx`) and y (`duvdy`). Zero (the default) when unknown: then lookups take the
/// finest level, and never blur more than a texel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UvFootprint {
    /// d(u, v)/dx, per pixel.
    pub duvdx: Vec2,
    /// d(u, v)/dy, per pixel.
    pub duvdy: Vec2,
}

impl UvFootprint {
    /// No footprint: point lookups.
    pub const NONE: UvFootprint = UvFootprint { duvdx: Vec2::ZERO, duvdy: Vec2::ZERO };

    /// True when the footprint is unknown (or a point).
    #[inline]
    pub fn is_none(&self) -> bool {
        self.duvdx == Vec2::ZERO && self.duvdy == Vec2::ZERO
    }

    /// The footprint through the linear part `m` of a map of texture coordinates (a texture's
    /// scale or `KHR_texture_transform`): derivatives transform as vectors, `d(m uv) = m du`.
    #[inline]
    pub fn mapped(self, m: Mat2) -> UvFootprint {
        UvFootprint { duvdx: m * self.duvdx, duvdy: m * self.duvdy }
    }
}

/// The MIP pyramids of a scene's images: one per distinct image (by identity, the `Arc` the
/// materials share), built once when the scene is built. Colour slots read the linear
/// [`Image`]; data slots the stored bytes. Images without a pyramid are looked up at level 0.
#[derive(Clone, Debug, Default)]
pub struct Pyramids {
    /// By address, sorted: the image (kept alive, so that its address stays its own) and the
    /// levels above it.
    colour: Vec<(usize, Arc<Image>, Pyramid<Rgb>)>,
    /// The same for stored bytes.
    raw: Vec<RawEntry>,
}

/// A data texture's stored bytes, shared.
type RawTexels = Arc<Vec<[u8; 4]>>;
/// A pyramid of stored bytes: address, texels, levels.
type RawEntry = (usize, RawTexels, Pyramid<Vec4>);

/// Images that want a pyramid: colour images and stored-byte images with their size.
#[derive(Default)]
pub struct PyramidRequests {
    colour: Vec<Arc<Image>>,
    raw: Vec<(RawTexels, u32, u32)>,
}

impl PyramidRequests {
    /// Asks for the pyramid of a colour image.
    pub fn colour(&mut self, image: &Arc<Image>) {
        self.colour.push(image.clone());
    }

    /// Asks for the pyramid of a data texture's stored bytes, `width x height` texels (ignored
    /// when the sizes do not match).
    pub fn raw(&mut self, texels: &Arc<Vec<[u8; 4]>>, width: u32, height: u32) {
        if texels.len() == width as usize * height as usize {
            self.raw.push((texels.clone(), width, height));
        }
    }
}

fn address<T>(a: &Arc<T>) -> usize {
    Arc::as_ptr(a) as *const u8 as usize
}

impl Pyramids {
    /// No pyramids at all.
    pub const EMPTY: Pyramids = Pyramids { colour: Vec::new(), raw: Vec::new() };

    /// The pyramids of the requested images, each built once (in parallel with the `parallel`
    /// feature).
    pub fn build(mut req: PyramidRequests) -> Pyramids {
        req.colour.sort_by_key(address);
        req.colour.dedup_by_key(|a| address(a));
        req.raw.sort_by_key(|r| address(&r.0));
        req.raw.dedup_by_key(|r| address(&r.0));
        let colour =
            crate::par::map(&req.colour, |img| (address(img), img.clone(), Pyramid::build(&**img)));
        let raw = crate::par::map(&req.raw, |(t, w, h)| {
            let g = RawGrid { width: *w, height: *h, texels: t };
            (address(t), t.clone(), Pyramid::build(&g))
        });
        Pyramids { colour, raw }
    }

    /// True when there is no pyramid.
    pub fn is_empty(&self) -> bool {
        self.colour.is_empty() && self.raw.is_empty()
    }

    /// The pyramid of colour image `image`, if it has one.
    pub fn colour(&self, image: &Arc<Image>) -> Option<&Pyramid<Rgb>> {
        let a = address(image);
        let i = self.colour.binary_search_by_key(&a, |e| e.0).ok()?;
        Some(&self.colour[i].2)
    }

    /// The pyramid of stored bytes `texels`, if they have one.
    pub fn raw(&self, texels: &Arc<Vec<[u8; 4]>>) -> Option<&Pyramid<Vec4>> {
        let a = address(texels);
        let i = self.raw.binary_search_by_key(&a, |e| e.0).ok()?;
        Some(&self.raw[i].2)
    }
}

/// What a material's texture lookups filter with: the scene's pyramids, the filter, and whether
/// the emission texture is filtered too (not where the emission is weighed against light
/// sampling, which reads it unfiltered: both strategies must see the same emitter).
#[derive(Clone, Copy, Debug)]
pub struct Filtering<'a> {
    /// The scene's pyramids.
    pub pyramids: &'a Pyramids,
    /// The filter.
    pub mode: FilterMode,
    /// Filter the emission texture.
    pub emission: bool,
}

static NO_PYRAMIDS: Pyramids = Pyramids::EMPTY;

impl Filtering<'static> {
    /// No filtering: every lookup at level 0, as [`super::Texture::eval`].
    pub fn none() -> Filtering<'static> {
        Filtering { pyramids: &NO_PYRAMIDS, mode: FilterMode::Bilinear, emission: false }
    }
}

/// One level of an image's pyramid: the image itself, or one of the levels above it.
pub(crate) fn level<'a, T: Texel, G: Grid<T>>(
    base: &'a G,
    pyramid: &'a Pyramid<T>,
    k: usize,
) -> LevelRef<'a, T, G> {
    match k {
        0 => LevelRef::Base(base),
        k => LevelRef::Above(&pyramid.above[(k - 1).min(pyramid.above.len() - 1)]),
    }
}

/// A level of a pyramid, borrowed.
pub(crate) enum LevelRef<'a, T, G> {
    Base(&'a G),
    Above(&'a super::mip::Level<T>),
}

impl<T: Texel, G: Grid<T>> Grid<T> for LevelRef<'_, T, G> {
    #[inline]
    fn size(&self) -> (u32, u32) {
        match self {
            LevelRef::Base(g) => g.size(),
            LevelRef::Above(l) => l.size(),
        }
    }
    #[inline]
    fn get(&self, x: u32, y: u32) -> T {
        match self {
            LevelRef::Base(g) => g.get(x, y),
            LevelRef::Above(l) => l.get(x, y),
        }
    }
}

/// A filtered lookup at image coordinates `st` with footprint `dst` (both after the texture's
/// map, in image units of [0, 1] per side). `None` only when `st` is not finite.
pub(crate) fn filtered<T: Texel, G: Grid<T>>(
    base: &G,
    pyramid: &Pyramid<T>,
    mode: FilterMode,
    wrap: [Wrap; 2],
    st: Vec2,
    dst: UvFootprint,
) -> Option<T> {
    match mode {
        FilterMode::Bilinear => bilerp(base, wrap, st),
        FilterMode::Trilinear => trilinear(base, pyramid, wrap, st, dst),
        FilterMode::Ewa => ewa(base, pyramid, wrap, st, dst),
    }
}

/// The footprint in texels of level 0.
#[inline]
pub(crate) fn in_texels(size: (u32, u32), dst: UvFootprint) -> (Vec2, Vec2) {
    let s = Vec2::new(size.0 as f32, size.1 as f32);
    (dst.duvdx * s, dst.duvdy * s)
}

/// Trilinear MIP mapping: the level of detail `lambda = log2(rho)`, `rho` the longer of the
/// footprint's two sides in texels of level 0 (the scale factor of OpenGL 4.6, section 8.14.1),
/// bilinear on levels `floor(lambda)` and the one above, weighed by the fraction.
pub(crate) fn trilinear<T: Texel, G: Grid<T>>(
    base: &G,
    pyramid: &Pyramid<T>,
    wrap: [Wrap; 2],
    st: Vec2,
    dst: UvFootprint,
) -> Option<T> {
    let (dx, dy) = in_texels(pyramid.base, dst);
    let rho = dx.length().max(dy.length());
    // magnification, or no footprint: the finest level
    if !(rho > 1.0 && rho.is_finite()) {
        return bilerp(base, wrap, st);
    }
    let lambda = rho.log2();
    let top = pyramid.above.len();
    if lambda >= top as f32 {
        return bilerp(&level(base, pyramid, top), wrap, st);
    }
    let k = lambda.floor();
    let f = lambda - k;
    let k = k as usize;
    let a = bilerp(&level(base, pyramid, k), wrap, st)?;
    let b = bilerp(&level(base, pyramid, k + 1), wrap, st)?;
    Some(a * (1.0 - f) + b * f)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 64 x 64 image whose levels are told apart by colour: level k is grey k / 10.
    fn marked() -> (Image, Pyramid<Rgb>) {
        let img = Image::from_pixels(64, 64, vec![Rgb::splat(0.0); 64 * 64]);
        let mut p = Pyramid::build(&img);
        for (k, l) in p.above.iter_mut().enumerate() {
            l.texels.iter_mut().for_each(|t| *t = Rgb::splat((k + 1) as f32 / 10.0));
        }
        (img, p)
    }

    fn lookup(img: &Image, p: &Pyramid<Rgb>, texels_per_pixel: Vec2) -> f32 {
        let fp = UvFootprint {
            duvdx: Vec2::new(texels_per_pixel.x / 64.0, 0.0),
            duvdy: Vec2::new(0.0, texels_per_pixel.y / 64.0),
        };
        trilinear(img, p, [Wrap::Repeat; 2], Vec2::splat(0.3), fp).unwrap().g
    }

    #[test]
    fn trilinear_picks_the_level_where_the_footprints_longer_side_is_one_texel() {
        let (img, p) = marked();
        // one texel per pixel or less: level 0
        assert_eq!(lookup(&img, &p, Vec2::splat(1.0)), 0.0);
        assert_eq!(lookup(&img, &p, Vec2::splat(0.25)), 0.0);
        // 4 texels: level 2, exactly
        assert!((lookup(&img, &p, Vec2::splat(4.0)) - 0.2).abs() < 1e-6);
        // the longer side decides
        assert!((lookup(&img, &p, Vec2::new(0.5, 8.0)) - 0.3).abs() < 1e-6);
        // between levels 2 and 3, by log2: 4 * 2^0.5 texels is half way
        let half = lookup(&img, &p, Vec2::splat(4.0 * 2f32.sqrt()));
        assert!((half - 0.25).abs() < 1e-5, "{half}");
        // beyond the top (1 x 1, level 6) it stays there
        assert!((lookup(&img, &p, Vec2::splat(1e6)) - 0.6).abs() < 1e-6);
        // no footprint: level 0
        assert_eq!(lookup(&img, &p, Vec2::ZERO), 0.0);
    }

    #[test]
    fn a_footprint_maps_through_a_textures_scale() {
        let fp = UvFootprint { duvdx: Vec2::new(0.1, 0.0), duvdy: Vec2::new(0.0, 0.2) };
        let m = fp.mapped(Mat2::from_diagonal(Vec2::new(4.0, 0.5)));
        assert_eq!(m.duvdx, Vec2::new(0.4, 0.0));
        assert_eq!(m.duvdy, Vec2::new(0.0, 0.1));
        assert!(UvFootprint::NONE.is_none() && !fp.is_none());
    }

    #[test]
    fn pyramids_are_found_by_the_image_they_were_built_for() {
        let a = Arc::new(Image::from_pixels(4, 4, vec![Rgb::WHITE; 16]));
        let b = Arc::new(Image::from_pixels(4, 4, vec![Rgb::WHITE; 16]));
        let mut req = PyramidRequests::default();
        req.colour(&a);
        req.colour(&a.clone());
        let p = Pyramids::build(req);
        assert_eq!(p.colour(&a).map(|p| p.levels()), Some(3));
        // an equal image that is another one has none
        assert!(p.colour(&b).is_none());
        assert!(!p.is_empty() && Pyramids::EMPTY.is_empty());
    }
}

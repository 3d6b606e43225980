//! Decoded image textures as materials keep them: the texels as linear colour (for colour
//! slots), the texels as stored (for data slots: metal, roughness, normals, alpha), and the
//! statistics the Whitted approximation of a physically based material reads.

use std::sync::Arc;

use glam::Vec2;

use super::filter::{filtered, FilterMode, Filtering, PyramidRequests, UvFootprint};
use super::mip::RawGrid;
use super::UvMap;
use crate::film::Image;
use crate::math::Rgb;

/// A decoded texture image.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureData {
    /// The texels as linear RGB, taken as sRGB-encoded (colour textures).
    pub image: Arc<Image>,
    /// The texels as stored, RGBA, 8 bits per channel, rows from the top (data textures read
    /// these: glTF's metallic-roughness, normal, occlusion and the extensions' scalar maps are
    /// not sRGB-encoded). Images of more than 8 bits per channel are rounded to 8.
    pub raw: Arc<Vec<[u8; 4]>>,
    /// The mean of each stored channel R, G, B, A in [0, 1], not decoded from sRGB; alpha is 1
    /// for images without it.
    pub raw_mean: [f32; 4],
    /// True when the image has an alpha channel.
    pub has_alpha: bool,
    /// How many texels have each alpha value, in 256 bins of [0, 1].
    pub alpha_histogram: Vec<u32>,
}

impl TextureData {
    /// The fraction of texels whose alpha is at least `cutoff`.
    pub fn coverage(&self, cutoff: f32) -> f32 {
        let total: u64 = self.alpha_histogram.iter().map(|&n| n as u64).sum();
        if total == 0 {
            return 1.0;
        }
        let first = ((cutoff.clamp(0.0, 1.0) * 255.0).ceil() as usize).min(255);
        let over: u64 = self.alpha_histogram[first..].iter().map(|&n| n as u64).sum();
        over as f32 / total as f32
    }

    /// The stored RGBA at image coordinates `uv` (after the map), bilinearly filtered, each
    /// channel in [0, 1]. `(0, 0)` of the map's output is the bottom-left of the image, as for
    /// [`super::Texture::MappedImage`].
    pub fn raw_at(&self, map: &UvMap, uv: Vec2) -> [f32; 4] {
        let (w, h) = (self.image.width as i64, self.image.height as i64);
        if w == 0 || h == 0 || self.raw.len() != (w * h) as usize {
            return [1.0; 4];
        }
        let uv = map.matrix.transform_point2(uv);
        let [wu, wv] = map.wrap;
        let x = wu.apply(uv.x) * w as f32 - 0.5;
        let y = (1.0 - wv.apply(uv.y)) * h as f32 - 0.5;
        if !(x.is_finite() && y.is_finite()) {
            return [1.0; 4];
        }
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (i, j) = (x0 as i64, y0 as i64);
        let texel = |i: i64, j: i64| {
            let (i, j) = (wu.texel(i, w), wv.texel(j, h));
            self.raw[(j * w + i) as usize]
        };
        let (a, b, c, d) = (texel(i, j), texel(i + 1, j), texel(i, j + 1), texel(i + 1, j + 1));
        let mut out = [0.0; 4];
        for (k, o) in out.iter_mut().enumerate() {
            let top = a[k] as f32 * (1.0 - fx) + b[k] as f32 * fx;
            let bottom = c[k] as f32 * (1.0 - fx) + d[k] as f32 * fx;
            *o = (top * (1.0 - fy) + bottom * fy) * (1.0 / 255.0);
        }
        out
    }

    /// The linear colour at `uv` (after the map), bilinearly filtered.
    pub fn color_at(&self, map: &UvMap, uv: Vec2) -> Rgb {
        super::mapped(&self.image, map, uv)
    }
}

/// A texture as a material slot uses it: the image and the map of surface (u, v) to it.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureSlot {
    /// The decoded image.
    pub data: Arc<TextureData>,
    /// Surface (u, v) to image (u, v), and wrap modes.
    pub map: UvMap,
}

impl TextureSlot {
    /// The linear colour at surface `uv`, filtered over footprint `fp` (mapped as `uv` is);
    /// exactly [`TextureData::color_at`] where there is nothing to filter with.
    pub fn color_filtered(&self, uv: Vec2, fp: UvFootprint, f: &Filtering) -> Rgb {
        let d = &self.data;
        if fp.is_none() || f.mode == FilterMode::Bilinear {
            return d.color_at(&self.map, uv);
        }
        match f.pyramids.colour(&d.image) {
            Some(pyr) => {
                let st = self.map.matrix.transform_point2(uv);
                let dst = fp.mapped(self.map.matrix.matrix2);
                filtered(&*d.image, pyr, f.mode, self.map.wrap, st, dst).unwrap_or(Rgb::BLACK)
            }
            None => d.color_at(&self.map, uv),
        }
    }

    /// The stored RGBA at surface `uv` in [0, 1], filtered over footprint `fp`; exactly
    /// [`TextureData::raw_at`] where there is nothing to filter with.
    pub fn raw_filtered(&self, uv: Vec2, fp: UvFootprint, f: &Filtering) -> [f32; 4] {
        let d = &self.data;
        if fp.is_none() || f.mode == FilterMode::Bilinear {
            return d.raw_at(&self.map, uv);
        }
        let Some(pyr) = f.pyramids.raw(&d.raw) else { return d.raw_at(&self.map, uv) };
        let (width, height) = (d.image.width, d.image.height);
        if d.raw.len() != width as usize * height as usize || pyr.base != (width, height) {
            return d.raw_at(&self.map, uv);
        }
        let grid = RawGrid { width, height, texels: &d.raw };
        let st = self.map.matrix.transform_point2(uv);
        let dst = fp.mapped(self.map.matrix.matrix2);
        match filtered(&grid, pyr, f.mode, self.map.wrap, st, dst) {
            Some(v) => (v * (1.0 / 255.0)).to_array(),
            None => [1.0; 4],
        }
    }

    /// Asks for the pyramid of the linear colour (colour slots).
    pub fn request_colour(&self, req: &mut PyramidRequests) {
        req.colour(&self.data.image);
    }

    /// Asks for the pyramid of the stored bytes (data slots).
    pub fn request_raw(&self, req: &mut PyramidRequests) {
        req.raw(&self.data.raw, self.data.image.width, self.data.image.height);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn raw_lookup_reads_stored_channels_without_srgb_decoding() {
        let image = Arc::new(Image::from_pixels(2, 1, vec![Rgb::BLACK, Rgb::WHITE]));
        let data = TextureData {
            image,
            raw: Arc::new(vec![[0, 128, 255, 255], [255, 128, 0, 0]]),
            raw_mean: [0.5; 4],
            has_alpha: true,
            alpha_histogram: vec![0; 256],
        };
        let clamp = UvMap { wrap: [super::super::Wrap::Clamp; 2], ..UvMap::default() };
        let left = data.raw_at(&clamp, Vec2::new(0.0, 0.5));
        assert_eq!(left, [0.0, 128.0 / 255.0, 1.0, 1.0]);
        let mid = data.raw_at(&clamp, Vec2::new(0.5, 0.5));
        assert!((mid[0] - 0.5).abs() < 1e-6 && (mid[3] - 0.5).abs() < 1e-6);
    }
}

//! From linear radiance to what an 8-bit picture shows: exposure and the format's tone mappers
//! (`scene-format.md`, "Background, exposure and tone mapping"). `.exr` output stays linear and
//! skips all of this.

use glam::{Mat3, Vec3};

use super::Image;
use crate::math::Rgb;

/// The format's tone mappers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ToneMap {
    /// Clamp to [0, 1] (as 8-bit output always did).
    #[default]
    None,
    /// The ACES filmic fit of three.js (`ACESFilmicToneMapping`, after Stephen Hill's fit),
    /// its factor 1/0.6 included.
    Aces,
    /// The Khronos PBR Neutral tone mapper (Khronos 3D Commerce, 2024).
    Neutral,
}

/// How a linear image becomes an 8-bit one.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Display {
    /// Stops: radiance is scaled by 2^exposure before tone mapping.
    pub exposure: f32,
    /// The tone mapper.
    pub tone_map: ToneMap,
}

impl Display {
    /// True when the display changes nothing (exposure 0, no tone mapper): 8-bit output is the
    /// clamped linear image, bit for bit as before.
    pub fn is_identity(&self) -> bool {
        self.exposure == 0.0 && self.tone_map == ToneMap::None
    }

    /// One colour as displayed (still linear, to be sRGB-encoded).
    #[inline]
    pub fn apply(&self, c: Rgb) -> Rgb {
        let c = if self.exposure == 0.0 { c } else { c * self.exposure.exp2() };
        match self.tone_map {
            ToneMap::None => c,
            ToneMap::Aces => aces(c),
            ToneMap::Neutral => neutral(c),
        }
    }

    /// The image as displayed; the image itself when [`Display::is_identity`].
    pub fn image(&self, img: &Image) -> Image {
        if self.is_identity() {
            return img.clone();
        }
        let pixels = img.pixels.iter().map(|&c| self.apply(c)).collect();
        Image { width: img.width, height: img.height, pixels }
    }
}

fn aces(c: Rgb) -> Rgb {
    // three.js's matrices, written column by column as in its shader
    let input = Mat3::from_cols(
        Vec3::new(0.59719, 0.07600, 0.02840),
        Vec3::new(0.35458, 0.90834, 0.13383),
        Vec3::new(0.04823, 0.01566, 0.83777),
    );
    let output = Mat3::from_cols(
        Vec3::new(1.60475, -0.10208, -0.00327),
        Vec3::new(-0.53108, 1.10813, -0.07276),
        Vec3::new(-0.07367, -0.00605, 1.07602),
    );
    let v = input * (Vec3::new(c.r, c.g, c.b) / 0.6);
    let fit = |x: f32| {
        let a = x * (x + 0.024_578_6) - 0.000_090_537;
        let b = x * (0.983_729 * x + 0.432_951) + 0.238_081;
        a / b
    };
    let v = output * Vec3::new(fit(v.x), fit(v.y), fit(v.z));
    Rgb::new(v.x.clamp(0.0, 1.0), v.y.clamp(0.0, 1.0), v.z.clamp(0.0, 1.0))
}

fn neutral(c: Rgb) -> Rgb {
    const START: f32 = 0.8 - 0.04;
    const DESATURATION: f32 = 0.15;
    let x = c.r.min(c.g).min(c.b);
    let offset = if x < 0.08 { x - 6.25 * x * x } else { 0.04 };
    let c = Rgb::new(c.r - offset, c.g - offset, c.b - offset);
    let peak = c.max_channel();
    if peak < START {
        return c;
    }
    let d = 1.0 - START;
    let new_peak = 1.0 - d * d / (peak + d - START);
    let c = c * (new_peak / peak);
    let g = 1.0 - 1.0 / (DESATURATION * (peak - new_peak) + 1.0);
    c * (1.0 - g) + Rgb::splat(new_peak) * g
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exposure_doubles_per_stop_and_the_identity_changes_nothing() {
        let d = Display { exposure: 1.0, tone_map: ToneMap::None };
        assert_eq!(d.apply(Rgb::splat(0.25)), Rgb::splat(0.5));
        assert!(Display::default().is_identity());
        let img = Image::from_pixels(1, 1, vec![Rgb::new(0.1, 2.0, 0.3)]);
        assert_eq!(Display::default().image(&img), img);
    }

    #[test]
    fn aces_is_three_js_curve_at_known_points() {
        let d = Display { exposure: 0.0, tone_map: ToneMap::Aces };
        assert_eq!(d.apply(Rgb::BLACK).r, 0.0f32.max(d.apply(Rgb::BLACK).r));
        // grey 0.18 becomes 0.3 after the 1/0.6, which the fit takes to 0.0973 / 0.4565
        let g = d.apply(Rgb::splat(0.18));
        assert!((g.r - 0.2131).abs() < 2e-3 && (g.r - g.b).abs() < 1e-3, "{g:?}");
        // bright values approach 1 but stay within [0, 1]
        let w = d.apply(Rgb::splat(100.0));
        assert!(w.r > 0.97 && w.r <= 1.0, "{w:?}");
        // monotonic
        let mut last = -1.0;
        for i in 0..100 {
            let v = d.apply(Rgb::splat(i as f32 * 0.1)).g;
            assert!(v >= last);
            last = v;
        }
    }

    #[test]
    fn neutral_keeps_dark_colours_and_compresses_bright_ones() {
        let d = Display { exposure: 0.0, tone_map: ToneMap::Neutral };
        // below the knee it only subtracts the small offset
        let c = d.apply(Rgb::new(0.5, 0.3, 0.2));
        assert!((c.r - 0.46).abs() < 1e-6 && (c.b - 0.16).abs() < 1e-6, "{c:?}");
        let b = d.apply(Rgb::new(10.0, 5.0, 1.0));
        assert!(b.max_channel() <= 1.0 && b.max_channel() > 0.95, "{b:?}");
    }
}

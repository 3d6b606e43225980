//! Images with coverage (alpha): 8-bit sRGB PNG with straight alpha and linear float OpenEXR
//! with premultiplied alpha, each its format's convention (the PNG specification, 3rd ed.,
//! section 12.1 "alpha channel": not premultiplied; OpenEXR's "Interpreting OpenEXR Deep
//! Pixels" and "Technical Introduction", "premultiplied" RGB with A).

use std::io::Cursor;

use sahne_core::film::Image;

use crate::IoError;

/// The 8-bit alpha of a coverage in [0, 1]: 255 at full coverage, rounded elsewhere (the rule
/// of `sahne_core::film::straight_rgba8`).
#[inline]
fn alpha8(a: f32) -> u8 {
    if a >= 1.0 {
        255
    } else {
        (a.max(0.0) * 255.0).round() as u8
    }
}

/// The image as an 8-bit sRGB PNG with an alpha channel (RGBA): `img` holds straight
/// (un-premultiplied) colour, clamped to [0, 1] and sRGB-encoded, and `alpha` one coverage a
/// pixel in the image's order. An error when `alpha` is not one value a pixel.
pub fn encode_png_rgba(img: &Image, alpha: &[f32]) -> Result<Vec<u8>, IoError> {
    if alpha.len() != img.pixels.len() {
        return Err(IoError::Image(format!(
            "{} alpha values for {} pixels",
            alpha.len(),
            img.pixels.len()
        )));
    }
    let mut rgba = Vec::with_capacity(img.pixels.len() * 4);
    for (p, &a) in img.pixels.iter().zip(alpha) {
        let [r, g, b] = p.to_srgb8();
        rgba.extend_from_slice(&[r, g, b, alpha8(a)]);
    }
    let mut out = Vec::new();
    use image::ImageEncoder;
    image::codecs::png::PngEncoder::new_with_quality(
        &mut out,
        image::codecs::png::CompressionType::Fast,
        image::codecs::png::FilterType::Sub,
    )
    .write_image(&rgba, img.width, img.height, image::ExtendedColorType::Rgba8)
    .map_err(|e| IoError::Image(e.to_string()))?;
    Ok(out)
}

/// The image as a linear float OpenEXR file with an alpha channel (R, G, B, A, 32-bit float):
/// `img` holds colour premultiplied by coverage (as the film gives it), `alpha` one coverage
/// a pixel. Deterministic: blocks are written in increasing line order.
pub fn encode_exr_rgba(img: &Image, alpha: &[f32]) -> Result<Vec<u8>, IoError> {
    use exr::prelude::*;
    if alpha.len() != img.pixels.len() {
        return Err(IoError::Image(format!(
            "{} alpha values for {} pixels",
            alpha.len(),
            img.pixels.len()
        )));
    }
    let (w, h) = (img.width as usize, img.height as usize);
    let channels = SpecificChannels::rgba(|Vec2(x, y): Vec2<usize>| {
        let p = img.pixels[y * w + x];
        (p.r, p.g, p.b, alpha[y * w + x])
    });
    let encoding = Encoding { line_order: LineOrder::Increasing, ..Encoding::FAST_LOSSLESS };
    let image = exr::prelude::Image::from_encoded_channels((w, h), encoding, channels);
    let mut cursor = Cursor::new(Vec::new());
    image.write().to_buffered(&mut cursor).map_err(|e| IoError::Image(e.to_string()))?;
    Ok(cursor.into_inner())
}

impl crate::ImageFormat {
    /// A film's picture as this format's bytes, as every front end writes it: with an alpha
    /// channel where the background is `transparent` or any pixel is not fully covered
    /// (straight in the .png, premultiplied in the .exr), else without; `display` makes the
    /// 8-bit picture (.exr stays linear).
    pub fn encode_film(
        self,
        film: sahne_core::film::Film,
        transparent: bool,
        display: &sahne_core::film::tone::Display,
    ) -> Result<Vec<u8>, IoError> {
        let alpha = (transparent || !film.is_opaque()).then(|| film.alpha());
        self.encode_shown(&film.into_image(), alpha.as_deref(), display)
    }

    /// A rendered image (linear, premultiplied by `alpha` where given) as this format's bytes:
    /// through `display` (exposure, tone map) and sRGB-encoded for .png, with straight alpha;
    /// linear and premultiplied for .exr, before `display` as the format says. Without
    /// `alpha`, the files without an alpha channel that [`crate::ImageFormat::encode`] writes.
    pub fn encode_shown(
        self,
        image: &Image,
        alpha: Option<&[f32]>,
        display: &sahne_core::film::tone::Display,
    ) -> Result<Vec<u8>, IoError> {
        use crate::ImageFormat;
        match (self, alpha) {
            (ImageFormat::Png, None) => self.encode(&display.image(image)),
            (ImageFormat::Exr, None) => self.encode(image),
            (ImageFormat::Png, Some(a)) => {
                let straight = sahne_core::film::unpremultiplied(image, a);
                encode_png_rgba(&display.image(&straight), a)
            }
            (ImageFormat::Exr, Some(a)) => encode_exr_rgba(image, a),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use sahne_core::math::Rgb;

    fn two_pixels() -> Image {
        Image::from_pixels(2, 1, vec![Rgb::new(0.5, 0.25, 1.0), Rgb::new(0.1, 0.2, 0.3)])
    }

    #[test]
    fn a_png_with_alpha_has_four_channels_and_the_coverage() {
        let bytes = encode_png_rgba(&two_pixels(), &[1.0, 0.25]).unwrap();
        let back = image::load_from_memory(&bytes).unwrap();
        assert_eq!(back.color(), image::ColorType::Rgba8);
        let px = back.to_rgba8();
        let [r, g, b] = Rgb::new(0.1, 0.2, 0.3).to_srgb8();
        assert_eq!(px.get_pixel(1, 0).0, [r, g, b, 64]);
        assert_eq!(px.get_pixel(0, 0).0[3], 255);
        assert_eq!(bytes, encode_png_rgba(&two_pixels(), &[1.0, 0.25]).unwrap(), "the same file");
        assert!(encode_png_rgba(&two_pixels(), &[1.0]).is_err());
    }

    #[test]
    fn an_exr_with_alpha_has_an_a_channel_of_the_coverage() {
        use exr::prelude::*;
        let bytes = encode_exr_rgba(&two_pixels(), &[1.0, 0.25]).unwrap();
        assert_eq!(bytes, encode_exr_rgba(&two_pixels(), &[1.0, 0.25]).unwrap(), "the same file");
        let read = exr::prelude::read()
            .no_deep_data()
            .largest_resolution_level()
            .all_channels()
            .first_valid_layer()
            .all_attributes()
            .from_buffered(Cursor::new(&bytes))
            .unwrap();
        let names: Vec<String> =
            read.layer_data.channel_data.list.iter().map(|c| c.name.to_string()).collect();
        assert_eq!(names, ["A", "B", "G", "R"]);
        let a = &read.layer_data.channel_data.list[0].sample_data;
        assert_eq!(a.value_by_flat_index(1).to_f32(), 0.25);
    }
}

use std::io::Cursor;

use sahne_core::film::Image;
use sahne_core::math::Rgb;

use crate::limits::over;
use crate::{IoError, Limits};

/// Output image formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// 8-bit sRGB PNG, clamped to [0, 1].
    Png,
    /// Linear 32-bit float OpenEXR.
    Exr,
}

impl ImageFormat {
    /// The format a file name's extension asks for.
    pub fn from_path(path: &str) -> Option<ImageFormat> {
        let lower = path.to_ascii_lowercase();
        if lower.ends_with(".png") {
            Some(ImageFormat::Png)
        } else if lower.ends_with(".exr") {
            Some(ImageFormat::Exr)
        } else {
            None
        }
    }

    /// Encodes `img` in this format.
    pub fn encode(self, img: &Image) -> Result<Vec<u8>, IoError> {
        match self {
            ImageFormat::Png => encode_png(img),
            ImageFormat::Exr => encode_exr(img),
        }
    }
}

/// The image as an 8-bit sRGB PNG (RGB, no alpha).
pub fn encode_png(img: &Image) -> Result<Vec<u8>, IoError> {
    const ROWS: usize = 64;
    let row = img.width as usize * 3;
    let mut rgb = vec![0u8; img.pixels.len() * 3];
    sahne_core::par::for_each_chunk_mut(&mut rgb, ROWS * row, |i, chunk| {
        let pixels = &img.pixels[i * ROWS * img.width as usize..];
        for (out, p) in chunk.chunks_exact_mut(3).zip(pixels) {
            out.copy_from_slice(&p.to_srgb8());
        }
    });
    let mut out = Vec::new();
    // fast deflate: a 1920x1080 image encodes in a few milliseconds, at a size close to the best
    image::codecs::png::PngEncoder::new_with_quality(
        &mut out,
        image::codecs::png::CompressionType::Fast,
        image::codecs::png::FilterType::Sub,
    )
    .write_image_rgb(&rgb, img.width, img.height)
    .map_err(|e| IoError::Image(e.to_string()))?;
    Ok(out)
}

trait WriteRgb {
    fn write_image_rgb(self, rgb: &[u8], w: u32, h: u32) -> image::ImageResult<()>;
}

impl<W: std::io::Write> WriteRgb for image::codecs::png::PngEncoder<W> {
    fn write_image_rgb(self, rgb: &[u8], w: u32, h: u32) -> image::ImageResult<()> {
        use image::ImageEncoder;
        self.write_image(rgb, w, h, image::ExtendedColorType::Rgb8)
    }
}

/// The image as a linear float OpenEXR file (RGB, 32-bit float).
pub fn encode_exr(img: &Image) -> Result<Vec<u8>, IoError> {
    use exr::prelude::*;
    let (w, h) = (img.width as usize, img.height as usize);
    let channels = SpecificChannels::rgb(|Vec2(x, y): Vec2<usize>| {
        let p = img.pixels[y * w + x];
        (p.r, p.g, p.b)
    });
    // the default encoding (RLE in 64 x 64 tiles) with an increasing line order: the blocks are
    // still compressed in parallel, but then written in their order, not in the order they finish
    // (an unspecified order made the same image different files from one run to the next)
    let encoding = Encoding { line_order: LineOrder::Increasing, ..Encoding::FAST_LOSSLESS };
    let image = exr::prelude::Image::from_encoded_channels((w, h), encoding, channels);
    let mut cursor = Cursor::new(Vec::new());
    image.write().to_buffered(&mut cursor).map_err(|e| IoError::Image(e.to_string()))?;
    Ok(cursor.into_inner())
}

/// Decodes a PNG or JPEG texture to linear RGB: 8-bit texels are taken as sRGB-encoded, 16-bit
/// PNG texels too. Within [`Limits::DEFAULT`].
pub fn decode_texture(bytes: &[u8]) -> Result<Image, IoError> {
    decode_texture_with_limits(bytes, &Limits::DEFAULT)
}

/// As [`decode_texture`], refusing an image of more than `limits.max_image_pixels` pixels
/// before it is decoded (from the size its header gives).
pub fn decode_texture_with_limits(bytes: &[u8], limits: &Limits) -> Result<Image, IoError> {
    Ok(srgb_image(&decode_any(bytes, limits)?))
}

/// A decoded texture image: linear colour, the texels as stored, and their statistics.
pub use sahne_core::texture::TextureData as DecodedTexture;

/// Decodes a PNG or JPEG texture as [`decode_texture`] does, with the raw channel statistics of
/// [`DecodedTexture`]. Within [`Limits::DEFAULT`].
pub fn decode_texture_with_stats(bytes: &[u8]) -> Result<DecodedTexture, IoError> {
    decode_texture_with_stats_and_limits(bytes, &Limits::DEFAULT)
}

/// As [`decode_texture_with_stats`], refusing an image of more than `limits.max_image_pixels`
/// pixels before it is decoded.
pub fn decode_texture_with_stats_and_limits(
    bytes: &[u8],
    limits: &Limits,
) -> Result<DecodedTexture, IoError> {
    let decoded = decode_any(bytes, limits)?;
    if let image::DynamicImage::ImageRgb8(_) | image::DynamicImage::ImageRgba8(_) = decoded {
        let has_alpha = decoded.color().has_alpha();
        let (w, h) = (decoded.width(), decoded.height());
        return Ok(texture_from_rgba8(w, h, decoded.to_rgba8().as_raw(), has_alpha));
    }
    let has_alpha = decoded.color().has_alpha();
    let rgba = decoded.to_rgba32f();
    let mut sum = [0f64; 4];
    let mut alpha_histogram = vec![0u32; 256];
    let raw: Vec<[u8; 4]> =
        rgba.pixels().map(|p| p.0.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)).collect();
    for p in rgba.pixels() {
        for (s, v) in sum.iter_mut().zip(p.0) {
            *s += v as f64;
        }
        alpha_histogram[(p[3].clamp(0.0, 1.0) * 255.0).round() as usize] += 1;
    }
    let n = (rgba.width() as f64 * rgba.height() as f64).max(1.0);
    let raw_mean = sum.map(|s| (s / n) as f32);
    Ok(DecodedTexture {
        image: std::sync::Arc::new(srgb_image(&decoded)),
        raw: std::sync::Arc::new(raw),
        raw_mean,
        has_alpha,
        alpha_histogram,
    })
}

/// A texture from 8-bit RGBA texels (rows from the top, 4 bytes each, sRGB-encoded colour and
/// linear alpha), as [`decode_texture_with_stats`] makes it from a file: the same values, from a
/// table of the 256 codes instead of a power per texel. Texels missing from a short `rgba`
/// are black.
pub fn texture_from_rgba8(width: u32, height: u32, rgba: &[u8], has_alpha: bool) -> DecodedTexture {
    // each code's value exactly as the image crate converts it (`to_rgb32f`), then decoded
    let codes = image::RgbImage::from_fn(256, 1, |x, _| image::Rgb([x as u8; 3])).into();
    let unit: Vec<f32> = image::DynamicImage::to_rgb32f(&codes).pixels().map(|p| p[0]).collect();
    let linear: Vec<f32> = unit.iter().map(|&c| Rgb::srgb_to_linear(c)).collect();
    let n = width as usize * height as usize;
    let mut counts = [[0u64; 256]; 4];
    let mut pixels = Vec::with_capacity(n);
    let mut raw = Vec::with_capacity(n);
    for k in 0..n {
        let p = rgba.get(4 * k..4 * k + 4).unwrap_or(&[0, 0, 0, 255]);
        raw.push([p[0], p[1], p[2], p[3]]);
        for c in 0..4 {
            counts[c][p[c] as usize] += 1;
        }
        pixels.push(Rgb::new(linear[p[0] as usize], linear[p[1] as usize], linear[p[2] as usize]));
    }
    let total = (n as f64).max(1.0);
    let raw_mean = [0, 1, 2, 3].map(|c| {
        let sum: f64 = counts[c].iter().zip(&unit).map(|(&k, &v)| k as f64 * v as f64).sum();
        (sum / total) as f32
    });
    let alpha_histogram = counts[3].iter().map(|&k| k as u32).collect();
    DecodedTexture {
        image: std::sync::Arc::new(Image::from_pixels(width, height, pixels)),
        raw: std::sync::Arc::new(raw),
        raw_mean,
        has_alpha,
        alpha_histogram,
    }
}

/// The width and height a PNG or JPEG file's header gives, read without decoding its pixels.
pub fn image_dimensions(bytes: &[u8]) -> Result<(u32, u32), IoError> {
    let format = texture_format(bytes)?;
    image::ImageReader::with_format(Cursor::new(bytes), format)
        .into_dimensions()
        .map_err(|e| IoError::Image(e.to_string()))
}

fn texture_format(bytes: &[u8]) -> Result<image::ImageFormat, IoError> {
    match image::guess_format(bytes) {
        Ok(f @ (image::ImageFormat::Png | image::ImageFormat::Jpeg)) => Ok(f),
        _ => Err(IoError::Image("not a PNG or JPEG file".into())),
    }
}

fn decode_any(bytes: &[u8], limits: &Limits) -> Result<image::DynamicImage, IoError> {
    let format = texture_format(bytes)?;
    // the size from the header first: a small file may claim a huge image (a decompression
    // bomb), which must be refused before a buffer for it is allocated
    let (w, h) = image_dimensions(bytes)?;
    let pixels = w as u64 * h as u64;
    if pixels > limits.max_image_pixels {
        return Err(IoError::Image(over(
            &format!("the image's size ({w} x {h}) in pixels"),
            pixels,
            limits.max_image_pixels,
            "max_image_pixels",
        )));
    }
    let mut reader = image::ImageReader::with_format(Cursor::new(bytes), format);
    // and the decoder held to that size, with room for 16-bit RGBA and its own buffers
    let mut bounds = image::Limits::default();
    bounds.max_image_width = Some(w);
    bounds.max_image_height = Some(h);
    bounds.max_alloc = Some(pixels.saturating_mul(8).saturating_add(64 << 20));
    reader.limits(bounds);
    reader.decode().map_err(|e| IoError::Image(e.to_string()))
}

fn srgb_image(decoded: &image::DynamicImage) -> Image {
    let rgb = decoded.to_rgb32f();
    let (w, h) = (rgb.width(), rgb.height());
    let pixels = rgb
        .pixels()
        .map(|p| {
            Rgb::new(
                Rgb::srgb_to_linear(p[0]),
                Rgb::srgb_to_linear(p[1]),
                Rgb::srgb_to_linear(p[2]),
            )
        })
        .collect();
    Image::from_pixels(w, h, pixels)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exr_keeps_linear_values_above_one() {
        let img = Image::from_pixels(1, 1, vec![Rgb::new(2.5, 0.25, 0.0)]);
        let bytes = encode_exr(&img).unwrap();
        // the OpenEXR magic number, and room for three f32 channels
        assert_eq!(&bytes[..4], &[0x76, 0x2f, 0x31, 0x01]);
        assert!(bytes.len() > 12);
        let f = 2.5f32.to_le_bytes();
        assert!(bytes.windows(4).any(|w| w == f), "the value above 1 is stored as it is");
    }

    #[test]
    fn garbage_is_not_a_texture() {
        assert!(decode_texture(b"not an image").is_err());
        assert!(decode_texture(&[0x89, b'P', b'N', b'G', 0, 0]).is_err());
    }

    #[test]
    fn stats_give_raw_means_and_alpha_coverage() {
        let mut rgba = image::RgbaImage::new(2, 1);
        rgba.put_pixel(0, 0, image::Rgba([255, 128, 0, 255]));
        rgba.put_pixel(1, 0, image::Rgba([255, 0, 0, 0]));
        let mut png = Vec::new();
        rgba.write_to(&mut Cursor::new(&mut png), image::ImageFormat::Png).unwrap();
        let t = decode_texture_with_stats(&png).unwrap();
        assert!(t.has_alpha);
        assert!((t.raw_mean[1] - 64.0 / 255.0).abs() < 0.01, "{:?}", t.raw_mean);
        assert!((t.raw_mean[3] - 0.5).abs() < 0.01);
        assert_eq!(t.coverage(0.5), 0.5);
        assert_eq!(t.image.width, 2);
    }

    #[test]
    fn the_table_of_codes_gives_the_values_of_the_power_per_texel() {
        let rgba: Vec<u8> = (0..=255u8).flat_map(|v| [v, 255 - v, v / 2, 255 - v / 3]).collect();
        let img = image::RgbaImage::from_raw(16, 16, rgba.clone()).unwrap();
        let mut png = Vec::new();
        image::DynamicImage::ImageRgba8(img)
            .write_to(&mut Cursor::new(&mut png), image::ImageFormat::Png)
            .unwrap();
        let t = texture_from_rgba8(16, 16, &rgba, true);
        let dynamic = decode_any(&png, &Limits::DEFAULT).unwrap();
        assert_eq!(t.image.pixels, srgb_image(&dynamic).pixels);
        let f = dynamic.to_rgba32f();
        for c in 0..4 {
            let mean = f.pixels().map(|p| p[c] as f64).sum::<f64>() / 256.0;
            assert!((t.raw_mean[c] as f64 - mean).abs() < 1e-6, "{c}: {} {mean}", t.raw_mean[c]);
        }
        assert_eq!(decode_texture_with_stats(&png).unwrap().image.pixels, t.image.pixels);
        assert_eq!(t.coverage(0.5), decode_texture_with_stats(&png).unwrap().coverage(0.5));
    }

    #[test]
    fn format_follows_the_extension() {
        assert_eq!(ImageFormat::from_path("a/b.PNG"), Some(ImageFormat::Png));
        assert_eq!(ImageFormat::from_path("x.exr"), Some(ImageFormat::Exr));
        assert_eq!(ImageFormat::from_path("x.jpg"), None);
    }
}

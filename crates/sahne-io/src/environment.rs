//! Environment images: equirectangular high-dynamic-range radiance from Radiance `.hdr` (RGBE)
//! and OpenEXR `.exr` files, checked against a pixel limit before any pixel is decoded.

use std::io::Cursor;

use sahne_core::film::Image;
use sahne_core::math::Rgb;

use crate::IoError;

#[cfg(test)]
mod tests;

/// The first bytes of a Radiance HDR file (the `#?RGBE` spelling is older).
const RADIANCE_MAGIC: &[u8] = b"#?RADIANCE";
const RGBE_MAGIC: &[u8] = b"#?RGBE";
/// The first four bytes of every OpenEXR file.
const EXR_MAGIC: [u8; 4] = [0x76, 0x2f, 0x31, 0x01];

/// The two kinds of environment file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Hdr,
    Exr,
}

/// Decodes an environment image, linear RGB radiance in rows from the top: Radiance `.hdr`
/// (RGBE, the image crate's decoder) or OpenEXR `.exr` (the exr crate: the first layer with R,
/// G and B channels, any of f16, f32 or u32 samples and any compression, alpha ignored).
///
/// The format follows `name`'s extension (`.hdr`, `.exr`, in any case); a name without one of
/// these goes by the bytes' magic (`#?RADIANCE` or `#?RGBE`; `76 2f 31 01`). The header's
/// width x height is checked against `max_pixels` before any pixel is decoded, so a small file
/// that claims a huge image is refused at once. Negative, NaN and infinite texels become 0.
/// Errors name the file (`name`) and what is wrong; no bytes make it panic.
pub fn decode_environment(bytes: &[u8], name: &str, max_pixels: u64) -> Result<Image, IoError> {
    let fail = |message: String| IoError::Environment { file: name.to_string(), message };
    let lower = name.to_ascii_lowercase();
    let kind = if lower.ends_with(".hdr") {
        Kind::Hdr
    } else if lower.ends_with(".exr") {
        Kind::Exr
    } else if bytes.starts_with(RADIANCE_MAGIC) || bytes.starts_with(RGBE_MAGIC) {
        Kind::Hdr
    } else if bytes.starts_with(&EXR_MAGIC) {
        Kind::Exr
    } else {
        return Err(fail("not a Radiance HDR or OpenEXR file".into()));
    };
    let mut image = match kind {
        Kind::Hdr => decode_hdr(bytes, max_pixels),
        Kind::Exr => decode_exr(bytes, max_pixels),
    }
    .map_err(fail)?;
    for p in &mut image.pixels {
        *p = Rgb::new(clean(p.r), clean(p.g), clean(p.b));
    }
    Ok(image)
}

/// A texel channel as environments take it: finite and >= 0, else 0.
fn clean(x: f32) -> f32 {
    if x.is_finite() && x > 0.0 {
        x
    } else {
        0.0
    }
}

/// At most this many pixels a byte of the file: no compression of an HDR or EXR file packs
/// more (run-length encoding at most about 64 pixels a byte, deflate's limit of about 1032 to 1
/// is under 200 half-float RGB pixels a byte), so a file that claims more is a decompression
/// bomb, whatever its size under the pixel limit: a 526-byte EXR claimed 16,777,212 x 2 pixels
/// and took 1.2 GB to fill them with nothing.
pub const MAX_PIXELS_PER_BYTE: u64 = 1024;

/// `Ok` when a `width x height` image may be decoded under `max_pixels` from a file of `bytes`
/// bytes (see [`MAX_PIXELS_PER_BYTE`]).
fn check_size(width: u64, height: u64, max_pixels: u64, bytes: usize) -> Result<(), String> {
    if width == 0 || height == 0 {
        return Err(format!("{width} x {height} pixels: the image is empty"));
    }
    let pixels = width.saturating_mul(height);
    if pixels > max_pixels {
        return Err(format!(
            "{width} x {height} pixels is more than the limit of {max_pixels} pixels"
        ));
    }
    if pixels > (bytes as u64).saturating_mul(MAX_PIXELS_PER_BYTE) {
        return Err(format!(
            "truncated: {width} x {height} pixels cannot come from {bytes} bytes (at most \
             {MAX_PIXELS_PER_BYTE} pixels a byte)"
        ));
    }
    Ok(())
}

/// A Radiance HDR file's texels.
fn decode_hdr(bytes: &[u8], max_pixels: u64) -> Result<Image, String> {
    use image::codecs::hdr::HdrDecoder;
    use image::ImageDecoder;
    // the older `#?RGBE` signature is read by the lenient header parser, which takes the
    // signature line for a comment
    let strict = !bytes.starts_with(RGBE_MAGIC);
    if !bytes.starts_with(RADIANCE_MAGIC) && strict {
        return Err("not a Radiance HDR file (it does not begin with #?RADIANCE)".into());
    }
    let decoder = HdrDecoder::with_strictness(Cursor::new(bytes), strict).map_err(hdr_error)?;
    let (w, h) = decoder.dimensions();
    check_size(w as u64, h as u64, max_pixels, bytes.len())?;
    // every scanline takes at least 4 bytes (one RGBE pixel, or the run-length marker)
    if (h as u64) * 4 > bytes.len() as u64 {
        return Err(format!("truncated: {h} scanlines cannot fit in {} bytes", bytes.len()));
    }
    let decoded = image::DynamicImage::from_decoder(decoder).map_err(hdr_error)?;
    let rgb = decoded.into_rgb32f();
    let pixels = rgb.pixels().map(|p| Rgb::new(p[0], p[1], p[2])).collect();
    Ok(Image::from_pixels(w, h, pixels))
}

/// The image crate's HDR error in words, truncation named as such.
fn hdr_error(e: image::ImageError) -> String {
    match e {
        image::ImageError::IoError(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            "truncated: the file ends before its pixels do".into()
        }
        other => format!("not a valid Radiance HDR file: {other}"),
    }
}

/// The texels of an OpenEXR file's first layer with R, G and B channels.
fn decode_exr(bytes: &[u8], max_pixels: u64) -> Result<sahne_core::film::Image, String> {
    use exr::prelude::*;
    if !bytes.starts_with(&EXR_MAGIC) {
        return Err("not an OpenEXR file (it does not begin with the bytes 76 2f 31 01)".into());
    }
    let meta =
        exr::meta::MetaData::read_from_buffered(Cursor::new(bytes), false).map_err(exr_error)?;
    let mut chunks = 0u64;
    for header in &meta.headers {
        let size = header.layer_size;
        check_size(size.0 as u64, size.1 as u64, max_pixels, bytes.len())?;
        chunks = chunks.saturating_add(header.chunk_count as u64);
    }
    // the offset table alone holds 8 bytes per chunk
    if chunks.saturating_mul(8) > bytes.len() as u64 {
        return Err(format!("truncated: {chunks} blocks cannot fit in {} bytes", bytes.len()));
    }
    /// The texels being read: width and linear RGB.
    struct Texels {
        width: usize,
        pixels: Vec<Rgb>,
    }
    let reader = read()
        .no_deep_data()
        .largest_resolution_level()
        .rgb_channels(
            |size, _| Texels { width: size.0, pixels: vec![Rgb::BLACK; size.0 * size.1] },
            |t: &mut Texels, pos: Vec2<usize>, (r, g, b): (f32, f32, f32)| {
                let i = pos.1 * t.width + pos.0;
                if let Some(p) = t.pixels.get_mut(i) {
                    *p = Rgb::new(r, g, b);
                }
            },
        )
        .first_valid_layer()
        .all_attributes();
    // decompression on threads natively; wasm has none to start
    #[cfg(target_arch = "wasm32")]
    let reader = reader.non_parallel();
    let image = reader.from_buffered(Cursor::new(bytes)).map_err(exr_error)?;
    let layer = image.layer_data;
    let (w, h) = (layer.size.0, layer.size.1);
    let texels = layer.channel_data.pixels;
    let (Ok(width), Ok(height)) = (u32::try_from(w), u32::try_from(h)) else {
        return Err(format!("{w} x {h} pixels is too large"));
    };
    if texels.pixels.len() != w * h {
        return Err("the layer's pixels do not match its size".into());
    }
    Ok(sahne_core::film::Image::from_pixels(width, height, texels.pixels))
}

/// The exr crate's error in words, truncation named as such.
fn exr_error(e: exr::error::Error) -> String {
    match e {
        exr::error::Error::Io(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            "truncated: the file ends before its pixels do".into()
        }
        exr::error::Error::NotSupported(what) => {
            format!("an OpenEXR feature not supported: {what}")
        }
        other => format!("not a valid OpenEXR file: {other}"),
    }
}

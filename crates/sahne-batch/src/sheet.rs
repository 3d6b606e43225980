//! A product's sprite sheet from its frame files: the frames in a grid, row by row, as
//! `sahne turntable` lays them out, with the layout beside it as JSON.

use std::path::Path;

use crate::plan::Sheet;

/// Makes the sheet's PNG and JSON bytes from its frames (PNG files of one size).
pub fn compose(sheet: &Sheet) -> Result<(Vec<u8>, Vec<u8>), String> {
    let mut frames = Vec::with_capacity(sheet.frames.len());
    for (f, _) in &sheet.frames {
        let img = image::open(f).map_err(|e| format!("{}: {e}", f.display()))?.to_rgba8();
        frames.push(img);
    }
    let first = frames.first().ok_or("a sheet of no frames")?;
    let (w, h) = first.dimensions();
    if frames.iter().any(|f| f.dimensions() != (w, h)) {
        return Err("the frames are not all of one size".into());
    }
    let n = frames.len() as u32;
    let (columns, rows) = grid(n);
    // unused cells: transparent where the frames have coverage, black where they are opaque
    let opaque = frames.iter().all(|f| f.pixels().all(|p| p[3] == 255));
    let fill = image::Rgba([0, 0, 0, if opaque { 255 } else { 0 }]);
    let mut out = image::RgbaImage::from_pixel(w * columns, h * rows, fill);
    for (k, f) in frames.iter().enumerate() {
        let (cx, cy) = (k as u32 % columns, k as u32 / columns);
        image::imageops::replace(&mut out, f, (cx * w) as i64, (cy * h) as i64);
    }
    let (width, height) = (w * columns, h * rows);
    let (bytes, colour) = if opaque {
        let rgb = image::DynamicImage::ImageRgba8(out).to_rgb8().into_raw();
        (rgb, image::ExtendedColorType::Rgb8)
    } else {
        (out.into_raw(), image::ExtendedColorType::Rgba8)
    };
    let mut png = Vec::new();
    use image::ImageEncoder;
    image::codecs::png::PngEncoder::new_with_quality(
        &mut png,
        image::codecs::png::CompressionType::Fast,
        image::codecs::png::FilterType::Sub,
    )
    .write_image(&bytes, width, height, colour)
    .map_err(|e| e.to_string())?;
    let name = |p: &Path| p.file_name().map_or(String::new(), |n| n.to_string_lossy().into_owned());
    let files = sheet.frames.iter().map(|(f, _)| name(f)).collect();
    let layout =
        layout(&name(&sheet.path), [columns, rows], [w, h], sheet.azimuth, sheet.elevation, files);
    let json = serde_json::to_vec_pretty(&layout).map_err(|e| e.to_string())?;
    Ok((png, json))
}

/// The columns and rows of a sheet of `n` frames: a square grid, filled row by row.
pub fn grid(n: u32) -> (u32, u32) {
    let columns = (n.max(1) as f64).sqrt().ceil() as u32;
    (columns, n.div_ceil(columns))
}

/// A sheet's layout, as `sheet.json` gives it to a page: its image, its grid, each frame's size
/// in pixels, the azimuth of the first frame and the step (degrees), the elevation and the
/// frame files.
pub fn layout(
    image: &str,
    [columns, rows]: [u32; 2],
    [width, height]: [u32; 2],
    azimuth: [f64; 2],
    elevation: f64,
    files: Vec<String>,
) -> serde_json::Value {
    serde_json::json!({
        "image": image,
        "frames": files.len(),
        "columns": columns,
        "rows": rows,
        "frame_width": width,
        "frame_height": height,
        "azimuth_start": azimuth[0],
        "azimuth_step": azimuth[1],
        "elevation": elevation,
        "frame_files": files,
    })
}

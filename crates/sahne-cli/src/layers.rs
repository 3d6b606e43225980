//! `sahne render --layers DIR`: the picture taken apart at the primary hit, one linear EXR and
//! one 8-bit sRGB PNG per layer, whose colour layers add up to the beauty image.

use std::path::Path;
use std::sync::atomic::AtomicBool;

use anyhow::{anyhow, Context};
use sahne_core::film::Image;
use sahne_core::math::Rgb;
use sahne_core::render::render_layers;
use sahne_scene::Built;
use serde_json::json;

use crate::input::with_threads;
use crate::render::write_atomically;
use crate::Failure;

/// When `dir` is given, renders the layers of `built` and writes them into it: `beauty`,
/// `ambient` (with emission), `light-N` (direct light of each light), `reflection`,
/// `refraction`, `background` and `depth` (the depth of the ray tree; the PNG shows
/// depth / max_depth), each as `.exr` and `.png`, and `layers.json` naming them.
pub fn write(
    dir: Option<&Path>,
    built: &Built,
    threads: Option<u64>,
    quiet: bool,
) -> Result<(), Failure> {
    let Some(dir) = dir else { return Ok(()) };
    let Some(whitted) = built.integrator.whitted() else {
        return Err(crate::bad_input(anyhow!(
            "--layers takes the picture apart into the whitted integrator's terms; this scene is path traced (use --integrator whitted)"
        )));
    };
    std::fs::create_dir_all(dir)
        .map_err(|e| Failure::Other(anyhow!("cannot create {}: {e}", dir.display())))?;
    let cancel = AtomicBool::new(false);
    let start = std::time::Instant::now();
    let result = with_threads(threads.map(|t| t as usize), || {
        render_layers(&built.scene, whitted, &built.settings, &cancel, &|_| {})
    })?;
    let (layers, _) = result.ok_or_else(|| anyhow!("the render was cancelled"))?;
    let max_depth = built.integrator.max_depth().max(1) as f32;
    let depth_view = Image::from_pixels(
        layers.depth.width,
        layers.depth.height,
        layers.depth.pixels.iter().map(|d| Rgb::splat(d.r / max_depth)).collect(),
    );
    let mut files: Vec<(String, &Image, &Image)> =
        vec![("beauty".into(), &layers.beauty, &layers.beauty)];
    files.extend(layers.colour_layers().into_iter().map(|(n, i)| (n, i, i)));
    files.push(("depth".into(), &layers.depth, &depth_view));
    for (name, linear, view) in &files {
        let exr = sahne_io::encode_exr(linear).with_context(|| format!("encoding {name}.exr"))?;
        write_atomically(&dir.join(format!("{name}.exr")), &exr)?;
        let png = sahne_io::encode_png(view).with_context(|| format!("encoding {name}.png"))?;
        write_atomically(&dir.join(format!("{name}.png")), &png)?;
    }
    let lights: Vec<_> = (0..layers.lights.len()).map(|i| format!("light-{i}")).collect();
    let manifest = json!({
        "beauty": "beauty",
        "sum": layers.colour_layers().iter().map(|(n, _)| n.clone()).collect::<Vec<_>>(),
        "lights": lights,
        "depth": {"name": "depth", "max_depth": built.integrator.max_depth()},
    });
    write_atomically(
        &dir.join("layers.json"),
        serde_json::to_string_pretty(&manifest)?.as_bytes(),
    )?;
    if !quiet {
        eprintln!(
            "layers: {} images in {:.2} s -> {}",
            files.len(),
            start.elapsed().as_secs_f64(),
            dir.display()
        );
    }
    Ok(())
}

//! `sahne turntable`: a glTF model turning in its studio, as frame PNGs and a sprite sheet.

use std::path::PathBuf;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use anyhow::{anyhow, Context};
use clap::Args;
use sahne_core::film::tone::Display;
use sahne_core::film::{Film, Image, Tile};
use sahne_core::math::Rgb;
use sahne_core::render::{render_pass, Strata};
use sahne_scene::studio::DEFAULT_ORBIT;

use crate::input::{with_threads, Overrides};
use crate::model::{load_model, ModelArgs};
use crate::progress::Progress;
use crate::render::write_atomically;
use crate::{bad_input, Failure};

/// Arguments of `sahne turntable`.
#[derive(Args, Debug)]
pub struct TurntableArgs {
    /// The glTF model (.gltf or .glb).
    pub model: PathBuf,
    /// Number of frames in one full turn.
    #[arg(long, default_value_t = 36, value_parser = clap::value_parser!(u32).range(1..=720))]
    pub frames: u32,
    /// The folder to write into (made if missing): frame_000.png, ..., sheet.png (the frames in
    /// a grid, row by row), sheet.json (its layout) and turntable.html (a page to scrub it).
    #[arg(short, long, value_name = "DIR")]
    pub output: PathBuf,
    #[command(flatten)]
    pub overrides: Overrides,
    #[command(flatten)]
    pub model_args: ModelArgs,
    /// Worker threads (default: all cores).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=1024))]
    pub threads: Option<u64>,
    /// Print nothing but errors.
    #[arg(short, long)]
    pub quiet: bool,
}

/// Renders every frame and the sheet.
pub fn run(args: TurntableArgs) -> Result<(), Failure> {
    if !sahne_io::gltf::is_gltf_path(&args.model.to_string_lossy()) {
        return Err(bad_input(anyhow!(
            "{}: a turntable needs a glTF model (.gltf or .glb)",
            args.model.display()
        )));
    }
    if args.model_args.camera.is_some() {
        return Err(bad_input(anyhow!("--camera does not apply to a turntable: it orbits")));
    }
    let start = Instant::now();
    let loaded = load_model(&args.model)?.posed(&args.model_args)?;
    loaded.warn(args.quiet);
    std::fs::create_dir_all(&args.output)
        .map_err(|e| anyhow!("cannot make the folder {}: {e}", args.output.display()))?;
    let [az0, el] = args.model_args.orbit.unwrap_or(DEFAULT_ORBIT);
    let mut opts = args.model_args.studio_options(&args.overrides, 400, 2);
    opts.height = Some(args.overrides.height.unwrap_or(opts.width));
    opts.turntable = true;
    let n = args.frames;
    let mut frames: Vec<Image> = Vec::with_capacity(n as usize);
    // one coverage a pixel for each frame, on a transparent background
    let mut alphas: Vec<Vec<f32>> = Vec::new();
    let mut names = Vec::with_capacity(n as usize);
    for i in 0..n {
        opts.orbit = Some([az0 + 360.0 * i as f64 / n as f64, el]);
        let mut studio = loaded.studio(&opts)?;
        studio.desc.render.seed = 0;
        args.overrides.apply(&mut studio.desc, &args.model.display().to_string())?;
        args.model_args.background_into(&mut studio.desc);
        let built = loaded.build(&studio)?;
        let s = built.settings;
        let progress = Progress::new(Tile::grid(s.width, s.height, s.tile_size).len(), true);
        let cancel = AtomicBool::new(false);
        // one pass of all samples onto a fresh film: `render`'s image, to the bit, and its alpha
        let mut film = Film::new(s.width, s.height);
        let outcome = with_threads(args.threads.map(|t| t as usize), || {
            let tick = |_, _| progress.tick();
            let all = 0..s.samples;
            let (scene, integrator) = (&built.scene, &built.integrator);
            render_pass(scene, integrator, &s, &mut film, all, Strata::Whole, &cancel, &tick)
        })?;
        if !outcome.complete {
            return Err(anyhow!("the render was cancelled").into());
        }
        let alpha = (built.transparent || !film.is_opaque()).then(|| film.alpha());
        let image = film.into_image();
        let name = format!("frame_{i:03}.png");
        let png = sahne_io::ImageFormat::Png;
        let bytes = png
            .encode_shown(&image, alpha.as_deref(), &Display::default())
            .context("encoding a frame")?;
        write_atomically(&args.output.join(&name), &bytes)?;
        if !args.quiet {
            eprintln!(
                "frame {}/{n} (azimuth {:.1}) {:.1} s",
                i + 1,
                az0 + 360.0 * i as f64 / n as f64,
                start.elapsed().as_secs_f64()
            );
        }
        frames.push(image);
        alphas.extend(alpha);
        names.push(name);
    }
    let (w, h) = (frames[0].width, frames[0].height);
    let (columns, rows) = sahne_batch::sheet::grid(n);
    let picture = sheet(&frames, columns, rows);
    // the frames' coverage laid out as their pixels (unused cells uncovered)
    let sheet_alpha = (alphas.len() == frames.len()).then(|| {
        let cover =
            |a: &Vec<f32>| Image::from_pixels(w, h, a.iter().map(|&v| Rgb::splat(v)).collect());
        let grey: Vec<Image> = alphas.iter().map(cover).collect();
        sheet(&grey, columns, rows).pixels.iter().map(|p| p.r).collect::<Vec<f32>>()
    });
    let bytes = sahne_io::ImageFormat::Png
        .encode_shown(&picture, sheet_alpha.as_deref(), &Display::default())
        .context("encoding the sprite sheet")?;
    write_atomically(&args.output.join("sheet.png"), &bytes)?;
    let step = 360.0 / n as f64;
    let mut layout =
        sahne_batch::sheet::layout("sheet.png", [columns, rows], [w, h], [az0, step], el, names);

    if let (Some(a), Some(obj)) = (&args.model_args.animation, layout.as_object_mut()) {
        obj.insert("animation".into(), a.clone().into());
        obj.insert("animation_time".into(), args.model_args.animation_time.unwrap_or(0.0).into());
    }
    let json = serde_json::to_string_pretty(&layout).context("writing sheet.json")?;
    write_atomically(&args.output.join("sheet.json"), json.as_bytes())?;
    write_atomically(&args.output.join("turntable.html"), page(n, columns, w, h).as_bytes())?;
    if !args.quiet {
        eprintln!(
            "rendered {n} frames of {w}x{h} in {:.1} s -> {} (sheet.png: {columns}x{rows} frames)",
            start.elapsed().as_secs_f64(),
            args.output.display()
        );
    }
    Ok(())
}

/// The frames (or any images of one size) in a grid of `columns`, row by row; unused cells
/// are black.
fn sheet(frames: &[Image], columns: u32, rows: u32) -> Image {
    let (w, h) = (frames[0].width, frames[0].height);
    let mut out = Image::new(w * columns, h * rows);
    for (k, f) in frames.iter().enumerate() {
        let (cx, cy) = (k as u32 % columns, k as u32 / columns);
        for y in 0..h {
            let src = (y * w) as usize;
            let dst = ((cy * h + y) * out.width + cx * w) as usize;
            out.pixels[dst..dst + w as usize].copy_from_slice(&f.pixels[src..src + w as usize]);
        }
    }
    out
}

/// A page that scrubs the sheet with a slider or by dragging.
fn page(n: u32, columns: u32, w: u32, h: u32) -> String {
    format!(
        r#"<!doctype html>
<meta charset="utf-8">
<title>Sahne turntable</title>
<div id="v" style="width:{w}px;height:{h}px;background:url(sheet.png) 0 0;cursor:ew-resize"></div>
<input id="s" type="range" min="0" max="{last}" value="0" style="width:{w}px">
<script>
const v = document.getElementById("v"), s = document.getElementById("s");
const show = (i) => {{
  i = ((i % {n}) + {n}) % {n};
  s.value = i;
  v.style.backgroundPosition = `-${{(i % {columns}) * {w}}}px -${{Math.floor(i / {columns}) * {h}}}px`;
}};
s.oninput = () => show(+s.value);
let x0 = null, i0 = 0;
v.onpointerdown = (e) => {{ x0 = e.clientX; i0 = +s.value; v.setPointerCapture(e.pointerId); }};
v.onpointermove = (e) => {{ if (x0 !== null) show(i0 + Math.round((e.clientX - x0) / 8)); }};
v.onpointerup = () => {{ x0 = null; }};
</script>
"#,
        last = n - 1
    )
}

//! `sahne render`.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::{anyhow, Context};
use clap::Args;
use sahne_io::ImageFormat;

use crate::converge::{render_converging, Stop};
use crate::input::{load_timed_with, with_threads, LoadTimes, Overrides};
use crate::model::{load_model, ModelArgs};
use crate::{bad_input, Failure};

/// Arguments of `sahne render`.
#[derive(Args, Debug)]
pub struct RenderArgs {
    /// The scene file (.toml or .json), or a glTF model (.gltf or .glb) to show in a studio.
    pub scene: PathBuf,
    /// The image to write: .png (8-bit sRGB) or .exr (linear float); default: the scene's name
    /// with .png, in the current folder.
    #[arg(short, long, value_name = "OUT")]
    pub output: Option<PathBuf>,
    #[command(flatten)]
    pub overrides: Overrides,
    #[command(flatten)]
    pub model: ModelArgs,
    #[command(flatten)]
    pub limits: crate::limits::LimitArgs,
    /// Worker threads (default: all cores).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=1024))]
    pub threads: Option<u64>,
    /// Print nothing but errors.
    #[arg(short, long)]
    pub quiet: bool,
    /// Also write the picture taken apart (ambient, each light, reflection, refraction,
    /// background, ray-tree depth) into DIR, as .exr and .png.
    #[arg(long, value_name = "DIR")]
    pub layers: Option<PathBuf>,
    /// Stop after the pass where the estimated relative error of the image falls under TARGET
    /// (0.02 is 2 %); the samples (--samples or the scene's) are then the most a pixel gets.
    /// Decided between whole passes from the image itself, so the same flags give the same
    /// image. Each pass is then a stratified set of its own, so the image is not the one of
    /// the same samples without --noise or --time.
    #[arg(long, value_name = "TARGET", value_parser = parse_noise)]
    pub noise: Option<f64>,
    /// Stop rendering after SECONDS (the scene's loading not counted): the image is then that
    /// of the samples completed, which differs from run to run (whole tiles of the last pass
    /// keep their samples; the summary says how many a pixel got). The samples (--samples or
    /// the scene's) are the most a pixel gets.
    #[arg(long, value_name = "SECONDS", value_parser = parse_seconds)]
    pub time: Option<f64>,
    #[command(flatten)]
    pub farm: crate::farm::FarmArgs,
    /// With --nats: rows of tiles in each band, each band a task for one worker.
    #[arg(long, value_name = "ROWS", default_value_t = 4, value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub band_rows: u32,
}

fn parse_noise(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v > 0.0 && v.is_finite() => Ok(v),
        _ => Err(format!("`{s}` is not a relative error above 0, such as 0.02")),
    }
}

fn parse_seconds(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v > 0.0 && v <= 1e9 => Ok(v),
        _ => Err(format!("`{s}` is not a number of seconds above 0")),
    }
}

/// Renders and writes the image.
pub fn run(args: RenderArgs) -> Result<(), Failure> {
    let out = args.output.clone().unwrap_or_else(|| {
        let stem =
            args.scene.file_stem().map_or("render".into(), |s| s.to_string_lossy().into_owned());
        PathBuf::from(format!("{stem}.png"))
    });
    let format = ImageFormat::from_path(&out.to_string_lossy()).ok_or_else(|| {
        bad_input(anyhow!("{}: the output must end in .png or .exr", out.display()))
    })?;
    if args.farm.url().is_some() {
        if args.noise.is_some() || args.time.is_some() || args.layers.is_some() || args.model.any()
        {
            return Err(bad_input(anyhow!(
                "--nats renders a scene file's frame in bands: --noise, --time, --layers and the model options do not apply"
            )));
        }
        return crate::farm::render_bands(
            &args.farm,
            &args.scene,
            &args.overrides,
            args.band_rows,
            &out,
        );
    }
    let start = Instant::now();
    let is_model = sahne_io::gltf::is_gltf_path(&args.scene.to_string_lossy());
    if !is_model && args.model.any() {
        return Err(bad_input(anyhow!(
            "{}: --orbit, --zoom, --variant, --camera, --studio, --no-floor and --animation apply to glTF \
             models (.gltf, .glb) only",
            args.scene.display()
        )));
    }
    let (built, times) = if is_model {
        model_built(&args)?
    } else {
        load_timed_with(&args.scene, &args.overrides, &args.limits.limits(), |d| {
            args.model.background_into(d)
        })?
    };
    let s = built.settings;
    let stop = Stop { noise: args.noise, time: args.time.map(Duration::from_secs_f64) };
    let render_start = Instant::now();
    let (film, stats, stopped) = with_threads(args.threads.map(|t| t as usize), || {
        render_converging(&built, &stop, args.quiet)
    })?;
    let render_s = render_start.elapsed().as_secs_f64();
    let (fewest, most) = film.sample_range();
    let error = film.relative_error();
    let bytes = format
        .encode_film(film, built.transparent, &built.display)
        .context("encoding the image")?;
    write_atomically(&out, &bytes)?;
    crate::layers::write(args.layers.as_deref(), &built, args.threads, args.quiet)?;
    if !args.quiet {
        let mrays = stats.rays as f64 / 1e6;
        let spp = if fewest == most { format!("{most}") } else { format!("{fewest}-{most}") };
        let error = match error {
            Some(e) => format!("estimated error {:.2}%", e * 100.0),
            None => "estimated error unknown (1 sample)".to_string(),
        };
        eprintln!(
            "rendered {}x{}, {spp} spp in {render_s:.2} s (parse {:.2} s, build {:.2} s, total {:.2} s), {:.2} Mrays traced, {:.2} Mrays/s, {error}{} -> {}",
            s.width,
            s.height,
            times.parse,
            times.build,
            start.elapsed().as_secs_f64(),
            mrays,
            mrays / render_s.max(1e-9),
            stopped.describe(s.samples),
            out.display()
        );
    }
    // the command ends here: the operating system takes the scene's memory back at once, where
    // freeing a million objects one by one takes the last tens of milliseconds of a render
    std::mem::forget(built);
    Ok(())
}

/// Reads a glTF model and builds its studio scene.
fn model_built(args: &RenderArgs) -> Result<(sahne_scene::Built, LoadTimes), Failure> {
    let start = Instant::now();
    let loaded = load_model(&args.scene)?.posed(&args.model)?;
    loaded.warn(args.quiet);
    let parse = start.elapsed().as_secs_f64();
    let mut studio = loaded.studio(&args.model.studio_options(&args.overrides, 800, 4))?;
    studio.desc.render.seed = 0;
    args.overrides.apply(&mut studio.desc, &args.scene.display().to_string())?;
    args.model.background_into(&mut studio.desc);
    if !args.quiet {
        match &studio.file_camera {
            Some(c) => eprintln!("camera: the file's camera `{c}`"),
            None => eprintln!("camera: fitted to the model"),
        }
        let path = studio.desc.render.integrator == sahne_scene::desc::IntegratorDesc::Path;
        match studio.file_lights {
            0 if path => eprintln!("lights: the studio environment"),
            0 => eprintln!("lights: the studio's key, fill and rim lights"),
            n => eprintln!("lights: the file's {n} light{}", if n > 1 { "s" } else { "" }),
        }
    }
    let mut built = loaded.build(&studio)?;
    args.overrides.environment_into(&mut built, &args.limits.limits())?;
    Ok((built, LoadTimes { parse, build: start.elapsed().as_secs_f64() - parse }))
}

/// Writes `bytes` to `path` whole or not at all ([`sahne_io::write_atomically`]).
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), Failure> {
    sahne_io::write_atomically(path, bytes)
        .map_err(|e| Failure::Other(anyhow!("cannot write {}: {e}", path.display())))
}

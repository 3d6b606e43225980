//! Loading a scene file with the command line's overrides (put into the description before it
//! is validated, by `sahne_scene::parse_with_overrides`, so that `--samples 0` is refused by the
//! format's own check, under its flag's name).

use std::path::{Path, PathBuf};

use anyhow::anyhow;
use clap::Args;
use sahne_io::Limits;
use sahne_scene::desc::{EnvironmentType, IntegratorDesc, ToneMapDesc};
use sahne_scene::{Built, Format, OverrideSource, SceneDesc};

use crate::{bad_input, Failure};

/// Options that override the scene file's `[render]` table.
#[derive(Args, Debug, Clone, Default)]
pub struct Overrides {
    // the ranges are the format's, checked with the file's own keys (not by clap)
    /// Image width in pixels.
    #[arg(long)]
    pub width: Option<u32>,
    /// Image height in pixels.
    #[arg(long)]
    pub height: Option<u32>,
    /// Samples per pixel.
    #[arg(long)]
    pub samples: Option<u32>,
    /// Depth limit of the ray tree (the primary ray has depth 1).
    #[arg(long)]
    pub max_depth: Option<u32>,
    /// Random seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// The integrator: `whitted` (the paper's ray tracer) or `path` (the path tracer). Scene
    /// files default to their own (`whitted` unless they say); glTF models to `path`.
    #[arg(long, value_enum)]
    pub integrator: Option<IntegratorArg>,
    /// Light all around from an equirectangular image (.hdr or .exr), or `studio` (built in):
    /// replaces the scene's `[environment]`.
    #[arg(long, value_name = "FILE")]
    pub environment: Option<PathBuf>,
    /// Exposure in stops (a factor of 2^EV before tone mapping; 8-bit output only).
    #[arg(long, allow_negative_numbers = true)]
    pub exposure: Option<f64>,
    /// Tone mapping of 8-bit output.
    #[arg(long, value_enum)]
    pub tone_map: Option<ToneMapArg>,
    #[command(flatten)]
    pub pov: PovArgs,
}

/// How a POV-Ray scene (`.pov`) is read: the options of `render`, `check` and `convert`.
#[derive(Args, Debug, Clone, Default)]
pub struct PovArgs {
    /// A folder searched for a POV-Ray scene's `#include` files, after the scene's own
    /// (POV-Ray's `+L`); repeatable.
    #[arg(long = "include", value_name = "DIR")]
    pub include: Vec<PathBuf>,
    /// The value of a POV-Ray scene's `clock` (default 0).
    #[arg(long, allow_negative_numbers = true)]
    pub clock: Option<f64>,
    /// A POV-Ray scene's warnings (features read but not rendered) are errors.
    #[arg(long)]
    pub strict: bool,
}

/// `--integrator`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum IntegratorArg {
    /// The paper's recursive ray tracer.
    Whitted,
    /// The path tracer.
    Path,
}

impl From<IntegratorArg> for IntegratorDesc {
    fn from(a: IntegratorArg) -> Self {
        match a {
            IntegratorArg::Whitted => IntegratorDesc::Whitted,
            IntegratorArg::Path => IntegratorDesc::Path,
        }
    }
}

/// `--tone-map`.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ToneMapArg {
    /// Clamp (default).
    None,
    /// The ACES filmic fit of three.js.
    Aces,
    /// The Khronos PBR Neutral tone mapper.
    Neutral,
}

impl From<ToneMapArg> for ToneMapDesc {
    fn from(t: ToneMapArg) -> Self {
        match t {
            ToneMapArg::None => ToneMapDesc::None,
            ToneMapArg::Aces => ToneMapDesc::Aces,
            ToneMapArg::Neutral => ToneMapDesc::Neutral,
        }
    }
}

impl Overrides {
    /// These options as the scene crate's overrides (`--environment FILE` is read apart, by
    /// [`Overrides::environment_into`]).
    pub fn scene(&self) -> sahne_scene::Overrides {
        let studio = self.environment.as_deref() == Some(Path::new("studio"));
        sahne_scene::Overrides {
            width: self.width,
            height: self.height,
            samples: self.samples,
            max_depth: self.max_depth,
            seed: self.seed,
            integrator: self.integrator.map(Into::into),
            exposure: self.exposure,
            tone_map: self.tone_map.map(Into::into),
            environment: studio.then_some(EnvironmentType::Studio),
        }
    }

    /// Puts the overrides into a description made without a file (a glTF model's studio) and
    /// validates it, as a scene file's is: a bad value is named by its option.
    pub fn apply(&self, d: &mut SceneDesc, file: &str) -> Result<(), Failure> {
        sahne_scene::apply_overrides(d, &self.scene(), OverrideSource::Cli, file).map_err(bad_input)
    }

    /// Puts `--environment FILE` into a built scene (read from where the command line names it,
    /// not from the scene's folder).
    pub fn environment_into(&self, built: &mut Built, limits: &Limits) -> Result<(), Failure> {
        let Some(file) = self.environment.as_deref().filter(|f| *f != Path::new("studio")) else {
            return Ok(());
        };
        let name = file.display().to_string();
        let bytes = sahne_io::read_file_with_limits(file, limits)
            .map_err(|e| bad_input(anyhow!("--environment {name}: cannot read it: {e}")))?;
        let image = sahne_io::decode_environment(&bytes, &name, max_environment_pixels(limits))
            .map_err(|e| bad_input(anyhow!("--environment: {e}")))?;
        let visible = built.scene.environment().is_none() || built.scene.environment_visible();
        let env = sahne_core::light::environment::Environment::from_image(image, 1.0, 0.0);
        built.scene.set_environment(Some(env), visible);
        Ok(())
    }
}

/// Reads, validates and builds the scene at `path` with `overrides`; every problem is bad input.
pub fn load(path: &Path, overrides: &Overrides) -> Result<Built, Failure> {
    load_timed(path, overrides, &Limits::DEFAULT).map(|(b, _)| b)
}

/// The pixels an environment image may have: the build's own bound, lowered by `limits`.
fn max_environment_pixels(limits: &Limits) -> u64 {
    sahne_scene::MAX_ENVIRONMENT_PIXELS.min(limits.max_image_pixels)
}

/// Seconds spent reading and parsing, and building (assets and BVH).
#[derive(Clone, Copy, Debug, Default)]
pub struct LoadTimes {
    /// Reading and parsing the file, with validation.
    pub parse: f64,
    /// Loading assets, making primitives and building the BVH.
    pub build: f64,
}

/// As [`load`], within `limits` (the file, its assets, the problems collected), with the time
/// each step took.
pub fn load_timed(
    path: &Path,
    overrides: &Overrides,
    limits: &Limits,
) -> Result<(Built, LoadTimes), Failure> {
    load_timed_with(path, overrides, limits, |_| {})
}

/// As [`load_timed`], with `edit` applied to the description after the overrides.
pub fn load_timed_with(
    path: &Path,
    overrides: &Overrides,
    limits: &Limits,
    edit: impl FnOnce(&mut SceneDesc),
) -> Result<(Built, LoadTimes), Failure> {
    let start = std::time::Instant::now();
    let (mut desc, dir, name) = read_desc(path, overrides, limits)?;
    edit(&mut desc);
    let assets = sahne_io::DirResolver::with_limits(dir, *limits);
    let parse = start.elapsed().as_secs_f64();
    let models = sahne_scene::Models::new();
    let mut built = sahne_scene::build_with_limits(desc, &assets, &name, &models, false, limits)
        .map_err(bad_input)?;
    overrides.environment_into(&mut built, limits)?;
    Ok((built, LoadTimes { parse, build: start.elapsed().as_secs_f64() - parse }))
}

/// Reads, validates and builds the scene at `path` within `limits`, and summarises it as the
/// server and the page do (`sahne check`).
pub fn load_summary(
    path: &Path,
    overrides: &Overrides,
    limits: &Limits,
) -> Result<sahne_scene::SceneSummary, Failure> {
    let (desc, dir, name) = read_desc(path, overrides, limits)?;
    let assets = sahne_io::DirResolver::with_limits(dir, *limits);
    let models = sahne_scene::Models::new();
    let (_, summary) = sahne_scene::build_summarized(desc, &assets, &name, &models, false, limits)
        .map_err(bad_input)?;
    Ok(summary)
}

/// Reads and validates the scene at `path` with `overrides`: the description, the folder its
/// files are relative to, and its name in messages.
fn read_desc(
    path: &Path,
    overrides: &Overrides,
    limits: &Limits,
) -> Result<(SceneDesc, PathBuf, String), Failure> {
    let name = path.display().to_string();
    if name.to_ascii_lowercase().ends_with(".pov") {
        return read_pov(path, overrides, limits);
    }
    let format = Format::from_path(&name).ok_or_else(|| {
        bad_input(anyhow!("{name}: unknown scene format: expected a .toml, .json or .pov file"))
    })?;
    let cannot = |e: &dyn std::fmt::Display| anyhow!("{name}: cannot read the scene file: {e}");
    let bytes = sahne_io::read_file_with_limits(path, limits).map_err(|e| bad_input(cannot(&e)))?;
    let text = String::from_utf8(bytes).map_err(|e| bad_input(cannot(&e)))?;
    let desc = sahne_scene::parse_with_overrides(
        &text,
        format,
        &name,
        &overrides.scene(),
        OverrideSource::Cli,
        limits,
    )
    .map_err(bad_input)?;
    drop(text);
    let dir: PathBuf = path.parent().map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    let dir = if dir.as_os_str().is_empty() { PathBuf::from(".") } else { dir };
    Ok((desc, dir, name))
}

/// Reads a POV-Ray scene through `sahne-pov` (warnings to stderr), then applies `overrides`
/// and validates it as a scene file is.
fn read_pov(
    path: &Path,
    overrides: &Overrides,
    limits: &Limits,
) -> Result<(SceneDesc, PathBuf, String), Failure> {
    let name = path.display().to_string();
    let converted = convert_pov(path, overrides, limits)?;
    for w in &converted.warnings {
        eprintln!("{w}");
    }
    let mut desc = converted.desc;
    sahne_scene::apply_overrides(&mut desc, &overrides.scene(), OverrideSource::Cli, &name)
        .map_err(bad_input)?;
    let dir: PathBuf = path.parent().map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    let dir = if dir.as_os_str().is_empty() { PathBuf::from(".") } else { dir };
    Ok((desc, dir, name))
}

/// Reads a POV-Ray scene and converts it to Sahne's description, with its warnings; under
/// `--strict` a warning is an error.
pub fn convert_pov(
    path: &Path,
    overrides: &Overrides,
    limits: &Limits,
) -> Result<sahne_pov::scene::Converted, Failure> {
    let name = path.display().to_string();
    let cannot = |e: &dyn std::fmt::Display| anyhow!("{name}: cannot read the scene file: {e}");
    let bytes = sahne_io::read_file_with_limits(path, limits).map_err(|e| bad_input(cannot(&e)))?;
    let text = String::from_utf8(bytes).map_err(|e| bad_input(cannot(&e)))?;
    // image_width and image_height are the size asked for; one side alone keeps POV-Ray's
    // default 4:3
    let image_size = match (overrides.width, overrides.height) {
        (Some(w), Some(h)) => Some((w, h)),
        (Some(w), None) => Some((w, (w * 3 / 4).max(1))),
        (None, Some(h)) => Some(((h * 4 / 3).max(1), h)),
        (None, None) => None,
    };
    let opts = sahne_pov::Options {
        include_dirs: overrides.pov.include.clone(),
        system_includes: true,
        image_size,
        clock: overrides.pov.clock.unwrap_or(0.0),
        ..sahne_pov::Options::default()
    };
    let converted = sahne_pov::load(&text, path, &opts, &sahne_pov::FsLoader)
        .map_err(|e| bad_input(anyhow!("{e}")))?;
    // the scene's `#debug` texts, as POV-Ray prints them on its console
    let debug: String = converted.messages.concat();
    if !debug.is_empty() {
        eprint!("{debug}");
        if !debug.ends_with('\n') {
            eprintln!();
        }
    }
    if overrides.pov.strict && !converted.warnings.is_empty() {
        let all: Vec<String> = converted.warnings.iter().map(ToString::to_string).collect();
        return Err(bad_input(anyhow!(
            "{name}: {} feature(s) not rendered (--strict):\n{}",
            all.len(),
            all.join("\n")
        )));
    }
    Ok(converted)
}

/// Runs `f` on a rayon pool of `threads` threads (all cores when `None`).
pub fn with_threads<T: Send>(
    threads: Option<usize>,
    f: impl FnOnce() -> T + Send,
) -> Result<T, Failure> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads.unwrap_or(0)).build()?;
    Ok(pool.install(f))
}

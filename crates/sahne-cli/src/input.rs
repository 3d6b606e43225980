//! Loading a scene file with the command line's overrides.

use std::path::{Path, PathBuf};

use anyhow::anyhow;
use clap::Args;
use sahne_scene::desc::{EnvironmentDesc, EnvironmentType, IntegratorDesc, ToneMapDesc};
use sahne_scene::{Built, Format, SceneDesc};

use crate::{bad_input, Failure};

/// Options that override the scene file's `[render]` table.
#[derive(Args, Debug, Clone, Default)]
pub struct Overrides {
    /// Image width in pixels.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=sahne_scene::MAX_IMAGE_SIDE as i64))]
    pub width: Option<u32>,
    /// Image height in pixels.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..=sahne_scene::MAX_IMAGE_SIDE as i64))]
    pub height: Option<u32>,
    /// Samples per pixel.
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub samples: Option<u32>,
    /// Depth limit of the ray tree (the primary ray has depth 1).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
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
    #[arg(long, allow_negative_numbers = true, value_parser = parse_exposure)]
    pub exposure: Option<f64>,
    /// Tone mapping of 8-bit output.
    #[arg(long, value_enum)]
    pub tone_map: Option<ToneMapArg>,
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

fn parse_exposure(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v.abs() <= 64.0 => Ok(v),
        _ => Err(format!("expected a number of stops between -64 and 64, found `{s}`")),
    }
}

impl Overrides {
    /// Puts the overrides into a scene description.
    pub fn apply(&self, d: &mut SceneDesc) {
        let r = &mut d.render;
        r.width = self.width.unwrap_or(r.width);
        r.height = self.height.unwrap_or(r.height);
        r.samples = self.samples.unwrap_or(r.samples);
        r.max_depth = self.max_depth.unwrap_or(r.max_depth);
        r.seed = self.seed.unwrap_or(r.seed);
        if let Some(i) = self.integrator {
            r.integrator = i.into();
        }
        if let Some(e) = self.exposure {
            r.exposure = e;
        }
        if let Some(t) = self.tone_map {
            r.tone_map = match t {
                ToneMapArg::None => ToneMapDesc::None,
                ToneMapArg::Aces => ToneMapDesc::Aces,
                ToneMapArg::Neutral => ToneMapDesc::Neutral,
            };
        }
        if self.environment.as_deref() == Some(Path::new("studio")) {
            let visible = d.environment.as_ref().is_none_or(|e| e.visible);
            d.environment = Some(EnvironmentDesc {
                kind: Some(EnvironmentType::Studio),
                visible,
                ..EnvironmentDesc::default()
            });
        }
    }

    /// Puts `--environment FILE` into a built scene (read from where the command line names it,
    /// not from the scene's folder).
    pub fn environment_into(&self, built: &mut Built) -> Result<(), Failure> {
        let Some(file) = self.environment.as_deref().filter(|f| *f != Path::new("studio")) else {
            return Ok(());
        };
        let name = file.display().to_string();
        let bytes = sahne_io::read_file(file)
            .map_err(|e| bad_input(anyhow!("--environment {name}: cannot read it: {e}")))?;
        let image =
            sahne_io::decode_environment(&bytes, &name, sahne_scene::MAX_ENVIRONMENT_PIXELS)
                .map_err(|e| bad_input(anyhow!("--environment: {e}")))?;
        let visible = built.scene.environment().is_none() || built.scene.environment_visible();
        let env = sahne_core::light::environment::Environment::from_image(image, 1.0, 0.0);
        built.scene.set_environment(Some(env), visible);
        Ok(())
    }
}

/// Reads, validates and builds the scene at `path` with `overrides`; every problem is bad input.
pub fn load(path: &Path, overrides: &Overrides) -> Result<Built, Failure> {
    load_timed(path, overrides).map(|(b, _)| b)
}

/// Seconds spent reading and parsing, and building (assets and BVH).
#[derive(Clone, Copy, Debug, Default)]
pub struct LoadTimes {
    /// Reading and parsing the file, with validation.
    pub parse: f64,
    /// Loading assets, making primitives and building the BVH.
    pub build: f64,
}

/// As [`load`], with the time each step took.
pub fn load_timed(path: &Path, overrides: &Overrides) -> Result<(Built, LoadTimes), Failure> {
    load_timed_with(path, overrides, |_| {})
}

/// As [`load_timed`], with `edit` applied to the description after the overrides.
pub fn load_timed_with(
    path: &Path,
    overrides: &Overrides,
    edit: impl FnOnce(&mut SceneDesc),
) -> Result<(Built, LoadTimes), Failure> {
    let start = std::time::Instant::now();
    let name = path.display().to_string();
    let format = Format::from_path(&name).ok_or_else(|| {
        bad_input(anyhow!("{name}: unknown scene format: expected a .toml or .json file"))
    })?;
    let cannot = |e: &dyn std::fmt::Display| anyhow!("{name}: cannot read the scene file: {e}");
    let bytes = sahne_io::read_file(path).map_err(|e| bad_input(cannot(&e)))?;
    let text = String::from_utf8(bytes).map_err(|e| bad_input(cannot(&e)))?;
    let mut desc = sahne_scene::parse(&text, format, &name).map_err(bad_input)?;
    drop(text);
    overrides.apply(&mut desc);
    edit(&mut desc);
    let dir: PathBuf = path.parent().map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    let dir = if dir.as_os_str().is_empty() { PathBuf::from(".") } else { dir };
    let assets = sahne_io::DirResolver::new(dir);
    let parse = start.elapsed().as_secs_f64();
    let mut built = sahne_scene::build(desc, &assets, &name).map_err(bad_input)?;
    overrides.environment_into(&mut built)?;
    Ok((built, LoadTimes { parse, build: start.elapsed().as_secs_f64() - parse }))
}

/// Runs `f` on a rayon pool of `threads` threads (all cores when `None`).
pub fn with_threads<T: Send>(
    threads: Option<usize>,
    f: impl FnOnce() -> T + Send,
) -> Result<T, Failure> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads.unwrap_or(0)).build()?;
    Ok(pool.install(f))
}

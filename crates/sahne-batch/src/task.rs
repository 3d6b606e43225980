//! One picture of a job, self-contained: its files by content hash and how to take it. The same
//! [`TaskSpec`] renders here and on a farm's worker, to the same sums.

use std::collections::BTreeMap;
use std::ops::Range;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use rayon::prelude::*;
use sahne_core::film::{Film, Tile, TileSums};
use sahne_core::render::{render_onto, render_pass, Passes, RenderStats, Strata};
use sahne_io::gltf::Model;
use sahne_io::AssetResolver;
use sahne_scene::desc::{
    BackgroundDesc, EnvironmentDesc, EnvironmentType, IntegratorDesc, ToneMapDesc,
};
use sahne_scene::studio::{studio, StudioOptions, DEFAULT_ORBIT};
use sahne_scene::values::ColorDesc;
use sahne_scene::{Built, Format, Models, OverrideSource, Overrides};
use serde::{Deserialize, Serialize};

use crate::bundle::sha256_hex;
use crate::sums::Sums;

/// A product picture's defaults: width (and height), pixels.
pub const DEFAULT_WIDTH: u32 = 400;
/// A product picture's default samples per pixel.
pub const DEFAULT_SAMPLES: u32 = 16;

/// What a picture is made from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// A glTF model in the studio.
    Model,
    /// A scene file.
    Scene,
}

/// How to take the picture. `None` keeps the scene file's own value (or, for a model, Sahne's
/// default).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Shot {
    /// Width, pixels.
    pub width: Option<u32>,
    /// Height, pixels.
    pub height: Option<u32>,
    /// Samples per pixel (the most, with `noise`).
    pub samples: Option<u32>,
    /// Stop after the pass where the estimated relative error is under this.
    pub noise: Option<f64>,
    /// Random seed.
    pub seed: Option<u64>,
    /// Depth limit.
    pub max_depth: Option<u32>,
    /// The integrator.
    pub integrator: Option<IntegratorDesc>,
    /// `studio`, or the bundle path of an environment image.
    pub environment: Option<String>,
    /// Exposure, stops.
    pub exposure: Option<f64>,
    /// Tone mapping.
    pub tone_map: Option<ToneMapDesc>,
    /// A model's material variant.
    pub variant: Option<String>,
    /// A model's camera azimuth and elevation, degrees.
    pub orbit: Option<[f64; 2]>,
    /// A model's zoom.
    pub zoom: Option<f64>,
    /// A linear background colour, or (`None` here and `transparent`) none.
    pub background: Option<[f64; 3]>,
    /// Alpha 0 where camera rays escape.
    pub transparent: bool,
    /// Leave out a model's floor.
    pub no_floor: bool,
    /// Frame a model for every turn about its vertical axis (a turntable's frames).
    pub turntable: bool,
    /// A model's animation (its index) and the time in it, seconds, to pose the model at.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pose: Option<(usize, f64)>,
}

/// A picture: its files and its shot. Everything it depends on is in it, so its
/// [`TaskSpec::key`] says when a picture made before is still this one.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TaskSpec {
    /// A model or a scene file.
    pub kind: Kind,
    /// The main file's path in `files`.
    pub main: String,
    /// Each file's path (relative to the main file's folder) and SHA-256.
    pub files: BTreeMap<String, String>,
    /// How to take it.
    pub shot: Shot,
}

impl TaskSpec {
    /// SHA-256 of the spec and of the renderer's version: equal keys, equal pictures.
    pub fn key(&self) -> String {
        let json = serde_json::to_vec(self).unwrap_or_default();
        let version = concat!("sahne ", env!("CARGO_PKG_VERSION"), "\n");
        sha256_hex(&[version.as_bytes(), &json].concat())
    }
}

/// Why a picture could not be made.
#[derive(Clone, Debug, thiserror::Error)]
pub enum TaskError {
    /// Its scene, model or settings are bad: trying again will not help.
    #[error("{0}")]
    Input(String),
    /// Anything else (a file that went missing, a full disk).
    #[error("{0}")]
    Other(String),
}

/// Builds the picture's scene from `files` (`model`: the main file already imported, to skip
/// importing it again).
pub fn build(
    spec: &TaskSpec,
    files: &dyn AssetResolver,
    model: Option<Arc<Model>>,
) -> Result<Built, TaskError> {
    let bad = |e: &dyn std::fmt::Display| TaskError::Input(e.to_string());
    let s = &spec.shot;
    let overrides = Overrides {
        width: s.width,
        height: s.height,
        samples: s.samples,
        max_depth: s.max_depth,
        seed: s.seed,
        integrator: s.integrator,
        exposure: s.exposure,
        tone_map: s.tone_map,
        environment: (s.environment.as_deref() == Some("studio"))
            .then_some(EnvironmentType::Studio),
    };
    let image = s.environment.as_ref().filter(|e| *e != "studio");
    let mut models = Models::new();
    let mut desc = match spec.kind {
        Kind::Scene => {
            let format = Format::from_path(&spec.main).ok_or_else(|| {
                TaskError::Input(format!("{}: not a .toml or .json scene", spec.main))
            })?;
            let text = String::from_utf8(files.load(&spec.main).map_err(|e| bad(&e))?)
                .map_err(|e| TaskError::Input(format!("{}: not UTF-8 text: {e}", spec.main)))?;
            let limits = sahne_io::Limits::DEFAULT;
            let mut d = sahne_scene::parse_with_overrides(
                &text,
                format,
                &spec.main,
                &overrides,
                OverrideSource::Job,
                &limits,
            )
            .map_err(|e| bad(&e))?;
            if let Some(file) = image {
                let visible = d.environment.as_ref().is_none_or(|e| e.visible);
                d.environment = Some(EnvironmentDesc {
                    file: Some(file.clone()),
                    visible,
                    ..Default::default()
                });
            }
            d
        }
        Kind::Model => {
            let model = match model {
                Some(m) => m,
                None => {
                    let bytes = files.load(&spec.main).map_err(|e| bad(&e))?;
                    Arc::new(
                        sahne_io::gltf::import_gltf(&bytes, &spec.main, files)
                            .map_err(|e| bad(&e))?,
                    )
                }
            };
            // the model as imported, posed here for this picture (a pose is cheap: 0.15 ms for
            // 4,672 skinned triangles in a debug build)
            let model = match s.pose {
                Some((animation, time)) => Arc::new(
                    model
                        .posed_by(&animation.to_string(), time)
                        .map_err(|e| TaskError::Input(format!("{}: {e}", spec.main)))?,
                ),
                None => model,
            };
            let width = s.width.unwrap_or(DEFAULT_WIDTH);
            let opts = StudioOptions {
                width,
                height: Some(s.height.unwrap_or(width)),
                samples: s.samples.unwrap_or(DEFAULT_SAMPLES),
                max_depth: s.max_depth.unwrap_or(5),
                orbit: Some(s.orbit.unwrap_or(DEFAULT_ORBIT)),
                zoom: s.zoom.unwrap_or(1.0),
                background: s.background,
                variant: s.variant.clone(),
                camera: None,
                studio_only: false,
                no_floor: s.no_floor,
                turntable: s.turntable,
                integrator: s.integrator.unwrap_or(IntegratorDesc::Path),
                environment: image.map(|f| EnvironmentDesc {
                    file: Some(f.clone()),
                    visible: false,
                    ..Default::default()
                }),
                orientation: None,
                scale: None,
            };
            let mut st =
                studio(&model, &spec.main, &opts).map_err(|e| TaskError::Input(e.to_string()))?;
            st.desc.render.seed = 0;
            sahne_scene::apply_overrides(&mut st.desc, &overrides, OverrideSource::Job, &spec.main)
                .map_err(|e| bad(&e))?;
            models.insert(spec.main.clone(), model);
            st.desc
        }
    };
    if s.transparent {
        desc.render.background = BackgroundDesc::Transparent;
    } else if let (Some(c), Kind::Scene) = (s.background, spec.kind) {
        desc.render.background = BackgroundDesc::Color(ColorDesc(c));
    }
    sahne_scene::build_with(desc, files, &spec.main, &models).map_err(|e| bad(&e))
}

/// Rows of tiles of a picture: a band of a large frame, or all of it.
pub type Band = Range<u32>;

/// The tile rows of a `built` picture.
pub fn tile_rows(built: &Built) -> u32 {
    let s = &built.settings;
    s.height.div_ceil(s.tile_size.max(1))
}

/// Renders the picture (or the tile rows `band` of it), on the current rayon pool. A whole
/// picture may stop early at `spec.shot.noise`; a band takes all samples in one pass (which is
/// what the whole picture's passes add up to, to the bit), so a band never has a noise target.
/// `None` when `cancel` was raised.
pub fn render(
    built: &Built,
    noise: Option<f64>,
    band: Option<Band>,
    cancel: &AtomicBool,
) -> Option<Sums> {
    let s = &built.settings;
    let grid = Tile::grid(s.width, s.height, s.tile_size);
    let tiles = match band {
        Some(rows) => {
            let in_band = |t: &Tile| rows.contains(&(t.y0 / s.tile_size.max(1)));
            let tiles: Vec<Tile> = grid.into_iter().filter(in_band).collect();
            let all = 0..s.samples;
            let done: Option<Vec<TileSums>> = tiles
                .into_par_iter()
                .map(|t| {
                    let mut sums = TileSums::new(t);
                    let scene = &built.scene;
                    render_onto(
                        scene,
                        &built.integrator,
                        s,
                        &mut sums,
                        all.clone(),
                        Strata::Whole,
                        cancel,
                    )?;
                    Some(sums)
                })
                .collect();
            done?
        }
        None => {
            let film = converge(built, noise, cancel)?;
            grid.iter().filter_map(|t| film.tile_sums(t)).collect()
        }
    };
    Some(Sums::new(built, tiles))
}

/// How a [`converge_with`] ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ended {
    /// Every pass is in; no target was asked for.
    Samples,
    /// The estimated error fell under the target after a pass.
    Noise,
    /// Every pass is in, and the error is still over the target.
    Cap,
    /// `cancel` was raised within a pass.
    Cancelled,
}

/// A film rendered by the pass schedule, and how it ended.
pub struct Converged {
    /// The film.
    pub film: Film,
    /// Rays and tiles.
    pub stats: RenderStats,
    /// Why it stopped.
    pub ended: Ended,
}

/// The whole picture by the core's pass schedule, on the current rayon pool: without a target
/// it ends as one pass of all samples would, to the bit (`Strata::Whole`); a render that may
/// stop early (a noise target, a time limit) takes each pass stratified by itself
/// (`Strata::PerPass`) and stops after the pass that brings the estimated error under `noise`,
/// or within the pass where `cancel` is raised. `tick` hears of each tile of a pass of `n`
/// samples as `n` (a progress bar's tile-samples). One loop for `sahne render`, the batch and
/// the farm.
pub fn converge_with(
    built: &Built,
    noise: Option<f64>,
    strata: Strata,
    cancel: &AtomicBool,
    tick: &(dyn Fn(usize) + Sync),
) -> Converged {
    let s = &built.settings;
    let mut film = Film::new(s.width, s.height);
    let mut stats = RenderStats::default();
    let mut ended = Ended::Samples;
    for pass in Passes::new(s.samples).ranges() {
        let size = pass.len();
        let on_tile = |_, _| tick(size);
        let out = render_pass(
            &built.scene,
            &built.integrator,
            s,
            &mut film,
            pass,
            strata,
            cancel,
            &on_tile,
        );
        stats.rays += out.stats.rays;
        stats.tiles += out.stats.tiles;
        if !out.complete {
            ended = Ended::Cancelled;
            break;
        }
        if let Some(target) = noise {
            if film.relative_error().is_some_and(|e| e < target) {
                ended = Ended::Noise;
                break;
            }
            ended = Ended::Cap;
        }
    }
    Converged { film, stats, ended }
}

/// [`converge_with`] for a picture of the batch: `None` when cancelled.
pub fn converge(built: &Built, noise: Option<f64>, cancel: &AtomicBool) -> Option<Film> {
    let strata = if noise.is_some() { Strata::PerPass } else { Strata::Whole };
    let c = converge_with(built, noise, strata, cancel, &|_| {});
    (c.ended != Ended::Cancelled).then_some(c.film)
}

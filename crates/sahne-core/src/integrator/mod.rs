//! Integrators: how a ray's radiance is estimated.

mod catcher;
#[cfg(test)]
mod filter_tests;
mod fog;
mod footprint;
mod layers;
#[cfg(test)]
mod no_shadow_tests;
mod path;
#[cfg(feature = "json")]
mod path_json;
mod path_record;
mod sample;
#[cfg(test)]
mod stacked_tests;
mod tinted_shadow;
mod whitted;

pub use fog::Fog;
pub use layers::{layer_names, SampleLayers};
pub use path::{power_heuristic, EnvSampling, PathTracer, Strategy};
#[cfg(feature = "json")]
pub use path_json::sampled_path_json;
pub use path_record::{
    BsdfRecord, EmissionRecord, LightOutcome, LightRecord, PathEnd, PathVertex, RouletteRecord,
    SampledPath,
};
pub use sample::{CatcherSample, Sample};
pub use whitted::{Whitted, WhittedOptions, WhittedWith};

use crate::geometry::Ray;
use crate::math::Rgb;
use crate::sampler::Rng;
use crate::scene::Scene;

/// Counters kept while tracing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RayStats {
    /// Rays cast: primary, secondary and shadow rays (each segment of a shadow ray that passes
    /// through transparent surfaces counts once).
    pub rays: u64,
}

impl std::ops::AddAssign for RayStats {
    fn add_assign(&mut self, o: RayStats) {
        self.rays += o.rays;
    }
}

/// Estimates the radiance arriving along a camera ray.
pub trait Integrator: Sync {
    /// The radiance along `ray` (a primary ray). All randomness comes from `rng`.
    fn radiance(&self, scene: &Scene, ray: Ray, rng: &mut Rng, stats: &mut RayStats) -> Rgb;

    /// The colour and coverage (alpha) of camera ray `ray`, with the shadow catcher's part kept
    /// apart ([`Sample`]): what the renderer adds to the film. The same random numbers as
    /// [`Integrator::radiance`], and `Sample::flattened` is its colour, to the bit, where no
    /// shadow catcher is hit. By default the radiance at full coverage: right for integrators
    /// of scenes without a transparent background or a catcher.
    fn sample(&self, scene: &Scene, ray: Ray, rng: &mut Rng, stats: &mut RayStats) -> Sample {
        Sample::opaque(self.radiance(scene, ray, rng, stats))
    }
}

/// The integrator a scene asks for (`render.integrator`), chosen in one place (the scene
/// builder) and handed to every front end.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IntegratorKind {
    /// The paper's recursive ray tracer, exactly as the format defines it.
    Whitted(Whitted),
    /// The path tracer.
    Path(PathTracer),
}

impl IntegratorKind {
    /// The depth limit; the camera ray has depth 1.
    pub fn max_depth(&self) -> u32 {
        match self {
            IntegratorKind::Whitted(w) => w.max_depth,
            IntegratorKind::Path(p) => p.max_depth,
        }
    }

    /// The same integrator with another depth limit.
    pub fn with_max_depth(self, max_depth: u32) -> Self {
        match self {
            IntegratorKind::Whitted(_) => IntegratorKind::Whitted(Whitted { max_depth }),
            IntegratorKind::Path(p) => IntegratorKind::Path(PathTracer { max_depth, ..p }),
        }
    }

    /// The name the format gives it: `whitted` or `path`.
    pub fn name(&self) -> &'static str {
        match self {
            IntegratorKind::Whitted(_) => "whitted",
            IntegratorKind::Path(_) => "path",
        }
    }

    /// The Whitted integrator, for what only it can show (its ray tree, its layers, the
    /// lesson's terms); `None` for the path tracer.
    pub fn whitted(&self) -> Option<&Whitted> {
        match self {
            IntegratorKind::Whitted(w) => Some(w),
            IntegratorKind::Path(_) => None,
        }
    }
}

impl Integrator for IntegratorKind {
    #[inline]
    fn radiance(&self, scene: &Scene, ray: Ray, rng: &mut Rng, stats: &mut RayStats) -> Rgb {
        match self {
            IntegratorKind::Whitted(w) => w.radiance(scene, ray, rng, stats),
            IntegratorKind::Path(p) => p.radiance(scene, ray, rng, stats),
        }
    }

    #[inline]
    fn sample(&self, scene: &Scene, ray: Ray, rng: &mut Rng, stats: &mut RayStats) -> Sample {
        match self {
            IntegratorKind::Whitted(w) => w.sample(scene, ray, rng, stats),
            IntegratorKind::Path(p) => p.sample(scene, ray, rng, stats),
        }
    }
}

//! Integrators: how a ray's radiance is estimated.

mod layers;
mod whitted;

pub use layers::SampleLayers;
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
}

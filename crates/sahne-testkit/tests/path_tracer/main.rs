//! Statistical tests of the path tracer through the whole pipeline (scene text, builder, scene,
//! integrator): white furnaces, the agreement of its sampling strategies, analytic answers,
//! emitting surfaces and determinism.
//!
//! Every estimate comes from fixed seeds, so each test gives the same numbers on every run; the
//! thresholds are error bars (`K_SIGMA` standard errors, estimated from the samples) that pass
//! for these seeds with room to spare and that a real bias of a few percent would break.

mod analytic;
mod determinism;
mod emitters;
mod furnace;
mod mis;
mod record;

use sahne_core::geometry::Ray;
use sahne_core::integrator::{PathTracer, RayStats};
use sahne_core::math::{Rgb, Vec3};
use sahne_core::render::pixel_sample;
use sahne_core::sampler::Rng;
use sahne_scene::{Built, Format};
use sahne_testkit::{load_text, repo_root};

/// Error bars of four standard errors.
pub const K_SIGMA: f64 = 4.0;

/// A scene from TOML text.
pub fn scene(text: &str) -> Built {
    load_text(text, Format::Toml, &repo_root()).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// The path tracer the scene asks for (`integrator = "path"`).
pub fn path_tracer(built: &Built) -> PathTracer {
    match built.integrator {
        sahne_core::integrator::IntegratorKind::Path(p) => p,
        other => panic!("the scene asks for {}, not path", other.name()),
    }
}

/// The grey value of a colour: the mean of its channels.
pub fn grey(c: Rgb) -> f64 {
    (c.r as f64 + c.g as f64 + c.b as f64) / 3.0
}

/// Running sums of independent samples of one quantity.
#[derive(Clone, Copy, Debug, Default)]
pub struct Stat {
    /// Number of samples.
    pub n: f64,
    sum: f64,
    sq: f64,
}

impl Stat {
    /// Adds one sample.
    pub fn add(&mut self, x: f64) {
        self.n += 1.0;
        self.sum += x;
        self.sq += x * x;
    }

    /// The sample mean.
    pub fn mean(&self) -> f64 {
        self.sum / self.n
    }

    /// The unbiased sample variance of one sample.
    pub fn var(&self) -> f64 {
        let m = self.mean();
        ((self.sq - self.n * m * m) / (self.n - 1.0)).max(0.0)
    }

    /// The standard error of the mean.
    pub fn se(&self) -> f64 {
        (self.var() / self.n).sqrt()
    }
}

/// `n` independent estimates of the grey radiance along `ray` (sample `k` keyed by
/// `(seed, k, 17)`).
pub fn along(built: &Built, pt: &PathTracer, ray: Ray, n: u32, seed: u64) -> Stat {
    let mut s = Stat::default();
    let mut stats = RayStats::default();
    for k in 0..n {
        let mut rng = Rng::new(seed, k as u64, 17);
        s.add(grey(pt.li(&built.scene, ray, &mut rng, &mut stats)));
    }
    s
}

/// The ray from `from` through `to`.
pub fn ray_to(from: [f32; 3], to: [f32; 3]) -> Ray {
    let (a, b) = (Vec3::from(from), Vec3::from(to));
    Ray::new(a, (b - a).normalize())
}

/// The estimate of a region of the image: the mean grey value of its pixels, the standard error
/// of that mean (from each pixel's own sample variance: pixels are independent), and the mean
/// variance of one sample.
#[derive(Clone, Copy, Debug)]
pub struct Region {
    /// Mean over the region's pixels and samples.
    pub mean: f64,
    /// Standard error of `mean`.
    pub se: f64,
    /// The variance of one sample, averaged over the pixels.
    pub var: f64,
}

/// Renders the half-open pixel rectangle `[x0, y0, x1, y1]` of `built`'s camera with `pt`, `spp`
/// samples a pixel, under the scene's seed (the same camera rays and random numbers as a
/// render).
pub fn region(built: &Built, pt: &PathTracer, rect: [u32; 4], spp: u32) -> Region {
    let [x0, y0, x1, y1] = rect;
    let mut settings = built.settings;
    settings.samples = spp;
    let mut stats = RayStats::default();
    let (mut sum, mut var_sum, mut pixels) = (0.0, 0.0, 0.0);
    for y in y0..y1 {
        for x in x0..x1 {
            let mut s = Stat::default();
            for k in 0..spp {
                let (ray, mut rng) = pixel_sample(&built.scene, &settings, x, y, k);
                s.add(grey(pt.li(&built.scene, ray, &mut rng, &mut stats)));
            }
            sum += s.mean();
            var_sum += s.var();
            pixels += 1.0;
        }
    }
    let n = pixels;
    Region { mean: sum / n, se: (var_sum / spp as f64).sqrt() / n, var: var_sum / n }
}

/// True when two independent estimates agree within `K_SIGMA` combined standard errors plus a
/// relative model tolerance `rel`.
pub fn agree(a: f64, a_se: f64, b: f64, b_se: f64, rel: f64) -> bool {
    (a - b).abs() <= K_SIGMA * (a_se * a_se + b_se * b_se).sqrt() + rel * b.abs()
}

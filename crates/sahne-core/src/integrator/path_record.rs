//! One sample of the path tracer, recorded while it is traced: every vertex with what it picked
//! up (emission, the light sample) and how the path went on (the BSDF sample, Russian
//! roulette), and why it ended. For people who learn how path tracing works and for finding
//! the path of a firefly.
//!
//! The recording is the renderer's own loop ([`PathTracer::li`]): the loop is generic over a
//! [`Record`]er, and rendering uses [`NoRecord`], whose methods are empty and whose closures are
//! never called, so the recorded sample is the rendered one to the bit. Its radiance is, in
//! this order, the sum over the vertices of the emission's and the light sample's
//! `contribution`, then the end's ([`SampledPath::sum_of_parts`]).

use glam::Vec3;

use super::{PathTracer, RayStats};
use crate::bsdf::BsdfSample;
use crate::geometry::{Ray, SurfaceInteraction};
use crate::light::Emitter;
use crate::math::Rgb;
use crate::sampler::Rng;
use crate::scene::Scene;

/// One sample of one pixel as the path tracer traced it.
#[derive(Clone, Debug, PartialEq)]
pub struct SampledPath {
    /// The camera ray's origin (world space).
    pub origin: Vec3,
    /// The camera ray's unit direction.
    pub direction: Vec3,
    /// The surfaces the path scattered at (or stopped on), from the camera on.
    pub vertices: Vec<PathVertex>,
    /// Why the path ended, and what its last ray brought.
    pub end: PathEnd,
    /// The sample's value: what the renderer adds to the pixel (before the film leaves out a
    /// NaN or infinite sample).
    pub radiance: Rgb,
}

/// A surface point of a path.
#[derive(Clone, Debug, PartialEq)]
pub struct PathVertex {
    /// The depth of the ray that arrived here: 1 for the camera ray.
    pub depth: u32,
    /// The point (world space).
    pub point: Vec3,
    /// The shading normal (unit, world space, on the side of the geometric normal).
    pub normal: Vec3,
    /// True when the ray arrived on the front of the geometric normal.
    pub front_face: bool,
    /// Index of the primitive in the scene.
    pub prim: u32,
    /// Index of the object in the scene file's `objects`.
    pub object: u32,
    /// Index into the scene's materials.
    pub material: u32,
    /// The path throughput on arrival (after a volume's attenuation along the segment): the
    /// factor of everything this vertex picks up.
    pub throughput: Rgb,
    /// Light the surface emits towards the path, if it emits.
    pub emission: Option<EmissionRecord>,
    /// Next-event estimation at this vertex, if the surface has a non-delta lobe and the scene
    /// an emitter.
    pub light: Option<LightRecord>,
    /// The direction the path went on in, if it did.
    pub bsdf: Option<BsdfRecord>,
    /// The Russian roulette played after the BSDF sample, if it was.
    pub roulette: Option<RouletteRecord>,
}

impl PathVertex {
    /// The vertex at `si` on primitive `prim`, reached by a ray of depth `depth` with
    /// throughput `beta`; nothing gathered yet.
    pub(crate) fn at(
        scene: &Scene,
        si: &SurfaceInteraction,
        prim: u32,
        depth: u32,
        beta: Rgb,
    ) -> PathVertex {
        let p = scene.primitive(prim);
        PathVertex {
            depth,
            point: si.p,
            normal: si.ns,
            front_face: si.front_face,
            prim,
            object: p.object,
            material: p.material,
            throughput: beta,
            emission: None,
            light: None,
            bsdf: None,
            roulette: None,
        }
    }
}

/// Emitted light met by a BSDF-sampled ray (at a vertex, or at the end of the path).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EmissionRecord {
    /// The radiance emitted towards the path.
    pub le: Rgb,
    /// Its MIS weight against light sampling (1 after the camera or a delta lobe).
    pub weight: f32,
    /// What it adds to the sample: throughput x `le` x `weight`.
    pub contribution: Rgb,
}

/// What a light sample found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightOutcome {
    /// The emitter gave no direction (facing away, zero density, black).
    NoSample,
    /// Left to BSDF sampling (the `BsdfOnly` strategy and a light a ray can meet).
    Skipped,
    /// The BSDF does not scatter from the light's direction towards the path.
    BsdfZero,
    /// The shadow ray was blocked.
    Shadowed,
    /// The light arrived (possibly through partly covered surfaces: see `visibility`).
    Lit,
}

impl LightOutcome {
    /// The lower-case name used in JSON and text output.
    pub fn name(self) -> &'static str {
        match self {
            LightOutcome::NoSample => "no_sample",
            LightOutcome::Skipped => "skipped",
            LightOutcome::BsdfZero => "bsdf_zero",
            LightOutcome::Shadowed => "shadowed",
            LightOutcome::Lit => "lit",
        }
    }
}

/// Next-event estimation at a vertex: one emitter chosen by power, one point or direction on it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightRecord {
    /// The emitter chosen.
    pub emitter: Emitter,
    /// The probability of having chosen it.
    pub pmf: f32,
    /// The unit direction towards the sample (zero when there is none).
    pub wi: Vec3,
    /// The sampled point; `None` for a direction (directional light, environment) or no sample.
    pub point: Option<Vec3>,
    /// The radiance (or, for a delta light, the irradiance) arriving from the sample, unshadowed.
    pub li: Rgb,
    /// The solid-angle pdf of the sample on the emitter (not times `pmf`); for a delta light 1.
    pub pdf: f32,
    /// A delta light (point, spot, directional): no MIS.
    pub delta: bool,
    /// The solid-angle pdf with which the BSDF would have drawn `wi`.
    pub bsdf_pdf: f32,
    /// The MIS weight of the sample against BSDF sampling (power heuristic of `pmf * pdf`
    /// against `bsdf_pdf`; 1 for a delta light or a single strategy).
    pub weight: f32,
    /// The fraction of the shadow ray that got through (alpha-covered surfaces).
    pub visibility: f32,
    /// What it found.
    pub outcome: LightOutcome,
    /// What it adds to the sample: throughput x f x `li` x `visibility` x `weight` / (`pmf` x
    /// `pdf`).
    pub contribution: Rgb,
}

impl LightRecord {
    fn new(emitter: Emitter, pmf: f32) -> LightRecord {
        LightRecord {
            emitter,
            pmf,
            wi: Vec3::ZERO,
            point: None,
            li: Rgb::BLACK,
            pdf: 0.0,
            delta: false,
            bsdf_pdf: 0.0,
            weight: 0.0,
            visibility: 0.0,
            outcome: LightOutcome::NoSample,
            contribution: Rgb::BLACK,
        }
    }
}

/// The BSDF sample that continued the path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BsdfRecord {
    /// The drawn unit direction (world space, away from the surface).
    pub wi: Vec3,
    /// f(wo, wi) |cos|: for a delta lobe its weight.
    pub f: Rgb,
    /// The solid-angle pdf of `wi`; for a delta lobe the probability of having chosen it.
    pub pdf: f32,
    /// Drawn from a delta lobe (a mirror or smooth glass).
    pub delta: bool,
    /// `wi` crosses the surface.
    pub transmitted: bool,
    /// The throughput factor `f / pdf`.
    pub weight: Rgb,
}

impl BsdfRecord {
    pub(crate) fn of(bs: &BsdfSample, weight: Rgb) -> BsdfRecord {
        BsdfRecord {
            wi: bs.wi,
            f: bs.f,
            pdf: bs.pdf,
            delta: bs.delta,
            transmitted: bs.transmitted,
            weight,
        }
    }

    /// The kind of lobe, as far as the sample tells: `specular` (delta) or `glossy/diffuse`,
    /// `reflection` or `transmission`.
    pub fn lobe(&self) -> &'static str {
        match (self.delta, self.transmitted) {
            (true, false) => "specular reflection",
            (true, true) => "specular transmission",
            (false, false) => "reflection",
            (false, true) => "transmission",
        }
    }
}

/// Russian roulette after a BSDF sample (Arvo and Kirk 1990; pbrt-v4 section 13.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RouletteRecord {
    /// The probability of going on.
    pub q: f32,
    /// Whether the path went on (its throughput then divided by `q`).
    pub survived: bool,
}

/// Why a path ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PathEnd {
    /// The last ray left the scene: the environment (MIS-weighted) or the background.
    Escaped {
        /// The ray's unit direction.
        direction: Vec3,
        /// True for the environment, false for the background colour.
        environment: bool,
        /// What the ray brought, with its weight and contribution.
        emission: EmissionRecord,
    },
    /// The last ray met a light of the scene's `lights` (an area light's surface).
    HitLight {
        /// Index in the scene's `lights`.
        light: u32,
        /// The point met.
        point: Vec3,
        /// What the light sent, with its weight and contribution.
        emission: EmissionRecord,
    },
    /// The last vertex does not scatter (an unlit material).
    Unlit,
    /// The last vertex is at the depth limit: it gathered direct light, and its BSDF ray only
    /// looked for emitters.
    MaxDepth,
    /// Russian roulette stopped it (see the last vertex's `roulette`).
    Roulette,
    /// The BSDF drew no direction, or the throughput became zero or not finite.
    Absorbed,
    /// The ray passed more partly covered surfaces than the path tracer allows.
    PassThroughLimit,
}

impl PathEnd {
    /// The lower-case name used in JSON and text output.
    pub fn name(&self) -> &'static str {
        match self {
            PathEnd::Escaped { environment: true, .. } => "environment",
            PathEnd::Escaped { environment: false, .. } => "background",
            PathEnd::HitLight { .. } => "light",
            PathEnd::Unlit => "unlit",
            PathEnd::MaxDepth => "max_depth",
            PathEnd::Roulette => "roulette",
            PathEnd::Absorbed => "absorbed",
            PathEnd::PassThroughLimit => "pass_through_limit",
        }
    }

    /// What the last ray brought, for an escaped ray or a light met.
    pub fn emission(&self) -> Option<&EmissionRecord> {
        match self {
            PathEnd::Escaped { emission, .. } | PathEnd::HitLight { emission, .. } => {
                Some(emission)
            }
            _ => None,
        }
    }
}

impl SampledPath {
    /// Recomputes the radiance from the parts, in the renderer's order: each vertex's emission
    /// and light sample, then what the last ray brought.
    pub fn sum_of_parts(&self) -> Rgb {
        let mut l = Rgb::BLACK;
        for v in &self.vertices {
            if let Some(e) = &v.emission {
                l += e.contribution;
            }
            if let Some(s) = &v.light {
                l += s.contribution;
            }
        }
        if let Some(e) = self.end.emission() {
            l += e.contribution;
        }
        l
    }
}

/// What the path loop tells while it traces. Every argument is a closure, called only by a
/// recorder that keeps it: [`NoRecord`] calls none, so rendering computes nothing more.
pub(crate) trait Record {
    /// A new vertex.
    fn vertex(&mut self, f: impl FnOnce() -> PathVertex);
    /// Changes the last vertex.
    fn edit(&mut self, f: impl FnOnce(&mut PathVertex));
    /// The path ended.
    fn end(&mut self, f: impl FnOnce() -> PathEnd);

    /// Begins the light sample of the last vertex.
    #[inline(always)]
    fn light_begin(&mut self, emitter: Emitter, pmf: f32) {
        self.edit(|v| v.light = Some(LightRecord::new(emitter, pmf)));
    }

    /// Changes the light sample of the last vertex.
    #[inline(always)]
    fn light(&mut self, f: impl FnOnce(&mut LightRecord)) {
        self.edit(|v| {
            if let Some(l) = v.light.as_mut() {
                f(l);
            }
        });
    }
}

/// The recorder of rendering: keeps nothing.
pub(crate) struct NoRecord;

impl Record for NoRecord {
    #[inline(always)]
    fn vertex(&mut self, _: impl FnOnce() -> PathVertex) {}
    #[inline(always)]
    fn edit(&mut self, _: impl FnOnce(&mut PathVertex)) {}
    #[inline(always)]
    fn end(&mut self, _: impl FnOnce() -> PathEnd) {}
}

/// The recorder of [`PathTracer::trace_path`].
#[derive(Default)]
struct Recording {
    vertices: Vec<PathVertex>,
    end: Option<PathEnd>,
}

impl Record for Recording {
    fn vertex(&mut self, f: impl FnOnce() -> PathVertex) {
        self.vertices.push(f());
    }

    fn edit(&mut self, f: impl FnOnce(&mut PathVertex)) {
        if let Some(v) = self.vertices.last_mut() {
            f(v);
        }
    }

    fn end(&mut self, f: impl FnOnce() -> PathEnd) {
        self.end = Some(f());
    }
}

impl PathTracer {
    /// Traces camera ray `ray` as [`PathTracer::li`] does (the same code, the same random
    /// numbers from `rng`) and records the path. Use [`crate::render::pixel_sample`] for the
    /// ray and `rng` of a pixel's sample to get the sample the film holds.
    pub fn trace_path(
        &self,
        scene: &Scene,
        ray: Ray,
        rng: &mut Rng,
        stats: &mut RayStats,
    ) -> SampledPath {
        let mut rec = Recording::default();
        let radiance = self.li_with(scene, ray, rng, stats, &mut rec).flattened();
        debug_assert!(rec.end.is_some(), "every way out of the path loop records its end");
        SampledPath {
            origin: ray.origin,
            direction: ray.dir.normalize_or_zero(),
            vertices: rec.vertices,
            end: rec.end.unwrap_or(PathEnd::Absorbed),
            radiance,
        }
    }
}

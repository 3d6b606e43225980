//! The "path" integrator (`scene-format.md`, "Physically based rendering"): unidirectional path
//! tracing of the rendering equation (Kajiya 1986) with next-event estimation at every vertex,
//! combined with BSDF sampling by multiple importance sampling with the power heuristic (Veach
//! and Guibas 1995), emitters chosen by power, and Russian roulette (the structure of pbrt-v4's
//! `PathIntegrator`, "Physically Based Rendering", 4th ed., section 13.4).
//!
//! Depth: `max_depth` counts rays as for "whitted", the camera ray being depth 1, and the vertex
//! the last ray lands on still gathers direct light: light sampling there, and the BSDF ray
//! from it only to meet an emitter. So paths have up to `max_depth + 1` segments, as in Mitsuba 3
//! with `max_depth + 1`.

use glam::{Vec2, Vec3};

use super::path_record::{
    BsdfRecord, EmissionRecord, LightOutcome, NoRecord, PathEnd, PathVertex, Record, RouletteRecord,
};
use super::{footprint, Integrator, RayStats, Sample};
use crate::bsdf::Towards;
use crate::geometry::{offset_point, spawn_ray, spawn_ray_to, Hit, Ray, SurfaceInteraction};
use crate::light::environment::Environment;
use crate::light::{emits_towards, Emitter};
use crate::math::Rgb;
use crate::sampler::Rng;
use crate::scene::Scene;
use crate::shape::Shape;
use crate::texture::Filtering;

/// The path tracer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PathTracer {
    /// The depth limit; the camera ray has depth 1.
    pub max_depth: u32,
    /// How direct light is found: both strategies weighed by MIS (the default), or one alone
    /// (for tests that the strategies agree).
    pub strategy: Strategy,
    /// How light sampling draws directions towards an image environment.
    pub env_sampling: EnvSampling,
}

/// The estimators of direct light the path tracer combines. Each alone is unbiased for every
/// emitter it can find (a delta light is always found by light sampling, an emitter that light
/// sampling cannot draw always by the BSDF), so all three converge to the same image.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Strategy {
    /// Light sampling and BSDF sampling weighed by the power heuristic (Veach 1997, 9.2.4).
    #[default]
    Mis,
    /// Light sampling only: light met by a BSDF-sampled ray counts only where light sampling
    /// could not have drawn it (after a delta lobe, or an emitter of light pdf 0).
    LightOnly,
    /// BSDF sampling only: light sampling is kept for delta lights alone (no BSDF ray meets
    /// them), and everything else is found by the BSDF's rays.
    BsdfOnly,
}

/// How light sampling draws a direction towards the environment.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum EnvSampling {
    /// In proportion to luminance times solid angle ([`crate::light::environment::Environment::sample`]).
    #[default]
    Importance,
    /// Uniformly over the sphere (pdf `1 / (4 pi)`), for tests of the importance sampling.
    Uniform,
}

impl PathTracer {
    /// The path tracer with depth limit `max_depth` and the default strategies (MIS,
    /// environment importance sampling).
    pub fn new(max_depth: u32) -> PathTracer {
        PathTracer { max_depth, strategy: Strategy::Mis, env_sampling: EnvSampling::Importance }
    }
}

/// Russian roulette starts on rays of this depth (Mitsuba 3's default `rr_depth`).
const RR_DEPTH: u32 = 5;
/// Crossings of partly covered surfaces (alpha) that a ray may pass before it stops.
const MAX_PASS_THROUGH: u32 = 64;

/// The power heuristic with exponent 2: the weight of a strategy of pdf `a` against one of
/// pdf `b` (Veach 1997, section 9.2.4).
#[inline]
pub fn power_heuristic(a: f32, b: f32) -> f32 {
    let (a2, b2) = (a * a, b * b);
    if a2 + b2 > 0.0 && a2.is_finite() {
        a2 / (a2 + b2)
    } else if a.is_infinite() {
        1.0
    } else {
        0.0
    }
}

/// The front-face normal of a primitive at a point: the winding's for triangles (emission
/// leaves the side its vertices run counter-clockwise from), the outward one elsewhere.
fn front_normal(shape: &Shape, si: &SurfaceInteraction) -> Vec3 {
    match shape {
        Shape::Triangle(t) => (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]).normalize_or_zero(),
        _ => si.ng,
    }
}

impl Integrator for PathTracer {
    fn radiance(&self, scene: &Scene, ray: Ray, rng: &mut Rng, stats: &mut RayStats) -> Rgb {
        self.li(scene, ray, rng, stats)
    }

    fn sample(&self, scene: &Scene, ray: Ray, rng: &mut Rng, stats: &mut RayStats) -> Sample {
        self.li_sample(scene, ray, rng, stats)
    }
}

/// What a path's last scattering event was, for weighing the light its next ray meets.
#[derive(Clone, Copy)]
struct Bounce {
    /// The ray came from the camera or a delta lobe: nothing else could have found what it
    /// meets, so it counts fully.
    specular: bool,
    /// The solid-angle pdf of the BSDF sample that made the ray.
    pdf: f32,
}

impl PathTracer {
    /// The radiance arriving along camera ray `ray` (a shadow catcher's ratio taken from this
    /// one sample: [`Sample::flattened`]).
    pub fn li(&self, scene: &Scene, ray: Ray, rng: &mut Rng, stats: &mut RayStats) -> Rgb {
        self.li_sample(scene, ray, rng, stats).flattened()
    }

    /// The radiance and coverage of camera ray `ray`, a shadow catcher's terms apart.
    pub fn li_sample(
        &self,
        scene: &Scene,
        ray: Ray,
        rng: &mut Rng,
        stats: &mut RayStats,
    ) -> Sample {
        self.li_with(scene, ray, rng, stats, &mut NoRecord)
    }

    /// [`PathTracer::li_sample`], telling `rec` what it does: the one path loop of rendering
    /// and of [`PathTracer::trace_path`].
    pub(crate) fn li_with(
        &self,
        scene: &Scene,
        mut ray: Ray,
        rng: &mut Rng,
        stats: &mut RayStats,
        rec: &mut impl Record,
    ) -> Sample {
        let emitters = scene.emitters();
        let mut l = Rgb::BLACK;
        let mut beta = Rgb::WHITE;
        let mut eta_scale = 1.0f32;
        let mut depth = 1u32;
        let mut bounce = Bounce { specular: true, pdf: 0.0 };
        let mut passes = 0u32;
        // ray differentials: the camera's, kept through delta lobes only (pbrt-v4's approach)
        let filtering = scene.filters_textures();
        let mut diff = if filtering { scene.camera().differential(&ray) } else { None };
        loop {
            stats.rays += 1;
            let hit = scene.intersect(&ray, f32::INFINITY);
            let t_hit = hit.map_or(f32::INFINITY, |h| h.t);
            if let Some((i, lh)) = scene.light_hit(&ray, t_hit) {
                let w = self.weight(bounce, emitters.pmf_light(i) * lh.pdf);
                let c = beta * lh.le * w;
                l += c;
                rec.end(|| PathEnd::HitLight {
                    light: i,
                    point: ray.at(lh.t),
                    emission: EmissionRecord { le: lh.le, weight: w, contribution: c },
                });
                break;
            }
            let Some(hit) = hit else {
                if depth == 1 && scene.transparent_background() {
                    // the camera sees through to the page: no colour, no coverage
                    rec.end(|| PathEnd::Escaped {
                        direction: ray.dir.normalize_or_zero(),
                        environment: false,
                        emission: EmissionRecord {
                            le: Rgb::BLACK,
                            weight: 1.0,
                            contribution: Rgb::BLACK,
                        },
                    });
                    return Sample { rgb: l, alpha: 0.0, catcher: None };
                }
                let (le, w, environment) = self.escaped(scene, &ray, depth, bounce);
                let c = beta * if environment { le * w } else { le };
                l += c;
                rec.end(|| PathEnd::Escaped {
                    direction: ray.dir.normalize_or_zero(),
                    environment,
                    emission: EmissionRecord { le, weight: w, contribution: c },
                });
                break;
            };
            let material = scene.material_at(&hit);
            let mut si = scene.interaction(&ray, &hit, material.needs_uv());
            let dp = if filtering { footprint::at(scene, &mut si, diff, material) } else { None };
            // emission is filtered only where no light sample is weighed against it
            let f = Filtering { emission: bounce.specular, ..scene.filtering() };
            let sp = material.at_filtered(&si, &f);
            let wo = -ray.dir;
            if sp.coverage < 1.0 && rng.next_f32() >= sp.coverage {
                // the ray passes where the surface is not (alpha): same path, same depth
                passes += 1;
                if passes > MAX_PASS_THROUGH {
                    rec.end(|| PathEnd::PassThroughLimit);
                    break;
                }
                ray = spawn_ray(si.p, si.ng, ray.dir);
                continue;
            }
            if depth == 1 && scene.is_shadow_catcher(hit.prim) {
                let (le, w, environment) = self.escaped(scene, &ray, depth, bounce);
                let behind = if environment { le * w } else { le };
                let c = self.catch(scene, &si, wo, behind, rng, stats);
                let alpha = if scene.transparent_background() { 0.0 } else { 1.0 };
                return Sample { rgb: l, alpha, catcher: Some(c) };
            }
            if !si.front_face && !sp.sigma_t.is_black() {
                // the segment ran inside an attenuating volume (Beer-Lambert)
                let d = hit.t * ray.dir.length();
                let s = sp.sigma_t;
                beta = beta * Rgb::new((-s.r * d).exp(), (-s.g * d).exp(), (-s.b * d).exp());
            }
            rec.vertex(|| PathVertex::at(scene, &si, hit.prim, depth, beta));
            if !sp.emission.is_black() {
                let shape = &scene.primitive(hit.prim).shape;
                if emits_towards(front_normal(shape, &si), wo, sp.two_sided) {
                    let pdf = if bounce.specular {
                        0.0
                    } else if let Some(pdf) = shape.solid_angle_pdf(ray.origin) {
                        // a sphere seen from outside: light sampling draws its cone
                        emitters.pmf_surface(hit.prim) * pdf
                    } else {
                        let area = shape.area().unwrap_or(0.0);
                        let cos = si.ng.dot(wo).abs();
                        let d = hit.t * ray.dir.length();
                        if area > 0.0 && cos > 0.0 {
                            emitters.pmf_surface(hit.prim) * d * d / (area * cos)
                        } else {
                            0.0
                        }
                    };
                    let w = self.weight(bounce, pdf);
                    let c = beta * sp.emission * w;
                    l += c;
                    rec.edit(|v| {
                        v.emission =
                            Some(EmissionRecord { le: sp.emission, weight: w, contribution: c })
                    });
                }
            }
            if sp.unlit || depth > self.max_depth {
                rec.end(|| if sp.unlit { PathEnd::Unlit } else { PathEnd::MaxDepth });
                break;
            }
            // the BSDF as `wo` sees it, for the light sample and the BSDF sample alike
            let Some(bsdf) = sp.bsdf.towards(wo) else {
                rec.end(|| PathEnd::Absorbed);
                break;
            };
            if sp.bsdf.has_non_delta() {
                if let Some((e, pmf)) = emitters.sample(rng.next_f32()) {
                    let u = rng.next_vec2();
                    rec.light_begin(e, pmf);
                    let c = beta * self.direct(scene, e, pmf, &si, &bsdf, u, stats, rec);
                    l += c;
                    rec.light(|s| s.contribution = c);
                }
            }
            let Some(bs) = bsdf.sample(rng.next_f32(), rng.next_vec2()) else {
                rec.end(|| PathEnd::Absorbed);
                break;
            };
            if bs.pdf.is_nan() || bs.pdf <= 0.0 || bs.f.is_black() {
                rec.end(|| PathEnd::Absorbed);
                break;
            }
            let weight = bs.f / bs.pdf;
            rec.edit(|v| v.bsdf = Some(BsdfRecord::of(&bs, weight)));
            beta = beta * weight;
            if bs.transmitted {
                eta_scale *= bs.eta * bs.eta;
            }
            bounce = Bounce { specular: bs.delta, pdf: bs.pdf };
            diff = footprint::follow(diff, dp, &si, &bs, wo);
            depth += 1;
            if depth >= RR_DEPTH {
                let q = (beta.max_channel() * eta_scale).min(0.95);
                let survived = !(q.is_nan() || rng.next_f32() >= q);
                rec.edit(|v| v.roulette = Some(RouletteRecord { q, survived }));
                if !survived {
                    rec.end(|| PathEnd::Roulette);
                    break;
                }
                beta = beta / q;
            }
            if !(beta.max_channel() > 0.0 && beta.max_channel().is_finite()) {
                rec.end(|| PathEnd::Absorbed);
                break;
            }
            ray = spawn_ray(si.p, si.ng, bs.wi);
        }
        Sample::opaque(l)
    }

    /// What a ray that leaves the scene brings: the environment's radiance and its MIS weight
    /// against its sampling (and true), or the background (weight 1, false).
    fn escaped(&self, scene: &Scene, ray: &Ray, depth: u32, bounce: Bounce) -> (Rgb, f32, bool) {
        match scene.environment() {
            Some(env) if depth > 1 || scene.environment_visible() => {
                let dir = ray.dir.normalize();
                let pdf = scene.emitters().pmf_environment() * self.env_pdf(env, dir);
                (env.radiance(dir), self.weight(bounce, pdf), true)
            }
            _ => (scene.background(), 1.0, false),
        }
    }

    /// The solid-angle density with which light sampling draws `dir` towards `env`.
    #[inline]
    fn env_pdf(&self, env: &Environment, dir: Vec3) -> f32 {
        match self.env_sampling {
            EnvSampling::Importance => env.pdf(dir),
            EnvSampling::Uniform => UNIFORM_SPHERE_PDF,
        }
    }

    /// The weight of light met by a BSDF-sampled ray, against light sampling with solid-angle
    /// pdf `light_pdf` (0: light sampling could not have found it).
    #[inline]
    fn weight(&self, bounce: Bounce, light_pdf: f32) -> f32 {
        if bounce.specular {
            return 1.0;
        }
        match self.strategy {
            Strategy::Mis => power_heuristic(bounce.pdf, light_pdf),
            // light sampling found it, unless it could not have
            Strategy::LightOnly => {
                if light_pdf > 0.0 {
                    0.0
                } else {
                    1.0
                }
            }
            Strategy::BsdfOnly => 1.0,
        }
    }

    /// The light that emitter `e` (chosen with probability `pmf`) sends to `si` and on towards
    /// the `wo` of `bsdf`, through it, by light sampling weighted against BSDF sampling.
    #[allow(clippy::too_many_arguments)]
    fn direct(
        &self,
        scene: &Scene,
        e: Emitter,
        pmf: f32,
        si: &SurfaceInteraction,
        bsdf: &Towards,
        u: Vec2,
        stats: &mut RayStats,
        rec: &mut impl Record,
    ) -> Rgb {
        // BSDF sampling alone keeps light sampling only for what no BSDF ray can meet
        let bsdf_only = self.strategy == Strategy::BsdfOnly;
        if bsdf_only && !matches!(e, Emitter::Light(i) if scene.lights()[i as usize].is_delta()) {
            rec.light(|s| s.outcome = LightOutcome::Skipped);
            return Rgb::BLACK;
        }
        // (direction, radiance or irradiance, solid-angle pdf, delta, shadow ray and its length)
        let (wi, li, pdf, delta, target) = match e {
            Emitter::Light(i) => {
                let Some(s) = scene.lights()[i as usize].sample_li(si.p, u) else {
                    return Rgb::BLACK;
                };
                (s.wi, s.li, s.pdf, s.delta, s.point)
            }
            Emitter::Surface(prim) => {
                let shape = &scene.primitive(prim).shape;
                // a sphere by the cone it fills as seen from here, other shapes by area
                let (ss, cone_pdf) = match shape.sample_solid_angle(si.p, u) {
                    Some((ss, pdf)) => (ss, Some(pdf)),
                    None => match shape.sample_area(u) {
                        Some(ss) => (ss, None),
                        None => return Rgb::BLACK,
                    },
                };
                let d = ss.p - si.p;
                let dist = d.length();
                let Some(wi) = d.try_normalize() else { return Rgb::BLACK };
                let cos = ss.n.dot(-wi);
                let material = scene.material_of(prim);
                let (le, two_sided) = material.uniform_emission().unwrap_or_else(|| {
                    let probe = Ray::new(si.p, wi);
                    let hit = Hit { t: dist, prim, uv: ss.hit_uv };
                    material.emission_at(&scene.interaction(&probe, &hit, true))
                });
                if le.is_black() || !emits_towards(ss.n, -wi, two_sided) || cos == 0.0 {
                    return Rgb::BLACK;
                }
                let pdf = match cone_pdf {
                    Some(pdf) => pdf,
                    None => dist * dist / (shape.area().unwrap_or(0.0) * cos.abs()),
                };
                // the shadow ray ends off the emitter, on the side it lights: ending on it, the
                // emitter's own surface occludes a share of its samples (1.6% of a sphere's)
                (wi, le, pdf, false, Some(offset_point(ss.p, ss.n, -wi)))
            }
            Emitter::Environment => {
                let Some(env) = scene.environment() else { return Rgb::BLACK };
                match self.env_sampling {
                    EnvSampling::Importance => {
                        let Some(s) = env.sample(u) else { return Rgb::BLACK };
                        (s.wi, s.radiance, s.pdf, false, None)
                    }
                    EnvSampling::Uniform => {
                        let wi = uniform_sphere(u);
                        (wi, env.radiance(wi), UNIFORM_SPHERE_PDF, false, None)
                    }
                }
            }
        };
        rec.light(|s| (s.wi, s.point, s.li, s.pdf, s.delta) = (wi, target, li, pdf, delta));
        if pdf.is_nan() || pdf <= 0.0 || li.is_black() {
            return Rgb::BLACK;
        }
        let f = bsdf.eval(wi);
        rec.light(|s| s.bsdf_pdf = f.pdf);
        if f.f.is_black() {
            rec.light(|s| s.outcome = LightOutcome::BsdfZero);
            return Rgb::BLACK;
        }
        stats.rays += 1;
        let (ray, t_max) = match target {
            Some(q) => spawn_ray_to(si.p, si.ng, q),
            None => (spawn_ray(si.p, si.ng, wi), f32::INFINITY),
        };
        let visible = scene.visibility(&ray, t_max);
        if visible == 0.0 {
            rec.light(|s| s.outcome = LightOutcome::Shadowed);
            return Rgb::BLACK;
        }
        if delta {
            rec.light(|s| (s.weight, s.visibility, s.outcome) = (1.0, visible, LightOutcome::Lit));
            f.f * li * (visible / pmf)
        } else {
            let light_pdf = pmf * pdf;
            let w = match self.strategy {
                Strategy::Mis => power_heuristic(light_pdf, f.pdf),
                Strategy::LightOnly | Strategy::BsdfOnly => 1.0,
            };
            rec.light(|s| (s.weight, s.visibility, s.outcome) = (w, visible, LightOutcome::Lit));
            f.f * li * (visible * w / light_pdf)
        }
    }
}

/// The density of a direction drawn uniformly over the unit sphere, per steradian.
const UNIFORM_SPHERE_PDF: f32 = 1.0 / (4.0 * std::f32::consts::PI);

/// A direction drawn uniformly over the unit sphere from `u` in [0, 1)^2: `y` uniform in
/// [-1, 1] (Archimedes' hat-box theorem), the azimuth uniform (Pharr, Jakob and Humphreys,
/// "Physically Based Rendering", 4th ed., section A.5.2).
#[inline]
fn uniform_sphere(u: Vec2) -> Vec3 {
    let y = 1.0 - 2.0 * u.x;
    let r = (1.0 - y * y).max(0.0).sqrt();
    let (s, c) = (2.0 * std::f32::consts::PI * u.y).sin_cos();
    Vec3::new(r * c, y, r * s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_power_heuristic_weighs_two_strategies_to_one() {
        for (a, b) in [(1.0f32, 1.0f32), (0.2, 3.0), (5.0, 0.01)] {
            let s = power_heuristic(a, b) + power_heuristic(b, a);
            assert!((s - 1.0).abs() < 1e-6);
        }
        assert_eq!(power_heuristic(0.0, 0.0), 0.0);
        assert_eq!(power_heuristic(2.0, 0.0), 1.0);
    }
}

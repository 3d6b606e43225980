//! The shadow catcher: a surface that the camera sees as what lies behind it, darkened by the
//! shadows the other objects cast on it (Blender Cycles' "shadow catcher"). Where the camera
//! ray meets one, the path tracer estimates the catcher's direct light twice from the same
//! light samples, once with the scene's shadow rays and once without them; the film divides
//! the two sums over all of the pixel's samples ([`super::CatcherSample`]), which converges to
//! the shadow ratio `E_occluded / E_unoccluded` of the catcher's irradiance, and is exactly 1
//! wherever no shadow ray is blocked.
//!
//! Only direct light counts (light sampling: point, spot, directional and area lights,
//! emitting surfaces and the environment, chosen by power as the path tracer chooses them);
//! light the model reflects onto the catcher does not. The catcher does not shadow itself (a
//! floor cannot) and every other ray, a reflection of the catcher in the model, a path bouncing
//! off it, sees it as its own material.

use glam::Vec3;

use super::{CatcherSample, PathTracer, RayStats};
use crate::geometry::{offset_point, spawn_ray, spawn_ray_to, Hit, Ray, SurfaceInteraction};
use crate::light::{emits_towards, Emitter};
use crate::math::Rgb;
use crate::sampler::Rng;
use crate::scene::Scene;

/// Light samples per camera ray that meets the catcher: a few, so that a soft shadow is smooth
/// at the few samples a pixel of a product shot gets; each costs one shadow ray.
pub const CATCHER_LIGHT_SAMPLES: u32 = 4;

impl PathTracer {
    /// The catcher's terms where the camera ray meets it at `si`, seen from direction `wo`
    /// (unit, away from the surface), with `behind` what the ray would bring without it.
    pub(super) fn catch(
        &self,
        scene: &Scene,
        si: &SurfaceInteraction,
        wo: Vec3,
        behind: Rgb,
        rng: &mut Rng,
        stats: &mut RayStats,
    ) -> CatcherSample {
        let transparent = scene.transparent_background();
        let mut c = CatcherSample {
            behind: if transparent { Rgb::BLACK } else { behind },
            matte: if transparent { 1.0 } else { 0.0 },
            ..CatcherSample::default()
        };
        // the side the camera sees is the one lit
        let n = if si.ns.dot(wo) < 0.0 { -si.ns } else { si.ns };
        for _ in 0..CATCHER_LIGHT_SAMPLES {
            let (with, without) = direct_light(scene, si, n, rng, stats);
            c.with += with;
            c.without += without;
        }
        c
    }
}

/// One light sample's estimate of the light a white Lambertian surface at `si` with normal `n`
/// sends back, `L cos / (pi pdf)` (the rendering equation's direct term, pbrt-v4 section
/// 13.4.2, sampled by light alone): with the shadow ray's visibility, and without.
fn direct_light(
    scene: &Scene,
    si: &SurfaceInteraction,
    n: Vec3,
    rng: &mut Rng,
    stats: &mut RayStats,
) -> (Rgb, Rgb) {
    let none = (Rgb::BLACK, Rgb::BLACK);
    let Some((e, pmf)) = scene.emitters().sample(rng.next_f32()) else { return none };
    let u = rng.next_vec2();
    // (direction, radiance or irradiance, solid-angle pdf (1 for a delta light), end point)
    let (wi, li, pdf, target) = match e {
        Emitter::Light(i) => {
            let Some(s) = scene.lights()[i as usize].sample_li(si.p, u) else { return none };
            (s.wi, s.li, if s.delta { 1.0 } else { s.pdf }, s.point)
        }
        Emitter::Surface(prim) => {
            let shape = &scene.primitive(prim).shape;
            let (Some(ss), Some(area)) = (shape.sample_area(u), shape.area()) else {
                return none;
            };
            let d = ss.p - si.p;
            let dist = d.length();
            let Some(wi) = d.try_normalize() else { return none };
            let cos = ss.n.dot(-wi);
            let material = scene.material_of(prim);
            let (le, two_sided) = material.uniform_emission().unwrap_or_else(|| {
                let probe = Ray::new(si.p, wi);
                let hit = Hit { t: dist, prim, uv: ss.hit_uv };
                material.emission_at(&scene.interaction(&probe, &hit, true))
            });
            if le.is_black() || !emits_towards(ss.n, -wi, two_sided) || cos == 0.0 {
                return none;
            }
            (wi, le, dist * dist / (area * cos.abs()), Some(offset_point(ss.p, ss.n, -wi)))
        }
        Emitter::Environment => {
            let Some(env) = scene.environment() else { return none };
            let Some(s) = env.sample(u) else { return none };
            (s.wi, s.radiance, s.pdf, None)
        }
    };
    let cos = n.dot(wi);
    if pdf.is_nan() || pdf <= 0.0 || cos <= 0.0 || li.is_black() {
        return none;
    }
    let without = li * (cos / (std::f32::consts::PI * pmf * pdf));
    if !without.max_channel().is_finite() {
        return none;
    }
    stats.rays += 1;
    let (ray, t_max) = match target {
        Some(q) => spawn_ray_to(si.p, si.ng, q),
        None => (spawn_ray(si.p, si.ng, wi), f32::INFINITY),
    };
    let visible = scene.visibility(&ray, t_max);
    (without * visible, without)
}

#[cfg(test)]
mod tests;

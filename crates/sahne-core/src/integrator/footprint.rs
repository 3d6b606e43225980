//! The path tracer's texture footprints: ray differentials from the camera, followed through
//! delta lobes (mirrors, smooth glass); after any other bounce, the footprint a pixel would have
//! were the point seen from the camera (pbrt-v4, `SurfaceInteraction::ComputeDifferentials` with
//! `Camera::Approximate_dp_dxy`, "Physically Based Rendering", 4th ed., section 10.1.3).

use glam::Vec3;

use crate::bsdf::BsdfSample;
use crate::geometry::{PointDifferentials, RayDifferential, SurfaceInteraction};
use crate::material::Material;
use crate::scene::Scene;

/// Fills in `si.footprint` where `material` reads textures: from the ray's differentials, or
/// from the camera's view of the point when the ray has none. Returns the point's differentials
/// from the ray's, for the ray that leaves it.
#[inline]
pub(super) fn at(
    scene: &Scene,
    si: &mut SurfaceInteraction,
    diff: Option<RayDifferential>,
    material: &Material,
) -> Option<PointDifferentials> {
    let dp = diff.and_then(|d| d.at(si));
    if material.needs_uv() {
        let fp = match dp {
            Some(dp) => Some(dp.footprint),
            None => scene
                .camera()
                .differential_towards(si.p)
                .and_then(|d| d.at(si))
                .map(|d| d.footprint),
        };
        if let Some(fp) = fp {
            si.footprint = fp;
        }
    }
    dp
}

/// The differentials of the ray that leaves `si` by `bs`: reflected or refracted when `bs` was
/// drawn from a delta lobe and the arriving ray had them, none otherwise.
#[inline]
pub(super) fn follow(
    diff: Option<RayDifferential>,
    dp: Option<PointDifferentials>,
    si: &SurfaceInteraction,
    bs: &BsdfSample,
    wo: Vec3,
) -> Option<RayDifferential> {
    if !bs.delta {
        return None;
    }
    let (d, dp) = (diff?, dp?);
    let n = if si.ns.dot(wo) < 0.0 { -si.ns } else { si.ns };
    let next = if bs.transmitted {
        // `bs.eta` is n of wi's side over n of wo's: the formulas take n_from / n_to
        d.refracted(si, &dp, wo, n, 1.0 / bs.eta, bs.wi)
    } else {
        d.reflected(si, &dp, wo, n, bs.wi)
    };
    next.is_finite().then_some(next)
}

//! Statistical tests of the whole BSDF: white furnaces, chi-square tests of sampling against
//! the pdf, pdf normalisation, reciprocity, and the agreement of `sample` with `eval` and `pdf`.
//! Every random number comes from fixed seeds.

use super::*;
use crate::sampler::Rng;

mod furnace;
mod properties;
mod sampling;

pub(super) fn up() -> ShadingFrame {
    ShadingFrame { ns: Vec3::Z, ng: Vec3::Z, tangent: Vec3::X, clearcoat_normal: None }
}

/// The unit direction at polar angle `theta_deg` from +z and azimuth `phi` (radians).
pub(super) fn dir(theta_deg: f32, phi: f32) -> Vec3 {
    let t = theta_deg.to_radians();
    Vec3::new(t.sin() * phi.cos(), t.sin() * phi.sin(), t.cos())
}

/// A dielectric of base colour `c`, roughness `r`, nothing else.
pub(super) fn plain(c: f32, r: f32) -> PbrParams {
    PbrParams { base_color: Rgb::splat(c), metallic: 0.0, roughness: r, ..PbrParams::default() }
}

pub(super) fn lambert() -> PbrParams {
    PbrParams { specular: 0.0, ..plain(1.0, 0.5) }
}

pub(super) fn conductor(r: f32) -> PbrParams {
    PbrParams { metallic: 1.0, ..plain(1.0, r) }
}

pub(super) fn glass(r: f32) -> PbrParams {
    PbrParams { transmission: 1.0, thin_walled: false, ..plain(1.0, r) }
}

pub(super) fn sheen_only(r: f32) -> PbrParams {
    PbrParams { sheen_color: Rgb::WHITE, sheen_roughness: r, specular: 0.0, ..plain(0.0, 0.5) }
}

pub(super) fn everything(thin: bool) -> PbrParams {
    PbrParams {
        base_color: Rgb::new(0.8, 0.5, 0.3),
        metallic: 0.3,
        roughness: 0.5,
        ior: 1.45,
        specular: 0.8,
        specular_color: Rgb::new(1.0, 0.9, 0.8),
        transmission: 0.5,
        thin_walled: thin,
        sheen_color: Rgb::new(0.5, 0.4, 0.3),
        sheen_roughness: 0.4,
        clearcoat: 0.7,
        clearcoat_roughness: 0.35,
        iridescence: 0.6,
        iridescence_ior: 1.3,
        iridescence_thickness: 450.0,
        anisotropy: 0.5,
        anisotropy_rotation: 0.3,
    }
}

/// The white-furnace albedo at `wo`: the mean of f / pdf over `n` samples (delta ones
/// included), with the 1 / eta^2 radiance scaling of refraction undone so that energy is
/// measured.
pub(super) fn furnace(b: &Bsdf, wo: Vec3, n: usize, seed: u64) -> Rgb {
    let mut rng = Rng::new(seed, 3, 5);
    let mut sum = [0.0f64; 3];
    for _ in 0..n {
        let uc = rng.next_f32();
        if let Some(s) = b.sample(wo, uc, rng.next_vec2()) {
            let mut w = s.f / s.pdf;
            if s.transmitted {
                w *= s.eta * s.eta;
            }
            for (acc, v) in sum.iter_mut().zip(w.to_array()) {
                *acc += v as f64;
            }
        }
    }
    Rgb::new((sum[0] / n as f64) as f32, (sum[1] / n as f64) as f32, (sum[2] / n as f64) as f32)
}

pub(super) const COSINES: [f32; 5] = [0.1, 0.3, 0.6, 0.9, 1.0];

pub(super) fn wo_at(c: f32) -> Vec3 {
    Vec3::new((1.0 - c * c).sqrt(), 0.0, c)
}

pub(super) fn three_wo() -> [Vec3; 3] {
    [dir(10.0, 0.3), dir(50.0, 1.0), dir(80.0, 2.0)]
}

/// A frame with a tilted shading normal and clearcoat normal.
pub(super) fn tilted() -> ShadingFrame {
    let ns = Vec3::new(0.2, 0.1, 1.0).normalize();
    let tangent = (Vec3::X - ns * ns.x).normalize();
    ShadingFrame {
        ns,
        ng: Vec3::Z,
        tangent,
        clearcoat_normal: Some(Vec3::new(-0.1, 0.15, 1.0).normalize()),
    }
}

pub(super) fn random_dir(rng: &mut Rng) -> Vec3 {
    let u = rng.next_vec2();
    let z = 1.0 - 2.0 * u.x;
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * std::f32::consts::PI * u.y;
    Vec3::new(r * phi.cos(), r * phi.sin(), z)
}

//! Light sources: point, directional, spot and area (the paper's distributed light).

pub mod environment;
use glam::Vec3;

use crate::math::Rgb;
use crate::sampler::Rng;

mod emitters;
mod physical;
mod povray;

pub use emitters::{emits_towards, Emitter, Emitters, EmittingSurface};
pub use physical::{LightHit, LightLi};
pub use povray::{Adaptive, AreaOptions, Beam, SpotCone};

/// How a point light's intensity falls off with distance.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Falloff {
    /// No fall-off: the format's default.
    #[default]
    None,
    /// `1 / d^2`.
    InverseSquare,
    /// POV-Ray's fading, `2 / (1 + (d / distance)^power)` (manual 3.4.4.1.9, "Light
    /// fading"): full intensity at `distance`, twice it close to the light.
    Fade {
        /// The distance of full intensity, > 0.
        distance: f32,
        /// How fast it fades, >= 0 (0: no fading).
        power: f32,
    },
}

/// A light source. `intensity` is the format's `color * intensity`.
#[derive(Clone, Debug, PartialEq)]
pub enum Light {
    /// Light from one point.
    Point {
        /// Where it is.
        position: Vec3,
        /// `color * intensity`.
        intensity: Rgb,
        /// Distance fall-off.
        falloff: Falloff,
    },
    /// Light from infinitely far away, travelling along one direction.
    Directional {
        /// Unit vector towards the light (the opposite of the format's `direction`).
        to_light: Vec3,
        /// `color * intensity`.
        intensity: Rgb,
    },
    /// A point light limited to a cone.
    Spot {
        /// The apex.
        position: Vec3,
        /// Unit vector along the cone's axis.
        axis: Vec3,
        /// Cosine of the half-angle of the full cone: no light outside.
        cos_outer: f32,
        /// Cosine of the half-angle where the edge starts to fade: full light inside.
        cos_inner: f32,
        /// `color * intensity`.
        intensity: Rgb,
        /// POV-Ray's `tightness`: the light is further multiplied by `cos^tightness` of the
        /// angle from the axis; 0 (the format's default) leaves it out.
        tightness: f32,
        /// Distance fall-off from the apex (POV-Ray's fading; "whitted" only).
        falloff: Falloff,
    },
    /// A parallelogram sampled as `nu x nv` stratified, jittered points, each with `1/(nu nv)`
    /// of the intensity: soft shadows.
    Area {
        /// The centre of the parallelogram.
        center: Vec3,
        /// First full edge vector.
        u: Vec3,
        /// Second full edge vector.
        v: Vec3,
        /// Strata along `u`.
        nu: u32,
        /// Strata along `v`.
        nv: u32,
        /// `color * intensity`, shared by all samples.
        intensity: Rgb,
        /// POV-Ray's model and options (see [`AreaOptions`]); `None`: Sahne's plain area.
        options: Option<Box<AreaOptions>>,
    },
    /// POV-Ray's `parallel` and `cylinder` lights: light along one direction, starting on the
    /// plane through `position` across it. Objects behind that plane cast no shadow; a
    /// cylinder light (`beam`) lights only what is in front of the plane and near its axis.
    Parallel {
        /// A point of the light's plane (and of a cylinder's axis).
        position: Vec3,
        /// Unit vector towards the light (against the way the light travels).
        to_light: Vec3,
        /// The cylinder around the axis through `position`; `None`: everywhere.
        beam: Option<Beam>,
        /// `color * intensity`.
        intensity: Rgb,
        /// Fall-off with the distance from the plane (POV-Ray's fading; "whitted" only).
        falloff: Falloff,
    },
}

/// One light sample as seen from a shading point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightSample {
    /// The sampled point on the light, where the shadow ray ends; `None` for a directional
    /// light (the shadow ray goes on without end).
    pub point: Option<Vec3>,
    /// Unit direction from the shading point to the light, for shading. It points at `point`
    /// except for POV-Ray's area lights ([`AreaOptions::povray`]: shaded from the centre,
    /// shadowed by the sample) and parallel lights (along the axis, to the foot on the light's plane).
    pub wi: Vec3,
    /// The light arriving, before shadowing: `L_l` of the format.
    pub li: Rgb,
}

impl Light {
    /// How many samples the light takes at each shading point.
    pub fn sample_count(&self) -> u32 {
        match self {
            Light::Area { nu, nv, .. } => nu * nv,
            _ => 1,
        }
    }

    /// POV-Ray's adaptive sampling of the shadow of a POV-Ray area light with an `adaptive`
    /// level (see [`Adaptive`]) over a lattice of `2^k + 1` points each way, which its blocks
    /// halve evenly; `None` for any other light (a lattice of another size is sampled in
    /// full: how POV-Ray splits those is not known here).
    pub fn adaptive(&self) -> Option<Adaptive> {
        let even = |n: u32| n == 1 || (n - 1).is_power_of_two();
        match self {
            Light::Area { nu, nv, options: Some(pa), .. }
                if pa.povray && even(*nu) && even(*nv) =>
            {
                pa.adaptive.map(|level| Adaptive { n: (*nu, *nv), level })
            }
            _ => None,
        }
    }

    /// Sample `k` (of [`Light::sample_count`]) as seen from `p`. Area lights draw their jitter
    /// from `rng`; `None` when the sample brings no light to `p`.
    #[inline(always)]
    pub fn sample(&self, p: Vec3, k: u32, rng: &mut Rng) -> Option<LightSample> {
        match *self {
            Light::Point { position, intensity, falloff } => {
                let d = position - p;
                point_sample(position, d, faded(intensity, falloff, d.length_squared()))
            }
            Light::Directional { to_light, intensity } => {
                Some(LightSample { point: None, wi: to_light, li: intensity })
            }
            Light::Spot { position, axis, cos_outer, cos_inner, intensity, tightness, falloff } => {
                let d = position - p;
                let cone = SpotCone { axis, cos_outer, cos_inner, tightness };
                let f = cone.factor((-d).normalize_or_zero());
                (f > 0.0).then_some(())?;
                point_sample(position, d, faded(intensity * f, falloff, d.length_squared()))
            }
            Light::Area { center, u, v, nu, nv, intensity, options: Some(ref pa) } => {
                pa.sample(center, u, v, (nu, nv), intensity, p, k, rng)
            }
            Light::Parallel { position, to_light, beam, intensity, falloff } => {
                povray::parallel(position, to_light, beam, intensity, falloff, p)
            }
            Light::Area { center, u, v, nu, nv, intensity, options: None } => {
                let (i, j) = (k % nu, k / nu);
                let s = (i as f32 + rng.next_f32()) / nu as f32;
                let t = (j as f32 + rng.next_f32()) / nv as f32;
                let q = center + (s - 0.5) * u + (t - 0.5) * v;
                point_sample(q, q - p, intensity / (nu * nv) as f32)
            }
        }
    }

    /// The light as one sample seen from `p`: an area light as a point at its centre carrying
    /// all of its intensity, any other light as [`Light::sample`] 0.
    #[inline]
    pub fn sample_whole(&self, p: Vec3, rng: &mut Rng) -> Option<LightSample> {
        match *self {
            Light::Area { center, intensity, options: None, .. } => {
                point_sample(center, center - p, intensity)
            }
            Light::Area { center, intensity, options: Some(ref pa), .. } => {
                pa.shade(center, intensity, p).and_then(|li| point_sample(center, center - p, li))
            }
            _ => self.sample(p, 0, rng),
        }
    }
}

/// `li` after the fall-off `f` over the squared distance `d2`.
#[inline]
fn faded(li: Rgb, f: Falloff, d2: f32) -> Rgb {
    match f {
        Falloff::None => li,
        Falloff::InverseSquare => li / d2,
        Falloff::Fade { distance, power } => {
            let f = crate::math::powf(d2.sqrt() / distance, power);
            li * (2.0 / (1.0 + f))
        }
    }
}

#[inline]
fn point_sample(q: Vec3, d: Vec3, li: Rgb) -> Option<LightSample> {
    let wi = d.try_normalize()?;
    Some(LightSample { point: Some(q), wi, li })
}

/// 1 inside the inner cone, 0 outside the outer one, and a smooth step between (the fade of
/// pbrt-v4's spot light, section 12.1.2 of "Physically Based Rendering", 4th ed.).
fn spot_falloff(cos: f32, cos_outer: f32, cos_inner: f32) -> f32 {
    if cos >= cos_inner {
        1.0
    } else if cos <= cos_outer {
        0.0
    } else {
        smoothstep((cos - cos_outer) / (cos_inner - cos_outer))
    }
}

/// `3 x^2 - 2 x^3`: from 0 at `x = 0` to 1 at `x = 1` with level ends (the edges of spot and
/// cylinder lights).
#[inline]
fn smoothstep(x: f32) -> f32 {
    x * x * (3.0 - 2.0 * x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_square_point_light_dims_with_distance() {
        let l = Light::Point {
            position: Vec3::new(0.0, 2.0, 0.0),
            intensity: Rgb::WHITE,
            falloff: Falloff::InverseSquare,
        };
        let s = l.sample(Vec3::ZERO, 0, &mut Rng::new(0, 0, 0)).unwrap();
        assert_eq!(s.li, Rgb::splat(0.25));
        assert_eq!(s.wi, Vec3::Y);
    }

    #[test]
    fn a_fading_light_is_full_at_its_distance_and_twice_as_bright_at_the_light() {
        let fade = Falloff::Fade { distance: 2.0, power: 2.0 };
        let l = Light::Point { position: Vec3::ZERO, intensity: Rgb::WHITE, falloff: fade };
        let at = |x: f32| l.sample(Vec3::new(x, 0.0, 0.0), 0, &mut Rng::new(0, 0, 0)).unwrap().li.r;
        assert!((at(2.0) - 1.0).abs() < 1e-6);
        assert!((at(1e-3) - 2.0).abs() < 1e-4);
        // 2 / (1 + (6 / 2)^2) = 0.2
        assert!((at(6.0) - 0.2).abs() < 1e-6);
    }

    #[test]
    fn spot_light_is_dark_outside_its_cone_and_full_inside() {
        let l = Light::Spot {
            position: Vec3::new(0.0, 1.0, 0.0),
            axis: -Vec3::Y,
            cos_outer: 30f32.to_radians().cos(),
            cos_inner: 20f32.to_radians().cos(),
            intensity: Rgb::WHITE,
            tightness: 0.0,
            falloff: Falloff::None,
        };
        let mut rng = Rng::new(0, 0, 0);
        assert_eq!(l.sample(Vec3::ZERO, 0, &mut rng).unwrap().li, Rgb::WHITE);
        assert!(l.sample(Vec3::new(5.0, 0.0, 0.0), 0, &mut rng).is_none());
        let edge = l.sample(Vec3::new(25f32.to_radians().tan(), 0.0, 0.0), 0, &mut rng).unwrap();
        assert!(edge.li.r > 0.0 && edge.li.r < 1.0);
    }

    #[test]
    fn area_light_samples_cover_its_strata_and_split_the_intensity() {
        let l = Light::Area {
            center: Vec3::ZERO,
            u: Vec3::X * 2.0,
            v: Vec3::Z * 2.0,
            nu: 2,
            nv: 2,
            intensity: Rgb::WHITE,
            options: None,
        };
        let mut rng = Rng::new(1, 2, 3);
        let p = Vec3::new(0.0, -1.0, 0.0);
        let pts: Vec<Vec3> =
            (0..4).map(|k| l.sample(p, k, &mut rng).unwrap().point.unwrap()).collect();
        assert!(pts[0].x < 0.0 && pts[0].z < 0.0 && pts[3].x > 0.0 && pts[3].z > 0.0);
        assert_eq!(l.sample(p, 0, &mut rng).unwrap().li, Rgb::splat(0.25));
        // as one sample: the centre, with all of the intensity
        let whole = l.sample_whole(p, &mut rng).unwrap();
        assert_eq!((whole.point, whole.wi, whole.li), (Some(Vec3::ZERO), Vec3::Y, Rgb::WHITE));
        let point =
            Light::Point { position: Vec3::Y, intensity: Rgb::WHITE, falloff: Falloff::None };
        assert_eq!(point.sample_whole(Vec3::ZERO, &mut rng), point.sample(Vec3::ZERO, 0, &mut rng));
    }
}

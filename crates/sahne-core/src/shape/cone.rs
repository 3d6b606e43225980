//! Points on a sphere drawn by the solid angle it fills as seen from a point outside it: every
//! direction of the cone towards the sphere equally likely (pbrt-v4, "Physically Based
//! Rendering", 4th ed., section 6.2.4, "Sampling" of spheres). Light sampling of an emitting
//! sphere then wastes no sample on its far side and its variance does not grow as the sphere
//! grows small in view, as sampling by area does.

use glam::{Vec2, Vec3};

use super::sample::SurfaceSample;
use super::{Shape, Sphere};
use crate::math::Frame;

/// Below this sin^2 of the cone's half-angle, `1 - cos` loses its digits in f32: the
/// formulas use their Taylor expansions (pbrt-v4's threshold: sin^2(1.5 degrees)).
const SMALL_CONE_SIN2: f32 = 0.000_685_23;

/// The cone from `p` around a sphere: `(sin^2 theta_max, 1 - cos theta_max)`, or `None` when
/// `p` is inside (or on) the sphere.
fn cone(s: &Sphere, p: Vec3) -> Option<(f32, f32)> {
    let d2 = (s.center - p).length_squared();
    let r2 = s.radius * s.radius;
    if d2 <= r2 * 1.0001 {
        return None;
    }
    let sin2_max = r2 / d2;
    let one_minus_cos_max = if sin2_max < SMALL_CONE_SIN2 {
        sin2_max / 2.0
    } else {
        1.0 - (1.0 - sin2_max).max(0.0).sqrt()
    };
    Some((sin2_max, one_minus_cos_max))
}

impl Shape {
    /// A point of the part of a sphere visible from `p`, drawn uniformly by the solid angle seen
    /// from `p` with `u` in [0, 1)^2, and that solid-angle pdf (1 / the cone's solid angle).
    /// `None` for other shapes and when `p` is inside the sphere: sample by area then.
    pub fn sample_solid_angle(&self, p: Vec3, u: Vec2) -> Option<(SurfaceSample, f32)> {
        let Shape::Sphere(s) = self else { return None };
        let (sin2_max, one_minus_cos_max) = cone(s, p)?;
        // cos theta uniform in [cos theta_max, 1]: the direction's angle from the centre line
        let (sin2, cos) = if sin2_max < SMALL_CONE_SIN2 {
            let sin2 = sin2_max * u.x;
            (sin2, (1.0 - sin2).sqrt())
        } else {
            let cos = 1.0 - u.x * one_minus_cos_max;
            ((1.0 - cos * cos).max(0.0), cos)
        };
        // the angle alpha at the centre between the line to `p` and the point the direction
        // meets first (the law of sines in the triangle p, centre, point)
        let sin_max = sin2_max.sqrt();
        let cos_alpha = sin2 / sin_max + cos * (1.0 - sin2 / sin2_max).max(0.0).sqrt();
        let sin_alpha = (1.0 - cos_alpha * cos_alpha).max(0.0).sqrt();
        let phi = 2.0 * std::f32::consts::PI * u.y;
        let towards_p = Frame::from_z((p - s.center).normalize());
        let n =
            towards_p.to_world(Vec3::new(sin_alpha * phi.cos(), sin_alpha * phi.sin(), cos_alpha));
        let sample = SurfaceSample { p: s.center + s.radius * n, n, hit_uv: Vec2::ZERO };
        Some((sample, 1.0 / (2.0 * std::f32::consts::PI * one_minus_cos_max)))
    }

    /// The solid-angle pdf with which [`Shape::sample_solid_angle`] draws a direction from `p`
    /// that meets the sphere; `None` where it does not sample (other shapes, `p` inside).
    pub fn solid_angle_pdf(&self, p: Vec3) -> Option<f32> {
        let Shape::Sphere(s) = self else { return None };
        let (_, one_minus_cos_max) = cone(s, p)?;
        Some(1.0 / (2.0 * std::f32::consts::PI * one_minus_cos_max))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampler::Rng;

    fn sphere(radius: f32) -> Shape {
        Shape::Sphere(Sphere { center: Vec3::new(0.0, 3.0, 0.0), radius })
    }

    #[test]
    fn cone_samples_lie_on_the_near_side_and_the_pdf_integrates_to_one() {
        let mut rng = Rng::new(4, 5, 6);
        for radius in [0.02, 0.5, 2.5] {
            let s = sphere(radius);
            let p = Vec3::ZERO;
            let mut inverse_pdfs = 0.0;
            let n = 4000;
            for _ in 0..n {
                let (q, pdf) = s.sample_solid_angle(p, rng.next_vec2()).unwrap();
                assert!(((q.p - Vec3::new(0.0, 3.0, 0.0)).length() - radius).abs() < 1e-4 * 3.0);
                // seen from p: the normal faces it
                assert!(q.n.dot(p - q.p) >= -1e-4, "{radius}: {q:?}");
                assert_eq!(Some(pdf), s.solid_angle_pdf(p));
                inverse_pdfs += 1.0 / pdf;
            }
            // every sample weighs the cone's solid angle: their mean is it
            let cone = 2.0 * std::f32::consts::PI * (1.0 - (1.0 - (radius / 3.0).powi(2)).sqrt());
            let mean = inverse_pdfs / n as f32;
            assert!((mean - cone).abs() < 1e-3 * cone, "{radius}: {mean} vs {cone}");
        }
        assert!(sphere(1.0)
            .sample_solid_angle(Vec3::new(0.0, 3.2, 0.0), Vec2::splat(0.5))
            .is_none());
    }

    #[test]
    fn the_irradiance_of_a_sphere_overhead_is_pi_sin2_and_cone_sampling_beats_area_sampling() {
        // a sphere of radiance 1 right above a point: E = pi sin^2(theta_max) (pbrt-v4 4.2)
        let (s, p, up) = (sphere(1.0), Vec3::ZERO, Vec3::Y);
        let exact = std::f32::consts::PI / 9.0;
        let mut rng = Rng::new(7, 8, 9);
        let n = 20_000;
        let (mut cone, mut cone2, mut area, mut area2) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
        let sphere_area = s.area().unwrap();
        for _ in 0..n {
            let (q, pdf) = s.sample_solid_angle(p, rng.next_vec2()).unwrap();
            let wi = (q.p - p).normalize();
            let e = (wi.dot(up).max(0.0) / pdf) as f64;
            cone += e;
            cone2 += e * e;
            // by area: the back of the sphere gives nothing, the rest is turned to solid angle
            let a = s.sample_area(rng.next_vec2()).unwrap();
            let d = a.p - p;
            let wi = d.normalize();
            let cos_light = a.n.dot(-wi);
            let e = if cos_light > 0.0 {
                (wi.dot(up).max(0.0) * cos_light * sphere_area / d.length_squared()) as f64
            } else {
                0.0
            };
            area += e;
            area2 += e * e;
        }
        let var = |s: f64, s2: f64| s2 / n as f64 - (s / n as f64).powi(2);
        let mean = cone / n as f64;
        assert!((mean - exact as f64).abs() < 0.01 * exact as f64, "{mean} vs {exact}");
        assert!((area / n as f64 - exact as f64).abs() < 0.03 * exact as f64);
        assert!(
            var(cone, cone2) < 0.25 * var(area, area2),
            "{} vs {}",
            var(cone, cone2),
            var(area, area2)
        );
    }
}

//! Everything that gives off light, as the path tracer samples it: the scene's lights, every
//! emitting surface that can be sampled by area, and the environment, chosen in proportion to
//! their power by an alias table (so that a mesh of a million emitting triangles costs one
//! lookup per light sample, not a million).

use glam::Vec3;

use super::Light;
use crate::math::{Bounds3, Rgb};
use crate::sampling::AliasTable;

/// What one entry of [`Emitters`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Emitter {
    /// The scene's light of that index.
    Light(u32),
    /// The emitting primitive of that index (in the scene's primitive order).
    Surface(u32),
    /// The environment.
    Environment,
}

/// The emitters of a scene with the probabilities of choosing each.
#[derive(Clone, Debug, Default)]
pub struct Emitters {
    list: Vec<Emitter>,
    table: Option<AliasTable>,
    /// The list index of each emitting primitive, by primitive index (empty when no primitive
    /// emits); `u32::MAX` for primitives that do not.
    of_prim: Vec<u32>,
    /// The list index of each light.
    of_light: Vec<u32>,
    /// The list index of the environment, `u32::MAX` without one.
    env: u32,
}

/// A surface that emits: its primitive index, area, and radiance (mean over its texture).
#[derive(Clone, Copy, Debug)]
pub struct EmittingSurface {
    /// Index of the primitive.
    pub prim: u32,
    /// Its area.
    pub area: f32,
    /// Mean emitted radiance.
    pub radiance: Rgb,
    /// Emits from both faces.
    pub two_sided: bool,
}

fn luminance(c: Rgb) -> f32 {
    0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b
}

/// The power of a light (up to a common factor), the weight by which it is chosen.
fn light_power(l: &Light, radius: f32) -> f32 {
    use std::f32::consts::PI;
    match *l {
        Light::Point { intensity, .. } => 4.0 * PI * luminance(intensity),
        Light::Spot { intensity, cos_outer, cos_inner, .. } => {
            2.0 * PI * (1.0 - 0.5 * (cos_inner + cos_outer)) * luminance(intensity)
        }
        Light::Directional { intensity, .. } | Light::Parallel { intensity, .. } => {
            PI * radius * radius * luminance(intensity)
        }
        // radiance intensity / area from both faces: 2 pi area L
        Light::Area { intensity, .. } => 2.0 * PI * luminance(intensity),
    }
}

impl Emitters {
    /// The emitters of a scene: `lights`, the emitting `surfaces` (of `prim_count`
    /// primitives), and an environment of mean luminance `env_luminance` (`None`: none) around
    /// geometry within `bounds`.
    pub fn new(
        lights: &[Light],
        surfaces: &[EmittingSurface],
        prim_count: usize,
        env_luminance: Option<f32>,
        bounds: Bounds3,
    ) -> Emitters {
        use std::f32::consts::PI;
        let radius = if bounds.min.cmple(bounds.max).all() {
            (0.5 * (bounds.max - bounds.min).length()).max(1e-3)
        } else {
            1.0
        };
        let mut list = Vec::with_capacity(lights.len() + surfaces.len() + 1);
        let mut weights = Vec::with_capacity(list.capacity());
        let mut of_light = Vec::with_capacity(lights.len());
        for (i, l) in lights.iter().enumerate() {
            of_light.push(list.len() as u32);
            list.push(Emitter::Light(i as u32));
            weights.push(light_power(l, radius).max(0.0));
        }
        let mut of_prim = Vec::new();
        if !surfaces.is_empty() {
            of_prim = vec![u32::MAX; prim_count];
            for s in surfaces {
                of_prim[s.prim as usize] = list.len() as u32;
                list.push(Emitter::Surface(s.prim));
                let sides = if s.two_sided { 2.0 } else { 1.0 };
                weights.push((PI * sides * s.area * luminance(s.radiance)).max(0.0));
            }
        }
        let mut env = u32::MAX;
        if let Some(lum) = env_luminance {
            env = list.len() as u32;
            list.push(Emitter::Environment);
            weights.push((4.0 * PI * PI * radius * radius * lum).max(0.0));
        }
        let table = AliasTable::new(&weights);
        Emitters { list, table, of_prim, of_light, env }
    }

    /// True when nothing emits.
    pub fn is_empty(&self) -> bool {
        self.table.is_none()
    }

    /// An emitter chosen by power with `u` in [0, 1), and the probability of that choice.
    #[inline]
    pub fn sample(&self, u: f32) -> Option<(Emitter, f32)> {
        let (i, pmf) = self.table.as_ref()?.sample(u);
        Some((self.list[i], pmf))
    }

    fn pmf(&self, i: u32) -> f32 {
        match (&self.table, i) {
            (Some(t), i) if i != u32::MAX => t.pmf(i as usize),
            _ => 0.0,
        }
    }

    /// The probability of choosing primitive `prim` as an emitter (0 when it is not one).
    #[inline]
    pub fn pmf_surface(&self, prim: u32) -> f32 {
        self.of_prim.get(prim as usize).map_or(0.0, |&i| self.pmf(i))
    }

    /// The probability of choosing light `light`.
    #[inline]
    pub fn pmf_light(&self, light: u32) -> f32 {
        self.of_light.get(light as usize).map_or(0.0, |&i| self.pmf(i))
    }

    /// The probability of choosing the environment.
    #[inline]
    pub fn pmf_environment(&self) -> f32 {
        self.pmf(self.env)
    }
}

/// The front-face normal test of an emitter seen from direction `to_viewer` (unit, away from
/// the surface): emission leaves the side `n` points to, or both sides.
#[inline]
pub fn emits_towards(n: Vec3, to_viewer: Vec3, two_sided: bool) -> bool {
    two_sided || n.dot(to_viewer) > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::light::Falloff;

    #[test]
    fn emitters_are_chosen_in_proportion_to_their_power() {
        let lights = [
            Light::Point { position: Vec3::ZERO, intensity: Rgb::WHITE, falloff: Falloff::None },
            Light::Point {
                position: Vec3::ZERO,
                intensity: Rgb::splat(3.0),
                falloff: Falloff::None,
            },
        ];
        let surfaces = [EmittingSurface {
            prim: 5,
            area: 4.0 / std::f32::consts::PI,
            radiance: Rgb::splat(4.0),
            two_sided: false,
        }];
        let e = Emitters::new(&lights, &surfaces, 8, None, Bounds3::EMPTY);
        // powers 4 pi, 12 pi, 16: pmfs in that proportion
        let total = 16.0 * std::f32::consts::PI + 16.0;
        assert!((e.pmf_light(0) - 4.0 * std::f32::consts::PI / total).abs() < 1e-5);
        assert!((e.pmf_light(1) - 12.0 * std::f32::consts::PI / total).abs() < 1e-5);
        assert!((e.pmf_surface(5) - 16.0 / total).abs() < 1e-5);
        assert_eq!(e.pmf_surface(4), 0.0);
        assert_eq!(e.pmf_environment(), 0.0);
        let mut counts = [0usize; 3];
        let n = 30_000;
        for k in 0..n {
            match e.sample((k as f32 + 0.5) / n as f32).unwrap().0 {
                Emitter::Light(i) => counts[i as usize] += 1,
                Emitter::Surface(5) => counts[2] += 1,
                other => panic!("{other:?}"),
            }
        }
        assert!((counts[1] as f32 / n as f32 - e.pmf_light(1)).abs() < 0.01);
        assert!(Emitters::new(&[], &[], 0, None, Bounds3::EMPTY).is_empty());
    }
}

//! A pixel sample taken apart at the primary hit: what each term of the Whitted sum contributes.
//!
//! The parts are read off the ray tree that [`Whitted::trace_tree`] records, so they come from
//! the very code path of the render: the ambient and emission of the first surface, the direct
//! light of each light (its shadow rays, weighted by the shadow term), the reflected and the
//! refracted ray (with everything they brought back, weighted by k_r and k_t), and the
//! background for a primary ray that hits nothing. Their sum is the sample's value, up to the
//! rounding of adding in another order.

use super::{RayStats, Whitted};
use crate::geometry::Ray;
use crate::math::Rgb;
use crate::raytree::{RayKind, RayNode};
use crate::sampler::Rng;
use crate::scene::Scene;

/// The layers of a scene with `lights` lights, by name, in the order `sahne render --layers`
/// writes them and the page offers them: `beauty`, `ambient`, `light-0`, ..., `reflection`,
/// `refraction`, `background`, `depth`. [`SampleLayers::layer`] takes them by index.
pub fn layer_names(lights: usize) -> Vec<String> {
    let mut v = vec!["beauty".to_string(), "ambient".to_string()];
    v.extend((0..lights).map(|i| format!("light-{i}")));
    v.extend(["reflection", "refraction", "background", "depth"].map(String::from));
    v
}

/// The parts of one sample (or the mean of several).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SampleLayers {
    /// The sample's value, exactly as [`crate::integrator::Integrator::radiance`] gives it.
    pub beauty: Rgb,
    /// Ambient and emission at the primary hit.
    pub ambient: Rgb,
    /// Direct light at the primary hit, per light of [`Scene::lights`].
    pub lights: Vec<Rgb>,
    /// k_r times what the reflected ray brought back.
    pub reflection: Rgb,
    /// k_t times what the refracted ray (or its total internal reflection) brought back.
    pub refraction: Rgb,
    /// The background, where the primary ray hit nothing.
    pub background: Rgb,
    /// The depth of the ray tree: the deepest non-shadow ray (1: the primary ray only).
    pub depth: f32,
}

impl SampleLayers {
    /// Layer `k` of [`layer_names`]: `depth` as a grey of the ray tree's depth over the depth
    /// limit `max_depth` (1 at the limit); past the last layer, `beauty`.
    pub fn layer(&self, k: usize, max_depth: u32) -> Rgb {
        let lights = self.lights.len();
        match k {
            0 => self.beauty,
            1 => self.ambient,
            k if k < 2 + lights => self.lights[k - 2],
            k if k == 2 + lights => self.reflection,
            k if k == 3 + lights => self.refraction,
            k if k == 4 + lights => self.background,
            k if k == 5 + lights => Rgb::splat(self.depth / max_depth.max(1) as f32),
            _ => self.beauty,
        }
    }

    /// All-zero parts for a scene with `lights` lights.
    pub fn zero(lights: usize) -> Self {
        SampleLayers { lights: vec![Rgb::BLACK; lights], ..Default::default() }
    }

    /// The parts of a recorded tree (its root is the primary ray) in a scene of `lights` lights.
    pub fn of_tree(root: &RayNode, lights: usize) -> Self {
        let mut l = SampleLayers::zero(lights);
        l.beauty = root.color;
        l.depth = root.max_depth() as f32;
        if root.hit.is_none() {
            l.background = root.local;
            return l;
        }
        l.ambient = root.local;
        for c in &root.children {
            let part = c.color * c.weight;
            match (c.kind, c.shadow) {
                (RayKind::Shadow, Some(s)) => {
                    if let Some(slot) = l.lights.get_mut(s.light as usize) {
                        *slot += part;
                    }
                }
                (RayKind::Reflected, _) => l.reflection += part,
                (RayKind::Refracted | RayKind::TotalInternalReflection, _) => l.refraction += part,
                _ => {}
            }
        }
        l
    }

    /// The colour parts added up: the beauty value up to rounding.
    pub fn sum(&self) -> Rgb {
        let mut s = self.ambient + self.background;
        for l in &self.lights {
            s += *l;
        }
        s + self.reflection + self.refraction
    }

    /// Adds another sample's parts.
    pub fn add(&mut self, o: &SampleLayers) {
        self.beauty += o.beauty;
        self.ambient += o.ambient;
        for (a, b) in self.lights.iter_mut().zip(&o.lights) {
            *a += *b;
        }
        self.reflection += o.reflection;
        self.refraction += o.refraction;
        self.background += o.background;
        self.depth += o.depth;
    }

    /// Every part divided by `n` (the mean of `n` summed samples).
    pub fn scaled(&self, n: f32) -> SampleLayers {
        let d = |c: Rgb| c / n;
        SampleLayers {
            beauty: d(self.beauty),
            ambient: d(self.ambient),
            lights: self.lights.iter().map(|l| d(*l)).collect(),
            reflection: d(self.reflection),
            refraction: d(self.refraction),
            background: d(self.background),
            depth: self.depth / n,
        }
    }
}

impl Whitted {
    /// Traces a primary ray as [`crate::integrator::Integrator::radiance`] does (same random
    /// numbers, same `beauty` to the bit) and takes its value apart at the primary hit.
    pub fn radiance_layers(
        &self,
        scene: &Scene,
        ray: Ray,
        rng: &mut Rng,
        stats: &mut RayStats,
    ) -> SampleLayers {
        let (color, root) = self.trace_tree(scene, ray, rng, stats);
        let mut l = SampleLayers::of_tree(&root, scene.lights().len());
        l.beauty = color;
        l
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raytree::ShadowTest;
    use glam::Vec3;

    #[test]
    fn each_layer_name_takes_its_part_by_index() {
        let names = layer_names(2);
        assert_eq!(
            names,
            [
                "beauty",
                "ambient",
                "light-0",
                "light-1",
                "reflection",
                "refraction",
                "background",
                "depth"
            ]
        );
        let parts = SampleLayers {
            beauty: Rgb::splat(1.0),
            ambient: Rgb::splat(2.0),
            lights: vec![Rgb::splat(3.0), Rgb::splat(4.0)],
            reflection: Rgb::splat(5.0),
            refraction: Rgb::splat(6.0),
            background: Rgb::splat(7.0),
            depth: 4.0,
        };
        let got: Vec<f32> = (0..names.len()).map(|k| parts.layer(k, 5).r).collect();
        assert_eq!(got, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 0.8]);
        assert_eq!(parts.layer(names.len(), 5), parts.beauty);
    }

    fn node(kind: RayKind, weight: f32, color: Rgb) -> RayNode {
        RayNode {
            kind,
            depth: 2,
            origin: Vec3::ZERO,
            dir: Vec3::Z,
            hit: None,
            weight: Rgb::splat(weight),
            color,
            local: Rgb::BLACK,
            shadow: None,
            children: vec![],
        }
    }

    #[test]
    fn parts_of_a_tree_go_to_their_layers_and_add_up() {
        let shadow = |light, s: f32, c| {
            let mut n = node(RayKind::Shadow, s, c);
            n.depth = 1;
            n.shadow = Some(ShadowTest {
                light,
                sample: 0,
                light_point: None,
                transmittance: s,
                first_occluder: None,
            });
            n
        };
        let mut root = node(RayKind::Primary, 1.0, Rgb::BLACK);
        root.depth = 1;
        root.local = Rgb::splat(0.1);
        root.hit = Some(crate::raytree::RayHit {
            object: 0,
            t: 1.0,
            point: Vec3::ZERO,
            normal: Vec3::Y,
            inside: false,
        });
        root.children = vec![
            shadow(1, 1.0, Rgb::splat(0.5)),
            shadow(0, 0.0, Rgb::splat(0.7)),
            shadow(1, 0.5, Rgb::splat(0.2)),
            node(RayKind::Reflected, 0.5, Rgb::new(1.0, 0.0, 0.0)),
            node(RayKind::TotalInternalReflection, 0.25, Rgb::new(0.0, 1.0, 0.0)),
        ];
        root.color = root.sum_of_parts();
        let l = SampleLayers::of_tree(&root, 2);
        assert_eq!(l.ambient, Rgb::splat(0.1));
        assert_eq!(l.lights, vec![Rgb::BLACK, Rgb::splat(0.6)]);
        assert_eq!(l.reflection, Rgb::new(0.5, 0.0, 0.0));
        assert_eq!(l.refraction, Rgb::new(0.0, 0.25, 0.0));
        assert_eq!(l.background, Rgb::BLACK);
        assert_eq!(l.depth, 2.0);
        let (s, b) = (l.sum(), l.beauty);
        assert!((s.r - b.r).abs() < 1e-6 && (s.g - b.g).abs() < 1e-6 && (s.b - b.b).abs() < 1e-6);
    }
}

//! The ray tree of one pixel sample, recorded by the Whitted integrator for people who learn
//! how ray tracing works and for debugging scenes.
//!
//! Every node is one ray. Its `color` is what the ray brought back, and it is, exactly and in
//! this order, `local + sum over children of weight * color`: the node's own ambient and
//! emission, then each shadow ray's light (weight: the shadow term), then the reflected and the
//! refracted ray (weights k_r and k_t). The root's `color` is the sample's value.

use glam::Vec3;

use crate::math::Rgb;

/// What a ray in the tree is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RayKind {
    /// From the eye through the pixel.
    Primary,
    /// From a surface point towards a light sample.
    Shadow,
    /// The mirror reflection.
    Reflected,
    /// The refraction by Snell's law.
    Refracted,
    /// The refraction's share followed along the reflected direction, where Snell's law has no
    /// solution.
    TotalInternalReflection,
}

impl RayKind {
    /// The lower-case name used in JSON and text output.
    pub fn name(self) -> &'static str {
        match self {
            RayKind::Primary => "primary",
            RayKind::Shadow => "shadow",
            RayKind::Reflected => "reflected",
            RayKind::Refracted => "refracted",
            RayKind::TotalInternalReflection => "total_internal_reflection",
        }
    }
}

/// Where a ray of the tree hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayHit {
    /// Index of the object in the scene file's `objects`.
    pub object: u32,
    /// Ray parameter (distance, for unit directions).
    pub t: f32,
    /// The hit point.
    pub point: Vec3,
    /// The shading normal, turned to face the ray.
    pub normal: Vec3,
    /// True when the ray arrived from inside the object (the back of its geometric normal).
    pub inside: bool,
}

/// What a shadow ray tested.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowTest {
    /// Index of the light in the scene's `lights`.
    pub light: u32,
    /// Which of the light's samples (0 for all but area lights).
    pub sample: u32,
    /// The sampled point on the light; `None` for a directional light.
    pub light_point: Option<Vec3>,
    /// The shadow term S: the product of the k_t of every surface crossed.
    pub transmittance: f32,
    /// The first object the ray crossed, if any: a blocker when `transmittance` is 0.
    pub first_occluder: Option<u32>,
}

/// One ray of the tree.
#[derive(Clone, Debug, PartialEq)]
pub struct RayNode {
    /// What the ray is for.
    pub kind: RayKind,
    /// Its depth: 1 for the primary ray; a shadow ray has its surface's depth.
    pub depth: u32,
    /// Where it starts.
    pub origin: Vec3,
    /// Its unit direction.
    pub dir: Vec3,
    /// What it hit; `None` for a ray that escaped to the background (or, for a shadow ray, that
    /// reached its light unblocked).
    pub hit: Option<RayHit>,
    /// The factor the parent applies to this ray's colour: k_r, k_t, or the shadow term.
    pub weight: Rgb,
    /// What the ray brought back (for a shadow ray, the light's unshadowed diffuse and specular
    /// contribution).
    pub color: Rgb,
    /// The node's own part of `color`: ambient and emission at the hit, or the background.
    pub local: Rgb,
    /// For shadow rays, what they tested.
    pub shadow: Option<ShadowTest>,
    /// Shadow rays first, then the reflected and the refracted ray.
    pub children: Vec<RayNode>,
}

impl RayNode {
    /// Recomputes `local + sum(weight * color)` over the children, in the renderer's order.
    pub fn sum_of_parts(&self) -> Rgb {
        if self.kind == RayKind::Shadow {
            return self.color;
        }
        let mut total = self.local;
        for c in &self.children {
            total += c.color * c.weight;
        }
        total
    }

    /// Number of rays in the tree.
    pub fn len(&self) -> usize {
        1 + self.children.iter().map(RayNode::len).sum::<usize>()
    }

    /// Always false: a tree has at least its root.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The greatest depth of a non-shadow ray in the tree.
    pub fn max_depth(&self) -> u32 {
        self.children.iter().map(RayNode::max_depth).fold(self.depth, u32::max)
    }
}

/// Builds a tree while the integrator traces: a stack of open rays.
#[derive(Debug, Default)]
pub(crate) struct Recorder {
    stack: Vec<RayNode>,
    pub(crate) root: Option<RayNode>,
}

impl Recorder {
    pub(crate) fn open(&mut self, node: RayNode) {
        self.stack.push(node);
    }

    /// Adds to the innermost open ray's own part (its ambient terms, one per layer).
    pub(crate) fn add_local(&mut self, local: Rgb) {
        if let Some(node) = self.stack.last_mut() {
            node.local += local;
        }
    }

    /// Closes the innermost open ray with its colour and attaches it to its parent.
    pub(crate) fn close(&mut self, color: Rgb) {
        if let Some(mut node) = self.stack.pop() {
            node.color = color;
            self.attach(node);
        }
    }

    pub(crate) fn attach(&mut self, node: RayNode) {
        match self.stack.last_mut() {
            Some(parent) => parent.children.push(node),
            None => self.root = Some(node),
        }
    }
}

/// The JSON form of a tree, shared by `sahne raytree --json` and the web app's inspect mode.
#[cfg(feature = "json")]
pub mod json {
    use glam::Vec3;
    use serde_json::{json, Value};

    use super::RayNode;
    use crate::math::Rgb;
    use crate::scene::Scene;

    fn v(p: Vec3) -> Value {
        json!([p.x, p.y, p.z])
    }

    fn c(c: Rgb) -> Value {
        json!([c.r, c.g, c.b])
    }

    /// The name of object `object` of the scene file, or `type #index`.
    pub fn label(scene: &Scene, object: u32) -> String {
        scene
            .objects()
            .get(object as usize)
            .map_or(format!("#{object}"), |o| o.label(object as usize))
    }

    /// The JSON form of a node: `kind`, `depth`, `color` (linear RGB) and `children`, with the
    /// ray, its hit, its weight and, for shadow rays, the light sample tested.
    pub fn node_json(scene: &Scene, n: &RayNode) -> Value {
        let hit = n.hit.map(|h| {
            json!({"object": h.object, "name": label(scene, h.object), "t": h.t, "point": v(h.point),
                   "normal": v(h.normal), "inside": h.inside})
        });
        let shadow = n.shadow.map(|s| {
            json!({"light": s.light, "sample": s.sample, "light_point": s.light_point.map(v),
                   "transmittance": s.transmittance, "blocked": s.transmittance == 0.0,
                   "blocked_by": s.first_occluder.filter(|_| s.transmittance == 0.0).map(|o| label(scene, o))})
        });
        json!({
            "kind": n.kind.name(), "depth": n.depth, "origin": v(n.origin), "direction": v(n.dir),
            "hit": hit, "weight": c(n.weight), "color": c(n.color), "local": c(n.local), "shadow": shadow,
            "children": n.children.iter().map(|ch| node_json(scene, ch)).collect::<Vec<_>>(),
        })
    }
}

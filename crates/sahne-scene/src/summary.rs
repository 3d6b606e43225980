//! What a scene holds, counted one way for every front end (`sahne check`, the server's
//! `/api/check`, the wasm module's `summary()`).

use std::collections::{BTreeMap, BTreeSet};

use serde::Serialize;

use crate::build::{build_with_limits, Built, Models};
use crate::desc::{MaterialDesc, ObjectDesc, SceneDesc};
use crate::error::SceneError;
use crate::values::{MaterialRef, TextureDesc, TextureTableDesc};

/// The counts and settings of a built scene.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SceneSummary {
    /// The file's objects (a mesh is one object).
    pub objects: usize,
    /// The objects by `type`, in name order: `{"mesh": 1, "sphere": 3}`.
    pub kinds: BTreeMap<String, usize>,
    /// The triangles of meshes and `triangle` objects.
    pub triangles: usize,
    /// The primitives rendered (a mesh counts one per triangle), planes included.
    pub primitives: usize,
    /// Of those, the unbounded ones (planes), kept out of the BVH.
    pub planes: usize,
    /// The materials the scene defines or brings: named, inline and those of glTF models; the
    /// built-in default material (for objects without one) is not counted.
    pub materials: usize,
    /// The light sources (`[[lights]]` and those of glTF models; emitting surfaces and the
    /// environment are not among them).
    pub lights: usize,
    /// The distinct image files the scene's own materials name as textures (the textures of
    /// glTF models are not counted).
    pub textures: usize,
    /// Whether the scene has an `[environment]` (or one put in by an override).
    pub environment: bool,
    /// `"whitted"` or `"path"`.
    pub integrator: String,
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Samples per pixel.
    pub samples: u32,
    /// The depth limit (the camera ray has depth 1).
    pub max_depth: u32,
    /// The random seed.
    pub seed: u64,
    /// World-space bounds of the bounded primitives (planes left out); `None` when there are
    /// none.
    pub bounds: Option<BoundsSummary>,
}

/// An axis-aligned box in world space, as `{ "min": [x, y, z], "max": [x, y, z] }`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct BoundsSummary {
    /// The smallest corner.
    pub min: [f32; 3],
    /// The largest corner.
    pub max: [f32; 3],
}

impl SceneSummary {
    /// The summary of `built`, with `textures` counted from its description.
    fn of(built: &Built, textures: usize) -> SceneSummary {
        let scene = &built.scene;
        let mut kinds = BTreeMap::new();
        for o in scene.objects() {
            *kinds.entry(o.kind.to_string()).or_default() += 1;
        }
        let b = scene.bounds();
        let s = &built.settings;
        SceneSummary {
            objects: scene.objects().len(),
            kinds,
            triangles: scene.objects().iter().map(|o| o.triangles).sum(),
            primitives: scene.primitive_count(),
            planes: scene.unbounded_count(),
            // the build puts the default material first, always
            materials: scene.materials().len().saturating_sub(1),
            lights: scene.lights().len(),
            textures,
            environment: scene.environment().is_some(),
            integrator: built.integrator.name().to_string(),
            width: s.width,
            height: s.height,
            samples: s.samples,
            max_depth: built.integrator.max_depth(),
            seed: s.seed,
            bounds: (!b.is_empty())
                .then(|| BoundsSummary { min: b.min.to_array(), max: b.max.to_array() }),
        }
    }
}

/// Builds `desc` as [`build_with_limits`] does and summarises the result.
pub fn build_summarized(
    desc: SceneDesc,
    assets: &dyn sahne_io::AssetResolver,
    file: &str,
    models: &Models,
    quick: bool,
    limits: &sahne_io::Limits,
) -> Result<(Built, SceneSummary), SceneError> {
    let textures = texture_files(&desc);
    let built = build_with_limits(desc, assets, file, models, quick, limits)?;
    let summary = SceneSummary::of(&built, textures);
    Ok((built, summary))
}

/// The distinct image files named by the materials of `desc` (named and inline).
fn texture_files(desc: &SceneDesc) -> usize {
    let mut files = BTreeSet::new();
    let mut add = |m: &MaterialDesc| {
        for t in [Some(&m.color), m.base_color.as_ref()].into_iter().flatten() {
            if let TextureDesc::Table(TextureTableDesc::Image { file, .. }) = t {
                files.insert(file.clone());
            }
        }
    };
    desc.materials.values().for_each(&mut add);
    // a csg's children have materials of their own
    let mut stack: Vec<&ObjectDesc> = desc.objects.iter().collect();
    while let Some(o) = stack.pop() {
        if let Some(MaterialRef::Inline(m)) = o.common().material() {
            add(m);
        }
        if let ObjectDesc::Csg(c) = o {
            stack.extend(c.children.iter().map(|c| &c.object));
        }
    }
    files.len()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{parse, Format};

    const SCENE: &str = r#"
version = 1
[render]
width = 8
height = 6
integrator = "path"
[materials.a]
color = { type = "image", file = "t.png" }
[materials.b]
diffuse = 0.5
[[objects]]
type = "sphere"
center = [0, 0, -3]
radius = 1
material = "a"
[[objects]]
type = "sphere"
center = [2, 0, -3]
radius = 1
material = { color = { type = "image", file = "t.png" } }
[[objects]]
type = "plane"
point = [0, -1, 0]
normal = [0, 1, 0]
[[lights]]
type = "point"
position = [0, 4, 0]
"#;

    fn png() -> Vec<u8> {
        use sahne_core::{film::Image, math::Rgb};
        let img = Image::from_pixels(2, 2, vec![Rgb::new(0.5, 0.2, 0.1); 4]);
        sahne_io::encode_png(&img).expect("a PNG in memory")
    }

    #[test]
    fn the_summary_counts_what_the_file_defines() {
        let desc = parse(SCENE, Format::Toml, "s.toml").expect("a valid scene");
        let mut assets = sahne_io::MemoryResolver::new();
        assets.insert("t.png", png());
        let (_, s) =
            build_summarized(desc, &assets, "s.toml", &Models::new(), false, &Default::default())
                .expect("it builds");
        assert_eq!(s.objects, 3);
        assert_eq!(s.kinds, BTreeMap::from([("plane".into(), 1), ("sphere".into(), 2)]));
        // two named and one inline; not the default
        assert_eq!(s.materials, 3);
        assert_eq!((s.lights, s.textures, s.planes, s.primitives), (1, 1, 1, 3));
        assert_eq!((s.integrator.as_str(), s.width, s.height), ("path", 8, 6));
        assert!(!s.environment);
        let BoundsSummary { min, max } = s.bounds.expect("the spheres are bounded");
        assert!(min[0] <= -1.0 && max[0] >= 3.0, "{min:?} {max:?}");
    }
}

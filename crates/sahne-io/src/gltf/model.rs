//! The product model a glTF file becomes: triangles in the file's scene space with the node
//! hierarchy's transforms applied, the file's materials as its metallic-roughness parameters,
//! decoded textures, lights, cameras and material variants.

use std::sync::Arc;

use sahne_core::math::{Bounds3, Rgb, Vec2, Vec3};
use sahne_core::texture::UvMap;

use super::anim::Animation;
use super::rig::Rig;
use crate::{DecodedTexture, MeshData};

/// A glTF file read into memory: what Sahne renders of it.
#[derive(Clone, Debug, Default)]
pub struct Model {
    /// One part per primitive of every mesh instance in the scene, in node order.
    pub parts: Vec<Part>,
    /// The file's materials, by glTF material index.
    pub materials: Vec<PbrMaterial>,
    /// Decoded images, by glTF image index; `None` for images no material uses.
    pub images: Vec<Option<Arc<DecodedTexture>>>,
    /// The punctual lights (`KHR_lights_punctual`) placed by the scene's nodes.
    pub lights: Vec<ModelLight>,
    /// The cameras placed by the scene's nodes, in node order.
    pub cameras: Vec<ModelCamera>,
    /// The names of the material variants (`KHR_materials_variants`), by variant index.
    pub variants: Vec<String>,
    /// What was skipped or ignored, one message each (unsupported optional extensions, point
    /// and line primitives, ...).
    pub warnings: Vec<String>,
    /// The file's animations, by glTF animation index.
    pub animations: Vec<Animation>,
    /// What posing the model by an animation needs (the node hierarchy at rest, the parts'
    /// vertices in mesh space, morph targets and skins); `None` when the file has no
    /// animations. The parts above are the rest pose, placed as the file's nodes place them.
    pub rig: Option<Arc<Rig>>,
}

impl Model {
    /// Number of triangles over all parts.
    pub fn triangle_count(&self) -> usize {
        self.parts.iter().map(|p| p.mesh.indices.len()).sum()
    }

    /// Bounds of all parts' vertices that triangles use, in scene space.
    pub fn bounds(&self) -> Bounds3 {
        self.parts.iter().fold(Bounds3::EMPTY, |b, p| b.union(p.bounds()))
    }

    /// The index of the variant called `name`.
    pub fn variant_index(&self, name: &str) -> Option<usize> {
        self.variants.iter().position(|v| v == name)
    }

    /// The index of the animation called `key`, or at index `key`.
    pub fn animation_index(&self, key: &str) -> Option<usize> {
        self.animations
            .iter()
            .position(|a| a.name.as_deref() == Some(key))
            .or_else(|| key.parse::<usize>().ok().filter(|&i| i < self.animations.len()))
    }

    /// The animations as messages name them: `` `name` `` quoted, or the index of one without
    /// a name.
    pub fn animation_labels(&self) -> Vec<String> {
        let label = |(i, a): (usize, &Animation)| {
            a.name.as_ref().map_or(format!("{i}"), |n| format!("`{n}`"))
        };
        self.animations.iter().enumerate().map(label).collect()
    }

    /// The model posed at `time` seconds of animation `animation` (an index into
    /// [`Model::animations`]): each part's positions, normals and tangents placed again by the
    /// animated node hierarchy, morph weights and skins; materials, lights and cameras as they
    /// are. Times before 0 or past the animation's end hold its first or last values. A model
    /// without animations, or an index out of range, comes back unchanged.
    pub fn posed(&self, animation: usize, time: f32) -> Model {
        super::rig::pose(self, animation, time)
    }

    /// The camera called `key` (its own name or its node's), or at index `key`.
    pub fn camera(&self, key: &str) -> Option<&ModelCamera> {
        self.cameras
            .iter()
            .find(|c| c.name.as_deref() == Some(key) || c.node_name.as_deref() == Some(key))
            .or_else(|| key.parse::<usize>().ok().and_then(|i| self.cameras.get(i)))
    }
}

/// One primitive of one mesh instance: its triangles in scene space.
#[derive(Clone, Debug, Default)]
pub struct Part {
    /// The name of the node that places the mesh, or of the mesh.
    pub name: Option<String>,
    /// Positions, normals (empty: flat, as glTF asks when a primitive has none), TEXCOORD_0 with
    /// v turned up (`v = 1 - v_gltf`, Sahne's convention), COLOR_0 and triangles.
    pub mesh: MeshData,
    /// TEXCOORD_1, with v turned up as `mesh.uvs`; or empty.
    pub uvs1: Vec<Vec2>,
    /// TANGENT in scene space: xyz a unit vector along increasing u, w = +1 or -1 the side of
    /// the bitangent (`normal x tangent * w`, along increasing Sahne v); empty when the file
    /// gives none (or gives no NORMAL, when glTF says to ignore them).
    pub tangents: Vec<[f32; 4]>,
    /// The glTF material index; `None`: glTF's default material.
    pub material: Option<usize>,
    /// `KHR_materials_variants` mappings: `(variant index, material index)`.
    pub variant_materials: Vec<(usize, usize)>,
    /// Where in the file the part comes from: its node, mesh and primitive.
    pub origin: PartOrigin,
}

/// The glTF node, mesh and primitive a [`Part`] was made of, with the names the file gives
/// them (names need not be unique; a mesh used by several nodes makes one part per node).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct PartOrigin {
    /// The index of the node that places the mesh (`None` for a part made otherwise).
    pub node: Option<usize>,
    /// That node's `name`.
    pub node_name: Option<String>,
    /// The glTF mesh index.
    pub mesh: Option<usize>,
    /// That mesh's `name`.
    pub mesh_name: Option<String>,
    /// The index of the primitive in its mesh's `primitives`.
    pub primitive: usize,
}

impl Part {
    /// The glTF material the part has in `variant` (its default one when the variant does not
    /// map it, or with `None`).
    pub fn material_in(&self, variant: Option<usize>) -> Option<usize> {
        variant
            .and_then(|v| self.variant_materials.iter().find(|(w, _)| *w == v).map(|(_, m)| *m))
            .or(self.material)
    }

    /// Bounds of the vertices the part's triangles use.
    pub fn bounds(&self) -> Bounds3 {
        let p = &self.mesh.positions;
        self.mesh
            .indices
            .iter()
            .flatten()
            .filter_map(|&i| p.get(i as usize))
            .fold(Bounds3::EMPTY, |b, &q| b.grow(q))
    }

    /// The texture coordinates of set `set` (0 or 1), empty when the part has none.
    pub fn uv_set(&self, set: u32) -> &[Vec2] {
        match set {
            0 => &self.mesh.uvs,
            1 => &self.uvs1,
            _ => &[],
        }
    }
}

/// glTF's alpha modes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AlphaMode {
    /// Alpha is ignored.
    #[default]
    Opaque,
    /// Alpha below the cutoff is fully transparent, above it fully opaque.
    Mask,
    /// Alpha blends the surface over what lies behind it.
    Blend,
}

/// A texture as a material refers to it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextureRef {
    /// The glTF image index (into [`Model::images`]).
    pub image: usize,
    /// Which texture coordinates it reads (`KHR_texture_transform`'s override applied).
    pub tex_coord: u32,
    /// The map of Sahne (u, v) to image (u, v): `KHR_texture_transform` with glTF's v-down
    /// convention folded in, and the sampler's wrap modes.
    pub map: UvMap,
}

/// A glTF material as its file gives it (metallic-roughness with the extensions Sahne reads);
/// colours linear.
#[derive(Clone, Debug, PartialEq)]
pub struct PbrMaterial {
    /// Its name, if any (names need not be unique).
    pub name: Option<String>,
    /// `baseColorFactor`, linear RGBA.
    pub base_color: [f32; 4],
    /// `baseColorTexture`.
    pub base_color_texture: Option<TextureRef>,
    /// `metallicFactor`.
    pub metallic: f32,
    /// `roughnessFactor`.
    pub roughness: f32,
    /// `metallicRoughnessTexture` (B: metallic, G: roughness).
    pub metallic_roughness_texture: Option<TextureRef>,
    /// `emissiveFactor` times `KHR_materials_emissive_strength`.
    pub emissive: [f32; 3],
    /// `emissiveTexture`.
    pub emissive_texture: Option<TextureRef>,
    /// `alphaMode`.
    pub alpha_mode: AlphaMode,
    /// `alphaCutoff`, default 0.5.
    pub alpha_cutoff: f32,
    /// `doubleSided`.
    pub double_sided: bool,
    /// `KHR_materials_transmission` factor, 0 without it.
    pub transmission: f32,
    /// `KHR_materials_transmission` texture (R).
    pub transmission_texture: Option<TextureRef>,
    /// `KHR_materials_ior`, default 1.5.
    pub ior: f32,
    /// `KHR_materials_volume` thickness; 0 (thin-walled) without it.
    pub thickness: f32,
    /// `KHR_materials_volume` thickness texture (G). Read, but not given to the renderer:
    /// the path tracer measures the thickness by tracing the mesh itself.
    pub thickness_texture: Option<TextureRef>,
    /// `KHR_materials_volume` `attenuationColor`, linear RGB, default white.
    pub attenuation_color: [f32; 3],
    /// `KHR_materials_volume` `attenuationDistance`, default infinite (no attenuation).
    pub attenuation_distance: f32,
    /// `KHR_materials_unlit`.
    pub unlit: bool,
    /// `normalTexture` (not used by the Whitted mapping).
    pub normal_texture: Option<TextureRef>,
    /// `normalTexture.scale`, default 1.
    pub normal_scale: f32,
    /// `KHR_materials_specular` `specularFactor`, default 1.
    pub specular: f32,
    /// `specularTexture` (A).
    pub specular_texture: Option<TextureRef>,
    /// `specularColorFactor`, linear RGB, default white.
    pub specular_color: [f32; 3],
    /// `specularColorTexture` (sRGB colour).
    pub specular_color_texture: Option<TextureRef>,
    /// `KHR_materials_sheen` `sheenColorFactor`, linear RGB, default black (no sheen).
    pub sheen_color: [f32; 3],
    /// `sheenColorTexture` (sRGB colour).
    pub sheen_color_texture: Option<TextureRef>,
    /// `sheenRoughnessFactor`, default 0.
    pub sheen_roughness: f32,
    /// `sheenRoughnessTexture` (A).
    pub sheen_roughness_texture: Option<TextureRef>,
    /// `KHR_materials_clearcoat` `clearcoatFactor`, default 0 (no coat).
    pub clearcoat: f32,
    /// `clearcoatTexture` (R).
    pub clearcoat_texture: Option<TextureRef>,
    /// `clearcoatRoughnessFactor`, default 0.
    pub clearcoat_roughness: f32,
    /// `clearcoatRoughnessTexture` (G).
    pub clearcoat_roughness_texture: Option<TextureRef>,
    /// `clearcoatNormalTexture`.
    pub clearcoat_normal_texture: Option<TextureRef>,
    /// `clearcoatNormalTexture.scale`, default 1.
    pub clearcoat_normal_scale: f32,
    /// `KHR_materials_iridescence` `iridescenceFactor`, default 0 (no film).
    pub iridescence: f32,
    /// `iridescenceTexture` (R).
    pub iridescence_texture: Option<TextureRef>,
    /// `iridescenceIor`, default 1.3.
    pub iridescence_ior: f32,
    /// `iridescenceThicknessMinimum` and `iridescenceThicknessMaximum`, nanometres, default
    /// 100 and 400.
    pub iridescence_thickness: [f32; 2],
    /// `iridescenceThicknessTexture` (G): 0 the minimum, 1 the maximum.
    pub iridescence_thickness_texture: Option<TextureRef>,
    /// `KHR_materials_anisotropy` `anisotropyStrength`, default 0.
    pub anisotropy: f32,
    /// `anisotropyRotation`, radians counter-clockwise from the tangent, default 0.
    pub anisotropy_rotation: f32,
    /// `anisotropyTexture`: RG the direction in tangent space, B the strength.
    pub anisotropy_texture: Option<TextureRef>,
}

impl PbrMaterial {
    /// Every texture the material uses.
    pub fn textures(&self) -> impl Iterator<Item = &TextureRef> {
        [
            &self.base_color_texture,
            &self.metallic_roughness_texture,
            &self.emissive_texture,
            &self.transmission_texture,
            &self.thickness_texture,
            &self.normal_texture,
            &self.specular_texture,
            &self.specular_color_texture,
            &self.sheen_color_texture,
            &self.sheen_roughness_texture,
            &self.clearcoat_texture,
            &self.clearcoat_roughness_texture,
            &self.clearcoat_normal_texture,
            &self.iridescence_texture,
            &self.iridescence_thickness_texture,
            &self.anisotropy_texture,
        ]
        .into_iter()
        .flatten()
    }
}

impl Default for PbrMaterial {
    /// glTF's default material: white, fully metallic and fully rough.
    fn default() -> Self {
        PbrMaterial {
            name: None,
            base_color: [1.0; 4],
            base_color_texture: None,
            metallic: 1.0,
            roughness: 1.0,
            metallic_roughness_texture: None,
            emissive: [0.0; 3],
            emissive_texture: None,
            alpha_mode: AlphaMode::Opaque,
            alpha_cutoff: 0.5,
            double_sided: false,
            transmission: 0.0,
            transmission_texture: None,
            ior: 1.5,
            thickness: 0.0,
            thickness_texture: None,
            attenuation_color: [1.0; 3],
            attenuation_distance: f32::INFINITY,
            unlit: false,
            normal_texture: None,
            normal_scale: 1.0,
            specular: 1.0,
            specular_texture: None,
            specular_color: [1.0; 3],
            specular_color_texture: None,
            sheen_color: [0.0; 3],
            sheen_color_texture: None,
            sheen_roughness: 0.0,
            sheen_roughness_texture: None,
            clearcoat: 0.0,
            clearcoat_texture: None,
            clearcoat_roughness: 0.0,
            clearcoat_roughness_texture: None,
            clearcoat_normal_texture: None,
            clearcoat_normal_scale: 1.0,
            iridescence: 0.0,
            iridescence_texture: None,
            iridescence_ior: 1.3,
            iridescence_thickness: [100.0, 400.0],
            iridescence_thickness_texture: None,
            anisotropy: 0.0,
            anisotropy_rotation: 0.0,
            anisotropy_texture: None,
        }
    }
}

/// The kinds of `KHR_lights_punctual` lights.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightKind {
    /// Light from infinitely far away along `direction`; intensity in lux.
    Directional,
    /// Light from a point; intensity in candela.
    Point,
    /// A point light limited to a cone; intensity in candela.
    Spot {
        /// Angle from the axis where the fade starts, radians.
        inner_cone_angle: f32,
        /// Angle from the axis where the light ends, radians.
        outer_cone_angle: f32,
    },
}

/// A punctual light placed by a node, in scene space.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelLight {
    /// The light's name, if any.
    pub name: Option<String>,
    /// What kind of light.
    pub kind: LightKind,
    /// Linear RGB colour.
    pub color: Rgb,
    /// Candela for point and spot lights, lux for directional ones.
    pub intensity: f32,
    /// Distance where the light ends, if given.
    pub range: Option<f32>,
    /// Where it is.
    pub position: Vec3,
    /// Unit direction the light travels along (the node's -Z).
    pub direction: Vec3,
}

/// A glTF camera's projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Perspective, with the vertical field of view in radians and the aspect ratio (width over
    /// height) when the file gives one.
    Perspective {
        /// Vertical field of view, radians.
        yfov: f32,
        /// Width over height.
        aspect_ratio: Option<f32>,
    },
    /// Orthographic, with half the width and half the height of the view.
    Orthographic {
        /// Half the view's width.
        xmag: f32,
        /// Half the view's height.
        ymag: f32,
    },
}

/// A camera placed by a node, in scene space.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelCamera {
    /// The camera's name, if any.
    pub name: Option<String>,
    /// The name of the node that places it, if any.
    pub node_name: Option<String>,
    /// The eye.
    pub position: Vec3,
    /// Unit view direction (the node's -Z).
    pub forward: Vec3,
    /// Unit up direction (the node's +Y).
    pub up: Vec3,
    /// The projection.
    pub projection: Projection,
}

//! The scene format's data model as plain serde types (`*Desc`): names and relative paths, no
//! built objects. Each field's doc restates its line of `scene-format.md`.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::values::{ColorDesc, MaterialRef, ScaleDesc, TextureDesc};

/// A vector `[x, y, z]`.
pub type Vec3Desc = [f64; 3];

fn d_white() -> ColorDesc {
    ColorDesc([1.0, 1.0, 1.0])
}
fn d_black() -> ColorDesc {
    ColorDesc([0.0, 0.0, 0.0])
}
fn d_one() -> f64 {
    1.0
}

/// A whole scene document.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneDesc {
    /// Required; a file with a newer version is refused with a clear message.
    pub version: u32,
    /// Render settings.
    #[serde(default)]
    pub render: RenderDesc,
    /// The camera.
    #[serde(default)]
    pub camera: CameraDesc,
    /// Named materials; objects may also carry an inline table.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub materials: BTreeMap<String, MaterialDesc>,
    /// The objects.
    #[serde(default)]
    pub objects: Vec<ObjectDesc>,
    /// The light sources.
    #[serde(default)]
    pub lights: Vec<LightDesc>,
}

/// The integrators a scene may ask for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum IntegratorDesc {
    /// The recursive Whitted ray tracer (default).
    #[default]
    Whitted,
    /// The path tracer ("once the project has it").
    Path,
}

/// `[render]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RenderDesc {
    /// Pixels, default 800.
    pub width: u32,
    /// Pixels, default 600.
    pub height: u32,
    /// Samples per pixel, default 1 (the pixel centre); > 1: stratified jitter, box filter.
    pub samples: u32,
    /// Depth limit of the ray tree, default 5; the primary ray has depth 1.
    pub max_depth: u32,
    /// Colour of a ray that hits nothing, default black.
    pub background: ColorDesc,
    /// Global ambient light, default white.
    pub ambient: ColorDesc,
    /// "whitted" (default); "path" once the project has it.
    pub integrator: IntegratorDesc,
    /// Random seed, default 0: the same scene and seed give the same image at any thread count.
    pub seed: u64,
}

impl Default for RenderDesc {
    fn default() -> Self {
        RenderDesc {
            width: 800,
            height: 600,
            samples: 1,
            max_depth: 5,
            background: d_black(),
            ambient: d_white(),
            integrator: IntegratorDesc::Whitted,
            seed: 0,
        }
    }
}

/// `[camera]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CameraDesc {
    /// The eye: the projection reference point, default the origin.
    pub position: Vec3Desc,
    /// The point looked at, default `[0, 0, -1]`.
    pub look_at: Vec3Desc,
    /// Default `[0, 1, 0]`.
    pub up: Vec3Desc,
    /// Vertical field of view in degrees, default 60.
    pub fov: f64,
    /// Lens radius for depth of field, default 0 (pinhole).
    pub aperture: f64,
    /// Default: the distance from position to look_at.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub focus_distance: Option<f64>,
}

impl Default for CameraDesc {
    fn default() -> Self {
        CameraDesc {
            position: [0.0; 3],
            look_at: [0.0, 0.0, -1.0],
            up: [0.0, 1.0, 0.0],
            fov: 60.0,
            aperture: 0.0,
            focus_distance: None,
        }
    }
}

/// A material: `[materials.NAME]` or an object's inline table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MaterialDesc {
    /// Surface colour C: a colour or a texture, default `[1, 1, 1]`.
    pub color: TextureDesc,
    /// k_a, default 0.1.
    pub ambient: f64,
    /// k_d, default 0.6.
    pub diffuse: f64,
    /// k_s, Phong highlight amount, default 0.
    pub specular: f64,
    /// Phong exponent n, default 40.
    pub shininess: f64,
    /// k_r, default 0.
    pub reflection: f64,
    /// k_t, default 0.
    pub transparency: f64,
    /// Index of refraction of the inside, default 1.
    pub ior: f64,
    /// Light the surface gives off, default black (seen directly; used by "path").
    pub emission: ColorDesc,
    /// An addition to the format: how metallic the surface is, in [0, 1], default 0. Highlights
    /// and reflections of a metal take the surface colour (`lerp(white, C, metallic)`).
    #[serde(skip_serializing_if = "is_zero")]
    pub metallic: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

impl Default for MaterialDesc {
    fn default() -> Self {
        MaterialDesc {
            color: TextureDesc::Color(d_white()),
            ambient: 0.1,
            diffuse: 0.6,
            specular: 0.0,
            shininess: 40.0,
            reflection: 0.0,
            transparency: 0.0,
            ior: 1.0,
            emission: d_black(),
            metallic: 0.0,
        }
    }
}

/// `transform = { translate, rotate, scale }`: scale, then rotation about x, then y, then z
/// (degrees, right-hand rule), then translation.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransformDesc {
    /// Translation, default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub translate: Option<Vec3Desc>,
    /// Rotation angles about x, y and z in degrees, default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotate: Option<Vec3Desc>,
    /// A uniform factor or one per axis, default 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<ScaleDesc>,
}

/// What every object has besides its shape.
pub trait ObjectCommon {
    /// The optional `name`, for picking and messages.
    fn name(&self) -> Option<&str>;
    /// `material`: a name from `[materials]` or an inline table; default a white material.
    fn material(&self) -> Option<&MaterialRef>;
    /// The optional `transform`.
    fn transform(&self) -> Option<&TransformDesc>;
}

/// Declares an object type's struct with the keys every object has (`name`, `material`,
/// `transform`) followed by its own.
macro_rules! object_desc {
    ($(#[$doc:meta])* $name:ident { $($(#[$fattr:meta])* $field:ident : $ty:ty),* $(,)? }) => {
        $(#[$doc])*
        #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $name {
            /// Optional name, for picking and messages.
            #[serde(default, skip_serializing_if = "Option::is_none")]
            pub name: Option<String>,
            /// A name from `[materials]`, or an inline table; default a white default material.
            #[serde(default, skip_serializing_if = "Option::is_none")]
            pub material: Option<MaterialRef>,
            /// Optional transform.
            #[serde(default, skip_serializing_if = "Option::is_none")]
            pub transform: Option<Box<TransformDesc>>,
            $($(#[$fattr])* pub $field: $ty,)*
        }

        impl ObjectCommon for $name {
            fn name(&self) -> Option<&str> { self.name.as_deref() }
            fn material(&self) -> Option<&MaterialRef> { self.material.as_ref() }
            fn transform(&self) -> Option<&TransformDesc> { self.transform.as_deref() }
        }
    };
}

object_desc!(
    /// `type = "sphere"`.
    SphereDesc {
        /// The centre.
        center: Vec3Desc,
        /// The radius, > 0.
        radius: f64,
    }
);

object_desc!(
    /// `type = "disc"`: a circle (the paper's "daire"), or a ring with `inner_radius`.
    DiscDesc {
        /// The centre.
        center: Vec3Desc,
        /// The normal, not zero.
        normal: Vec3Desc,
        /// The radius, > 0.
        radius: f64,
        /// Optional inner radius (a ring), in [0, radius).
        #[serde(default)]
        inner_radius: f64,
    }
);

object_desc!(
    /// `type = "plane"`.
    PlaneDesc {
        /// A point of the plane, default the origin.
        #[serde(default)]
        point: Vec3Desc,
        /// The normal, not zero.
        normal: Vec3Desc,
    }
);

object_desc!(
    /// `type = "triangle"`.
    TriangleDesc {
        /// The three corners.
        vertices: [Vec3Desc; 3],
        /// Optional normals at the corners.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        normals: Option<[Vec3Desc; 3]>,
        /// Optional texture coordinates at the corners.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        uvs: Option<[[f64; 2]; 3]>,
    }
);

object_desc!(
    /// `type = "box"`: axis-aligned before the transform.
    BoxDesc {
        /// The lower corner.
        min: Vec3Desc,
        /// The upper corner, greater than `min` on every axis.
        max: Vec3Desc,
    }
);

object_desc!(
    /// `type = "mesh"`.
    MeshDesc {
        /// A Wavefront `.obj`, or a glTF `.gltf` or `.glb` file, relative to the scene's folder.
        file: String,
        /// An addition to the format, for glTF files: the `KHR_materials_variants` variant
        /// whose materials to use, by name; default the file's default materials.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        variant: Option<String>,
        /// An addition to the format, for glTF files: colours that replace the base colour
        /// factor (RGB) of the file's materials, keyed by material name (every material of that
        /// name) or `#index`; a base-colour texture is multiplied by the colour. Applied to the
        /// materials the variant shows. Default: none.
        #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
        material_colors: BTreeMap<String, ColorDesc>,
    }
);

/// An entry of `[[objects]]`, tagged by its `type`.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "lowercase")]
pub enum ObjectDesc {
    /// A sphere.
    Sphere(SphereDesc),
    /// A disc or ring.
    Disc(DiscDesc),
    /// An infinite plane.
    Plane(PlaneDesc),
    /// One triangle (boxed: it is the largest entry, and scenes may hold millions of others).
    Triangle(Box<TriangleDesc>),
    /// An axis-aligned box.
    Box(BoxDesc),
    /// A triangle mesh from a file.
    Mesh(MeshDesc),
}

impl ObjectDesc {
    /// The keys every object has.
    pub fn common(&self) -> &dyn ObjectCommon {
        match self {
            ObjectDesc::Sphere(o) => o,
            ObjectDesc::Disc(o) => o,
            ObjectDesc::Plane(o) => o,
            ObjectDesc::Triangle(o) => o.as_ref(),
            ObjectDesc::Box(o) => o,
            ObjectDesc::Mesh(o) => o,
        }
    }

    /// The format's `type` name.
    pub fn kind(&self) -> &'static str {
        match self {
            ObjectDesc::Sphere(_) => "sphere",
            ObjectDesc::Disc(_) => "disc",
            ObjectDesc::Plane(_) => "plane",
            ObjectDesc::Triangle(_) => "triangle",
            ObjectDesc::Box(_) => "box",
            ObjectDesc::Mesh(_) => "mesh",
        }
    }
}

/// How a point light's intensity falls off with distance.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FalloffDesc {
    /// No fall-off (default).
    #[default]
    None,
    /// `1 / d^2`.
    InverseSquare,
}

/// Declares a light type's struct with `color`, `intensity` and the optional `name` (an
/// addition to the format, for messages and the per-light layers), followed by its own keys.
macro_rules! light_desc {
    ($(#[$doc:meta])* $name:ident { $($(#[$fattr:meta])* $field:ident : $ty:ty),* $(,)? }) => {
        $(#[$doc])*
        #[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $name {
            /// Optional name (an addition to the format), for messages and layers.
            #[serde(default, skip_serializing_if = "Option::is_none")]
            pub name: Option<String>,
            /// Default white.
            #[serde(default = "d_white")]
            pub color: ColorDesc,
            /// Default 1.
            #[serde(default = "d_one")]
            pub intensity: f64,
            $($(#[$fattr])* pub $field: $ty,)*
        }
    };
}

light_desc!(
    /// `type = "point"`.
    PointLightDesc {
        /// Where it is.
        position: Vec3Desc,
        /// `"none"` (default) or `"inverse_square"`.
        #[serde(default)]
        falloff: FalloffDesc,
    }
);

light_desc!(
    /// `type = "directional"`.
    DirectionalLightDesc {
        /// The way the light travels; not zero.
        direction: Vec3Desc,
    }
);

light_desc!(
    /// `type = "spot"`.
    SpotLightDesc {
        /// The apex.
        position: Vec3Desc,
        /// Where it points.
        look_at: Vec3Desc,
        /// Half-angle of the full cone, degrees.
        angle: f64,
        /// Half-angle where the edge starts to fade, degrees; default `angle` (a hard edge).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        falloff_angle: Option<f64>,
    }
);

fn d_area_samples() -> [u32; 2] {
    [4, 4]
}

light_desc!(
    /// `type = "area"`: the paper's distributed light source.
    AreaLightDesc {
        /// The centre of a parallelogram.
        position: Vec3Desc,
        /// Its first full edge vector.
        u: Vec3Desc,
        /// Its second full edge vector.
        v: Vec3Desc,
        /// `[nu, nv]` stratified samples, default `[4, 4]`.
        #[serde(default = "d_area_samples")]
        samples: [u32; 2],
    }
);

/// An entry of `[[lights]]`, tagged by its `type`.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "lowercase")]
pub enum LightDesc {
    /// A point light.
    Point(PointLightDesc),
    /// A directional light.
    Directional(DirectionalLightDesc),
    /// A spot light.
    Spot(SpotLightDesc),
    /// An area light.
    Area(AreaLightDesc),
}

impl LightDesc {
    /// `color` and `intensity`.
    pub fn color_intensity(&self) -> (&ColorDesc, f64) {
        match self {
            LightDesc::Point(l) => (&l.color, l.intensity),
            LightDesc::Directional(l) => (&l.color, l.intensity),
            LightDesc::Spot(l) => (&l.color, l.intensity),
            LightDesc::Area(l) => (&l.color, l.intensity),
        }
    }

    /// The optional name.
    pub fn name(&self) -> Option<&str> {
        match self {
            LightDesc::Point(l) => l.name.as_deref(),
            LightDesc::Directional(l) => l.name.as_deref(),
            LightDesc::Spot(l) => l.name.as_deref(),
            LightDesc::Area(l) => l.name.as_deref(),
        }
    }
}

crate::tagged::tagged_enum!(ObjectDesc, ObjectKind, "object", {
    Sphere => sphere(SphereDesc),
    Disc => disc(DiscDesc),
    Plane => plane(PlaneDesc),
    Triangle => triangle(Box<TriangleDesc>),
    Box => r#box(BoxDesc),
    Mesh => mesh(MeshDesc),
});

crate::tagged::tagged_enum!(LightDesc, LightKind, "light", {
    Point => point(PointLightDesc),
    Directional => directional(DirectionalLightDesc),
    Spot => spot(SpotLightDesc),
    Area => area(AreaLightDesc),
});

//! The scene format's data model as plain serde types (`*Desc`): names and relative paths, no
//! built objects. Each field's doc restates its line of `scene-format.md`.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::values::{ColorDesc, MaterialRef, NumberDesc, ScaleDesc, TextureDesc};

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
    /// Light from infinitely far away, all around (an addition for physically based rendering).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub environment: Option<EnvironmentDesc>,
}

/// The integrators a scene may ask for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum IntegratorDesc {
    /// The recursive Whitted ray tracer (default).
    #[default]
    Whitted,
    /// The path tracer.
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
    /// Colour of a ray that hits nothing, default black; or `"transparent"`.
    pub background: BackgroundDesc,
    /// Global ambient light, default white.
    pub ambient: ColorDesc,
    /// "whitted" (default); "path" once the project has it.
    pub integrator: IntegratorDesc,
    /// Random seed, default 0: the same scene and seed give the same image at any thread count.
    pub seed: u64,
    /// Stops: a factor of 2^exposure before tone mapping (8-bit output only), default 0.
    #[serde(skip_serializing_if = "is_zero")]
    pub exposure: f64,
    /// `"none"` (default: clamp), `"aces"` or `"neutral"`; 8-bit output only.
    #[serde(skip_serializing_if = "is_none_tone_map")]
    pub tone_map: ToneMapDesc,
    /// Constant fog filling the scene (an addition, for POV-Ray's `fog`; the Whitted
    /// integrator draws it), default none.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fog: Option<FogDesc>,
    /// The gamma of the space the scene's colours are in (an addition, POV-Ray's
    /// `assumed_gamma`), default 1 (linear): the Whitted integrator computes in that space and
    /// its result `v` is written as the linear `v^assumed_gamma`.
    #[serde(skip_serializing_if = "is_one")]
    pub assumed_gamma: f64,
    /// The "whitted" integrator's cut-off (an addition, POV-Ray's `adc_bailout`), default 0
    /// (none): a reflected or refracted ray whose share of the pixel is below it is not traced.
    #[serde(skip_serializing_if = "is_zero")]
    pub adc_bailout: f64,
}

fn is_one(v: &f64) -> bool {
    *v == 1.0
}

/// `render.fog`: light crossing a distance `d` keeps `k = max(exp(-d / distance), transmit)`,
/// tinted by the fog's colour as much as `filter` says; the fog's colour fills the rest.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FogDesc {
    /// The fog's colour.
    pub color: ColorDesc,
    /// The distance over which light falls to 1/e, > 0.
    pub distance: f64,
    /// How much the light that passes is tinted by the colour, in [0, 1], default 0.
    #[serde(default)]
    pub filter: f64,
    /// The least fraction of light that passes however far, in [0, 1], default 0.
    #[serde(default)]
    pub transmit: f64,
}

fn is_none_tone_map(t: &ToneMapDesc) -> bool {
    *t == ToneMapDesc::None
}

impl Default for RenderDesc {
    fn default() -> Self {
        RenderDesc {
            width: 800,
            height: 600,
            samples: 1,
            max_depth: 5,
            background: BackgroundDesc::Color(d_black()),
            ambient: d_white(),
            integrator: IntegratorDesc::Whitted,
            seed: 0,
            exposure: 0.0,
            tone_map: ToneMapDesc::None,
            fog: None,
            assumed_gamma: 1.0,
            adc_bailout: 0.0,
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
    /// When given, the camera is orthographic (an addition, for POV-Ray's): parallel rays
    /// along the view from the plane through `position`, showing this many units from the top
    /// of the image to the bottom; `fov` and `aperture` are not used.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub view_height: Option<f64>,
    /// A wide projection instead of the perspective one (an addition, for POV-Ray's cameras);
    /// `fov`, `aperture` and `view_height` are then not used.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub projection: Option<ProjectionDesc>,
}

/// `camera.projection`: a wide projection, angles in degrees (POV-Ray's camera types).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ProjectionDesc {
    /// Equidistant fisheye: a circle as high as the picture spans `angle` (up to 360).
    Fisheye {
        /// Default 90.
        #[serde(default = "ninety")]
        angle: f64,
    },
    /// POV-Ray's `ultra_wide_angle`: `angle` across the picture's width (up to 360).
    UltraWide {
        /// Default 90.
        #[serde(default = "ninety")]
        angle: f64,
    },
    /// POV-Ray's `panoramic`: a half circle across, pole to pole from bottom to top.
    Panoramic,
    /// A cylindrical projection: the rays turn through `angle` about the vertical axis (or
    /// the horizontal one with `horizontal`), and lean along it, or with `moving` start
    /// from points along it.
    Cylinder {
        /// Default 90.
        #[serde(default = "ninety")]
        angle: f64,
        /// The cylinder's axis is the camera's right vector instead of its up vector.
        #[serde(default)]
        horizontal: bool,
        /// The eye moves along the axis instead of the rays leaning.
        #[serde(default)]
        moving: bool,
        /// The length of the axis the picture spans at unit distance; default 1 for a vertical
        /// axis, the picture's aspect (width / height) for a horizontal one.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        length: Option<f64>,
    },
    /// Equirectangular: `angle` across (default 360), `v_angle` from bottom to top (default
    /// 180).
    Spherical {
        /// Default 360.
        #[serde(default = "full_turn")]
        angle: f64,
        /// Default 180.
        #[serde(default = "half_turn")]
        v_angle: f64,
    },
}

fn ninety() -> f64 {
    90.0
}

fn full_turn() -> f64 {
    360.0
}

fn half_turn() -> f64 {
    180.0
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
            view_height: None,
            projection: None,
        }
    }
}

/// A material's model: `model = "whitted"` (default) or `"pbr"`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MaterialModel {
    /// The format's parametric surface (the keys `color` .. `emission`).
    #[default]
    Whitted,
    /// glTF 2.0's material model (the keys `base_color` .. `double_sided`).
    Pbr,
}

/// A material: `[materials.NAME]` or an object's inline table. One table holds the keys of both
/// models; `model` says which are meant, and validation refuses the other model's keys.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MaterialDesc {
    /// `"whitted"` (default: the keys below up to `metallic`) or `"pbr"` (glTF's parameters).
    pub model: MaterialModel,
    /// Surface colour C: a colour or a texture, default `[1, 1, 1]` ("whitted").
    pub color: TextureDesc,
    /// k_a, default 0.1 ("whitted").
    pub ambient: f64,
    /// k_d, default 0.6 ("whitted").
    pub diffuse: f64,
    /// "whitted": k_s, the Phong highlight amount, default 0. "pbr": `KHR_materials_specular`'s
    /// strength, default 1.
    pub specular: Option<NumberDesc>,
    /// Phong exponent n, default 40 ("whitted").
    pub shininess: f64,
    /// The exponent of N.L in the diffuse term, default 1 ("whitted"; an addition, POV-Ray's
    /// `brilliance`): above 1 the light falls off faster away from the normal, as on metals.
    pub brilliance: f64,
    /// `"phong"` (default: `(R.V)^n`) or `"blinn"` (`(N.H)^n` with H half way between the
    /// light and the eye, POV-Ray's `specular`) ("whitted"; an addition).
    pub highlight: HighlightDesc,
    /// A solid pattern leaning the shading normal ("whitted"; an addition, POV-Ray's
    /// `normal`), default none.
    pub bump: Option<BumpDesc>,
    /// k_r, default 0 ("whitted").
    pub reflection: f64,
    /// k_t, default 0 ("whitted").
    pub transparency: f64,
    /// The share of k_t the surface colour tints, in [0, 1], default 0 ("whitted"; an
    /// addition, POV-Ray's `filter` against `transmit`).
    pub filter: f64,
    /// Index of refraction of the inside: default 1 ("whitted"), 1.5 ("pbr").
    pub ior: Option<f64>,
    /// Light the surface gives off, default black: radiance from its front face under "path".
    pub emission: ColorDesc,
    /// "whitted" (an addition to the format): layers laid over this material, bottom first,
    /// each a "whitted" material of its own colour, finish and bump (POV-Ray's layered textures
    /// and texture maps); what a layer lets through (its `transparency`, tinted by `filter`)
    /// shows the ones below, as `layering` says. A layer's own `layers`, `ior` and `emission`
    /// are not read. Default none. The path tracer reads the bottom material alone.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub layers: Vec<MaterialDesc>,
    /// "whitted": how `layers` are weighted: `"stacked"` (default: POV-Ray's layered textures,
    /// each layer's ambient, diffuse and highlight weighted by what the layers above let
    /// through, its reflection not weighted) or `"blended"` (its reflection and highlight
    /// weighted as its diffuse is: a blend, POV-Ray's `texture_map`).
    pub layering: LayeringDesc,
    /// How metallic the surface is, in [0, 1], default 0. "whitted" (an addition to the format):
    /// highlights and reflections take the surface colour (`lerp(white, C, metallic)`); "pbr":
    /// glTF's `metallicFactor`.
    pub metallic: NumberDesc,
    /// "pbr": base colour, a colour or a texture, default `[1, 1, 1]`.
    pub base_color: Option<TextureDesc>,
    /// "pbr": perceptual roughness in [0, 1] (alpha = roughness^2), default 0.5.
    pub roughness: Option<NumberDesc>,
    /// "pbr": `KHR_materials_specular`'s colour, default white.
    pub specular_color: Option<ColorDesc>,
    /// "pbr": `KHR_materials_transmission`, in [0, 1], default 0.
    pub transmission: Option<NumberDesc>,
    /// "pbr": `KHR_materials_volume`'s thickness, 0 = thin-walled (default).
    pub thickness: Option<f64>,
    /// "pbr": the colour white light reaches after `attenuation_distance` inside, default white.
    pub attenuation_color: Option<ColorDesc>,
    /// "pbr": the distance of `attenuation_color`, 0 = no attenuation (default).
    pub attenuation_distance: Option<f64>,
    /// "pbr": `KHR_materials_sheen`'s colour, default black (no sheen).
    pub sheen_color: Option<ColorDesc>,
    /// "pbr": `KHR_materials_sheen`'s roughness in [0, 1], default 0.
    pub sheen_roughness: Option<NumberDesc>,
    /// "pbr": `KHR_materials_clearcoat`'s strength in [0, 1], default 0.
    pub clearcoat: Option<NumberDesc>,
    /// "pbr": the clear coat's roughness in [0, 1], default 0.
    pub clearcoat_roughness: Option<NumberDesc>,
    /// "pbr": coverage in [0, 1], default 1; below 1 the surface is partly see-through.
    pub alpha: Option<NumberDesc>,
    /// "pbr": both faces are front faces, default false.
    pub double_sided: Option<bool>,
    /// An addition to the format, for either model: under "path", camera rays see the surface
    /// as what lies behind it (the background, or the visible environment) darkened by the
    /// shadows the other objects cast on it, and, on a transparent background, as those
    /// shadows alone in the alpha channel; every other ray sees the material. Under "whitted"
    /// it is the material. Default false.
    pub shadow_catcher: bool,
    /// "whitted" (an addition, POV-Ray's reflection colour): the mirror ray weighs
    /// `reflection * reflection_color` per channel; default white.
    pub reflection_color: Option<ColorDesc>,
    /// "whitted" (an addition, POV-Ray's `reflection { min max }`): the reflection at normal
    /// incidence, per channel; the reflection then varies from it to `reflection *
    /// reflection_color` at grazing incidence. Default `[0, 0, 0]` once the reflection varies
    /// (any of `reflection_min`, `reflection_falloff`, `reflection_fresnel` given).
    pub reflection_min: Option<ColorDesc>,
    /// "whitted" (an addition, POV-Ray's `falloff`): the variable reflection blends by
    /// `(1 - cos)^reflection_falloff`, > 0, default 1.
    pub reflection_falloff: Option<f64>,
    /// "whitted" (an addition, POV-Ray's `fresnel`): the variable reflection blends by the
    /// Fresnel reflectance with `ior`. Default false.
    pub reflection_fresnel: bool,
    /// "whitted" (an addition, POV-Ray's reflection `exponent` e): the reflected light is raised
    /// to the power 1 / e per channel (as POV-Ray 3.7 renders it), > 0, default 1.
    pub reflection_exponent: Option<f64>,
    /// "whitted" (an addition, POV-Ray's finish `metallic`): the highlight's metallic tint in
    /// [0, 1], default `metallic`.
    pub highlight_metallic: Option<f64>,
    /// "whitted" (an addition, POV-Ray's reflection `metallic`): the reflection's metallic tint
    /// in [0, 1], default `metallic`.
    pub reflection_metallic: Option<f64>,
    /// "whitted" (an addition): the metallic tints weigh `metallic (1 - F)`, F POV-Ray's
    /// empirical Fresnel curve of the angle to the light (highlights) or the eye (reflections).
    /// Default false.
    pub metallic_fresnel: bool,
    /// "whitted" (an addition, POV-Ray's `conserve_energy`): the refracted ray keeps
    /// `1 - reflection` of its light, per channel. Default false.
    pub conserve_energy: bool,
    /// "whitted" (an addition, POV-Ray's `fade_distance`): light inside the solid fades over
    /// this distance (world units), > 0, default 1 once the light fades (any of the `fade_`
    /// keys given).
    pub fade_distance: Option<f64>,
    /// "whitted" (an addition, POV-Ray's `fade_power`): the power of the fade, >= 0, default 2;
    /// 1000 and above: exponential.
    pub fade_power: Option<f64>,
    /// "whitted" (an addition, POV-Ray's `fade_color`): the colour the light fades to, default
    /// black.
    pub fade_color: Option<ColorDesc>,
    /// "whitted" (an addition, POV-Ray's filtered shadows): shadow rays through the surface
    /// are tinted as its refracted ray is (`transparency lerp(1, C, filter)`) and fade inside
    /// it. Default false.
    pub filter_shadows: bool,
    /// "whitted" (an addition, POV-Ray's `no_shadow`): the surface casts no shadow: shadow rays
    /// pass it as if it were not there (the Whitted integrator's). Default false.
    pub no_shadow: bool,
    /// "whitted" (an addition, POV-Ray's `no_reflection`): mirror rays pass the surface as if
    /// it were not there. Default false.
    pub no_reflection: bool,
    /// "whitted" (an addition, POV-Ray's `no_image`): camera rays pass the surface as if it
    /// were not there; mirrors still show it and it still casts shadows. Default false.
    pub no_image: bool,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

fn is_no_number(v: &&NumberDesc) -> bool {
    **v == NumberDesc::Value(0.0)
}

impl Default for MaterialDesc {
    fn default() -> Self {
        MaterialDesc {
            model: MaterialModel::Whitted,
            color: TextureDesc::Color(d_white()),
            ambient: 0.1,
            diffuse: 0.6,
            specular: None,
            shininess: 40.0,
            brilliance: 1.0,
            highlight: HighlightDesc::Phong,
            bump: None,
            reflection: 0.0,
            transparency: 0.0,
            filter: 0.0,
            ior: None,
            emission: d_black(),
            layers: Vec::new(),
            layering: LayeringDesc::Stacked,
            metallic: NumberDesc::Value(0.0),
            base_color: None,
            roughness: None,
            specular_color: None,
            transmission: None,
            thickness: None,
            attenuation_color: None,
            attenuation_distance: None,
            sheen_color: None,
            sheen_roughness: None,
            clearcoat: None,
            clearcoat_roughness: None,
            alpha: None,
            double_sided: None,
            shadow_catcher: false,
            reflection_color: None,
            reflection_min: None,
            reflection_falloff: None,
            reflection_fresnel: false,
            reflection_exponent: None,
            highlight_metallic: None,
            reflection_metallic: None,
            metallic_fresnel: false,
            conserve_energy: false,
            fade_distance: None,
            fade_power: None,
            fade_color: None,
            filter_shadows: false,
            no_shadow: false,
            no_reflection: false,
            no_image: false,
        }
    }
}

impl MaterialDesc {
    /// The keys of "pbr" materials that a "whitted" one may not have, with whether each is set.
    pub fn pbr_keys(&self) -> [(&'static str, bool); 13] {
        [
            ("base_color", self.base_color.is_some()),
            ("roughness", self.roughness.is_some()),
            ("specular_color", self.specular_color.is_some()),
            ("transmission", self.transmission.is_some()),
            ("thickness", self.thickness.is_some()),
            ("attenuation_color", self.attenuation_color.is_some()),
            ("attenuation_distance", self.attenuation_distance.is_some()),
            ("sheen_color", self.sheen_color.is_some()),
            ("sheen_roughness", self.sheen_roughness.is_some()),
            ("clearcoat", self.clearcoat.is_some()),
            ("clearcoat_roughness", self.clearcoat_roughness.is_some()),
            ("alpha", self.alpha.is_some()),
            ("double_sided", self.double_sided.is_some()),
        ]
    }

    /// The keys of "whitted" materials that a "pbr" one may not have, with whether each differs
    /// from its default (a default value given explicitly cannot be told from an absent one).
    pub fn whitted_keys(&self) -> [(&'static str, bool); 28] {
        let d = MaterialDesc::default();
        [
            ("layers", !self.layers.is_empty()),
            ("layering", self.layering != d.layering),
            ("reflection_color", self.reflection_color.is_some()),
            ("reflection_min", self.reflection_min.is_some()),
            ("reflection_falloff", self.reflection_falloff.is_some()),
            ("reflection_fresnel", self.reflection_fresnel),
            ("reflection_exponent", self.reflection_exponent.is_some()),
            ("highlight_metallic", self.highlight_metallic.is_some()),
            ("reflection_metallic", self.reflection_metallic.is_some()),
            ("metallic_fresnel", self.metallic_fresnel),
            ("conserve_energy", self.conserve_energy),
            ("fade_distance", self.fade_distance.is_some()),
            ("fade_power", self.fade_power.is_some()),
            ("fade_color", self.fade_color.is_some()),
            ("filter_shadows", self.filter_shadows),
            ("no_shadow", self.no_shadow),
            ("no_reflection", self.no_reflection),
            ("no_image", self.no_image),
            ("filter", self.filter != d.filter),
            ("bump", self.bump.is_some()),
            ("brilliance", self.brilliance != d.brilliance),
            ("highlight", self.highlight != d.highlight),
            ("color", self.color != d.color),
            ("ambient", self.ambient != d.ambient),
            ("diffuse", self.diffuse != d.diffuse),
            ("shininess", self.shininess != d.shininess),
            ("reflection", self.reflection != d.reflection),
            ("transparency", self.transparency != d.transparency),
        ]
    }
}

/// The keys a "whitted" material writes (absent ones at their defaults).
#[derive(Serialize)]
struct WhittedView<'a> {
    color: &'a TextureDesc,
    ambient: f64,
    diffuse: f64,
    specular: f64,
    shininess: f64,
    #[serde(skip_serializing_if = "is_one")]
    brilliance: f64,
    #[serde(skip_serializing_if = "is_phong")]
    highlight: HighlightDesc,
    #[serde(skip_serializing_if = "Option::is_none")]
    bump: Option<&'a BumpDesc>,
    reflection: f64,
    transparency: f64,
    #[serde(skip_serializing_if = "is_zero")]
    filter: f64,
    ior: f64,
    emission: &'a ColorDesc,
    #[serde(skip_serializing_if = "<[_]>::is_empty")]
    layers: &'a [MaterialDesc],
    #[serde(skip_serializing_if = "is_stacked")]
    layering: LayeringDesc,
    #[serde(skip_serializing_if = "is_no_number")]
    metallic: &'a NumberDesc,
    #[serde(skip_serializing_if = "is_false")]
    shadow_catcher: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    reflection_color: Option<&'a ColorDesc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    reflection_min: Option<&'a ColorDesc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    reflection_falloff: Option<f64>,
    #[serde(skip_serializing_if = "is_false")]
    reflection_fresnel: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    reflection_exponent: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    highlight_metallic: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    reflection_metallic: Option<f64>,
    #[serde(skip_serializing_if = "is_false")]
    metallic_fresnel: bool,
    #[serde(skip_serializing_if = "is_false")]
    conserve_energy: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    fade_distance: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    fade_power: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    fade_color: Option<&'a ColorDesc>,
    #[serde(skip_serializing_if = "is_false")]
    filter_shadows: bool,
    #[serde(skip_serializing_if = "is_false")]
    no_shadow: bool,
    #[serde(skip_serializing_if = "is_false")]
    no_reflection: bool,
    #[serde(skip_serializing_if = "is_false")]
    no_image: bool,
}

fn is_stacked(l: &LayeringDesc) -> bool {
    *l == LayeringDesc::Stacked
}

/// The keys a "pbr" material writes: `model` and the keys it has.
#[derive(Serialize)]
struct PbrView<'a> {
    model: MaterialModel,
    #[serde(skip_serializing_if = "Option::is_none")]
    base_color: Option<&'a TextureDesc>,
    #[serde(skip_serializing_if = "is_no_number")]
    metallic: &'a NumberDesc,
    #[serde(skip_serializing_if = "Option::is_none")]
    roughness: Option<&'a NumberDesc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    ior: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    specular: Option<&'a NumberDesc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    specular_color: Option<&'a ColorDesc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    transmission: Option<&'a NumberDesc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    thickness: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    attenuation_color: Option<&'a ColorDesc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    attenuation_distance: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    sheen_color: Option<&'a ColorDesc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    sheen_roughness: Option<&'a NumberDesc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    clearcoat: Option<&'a NumberDesc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    clearcoat_roughness: Option<&'a NumberDesc>,
    #[serde(skip_serializing_if = "is_black")]
    emission: &'a ColorDesc,
    #[serde(skip_serializing_if = "Option::is_none")]
    alpha: Option<&'a NumberDesc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    double_sided: Option<bool>,
    #[serde(skip_serializing_if = "is_false")]
    shadow_catcher: bool,
}

fn is_phong(h: &HighlightDesc) -> bool {
    *h == HighlightDesc::Phong
}

/// A "whitted" material's `bump`: `{ amount = A, pattern = { type = "pattern", .. } }`. The
/// shading normal leans away from the direction in which the pattern grows, by `0.134 A` (the
/// tangent of the lean) per unit of the pattern's gradient in its own space, as POV-Ray's
/// `normal { pattern A }` leans it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BumpDesc {
    /// How far the normal leans (may be negative: the other way).
    pub amount: f64,
    /// A `type = "pattern"` texture table; its colours are not used.
    pub pattern: crate::values::TextureTableDesc,
}

/// How a "whitted" material's layers are weighted (see `MaterialDesc::layers`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LayeringDesc {
    /// POV-Ray's layered textures.
    #[default]
    Stacked,
    /// A blend: POV-Ray's texture maps.
    Blended,
}

/// A "whitted" material's highlight.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum HighlightDesc {
    /// `(R.V)^n`, R the light's mirror direction.
    #[default]
    Phong,
    /// `(N.H)^n`, H the half vector of the light and the eye.
    Blinn,
}

pub(crate) fn is_false(b: &bool) -> bool {
    !*b
}

fn is_black(c: &&ColorDesc) -> bool {
    c.0 == [0.0; 3]
}

impl Serialize for MaterialDesc {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.model {
            MaterialModel::Whitted => WhittedView {
                color: &self.color,
                ambient: self.ambient,
                diffuse: self.diffuse,
                specular: self.specular.as_ref().map_or(0.0, NumberDesc::value),
                shininess: self.shininess,
                brilliance: self.brilliance,
                highlight: self.highlight,
                bump: self.bump.as_ref(),
                reflection: self.reflection,
                transparency: self.transparency,
                filter: self.filter,
                ior: self.ior.unwrap_or(1.0),
                emission: &self.emission,
                layers: &self.layers,
                layering: self.layering,
                metallic: &self.metallic,
                shadow_catcher: self.shadow_catcher,
                reflection_color: self.reflection_color.as_ref(),
                reflection_min: self.reflection_min.as_ref(),
                reflection_falloff: self.reflection_falloff,
                reflection_fresnel: self.reflection_fresnel,
                reflection_exponent: self.reflection_exponent,
                highlight_metallic: self.highlight_metallic,
                reflection_metallic: self.reflection_metallic,
                metallic_fresnel: self.metallic_fresnel,
                conserve_energy: self.conserve_energy,
                fade_distance: self.fade_distance,
                fade_power: self.fade_power,
                fade_color: self.fade_color.as_ref(),
                filter_shadows: self.filter_shadows,
                no_shadow: self.no_shadow,
                no_reflection: self.no_reflection,
                no_image: self.no_image,
            }
            .serialize(s),
            MaterialModel::Pbr => PbrView {
                model: self.model,
                base_color: self.base_color.as_ref(),
                metallic: &self.metallic,
                roughness: self.roughness.as_ref(),
                ior: self.ior,
                specular: self.specular.as_ref(),
                specular_color: self.specular_color.as_ref(),
                transmission: self.transmission.as_ref(),
                thickness: self.thickness,
                attenuation_color: self.attenuation_color.as_ref(),
                attenuation_distance: self.attenuation_distance,
                sheen_color: self.sheen_color.as_ref(),
                sheen_roughness: self.sheen_roughness.as_ref(),
                clearcoat: self.clearcoat.as_ref(),
                clearcoat_roughness: self.clearcoat_roughness.as_ref(),
                emission: &self.emission,
                alpha: self.alpha.as_ref(),
                double_sided: self.double_sided,
                shadow_catcher: self.shadow_catcher,
            }
            .serialize(s),
        }
    }
}

/// The built-in environments.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EnvironmentType {
    /// Soft boxes over a dim room, no file needed.
    Studio,
}

/// `[environment]`: light from infinitely far away, all around.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EnvironmentDesc {
    /// An equirectangular (latitude-longitude) image: Radiance `.hdr` or OpenEXR `.exr`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// Instead of `file`: a constant colour.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub color: Option<ColorDesc>,
    /// Instead of `file`: a built-in environment (`"studio"`).
    #[serde(rename = "type", skip_serializing_if = "Option::is_none")]
    pub kind: Option<EnvironmentType>,
    /// Instead of `file` (an addition, for POV-Ray's `sky_sphere`): a `type = "pattern"`
    /// texture table evaluated at the point of the unit sphere in each direction.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pattern: Option<crate::values::TextureTableDesc>,
    /// A multiplier, default 1.
    pub intensity: f64,
    /// Degrees about +y, right-hand rule, default 0.
    pub rotate: f64,
    /// Camera rays that escape see it (else they see `render.background`), default true.
    pub visible: bool,
}

impl Default for EnvironmentDesc {
    fn default() -> Self {
        EnvironmentDesc {
            file: None,
            color: None,
            kind: None,
            pattern: None,
            intensity: 1.0,
            rotate: 0.0,
            visible: true,
        }
    }
}

/// `render.background`: a colour, or `"transparent"` (alpha 0 where camera rays escape).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BackgroundDesc {
    /// The colour of rays that hit nothing.
    Color(ColorDesc),
    /// Camera rays that escape give alpha 0 (and black); other rays see black.
    Transparent,
}

impl BackgroundDesc {
    /// The colour of rays that hit nothing (black when transparent).
    pub fn color(&self) -> ColorDesc {
        match self {
            BackgroundDesc::Color(c) => *c,
            BackgroundDesc::Transparent => ColorDesc([0.0; 3]),
        }
    }
}

impl Serialize for BackgroundDesc {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            BackgroundDesc::Color(c) => c.serialize(s),
            BackgroundDesc::Transparent => s.serialize_str("transparent"),
        }
    }
}

impl<'de> Deserialize<'de> for BackgroundDesc {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = BackgroundDesc;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a colour ([r, g, b] or \"#rrggbb\") or \"transparent\"")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<BackgroundDesc, E> {
                if v == "transparent" {
                    return Ok(BackgroundDesc::Transparent);
                }
                ColorDesc::deserialize(serde::de::value::StrDeserializer::<E>::new(v))
                    .map(BackgroundDesc::Color)
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                a: A,
            ) -> Result<BackgroundDesc, A::Error> {
                ColorDesc::deserialize(serde::de::value::SeqAccessDeserializer::new(a))
                    .map(BackgroundDesc::Color)
            }
        }
        d.deserialize_any(V)
    }
}

/// `render.tone_map`: how linear radiance becomes an 8-bit picture.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ToneMapDesc {
    /// Clamp to [0, 1] (default, as before).
    #[default]
    None,
    /// The ACES filmic fit of three.js, its factor 1/0.6 included.
    Aces,
    /// The Khronos PBR Neutral tone mapper.
    Neutral,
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

mod csg;
pub use csg::{CsgChildDesc, CsgDesc, CsgOperationDesc};
mod implicit;
pub use implicit::{BlobComponentDesc, BlobDesc, PolyDesc, SuperellipsoidDesc};
mod sweeps;
pub use sweeps::{LatheDesc, PrismDesc, SorDesc, SplineDesc, SweepDesc};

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
    /// `type = "cylinder"` (an addition to the format, after POV-Ray's `cylinder`): a round
    /// cylinder from `base` to `cap`, closed by two flat ends unless `open`.
    CylinderDesc {
        /// The centre of one end.
        base: Vec3Desc,
        /// The centre of the other end, not equal to `base`.
        cap: Vec3Desc,
        /// The radius, > 0.
        radius: f64,
        /// Whether the two flat ends are left out (a tube), default false.
        #[serde(default)]
        open: bool,
    }
);

object_desc!(
    /// `type = "cone"` (an addition to the format, after POV-Ray's `cone`): a truncated cone
    /// from `base` (radius `base_radius`) to `cap` (radius `cap_radius`); a radius of 0 makes
    /// a point. Closed by flat ends unless `open`.
    ConeDesc {
        /// The centre of the base end.
        base: Vec3Desc,
        /// The radius at the base, >= 0.
        base_radius: f64,
        /// The centre of the cap end, not equal to `base`.
        cap: Vec3Desc,
        /// The radius at the cap end, >= 0; not both radii 0.
        cap_radius: f64,
        /// Whether the flat ends are left out, default false.
        #[serde(default)]
        open: bool,
    }
);

object_desc!(
    /// `type = "torus"` (an addition to the format, after POV-Ray's `torus`): the points
    /// within `minor_radius` of the circle of `major_radius` around `center` across +y (in the
    /// plane y = center.y); the transform places it otherwise.
    TorusDesc {
        /// The centre, default the origin.
        #[serde(default)]
        center: Vec3Desc,
        /// The radius of the circle the tube follows, > `minor_radius`.
        major_radius: f64,
        /// The radius of the tube, > 0 and < `major_radius` (a ring torus).
        minor_radius: f64,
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
        /// An addition to the format, for glTF files: the glTF material (name or `#index`) each
        /// part shows instead of its own, in every variant, keyed by part (the name of the node
        /// that places it, or `#index` in the order `sahne check` lists parts). Default: none.
        #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
        part_materials: BTreeMap<String, String>,
        /// An addition to the format, for glTF files: colours that replace the emissive factor
        /// (linear RGB) of the material each part shows, keyed by part; an emissive texture is
        /// multiplied by the colour. Default: none.
        #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
        part_emission: BTreeMap<String, ColorDesc>,
        /// An addition to the format, for glTF files: parts left out of the scene, by key.
        #[serde(default, skip_serializing_if = "Vec::is_empty")]
        hidden_parts: Vec<String>,
        /// An addition to the format, for glTF files: images that replace textures of the
        /// file's materials: material key -> { slot -> image file }, slots `base_color`,
        /// `emissive`, `metallic_roughness`, `normal`. Default: none.
        #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
        material_textures: BTreeMap<String, BTreeMap<String, String>>,
    }
);

/// A texture slot of a glTF material that `material_textures` can fill.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum TextureSlotName {
    /// `baseColorTexture`: sRGB colour (and alpha).
    BaseColor,
    /// `emissiveTexture`: sRGB colour.
    Emissive,
    /// `metallicRoughnessTexture`: roughness in green, metalness in blue, as stored.
    MetallicRoughness,
    /// `normalTexture`: a tangent-space normal map.
    Normal,
}

impl TextureSlotName {
    /// Every slot.
    pub const ALL: [TextureSlotName; 4] = [
        TextureSlotName::BaseColor,
        TextureSlotName::Emissive,
        TextureSlotName::MetallicRoughness,
        TextureSlotName::Normal,
    ];

    /// The slot the format calls `name`.
    pub fn parse(name: &str) -> Option<TextureSlotName> {
        TextureSlotName::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The format's name of the slot.
    pub fn name(self) -> &'static str {
        match self {
            TextureSlotName::BaseColor => "base_color",
            TextureSlotName::Emissive => "emissive",
            TextureSlotName::MetallicRoughness => "metallic_roughness",
            TextureSlotName::Normal => "normal",
        }
    }
}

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
    /// A cylinder.
    Cylinder(CylinderDesc),
    /// A truncated cone.
    Cone(ConeDesc),
    /// A torus.
    Torus(TorusDesc),
    /// A polynomial surface.
    Poly(Box<PolyDesc>),
    /// A superellipsoid.
    Superellipsoid(SuperellipsoidDesc),
    /// A blob.
    Blob(Box<BlobDesc>),
    /// A surface of revolution.
    Sor(SorDesc),
    /// A lathe.
    Lathe(LatheDesc),
    /// A prism.
    Prism(PrismDesc),
    /// A triangle mesh from a file.
    Mesh(MeshDesc),
    /// Constructive solid geometry (an addition to the format; boxed, as it holds others).
    Csg(Box<CsgDesc>),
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
            ObjectDesc::Cylinder(o) => o,
            ObjectDesc::Cone(o) => o,
            ObjectDesc::Torus(o) => o,
            ObjectDesc::Poly(o) => o.as_ref(),
            ObjectDesc::Superellipsoid(o) => o,
            ObjectDesc::Blob(o) => o.as_ref(),
            ObjectDesc::Sor(o) => o,
            ObjectDesc::Lathe(o) => o,
            ObjectDesc::Prism(o) => o,
            ObjectDesc::Mesh(o) => o,
            ObjectDesc::Csg(o) => o.as_ref(),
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
            ObjectDesc::Cylinder(_) => "cylinder",
            ObjectDesc::Cone(_) => "cone",
            ObjectDesc::Torus(_) => "torus",
            ObjectDesc::Poly(_) => "poly",
            ObjectDesc::Superellipsoid(_) => "superellipsoid",
            ObjectDesc::Blob(_) => "blob",
            ObjectDesc::Sor(_) => "sor",
            ObjectDesc::Lathe(_) => "lathe",
            ObjectDesc::Prism(_) => "prism",
            ObjectDesc::Mesh(_) => "mesh",
            ObjectDesc::Csg(_) => "csg",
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
            /// The light casts no shadows (an addition, POV-Ray's `shadowless`), default
            /// false; the "whitted" integrator honours it.
            #[serde(default, skip_serializing_if = "std::ops::Not::not")]
            pub shadowless: bool,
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
        /// POV-Ray's fading (an addition), default none.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        fade: Option<FadeDesc>,
    }
);

/// A point light's fading: at distance `d` it brings `2 / (1 + (d / distance)^power)` times its
/// light (POV-Ray's `fade_distance` and `fade_power`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FadeDesc {
    /// The distance of full intensity, > 0.
    pub distance: f64,
    /// How fast it fades, >= 0; default 2.
    #[serde(default = "d_two")]
    pub power: f64,
}

fn d_two() -> f64 {
    2.0
}

light_desc!(
    /// `type = "directional"`.
    DirectionalLightDesc {
        /// The way the light travels; not zero.
        direction: Vec3Desc,
        /// A point of the light's plane (an addition, POV-Ray's `parallel` light), default
        /// none: the light starts on the plane through it across `direction`, so that what is
        /// behind that plane casts no shadow, and `fade` counts the distance from it.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        position: Option<Vec3Desc>,
        /// POV-Ray's fading from the light's plane (an addition; needs `position`), default
        /// none.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        fade: Option<FadeDesc>,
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
        /// POV-Ray's `tightness` (an addition), >= 0, default 0: the light is further
        /// multiplied by `cos^tightness` of the angle from the axis.
        #[serde(default, skip_serializing_if = "is_zero")]
        tightness: f64,
        /// POV-Ray's fading from the apex (an addition), default none.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        fade: Option<FadeDesc>,
    }
);

fn is_true(v: &bool) -> bool {
    *v
}

fn d_true() -> bool {
    true
}

light_desc!(
    /// `type = "cylinder"` (an addition, POV-Ray's `cylinder` light): a parallel beam from
    /// `position` towards `look_at`, limited to a cylinder around that axis. It lights only
    /// what is in front of the plane through `position` across the axis.
    CylinderLightDesc {
        /// A point of the axis, on the light's plane.
        position: Vec3Desc,
        /// Where it points; not `position`.
        look_at: Vec3Desc,
        /// Full light within this distance of the axis (world units), >= 0.
        radius: f64,
        /// No light beyond this distance of the axis, >= `radius` and > 0; default `radius`
        /// (a hard edge). Between, a smooth step.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        falloff_radius: Option<f64>,
        /// POV-Ray's `tightness`, >= 0, default 0: the light is further multiplied by
        /// `(1 - r / falloff_radius)^tightness` at distance `r` from the axis.
        #[serde(default, skip_serializing_if = "is_zero")]
        tightness: f64,
        /// POV-Ray's fading from the light's plane, default none.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        fade: Option<FadeDesc>,
    }
);

/// How an area light is sampled and shaded.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AreaModelDesc {
    /// Sahne's (default): `nu x nv` points, one in each cell, each lighting the point by
    /// itself (its own direction, and the cone and fading seen from it).
    #[default]
    Sahne,
    /// POV-Ray's: shaded as a point light at the centre; only the shadow comes from the
    /// `nu x nv` points, which lie on the lattice through the edges, weighted by the
    /// trapezoid rule (see docs/scene-format.md).
    Povray,
}

/// The spotlight cone of an area light (POV-Ray's area spotlight), judged from its centre.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AreaSpotDesc {
    /// Where it points; not the light's position.
    pub look_at: Vec3Desc,
    /// Half-angle of the full cone, degrees.
    pub angle: f64,
    /// Half-angle where the edge starts to fade, degrees; default `angle`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub falloff_angle: Option<f64>,
    /// As a spot light's, >= 0, default 0.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub tightness: f64,
}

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
        /// `"sahne"` (default) or `"povray"` (an addition, POV-Ray's area light).
        #[serde(default, skip_serializing_if = "is_sahne")]
        model: AreaModelDesc,
        /// The points mapped onto the ellipse inscribed in the parallelogram (POV-Ray's
        /// `circular`), default false.
        #[serde(default, skip_serializing_if = "std::ops::Not::not")]
        circular: bool,
        /// The area turned to face each shaded point (POV-Ray's `orient`), default false.
        #[serde(default, skip_serializing_if = "std::ops::Not::not")]
        orient: bool,
        /// The points moved at random (POV-Ray's `jitter`), default true; without, Sahne's
        /// are the centres of their cells and POV-Ray's its lattice points.
        #[serde(default = "d_true", skip_serializing_if = "is_true")]
        jitter: bool,
        /// A spotlight's cone (POV-Ray's area spotlight), default none: seen from the centre
        /// (`"povray"`) or from each point (`"sahne"`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        spot: Option<AreaSpotDesc>,
        /// POV-Ray's fading, default none: from the centre (`"povray"`) or from each point
        /// (`"sahne"`).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        fade: Option<FadeDesc>,
        /// POV-Ray's `adaptive` level (`"povray"` only), default none: the shadow sampled by
        /// blocks of the lattice from its corners, split while coarser than this level or
        /// while their corners disagree; without, every lattice point.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        adaptive: Option<u32>,
    }
);

fn is_sahne(m: &AreaModelDesc) -> bool {
    *m == AreaModelDesc::Sahne
}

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
    /// A cylinder light.
    Cylinder(CylinderLightDesc),
}

impl LightDesc {
    /// `color` and `intensity`.
    pub fn color_intensity(&self) -> (&ColorDesc, f64) {
        match self {
            LightDesc::Point(l) => (&l.color, l.intensity),
            LightDesc::Directional(l) => (&l.color, l.intensity),
            LightDesc::Spot(l) => (&l.color, l.intensity),
            LightDesc::Area(l) => (&l.color, l.intensity),
            LightDesc::Cylinder(l) => (&l.color, l.intensity),
        }
    }

    /// Whether the light casts no shadows.
    pub fn shadowless(&self) -> bool {
        match self {
            LightDesc::Point(l) => l.shadowless,
            LightDesc::Directional(l) => l.shadowless,
            LightDesc::Spot(l) => l.shadowless,
            LightDesc::Area(l) => l.shadowless,
            LightDesc::Cylinder(l) => l.shadowless,
        }
    }

    /// The optional name.
    pub fn name(&self) -> Option<&str> {
        match self {
            LightDesc::Point(l) => l.name.as_deref(),
            LightDesc::Directional(l) => l.name.as_deref(),
            LightDesc::Spot(l) => l.name.as_deref(),
            LightDesc::Area(l) => l.name.as_deref(),
            LightDesc::Cylinder(l) => l.name.as_deref(),
        }
    }
}

crate::tagged::tagged_enum!(ObjectDesc, ObjectKind, "object", {
    Sphere => sphere(SphereDesc),
    Disc => disc(DiscDesc),
    Plane => plane(PlaneDesc),
    Triangle => triangle(Box<TriangleDesc>),
    Box => r#box(BoxDesc),
    Cylinder => cylinder(CylinderDesc),
    Cone => cone(ConeDesc),
    Torus => torus(TorusDesc),
    Poly => poly(Box<PolyDesc>),
    Superellipsoid => superellipsoid(SuperellipsoidDesc),
    Blob => blob(Box<BlobDesc>),
    Sor => sor(SorDesc),
    Lathe => lathe(LatheDesc),
    Prism => prism(PrismDesc),
    Mesh => mesh(MeshDesc),
    Csg => csg(Box<CsgDesc>),
});

crate::tagged::tagged_enum!(LightDesc, LightKind, "light", {
    Point => point(PointLightDesc),
    Directional => directional(DirectionalLightDesc),
    Spot => spot(SpotLightDesc),
    Area => area(AreaLightDesc),
    Cylinder => cylinder(CylinderLightDesc),
});

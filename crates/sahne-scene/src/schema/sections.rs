//! The sections of the schema: each key's editor kind stated, its default taken from the
//! description types (or, for tables with required keys, from what serde fills in).

use serde::Serialize;
use serde_json::{json, Value};

use sahne_core::material::PbrMaterial;
use sahne_core::math::{Rgb, Vec3 as Point};

use super::probe::{section_of, words_of, words_of_tagged};
use super::{EditorKind, KeySchema, Section};
use crate::desc::{
    AreaLightDesc, AreaModelDesc, BlobDesc, BoxDesc, CameraDesc, ConeDesc, CsgDesc,
    CsgOperationDesc, CylinderDesc, CylinderLightDesc, DirectionalLightDesc, DiscDesc,
    EnvironmentDesc, FalloffDesc, IntegratorDesc, LatheDesc, LightKind, MaterialDesc,
    MaterialModel, MeshDesc, ObjectKind, PlaneDesc, PointLightDesc, PolyDesc, PrismDesc,
    RenderDesc, SorDesc, SphereDesc, SplineDesc, SpotLightDesc, SuperellipsoidDesc, SweepDesc,
    ToneMapDesc, TorusDesc, TriangleDesc,
};
use crate::values::{Channel, ImageKind, NumberTextureDesc, TextureTableDesc};

fn key(key: &'static str, kind: EditorKind, default: impl Serialize) -> KeySchema {
    let default = serde_json::to_value(default).unwrap_or(Value::Null);
    KeySchema { key, kind, default, required: false, image: false }
}

/// A key whose value may also be an image channel.
fn number(key: &'static str, kind: EditorKind, default: impl Serialize) -> KeySchema {
    KeySchema { image: true, ..self::key(key, kind, default) }
}

fn rgb(c: Rgb) -> [f64; 3] {
    c.to_array().map(f64::from)
}

fn v3(v: Point) -> [f64; 3] {
    v.to_array().map(f64::from)
}

pub(crate) fn render() -> Section {
    use EditorKind::*;
    let d = RenderDesc::default();
    vec![
        key("width", Int, d.width),
        key("height", Int, d.height),
        key("samples", Int, d.samples),
        key("max_depth", Int, d.max_depth),
        key("background", Color, d.background),
        key("ambient", Color, d.ambient),
        key("integrator", Words(words_of::<IntegratorDesc>()), d.integrator),
        key("seed", Int, d.seed),
        key("exposure", Num, d.exposure),
        key("tone_map", Words(words_of::<ToneMapDesc>()), d.tone_map),
        key("fog", Table, d.fog),
        key("assumed_gamma", Pos, d.assumed_gamma),
        key("adc_bailout", Num, d.adc_bailout),
    ]
}

pub(crate) fn camera() -> Section {
    use EditorKind::*;
    let d = CameraDesc::default();
    vec![
        key("position", Vec3, d.position),
        key("look_at", Vec3, d.look_at),
        key("up", Dir, d.up),
        key("fov", Num, d.fov),
        key("aperture", Num, d.aperture),
        // absent: the distance from position to look_at
        key("focus_distance", Pos, d.focus_distance),
        // absent: a perspective camera
        key("view_height", Pos, d.view_height),
        // absent: a perspective (or orthographic) camera
        key("projection", Table, d.projection),
    ]
}

pub(crate) fn environment() -> Section {
    use EditorKind::*;
    let d = EnvironmentDesc::default();
    vec![
        // the four sources, one of which is given: none has a default
        key("file", Text, d.file),
        key("color", Color, d.color),
        key("type", Words(words_of::<crate::desc::EnvironmentType>()), d.kind),
        key("pattern", Table, d.pattern),
        key("intensity", Num, d.intensity),
        key("rotate", Num, d.rotate),
        key("visible", Bool, d.visible),
    ]
}

fn model_key() -> KeySchema {
    key("model", EditorKind::Words(words_of::<MaterialModel>()), None::<()>)
}

fn whitted_material() -> Section {
    use EditorKind::*;
    let d = MaterialDesc::default();
    // what a "whitted" material writes for the absent keys (`ior`, `specular` included)
    let w = serde_json::to_value(&d).unwrap_or(Value::Null);
    let written = |k: &str| w.get(k).cloned().unwrap_or(Value::Null);
    let mut model = model_key();
    model.default = serde_json::to_value(d.model).unwrap_or(Value::Null);
    vec![
        model,
        key("color", Texture, written("color")),
        key("ambient", Unit, d.ambient),
        key("diffuse", Unit, d.diffuse),
        key("specular", Unit, written("specular")),
        key("shininess", Num, d.shininess),
        key("brilliance", Pos, d.brilliance),
        key("highlight", Words(words_of::<crate::desc::HighlightDesc>()), d.highlight),
        key("bump", Table, d.bump),
        key("reflection", Unit, d.reflection),
        key("transparency", Unit, d.transparency),
        key("filter", Unit, d.filter),
        key("ior", Pos, written("ior")),
        key("emission", Color, d.emission),
        key("layers", Table, &d.layers),
        key("layering", Words(words_of::<crate::desc::LayeringDesc>()), d.layering),
        key("metallic", Unit, d.metallic.value()),
        key("shadow_catcher", Bool, d.shadow_catcher),
        // POV-Ray's terms; those that turn a term on when given have no default to write
        key("reflection_color", Color, [1.0, 1.0, 1.0]),
        key("reflection_min", Color, None::<()>),
        key("reflection_falloff", Pos, None::<()>),
        key("reflection_fresnel", Bool, d.reflection_fresnel),
        key("reflection_exponent", Pos, 1.0),
        key("highlight_metallic", Unit, None::<()>),
        key("reflection_metallic", Unit, None::<()>),
        key("metallic_fresnel", Bool, d.metallic_fresnel),
        key("conserve_energy", Bool, d.conserve_energy),
        key("fade_distance", Pos, None::<()>),
        key("fade_power", Pos, None::<()>),
        key("fade_color", Color, None::<()>),
        key("filter_shadows", Bool, d.filter_shadows),
        key("no_shadow", Bool, d.no_shadow),
        key("no_reflection", Bool, d.no_reflection),
        key("no_image", Bool, d.no_image),
    ]
}

fn pbr_material() -> Section {
    use EditorKind::*;
    let d = MaterialDesc::default();
    let p = PbrMaterial::default();
    let mut model = model_key();
    model.default = json!(MaterialModel::Pbr);
    vec![
        model,
        key("base_color", Texture, rgb(p.base_color_factor)),
        number("metallic", Unit, p.metallic),
        number("roughness", Unit, p.roughness),
        key("ior", Pos, p.ior),
        number("specular", Unit, p.specular),
        key("specular_color", Color, rgb(p.specular_color)),
        number("transmission", Unit, p.transmission),
        key("thickness", Num, p.thickness),
        key("attenuation_color", Color, rgb(p.attenuation_color)),
        // absent (or 0): no attenuation, an infinite distance
        key(
            "attenuation_distance",
            Pos,
            p.attenuation_distance.is_finite().then_some(p.attenuation_distance),
        ),
        key("sheen_color", Color, rgb(p.sheen_color)),
        number("sheen_roughness", Unit, p.sheen_roughness),
        number("clearcoat", Unit, p.clearcoat),
        number("clearcoat_roughness", Unit, p.clearcoat_roughness),
        key("emission", Color, rgb(p.emission)),
        number("alpha", Unit, p.alpha),
        key("double_sided", Bool, p.double_sided),
        key("shadow_catcher", Bool, d.shadow_catcher),
    ]
}

/// The sections of the material models, in the parser's order of `model` words.
pub(crate) fn materials() -> Vec<(String, Section)> {
    words_of::<MaterialModel>()
        .into_iter()
        .map(|m| {
            let keys = match m.as_str() {
                "whitted" => whitted_material(),
                "pbr" => pbr_material(),
                _ => Vec::new(),
            };
            (m, keys)
        })
        .collect()
}

pub(crate) fn object_common() -> Section {
    use EditorKind::*;
    // absent: no name, the default white material, no transform
    vec![
        key("name", Text, None::<()>),
        key("material", Material, None::<()>),
        key("transform", Transform, None::<()>),
    ]
}

pub(crate) fn objects() -> Vec<(String, Section)> {
    use EditorKind::*;
    words_of::<ObjectKind>()
        .into_iter()
        .map(|t| {
            let keys = match t.as_str() {
                "sphere" => section_of::<SphereDesc>(None, &[("center", Vec3), ("radius", Pos)]),
                "disc" => section_of::<DiscDesc>(
                    None,
                    &[("center", Vec3), ("normal", Dir), ("radius", Pos), ("inner_radius", Num)],
                ),
                "plane" => section_of::<PlaneDesc>(None, &[("point", Vec3), ("normal", Dir)]),
                "box" => section_of::<BoxDesc>(None, &[("min", Vec3), ("max", Vec3)]),
                "cylinder" => section_of::<CylinderDesc>(
                    None,
                    &[("base", Vec3), ("cap", Vec3), ("radius", Pos), ("open", Bool)],
                ),
                "cone" => section_of::<ConeDesc>(
                    None,
                    &[
                        ("base", Vec3),
                        ("base_radius", Num),
                        ("cap", Vec3),
                        ("cap_radius", Num),
                        ("open", Bool),
                    ],
                ),
                "torus" => section_of::<TorusDesc>(
                    None,
                    &[("center", Vec3), ("major_radius", Pos), ("minor_radius", Pos)],
                ),
                "poly" => section_of::<PolyDesc>(None, &[("order", Int), ("coefficients", Table)]),
                "superellipsoid" => section_of::<SuperellipsoidDesc>(None, &[("exponents", Table)]),
                "blob" => {
                    section_of::<BlobDesc>(None, &[("threshold", Pos), ("components", Table)])
                }
                "sor" => section_of::<SorDesc>(None, &[("points", Vec2List), ("open", Bool)]),
                "lathe" => section_of::<LatheDesc>(
                    None,
                    &[("spline", Words(words_of::<SplineDesc>())), ("points", Vec2List)],
                ),
                "prism" => section_of::<PrismDesc>(
                    None,
                    &[
                        ("spline", Words(words_of::<SplineDesc>())),
                        ("sweep", Words(words_of::<SweepDesc>())),
                        ("bottom", Num),
                        ("top", Num),
                        ("points", Vec2List),
                        ("open", Bool),
                    ],
                ),
                // the children are objects: edited as JSON text
                "csg" => section_of::<CsgDesc>(
                    None,
                    &[
                        ("operation", Words(words_of::<CsgOperationDesc>())),
                        ("children", Table),
                        ("inverse", Bool),
                    ],
                ),
                "triangle" => section_of::<TriangleDesc>(
                    None,
                    &[("vertices", Vec3List), ("normals", Vec3List), ("uvs", Vec2List)],
                ),
                "mesh" => section_of::<MeshDesc>(
                    None,
                    &[
                        ("file", Text),
                        ("variant", Text),
                        ("material_colors", Colors),
                        ("part_materials", Table),
                        ("part_emission", Colors),
                        ("hidden_parts", Names),
                        ("material_textures", Table),
                    ],
                ),
                // a type the parser knows and the schema not: the test names it
                _ => Vec::new(),
            };
            (t, keys)
        })
        .collect()
}

pub(crate) fn light_common() -> Section {
    use EditorKind::*;
    // the light types share these; a point light's serde defaults are theirs
    let mut keys: Section = section_of::<PointLightDesc>(
        None,
        &[
            ("name", Text),
            ("color", Color),
            ("intensity", Num),
            ("shadowless", Bool),
            ("position", Vec3),
        ],
    );
    keys.retain(|k| k.key != "position");
    keys
}

pub(crate) fn lights() -> Vec<(String, Section)> {
    use EditorKind::*;
    words_of::<LightKind>()
        .into_iter()
        .map(|t| {
            let keys = match t.as_str() {
                "point" => section_of::<PointLightDesc>(
                    None,
                    &[
                        ("position", Vec3),
                        ("falloff", Words(words_of::<FalloffDesc>())),
                        ("fade", Table),
                    ],
                ),
                "directional" => section_of::<DirectionalLightDesc>(
                    None,
                    &[("direction", Dir), ("position", Vec3), ("fade", Table)],
                ),
                "spot" => section_of::<SpotLightDesc>(
                    None,
                    &[
                        ("position", Vec3),
                        ("look_at", Vec3),
                        ("angle", Num),
                        ("falloff_angle", Num),
                        ("tightness", Num),
                        ("fade", Table),
                    ],
                ),
                "cylinder" => section_of::<CylinderLightDesc>(
                    None,
                    &[
                        ("position", Vec3),
                        ("look_at", Vec3),
                        ("radius", Num),
                        ("falloff_radius", Num),
                        ("tightness", Num),
                        ("fade", Table),
                    ],
                ),
                "area" => {
                    let mut keys = section_of::<AreaLightDesc>(
                        None,
                        &[
                            ("position", Vec3),
                            ("u", Vec3),
                            ("v", Vec3),
                            ("samples", Int2),
                            ("model", Words(words_of::<AreaModelDesc>())),
                            ("circular", Bool),
                            ("orient", Bool),
                            ("jitter", Bool),
                            ("spot", Table),
                            ("fade", Table),
                            ("adaptive", Int),
                        ],
                    );
                    // left out of the written scene at their defaults, which are these
                    for k in keys.iter_mut() {
                        match k.key {
                            "model" => k.default = json!(AreaModelDesc::default()),
                            "jitter" => k.default = json!(true),
                            _ => {}
                        }
                    }
                    keys
                }
                _ => Vec::new(),
            };
            (t, keys)
        })
        .collect()
}

pub(crate) fn transform() -> Section {
    use EditorKind::*;
    // absent: the identity (no translation, no rotation, scale 1)
    vec![
        key("translate", Vec3, v3(Point::ZERO)),
        key("rotate", Vec3, v3(Point::ZERO)),
        key("scale", Scale, f64::from(Point::ONE.x)),
    ]
}

pub(crate) fn textures() -> Vec<(String, Section)> {
    use EditorKind::*;
    words_of_tagged::<TextureTableDesc>()
        .into_iter()
        .map(|t| {
            let keys = match t.as_str() {
                "checker" => section_of::<TextureTableDesc>(
                    Some("checker"),
                    &[("even", Color), ("odd", Color), ("scale", Pos)],
                ),
                "pattern" => section_of::<TextureTableDesc>(
                    Some("pattern"),
                    &[
                        ("pattern", Words(words_of::<crate::values::PatternName>())),
                        ("vector", Vec3),
                        ("arms", Num),
                        ("map", Table),
                        ("colors", Table),
                        ("texture_map", Table),
                        ("textures", Table),
                        ("see_through", Table),
                        ("wave", Words(words_of::<crate::values::WaveName>())),
                        ("exponent", Pos),
                        ("frequency", Num),
                        ("phase", Num),
                        ("matrix", Table),
                        ("brick_size", Vec3),
                        ("mortar", Pos),
                        ("turbulence", Vec3),
                        ("octaves", Int),
                        ("omega", Num),
                        ("lambda", Num),
                    ],
                ),
                "image" => section_of::<TextureTableDesc>(
                    Some("image"),
                    &[("file", Text), ("scale", Int2)],
                ),
                _ => Vec::new(),
            };
            (t, keys)
        })
        .collect()
}

pub(crate) fn number_texture() -> Section {
    use EditorKind::*;
    section_of::<NumberTextureDesc>(
        None,
        &[
            ("type", Words(words_of::<ImageKind>())),
            ("file", Text),
            ("channel", Words(words_of::<Channel>())),
            ("scale", Int2),
            ("factor", Unit),
        ],
    )
}

//! From a validated description to a renderable [`Scene`]: materials resolved, assets loaded
//! through an [`AssetResolver`] and decoded, transforms applied, lights and camera made.

use std::collections::{BTreeMap, HashMap};
use std::sync::Arc;

use sahne_core::film::tone::{Display, ToneMap};
use sahne_core::film::Image;
use sahne_core::integrator::{IntegratorKind, PathTracer, Whitted};
use sahne_core::light::environment::Environment;
use sahne_core::material::{Material, PbrMaterial, TextureChannel, WhittedMaterial};
use sahne_core::math::{Affine2, Rgb, Transform, Vec2, Vec3};
use sahne_core::primitive::Primitive;
use sahne_core::render::RenderSettings;
use sahne_core::scene::{ObjectInfo, Scene, SceneParts};
use sahne_core::shape::{
    AaBox, Blob, BlobComponent, Cone, Csg, CsgLeaf, CsgOp, CsgTree, Disc, Mesh, Plane, PolySurface,
    Shape, Sphere, Superellipsoid, Torus, Transformed, Triangle,
};
use sahne_core::texture::{Texture, TextureData, TextureSlot, UvMap};
use sahne_io::gltf::import_gltf_limited;
use sahne_io::gltf::Model;
use sahne_io::{
    decode_environment, decode_texture_with_limits, decode_texture_with_stats_and_limits,
    parse_obj_with_limits, AssetResolver, IoError, Limits,
};

use crate::desc::*;
use crate::error::{KeyPath, SceneError};
use crate::model::{
    material_colors, material_indices, part_indices, place_model, Look, PartChoice, PartLooks, Sink,
};
use crate::values::{ColorDesc, MaterialRef, NumberDesc, TextureDesc, TextureTableDesc};

/// Default side of a render tile, in pixels.
pub const TILE_SIZE: u32 = 16;

/// The most pixels an environment image may have (decoded before rendering; a file claiming
/// more is refused before its pixels are read).
pub const MAX_ENVIRONMENT_PIXELS: u64 = 1 << 25;

/// A scene ready to render, with the settings and integrator its file asks for.
#[derive(Debug)]
pub struct Built {
    /// The scene.
    pub scene: Scene,
    /// Resolution, samples, seed.
    pub settings: RenderSettings,
    /// The integrator (`render.integrator`) with its depth limit.
    pub integrator: IntegratorKind,
    /// Exposure and tone mapping of 8-bit output.
    pub display: Display,
    /// `render.background = "transparent"`: camera rays that escape give alpha 0.
    pub transparent: bool,
}

fn v3(a: &[f64; 3]) -> Vec3 {
    Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32)
}

fn rgb(c: &ColorDesc) -> Rgb {
    Rgb::new(c.0[0] as f32, c.0[1] as f32, c.0[2] as f32)
}

/// What the file's objects become, as they are built.
struct Out {
    materials: Vec<Material>,
    prims: Vec<Primitive>,
    meshes: Vec<Mesh>,
    objects: Vec<ObjectInfo>,
    /// The indices of the materials that are shadow catchers.
    catchers: Vec<u32>,
}

/// The core's cone of a `cylinder` or `cone` object; `None` for other objects, and for a cone
/// the core refuses (validation reports those, with this same test).
pub(crate) fn cone_of(o: &ObjectDesc) -> Option<Cone> {
    match o {
        ObjectDesc::Cylinder(c) => Cone::cylinder(v3(&c.base), v3(&c.cap), c.radius as f32, c.open),
        ObjectDesc::Cone(c) => {
            Cone::new(v3(&c.base), c.base_radius as f32, v3(&c.cap), c.cap_radius as f32, c.open)
        }
        _ => None,
    }
}

/// The core's torus of a `torus` object; `None` for other objects, and for radii that are not
/// those of a ring torus in f32 (validation reports those, with this same test).
pub(crate) fn torus_of(o: &ObjectDesc) -> Option<Torus> {
    let ObjectDesc::Torus(t) = o else { return None };
    let (major, minor) = (t.major_radius as f32, t.minor_radius as f32);
    (minor > 0.0 && minor < major && major.is_finite()).then(|| Torus {
        center: v3(&t.center),
        major_radius: major,
        minor_radius: minor,
    })
}

/// The core's shape of a `poly`, `superellipsoid` or `blob` object; `None` for other objects,
/// and for values that make none (validation reports those, with this same test).
pub(crate) fn implicit_of(o: &ObjectDesc) -> Option<Shape> {
    Some(match o {
        ObjectDesc::Poly(p) => Shape::Poly(Box::new(PolySurface::new(p.order, &p.coefficients)?)),
        ObjectDesc::Superellipsoid(s) => {
            let [e, n] = s.exponents;
            Shape::Superellipsoid(Superellipsoid::new(e as f32, n as f32)?)
        }
        ObjectDesc::Blob(b) => {
            let mut comps = Vec::with_capacity(b.components.len());
            for c in &b.components {
                let (radius, strength) = (c.radius as f32, c.strength as f32);
                comps.push(match (&c.center, &c.base, &c.cap) {
                    (Some(center), None, None) => {
                        BlobComponent::Sphere { center: v3(center), radius, strength }
                    }
                    (None, Some(base), Some(cap)) => {
                        BlobComponent::Cylinder { base: v3(base), cap: v3(cap), radius, strength }
                    }
                    _ => return None,
                });
            }
            Shape::Blob(Box::new(Blob::new(b.threshold as f32, comps)?))
        }
        _ => return None,
    })
}

/// The shape of a sphere, disc, plane, box, cylinder, cone, torus, sor, lathe, prism, poly,
/// superellipsoid or blob, before its transform;
/// `None` for other objects.
fn simple_shape(o: &ObjectDesc) -> Option<Shape> {
    Some(match o {
        ObjectDesc::Sphere(s) => {
            Shape::Sphere(Sphere { center: v3(&s.center), radius: s.radius as f32 })
        }
        ObjectDesc::Disc(d) => Shape::Disc(Disc {
            center: v3(&d.center),
            normal: v3(&d.normal).normalize(),
            radius: d.radius as f32,
            inner_radius: d.inner_radius as f32,
        }),
        ObjectDesc::Plane(p) => {
            Shape::Plane(Plane { point: v3(&p.point), normal: v3(&p.normal).normalize() })
        }
        ObjectDesc::Box(bx) => Shape::AaBox(AaBox { min: v3(&bx.min), max: v3(&bx.max) }),
        ObjectDesc::Cylinder(_) | ObjectDesc::Cone(_) => Shape::Cone(cone_of(o)?),
        ObjectDesc::Torus(_) => Shape::Torus(torus_of(o)?),
        ObjectDesc::Poly(_) | ObjectDesc::Superellipsoid(_) | ObjectDesc::Blob(_) => {
            implicit_of(o)?
        }
        ObjectDesc::Sor(_) | ObjectDesc::Lathe(_) | ObjectDesc::Prism(_) => {
            crate::sweeps::sweep_shape(o)?.ok()?
        }
        ObjectDesc::Triangle(_) | ObjectDesc::Mesh(_) | ObjectDesc::Csg(_) => return None,
    })
}

/// The primitive that object `i` of the file makes when it is a simple shape
/// ([`simple_shape`]) with a named material or none: exactly what [`Builder::object`] makes of
/// it, without a builder, so that such objects can be made in parallel. `None` for any other
/// object (an inline material, a triangle, a mesh).
fn simple_primitive(o: &ObjectDesc, i: usize, named: &BTreeMap<&str, u32>) -> Option<Primitive> {
    if !is_simple(o) {
        return None;
    }
    let common = o.common();
    let material = match common.material() {
        Some(MaterialRef::Named(n)) => named.get(n.as_str()).copied().unwrap_or(0),
        _ => 0,
    };
    let shape = place(simple_shape(o)?, &transform_of(common.transform()));
    Some(Primitive { shape, material, object: i as u32 })
}

/// Whether [`simple_primitive`] makes the object's primitive.
fn is_simple(o: &ObjectDesc) -> bool {
    !matches!(o, ObjectDesc::Triangle(_) | ObjectDesc::Mesh(_) | ObjectDesc::Csg(_))
        && !matches!(o.common().material(), Some(MaterialRef::Inline(_)))
}

/// What the summaries and picking know of an object that makes `triangles` triangles.
fn object_info(o: &ObjectDesc, triangles: usize) -> ObjectInfo {
    ObjectInfo { name: o.common().name().map(str::to_string), kind: o.kind(), triangles }
}

struct Builder<'a> {
    assets: &'a dyn AssetResolver,
    file: &'a str,
    limits: Limits,
    images: HashMap<String, Arc<Image>>,
    /// Images read as data (their channels as stored), for numbers given as textures.
    data_images: HashMap<String, Arc<TextureData>>,
    models: Models,
    problems: Vec<(KeyPath, String)>,
}

/// Image `file` decoded by `decode`, once per file: from `cache`, or read from `assets` and kept
/// there. A decoding error names the file.
fn cached<T>(
    assets: &dyn AssetResolver,
    cache: &mut HashMap<String, Arc<T>>,
    file: &str,
    decode: impl Fn(&[u8]) -> Result<T, IoError>,
) -> Result<Arc<T>, IoError> {
    if let Some(d) = cache.get(file) {
        return Ok(d.clone());
    }
    let bytes = assets.load(file)?;
    let d = Arc::new(decode(&bytes).map_err(|e| IoError::Image(format!("`{file}`: {e}")))?);
    cache.insert(file.to_string(), d.clone());
    Ok(d)
}

/// The message for a variant the model does not have.
fn unknown_variant(v: &str, model: &Model) -> String {
    if model.variants.is_empty() {
        return format!("`{v}`: the file has no material variants");
    }
    let names: Vec<String> = model.variants.iter().map(|n| format!("`{n}`")).collect();
    format!("the file has no variant `{v}`; its variants are {}", names.join(", "))
}

impl Builder<'_> {
    /// Adds object `i` of the file to `out`, or its problems to `self.problems`.
    fn object(&mut self, i: usize, o: &ObjectDesc, named: &BTreeMap<&str, u32>, out: &mut Out) {
        let root = KeyPath::root();
        let path = || root.key("objects").index(i);
        let common = o.common();
        let material = self.material_index(common.material(), 0, &path(), named, out);
        let t = transform_of(common.transform());
        let object = i as u32;
        let mut push =
            |shape: Shape| out.prims.push(Primitive { shape: place(shape, &t), material, object });
        let mut triangles = 0;
        match o {
            ObjectDesc::Sphere(_)
            | ObjectDesc::Disc(_)
            | ObjectDesc::Plane(_)
            | ObjectDesc::Box(_)
            | ObjectDesc::Cylinder(_)
            | ObjectDesc::Cone(_)
            | ObjectDesc::Torus(_)
            | ObjectDesc::Poly(_)
            | ObjectDesc::Superellipsoid(_)
            | ObjectDesc::Blob(_)
            | ObjectDesc::Sor(_)
            | ObjectDesc::Lathe(_)
            | ObjectDesc::Prism(_) => {
                push(simple_shape(o).unwrap_or_else(|| unreachable!("a simple shape")))
            }
            ObjectDesc::Csg(c) => {
                let tree = self.csg_tree(c, (false, false), material, &t, &path(), named, out);
                match Csg::new(tree) {
                    Ok(csg) => {
                        // the leaves are placed already: the tree is not wrapped in a transform
                        out.prims.push(Primitive {
                            shape: Shape::Csg(Box::new(csg)),
                            material,
                            object,
                        })
                    }
                    Err(e) => self.problems.push((path(), e.to_string())),
                }
            }
            ObjectDesc::Triangle(tr) => {
                let mesh = Mesh {
                    normals: tr.normals.map_or(Vec::new(), |n| {
                        n.iter().map(|n| t.normal(v3(n)).normalize()).collect()
                    }),
                    uvs: tr.uvs.map_or(Vec::new(), |u| {
                        u.iter().map(|u| Vec2::new(u[0] as f32, u[1] as f32)).collect()
                    }),
                    indices: vec![[0, 1, 2]],
                    colors: Vec::new(),
                    tangents: Vec::new(),
                };
                let p = tr.vertices.map(|v| t.point(v3(&v)));
                out.prims.push(Primitive {
                    shape: Shape::Triangle(Triangle { p, mesh: out.meshes.len() as u32, index: 0 }),
                    material,
                    object,
                });
                out.meshes.push(mesh);
                triangles = 1;
            }
            ObjectDesc::Mesh(m) if sahne_io::gltf::is_gltf_path(&m.file) => {
                let Some(model) = self.model(&m.file, &path().key("file")) else {
                    out.objects.push(object_info(o, 0));
                    return;
                };
                let variant = match &m.variant {
                    None => None,
                    Some(v) => match model.variant_index(v) {
                        Some(i) => Some(i),
                        None => {
                            self.problems.push((path().key("variant"), unknown_variant(v, &model)));
                            None
                        }
                    },
                };
                let wanted = m.material_colors.iter().map(|(k, c)| (k.clone(), rgb(c))).collect();
                let colors = material_colors(&model, &wanted).unwrap_or_else(|(key, e)| {
                    self.problems.push((path().key("material_colors").key(&key), e));
                    HashMap::new()
                });
                let parts = self.part_looks(&model, m, &path());
                let material = common.material().is_some().then_some(material);
                let look = Look { material, variant, colors: &colors, parts: &parts };
                let sink = Sink {
                    prims: &mut out.prims,
                    meshes: &mut out.meshes,
                    materials: &mut out.materials,
                };
                triangles = place_model(&model, &t, look, object, sink);
            }
            ObjectDesc::Mesh(m) => {
                let loaded = self.assets.load(&m.file).and_then(|bytes| {
                    parse_obj_with_limits(&bytes, &self.limits)
                        .map_err(|e| IoError::Mesh(format!("`{}`: {e}", m.file)))
                });
                match loaded {
                    Ok(data) => {
                        triangles = data.indices.len();
                        let mesh_id = out.meshes.len() as u32;
                        let positions: Vec<Vec3> =
                            data.positions.iter().map(|&p| t.point(p)).collect();
                        out.prims.reserve(data.indices.len());
                        for (k, idx) in data.indices.iter().enumerate() {
                            let p = idx.map(|i| positions[i as usize]);
                            out.prims.push(Primitive {
                                shape: Shape::Triangle(Triangle {
                                    p,
                                    mesh: mesh_id,
                                    index: k as u32,
                                }),
                                material,
                                object,
                            });
                        }
                        let shading = !data.normals.is_empty()
                            || !data.uvs.is_empty()
                            || !data.colors.is_empty();
                        out.meshes.push(Mesh {
                            normals: data
                                .normals
                                .iter()
                                .map(|&n| t.normal(n).normalize_or_zero())
                                .collect(),
                            uvs: data.uvs,
                            colors: data.colors,
                            indices: if shading { data.indices } else { Vec::new() },
                            tangents: Vec::new(),
                        });
                    }
                    Err(e) => self.asset_problem(path().key("file"), e),
                }
            }
        }
        out.objects.push(object_info(o, triangles));
    }

    /// The index of the material `r` names (an inline one is added to `out`), or `default`
    /// when there is none.
    fn material_index(
        &mut self,
        r: Option<&MaterialRef>,
        default: u32,
        path: &KeyPath,
        named: &BTreeMap<&str, u32>,
        out: &mut Out,
    ) -> u32 {
        match r {
            None => default,
            Some(MaterialRef::Named(n)) => named.get(n.as_str()).copied().unwrap_or(0),
            Some(MaterialRef::Inline(m)) => {
                out.materials.push(self.material(m, &path.key("material")));
                let index = out.materials.len() as u32 - 1;
                if m.shadow_catcher {
                    out.catchers.push(index);
                }
                index
            }
        }
    }

    /// The tree of `csg` object `c` placed by `t` (its own transform and its parents'), its
    /// children without a material of their own showing `material`; `(inverse, clip)`: the
    /// flags of `c` as a child (a clip-only csg makes every leaf below clip-only). A child
    /// that is not a closed solid is a problem at its path (validation reports it first), and
    /// left out.
    #[allow(clippy::too_many_arguments)]
    fn csg_tree(
        &mut self,
        c: &CsgDesc,
        (inverse, clip): (bool, bool),
        material: u32,
        t: &Transform,
        path: &KeyPath,
        named: &BTreeMap<&str, u32>,
        out: &mut Out,
    ) -> CsgTree {
        let mut children = Vec::with_capacity(c.children.len());
        for (i, child) in c.children.iter().enumerate() {
            let cp = path.key("children").index(i);
            let o = &child.object;
            let m = self.material_index(o.common().material(), material, &cp, named, out);
            let world = then(t, &transform_of(o.common().transform()));
            if let ObjectDesc::Csg(inner) = o {
                let flags = (child.inverse, clip || child.clip_only);
                children.push(self.csg_tree(inner, flags, m, &world, &cp, named, out));
                continue;
            }
            match simple_shape(o).map(|s| place(s, &world)).filter(Shape::is_closed) {
                Some(shape) => children.push(CsgTree::Leaf(CsgLeaf {
                    shape,
                    material: m,
                    inverse: child.inverse,
                    clip_only: clip || child.clip_only,
                })),
                None => self.problems.push((
                    cp.key("type"),
                    format!("a csg child must be a closed solid, found `{}`", o.kind()),
                )),
            }
        }
        let op = match c.operation {
            CsgOperationDesc::Union => CsgOp::Union,
            CsgOperationDesc::Merge => CsgOp::Merge,
            CsgOperationDesc::Intersection => CsgOp::Intersection,
            CsgOperationDesc::Difference => CsgOp::Difference,
        };
        CsgTree::Node { op, inverse: inverse ^ c.inverse, children }
    }

    /// The glTF model at `file`, read once per build; `None` (with the problem noted) when it
    /// cannot be read.
    fn model(&mut self, file: &str, path: &KeyPath) -> Option<Arc<Model>> {
        if let Some(m) = self.models.get(file) {
            return Some(m.clone());
        }
        let loaded = self
            .assets
            .load(file)
            .and_then(|bytes| import_gltf_limited(&bytes, file, self.assets, &self.limits));
        match loaded {
            Ok(m) => {
                let m = Arc::new(m);
                self.models.insert(file.to_string(), m.clone());
                Some(m)
            }
            Err(e) => {
                self.asset_problem(path.clone(), e);
                None
            }
        }
    }

    /// The part by part changes of glTF mesh object `m` of `model` (`part_materials`,
    /// `part_emission`, `hidden_parts`, `material_textures`); a key the model lacks or an image
    /// that cannot be read is a problem at its key, and is left out.
    fn part_looks(&mut self, model: &Model, m: &MeshDesc, path: &KeyPath) -> PartLooks {
        let (choice, problems) = PartChoice::resolve(model, m, path);
        self.problems.extend(problems);
        let mut looks = PartLooks { choice, emission: HashMap::new(), textures: HashMap::new() };
        for (part, c) in &m.part_emission {
            match part_indices(model, part) {
                Ok(found) => looks.emission.extend(found.into_iter().map(|i| (i, rgb(c)))),
                Err(e) => self.problems.push((path.key("part_emission").key(part), e)),
            }
        }
        let limits = self.limits;
        let decode = |b: &[u8]| decode_texture_with_stats_and_limits(b, &limits);
        for (mat, slots) in &m.material_textures {
            let at = path.key("material_textures").key(mat);
            let found = match material_indices(model, mat) {
                Ok(found) => found,
                Err(e) => {
                    self.problems.push((at, e));
                    continue;
                }
            };
            for (name, file) in slots {
                // validation reports a slot the format lacks
                let Some(slot) = TextureSlotName::parse(name) else { continue };
                match cached(self.assets, &mut self.data_images, file, decode) {
                    Ok(data) => {
                        for &i in &found {
                            looks.textures.entry(i).or_default().push((slot, data.clone()));
                        }
                    }
                    Err(e) => self.asset_problem(at.key(name), e),
                }
            }
        }
        looks
    }

    fn asset_problem(&mut self, path: KeyPath, e: IoError) {
        self.problems.push((path, e.to_string()));
    }

    fn texture(&mut self, t: &TextureDesc, path: &KeyPath) -> Texture {
        match t {
            TextureDesc::Color(c) => Texture::Constant(rgb(c)),
            TextureDesc::Table(TextureTableDesc::Checker { even, odd, scale }) => {
                Texture::Checker { even: rgb(even), odd: rgb(odd), scale: *scale as f32 }
            }
            TextureDesc::Table(t @ TextureTableDesc::Pattern { .. }) => {
                Texture::Pattern(std::sync::Arc::new(solid_pattern(t)))
            }
            TextureDesc::Table(TextureTableDesc::Image { file, scale }) => {
                let scale = Vec2::new(scale[0] as f32, scale[1] as f32);
                let limits = self.limits;
                let decode = |b: &[u8]| decode_texture_with_limits(b, &limits);
                match cached(self.assets, &mut self.images, file, decode) {
                    Ok(image) => Texture::Image { image, scale },
                    Err(e) => {
                        self.asset_problem(path.key("file"), e);
                        Texture::Constant(Rgb::WHITE)
                    }
                }
            }
        }
    }

    /// A number given as a texture: the image's channel, as stored, times its factor. `None` for
    /// a plain number (and for an image that cannot be read: its problem is kept).
    fn number_texture(&mut self, n: Option<&NumberDesc>, path: &KeyPath) -> Option<TextureChannel> {
        let Some(NumberDesc::Texture(t)) = n else { return None };
        let limits = self.limits;
        let decode = |b: &[u8]| decode_texture_with_stats_and_limits(b, &limits);
        let data = match cached(self.assets, &mut self.data_images, &t.file, decode) {
            Ok(d) => d,
            Err(e) => {
                self.asset_problem(path.key("file"), e);
                return None;
            }
        };
        let scale = Vec2::new(t.scale[0] as f32, t.scale[1] as f32);
        let map = UvMap { matrix: Affine2::from_scale(scale), ..UvMap::default() };
        Some(TextureChannel { slot: TextureSlot { data, map }, channel: t.channel.index() })
    }

    fn material(&mut self, m: &MaterialDesc, path: &KeyPath) -> Material {
        if m.model == MaterialModel::Pbr {
            return self.pbr_material(m, path).into();
        }
        Material::Whitted(WhittedMaterial {
            color: self.texture(&m.color, &path.key("color")),
            ambient: m.ambient as f32,
            diffuse: m.diffuse as f32,
            specular: m.specular.as_ref().map_or(0.0, NumberDesc::value) as f32,
            shininess: m.shininess as f32,
            brilliance: m.brilliance as f32,
            blinn: m.highlight == crate::desc::HighlightDesc::Blinn,
            bump: m.bump.as_ref().and_then(|b| match &b.pattern {
                t @ TextureTableDesc::Pattern { .. } => Some(std::sync::Arc::new(
                    sahne_core::texture::SolidBump::new(solid_pattern(t), b.amount as f32),
                )),
                _ => None,
            }),
            reflection: m.reflection as f32,
            transparency: m.transparency as f32,
            filter: m.filter as f32,
            ior: m.ior.unwrap_or(1.0) as f32,
            emission: rgb(&m.emission),
            metallic: m.metallic.value() as f32,
            see_through: see_through(&m.color),
            layers: (m.layers.iter().enumerate())
                .map(|(i, l)| self.material(l, &path.key("layers").index(i)).to_whitted())
                .collect(),
            layering: match m.layering {
                crate::desc::LayeringDesc::Stacked => sahne_core::material::Layering::Stacked,
                crate::desc::LayeringDesc::Blended => sahne_core::material::Layering::Blended,
            },
            ..pov_finish(m)
        })
    }

    /// A `model = "pbr"` material: the format's keys are glTF's parameters.
    fn pbr_material(&mut self, m: &MaterialDesc, path: &KeyPath) -> PbrMaterial {
        let d = PbrMaterial::default();
        let f =
            |v: &Option<NumberDesc>, default: f32| v.as_ref().map_or(default, |v| v.value() as f32);
        let c = |v: &Option<ColorDesc>, default: Rgb| v.as_ref().map_or(default, rgb);
        let base_color = match &m.base_color {
            Some(t) => self.texture(t, &path.key("base_color")),
            None => d.base_color.clone(),
        };
        let alpha = f(&m.alpha, 1.0);
        let t = |b: &mut Self, v: &Option<NumberDesc>, key: &str| {
            b.number_texture(v.as_ref(), &path.key(key))
        };
        let alpha_texture = t(self, &m.alpha, "alpha");
        PbrMaterial {
            base_color,
            alpha,
            alpha_mode: if alpha < 1.0 || alpha_texture.is_some() {
                sahne_core::material::AlphaMode::Blend
            } else {
                sahne_core::material::AlphaMode::Opaque
            },
            alpha_texture,
            metallic: m.metallic.value() as f32,
            metallic_texture: self.number_texture(Some(&m.metallic), &path.key("metallic")),
            roughness: f(&m.roughness, d.roughness),
            roughness_texture: t(self, &m.roughness, "roughness"),
            ior: m.ior.map_or(d.ior, |v| v as f32),
            specular: f(&m.specular, d.specular),
            specular_texture: t(self, &m.specular, "specular"),
            specular_color: c(&m.specular_color, d.specular_color),
            transmission: f(&m.transmission, 0.0),
            transmission_texture: t(self, &m.transmission, "transmission"),
            thickness: m.thickness.map_or(0.0, |v| v as f32),
            attenuation_color: c(&m.attenuation_color, Rgb::WHITE),
            attenuation_distance: match m.attenuation_distance {
                Some(v) if v > 0.0 => v as f32,
                _ => f32::INFINITY,
            },
            sheen_color: c(&m.sheen_color, Rgb::BLACK),
            sheen_roughness: f(&m.sheen_roughness, 0.0),
            sheen_roughness_texture: t(self, &m.sheen_roughness, "sheen_roughness"),
            clearcoat: f(&m.clearcoat, 0.0),
            clearcoat_texture: t(self, &m.clearcoat, "clearcoat"),
            clearcoat_roughness: f(&m.clearcoat_roughness, 0.0),
            clearcoat_roughness_texture: t(self, &m.clearcoat_roughness, "clearcoat_roughness"),
            emission: rgb(&m.emission),
            double_sided: m.double_sided.unwrap_or(false),
            ..d
        }
    }
}

/// The map `outer` after `inner`: a child's transform under its csg's.
fn then(outer: &Transform, inner: &Transform) -> Transform {
    Transform {
        linear: outer.linear * inner.linear,
        translation: outer.linear * inner.translation + outer.translation,
        inv_linear: inner.inv_linear * outer.inv_linear,
    }
}

/// An object's `transform` as the core applies it (the identity without one).
pub fn transform_of(t: Option<&TransformDesc>) -> Transform {
    let Some(t) = t else { return Transform::IDENTITY };
    let scale = t.scale.map_or(Vec3::ONE, |s| v3(&s.0));
    let rotate = t.rotate.map_or(Vec3::ZERO, |r| v3(&r) * (std::f32::consts::PI / 180.0));
    let translate = t.translate.map_or(Vec3::ZERO, |v| v3(&v));
    // validation refused zero scales
    Transform::from_srt(scale, rotate, translate).unwrap_or(Transform::IDENTITY)
}

/// A shape under a transform: folded into the shape's parameters where the shape stays of its
/// kind (spheres, discs and cones under similarities, boxes under axis-aligned maps, tori under
/// similarities that keep the y axis), wrapped otherwise.
fn place(shape: Shape, t: &Transform) -> Shape {
    if *t == Transform::IDENTITY {
        return shape;
    }
    match (&shape, t.uniform_scale()) {
        (Shape::Sphere(s), Some(k)) => {
            Shape::Sphere(Sphere { center: t.point(s.center), radius: s.radius * k })
        }
        (Shape::Disc(d), Some(k)) => Shape::Disc(Disc {
            center: t.point(d.center),
            normal: t.normal(d.normal).normalize(),
            radius: d.radius * k,
            inner_radius: d.inner_radius * k,
        }),
        (Shape::Plane(p), _) => {
            Shape::Plane(Plane { point: t.point(p.point), normal: t.normal(p.normal).normalize() })
        }
        (Shape::Cone(c), Some(k)) => {
            let (base, cap) = (t.point(c.base), t.point(c.cap));
            match Cone::new(base, c.base_radius * k, cap, c.cap_radius * k, c.open) {
                Some(c) => Shape::Cone(c),
                None => Shape::Transformed(Box::new(Transformed::new(shape, *t))),
            }
        }
        (Shape::Torus(tor), Some(k))
            if (t.vector(Vec3::Y).abs() - Vec3::Y * k).length() <= 1e-6 * k =>
        {
            Shape::Torus(Torus {
                center: t.point(tor.center),
                major_radius: tor.major_radius * k,
                minor_radius: tor.minor_radius * k,
            })
        }
        (Shape::AaBox(b), _) if t.is_axis_aligned() => {
            let (a, c) = (t.point(b.min), t.point(b.max));
            Shape::AaBox(AaBox { min: a.min(c), max: a.max(c) })
        }
        _ => Shape::Transformed(Box::new(Transformed::new(shape, *t))),
    }
}

/// glTF models already read, by the path a scene's `mesh` object names them with.
pub type Models = HashMap<String, Arc<Model>>;

/// Builds a validated scene description. Assets (meshes, textures) come from `assets`; any that
/// cannot be loaded is reported with the key path that names it.
pub fn build(desc: SceneDesc, assets: &dyn AssetResolver, file: &str) -> Result<Built, SceneError> {
    build_with(desc, assets, file, &Models::new())
}

/// As [`build`], with glTF models that have been read already (so that a model whose bounds
/// placed the camera is not read twice); any other comes from `assets`.
pub fn build_with(
    desc: SceneDesc,
    assets: &dyn AssetResolver,
    file: &str,
    models: &Models,
) -> Result<Built, SceneError> {
    build_inner(desc, assets, file, models, Scene::new, &Limits::DEFAULT)
}

/// As [`build_with`] (or, with `quick`, as [`build_quick_with`]), its meshes, textures, glTF
/// models and environment image read within `limits` instead of [`Limits::DEFAULT`] (an
/// environment image also within [`MAX_ENVIRONMENT_PIXELS`]).
pub fn build_with_limits(
    desc: SceneDesc,
    assets: &dyn AssetResolver,
    file: &str,
    models: &Models,
    quick: bool,
    limits: &Limits,
) -> Result<Built, SceneError> {
    let new_scene = if quick { Scene::new_quick } else { Scene::new };
    build_inner(desc, assets, file, models, new_scene, limits)
}

/// As [`build_with`], with the BVH built the quick way (`Scene::new_quick`): the same picture,
/// sooner for a scene rendered once at low resolution (the web viewer's first preview).
pub fn build_quick_with(
    desc: SceneDesc,
    assets: &dyn AssetResolver,
    file: &str,
    models: &Models,
) -> Result<Built, SceneError> {
    build_inner(desc, assets, file, models, Scene::new_quick, &Limits::DEFAULT)
}

fn build_inner(
    desc: SceneDesc,
    assets: &dyn AssetResolver,
    file: &str,
    models: &Models,
    new_scene: fn(SceneParts) -> Scene,
    limits: &Limits,
) -> Result<Built, SceneError> {
    let mut b = Builder {
        assets,
        file,
        limits: *limits,
        images: HashMap::new(),
        data_images: HashMap::new(),
        models: models.clone(),
        problems: Vec::new(),
    };
    let root = KeyPath::root();
    let mut materials = vec![Material::default()];
    let mut named = BTreeMap::new();
    let mut catchers = Vec::new();
    for (name, m) in &desc.materials {
        named.insert(name.as_str(), materials.len() as u32);
        if m.shadow_catcher {
            catchers.push(materials.len() as u32);
        }
        materials.push(b.material(m, &root.key("materials").key(name)));
    }
    let mut out =
        Out { materials, prims: Vec::new(), meshes: Vec::new(), objects: Vec::new(), catchers };
    let count = desc.objects.len();
    let runs: Vec<&[ObjectDesc]> = desc.objects.chunks(4096).collect();
    if sahne_core::par::map(&runs, |run| run.iter().all(is_simple)).iter().all(|&s| s) {
        // spheres, discs, planes and boxes with named materials (a million of them, in the
        // largest scenes): made on all threads, each straight into its place
        let made = |i| {
            simple_primitive(&desc.objects[i], i, &named)
                .unwrap_or_else(|| unreachable!("a simple object"))
        };
        out.prims = sahne_core::par::map_indices(count, made);
        out.objects = sahne_core::par::map_indices(count, |i| object_info(&desc.objects[i], 0));
    } else {
        out.prims.reserve(count);
        out.objects.reserve(count);
        for (i, o) in desc.objects.iter().enumerate() {
            b.object(i, o, &named, &mut out);
        }
    }
    let Out { materials, prims, meshes, objects, catchers } = out;
    let lights = desc.lights.iter().map(light).collect();
    let r = &desc.render;
    let camera = crate::view::View::from_desc(&desc.camera).camera(r.width, r.height);
    let camera = match camera {
        Ok(cam) => Some(cam),
        Err(e) => {
            b.problems.push((root.key("camera"), format!("cannot make a camera: {e}")));
            None
        }
    };
    if !b.problems.is_empty() || camera.is_none() {
        let file = b.file.to_string();
        let mut err = SceneError { file, problems: Vec::new(), more: 0 };
        for (path, message) in b.problems {
            err.problems.push(crate::error::Problem {
                path: path.to_string(),
                message,
                line: None,
                column: None,
            });
        }
        return Err(err);
    }
    let settings = RenderSettings {
        width: r.width,
        height: r.height,
        samples: r.samples,
        seed: r.seed,
        tile_size: TILE_SIZE,
    };
    let (background, ambient, max_depth) =
        (rgb(&r.background.color()), rgb(&r.ambient), r.max_depth);
    let integrator = match r.integrator {
        IntegratorDesc::Whitted => IntegratorKind::Whitted(Whitted { max_depth }),
        IntegratorDesc::Path => IntegratorKind::Path(PathTracer::new(max_depth)),
    };
    let display = Display {
        exposure: r.exposure as f32,
        tone_map: match r.tone_map {
            ToneMapDesc::None => ToneMap::None,
            ToneMapDesc::Aces => ToneMap::Aces,
            ToneMapDesc::Neutral => ToneMap::Neutral,
        },
    };
    let transparent = r.background == BackgroundDesc::Transparent;
    let environment = match &desc.environment {
        None => None,
        Some(e) => match environment(e, assets, b.limits.max_image_pixels) {
            Ok(env) => Some((env, e.visible)),
            Err(msg) => {
                let file = b.file.to_string();
                let path = root.key("environment").key("file").to_string();
                let problem =
                    crate::error::Problem { path, message: msg, line: None, column: None };
                return Err(SceneError { file, problems: vec![problem], more: 0 });
            }
        },
    };
    // the description may be large (a million objects): free it before the BVH is built
    sahne_core::par::drop_vec(desc.objects);
    let mut scene = new_scene(SceneParts {
        primitives: prims,
        meshes,
        materials,
        lights,
        camera: camera.unwrap_or_else(|| unreachable!("checked above")),
        background,
        ambient,
        objects,
    });
    if let Some((env, visible)) = environment {
        scene.set_environment(Some(env), visible);
    }
    scene.set_transparent_background(transparent);
    scene.set_assumed_gamma(r.assumed_gamma as f32);
    scene.set_bailout(r.adc_bailout as f32);
    scene.set_fog(r.fog.as_ref().map(|f| sahne_core::integrator::Fog {
        color: rgb(&f.color),
        distance: f.distance as f32,
        filter: f.filter as f32,
        transmit: f.transmit as f32,
    }));
    if !catchers.is_empty() {
        scene.set_shadow_catchers(&catchers);
    }
    if desc.lights.iter().any(LightDesc::shadowless) {
        scene.set_shadowless(desc.lights.iter().map(LightDesc::shadowless).collect());
    }
    Ok(Built { scene, settings, integrator, display, transparent })
}

/// The environment `e` describes, its image read through `assets`; or the message.
/// `max_pixels` is the caller's image limit, which the environment's own limit caps.
fn environment(
    e: &EnvironmentDesc,
    assets: &dyn AssetResolver,
    max_pixels: u64,
) -> Result<Environment, String> {
    let (intensity, rotate) = (e.intensity as f32, (e.rotate as f32).to_radians());
    if let Some(c) = &e.color {
        return Ok(Environment::constant(rgb(c) * intensity));
    }
    if e.kind == Some(EnvironmentType::Studio) {
        return Ok(Environment::studio(intensity, rotate));
    }
    if let Some(t @ TextureTableDesc::Pattern { .. }) = &e.pattern {
        // a table of 1024 x 512 directions for sampling; the radiance is the pattern's own
        let p = std::sync::Arc::new(solid_pattern(t));
        return Ok(Environment::from_pattern(p, intensity, rotate, 1024));
    }
    let file = e.file.as_deref().unwrap_or_default();
    let bytes = assets.load(file).map_err(|err| err.to_string())?;
    let image = decode_environment(&bytes, file, MAX_ENVIRONMENT_PIXELS.min(max_pixels))
        .map_err(|e| e.to_string())?;
    Ok(Environment::from_image(image, intensity, rotate))
}

/// The core's texture of a validated entry of a pattern's `texture_map` or `textures`: a colour,
/// a checker or a pattern (validation refuses images there, which would need the assets).
fn solid_texture(t: &TextureDesc) -> sahne_core::texture::Texture {
    use sahne_core::texture::Texture;
    match t {
        TextureDesc::Color(c) => Texture::Constant(rgb(c)),
        TextureDesc::Table(TextureTableDesc::Checker { even, odd, scale }) => {
            Texture::Checker { even: rgb(even), odd: rgb(odd), scale: *scale as f32 }
        }
        TextureDesc::Table(p @ TextureTableDesc::Pattern { .. }) => {
            Texture::Pattern(std::sync::Arc::new(solid_pattern(p)))
        }
        TextureDesc::Table(TextureTableDesc::Image { .. }) => Texture::Constant(Rgb::BLACK),
    }
}

/// The see-through map of a "whitted" material's `color`, where it is a pattern with one.
fn see_through(color: &TextureDesc) -> Option<std::sync::Arc<sahne_core::texture::SeeThrough>> {
    let TextureDesc::Table(t @ TextureTableDesc::Pattern { see_through: Some(map), .. }) = color
    else {
        return None;
    };
    let map = map.iter().map(|e| (e[0] as f32, e[1] as f32, e[2] as f32)).collect();
    let pattern = std::sync::Arc::new(solid_pattern(t));
    Some(std::sync::Arc::new(sahne_core::texture::SeeThrough { pattern, map }))
}

/// The core's solid pattern of a validated `type = "pattern"` table.
fn solid_pattern(t: &TextureTableDesc) -> sahne_core::texture::SolidPattern {
    use crate::values::{PatternName as N, WaveName as W};
    use sahne_core::texture::{Colors, Pattern, SolidPattern, Wave};
    let TextureTableDesc::Pattern {
        pattern,
        vector,
        arms,
        map,
        colors,
        wave,
        exponent,
        frequency,
        phase,
        matrix,
        turbulence,
        octaves,
        omega,
        lambda,
        brick_size,
        mortar,
        texture_map,
        textures,
        see_through: _,
    } = t
    else {
        unreachable!("solid_pattern takes pattern tables")
    };
    let pattern = match pattern {
        N::Gradient => {
            let v = vector.map_or(Vec3::X, |v| v3(&v));
            Pattern::Gradient(v.normalize_or(Vec3::X))
        }
        N::Onion => Pattern::Onion,
        N::Spherical => Pattern::Spherical,
        N::Cylindrical => Pattern::Cylindrical,
        N::Boxed => Pattern::Boxed,
        N::Planar => Pattern::Planar,
        N::Leopard => Pattern::Leopard,
        N::Wood => Pattern::Wood,
        N::Marble => Pattern::Marble,
        N::Radial => Pattern::Radial,
        N::Spiral1 => Pattern::Spiral1(arms.unwrap_or(1.0) as f32),
        N::Spiral2 => Pattern::Spiral2(arms.unwrap_or(1.0) as f32),
        N::Checker => Pattern::Checker,
        N::Bozo => Pattern::Bozo,
        N::Granite => Pattern::Granite,
        N::Agate => Pattern::Agate,
        N::Wrinkles => Pattern::Wrinkles,
        N::Dents => Pattern::Dents,
        N::Crackle => Pattern::Crackle,
        N::Ripples => Pattern::Ripples,
        N::Waves => Pattern::Waves,
        N::Hexagon => Pattern::Hexagon,
        N::Brick => Pattern::Brick {
            size: brick_size.map_or(Vec3::new(8.0, 3.0, 4.5), |s| v3(&s)),
            mortar: mortar.unwrap_or(0.5) as f32,
        },
    };
    let turbulence = turbulence.map(|t| sahne_core::texture::Turbulence {
        amount: v3(&t),
        octaves: sahne_core::texture::noise::Octaves {
            octaves: octaves.unwrap_or(6),
            omega: omega.unwrap_or(0.5) as f32,
            lambda: lambda.unwrap_or(2.0) as f32,
        },
    });
    let wave = match wave {
        None => pattern.default_wave(),
        Some(W::Ramp) => Wave::Ramp,
        Some(W::Triangle) => Wave::Triangle,
        Some(W::Sine) => Wave::Sine,
        Some(W::Scallop) => Wave::Scallop,
        Some(W::Cubic) => Wave::Cubic,
        Some(W::Poly) => Wave::Poly(exponent.unwrap_or(1.0) as f32),
    };
    let listed = match pattern {
        Pattern::Checker => Some(vec![ColorDesc([1.0; 3]), ColorDesc([0.0; 3])]),
        Pattern::Hexagon => Some(vec![
            ColorDesc([0.0, 0.0, 1.0]),
            ColorDesc([0.0, 1.0, 0.0]),
            ColorDesc([1.0, 0.0, 0.0]),
        ]),
        Pattern::Brick { .. } => Some(vec![ColorDesc([0.5; 3]), ColorDesc([0.6, 0.15, 0.15])]),
        _ => None,
    };
    let colors = if let Some(list) = textures {
        Colors::TextureList(list.iter().map(solid_texture).collect())
    } else if let Some(map) = texture_map {
        Colors::TextureMap(map.iter().map(|(v, t)| (*v as f32, solid_texture(t))).collect())
    } else if let Some(default) = listed {
        let c = colors.clone().unwrap_or(default);
        Colors::List(c.iter().map(rgb).collect())
    } else {
        let m = map
            .clone()
            .unwrap_or_else(|| vec![(0.0, ColorDesc([0.0; 3])), (1.0, ColorDesc([1.0; 3]))]);
        Colors::Map(m.iter().map(|(v, c)| (*v as f32, rgb(c))).collect())
    };
    let to_world = matrix.map_or(glam::Affine3A::IDENTITY, |m| {
        let col = |j: usize| Vec3::new(m[0][j] as f32, m[1][j] as f32, m[2][j] as f32);
        glam::Affine3A::from_cols(col(0).into(), col(1).into(), col(2).into(), col(3).into())
    });
    SolidPattern {
        pattern,
        to_pattern: to_world.inverse(),
        wave,
        frequency: *frequency as f32,
        phase: *phase as f32,
        colors,
        turbulence,
    }
}

/// The POV-Ray finish and interior terms of a "whitted" material (the rest at their defaults).
fn pov_finish(m: &MaterialDesc) -> WhittedMaterial {
    use sahne_core::material::pov_finish::{Fade, VariableReflection};
    let varies =
        m.reflection_min.is_some() || m.reflection_falloff.is_some() || m.reflection_fresnel;
    let fades = m.fade_distance.is_some() || m.fade_power.is_some() || m.fade_color.is_some();
    WhittedMaterial {
        reflection_color: m.reflection_color.as_ref().map_or(Rgb::WHITE, rgb),
        reflection_variation: varies.then(|| VariableReflection {
            min: m.reflection_min.as_ref().map_or(Rgb::BLACK, rgb),
            falloff: m.reflection_falloff.unwrap_or(1.0) as f32,
            fresnel: m.reflection_fresnel,
        }),
        reflection_exponent: m.reflection_exponent.unwrap_or(1.0) as f32,
        highlight_metallic: m.highlight_metallic.map(|v| v as f32),
        reflection_metallic: m.reflection_metallic.map(|v| v as f32),
        metallic_fresnel: m.metallic_fresnel,
        conserve_energy: m.conserve_energy,
        fade: fades.then(|| Fade {
            distance: m.fade_distance.unwrap_or(1.0) as f32,
            power: m.fade_power.unwrap_or(2.0) as f32,
            color: m.fade_color.as_ref().map_or(Rgb::BLACK, rgb),
        }),
        filter_shadows: m.filter_shadows,
        no_shadow: m.no_shadow,
        no_reflection: m.no_reflection,
        no_image: m.no_image,
        ..WhittedMaterial::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simple_objects_are_what_the_builder_makes_of_them() {
        let text = r#"
version = 1
[materials.red]
color = [1, 0, 0]
[[objects]]
type = "sphere"
name = "ball"
center = [1, 2, 3]
radius = 0.5
material = "red"
[[objects]]
type = "sphere"
center = [0, 0, 0]
radius = 1
transform = { scale = [1, 2, 1], rotate = [0, 30, 0] }
[[objects]]
type = "disc"
center = [0, 1, 0]
normal = [0, 2, 0]
radius = 2
inner_radius = 1
transform = { scale = 2, translate = [1, 0, 0] }
[[objects]]
type = "plane"
normal = [0, 0, 3]
material = "red"
[[objects]]
type = "box"
min = [0, 0, 0]
max = [1, 1, 1]
transform = { rotate = [0, 0, 90] }
"#;
        let desc = crate::parse(text, crate::Format::Toml, "t.toml").unwrap();
        let assets = sahne_io::MemoryResolver::new();
        let mut b = Builder {
            assets: &assets,
            file: "t.toml",
            limits: Limits::DEFAULT,
            images: HashMap::new(),
            data_images: HashMap::new(),
            models: Models::new(),
            problems: Vec::new(),
        };
        let named = BTreeMap::from([("red", 1)]);
        let mut out = Out {
            materials: vec![Material::default(); 2],
            prims: vec![],
            meshes: vec![],
            objects: vec![],
            catchers: vec![],
        };
        for (i, o) in desc.objects.iter().enumerate().skip(1) {
            b.object(i, o, &named, &mut out);
        }
        let simple: Vec<_> = (1..desc.objects.len())
            .map(|i| simple_primitive(&desc.objects[i], i, &named).expect("simple"))
            .collect();
        let infos: Vec<_> = desc.objects[1..].iter().map(|o| object_info(o, 0)).collect();
        assert_eq!(simple, out.prims);
        assert_eq!(infos, out.objects);
        assert!(matches!(simple[0].shape, Shape::Transformed(_)), "a non-uniform scale wraps");
        assert_eq!(simple[2].material, 1);
        // the first object, named, with its named material, at its index
        let first = simple_primitive(&desc.objects[0], 0, &named).unwrap();
        assert_eq!((first.material, first.object), (1, 0));
        assert_eq!(object_info(&desc.objects[0], 0).name.as_deref(), Some("ball"));
        assert!(b.problems.is_empty());
    }

    #[test]
    fn an_inline_material_or_a_triangle_is_left_to_the_builder() {
        let inline = r#"
version = 1
[[objects]]
type = "sphere"
center = [0, 0, 0]
radius = 1
material = { color = [0, 1, 0] }
"#;
        let triangle = r#"
version = 1
[[objects]]
type = "triangle"
vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]]
"#;
        for text in [inline, triangle] {
            let desc = crate::parse(text, crate::Format::Toml, "t.toml").unwrap();
            assert!(!is_simple(&desc.objects[0]));
            assert!(simple_primitive(&desc.objects[0], 0, &BTreeMap::new()).is_none());
        }
    }
}

#[path = "build_light.rs"]
mod light_build;
use light_build::light;

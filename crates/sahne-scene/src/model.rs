//! A glTF [`Model`] placed in a scene: its parts become triangles under the object's transform,
//! with the file's materials as physically based ones (or the object's material instead), and
//! the changes of `material_colors`, `part_materials`, `part_emission`, `hidden_parts` and
//! `material_textures` put in.

use std::collections::{BTreeMap, HashMap, HashSet};
use std::sync::Arc;

use sahne_core::material::Material;
use sahne_core::material::TextureChannel;
use sahne_core::math::{Rgb, Transform, Vec2, Vec3};
use sahne_core::primitive::Primitive;
use sahne_core::shape::{Mesh, Shape, Triangle};
use sahne_core::texture::{Texture, TextureData, TextureSlot, UvMap};
use sahne_io::gltf::{pbr_material, Model, PbrMaterial, TextureRef};

use crate::desc::{MeshDesc, TextureSlotName};
use crate::error::KeyPath;

/// Where placed triangles go.
pub(crate) struct Sink<'a> {
    /// The scene's primitives.
    pub prims: &'a mut Vec<Primitive>,
    /// The scene's mesh shading data.
    pub meshes: &'a mut Vec<Mesh>,
    /// The scene's materials.
    pub materials: &'a mut Vec<Material>,
}

/// How a key names a glTF material (of `material_colors`, ...) or a part (of `part_materials`,
/// ...): `#` and its index, or its name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Key<'a> {
    /// `#3`: the one at that index.
    Index(usize),
    /// Every one of that name.
    Name(&'a str),
}

impl<'a> Key<'a> {
    /// Reads a key of a `what` (`material`, `part`): `#` and a decimal index, or a name.
    pub(crate) fn parse(key: &'a str, what: &str) -> Result<Key<'a>, String> {
        if key.is_empty() {
            return Err(format!("a {what} key must be a name or `#index`, found an empty key"));
        }
        match key.strip_prefix('#') {
            None => Ok(Key::Name(key)),
            Some(n) => match n.parse::<usize>() {
                Ok(i) if n.bytes().all(|b| b.is_ascii_digit()) => Ok(Key::Index(i)),
                _ => Err(format!("`{key}`: `#` must be followed by a {what} index, as in `#0`")),
            },
        }
    }

    /// The indices among `names` (by index) that the key names.
    fn find<'n>(self, names: impl Iterator<Item = Option<&'n str>>) -> Vec<usize> {
        names
            .enumerate()
            .filter(|&(i, n)| match self {
                Key::Index(k) => k == i,
                Key::Name(k) => n == Some(k),
            })
            .map(|(i, _)| i)
            .collect()
    }
}

/// The glTF material indices that material key `key` (a name, or `#index`) names in `model`;
/// or the message, which lists its materials.
pub fn material_indices(model: &Model, key: &str) -> Result<Vec<usize>, String> {
    let found =
        Key::parse(key, "material")?.find(model.materials.iter().map(|m| m.name.as_deref()));
    if found.is_empty() {
        return Err(unknown_material(key, model));
    }
    Ok(found)
}

/// The indices of the parts (of [`Model::parts`]) that part key `key` (a node's name, or
/// `#index`) names in `model`; or the message, which lists its parts.
pub fn part_indices(model: &Model, key: &str) -> Result<Vec<usize>, String> {
    let found = Key::parse(key, "part")?.find(model.parts.iter().map(|p| p.name.as_deref()));
    if !found.is_empty() {
        return Ok(found);
    }
    let mut names: Vec<&str> = model.parts.iter().filter_map(|p| p.name.as_deref()).collect();
    names.dedup();
    Err(if names.is_empty() {
        format!(
            "no part `{key}`: the file's parts have no names; use `#0` to `#{}`",
            model.parts.len().saturating_sub(1)
        )
    } else {
        let names: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
        format!(
            "the file has no part `{key}`; its parts are {} (or `#0` to `#{}`)",
            names.join(", "),
            model.parts.len() - 1
        )
    })
}

/// The glTF material indices whose base colour `colors` (keys as [`Key`]) replace, with
/// their colours; or, for a key the model does not have, the message.
pub(crate) fn material_colors(
    model: &Model,
    colors: &BTreeMap<String, Rgb>,
) -> Result<HashMap<usize, Rgb>, (String, String)> {
    let mut out = HashMap::new();
    for (key, &c) in colors {
        let found = material_indices(model, key).map_err(|e| (key.clone(), e))?;
        out.extend(found.into_iter().map(|i| (i, c)));
    }
    Ok(out)
}

/// The message for a material key the model does not have: its materials by index and name.
fn unknown_material(key: &str, model: &Model) -> String {
    if model.materials.is_empty() {
        return format!("no material `{key}`: the file has no materials");
    }
    let names: Vec<String> = model
        .materials
        .iter()
        .enumerate()
        .map(|(i, m)| match &m.name {
            Some(n) => format!("#{i} (`{n}`)"),
            None => format!("#{i}"),
        })
        .collect();
    format!("the file has no material `{key}`; its materials are {}", names.join(", "))
}

/// What to place: the object's material (overriding every material of the file), the variant
/// whose materials to use otherwise, and the changes of the object's other glTF keys.
pub(crate) struct Look<'a> {
    /// The scene material that replaces every one of the file's.
    pub material: Option<u32>,
    /// The `KHR_materials_variants` variant index.
    pub variant: Option<usize>,
    /// Base colour factors (linear RGB) by glTF material index.
    pub colors: &'a HashMap<usize, Rgb>,
    /// Changes part by part, and textures put in materials.
    pub parts: &'a PartLooks,
}

/// A mesh object's changes to its model's parts (by part index) and materials (by glTF
/// material index).
#[derive(Default)]
pub(crate) struct PartLooks {
    /// Which parts are placed, and the material each shows.
    pub choice: PartChoice,
    /// The emissive factor of the material a part shows (`part_emission`).
    pub emission: HashMap<usize, Rgb>,
    /// Images that replace a material's textures (`material_textures`).
    pub textures: HashMap<usize, Vec<(TextureSlotName, Arc<TextureData>)>>,
}

/// Which of a glTF model's parts a `mesh` object places and the glTF material each shows
/// instead of its own, by part index: its `hidden_parts` and `part_materials` resolved against
/// the model. The build places parts by it, and a viewer's pick maps hits back by it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PartChoice {
    /// Parts left out (`hidden_parts`).
    pub hidden: HashSet<usize>,
    /// The glTF material a part shows in every variant (`part_materials`).
    pub materials: HashMap<usize, usize>,
}

impl PartChoice {
    /// The choice of mesh object `m` over `model`, with a problem (key path below `path`,
    /// message) for each key the model lacks, which is left out.
    pub fn resolve(
        model: &Model,
        m: &MeshDesc,
        path: &KeyPath,
    ) -> (PartChoice, Vec<(KeyPath, String)>) {
        let mut c = PartChoice::default();
        let mut problems = Vec::new();
        let parts = |key: &str, at: KeyPath, problems: &mut Vec<(KeyPath, String)>| {
            part_indices(model, key).map_err(|e| problems.push((at, e))).unwrap_or_default()
        };
        for (part, mat) in &m.part_materials {
            let at = path.key("part_materials").key(part);
            let found = parts(part, at.clone(), &mut problems);
            match material_indices(model, mat) {
                Ok(ms) if ms.len() == 1 => c.materials.extend(found.iter().map(|&i| (i, ms[0]))),
                Ok(ms) => problems.push((
                    at,
                    format!("`{mat}` names {} materials: give one by `#index`", ms.len()),
                )),
                Err(e) => problems.push((at, e)),
            }
        }
        for (k, part) in m.hidden_parts.iter().enumerate() {
            c.hidden.extend(parts(part, path.key("hidden_parts").index(k), &mut problems));
        }
        (c, problems)
    }

    /// The choice of mesh object `m` over `model`, leaving out what it lacks (a build of the
    /// same object reports it).
    pub fn of(model: &Model, m: &MeshDesc) -> PartChoice {
        PartChoice::resolve(model, m, &KeyPath::root()).0
    }
}

/// Core material `m` of glTF material `p` with textures `textures` put in their slots: read
/// through the slot's own texture coordinates map when it had a texture, else the identity.
fn with_textures(
    mut m: sahne_core::material::PbrMaterial,
    p: &PbrMaterial,
    textures: &[(TextureSlotName, Arc<TextureData>)],
) -> sahne_core::material::PbrMaterial {
    let slot = |data: &Arc<TextureData>, t: &Option<TextureRef>| TextureSlot {
        data: data.clone(),
        map: t.as_ref().map_or(UvMap::default(), |t| t.map),
    };
    for (name, data) in textures {
        match name {
            TextureSlotName::BaseColor => {
                let s = slot(data, &p.base_color_texture);
                let [r, g, b, _] = p.base_color;
                m.base_color = Texture::MappedImage { image: data.image.clone(), map: s.map };
                m.base_color_factor = Rgb::new(r, g, b);
                m.alpha_texture = Some(TextureChannel { slot: s, channel: 3 });
            }
            TextureSlotName::Emissive => m.emission_texture = Some(slot(data, &p.emissive_texture)),
            TextureSlotName::MetallicRoughness => {
                let s = slot(data, &p.metallic_roughness_texture);
                m.metallic_texture = Some(TextureChannel { slot: s.clone(), channel: 2 });
                m.roughness_texture = Some(TextureChannel { slot: s, channel: 1 });
            }
            TextureSlotName::Normal => {
                m.normal_texture = Some((slot(data, &p.normal_texture), p.normal_scale))
            }
        }
    }
    m
}

/// Adds the model's triangles under `t`, for scene object `object`, as `look` asks. Returns the
/// number of triangles added.
pub(crate) fn place_model(
    model: &Model,
    t: &Transform,
    look: Look,
    object: u32,
    out: Sink,
) -> usize {
    let Look { material, variant, colors, parts } = look;
    // one scene material per glTF material used (`None` standing for glTF's default one) and
    // emission given to a part (its bits)
    let mut mapped: HashMap<(Option<usize>, Option<[u32; 3]>), u32> = HashMap::new();
    let mut triangles = 0;
    for (index, part) in model.parts.iter().enumerate() {
        if part.mesh.indices.is_empty() || parts.choice.hidden.contains(&index) {
            continue;
        }
        let gltf_material =
            parts.choice.materials.get(&index).copied().or_else(|| part.material_in(variant));
        let pbr = gltf_material.and_then(|i| model.materials.get(i));
        let emission = parts.emission.get(&index);
        let id = match material {
            Some(id) => id,
            None => {
                let key = (gltf_material, emission.map(|c| [c.r, c.g, c.b].map(f32::to_bits)));
                *mapped.entry(key).or_insert_with(|| {
                    let mut p = pbr.cloned().unwrap_or_default();
                    if let Some(c) = gltf_material.and_then(|i| colors.get(&i)) {
                        p.base_color = [c.r, c.g, c.b, p.base_color[3]];
                    }
                    if let Some(c) = emission {
                        p.emissive = [c.r, c.g, c.b];
                    }
                    let textures = gltf_material.and_then(|i| parts.textures.get(&i));
                    let m = with_textures(pbr_material(model, &p), &p, textures.map_or(&[], |t| t));
                    out.materials.push(m.into());
                    out.materials.len() as u32 - 1
                })
            }
        };
        // the texture coordinates the base colour texture reads (else the normal map's, else
        // those of the first texture): a mesh keeps one set, which every texture reads
        let set = pbr
            .and_then(|p| {
                p.base_color_texture
                    .as_ref()
                    .or(p.normal_texture.as_ref())
                    .or_else(|| p.textures().next())
            })
            .map_or(0, |t| t.tex_coord);
        let uvs: Vec<Vec2> = part.uv_set(set).to_vec();
        let data = &part.mesh;
        let mesh_id = out.meshes.len() as u32;
        let identity = *t == Transform::IDENTITY;
        let positions: Vec<_> = if identity {
            data.positions.clone()
        } else {
            data.positions.iter().map(|&p| t.point(p)).collect()
        };
        out.prims.reserve(data.indices.len());
        for (k, idx) in data.indices.iter().enumerate() {
            let mut p = idx.map(|i| positions[i as usize]);
            if t.linear.determinant() < 0.0 {
                p.swap(1, 2);
            }
            out.prims.push(Primitive {
                shape: Shape::Triangle(Triangle { p, mesh: mesh_id, index: k as u32 }),
                material: id,
                object,
            });
        }
        triangles += data.indices.len();
        let shading = !data.normals.is_empty()
            || !uvs.is_empty()
            || !data.colors.is_empty()
            || !part.tangents.is_empty();
        let mut indices = if shading { data.indices.clone() } else { Vec::new() };
        if t.linear.determinant() < 0.0 {
            for i in &mut indices {
                i.swap(1, 2);
            }
        }
        out.meshes.push(Mesh {
            normals: data.normals.iter().map(|&n| t.normal(n).normalize_or_zero()).collect(),
            uvs,
            colors: data.colors.clone(),
            indices,
            tangents: scene_tangents(&part.tangents, t),
        });
    }
    triangles
}

/// The model's tangents (xyz along increasing u, w the bitangent's sign) under the object's
/// transform: directions along the surface map by the linear part itself, and a mirroring
/// transform turns the bitangent's side over (`(Ma) x (Mb) = det(M) M^-T (a x b)`).
fn scene_tangents(tangents: &[[f32; 4]], t: &Transform) -> Vec<[f32; 4]> {
    if *t == Transform::IDENTITY {
        return tangents.to_vec();
    }
    let mirror = if t.linear.determinant() < 0.0 { -1.0 } else { 1.0 };
    tangents
        .iter()
        .map(|&[x, y, z, w]| {
            let v = t.vector(Vec3::new(x, y, z)).normalize_or_zero();
            [v.x, v.y, v.z, w * mirror]
        })
        .collect()
}

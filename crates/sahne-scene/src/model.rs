//! A glTF [`Model`] placed in a scene: its parts become triangles under the object's transform,
//! with the file's materials as physically based ones (or the object's material instead), and
//! the base colours of `material_colors` put in.

use std::collections::{BTreeMap, HashMap};

use sahne_core::material::Material;
use sahne_core::math::{Rgb, Transform, Vec2, Vec3};
use sahne_core::primitive::Primitive;
use sahne_core::shape::{Mesh, Shape, Triangle};
use sahne_io::gltf::{pbr_material, Model, PbrMaterial};

/// Where placed triangles go.
pub(crate) struct Sink<'a> {
    /// The scene's primitives.
    pub prims: &'a mut Vec<Primitive>,
    /// The scene's mesh shading data.
    pub meshes: &'a mut Vec<Mesh>,
    /// The scene's materials.
    pub materials: &'a mut Vec<Material>,
}

/// How a key of `material_colors` names a glTF material.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum MaterialKey<'a> {
    /// `#3`: the material at that index.
    Index(usize),
    /// Every material of that name.
    Name(&'a str),
}

impl<'a> MaterialKey<'a> {
    /// Reads a key: `#` and a decimal index, or a name.
    pub(crate) fn parse(key: &'a str) -> Result<MaterialKey<'a>, String> {
        if key.is_empty() {
            return Err("a material key must be a name or `#index`, found an empty key".into());
        }
        match key.strip_prefix('#') {
            None => Ok(MaterialKey::Name(key)),
            Some(n) => match n.parse::<usize>() {
                Ok(i) if n.bytes().all(|b| b.is_ascii_digit()) => Ok(MaterialKey::Index(i)),
                _ => Err(format!("`{key}`: `#` must be followed by a material index, as in `#0`")),
            },
        }
    }
}

/// The glTF material indices whose base colour `colors` (keys as [`MaterialKey`]) replace, with
/// their colours; or, for a key the model does not have, the message.
pub(crate) fn material_colors(
    model: &Model,
    colors: &BTreeMap<String, Rgb>,
) -> Result<HashMap<usize, Rgb>, (String, String)> {
    let mut out = HashMap::new();
    for (key, &c) in colors {
        let found: Vec<usize> = match MaterialKey::parse(key).map_err(|e| (key.clone(), e))? {
            MaterialKey::Index(i) if i < model.materials.len() => vec![i],
            MaterialKey::Index(_) => Vec::new(),
            MaterialKey::Name(n) => (0..model.materials.len())
                .filter(|&i| model.materials[i].name.as_deref() == Some(n))
                .collect(),
        };
        if found.is_empty() {
            return Err((key.clone(), unknown_material(key, model)));
        }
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
/// whose materials to use otherwise, and the base colours replaced by `material_colors`.
pub(crate) struct Look<'a> {
    /// The scene material that replaces every one of the file's.
    pub material: Option<u32>,
    /// The `KHR_materials_variants` variant index.
    pub variant: Option<usize>,
    /// Base colour factors (linear RGB) by glTF material index.
    pub colors: &'a HashMap<usize, Rgb>,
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
    let Look { material, variant, colors } = look;
    // one scene material per glTF material used, `None` standing for glTF's default one
    let mut mapped: HashMap<Option<usize>, u32> = HashMap::new();
    let mut triangles = 0;
    for part in &model.parts {
        if part.mesh.indices.is_empty() {
            continue;
        }
        let gltf_material = part.material_in(variant);
        let pbr = gltf_material.and_then(|i| model.materials.get(i));
        let id = match material {
            Some(id) => id,
            None => *mapped.entry(gltf_material).or_insert_with(|| {
                let recoloured =
                    gltf_material.and_then(|i| colors.get(&i)).zip(pbr).map(|(c, p)| {
                        let a = p.base_color[3];
                        PbrMaterial { base_color: [c.r, c.g, c.b, a], ..p.clone() }
                    });
                let m = match (&recoloured, pbr) {
                    (Some(p), _) | (None, Some(p)) => pbr_material(model, p),
                    (None, None) => pbr_material(model, &PbrMaterial::default()),
                };
                out.materials.push(m.into());
                out.materials.len() as u32 - 1
            }),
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

//! A glTF [`Model`] placed in a scene: its parts become triangles under the object's transform,
//! with the file's materials mapped to Whitted ones (or the object's material instead).

use std::collections::HashMap;

use sahne_core::material::Material;
use sahne_core::math::{Transform, Vec2};
use sahne_core::primitive::Primitive;
use sahne_core::shape::{Mesh, Shape, Triangle};
use sahne_io::gltf::{whitted_material, Model, PbrMaterial};

/// Where placed triangles go.
pub(crate) struct Sink<'a> {
    /// The scene's primitives.
    pub prims: &'a mut Vec<Primitive>,
    /// The scene's mesh shading data.
    pub meshes: &'a mut Vec<Mesh>,
    /// The scene's materials.
    pub materials: &'a mut Vec<Material>,
}

/// Adds the model's triangles under `t`, for scene object `object`. `material` overrides every
/// material of the file; otherwise the materials of `variant` (or the defaults) are used.
/// Returns the number of triangles added.
pub(crate) fn place_model(
    model: &Model,
    t: &Transform,
    material: Option<u32>,
    variant: Option<usize>,
    object: u32,
    out: Sink,
) -> usize {
    // one Whitted material per glTF material used, `None` standing for glTF's default one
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
                let m = match pbr {
                    Some(p) => whitted_material(model, p),
                    None => whitted_material(model, &PbrMaterial::default()),
                };
                out.materials.push(m);
                out.materials.len() as u32 - 1
            }),
        };
        // the texture coordinates the base colour texture reads
        let set = pbr.and_then(|p| p.base_color_texture.as_ref()).map_or(0, |t| t.tex_coord);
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
        let shading = !data.normals.is_empty() || !uvs.is_empty() || !data.colors.is_empty();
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
        });
    }
    triangles
}

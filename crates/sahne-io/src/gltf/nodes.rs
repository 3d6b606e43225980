//! The scene's node hierarchy walked: meshes become parts in scene space, lights and cameras
//! are placed.

use gltf::accessor::{DataType as D, Dimensions as N};
use gltf::mesh::Mode;
use sahne_core::math::{Mat3, Rgb, Vec2, Vec3};

use std::collections::HashMap;
use std::sync::Arc;

use super::data::{check_accessor, Source};
use super::model::{LightKind, Model, ModelCamera, ModelLight, Part, PartOrigin, Projection};
use super::rig::{Instance, RestPrimitive, RigPart};
use super::rig_read::{read_deformers, Budget};
use crate::{IoError, MeshData};

/// How deep a node hierarchy may go: deeper is taken as a cycle.
pub(crate) const MAX_DEPTH: usize = 256;

type Mat4 = glam::Mat4;

/// The root nodes of the default scene (or scene 0; or, in a file without scenes, every node
/// that is no other's child).
pub(crate) fn roots(doc: &gltf::Document) -> Vec<gltf::Node<'_>> {
    match doc.default_scene().or_else(|| doc.scenes().next()) {
        Some(scene) => scene.nodes().collect(),
        None => {
            let mut child = vec![false; doc.nodes().len()];
            for n in doc.nodes() {
                for c in n.children() {
                    child[c.index()] = true;
                }
            }
            doc.nodes().filter(|n| !child[n.index()]).collect()
        }
    }
}

/// What the walk keeps for posing the model later (see [`super::rig`]).
pub(crate) struct RigWalk<'a> {
    /// The node instances, in walk order.
    pub instances: Vec<Instance>,
    /// One per part.
    pub parts: Vec<RigPart>,
    /// The rest data of each (mesh, primitive) read so far, shared by its instances.
    cache: HashMap<(usize, usize), Arc<RestPrimitive>>,
    /// What the deformers may still read without bytes behind it.
    budget: &'a mut Budget,
}

impl<'a> RigWalk<'a> {
    /// An empty one, reading within `budget`.
    pub fn new(budget: &'a mut Budget) -> Self {
        RigWalk { instances: Vec::new(), parts: Vec::new(), cache: HashMap::new(), budget }
    }
}

/// Walks the `roots` (see [`roots`]), whose expansion [`super::expand::check`] has bounded;
/// with `rig`, also keeps what posing needs.
pub(crate) fn walk(
    roots: Vec<gltf::Node>,
    buffers: &[Vec<u8>],
    src: &Source,
    model: &mut Model,
    rig: Option<&mut RigWalk>,
) -> Result<(), IoError> {
    let mut w = Walker { buffers, src, model, path: Vec::new(), rig };
    for n in roots {
        w.node(&n, Mat4::IDENTITY, None)?;
    }
    Ok(())
}

struct Walker<'a, 'b, 'r> {
    buffers: &'a [Vec<u8>],
    src: &'a Source<'b>,
    model: &'a mut Model,
    path: Vec<usize>,
    rig: Option<&'a mut RigWalk<'r>>,
}

impl Walker<'_, '_, '_> {
    fn node(&mut self, n: &gltf::Node, parent: Mat4, up: Option<usize>) -> Result<(), IoError> {
        if self.path.contains(&n.index()) || self.path.len() > MAX_DEPTH {
            return Err(self.src.error(format!(
                "nodes[{}] is its own ancestor: the node hierarchy has a cycle",
                n.index()
            )));
        }
        let local = Mat4::from_cols_array_2d(&n.transform().matrix());
        let world = parent * local;
        if !world.is_finite() {
            return Err(self
                .src
                .error(format!("nodes[{}]: its transform is not finite", n.index())));
        }
        self.path.push(n.index());
        let instance = self.rig.as_deref_mut().map(|r| {
            r.instances.push(Instance { node: n.index(), parent: up });
            r.instances.len() - 1
        });
        if let Some(mesh) = n.mesh() {
            for p in mesh.primitives() {
                let what = format!("meshes[{}].primitives[{}]", mesh.index(), p.index());
                let origin = PartOrigin {
                    node: Some(n.index()),
                    node_name: n.name().map(str::to_string),
                    mesh: Some(mesh.index()),
                    mesh_name: mesh.name().map(str::to_string),
                    primitive: p.index(),
                };
                if let Some((part, rest)) =
                    self.primitive(&p, (mesh.index(), p.index()), &world, &what, origin)?
                {
                    self.model.parts.push(part);
                    if let (Some(r), Some(instance)) = (self.rig.as_deref_mut(), instance) {
                        let skin = n.skin().map(|s| s.index()).filter(|_| !rest.joints.is_empty());
                        r.parts.push(RigPart { instance, skin, rest });
                    }
                }
            }
        }
        if let Some(l) = n.light() {
            self.model.lights.push(light(&l, &world));
        }
        if let Some(c) = n.camera() {
            self.model.cameras.push(camera(&c, n, &world));
        }
        for c in n.children() {
            self.node(&c, world, instance)?;
        }
        self.path.pop();
        Ok(())
    }

    fn primitive(
        &mut self,
        p: &gltf::Primitive,
        key: (usize, usize),
        world: &Mat4,
        what: &str,
        origin: PartOrigin,
    ) -> Result<Option<(Part, Arc<RestPrimitive>)>, IoError> {
        let mode = p.mode();
        if matches!(mode, Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip) {
            self.model.warnings.push(format!("{what}: {mode:?} primitives are not rendered"));
            return Ok(None);
        }
        let Some(pos) = p.get(&gltf::Semantic::Positions) else {
            self.model.warnings.push(format!("{what}: no POSITION attribute, skipped"));
            return Ok(None);
        };
        let (src, buffers) = (self.src, self.buffers);
        let check = |attr: &str, a: &gltf::Accessor, t: &[(D, N)]| {
            check_accessor(&format!("{what}.attributes.{attr}"), a, t, buffers, src)
        };
        check("POSITION", &pos, &[(D::F32, N::Vec3)])?;
        let uv_types = [(D::F32, N::Vec2), (D::U8, N::Vec2), (D::U16, N::Vec2)];
        let color_types = [
            (D::F32, N::Vec3),
            (D::U8, N::Vec3),
            (D::U16, N::Vec3),
            (D::F32, N::Vec4),
            (D::U8, N::Vec4),
            (D::U16, N::Vec4),
        ];
        let normals_acc = p.get(&gltf::Semantic::Normals);
        if let Some(a) = &normals_acc {
            check("NORMAL", a, &[(D::F32, N::Vec3)])?;
        }
        for set in 0..2 {
            if let Some(a) = p.get(&gltf::Semantic::TexCoords(set)) {
                check(&format!("TEXCOORD_{set}"), &a, &uv_types)?;
            }
        }
        if let Some(a) = p.get(&gltf::Semantic::Colors(0)) {
            check("COLOR_0", &a, &color_types)?;
        }
        if let Some(a) = p.get(&gltf::Semantic::Tangents) {
            check("TANGENT", &a, &[(D::F32, N::Vec4)])?;
        }
        if let Some(a) = p.indices() {
            let types = [(D::U8, N::Scalar), (D::U16, N::Scalar), (D::U32, N::Scalar)];
            check_accessor(&format!("{what}.indices"), &a, &types, buffers, src)?;
        }
        let reader = p.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
        let unreadable = |attr: &str| src.error(format!("{what}: cannot read {attr}"));
        let local: Vec<Vec3> = reader
            .read_positions()
            .ok_or_else(|| unreadable("POSITION"))?
            .map(Vec3::from)
            .collect();
        let n = local.len();
        if local.iter().any(|v| !v.is_finite()) {
            return Err(src.error(format!("{what}: a POSITION is not a finite number")));
        }
        let mut mesh = MeshData {
            positions: local.iter().map(|&v| world.transform_point3(v)).collect(),
            ..MeshData::default()
        };
        let normal_matrix = Mat3::from_mat4(*world).inverse().transpose();
        let mut local_normals = Vec::new();
        if normals_acc.is_some() {
            local_normals = reader
                .read_normals()
                .ok_or_else(|| unreadable("NORMAL"))?
                .map(Vec3::from)
                .collect();
            same_count(src, what, "NORMAL", local_normals.len(), n)?;
            mesh.normals =
                local_normals.iter().map(|&v| (normal_matrix * v).normalize_or_zero()).collect();
        }
        // glTF: without NORMAL the tangents are ignored
        let mut local_tangents: Vec<[f32; 4]> = match reader.read_tangents() {
            Some(r) if normals_acc.is_some() => r.collect(),
            _ => Vec::new(),
        };
        let mut tangents =
            super::tangents::to_scene(local_tangents.iter().copied(), &Mat3::from_mat4(*world));
        if !tangents.is_empty() {
            same_count(src, what, "TANGENT", tangents.len(), n)?;
        }
        let uv_set = |set: u32| -> Result<Vec<Vec2>, IoError> {
            match reader.read_tex_coords(set) {
                None => Ok(Vec::new()),
                Some(r) => {
                    let uvs: Vec<Vec2> = r.into_f32().map(|[u, v]| Vec2::new(u, 1.0 - v)).collect();
                    same_count(src, what, &format!("TEXCOORD_{set}"), uvs.len(), n)?;
                    Ok(uvs)
                }
            }
        };
        mesh.uvs = uv_set(0)?;
        let uvs1 = uv_set(1)?;
        if let Some(r) = reader.read_colors(0) {
            let colors: Vec<Rgb> = r.into_rgb_f32().map(|[r, g, b]| Rgb::new(r, g, b)).collect();
            same_count(src, what, "COLOR_0", colors.len(), n)?;
            mesh.colors = colors;
        }
        let indices: Vec<u32> = match reader.read_indices() {
            Some(r) => r.into_u32().collect(),
            None => (0..n as u32).collect(),
        };
        if let Some(&bad) = indices.iter().find(|&&i| i as usize >= n) {
            return Err(src.error(format!(
                "{what}.indices: index {bad} is out of range (the primitive has {n} vertices)"
            )));
        }
        let local_triangles = triangles(mode, &indices);
        // glTF: a primitive with a normal map and no TANGENT gets MikkTSpace tangents, made from
        // its own positions, normals and texture coordinates, before it is placed
        if tangents.is_empty() && !mesh.uvs.is_empty() && needs_tangents(&p.material()) {
            let t =
                super::tangents::mikktspace(&local, &local_normals, &mesh.uvs, &local_triangles);
            tangents = super::tangents::to_scene(t.iter().copied(), &Mat3::from_mat4(*world));
            local_tangents = t;
        }
        // a mirroring transform turns the triangles over: keep them counter-clockwise
        let flip = world.determinant() < 0.0;
        mesh.indices = local_triangles
            .iter()
            .map(|&[a, b, c]| if flip { [a, c, b] } else { [a, b, c] })
            .collect();
        let mut variant_materials = Vec::new();
        for m in p.mappings() {
            if let Some(mat) = m.material().index() {
                for &v in m.variants() {
                    variant_materials.push((v as usize, mat));
                }
            }
        }
        let material = p.material().index();
        let name = origin.node_name.clone().or_else(|| origin.mesh_name.clone());
        let part = Part { name, mesh, uvs1, tangents, material, variant_materials, origin };
        let rest = match self.rig.as_deref_mut() {
            None => Arc::new(RestPrimitive::default()),
            Some(r) => {
                let rest = r.cache.entry(key).or_insert_with(|| {
                    let w = &mut self.model.warnings;
                    let d = read_deformers(p, what, n, buffers, src, r.budget, w);
                    Arc::new(RestPrimitive {
                        positions: local,
                        normals: local_normals,
                        tangents: local_tangents,
                        triangles: local_triangles,
                        targets: d.targets,
                        joints: d.joints,
                        weights: d.weights,
                    })
                });
                rest.clone()
            }
        };
        Ok(Some((part, rest)))
    }
}

fn same_count(src: &Source, what: &str, attr: &str, found: usize, n: usize) -> Result<(), IoError> {
    if found != n {
        return Err(src.error(format!(
            "{what}.attributes.{attr} has {found} elements, but POSITION has {n}"
        )));
    }
    Ok(())
}

/// The triangles of a triangle list, strip or fan.
fn triangles(mode: Mode, idx: &[u32]) -> Vec<[u32; 3]> {
    match mode {
        Mode::TriangleStrip => (2..idx.len())
            .map(|i| {
                // every other triangle of a strip is wound the other way
                if i % 2 == 0 {
                    [idx[i - 2], idx[i - 1], idx[i]]
                } else {
                    [idx[i - 1], idx[i - 2], idx[i]]
                }
            })
            .collect(),
        Mode::TriangleFan => (2..idx.len()).map(|i| [idx[0], idx[i - 1], idx[i]]).collect(),
        _ => idx.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
    }
}

fn light(l: &gltf::khr_lights_punctual::Light, world: &Mat4) -> ModelLight {
    use gltf::khr_lights_punctual::Kind;
    let kind = match l.kind() {
        Kind::Directional => LightKind::Directional,
        Kind::Point => LightKind::Point,
        Kind::Spot { inner_cone_angle, outer_cone_angle } => {
            LightKind::Spot { inner_cone_angle, outer_cone_angle }
        }
    };
    let [r, g, b] = l.color();
    ModelLight {
        name: l.name().map(str::to_string),
        kind,
        color: Rgb::new(r, g, b),
        intensity: l.intensity(),
        range: l.range(),
        position: world.transform_point3(Vec3::ZERO),
        direction: world.transform_vector3(-Vec3::Z).try_normalize().unwrap_or(-Vec3::Y),
    }
}

fn camera(c: &gltf::Camera, n: &gltf::Node, world: &Mat4) -> ModelCamera {
    let projection = match c.projection() {
        gltf::camera::Projection::Perspective(p) => {
            Projection::Perspective { yfov: p.yfov(), aspect_ratio: p.aspect_ratio() }
        }
        gltf::camera::Projection::Orthographic(o) => {
            Projection::Orthographic { xmag: o.xmag(), ymag: o.ymag() }
        }
    };
    ModelCamera {
        name: c.name().map(str::to_string),
        node_name: n.name().map(str::to_string),
        position: world.transform_point3(Vec3::ZERO),
        forward: world.transform_vector3(-Vec3::Z).try_normalize().unwrap_or(-Vec3::Z),
        up: world.transform_vector3(Vec3::Y).try_normalize().unwrap_or(Vec3::Y),
        projection,
    }
}

/// Whether material `m` reads a tangent frame: a normal map, a clear coat's normal map, or
/// anisotropy.
fn needs_tangents(m: &gltf::Material) -> bool {
    let clearcoat_normal = m
        .extension_value("KHR_materials_clearcoat")
        .is_some_and(|e| e.get("clearcoatNormalTexture").is_some());
    m.normal_texture().is_some()
        || clearcoat_normal
        || m.extension_value("KHR_materials_anisotropy").is_some()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MemoryResolver;
    use serde_json::json;

    /// Mesh 0 (`tri`, two primitives of one triangle each) placed by node 0 (`left`) and by
    /// node 2 (no name), a child of node 1 (`holder`, no mesh); mesh 1 (no name) by node 3.
    fn provenance_file() -> (Vec<u8>, MemoryResolver) {
        let mut bin = Vec::new();
        for v in [0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0] {
            bin.extend_from_slice(&v.to_le_bytes());
        }
        let prim = |m: u32| json!({ "attributes": { "POSITION": 0 }, "material": m });
        let doc = json!({
            "asset": { "version": "2.0" },
            "scene": 0,
            "scenes": [{ "nodes": [0, 1, 3] }],
            "nodes": [
                { "name": "left", "mesh": 0 },
                { "name": "holder", "children": [2] },
                { "mesh": 0, "translation": [2, 0, 0] },
                { "mesh": 1 }
            ],
            "meshes": [{ "name": "tri", "primitives": [prim(0), prim(1)] }, { "primitives": [prim(0)] }],
            "materials": [{ "name": "a" }, { "name": "b" }],
            "buffers": [{ "uri": "t.bin", "byteLength": 36 }],
            "bufferViews": [{ "buffer": 0, "byteLength": 36 }],
            "accessors": [{ "bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 0] }]
        });
        let mut assets = MemoryResolver::new();
        assets.insert("t.bin", bin);
        (serde_json::to_vec(&doc).unwrap(), assets)
    }

    #[test]
    fn each_part_knows_the_node_mesh_and_primitive_it_came_from() {
        let (bytes, assets) = provenance_file();
        let m = crate::gltf::import_gltf(&bytes, "p.gltf", &assets).unwrap();
        let got: Vec<_> = m
            .parts
            .iter()
            .map(|p| {
                let o = &p.origin;
                (o.node, o.node_name.as_deref(), o.mesh, o.mesh_name.as_deref(), o.primitive)
            })
            .collect();
        assert_eq!(
            got,
            vec![
                (Some(0), Some("left"), Some(0), Some("tri"), 0),
                (Some(0), Some("left"), Some(0), Some("tri"), 1),
                (Some(2), None, Some(0), Some("tri"), 0),
                (Some(2), None, Some(0), Some("tri"), 1),
                (Some(3), None, Some(1), None, 0),
            ]
        );
        let names: Vec<_> = m.parts.iter().map(|p| p.name.as_deref()).collect();
        assert_eq!(names, vec![Some("left"), Some("left"), Some("tri"), Some("tri"), None]);
        assert_eq!(m.parts[1].material, Some(1));
        assert_eq!(m.parts[2].mesh.positions[0], Vec3::new(2.0, 0.0, 0.0), "placed by node 2");
    }

    #[test]
    fn strips_and_fans_become_counter_clockwise_triangles() {
        let s = triangles(Mode::TriangleStrip, &[0, 1, 2, 3, 4]);
        assert_eq!(s, vec![[0, 1, 2], [2, 1, 3], [2, 3, 4]]);
        let f = triangles(Mode::TriangleFan, &[0, 1, 2, 3]);
        assert_eq!(f, vec![[0, 1, 2], [0, 2, 3]]);
        assert!(triangles(Mode::Triangles, &[0, 1]).is_empty());
    }
}

//! What posing a model at a time of one of its animations needs, kept beside its rest-pose
//! triangles: the node hierarchy (each node's rest transform, each instance's parent), each
//! part's vertices in its mesh's own space with their morph targets and skin weights, and the
//! skins. [`pose`] re-evaluates the hierarchy with the animation's values and places every part
//! again; nothing is read from the file a second time.

use std::sync::Arc;

use sahne_core::math::{Mat3, Vec3};

use super::anim::{AnimTarget, Animation};
use super::model::Model;

type Mat4 = glam::Mat4;
type Quat = glam::Quat;

/// The posing data of a model with animations (see [`Model::rig`]).
#[derive(Clone, Debug, Default)]
pub struct Rig {
    /// By glTF node index.
    pub(crate) nodes: Vec<RigNode>,
    /// The node instances of the scene in the order they were walked (a parent before its
    /// children).
    pub(crate) instances: Vec<Instance>,
    /// By part index of the model.
    pub(crate) parts: Vec<RigPart>,
    /// By glTF skin index; `None` where the skin could not be read (a warning says why).
    pub(crate) skins: Vec<Option<RigSkin>>,
}

/// A node at rest.
#[derive(Clone, Debug)]
pub(crate) struct RigNode {
    /// Its local transform as the file gives it (the import placed the rest pose with it).
    pub matrix: Mat4,
    /// The same as translation, rotation and scale, which animation channels replace.
    pub trs: (Vec3, Quat, Vec3),
    /// The default morph weights of its mesh (the node's, else the mesh's, else zeros).
    pub weights: Vec<f32>,
}

/// One node instance: a path from a root to a node.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Instance {
    /// The glTF node index.
    pub node: usize,
    /// The parent's instance index, `None` for a root.
    pub parent: Option<usize>,
}

/// A part's posing data.
#[derive(Clone, Debug)]
pub(crate) struct RigPart {
    /// The instance of the node that places the mesh.
    pub instance: usize,
    /// The skin the node uses, if any (and if the primitive has JOINTS_0 and WEIGHTS_0).
    pub skin: Option<usize>,
    /// The primitive's vertices in mesh space, shared by every instance of the mesh.
    pub rest: Arc<RestPrimitive>,
}

/// A primitive's vertices in its mesh's own space, as the file gives them.
#[derive(Clone, Debug, Default)]
pub(crate) struct RestPrimitive {
    /// POSITION.
    pub positions: Vec<Vec3>,
    /// NORMAL, or empty.
    pub normals: Vec<Vec3>,
    /// TANGENT (or MikkTSpace's), xyz and the bitangent sign, or empty.
    pub tangents: Vec<[f32; 4]>,
    /// The triangles before a mirroring transform turns them over.
    pub triangles: Vec<[u32; 3]>,
    /// Morph targets: displacements of positions, normals and tangents (each empty or one per
    /// vertex).
    pub targets: Vec<MorphTarget>,
    /// JOINTS_0 (indices into the skin's joints, checked against the skin when posed) and
    /// WEIGHTS_0; both empty or one per vertex.
    pub joints: Vec<[u16; 4]>,
    /// WEIGHTS_0.
    pub weights: Vec<[f32; 4]>,
}

/// One morph target's displacements.
#[derive(Clone, Debug, Default)]
pub(crate) struct MorphTarget {
    /// Position displacements, or empty.
    pub positions: Vec<Vec3>,
    /// Normal displacements, or empty.
    pub normals: Vec<Vec3>,
    /// Tangent (xyz) displacements, or empty.
    pub tangents: Vec<Vec3>,
}

/// A skin: its joints and their inverse bind matrices.
#[derive(Clone, Debug)]
pub(crate) struct RigSkin {
    /// The glTF node index of each joint.
    pub joints: Vec<usize>,
    /// One per joint (identity where the file gives none).
    pub inverse_bind: Vec<Mat4>,
}

/// The model posed at `time` seconds of `animation` (an index into [`Model::animations`]): the
/// parts' positions, normals and tangents recomputed, everything else as it is. A model without
/// a rig, or an index out of range, gives the model unchanged. Skinned vertices follow glTF 2.0
/// section 3.7.3 ("Skins"): `Σ w_i · G(joint_i) · IBM_i · p`, where `G` is a joint node's
/// global transform and `IBM` its inverse bind matrix (the mesh node's own transform does not
/// apply); morph targets add `Σ w_k · Δp_k` before it (section 3.7.2.2, "Morph Targets").
pub(crate) fn pose(model: &Model, animation: usize, time: f32) -> Model {
    let (Some(rig), Some(anim)) = (&model.rig, model.animations.get(animation)) else {
        return model.clone();
    };
    let posed = PosedNodes::new(rig, anim, time);
    let worlds = posed.worlds(rig);
    // a joint's global transform is that of the node's first instance
    let mut first = vec![usize::MAX; rig.nodes.len()];
    for (i, inst) in rig.instances.iter().enumerate().rev() {
        if let Some(f) = first.get_mut(inst.node) {
            *f = i;
        }
    }
    let skins: Vec<Option<Vec<Mat4>>> = rig
        .skins
        .iter()
        .map(|s| {
            let s = s.as_ref()?;
            let m = s.joints.iter().zip(&s.inverse_bind).map(|(&j, ibm)| {
                let w = first.get(j).and_then(|&i| worlds.get(i)).copied();
                w.map(|w| w * *ibm)
            });
            m.collect()
        })
        .collect();
    let mut out = model.clone();
    for (part, rp) in out.parts.iter_mut().zip(&rig.parts) {
        let world = worlds.get(rp.instance).copied().unwrap_or(Mat4::IDENTITY);
        let node = rig.instances.get(rp.instance).map_or(0, |i| i.node);
        let weights = posed.weights.get(node).map_or(&[][..], Vec::as_slice);
        let joints = rp.skin.and_then(|s| skins.get(s)).and_then(Option::as_ref);
        place(part, &rp.rest, &world, weights, joints.map(Vec::as_slice));
    }
    out
}

/// The nodes' local transforms and morph weights at one time of an animation.
struct PosedNodes {
    /// By node: the animated local transform, `None` where no channel touches it.
    locals: Vec<Option<Mat4>>,
    /// By node: the morph weights.
    weights: Vec<Vec<f32>>,
}

impl PosedNodes {
    fn new(rig: &Rig, anim: &Animation, time: f32) -> PosedNodes {
        let mut trs: Vec<Option<(Vec3, Quat, Vec3)>> = vec![None; rig.nodes.len()];
        let mut weights: Vec<Vec<f32>> = rig.nodes.iter().map(|n| n.weights.clone()).collect();
        let mut buf = Vec::new();
        for c in &anim.channels {
            let Some(node) = rig.nodes.get(c.node) else { continue };
            buf.clear();
            buf.resize(c.width, 0.0);
            c.sample(time, &mut buf);
            if c.target == AnimTarget::Weights {
                if let Some(w) = weights.get_mut(c.node) {
                    w.iter_mut().zip(&buf).for_each(|(w, &v)| *w = v);
                }
                continue;
            }
            let Some(t) = trs.get_mut(c.node) else { continue };
            let (pos, rot, scale) = t.get_or_insert(node.trs);
            let v3 = |b: &[f32]| Vec3::new(b[0], b[1], b[2]);
            match c.target {
                AnimTarget::Translation if buf.len() == 3 => *pos = v3(&buf),
                AnimTarget::Scale if buf.len() == 3 => *scale = v3(&buf),
                AnimTarget::Rotation if buf.len() == 4 => {
                    *rot = Quat::from_xyzw(buf[0], buf[1], buf[2], buf[3]).normalize()
                }
                _ => {}
            }
        }
        let locals = trs
            .into_iter()
            .map(|t| t.map(|(p, r, s)| Mat4::from_scale_rotation_translation(s, r, p)))
            .collect();
        PosedNodes { locals, weights }
    }

    /// The global transform of every instance.
    fn worlds(&self, rig: &Rig) -> Vec<Mat4> {
        let mut worlds: Vec<Mat4> = Vec::with_capacity(rig.instances.len());
        for inst in &rig.instances {
            let rest = rig.nodes.get(inst.node).map_or(Mat4::IDENTITY, |n| n.matrix);
            let local = self.locals.get(inst.node).copied().flatten().unwrap_or(rest);
            let parent = inst.parent.and_then(|p| worlds.get(p)).copied();
            // the same product as the import's walk, so that a part nothing moves keeps its bits
            let world = parent.unwrap_or(Mat4::IDENTITY) * local;
            worlds.push(if world.is_finite() { world } else { Mat4::IDENTITY });
        }
        worlds
    }
}

/// Puts the part's vertices where `world` (or the skin's `joints` matrices) and the morph
/// `weights` place them.
fn place(
    part: &mut super::model::Part,
    rest: &RestPrimitive,
    world: &Mat4,
    weights: &[f32],
    joints: Option<&[Mat4]>,
) {
    let morphed = weights.iter().any(|&w| w != 0.0);
    let mut positions = rest.positions.clone();
    let mut normals = rest.normals.clone();
    let mut tangents: Vec<[f32; 4]> = rest.tangents.clone();
    if morphed {
        for (t, &w) in rest.targets.iter().zip(weights) {
            for (p, d) in positions.iter_mut().zip(&t.positions) {
                *p += *d * w;
            }
            for (n, d) in normals.iter_mut().zip(&t.normals) {
                *n += *d * w;
            }
            for (tg, d) in tangents.iter_mut().zip(&t.tangents) {
                tg[0] += d.x * w;
                tg[1] += d.y * w;
                tg[2] += d.z * w;
            }
        }
    }
    let skinned =
        joints.filter(|_| !rest.joints.is_empty() && rest.weights.len() == rest.joints.len());
    let mesh = &mut part.mesh;
    let flip;
    match skinned {
        None => {
            mesh.positions = positions.iter().map(|&v| world.transform_point3(v)).collect();
            let normal_matrix = Mat3::from_mat4(*world).inverse().transpose();
            mesh.normals =
                normals.iter().map(|&v| (normal_matrix * v).normalize_or_zero()).collect();
            if !tangents.is_empty() {
                part.tangents =
                    super::tangents::to_scene(tangents.into_iter(), &Mat3::from_mat4(*world));
            }
            flip = world.determinant() < 0.0;
        }
        Some(joints) => {
            let skin_matrix = |v: usize| -> Mat4 {
                let (js, ws) = (rest.joints[v], rest.weights[v]);
                let mut m = Mat4::ZERO;
                for (&j, &w) in js.iter().zip(&ws) {
                    if w != 0.0 {
                        m += *joints.get(j as usize).unwrap_or(world) * w;
                    }
                }
                // a vertex no joint holds stays with its node
                if m == Mat4::ZERO {
                    *world
                } else {
                    m
                }
            };
            let mut out_t = Vec::with_capacity(tangents.len());
            mesh.positions = Vec::with_capacity(positions.len());
            mesh.normals = Vec::with_capacity(normals.len());
            for (v, &p) in positions.iter().enumerate() {
                let m = skin_matrix(v);
                mesh.positions.push(m.transform_point3(p));
                let m3 = Mat3::from_mat4(m);
                if let Some(&n) = normals.get(v) {
                    mesh.normals.push((m3.inverse().transpose() * n).normalize_or_zero());
                }
                if let Some(&t) = tangents.get(v) {
                    out_t.extend(super::tangents::to_scene(std::iter::once(t), &m3));
                }
            }
            if !out_t.is_empty() {
                part.tangents = out_t;
            }
            // the skin of the first joint decides the winding (a skin mirrors all or nothing)
            flip = joints.first().is_some_and(|m| m.determinant() < 0.0);
        }
    }
    if mesh.positions.iter().any(|p| !p.is_finite()) {
        // a degenerate pose (a zero scale, say): the part is left out rather than handed to the
        // renderer with non-finite vertices
        mesh.indices.clear();
        return;
    }
    mesh.indices =
        rest.triangles.iter().map(|&[a, b, c]| if flip { [a, c, b] } else { [a, b, c] }).collect();
}

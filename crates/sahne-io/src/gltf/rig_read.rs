//! Reading what posing needs from a glTF file: the animations' channels, the skins, each
//! primitive's morph targets and JOINTS_0 / WEIGHTS_0, and the nodes at rest.
//!
//! Broken animation data never stops an import (the model still renders at rest): a channel,
//! skin or morph target that cannot be read is left out with a warning that says where and why.
//! Every accessor is checked (type, byte range) before it is read, so keyframe counts are bounded
//! by the file's bytes; accessors without a bufferView (sparse only), which no bytes back, share
//! the budget [`Limits::max_unbacked_elements`](crate::Limits::max_unbacked_elements).

use gltf::accessor::{DataType as D, Dimensions as N};
use gltf::animation::util::ReadOutputs;
use gltf::animation::{Interpolation as GltfInterpolation, Property};
use sahne_core::math::Vec3;

use super::anim::{AnimTarget, Animation, Channel, Interpolation};
use super::data::{check_accessor, Source};
use super::rig::{MorphTarget, RigNode, RigSkin};
use crate::IoError;

type Mat4 = glam::Mat4;
/// JOINTS_0 and WEIGHTS_0 of a primitive, one each per vertex.
type SkinAttributes = (Vec<[u16; 4]>, Vec<[f32; 4]>);

/// What the rig's reading may still take of the elements that no bytes back.
pub(crate) struct Budget {
    /// Sparse-only elements left.
    pub unbacked: u64,
}

impl Budget {
    /// Takes `a`'s elements from the budget when no bufferView backs it; an
    /// error message when the budget is spent.
    fn take(&mut self, a: &gltf::Accessor) -> Result<(), String> {
        if a.view().is_some() {
            return Ok(());
        }
        let n = a.count() as u64;
        if n > self.unbacked {
            return Err(format!(
                "accessors[{}] has {n} elements without a bufferView, past the limit of such \
                 elements (max_unbacked_elements)",
                a.index()
            ));
        }
        self.unbacked -= n;
        Ok(())
    }
}

/// Checks and reads accessor `a` for the rig: an `IoError` turned into its message.
fn checked(
    what: &str,
    a: &gltf::Accessor,
    types: &[(D, N)],
    buffers: &[Vec<u8>],
    src: &Source,
    budget: &mut Budget,
) -> Result<(), String> {
    check_accessor(what, a, types, buffers, src).map_err(|e| match e {
        IoError::Gltf { message, .. } => message,
        e => e.to_string(),
    })?;
    budget.take(a)
}

/// The nodes at rest, by node index.
pub(crate) fn read_nodes(doc: &gltf::Document) -> Vec<RigNode> {
    doc.nodes()
        .map(|n| {
            let (t, r, s) = n.transform().decomposed();
            let targets = n
                .mesh()
                .map_or(0, |m| m.primitives().map(|p| p.morph_targets().len()).max().unwrap_or(0));
            let mut weights = vec![0.0; targets];
            let given = n.weights().or_else(|| n.mesh().and_then(|m| m.weights()));
            for (w, &g) in weights.iter_mut().zip(given.unwrap_or(&[])) {
                *w = if g.is_finite() { g } else { 0.0 };
            }
            RigNode {
                matrix: Mat4::from_cols_array_2d(&n.transform().matrix()),
                trs: (Vec3::from(t), glam::Quat::from_array(r), Vec3::from(s)),
                weights,
            }
        })
        .collect()
}

/// The skins, by skin index (`None`, with a warning, where one cannot be read).
pub(crate) fn read_skins(
    doc: &gltf::Document,
    buffers: &[Vec<u8>],
    src: &Source,
    budget: &mut Budget,
    warnings: &mut Vec<String>,
) -> Vec<Option<RigSkin>> {
    doc.skins()
        .map(|s| {
            let what = format!("skins[{}].inverseBindMatrices", s.index());
            let joints: Vec<usize> = s.joints().map(|j| j.index()).collect();
            let inverse_bind = match s.inverse_bind_matrices() {
                None => vec![Mat4::IDENTITY; joints.len()],
                Some(a) => {
                    let read = checked(&what, &a, &[(D::F32, N::Mat4)], buffers, src, budget)
                        .and_then(|()| {
                            let r = s.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
                            let m = r.read_inverse_bind_matrices().ok_or("cannot be read")?;
                            Ok(m.map(|m| Mat4::from_cols_array_2d(&m)).collect::<Vec<_>>())
                        })
                        .and_then(|m| {
                            if m.len() < joints.len() {
                                Err(format!("has {} matrices for {} joints", m.len(), joints.len()))
                            } else if m.iter().any(|m| !m.is_finite()) {
                                Err("holds a number that is not finite".into())
                            } else {
                                Ok(m)
                            }
                        });
                    match read {
                        Ok(m) => m,
                        Err(e) => {
                            warnings.push(format!("{what}: {e}; the skin is not posed"));
                            return None;
                        }
                    }
                }
            };
            Some(RigSkin { joints, inverse_bind })
        })
        .collect()
}

/// A primitive's morph targets and JOINTS_0 / WEIGHTS_0, for its `n` vertices; what cannot be
/// read is left out with a warning.
pub(crate) struct Deformers {
    /// The morph targets (all or none).
    pub targets: Vec<MorphTarget>,
    /// JOINTS_0, or empty.
    pub joints: Vec<[u16; 4]>,
    /// WEIGHTS_0, or empty (empty whenever `joints` is).
    pub weights: Vec<[f32; 4]>,
}

/// Reads the primitive `p`'s deformers (see [`Deformers`]); `what` names it in warnings.
pub(crate) fn read_deformers(
    p: &gltf::Primitive,
    what: &str,
    n: usize,
    buffers: &[Vec<u8>],
    src: &Source,
    budget: &mut Budget,
    warnings: &mut Vec<String>,
) -> Deformers {
    let reader = p.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
    let vec3 = [(D::F32, N::Vec3)];
    let mut targets = Vec::new();
    let mut read_targets = || -> Result<(), String> {
        for (k, (t, r)) in p.morph_targets().zip(reader.read_morph_targets()).enumerate() {
            let mut target = MorphTarget::default();
            let attrs =
                [("POSITION", t.positions()), ("NORMAL", t.normals()), ("TANGENT", t.tangents())];
            for (name, a) in &attrs {
                if let Some(a) = a {
                    let w = format!("{what}.targets[{k}].{name}");
                    checked(&w, a, &vec3, buffers, src, budget)?;
                    if a.count() != n {
                        return Err(format!("{w} has {} elements for {n} vertices", a.count()));
                    }
                }
            }
            let v = |it: Option<gltf::accessor::Iter<[f32; 3]>>| -> Vec<Vec3> {
                it.map_or(Vec::new(), |it| it.map(Vec3::from).collect())
            };
            let (pos, nor, tan) = r;
            target.positions = v(pos);
            target.normals = v(nor);
            target.tangents = v(tan);
            let all = [&target.positions, &target.normals, &target.tangents];
            if all.iter().any(|d| d.iter().any(|d| !d.is_finite())) {
                return Err(format!("{what}.targets[{k}] holds a number that is not finite"));
            }
            targets.push(target);
        }
        Ok(())
    };
    if let Err(e) = read_targets() {
        warnings.push(format!("{e}; the morph targets are not used"));
        targets.clear();
    }
    let mut skin = || -> Result<SkinAttributes, String> {
        let (Some(j), Some(w)) =
            (p.get(&gltf::Semantic::Joints(0)), p.get(&gltf::Semantic::Weights(0)))
        else {
            return Ok((Vec::new(), Vec::new()));
        };
        let jw = format!("{what}.attributes.JOINTS_0");
        checked(&jw, &j, &[(D::U8, N::Vec4), (D::U16, N::Vec4)], buffers, src, budget)?;
        let ww = format!("{what}.attributes.WEIGHTS_0");
        let wt = [(D::F32, N::Vec4), (D::U8, N::Vec4), (D::U16, N::Vec4)];
        checked(&ww, &w, &wt, buffers, src, budget)?;
        let joints: Vec<[u16; 4]> =
            reader.read_joints(0).ok_or("cannot read JOINTS_0")?.into_u16().collect();
        let weights: Vec<[f32; 4]> =
            reader.read_weights(0).ok_or("cannot read WEIGHTS_0")?.into_f32().collect();
        if joints.len() != n || weights.len() != n {
            return Err(format!("{jw} and WEIGHTS_0 must have one element per vertex ({n})"));
        }
        if weights.iter().flatten().any(|w| !w.is_finite()) {
            return Err(format!("{ww} holds a number that is not finite"));
        }
        Ok((joints, weights))
    };
    let (joints, weights) = skin().unwrap_or_else(|e| {
        warnings.push(format!("{e}; the primitive is not skinned"));
        (Vec::new(), Vec::new())
    });
    Deformers { targets, joints, weights }
}

/// The file's animations, by animation index: each channel that can be read (the others named
/// in `warnings`).
pub(crate) fn read_animations(
    doc: &gltf::Document,
    buffers: &[Vec<u8>],
    src: &Source,
    budget: &mut Budget,
    warnings: &mut Vec<String>,
) -> Vec<Animation> {
    doc.animations()
        .map(|a| {
            let mut channels = Vec::new();
            for c in a.channels() {
                let what = format!("animations[{}].channels[{}]", a.index(), c.index());
                match read_channel(&c, &what, buffers, src, budget) {
                    Ok(ch) => channels.push(ch),
                    Err(e) => warnings.push(format!("{what}: {e}; the channel is left out")),
                }
            }
            Animation { name: a.name().map(str::to_string), channels }
        })
        .collect()
}

fn read_channel(
    c: &gltf::animation::Channel,
    what: &str,
    buffers: &[Vec<u8>],
    src: &Source,
    budget: &mut Budget,
) -> Result<Channel, String> {
    let sampler = c.sampler();
    let node = c.target().node();
    let (input, output) = (sampler.input(), sampler.output());
    let swhat = format!("{what}: its sampler's");
    checked(&format!("{swhat} input"), &input, &[(D::F32, N::Scalar)], buffers, src, budget)?;
    let unit = [D::F32, D::I8, D::U8, D::I16, D::U16];
    let (target, types): (AnimTarget, Vec<(D, N)>) = match c.target().property() {
        Property::Translation => (AnimTarget::Translation, vec![(D::F32, N::Vec3)]),
        Property::Scale => (AnimTarget::Scale, vec![(D::F32, N::Vec3)]),
        Property::Rotation => (AnimTarget::Rotation, unit.map(|d| (d, N::Vec4)).to_vec()),
        Property::MorphTargetWeights => {
            (AnimTarget::Weights, unit.map(|d| (d, N::Scalar)).to_vec())
        }
    };
    checked(&format!("{swhat} output"), &output, &types, buffers, src, budget)?;
    let interpolation = match sampler.interpolation() {
        GltfInterpolation::Step => Interpolation::Step,
        GltfInterpolation::Linear => Interpolation::Linear,
        GltfInterpolation::CubicSpline => Interpolation::CubicSpline,
    };
    let reader = c.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
    let times: Vec<f32> = reader.read_inputs().ok_or("cannot read the input")?.collect();
    if times.iter().any(|t| !t.is_finite()) || times.windows(2).any(|w| w[1] < w[0]) {
        return Err("the keyframe times must be finite and increasing".into());
    }
    let values: Vec<f32> = match reader.read_outputs().ok_or("cannot read the output")? {
        ReadOutputs::Translations(it) | ReadOutputs::Scales(it) => it.flatten().collect(),
        ReadOutputs::Rotations(r) => r.into_f32().flatten().collect(),
        ReadOutputs::MorphTargetWeights(w) => w.into_f32().collect(),
    };
    if values.iter().any(|v| !v.is_finite()) {
        return Err("an output value is not finite".into());
    }
    let per_key = if interpolation == Interpolation::CubicSpline { 3 } else { 1 };
    let elements = times.len() * per_key;
    let width = match target {
        AnimTarget::Translation | AnimTarget::Scale => 3,
        AnimTarget::Rotation => 4,
        AnimTarget::Weights => {
            let targets = node
                .mesh()
                .map_or(0, |m| m.primitives().map(|p| p.morph_targets().len()).max().unwrap_or(0));
            if targets == 0 {
                return Err(format!(
                    "animates the morph weights of nodes[{}], whose mesh has no morph targets",
                    node.index()
                ));
            }
            targets
        }
    };
    if values.len() != elements * width {
        return Err(format!(
            "its output has {} values for {} keyframes ({} expected, {width} a value{})",
            values.len(),
            times.len(),
            elements * width,
            if per_key == 3 { ", in-tangent, value and out-tangent for each key" } else { "" }
        ));
    }
    Ok(Channel { node: node.index(), target, interpolation, times, values, width })
}

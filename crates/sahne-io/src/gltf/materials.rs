//! glTF materials as their files give them, and the images they use, decoded once each.

use std::collections::HashMap;
use std::sync::Arc;

use gltf::texture::WrappingMode;
use sahne_core::math::{Affine2, Mat3, Vec2};
use sahne_core::texture::{UvMap, Wrap};

use super::data::{view_bytes, Source};
use super::extensions::{color3, num, transform_of, ExtensionReader};
use super::model::{AlphaMode, PbrMaterial, TextureRef};
use crate::{decode_texture_with_stats_and_limits, DecodedTexture, IoError};

pub(crate) fn wrap(w: WrappingMode) -> Wrap {
    match w {
        WrappingMode::ClampToEdge => Wrap::Clamp,
        WrappingMode::MirroredRepeat => Wrap::Mirror,
        WrappingMode::Repeat => Wrap::Repeat,
    }
}

/// The map of Sahne (u, v) (v up) to image (u, v) for a `KHR_texture_transform` of `offset`,
/// `rotation` (radians) and `scale`, which acts on glTF's (u, v) (v down):
/// `flip * translation * rotation * scale * flip`, with the extension's matrices.
pub fn texture_transform_map(offset: [f32; 2], rotation: f32, scale: [f32; 2]) -> Affine2 {
    let (s, c) = rotation.sin_cos();
    // rotation turns the UVs counter-clockwise as seen in the image (v down), which is
    // clockwise in (u, v) axes: TextureTransformTest's rotation marker is green with this
    let m = Mat3::from_translation(Vec2::from(offset))
        * Mat3::from_cols_array(&[c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0])
        * Mat3::from_scale(Vec2::from(scale));
    let flip = Mat3::from_cols_array(&[1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 1.0]);
    Affine2::from_mat3(flip * m * flip)
}

fn texture_ref(info: &gltf::texture::Info) -> TextureRef {
    let t = info.texture();
    let sampler = t.sampler();
    let (matrix, tex_coord) = match info.texture_transform() {
        Some(tt) => (
            texture_transform_map(tt.offset(), tt.rotation(), tt.scale()),
            tt.tex_coord().unwrap_or(info.tex_coord()),
        ),
        None => (Affine2::IDENTITY, info.tex_coord()),
    };
    TextureRef {
        image: t.source().index(),
        tex_coord,
        map: UvMap { matrix, wrap: [wrap(sampler.wrap_s()), wrap(sampler.wrap_t())] },
    }
}

/// The normal texture with its scale and `KHR_texture_transform` (which the `gltf` crate
/// keeps as raw JSON on normal textures).
fn normal_ref(n: &gltf::material::NormalTexture) -> (TextureRef, f32) {
    let t = n.texture();
    let (matrix, set) = match n.extension_value("KHR_texture_transform") {
        Some(tt) => transform_of(tt),
        None => (Affine2::IDENTITY, None),
    };
    let r = TextureRef {
        image: t.source().index(),
        tex_coord: set.unwrap_or(n.tex_coord()),
        map: UvMap { matrix, wrap: [wrap(t.sampler().wrap_s()), wrap(t.sampler().wrap_t())] },
    };
    let scale = n.scale();
    (r, if scale.is_finite() { scale } else { 1.0 })
}

/// The material's parameters as the file gives them (`index` its place in `materials`);
/// what it leaves out of the extensions' JSON goes to `warnings`.
pub(crate) fn read_material(
    doc: &gltf::Document,
    m: &gltf::Material,
    index: usize,
    warnings: &mut Vec<String>,
) -> PbrMaterial {
    let pbr = m.pbr_metallic_roughness();
    let base = pbr.base_color_factor();
    let strength = m.emissive_strength().unwrap_or(1.0);
    let (transmission, transmission_texture) = m.transmission().map_or((0.0, None), |t| {
        (t.transmission_factor(), t.transmission_texture().as_ref().map(texture_ref))
    });
    let (normal_texture, normal_scale) = match m.normal_texture() {
        Some(n) => {
            let (t, s) = normal_ref(&n);
            (Some(t), s)
        }
        None => (None, 1.0),
    };
    let volume = m.volume();
    let mut ext = ExtensionReader { doc, place: format!("materials[{index}]"), warnings };
    let mut out = PbrMaterial {
        name: m.name().map(str::to_string),
        base_color: base,
        base_color_texture: pbr.base_color_texture().as_ref().map(texture_ref),
        metallic: pbr.metallic_factor(),
        roughness: pbr.roughness_factor(),
        metallic_roughness_texture: pbr.metallic_roughness_texture().as_ref().map(texture_ref),
        emissive: m.emissive_factor().map(|e| e * strength),
        emissive_texture: m.emissive_texture().as_ref().map(texture_ref),
        alpha_mode: match m.alpha_mode() {
            gltf::material::AlphaMode::Opaque => AlphaMode::Opaque,
            gltf::material::AlphaMode::Mask => AlphaMode::Mask,
            gltf::material::AlphaMode::Blend => AlphaMode::Blend,
        },
        alpha_cutoff: m.alpha_cutoff().unwrap_or(0.5),
        double_sided: m.double_sided(),
        transmission,
        transmission_texture,
        ior: m.ior().unwrap_or(1.5),
        thickness: volume.as_ref().map_or(0.0, |v| v.thickness_factor()),
        thickness_texture: volume
            .as_ref()
            .and_then(|v| v.thickness_texture())
            .as_ref()
            .map(texture_ref),
        attenuation_color: volume.as_ref().map_or([1.0; 3], |v| v.attenuation_color()),
        attenuation_distance: volume.as_ref().map_or(f32::INFINITY, |v| v.attenuation_distance()),
        unlit: m.unlit(),
        normal_texture,
        normal_scale,
        ..PbrMaterial::default()
    };
    if let Some(e) = m.extension_value("KHR_materials_specular") {
        let name = "KHR_materials_specular";
        out.specular = num(e, "specularFactor", 1.0);
        out.specular_texture = ext.tex(e, name, "specularTexture");
        out.specular_color = color3(e, "specularColorFactor", [1.0; 3]);
        out.specular_color_texture = ext.tex(e, name, "specularColorTexture");
    }
    if let Some(e) = m.extension_value("KHR_materials_sheen") {
        let name = "KHR_materials_sheen";
        out.sheen_color = color3(e, "sheenColorFactor", [0.0; 3]);
        out.sheen_color_texture = ext.tex(e, name, "sheenColorTexture");
        out.sheen_roughness = num(e, "sheenRoughnessFactor", 0.0);
        out.sheen_roughness_texture = ext.tex(e, name, "sheenRoughnessTexture");
    }
    if let Some(e) = m.extension_value("KHR_materials_clearcoat") {
        let name = "KHR_materials_clearcoat";
        out.clearcoat = num(e, "clearcoatFactor", 0.0);
        out.clearcoat_texture = ext.tex(e, name, "clearcoatTexture");
        out.clearcoat_roughness = num(e, "clearcoatRoughnessFactor", 0.0);
        out.clearcoat_roughness_texture = ext.tex(e, name, "clearcoatRoughnessTexture");
        if let Some((t, s)) = ext.texture(e, name, "clearcoatNormalTexture") {
            out.clearcoat_normal_texture = Some(t);
            out.clearcoat_normal_scale = s;
        }
    }
    if let Some(e) = m.extension_value("KHR_materials_iridescence") {
        let name = "KHR_materials_iridescence";
        out.iridescence = num(e, "iridescenceFactor", 0.0);
        out.iridescence_texture = ext.tex(e, name, "iridescenceTexture");
        out.iridescence_ior = num(e, "iridescenceIor", 1.3);
        out.iridescence_thickness = [
            num(e, "iridescenceThicknessMinimum", 100.0),
            num(e, "iridescenceThicknessMaximum", 400.0),
        ];
        out.iridescence_thickness_texture = ext.tex(e, name, "iridescenceThicknessTexture");
    }
    if let Some(e) = m.extension_value("KHR_materials_anisotropy") {
        let name = "KHR_materials_anisotropy";
        out.anisotropy = num(e, "anisotropyStrength", 0.0);
        out.anisotropy_rotation = num(e, "anisotropyRotation", 0.0);
        out.anisotropy_texture = ext.tex(e, name, "anisotropyTexture");
    }
    out
}

/// Decodes every image a material uses (every slot of [`PbrMaterial::textures`]).
pub(crate) fn decode_images(
    doc: &gltf::Document,
    materials: &[PbrMaterial],
    buffers: &[Vec<u8>],
    src: &Source,
    mut decoded: HashMap<usize, DecodedTexture>,
    other: super::OtherImages,
) -> Result<Vec<Option<Arc<DecodedTexture>>>, IoError> {
    let mut used = vec![false; doc.images().len()];
    for m in materials {
        for t in m.textures() {
            if let Some(u) = used.get_mut(t.image) {
                *u = true;
            }
        }
    }
    let mut out = Vec::with_capacity(used.len());
    for (img, used) in doc.images().zip(used) {
        if !used {
            out.push(None);
            continue;
        }
        if let Some(t) = decoded.remove(&img.index()) {
            out.push(Some(Arc::new(t)));
            continue;
        }
        if other == super::OtherImages::Skip {
            out.push(None);
            continue;
        }
        let what = format!("images[{}]", img.index());
        let bytes = match img.source() {
            gltf::image::Source::View { view, .. } => view_bytes(&view, buffers, src)?.to_vec(),
            gltf::image::Source::Uri { uri, .. } => src.load_uri(uri, &what)?,
        };
        let name = img.name().map_or(String::new(), |n| format!(" `{n}`"));
        let decoded = decode_texture_with_stats_and_limits(&bytes, src.limits)
            .map_err(|e| src.error(format!("{what}{name}: {e}")))?;
        out.push(Some(Arc::new(decoded)));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texture_transform_offset_moves_gltf_v_down() {
        // an offset of +0.5 in glTF's v (down) is -0.5 in Sahne's v (up)
        let m = texture_transform_map([0.25, 0.5], 0.0, [1.0, 1.0]);
        let p = m.transform_point2(Vec2::new(0.0, 1.0));
        assert!((p - Vec2::new(0.25, 0.5)).length() < 1e-6, "{p}");
        let s = texture_transform_map([0.0, 0.0], 0.0, [2.0, 2.0]);
        // glTF (0.5, 0.25) is Sahne (0.5, 0.75); scaled: glTF (1, 0.5), Sahne (1, 0.5)
        let p = s.transform_point2(Vec2::new(0.5, 0.75));
        assert!((p - Vec2::new(1.0, 0.5)).length() < 1e-6, "{p}");
    }
}

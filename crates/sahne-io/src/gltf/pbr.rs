//! A glTF material as the renderer takes it: the file's parameters ([`PbrMaterial`]) with their
//! textures resolved into the core's physically based material. What each integrator makes of
//! it is the integrator's business (`sahne_core::material`).

use sahne_core::material::{self, TextureChannel};
use sahne_core::math::Rgb;
use sahne_core::texture::{Texture, TextureSlot};

use super::model::{AlphaMode, Model, PbrMaterial, TextureRef};

/// The decoded texture a material's reference names; `None` when the image is missing or was
/// not decoded.
fn slot(model: &Model, t: &Option<TextureRef>) -> Option<TextureSlot> {
    let t = t.as_ref()?;
    let data = model.images.get(t.image)?.as_ref()?.clone();
    Some(TextureSlot { data, map: t.map })
}

fn channel(model: &Model, t: &Option<TextureRef>, channel: u8) -> Option<TextureChannel> {
    slot(model, t).map(|slot| TextureChannel { slot, channel })
}

fn rgb([r, g, b]: [f32; 3]) -> Rgb {
    Rgb::new(r, g, b)
}

/// The core material for glTF material `m` of `model`. Colour textures (base colour,
/// emissive, sheen colour, specular colour) are read as sRGB-decoded linear colour; every
/// other texture as stored, one channel each as its extension says.
pub fn pbr_material(model: &Model, m: &PbrMaterial) -> material::PbrMaterial {
    let [r, g, b, a] = m.base_color;
    let factor = Rgb::new(r, g, b);
    let base = slot(model, &m.base_color_texture);
    let [er, eg, eb] = m.emissive;
    material::PbrMaterial {
        base_color: match &base {
            None => Texture::Constant(factor),
            Some(s) => Texture::MappedImage { image: s.data.image.clone(), map: s.map },
        },
        base_color_factor: if base.is_some() { factor } else { Rgb::WHITE },
        alpha: a,
        alpha_texture: base.map(|slot| TextureChannel { slot, channel: 3 }),
        alpha_mode: match m.alpha_mode {
            AlphaMode::Opaque => material::AlphaMode::Opaque,
            AlphaMode::Mask => material::AlphaMode::Mask,
            AlphaMode::Blend => material::AlphaMode::Blend,
        },
        alpha_cutoff: m.alpha_cutoff,
        metallic: m.metallic,
        metallic_texture: channel(model, &m.metallic_roughness_texture, 2),
        roughness: m.roughness,
        roughness_texture: channel(model, &m.metallic_roughness_texture, 1),
        normal_texture: slot(model, &m.normal_texture).map(|s| (s, m.normal_scale)),
        emission: Rgb::new(er, eg, eb),
        emission_texture: slot(model, &m.emissive_texture),
        ior: m.ior,
        transmission: m.transmission,
        transmission_texture: channel(model, &m.transmission_texture, 0),
        thickness: m.thickness,
        attenuation_color: rgb(m.attenuation_color),
        attenuation_distance: m.attenuation_distance,
        specular: m.specular,
        specular_texture: channel(model, &m.specular_texture, 3),
        specular_color: rgb(m.specular_color),
        specular_color_texture: slot(model, &m.specular_color_texture),
        sheen_color: rgb(m.sheen_color),
        sheen_color_texture: slot(model, &m.sheen_color_texture),
        sheen_roughness: m.sheen_roughness,
        sheen_roughness_texture: channel(model, &m.sheen_roughness_texture, 3),
        clearcoat: m.clearcoat,
        clearcoat_texture: channel(model, &m.clearcoat_texture, 0),
        clearcoat_roughness: m.clearcoat_roughness,
        clearcoat_roughness_texture: channel(model, &m.clearcoat_roughness_texture, 1),
        clearcoat_normal_texture: slot(model, &m.clearcoat_normal_texture)
            .map(|s| (s, m.clearcoat_normal_scale)),
        iridescence: m.iridescence,
        iridescence_texture: channel(model, &m.iridescence_texture, 0),
        iridescence_ior: m.iridescence_ior,
        iridescence_thickness: m.iridescence_thickness,
        iridescence_thickness_texture: channel(model, &m.iridescence_thickness_texture, 1),
        anisotropy: m.anisotropy,
        anisotropy_rotation: m.anisotropy_rotation,
        anisotropy_texture: slot(model, &m.anisotropy_texture),
        double_sided: m.double_sided,
        unlit: m.unlit,
    }
}

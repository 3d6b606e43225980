//! The Whitted integrator's reading of a physically based material (`docs/gltf.md` explains every
//! choice). Whitted's parameters are constants per material, so textures other than the base
//! colour enter through their means.

use std::sync::Arc;

use super::pbr::{AlphaMode, PbrMaterial, TextureChannel};
use super::whitted::WhittedMaterial;
use crate::math::Rgb;
use crate::texture::Texture;

/// Diffuse coefficient of a non-metal, rough or not.
const DIELECTRIC_DIFFUSE: f32 = 0.8;
/// Highlight strength of a smooth non-metal.
const DIELECTRIC_SPECULAR: f32 = 0.5;
/// Highlight strength of a smooth metal (tinted by its colour).
const METAL_SPECULAR: f32 = 1.0;
/// The Phong exponent is capped: area lights are sampled at a few points, and a narrower lobe
/// would show each of them as a dot.
const MAX_SHININESS: f32 = 250.0;
/// Ambient coefficient: the studio's ambient light stands for the light bounced around it.
const AMBIENT: f32 = 0.15;

/// The mean of a data texture's stored channel, 1 without one.
fn channel_mean(t: &Option<TextureChannel>) -> f32 {
    t.as_ref().map_or(1.0, |t| t.slot.data.raw_mean[t.channel.min(3) as usize])
}

/// The base colour: the texture with its factor multiplied into the texels.
fn base_color(m: &PbrMaterial) -> Texture {
    match &m.base_color {
        Texture::MappedImage { image, map } if m.base_color_factor != Rgb::WHITE => {
            let mut scaled = (**image).clone();
            for p in &mut scaled.pixels {
                *p = *p * m.base_color_factor;
            }
            Texture::MappedImage { image: Arc::new(scaled), map: *map }
        }
        t => t.clone(),
    }
}

/// The fraction of the surface that is there: alpha in MASK mode is the share of the texture at
/// or above the cutoff, in BLEND mode the mean alpha; 1 for OPAQUE.
pub fn coverage(m: &PbrMaterial) -> f32 {
    let factor = m.alpha.clamp(0.0, 1.0);
    let tex = m.alpha_texture.as_ref().map(|t| &t.slot.data);
    match m.alpha_mode {
        AlphaMode::Opaque => 1.0,
        AlphaMode::Blend => factor * tex.map_or(1.0, |t| t.raw_mean[3]),
        AlphaMode::Mask => match tex {
            // texels pass where alpha * factor >= cutoff
            Some(t) if factor > 0.0 => t.coverage(m.alpha_cutoff / factor),
            _ => (factor >= m.alpha_cutoff) as u8 as f32,
        },
    }
}

fn mean(px: &[Rgb]) -> Rgb {
    if px.is_empty() {
        return Rgb::WHITE;
    }
    let s = px.iter().fold(Rgb::BLACK, |a, &b| a + b);
    s * (1.0 / px.len() as f32)
}

impl WhittedMaterial {
    /// The Whitted material that stands for the physically based material `m`.
    pub fn approximating(m: &PbrMaterial) -> WhittedMaterial {
        let color = base_color(m);
        let emissive_mean =
            m.emission_texture.as_ref().map_or(Rgb::WHITE, |t| mean(&t.data.image.pixels));
        let emission = m.emission * emissive_mean;
        if m.unlit {
            // exact under the default white ambient light: I = k_a A C
            return WhittedMaterial {
                color,
                ambient: 1.0,
                diffuse: 0.0,
                specular: 0.0,
                emission,
                ..WhittedMaterial::default()
            };
        }
        let metallic = (m.metallic * channel_mean(&m.metallic_texture)).clamp(0.0, 1.0);
        let roughness = (m.roughness * channel_mean(&m.roughness_texture)).clamp(0.0, 1.0);
        let transmission = (m.transmission * channel_mean(&m.transmission_texture)).clamp(0.0, 1.0)
            * (1.0 - metallic);
        let gloss = (1.0 - roughness) * (1.0 - roughness);
        // Blinn-Phong's exponent for GGX roughness alpha = r^2 is 2 / alpha^2 - 2 (Walter et
        // al., "Microfacet Models for Refraction", EGSR 2007); Phong's (R.V)^n needs about a
        // quarter.
        let alpha = (roughness * roughness).max(1e-3);
        let shininess = ((2.0 / (alpha * alpha) - 2.0) / 4.0).clamp(1.0, MAX_SHININESS);
        // the highlight keeps its energy: a wider lobe is dimmer, by (n + 2) / (2 pi)
        // normalised to 1 at n = 40 (the format's default exponent)
        let lobe = ((shininess + 2.0) / 42.0).clamp(0.05, 3.0);
        let specular = (DIELECTRIC_SPECULAR * (1.0 - metallic) + METAL_SPECULAR * metallic)
            * (1.0 - roughness).powf(0.5)
            * lobe;
        // a rough metal scatters its reflection: a coloured diffuse lobe stands in for it
        let diffuse = DIELECTRIC_DIFFUSE * (1.0 - metallic) + 0.7 * metallic * (1.0 - gloss);
        // Schlick's F0 = ((ior - 1) / (ior + 1))^2 at normal incidence, doubled for the grazing
        // angles a constant k_r cannot follow
        let f0 = ((m.ior - 1.0) / (m.ior + 1.0)).powi(2);
        let reflection = ((2.0 * f0).min(1.0) * (1.0 - metallic) + 0.9 * metallic) * gloss;
        let cover = coverage(m);
        let opaque = cover * (1.0 - transmission);
        WhittedMaterial {
            color,
            ambient: AMBIENT * (1.0 - transmission) * cover,
            diffuse: diffuse * opaque,
            specular: specular * cover,
            shininess,
            reflection: reflection * cover,
            transparency: (1.0 - cover) + cover * transmission,
            // without KHR_materials_volume a transmissive surface is thin-walled: light passes
            // straight through it; with a thickness it is the boundary of a refracting solid
            ior: if m.thickness > 0.0 && transmission > 0.0 { m.ior.max(1e-3) } else { 1.0 },
            emission,
            metallic,
            ..WhittedMaterial::default()
        }
    }
}

//! From glTF's metallic-roughness material to Sahne's Whitted material (`docs/gltf.md` explains
//! every choice). Whitted's parameters are constants per material, so textures other than the
//! base colour enter through their means.

use sahne_core::material::Material;
use sahne_core::math::Rgb;
use sahne_core::texture::Texture;

use super::model::{AlphaMode, Model, PbrMaterial, TextureRef};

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

/// The mean of a data texture's raw channel `c` (R = 0, G = 1, B = 2, A = 3), 1 without one.
fn channel_mean(model: &Model, t: &Option<TextureRef>, c: usize) -> f32 {
    t.as_ref()
        .and_then(|t| model.images.get(t.image))
        .and_then(Option::as_ref)
        .map_or(1.0, |img| img.raw_mean[c])
}

/// The base colour: the factor, times the texture where there is one.
fn base_color(model: &Model, m: &PbrMaterial) -> Texture {
    let [r, g, b, _] = m.base_color;
    let factor = Rgb::new(r, g, b);
    let image = m.base_color_texture.as_ref().and_then(|t| {
        let img = model.images.get(t.image)?.as_ref()?;
        Some((t, img))
    });
    match image {
        None => Texture::Constant(factor),
        Some((t, img)) => {
            let image = if factor == Rgb::WHITE {
                img.image.clone()
            } else {
                let mut scaled = (*img.image).clone();
                for p in &mut scaled.pixels {
                    *p = *p * factor;
                }
                std::sync::Arc::new(scaled)
            };
            Texture::MappedImage { image, map: t.map }
        }
    }
}

/// The fraction of the surface that is there: alpha in MASK mode is the share of the texture at
/// or above the cutoff, in BLEND mode the mean alpha; 1 for OPAQUE.
pub fn coverage(model: &Model, m: &PbrMaterial) -> f32 {
    let factor = m.base_color[3].clamp(0.0, 1.0);
    let tex = m.base_color_texture.as_ref().and_then(|t| model.images.get(t.image)?.as_ref());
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

/// The Whitted material for glTF material `m` of `model`.
pub fn whitted_material(model: &Model, m: &PbrMaterial) -> Material {
    let color = base_color(model, m);
    let [er, eg, eb] = m.emissive;
    let emissive_mean = m
        .emissive_texture
        .as_ref()
        .and_then(|t| model.images.get(t.image)?.as_ref())
        .map_or(Rgb::WHITE, |img| mean(&img.image.pixels));
    let emission = Rgb::new(er, eg, eb) * emissive_mean;
    if m.unlit {
        // exact under the default white ambient light: I = k_a A C
        return Material {
            color,
            ambient: 1.0,
            diffuse: 0.0,
            specular: 0.0,
            emission,
            ..Material::default()
        };
    }
    let metallic =
        (m.metallic * channel_mean(model, &m.metallic_roughness_texture, 2)).clamp(0.0, 1.0);
    let roughness =
        (m.roughness * channel_mean(model, &m.metallic_roughness_texture, 1)).clamp(0.0, 1.0);
    let transmission = (m.transmission * channel_mean(model, &m.transmission_texture, 0))
        .clamp(0.0, 1.0)
        * (1.0 - metallic);
    let gloss = (1.0 - roughness) * (1.0 - roughness);
    // Blinn-Phong's exponent for GGX roughness alpha = r^2 is 2 / alpha^2 - 2 (Walter et al.,
    // "Microfacet Models for Refraction", EGSR 2007); Phong's (R.V)^n needs about a quarter.
    let alpha = (roughness * roughness).max(1e-3);
    let shininess = ((2.0 / (alpha * alpha) - 2.0) / 4.0).clamp(1.0, MAX_SHININESS);
    // the highlight keeps its energy: a wider lobe is dimmer, by (n + 2) / (2 pi) normalised
    // to 1 at n = 40 (the format's default exponent)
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
    let cover = coverage(model, m);
    let opaque = cover * (1.0 - transmission);
    Material {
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
    }
}

fn mean(px: &[Rgb]) -> Rgb {
    if px.is_empty() {
        return Rgb::WHITE;
    }
    let s = px.iter().fold(Rgb::BLACK, |a, &b| a + b);
    s * (1.0 / px.len() as f32)
}

//! glTF 2.0's material model (the specification's metallic-roughness material, Appendix B, and
//! the `KHR_materials_*` extensions), as the format's `model = "pbr"` materials and glTF files
//! give it: factors, and the textures that multiply them.

use crate::math::Rgb;
use crate::texture::{PyramidRequests, Texture, TextureSlot};

/// glTF's alpha modes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AlphaMode {
    /// Alpha is ignored: the surface is all there.
    #[default]
    Opaque,
    /// Alpha below the cutoff is fully transparent, at or above it fully opaque.
    Mask,
    /// Alpha is the surface's coverage: the fraction of light that meets it.
    Blend,
}

/// One channel of a texture as a scalar parameter's map (glTF packs several parameters into one
/// image: metallic in B and roughness in G, for example).
#[derive(Clone, Debug, PartialEq)]
pub struct TextureChannel {
    /// The texture.
    pub slot: TextureSlot,
    /// Which stored channel: 0 = R, 1 = G, 2 = B, 3 = A.
    pub channel: u8,
}

/// A physically based material: every parameter means what glTF 2.0 and its extensions define.
/// A texture multiplies its factor (colour textures in linear RGB, data textures as stored).
#[derive(Clone, Debug, PartialEq)]
pub struct PbrMaterial {
    /// Base colour, linear RGB: a colour, or a texture (procedural or image) already multiplied
    /// by its factor, except for an image texture, which [`PbrMaterial::base_color_factor`]
    /// multiplies.
    pub base_color: Texture,
    /// The factor of an image `base_color` (glTF's `baseColorFactor` RGB); white otherwise.
    pub base_color_factor: Rgb,
    /// Coverage factor (glTF's `baseColorFactor` alpha; the format's `alpha`).
    pub alpha: f32,
    /// The base colour texture's alpha channel, multiplying `alpha`.
    pub alpha_texture: Option<TextureChannel>,
    /// How alpha is read.
    pub alpha_mode: AlphaMode,
    /// `alphaCutoff` of [`AlphaMode::Mask`], default 0.5.
    pub alpha_cutoff: f32,
    /// `metallicFactor`, in [0, 1].
    pub metallic: f32,
    /// Metallic texture (glTF: B of the metallic-roughness texture).
    pub metallic_texture: Option<TextureChannel>,
    /// Perceptual roughness `roughnessFactor` (alpha = roughness^2), in [0, 1].
    pub roughness: f32,
    /// Roughness texture (glTF: G of the metallic-roughness texture).
    pub roughness_texture: Option<TextureChannel>,
    /// Tangent-space normal map (RGB as stored), and its scale.
    pub normal_texture: Option<(TextureSlot, f32)>,
    /// Emitted radiance, linear RGB (`emissiveFactor` times `KHR_materials_emissive_strength`).
    pub emission: Rgb,
    /// Emission texture (sRGB colour), multiplying `emission`.
    pub emission_texture: Option<TextureSlot>,
    /// Index of refraction (`KHR_materials_ior`), >= 1, default 1.5.
    pub ior: f32,
    /// `KHR_materials_specular`: strength of the dielectric specular reflection, default 1.
    pub specular: f32,
    /// Its texture (A).
    pub specular_texture: Option<TextureChannel>,
    /// `KHR_materials_specular`: colour of the dielectric specular reflection at normal
    /// incidence, default white.
    pub specular_color: Rgb,
    /// Its texture (sRGB colour).
    pub specular_color_texture: Option<TextureSlot>,
    /// `KHR_materials_transmission`: the fraction of non-metallic light transmitted, in [0, 1].
    pub transmission: f32,
    /// Its texture (R).
    pub transmission_texture: Option<TextureChannel>,
    /// `KHR_materials_volume`: thickness of the volume below the surface; 0 = thin-walled.
    pub thickness: f32,
    /// `KHR_materials_volume`: the colour white light reaches after `attenuation_distance`.
    pub attenuation_color: Rgb,
    /// `KHR_materials_volume`: the distance of `attenuation_color`; infinite = no attenuation.
    pub attenuation_distance: f32,
    /// `KHR_materials_sheen`: sheen colour, linear; black = no sheen.
    pub sheen_color: Rgb,
    /// Its texture (sRGB colour).
    pub sheen_color_texture: Option<TextureSlot>,
    /// `KHR_materials_sheen`: sheen roughness, in [0, 1].
    pub sheen_roughness: f32,
    /// Its texture (A).
    pub sheen_roughness_texture: Option<TextureChannel>,
    /// `KHR_materials_clearcoat`: clear coat strength, in [0, 1].
    pub clearcoat: f32,
    /// Its texture (R).
    pub clearcoat_texture: Option<TextureChannel>,
    /// `KHR_materials_clearcoat`: clear coat roughness, in [0, 1].
    pub clearcoat_roughness: f32,
    /// Its texture (G).
    pub clearcoat_roughness_texture: Option<TextureChannel>,
    /// The clear coat's own normal map, and its scale.
    pub clearcoat_normal_texture: Option<(TextureSlot, f32)>,
    /// `KHR_materials_iridescence`: strength of the thin-film layer, in [0, 1].
    pub iridescence: f32,
    /// Its texture (R).
    pub iridescence_texture: Option<TextureChannel>,
    /// The thin film's index of refraction, default 1.3.
    pub iridescence_ior: f32,
    /// The thin film's thickness range in nanometres, default [100, 400]; without a texture
    /// the thickness is the maximum.
    pub iridescence_thickness: [f32; 2],
    /// Its thickness texture (G), choosing between the two.
    pub iridescence_thickness_texture: Option<TextureChannel>,
    /// `KHR_materials_anisotropy`: strength, in [0, 1].
    pub anisotropy: f32,
    /// `KHR_materials_anisotropy`: rotation of the direction from the tangent, radians.
    pub anisotropy_rotation: f32,
    /// `KHR_materials_anisotropy`'s texture (as stored): RG the direction in tangent space
    /// (each channel mapped from [0, 1] to [-1, 1]; (1, 0) is the tangent), B multiplying
    /// the strength. `anisotropy_rotation` turns the texture's direction.
    pub anisotropy_texture: Option<TextureSlot>,
    /// Both faces are front faces (glTF's `doubleSided`): normals turn towards the viewer, and an
    /// emitting surface emits from both.
    pub double_sided: bool,
    /// `KHR_materials_unlit`: the base colour is shown as it is, with no lighting.
    pub unlit: bool,
}

impl Default for PbrMaterial {
    /// The format's `model = "pbr"` defaults: white, not metallic, roughness 0.5, ior 1.5.
    fn default() -> Self {
        PbrMaterial {
            base_color: Texture::Constant(Rgb::WHITE),
            base_color_factor: Rgb::WHITE,
            alpha: 1.0,
            alpha_texture: None,
            alpha_mode: AlphaMode::Opaque,
            alpha_cutoff: 0.5,
            metallic: 0.0,
            metallic_texture: None,
            roughness: 0.5,
            roughness_texture: None,
            normal_texture: None,
            emission: Rgb::BLACK,
            emission_texture: None,
            ior: 1.5,
            specular: 1.0,
            specular_texture: None,
            specular_color: Rgb::WHITE,
            specular_color_texture: None,
            transmission: 0.0,
            transmission_texture: None,
            thickness: 0.0,
            attenuation_color: Rgb::WHITE,
            attenuation_distance: f32::INFINITY,
            sheen_color: Rgb::BLACK,
            sheen_color_texture: None,
            sheen_roughness: 0.0,
            sheen_roughness_texture: None,
            clearcoat: 0.0,
            clearcoat_texture: None,
            clearcoat_roughness: 0.0,
            clearcoat_roughness_texture: None,
            clearcoat_normal_texture: None,
            iridescence: 0.0,
            iridescence_texture: None,
            iridescence_ior: 1.3,
            iridescence_thickness: [100.0, 400.0],
            iridescence_thickness_texture: None,
            anisotropy: 0.0,
            anisotropy_rotation: 0.0,
            anisotropy_texture: None,
            double_sided: false,
            unlit: false,
        }
    }
}

impl PbrMaterial {
    /// glTF's default material (a file's primitive without one): white, fully metallic and
    /// fully rough.
    pub fn gltf_default() -> Self {
        PbrMaterial { metallic: 1.0, roughness: 1.0, ..PbrMaterial::default() }
    }

    /// Asks for the pyramids of the images this material filters: the linear colour of colour
    /// slots (base colour, emission, specular colour, sheen colour) and the stored bytes of data
    /// slots (every other, alpha excepted: coverage is tested at the finest level).
    pub fn request_pyramids(&self, req: &mut PyramidRequests) {
        self.base_color.request_pyramids(req);
        let colour =
            [&self.emission_texture, &self.specular_color_texture, &self.sheen_color_texture];
        for t in colour.into_iter().flatten() {
            t.request_colour(req);
        }
        let channels = [
            &self.metallic_texture,
            &self.roughness_texture,
            &self.specular_texture,
            &self.transmission_texture,
            &self.sheen_roughness_texture,
            &self.clearcoat_texture,
            &self.clearcoat_roughness_texture,
            &self.iridescence_texture,
            &self.iridescence_thickness_texture,
        ];
        for t in channels.into_iter().flatten() {
            t.slot.request_raw(req);
        }
        let normals = [&self.normal_texture, &self.clearcoat_normal_texture];
        for (t, _) in normals.into_iter().flatten() {
            t.request_raw(req);
        }
        if let Some(t) = &self.anisotropy_texture {
            t.request_raw(req);
        }
    }

    /// True when [`PbrMaterial`]'s lookups read the texture coordinates.
    pub fn needs_uv(&self) -> bool {
        self.base_color.needs_uv()
            || self.alpha_texture.is_some()
            || self.metallic_texture.is_some()
            || self.roughness_texture.is_some()
            || self.normal_texture.is_some()
            || self.emission_texture.is_some()
            || self.specular_texture.is_some()
            || self.specular_color_texture.is_some()
            || self.transmission_texture.is_some()
            || self.sheen_color_texture.is_some()
            || self.sheen_roughness_texture.is_some()
            || self.clearcoat_texture.is_some()
            || self.clearcoat_roughness_texture.is_some()
            || self.clearcoat_normal_texture.is_some()
            || self.iridescence_texture.is_some()
            || self.iridescence_thickness_texture.is_some()
            || self.anisotropy_texture.is_some()
    }
}

//! glTF's material parameters at one shading point, the input of [`super::Bsdf::pbr`].

use crate::math::Rgb;

/// glTF's material parameters at one surface point (textures already evaluated). Every field
/// means what glTF 2.0 and the named extension define; [`Default`] gives their defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PbrParams {
    /// Base colour (linear RGB, each channel in [0, 1]): the diffuse albedo of dielectrics, the
    /// normal-incidence reflectance of metals, the tint of transmission. Default white.
    pub base_color: Rgb,
    /// Metalness in [0, 1]: 1 a conductor, 0 a dielectric. Default 1 (glTF's `metallicFactor`).
    pub metallic: f32,
    /// Perceptual roughness in [0, 1]; the microfacet alpha is `roughness^2`. Default 1.
    pub roughness: f32,
    /// Index of refraction (>= 1) of the dielectric (KHR_materials_ior), default 1.5.
    pub ior: f32,
    /// KHR_materials_specular `specularFactor` in [0, 1]: the dielectric's Fresnel strength
    /// (F90), default 1.
    pub specular: f32,
    /// KHR_materials_specular `specularColorFactor` (linear RGB, >= 0): tints F0, default white.
    pub specular_color: Rgb,
    /// KHR_materials_transmission `transmissionFactor` in [0, 1], default 0.
    pub transmission: f32,
    /// True when KHR_materials_volume's thickness is 0 (or absent): the surface is a thin sheet
    /// that light crosses without refracting. Default true.
    pub thin_walled: bool,
    /// KHR_materials_sheen `sheenColorFactor` (linear RGB in [0, 1]); black = no sheen (default).
    pub sheen_color: Rgb,
    /// KHR_materials_sheen `sheenRoughnessFactor` in [0, 1] (the Charlie alpha itself), default 0.
    pub sheen_roughness: f32,
    /// KHR_materials_clearcoat `clearcoatFactor` in [0, 1], default 0 (no coat).
    pub clearcoat: f32,
    /// KHR_materials_clearcoat `clearcoatRoughnessFactor` (perceptual) in [0, 1], default 0.
    pub clearcoat_roughness: f32,
    /// KHR_materials_iridescence `iridescenceFactor` in [0, 1], default 0 (no film).
    pub iridescence: f32,
    /// KHR_materials_iridescence `iridescenceIor` (>= 1), the film's index, default 1.3.
    pub iridescence_ior: f32,
    /// The film's thickness in nanometres (>= 0), default 400 (the extension's
    /// `iridescenceThicknessMaximum`, used when no thickness texture is given).
    pub iridescence_thickness: f32,
    /// KHR_materials_anisotropy `anisotropyStrength` in [0, 1], default 0.
    pub anisotropy: f32,
    /// KHR_materials_anisotropy `anisotropyRotation`: radians, counter-clockwise about the
    /// shading normal from the frame's tangent, default 0.
    pub anisotropy_rotation: f32,
}

impl Default for PbrParams {
    /// glTF's defaults: white, fully metallic (`metallicFactor` 1) and fully rough (`roughnessFactor`
    /// 1), ior 1.5, specular 1 in white, no transmission (thin-walled), no sheen, coat, film or
    /// anisotropy; film ior 1.3 and thickness 400 nm.
    fn default() -> Self {
        PbrParams {
            base_color: Rgb::WHITE,
            metallic: 1.0,
            roughness: 1.0,
            ior: 1.5,
            specular: 1.0,
            specular_color: Rgb::WHITE,
            transmission: 0.0,
            thin_walled: true,
            sheen_color: Rgb::BLACK,
            sheen_roughness: 0.0,
            clearcoat: 0.0,
            clearcoat_roughness: 0.0,
            iridescence: 0.0,
            iridescence_ior: 1.3,
            iridescence_thickness: 400.0,
            anisotropy: 0.0,
            anisotropy_rotation: 0.0,
        }
    }
}

//! A material at one surface point, for the path tracer: textures looked up, the BSDF's
//! parameters filled in, the emitted radiance and the coverage.

use super::pbr::{AlphaMode, PbrMaterial, TextureChannel};
use super::{Material, WhittedMaterial};
use crate::bsdf::{Bsdf, PbrParams, ShadingFrame, WhittedLobes};
use crate::geometry::SurfaceInteraction;
use crate::math::{Frame, Rgb};

/// What a surface point's material is there.
#[derive(Clone, Copy, Debug)]
pub struct SurfacePoint {
    /// The BSDF, in the world frame of the point.
    pub bsdf: Bsdf,
    /// Radiance the surface gives off from its front face (both faces when `two_sided`).
    pub emission: Rgb,
    /// Emission leaves both faces.
    pub two_sided: bool,
    /// The fraction of light that meets the surface, in [0, 1]; the rest passes through it
    /// unchanged (glTF's alpha).
    pub coverage: f32,
    /// `KHR_materials_volume`'s attenuation inside the surface, per unit length, per channel
    /// (`-ln(attenuation_color) / attenuation_distance`); black for none.
    pub sigma_t: Rgb,
    /// Shown as it is, without lighting (`KHR_materials_unlit`): the colour is `emission`.
    pub unlit: bool,
}

fn scalar(factor: f32, t: &Option<TextureChannel>, si: &SurfaceInteraction) -> f32 {
    match t {
        None => factor,
        Some(t) => factor * t.slot.data.raw_at(&t.slot.map, si.uv)[t.channel.min(3) as usize],
    }
}

fn frame_of(si: &SurfaceInteraction) -> ShadingFrame {
    let tangent = Frame::from_z(si.ns).x;
    ShadingFrame { ns: si.ns, ng: si.ng, tangent, clearcoat_normal: None }
}

impl Material {
    /// The material at surface point `si` (its texture coordinates read where needed).
    pub fn at(&self, si: &SurfaceInteraction) -> SurfacePoint {
        match self {
            Material::Whitted(m) => whitted_at(m, si),
            Material::Pbr(m) => pbr_at(m, si),
        }
    }

    /// The radiance the surface gives off at `si` from its front face, and whether it gives
    /// it off from both faces: [`Material::at`]'s `emission` and `two_sided`, cheaply.
    pub fn emission_at(&self, si: &SurfaceInteraction) -> (Rgb, bool) {
        match self {
            Material::Whitted(m) => (m.emission, false),
            Material::Pbr(m) if m.unlit => (Rgb::BLACK, m.double_sided),
            Material::Pbr(m) => {
                let e = match &m.emission_texture {
                    None => m.emission,
                    Some(t) => m.emission * t.data.color_at(&t.map, si.uv),
                };
                (e, m.double_sided)
            }
        }
    }

    /// True when [`Material::at`] reads texture coordinates.
    pub fn needs_uv(&self) -> bool {
        match self {
            Material::Whitted(m) => m.color.needs_uv(),
            Material::Pbr(m) => m.needs_uv(),
        }
    }
}

/// The format's reading of a Whitted material under "path" (`scene-format.md`): `diffuse * color`
/// Lambertian, `reflection` a mirror, `transparency` a smooth dielectric, `specular` and
/// `shininess` a glossy lobe; highlights and mirror tinted as the Whitted integrator tints them.
fn whitted_at(m: &WhittedMaterial, si: &SurfaceInteraction) -> SurfacePoint {
    let color = m.color.eval(si.p, si.uv) * si.vertex_color;
    let tint = m.reflection_tint(color);
    let lobes = WhittedLobes {
        diffuse: color * m.diffuse,
        glossy: tint * m.specular,
        shininess: m.shininess,
        mirror: tint * m.reflection,
        transmission: m.transparency.clamp(0.0, 1.0),
        ior: m.ior,
    };
    SurfacePoint {
        bsdf: Bsdf::whitted(&lobes, &frame_of(si)),
        emission: m.emission,
        two_sided: false,
        coverage: 1.0,
        sigma_t: Rgb::BLACK,
        unlit: false,
    }
}

fn pbr_at(m: &PbrMaterial, si: &SurfaceInteraction) -> SurfacePoint {
    let base = m.base_color.eval(si.p, si.uv) * m.base_color_factor * si.vertex_color;
    let alpha = scalar(m.alpha, &m.alpha_texture, si).clamp(0.0, 1.0);
    let coverage = match m.alpha_mode {
        AlphaMode::Opaque => 1.0,
        AlphaMode::Mask => (alpha >= m.alpha_cutoff) as u8 as f32,
        AlphaMode::Blend => alpha,
    };
    let color_tex = |c: Rgb, t: &Option<crate::texture::TextureSlot>| match t {
        None => c,
        Some(t) => c * t.data.color_at(&t.map, si.uv),
    };
    let emission = color_tex(m.emission, &m.emission_texture);
    let thin_walled = m.thickness <= 0.0;
    let sigma_t = if thin_walled || !m.attenuation_distance.is_finite() {
        Rgb::BLACK
    } else {
        let c = m.attenuation_color;
        let s = |x: f32| -(x.max(1e-6).ln()) / m.attenuation_distance.max(1e-6);
        Rgb::new(s(c.r), s(c.g), s(c.b))
    };
    let thickness_t = scalar(1.0, &m.iridescence_thickness_texture, si);
    let [t0, t1] = m.iridescence_thickness;
    let params = PbrParams {
        base_color: base,
        metallic: scalar(m.metallic, &m.metallic_texture, si).clamp(0.0, 1.0),
        roughness: scalar(m.roughness, &m.roughness_texture, si).clamp(0.0, 1.0),
        ior: m.ior.max(1.0),
        specular: scalar(m.specular, &m.specular_texture, si).clamp(0.0, 1.0),
        specular_color: color_tex(m.specular_color, &m.specular_color_texture),
        transmission: scalar(m.transmission, &m.transmission_texture, si).clamp(0.0, 1.0),
        thin_walled,
        sheen_color: color_tex(m.sheen_color, &m.sheen_color_texture),
        sheen_roughness: scalar(m.sheen_roughness, &m.sheen_roughness_texture, si).clamp(0.0, 1.0),
        clearcoat: scalar(m.clearcoat, &m.clearcoat_texture, si).clamp(0.0, 1.0),
        clearcoat_roughness: scalar(m.clearcoat_roughness, &m.clearcoat_roughness_texture, si)
            .clamp(0.0, 1.0),
        iridescence: scalar(m.iridescence, &m.iridescence_texture, si).clamp(0.0, 1.0),
        iridescence_ior: m.iridescence_ior.max(1.0),
        iridescence_thickness: t0 + (t1 - t0) * thickness_t,
        anisotropy: m.anisotropy.clamp(0.0, 1.0),
        anisotropy_rotation: m.anisotropy_rotation,
    };
    SurfacePoint {
        bsdf: Bsdf::pbr(&params, &frame_of(si)),
        emission: if m.unlit { base } else { emission },
        two_sided: m.double_sided,
        coverage,
        sigma_t,
        unlit: m.unlit,
    }
}

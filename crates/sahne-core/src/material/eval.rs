//! A material at one surface point, for the path tracer: textures looked up, the BSDF's
//! parameters filled in, the emitted radiance and the coverage.

use super::pbr::{AlphaMode, PbrMaterial, TextureChannel};
use super::{Material, WhittedMaterial};
use crate::bsdf::{Bsdf, PbrParams, ShadingFrame, WhittedLobes};
use crate::geometry::SurfaceInteraction;
use crate::math::{Frame, Rgb, Vec3};
use crate::texture::{Filtering, TextureSlot};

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

fn scalar(factor: f32, t: &Option<TextureChannel>, si: &SurfaceInteraction, f: &Filtering) -> f32 {
    match t {
        None => factor,
        Some(t) => factor * t.slot.raw_filtered(si.uv, si.footprint, f)[t.channel.min(3) as usize],
    }
}

/// The frame of a Whitted material: its lobes are isotropic, so any tangent will do (the one
/// of [`Frame::from_z`], which keeps the path tracer's sampling of them as it was).
fn frame_of(si: &SurfaceInteraction) -> ShadingFrame {
    let tangent = Frame::from_z(si.ns).x;
    ShadingFrame { ns: si.ns, ng: si.ng, tangent, clearcoat_normal: None }
}

/// The least cosine between a mapped normal and the geometric one: a normal map may not tip
/// the shading normal to the surface's plane or below it, where the BSDF's side tests (`wo` and
/// `wi` against `ns` and `ng`) would contradict each other. About 87 degrees.
const MIN_NORMAL_COS: f32 = 0.05;

/// Unit `n`, kept above the geometric surface: where its cosine with `ng` is less than
/// [`MIN_NORMAL_COS`], it is turned towards `ng` (in the plane of both) until it is that.
/// `fallback` where `n` is zero or not finite.
fn above_surface(n: Vec3, ng: Vec3, fallback: Vec3) -> Vec3 {
    let Some(n) = n.try_normalize() else { return fallback };
    let c = n.dot(ng);
    if c >= MIN_NORMAL_COS {
        return n;
    }
    match (n - ng * c).try_normalize() {
        Some(t) => {
            let s = (1.0 - MIN_NORMAL_COS * MIN_NORMAL_COS).sqrt();
            (t * s + ng * MIN_NORMAL_COS).try_normalize().unwrap_or(ng)
        }
        None => ng,
    }
}

/// The normal a tangent-space normal map gives at `si` (glTF 2.0, `material.normalTexture`):
/// the texel's RGB as stored, each mapped from [0, 1] to [-1, 1], its x and y times `scale`,
/// in the frame (dpdu, bitangent, ns): +x along increasing u, +y along increasing v (the
/// bitangent; up in the image), +z the interpolated normal. Kept above the surface.
fn mapped_normal(map: &(TextureSlot, f32), si: &SurfaceInteraction, f: &Filtering) -> Vec3 {
    let (slot, scale) = map;
    // filtered, the texels' mean vector: shorter where they disagree, normalised below
    let [r, g, b, _] = slot.raw_filtered(si.uv, si.footprint, f);
    let (x, y, z) = ((2.0 * r - 1.0) * scale, (2.0 * g - 1.0) * scale, 2.0 * b - 1.0);
    let n = si.dpdu * x + si.bitangent() * y + si.ns * z;
    above_surface(n, si.ng, si.ns)
}

/// The physically based material's shading frame at `si`: the normal map applied to `ns`, the
/// clearcoat normal map to the coat's normal (without one the coat keeps the interpolated
/// normal, as `KHR_materials_clearcoat` says, even where the base is normal mapped), and the
/// anisotropy direction as the tangent (`KHR_materials_anisotropy`: the texture's RG direction
/// in tangent space, or the tangent, turned counter-clockwise by `anisotropy_rotation` from
/// the tangent towards the bitangent). Also the factor the anisotropy texture's B puts on the
/// strength (1 without it). The tangent is already turned: [`PbrParams::anisotropy_rotation`]
/// must be 0 with this frame.
fn pbr_frame(m: &PbrMaterial, si: &SurfaceInteraction, f: &Filtering) -> (ShadingFrame, f32) {
    let ns = m.normal_texture.as_ref().map_or(si.ns, |t| mapped_normal(t, si, f));
    let clearcoat_normal = match &m.clearcoat_normal_texture {
        Some(t) => Some(mapped_normal(t, si, f)),
        None if m.normal_texture.is_some() => Some(si.ns),
        None => None,
    };
    let mut tangent = si.dpdu;
    let mut strength = 1.0;
    if m.anisotropy > 0.0 {
        let (mut dx, mut dy) = (1.0, 0.0);
        if let Some(t) = &m.anisotropy_texture {
            let [r, g, b, _] = t.raw_filtered(si.uv, si.footprint, f);
            (dx, dy, strength) = (2.0 * r - 1.0, 2.0 * g - 1.0, b);
        }
        let rotation = if m.anisotropy_rotation.is_finite() { m.anisotropy_rotation } else { 0.0 };
        let (s, c) = rotation.sin_cos();
        let d = si.dpdu * (c * dx - s * dy) + si.bitangent() * (s * dx + c * dy);
        // the BSDF makes it orthogonal to the mapped normal; a texel of no direction keeps
        // the tangent
        if let Some(d) = d.try_normalize() {
            tangent = d;
        }
    }
    (ShadingFrame { ns, ng: si.ng, tangent, clearcoat_normal }, strength)
}

impl Material {
    /// The material at surface point `si` (its texture coordinates read where needed), every
    /// image looked up at its finest level.
    pub fn at(&self, si: &SurfaceInteraction) -> SurfacePoint {
        self.at_filtered(si, &Filtering::none())
    }

    /// The material at surface point `si`, images filtered over `si.footprint` with `f`
    /// (alpha excepted: coverage is tested at the finest level, as pbrt-v4 tests it).
    pub fn at_filtered(&self, si: &SurfaceInteraction, f: &Filtering) -> SurfacePoint {
        match self {
            Material::Whitted(m) => whitted_at(m, si, f),
            Material::Pbr(m) => pbr_at(m, si, f),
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

    /// [`Material::emission_at`] where it is the same at every point (no emission texture):
    /// light sampling then needs no surface interaction at the sampled point.
    pub fn uniform_emission(&self) -> Option<(Rgb, bool)> {
        match self {
            Material::Whitted(m) => Some((m.emission, false)),
            Material::Pbr(m) if m.unlit => Some((Rgb::BLACK, m.double_sided)),
            Material::Pbr(m) => {
                m.emission_texture.is_none().then_some((m.emission, m.double_sided))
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
fn whitted_at(m: &WhittedMaterial, si: &SurfaceInteraction, f: &Filtering) -> SurfacePoint {
    let color = m.color.eval_filtered(si.p, si.uv, si.footprint, f) * si.vertex_color;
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

fn pbr_at(m: &PbrMaterial, si: &SurfaceInteraction, f: &Filtering) -> SurfacePoint {
    let base = m.base_color.eval_filtered(si.p, si.uv, si.footprint, f)
        * m.base_color_factor
        * si.vertex_color;
    let alpha = scalar(m.alpha, &m.alpha_texture, si, &Filtering::none()).clamp(0.0, 1.0);
    let coverage = match m.alpha_mode {
        AlphaMode::Opaque => 1.0,
        AlphaMode::Mask => (alpha >= m.alpha_cutoff) as u8 as f32,
        AlphaMode::Blend => alpha,
    };
    let color_tex = |c: Rgb, t: &Option<TextureSlot>| match t {
        None => c,
        Some(t) => c * t.color_filtered(si.uv, si.footprint, f),
    };
    let emission = match &m.emission_texture {
        Some(t) if !f.emission => m.emission * t.data.color_at(&t.map, si.uv),
        t => color_tex(m.emission, t),
    };
    let thin_walled = m.thickness <= 0.0;
    let sigma_t = if thin_walled || !m.attenuation_distance.is_finite() {
        Rgb::BLACK
    } else {
        let c = m.attenuation_color;
        let s = |x: f32| -(x.max(1e-6).ln()) / m.attenuation_distance.max(1e-6);
        Rgb::new(s(c.r), s(c.g), s(c.b))
    };
    let thickness_t = scalar(1.0, &m.iridescence_thickness_texture, si, f);
    let [t0, t1] = m.iridescence_thickness;
    let (frame, anisotropy_strength) = pbr_frame(m, si, f);
    let params = PbrParams {
        base_color: base,
        metallic: scalar(m.metallic, &m.metallic_texture, si, f).clamp(0.0, 1.0),
        roughness: scalar(m.roughness, &m.roughness_texture, si, f).clamp(0.0, 1.0),
        ior: m.ior.max(1.0),
        specular: scalar(m.specular, &m.specular_texture, si, f).clamp(0.0, 1.0),
        specular_color: color_tex(m.specular_color, &m.specular_color_texture),
        transmission: scalar(m.transmission, &m.transmission_texture, si, f).clamp(0.0, 1.0),
        thin_walled,
        sheen_color: color_tex(m.sheen_color, &m.sheen_color_texture),
        sheen_roughness: scalar(m.sheen_roughness, &m.sheen_roughness_texture, si, f)
            .clamp(0.0, 1.0),
        clearcoat: scalar(m.clearcoat, &m.clearcoat_texture, si, f).clamp(0.0, 1.0),
        clearcoat_roughness: scalar(m.clearcoat_roughness, &m.clearcoat_roughness_texture, si, f)
            .clamp(0.0, 1.0),
        iridescence: scalar(m.iridescence, &m.iridescence_texture, si, f).clamp(0.0, 1.0),
        iridescence_ior: m.iridescence_ior.max(1.0),
        iridescence_thickness: t0 + (t1 - t0) * thickness_t,
        anisotropy: (m.anisotropy * anisotropy_strength).clamp(0.0, 1.0),
        // the frame's tangent is turned already
        anisotropy_rotation: 0.0,
    };
    SurfacePoint {
        bsdf: Bsdf::pbr(&params, &frame),
        emission: if m.unlit { base } else { emission },
        two_sided: m.double_sided,
        coverage,
        sigma_t,
        unlit: m.unlit,
    }
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::film::Image;
    use crate::math::Vec2;
    use crate::texture::{TextureData, UvMap};

    /// A one-texel texture storing `rgba`.
    fn texel(rgba: [u8; 4]) -> TextureSlot {
        let data = TextureData {
            image: Arc::new(Image::from_pixels(1, 1, vec![Rgb::WHITE])),
            raw: Arc::new(vec![rgba]),
            raw_mean: rgba.map(|c| c as f32 / 255.0),
            has_alpha: true,
            alpha_histogram: vec![0; 256],
        };
        TextureSlot { data: Arc::new(data), map: UvMap::default() }
    }

    /// The stored byte of a tangent-space component in [-1, 1].
    fn byte(x: f32) -> u8 {
        ((x + 1.0) * 0.5 * 255.0).round() as u8
    }

    /// A point of the plane z = 0 seen from +z, u along +x, with the given bitangent sign.
    fn point(sign: f32) -> SurfaceInteraction {
        SurfaceInteraction {
            p: Vec3::ZERO,
            ng: Vec3::Z,
            ns: Vec3::Z,
            uv: Vec2::splat(0.5),
            front_face: true,
            vertex_color: Rgb::WHITE,
            dpdu: Vec3::X,
            bitangent_sign: sign,
            dpduv: [Vec3::X, Vec3::Y],
            dnduv: [Vec3::ZERO; 2],
            footprint: crate::texture::UvFootprint::NONE,
        }
    }

    fn degrees(a: Vec3, b: Vec3) -> f32 {
        a.dot(b).clamp(-1.0, 1.0).acos().to_degrees()
    }

    #[test]
    fn a_normal_map_tilts_the_shading_normal_by_its_texels_angle_towards_u_or_v() {
        let (s, c) = 30f32.to_radians().sin_cos();
        let towards_u = texel([byte(s), byte(0.0), byte(c), 255]);
        let m = PbrMaterial { normal_texture: Some((towards_u, 1.0)), ..PbrMaterial::default() };
        let (f, _) = pbr_frame(&m, &point(1.0), &Filtering::none());
        assert!((degrees(f.ns, Vec3::Z) - 30.0).abs() < 0.5, "{}", f.ns);
        assert!(f.ns.x > 0.49 && f.ns.y.abs() < 0.01, "{}", f.ns);
        // +y of the texture is the bitangent: ns x dpdu = +y, or -y where the sign is -1
        let towards_v = texel([byte(0.0), byte(s), byte(c), 255]);
        for sign in [1.0, -1.0] {
            let m = PbrMaterial {
                normal_texture: Some((towards_v.clone(), 1.0)),
                ..PbrMaterial::default()
            };
            let (f, _) = pbr_frame(&m, &point(sign), &Filtering::none());
            assert!((degrees(f.ns, Vec3::Z) - 30.0).abs() < 0.5, "{}", f.ns);
            assert!((f.ns.y * sign - s).abs() < 0.01 && f.ns.x.abs() < 0.01, "{}", f.ns);
        }
        // the scale multiplies x and y: tan(angle) doubles
        let m = PbrMaterial { normal_texture: Some((towards_v, 2.0)), ..PbrMaterial::default() };
        let (f, _) = pbr_frame(&m, &point(1.0), &Filtering::none());
        let want = (2.0 * 30f32.to_radians().tan()).atan().to_degrees();
        assert!((degrees(f.ns, Vec3::Z) - want).abs() < 0.5, "{} vs {want}", f.ns);
        // and the BSDF is built on it: a flat map (0, 0, 1) leaves the normal as it was
        let flat = texel([128, 128, 255, 255]);
        let m = PbrMaterial { normal_texture: Some((flat, 1.0)), ..PbrMaterial::default() };
        assert!(degrees(pbr_frame(&m, &point(1.0), &Filtering::none()).0.ns, Vec3::Z) < 0.5);
    }

    #[test]
    fn a_normal_map_never_tips_the_normal_below_the_surface_nor_makes_it_nan() {
        let si = SurfaceInteraction { ns: Vec3::new(0.6, 0.0, 0.8), ..point(1.0) };
        for r in (0..=255).step_by(15) {
            for g in (0..=255).step_by(15) {
                for b in (0..=255).step_by(15) {
                    for scale in [1.0, 5.0, -3.0, f32::NAN, f32::INFINITY] {
                        let t = texel([r as u8, g as u8, b as u8, 255]);
                        let m = PbrMaterial {
                            normal_texture: Some((t.clone(), scale)),
                            clearcoat_normal_texture: Some((t, scale)),
                            ..PbrMaterial::default()
                        };
                        let (f, _) = pbr_frame(&m, &si, &Filtering::none());
                        for n in [f.ns, f.clearcoat_normal.unwrap()] {
                            assert!(n.is_finite(), "{r} {g} {b} {scale}: {n}");
                            assert!((n.length() - 1.0).abs() < 1e-4, "{r} {g} {b}: {n}");
                            assert!(n.dot(si.ng) >= MIN_NORMAL_COS - 1e-4, "{r} {g} {b}: {n}");
                        }
                    }
                }
            }
        }
        // a texel pointing straight below ends up just above the surface, towards ng
        let down = texel([byte(0.6), 128, 0, 255]);
        let m = PbrMaterial { normal_texture: Some((down, 1.0)), ..PbrMaterial::default() };
        let (f, _) = pbr_frame(&m, &point(1.0), &Filtering::none());
        assert!((f.ns.dot(Vec3::Z) - MIN_NORMAL_COS).abs() < 1e-4 && f.ns.x > 0.9, "{}", f.ns);
    }

    #[test]
    fn the_coat_has_its_own_normal_map_or_keeps_the_interpolated_normal() {
        let (s, c) = 20f32.to_radians().sin_cos();
        let tilted = texel([byte(s), 128, byte(c), 255]);
        let base_only =
            PbrMaterial { normal_texture: Some((tilted.clone(), 1.0)), ..PbrMaterial::default() };
        let (f, _) = pbr_frame(&base_only, &point(1.0), &Filtering::none());
        assert!(degrees(f.ns, Vec3::Z) > 19.0);
        assert_eq!(f.clearcoat_normal, Some(Vec3::Z));
        let coat_only =
            PbrMaterial { clearcoat_normal_texture: Some((tilted, 1.0)), ..PbrMaterial::default() };
        let (f, _) = pbr_frame(&coat_only, &point(1.0), &Filtering::none());
        assert_eq!(f.ns, Vec3::Z);
        assert!((degrees(f.clearcoat_normal.unwrap(), Vec3::Z) - 20.0).abs() < 0.5);
        let (f, _) = pbr_frame(&PbrMaterial::default(), &point(1.0), &Filtering::none());
        assert_eq!((f.ns, f.clearcoat_normal, f.tangent), (Vec3::Z, None, Vec3::X));
    }

    #[test]
    fn the_anisotropy_direction_is_the_tangent_turned_by_rotation_and_texture() {
        let quarter = std::f32::consts::FRAC_PI_2;
        let turned =
            PbrMaterial { anisotropy: 0.5, anisotropy_rotation: quarter, ..PbrMaterial::default() };
        // counter-clockwise from the tangent towards the bitangent
        for sign in [1.0, -1.0] {
            let (f, k) = pbr_frame(&turned, &point(sign), &Filtering::none());
            assert!((f.tangent - Vec3::Y * sign).length() < 1e-5, "{}", f.tangent);
            assert_eq!(k, 1.0);
        }
        // the texture's RG (0, 1) is the bitangent, and its B scales the strength
        let tex = texel([128, 255, 128, 255]);
        let textured = PbrMaterial {
            anisotropy: 0.5,
            anisotropy_texture: Some(tex),
            ..PbrMaterial::default()
        };
        let (f, k) = pbr_frame(&textured, &point(1.0), &Filtering::none());
        assert!((f.tangent - Vec3::Y).length() < 0.01, "{}", f.tangent);
        assert!((k - 128.0 / 255.0).abs() < 1e-6);
        // both: the texture's direction turned a quarter more is -u
        let both = PbrMaterial { anisotropy_rotation: quarter, ..textured };
        let (f, _) = pbr_frame(&both, &point(1.0), &Filtering::none());
        assert!((f.tangent + Vec3::X).length() < 0.01, "{}", f.tangent);
        // the texture's B reaches the BSDF through Material::at: B = 0 is isotropic
        let metal = |anisotropy: f32, b: u8| {
            let m = PbrMaterial {
                metallic: 1.0,
                roughness: 0.5,
                anisotropy,
                anisotropy_texture: Some(texel([255, 128, b, 255])),
                ..PbrMaterial::default()
            };
            let wo = Vec3::new(0.5, 0.2, 0.8).normalize();
            let wi = Vec3::new(-0.6, 0.1, 0.7).normalize();
            Material::from(m).at(&point(1.0)).bsdf.eval(wo, wi).f.g
        };
        let iso = metal(0.0, 255);
        assert!((metal(1.0, 0) - iso).abs() <= 1e-4 * iso, "{} vs {iso}", metal(1.0, 0));
        assert!((metal(1.0, 255) - iso).abs() > 0.05 * iso, "{} vs {iso}", metal(1.0, 255));
    }
}

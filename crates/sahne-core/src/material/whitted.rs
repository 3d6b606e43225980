//! The format's parametric ("whitted") surface. It holds parameters only: what they mean is up
//! to each integrator (see `STYLE.md`), so the path tracer reads the same keys physically.

use crate::math::Rgb;
use crate::texture::Texture;

/// A `model = "whitted"` material of the scene format, with the format's defaults.
#[derive(Clone, Debug, PartialEq)]
pub struct WhittedMaterial {
    /// Surface colour C: a colour or a texture.
    pub color: Texture,
    /// k_a, the ambient coefficient.
    pub ambient: f32,
    /// k_d, the diffuse coefficient.
    pub diffuse: f32,
    /// k_s, the Phong highlight amount.
    pub specular: f32,
    /// The Phong exponent n.
    pub shininess: f32,
    /// The exponent of N.L in the diffuse term (POV-Ray's `brilliance`), 1 by default.
    pub brilliance: f32,
    /// The highlight is Blinn's `(N.H)^n` (POV-Ray's `specular`) rather than Phong's
    /// `(R.V)^n`.
    pub blinn: bool,
    /// A solid bump pattern leaning the shading normal (POV-Ray's `normal`).
    pub bump: Option<std::sync::Arc<crate::texture::SolidBump>>,
    /// k_r, the mirror reflection coefficient.
    pub reflection: f32,
    /// k_t, the transparency coefficient (also the shadow term's factor per crossing).
    pub transparency: f32,
    /// The share of k_t that the surface colour tints (POV-Ray's `filter` against its
    /// `transmit`), in [0, 1]: the refracted ray's weight is `k_t lerp(1, C, filter)`.
    pub filter: f32,
    /// Index of refraction of the inside.
    pub ior: f32,
    /// Light the surface gives off.
    pub emission: Rgb,
    /// How metallic the surface is, in [0, 1] (an addition to the format): a metal's highlight
    /// and mirror reflection take the surface colour, `lerp(white, C, metallic)`, as light
    /// reflected by gold or copper does.
    pub metallic: f32,
    /// Transparency and filter share that vary over the surface (POV-Ray's colour maps with
    /// filter and transmit), instead of `transparency` and `filter`; where it is set, the
    /// ambient and diffuse terms are scaled by `1 - k_t` at the point, as POV-Ray lights a
    /// surface in proportion to how opaque it is. Shadow rays read `transparency`.
    pub see_through: Option<std::sync::Arc<crate::texture::SeeThrough>>,
    /// Layers laid over this material, bottom first (POV-Ray's layered textures; see
    /// [`Layering`]). The layers' own layers, `ior` and `emission` are not read.
    pub layers: Vec<WhittedMaterial>,
    /// How the layers are weighted.
    pub layering: Layering,
}

/// How a material's layers are weighted, top first, each by the light `T` its upper layers let
/// through (1 for the top one), `T` then multiplied by the layer's `k_t lerp(1, C, filter)`; what
/// all of them let through is refracted by the bottom material.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Layering {
    /// POV-Ray's layered textures, as measured on its pictures: a layer's ambient, diffuse and
    /// highlight are weighted by `T`, its mirror reflection is not weighted at all.
    #[default]
    Stacked,
    /// A blend (POV-Ray's `texture_map`): a layer's highlight and reflection are weighted by
    /// `T (1 - k_t)`, as its ambient and diffuse are.
    Blended,
}

impl WhittedMaterial {
    /// The transparency and filter share at `p`: the see-through map's there, or the
    /// material's own.
    #[inline]
    pub fn see_through_at(&self, p: glam::Vec3) -> (f32, f32) {
        match &self.see_through {
            Some(s) => s.at(p),
            None => (self.transparency, self.filter),
        }
    }

    /// The tint of highlights and reflections for surface colour `c`.
    #[inline]
    pub fn reflection_tint(&self, c: Rgb) -> Rgb {
        if self.metallic == 0.0 {
            Rgb::WHITE
        } else {
            Rgb::WHITE * (1.0 - self.metallic) + c * self.metallic
        }
    }
}

impl Default for WhittedMaterial {
    fn default() -> Self {
        WhittedMaterial {
            color: Texture::Constant(Rgb::WHITE),
            ambient: 0.1,
            diffuse: 0.6,
            specular: 0.0,
            shininess: 40.0,
            brilliance: 1.0,
            blinn: false,
            bump: None,
            reflection: 0.0,
            transparency: 0.0,
            filter: 0.0,
            ior: 1.0,
            emission: Rgb::BLACK,
            metallic: 0.0,
            see_through: None,
            layers: Vec::new(),
            layering: Layering::Stacked,
        }
    }
}

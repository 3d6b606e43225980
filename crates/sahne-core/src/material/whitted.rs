//! The format's parametric ("whitted") surface. It holds parameters only: what they mean is up
//! to each integrator (see `STYLE.md`), so the path tracer reads the same keys physically.

use super::pov_finish::{metallic_fresnel, metallic_tint, Fade, VariableReflection};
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
    /// The reflection's colour (POV-Ray's reflection colour, an addition): the mirror ray
    /// weighs `k_r reflection_color` per channel, white by default.
    pub reflection_color: Rgb,
    /// The reflection varies with the angle (POV-Ray's `reflection { min max .. }`, an
    /// addition): from `min` at normal incidence to `k_r reflection_color` at grazing. `None`
    /// (the default): the same at every angle.
    pub reflection_variation: Option<VariableReflection>,
    /// POV-Ray's reflection `exponent` e (an addition), > 0, 1 by default: the reflected light
    /// is raised to the power 1 / e per channel, as POV-Ray 3.7's pictures show.
    pub reflection_exponent: f32,
    /// The highlight's own metallic tint in [0, 1] (POV-Ray's finish `metallic`, an
    /// addition); `None` (the default): [`WhittedMaterial::metallic`].
    pub highlight_metallic: Option<f32>,
    /// The reflection's own metallic tint in [0, 1] (POV-Ray's reflection `metallic`, an
    /// addition); `None` (the default): [`WhittedMaterial::metallic`].
    pub reflection_metallic: Option<f32>,
    /// The metallic tints weigh `metallic (1 - F)`, F POV-Ray's empirical Fresnel curve
    /// ([`metallic_fresnel`](super::pov_finish::metallic_fresnel)) of the angle between the
    /// normal and the light (highlights) or the eye (reflections); false by default.
    pub metallic_fresnel: bool,
    /// The refracted ray keeps `1 - reflection` of its light, per channel, what the surface
    /// does not reflect (POV-Ray's `conserve_energy`, an addition; POV-Ray 3.7's pictures
    /// leave the diffuse light as it is); false by default.
    pub conserve_energy: bool,
    /// Light travelling inside the solid fades (POV-Ray's `interior { fade_.. }`, an
    /// addition); `None` by default.
    pub fade: Option<Fade>,
    /// Shadow rays through the surface are tinted as its refracted ray is, by
    /// `k_t lerp(1, C, filter)` (POV-Ray's filtered shadows, an addition), and fade inside it;
    /// false by default: a shadow ray's factor per crossing is k_t.
    pub filter_shadows: bool,
    /// The surface casts no shadow (POV-Ray's `no_shadow`, an addition): shadow rays pass it
    /// as if it were not there; false by default.
    pub no_shadow: bool,
    /// Mirror rays do not see the surface (POV-Ray's `no_reflection`, an addition): they pass
    /// it as if it were not there; false by default.
    pub no_reflection: bool,
    /// Camera rays do not see the surface (POV-Ray's `no_image`, an addition): they pass it as
    /// if it were not there, while it still shows in mirrors and casts shadows; false by
    /// default.
    pub no_image: bool,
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
            metallic_tint(c, self.metallic)
        }
    }
}

impl WhittedMaterial {
    /// Whether the mirror ray is traced at all: some reflection at some angle.
    #[inline]
    pub fn reflects(&self) -> bool {
        self.reflection > 0.0 || self.reflection_variation.is_some_and(|v| !v.min.is_black())
    }

    /// The mirror ray's weight for surface colour `c`, where the incoming ray meets the
    /// (shading) normal at the cosine `cos_i` in [0, 1] and `eta` is the ratio of indices
    /// across the surface (`n_beyond / n_here`): `k_r` times the metallic tint for a plain
    /// material; with POV-Ray's terms, the variable reflection of `reflection_color k_r`
    /// ([`VariableReflection::at`]) tinted by `reflection_metallic`, weighed by POV-Ray's
    /// metallic curve when `metallic_fresnel`.
    pub fn reflection_weight(&self, c: Rgb, cos_i: f32, eta: f32) -> Rgb {
        let plain = self.reflection_variation.is_none()
            && self.reflection_color == Rgb::WHITE
            && self.reflection_metallic.is_none()
            && !self.metallic_fresnel;
        if plain {
            return self.reflection_tint(c) * self.reflection;
        }
        let max = self.reflection_color * self.reflection;
        let r = match &self.reflection_variation {
            Some(v) => v.at(cos_i, max, eta),
            None => max,
        };
        let m = self.reflection_metallic.unwrap_or(self.metallic);
        let w = if self.metallic_fresnel { m * (1.0 - metallic_fresnel(cos_i)) } else { m };
        if w == 0.0 {
            r
        } else {
            r * metallic_tint(c, w)
        }
    }

    /// The highlight's tint for surface colour `c`, with `n_dot_l` the cosine between the
    /// normal and the direction to the light: [`WhittedMaterial::reflection_tint`] for a plain
    /// material; with POV-Ray's terms `lerp(white, c, w)`, w the `highlight_metallic` (or
    /// `metallic`), times `1 - F(angle)` when `metallic_fresnel`.
    #[inline]
    pub fn highlight_tint(&self, c: Rgb, n_dot_l: f32) -> Rgb {
        if self.highlight_metallic.is_none() && !self.metallic_fresnel {
            return self.reflection_tint(c);
        }
        let m = self.highlight_metallic.unwrap_or(self.metallic);
        let w = if self.metallic_fresnel { m * (1.0 - metallic_fresnel(n_dot_l)) } else { m };
        metallic_tint(c, w)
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
            reflection_color: Rgb::WHITE,
            reflection_variation: None,
            reflection_exponent: 1.0,
            highlight_metallic: None,
            reflection_metallic: None,
            metallic_fresnel: false,
            conserve_energy: false,
            fade: None,
            filter_shadows: false,
            no_shadow: false,
            no_reflection: false,
            no_image: false,
        }
    }
}

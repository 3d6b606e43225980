//! Materials keep their source parameters: the format's parametric ("whitted") surface, or
//! glTF 2.0's metallic-roughness model with its extensions ("pbr"). Each integrator decides what
//! they mean (see `STYLE.md`): the path tracer reads both physically, the Whitted integrator
//! reads the "whitted" parameters and an approximation of the "pbr" ones
//! ([`WhittedMaterial::approximating`]).

mod approx;
mod eval;
mod pbr;
pub mod pov_finish;
mod whitted;

pub use eval::SurfacePoint;
pub use pbr::{AlphaMode, PbrMaterial, TextureChannel};
pub use whitted::{Layering, WhittedMaterial};

/// A surface's material, as the scene describes it.
// a scene has few materials, read through references: the "whitted" one's size is not worth a box
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq)]
pub enum Material {
    /// The format's parametric surface (`model = "whitted"`, the default).
    Whitted(WhittedMaterial),
    /// glTF 2.0's material model (`model = "pbr"`, and every glTF file's materials).
    Pbr(Box<PbrMaterial>),
}

impl Default for Material {
    /// The format's default material: a white "whitted" one.
    fn default() -> Self {
        Material::Whitted(WhittedMaterial::default())
    }
}

impl Material {
    /// The material as the Whitted integrator reads it: itself, or the approximation of a
    /// "pbr" material.
    pub fn to_whitted(&self) -> WhittedMaterial {
        match self {
            Material::Whitted(m) => m.clone(),
            Material::Pbr(p) => WhittedMaterial::approximating(p),
        }
    }

    /// Asks for the pyramids of the images this material filters (see
    /// [`PbrMaterial::request_pyramids`]).
    pub fn request_pyramids(&self, req: &mut crate::texture::PyramidRequests) {
        match self {
            Material::Whitted(m) => m.color.request_pyramids(req),
            Material::Pbr(p) => p.request_pyramids(req),
        }
    }

    /// True when the surface gives off light (its emission is not black, or it has an emission
    /// texture).
    pub fn is_emissive(&self) -> bool {
        match self {
            Material::Whitted(m) => !m.emission.is_black(),
            Material::Pbr(p) => !p.emission.is_black(),
        }
    }
}

impl From<WhittedMaterial> for Material {
    fn from(m: WhittedMaterial) -> Self {
        Material::Whitted(m)
    }
}

impl From<PbrMaterial> for Material {
    fn from(m: PbrMaterial) -> Self {
        Material::Pbr(Box::new(m))
    }
}

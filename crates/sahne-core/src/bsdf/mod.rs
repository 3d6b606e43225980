//! Bidirectional scattering distribution functions for the path tracer: glTF 2.0's material
//! model ([`PbrParams`], see [`pbr`]) and the format's Whitted material read physically
//! ([`WhittedLobes`], see [`whitted`]), behind one [`Bsdf`].
//!
//! A [`Bsdf`] is a mixture of lobes: diffuse, sheen, specular reflection, transmission and
//! clearcoat, each either a density (sampled by its own strategy: cosine-weighted, uniform,
//! GGX visible normals) or a delta (a smooth lobe). [`Bsdf::sample`] picks a lobe with
//! probabilities proportional to an estimate of each lobe's albedo for `wo`, draws `wi` from
//! it, and reports the whole BSDF's value and the mixture's pdf at `wi` (the one-sample model of
//! Veach 1997, section 9.2.4), which are exactly what [`Bsdf::eval`] and [`Bsdf::pdf`] give: so
//! light sampling and BSDF sampling weigh each other correctly by MIS.
//!
//! Sides: everything is decided relative to `wo`. The geometric normal tells which side of the
//! surface `wo` is on (and so whether a dielectric is entered or left) and whether `wi` is
//! reflected or transmitted; a non-transmissive lobe gives nothing to a `wi` on the other side.
//! Shading happens about the shading normal flipped to `wo`'s side; where that normal faces away
//! from `wo` (shading normals that disagree with the geometry), the geometric normal shades
//! instead. A reflection lobe also gives nothing where `wi` is below its shading normal.

pub mod dielectric;
pub mod fresnel;
pub mod lambert;
pub mod microfacet;
pub mod params;
pub mod pbr;
pub mod sheen;
pub mod whitted;

#[cfg(test)]
mod chi2;
#[cfg(test)]
mod tests;

use crate::math::{Frame, Rgb, Vec2, Vec3};
use microfacet::{reflect, refract, Ggx};
pub use params::PbrParams;
pub use whitted::WhittedLobes;

/// Where a BSDF sits: unit shading normal `ns`, unit geometric normal `ng` (both on the same
/// side, NOT flipped towards the ray; `ng` points outside for closed shapes), a unit tangent
/// `tangent` orthogonal to `ns` (the anisotropy direction's reference; any orthogonal unit vector
/// when the surface has none), an optional clearcoat normal (unit; `ns` when None). World space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadingFrame {
    /// The unit shading normal (interpolated or bump-mapped), on the side of `ng`.
    pub ns: Vec3,
    /// The unit geometric normal, pointing outside for closed shapes.
    pub ng: Vec3,
    /// A unit tangent orthogonal to `ns`, the reference of the anisotropy direction.
    pub tangent: Vec3,
    /// The clearcoat's own unit normal (KHR_materials_clearcoat's `clearcoatNormalTexture`),
    /// on the side of `ng`; `ns` when `None`.
    pub clearcoat_normal: Option<Vec3>,
}

/// A BSDF value and pdf: what [`Bsdf::eval`] returns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BsdfEval {
    /// f(wo, wi) |cos(wi, n)| (per unit solid angle; n the shading normal used).
    pub f: Rgb,
    /// The solid-angle pdf with which [`Bsdf::sample`] draws `wi`.
    pub pdf: f32,
}

/// A direction drawn by [`Bsdf::sample`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BsdfSample {
    /// The drawn direction: unit, world space, pointing away from the surface.
    pub wi: Vec3,
    /// f(wo, wi) |cos(wi, n)|; for a delta lobe its weight, so that `f / pdf` is the
    /// throughput factor.
    pub f: Rgb,
    /// The solid-angle pdf of `wi`; for a delta lobe the probability of having chosen it.
    pub pdf: f32,
    /// Drawn from a delta lobe (no MIS with light sampling).
    pub delta: bool,
    /// `wi` is on the other side of the surface than `wo` (by the geometric normal).
    pub transmitted: bool,
    /// The relative index crossed, n of `wi`'s side over n of `wo`'s side: `ior` when entering a
    /// refracting dielectric, `1 / ior` when leaving it, 1 for reflection and thin-walled
    /// passage. The BSDF already includes the 1 / eta^2 radiance scaling of refraction.
    pub eta: f32,
}

/// The number of lobes of a [`Bsdf`].
const LOBES: usize = 8;
/// Lambertian reflection (cosine-weighted sampling).
const DIFFUSE: usize = 0;
/// Sheen (uniform sampling of the hemisphere).
const SHEEN: usize = 1;
/// Rough specular reflection (GGX visible normals).
const SPECULAR: usize = 2;
/// Rough transmission: refraction or thin-walled passage (GGX visible normals).
const TRANSMISSION: usize = 3;
/// Rough clearcoat reflection (GGX visible normals about the coat normal).
const COAT: usize = 4;
/// Mirror reflection about the shading normal.
const DELTA_SPECULAR: usize = 5;
/// Smooth refraction, or straight passage.
const DELTA_TRANSMISSION: usize = 6;
/// Mirror reflection about the clearcoat normal.
const DELTA_COAT: usize = 7;

fn is_delta(lobe: usize) -> bool {
    lobe >= DELTA_SPECULAR
}

/// The microfacet lobes of a model, which sampling and pdfs need.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Lobes {
    /// Specular reflection; `None` when smooth.
    spec: Option<Ggx>,
    /// Transmission; `None` when smooth (or absent).
    trans: Option<Ggx>,
    /// Transmission passes without bending (mirrored reflection).
    thin: bool,
    /// Clearcoat; `None` when smooth (or absent).
    coat: Option<Ggx>,
}

/// The shading frame oriented towards one `wo`.
#[derive(Clone, Copy, Debug)]
struct Local {
    /// The geometric normal on `wo`'s side.
    ng: Vec3,
    /// The shading frame: `z` the shading normal on `wo`'s side, `x` the anisotropy direction.
    base: Frame,
    /// The clearcoat frame on `wo`'s side.
    coat: Frame,
    /// `wo` is on the side the geometric normal points to (outside).
    entering: bool,
    /// n of the far side over n of `wo`'s side, for refraction.
    etap: f32,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Model {
    Pbr(pbr::PbrModel),
    Whitted(whitted::WhittedModel),
}

/// A BSDF at one surface point: small and `Copy`, no heap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bsdf {
    frame: ShadingFrame,
    model: Model,
}

/// A frame about unit `n` whose `x` is `t` made orthogonal to `n` (any tangent if `t` is
/// parallel to `n`).
fn tangent_frame(n: Vec3, t: Vec3) -> Frame {
    match (t - n * n.dot(t)).try_normalize() {
        Some(x) => Frame { x, y: n.cross(x), z: n },
        None => Frame::from_z(n),
    }
}

impl Bsdf {
    /// The glTF 2.0 material of parameters `p` at `frame` (see [`pbr`]). The anisotropy
    /// direction is `frame.tangent` turned by `p.anisotropy_rotation` about `frame.ns`.
    pub fn pbr(p: &PbrParams, frame: &ShadingFrame) -> Bsdf {
        let mut frame = *frame;
        let r = if p.anisotropy_rotation.is_finite() { p.anisotropy_rotation } else { 0.0 };
        if r != 0.0 {
            let (s, c) = r.sin_cos();
            frame.tangent = frame.tangent * c + frame.ns.cross(frame.tangent) * s;
        }
        Bsdf { frame, model: Model::Pbr(pbr::PbrModel::new(p)) }
    }

    /// The Whitted material's lobes `m` read physically at `frame` (see [`whitted`]).
    pub fn whitted(m: &WhittedLobes, frame: &ShadingFrame) -> Bsdf {
        Bsdf { frame: *frame, model: Model::Whitted(whitted::WhittedModel::new(m)) }
    }

    fn lobes(&self) -> &Lobes {
        match &self.model {
            Model::Pbr(m) => m.lobes(),
            Model::Whitted(m) => m.lobes(),
        }
    }

    /// The frame oriented towards `wo`; `None` when `wo` lies in the geometric plane (or is not
    /// finite).
    fn orient(&self, wo: Vec3) -> Option<Local> {
        let f = &self.frame;
        let s = wo.dot(f.ng);
        if s == 0.0 || !s.is_finite() {
            return None;
        }
        let sign = s.signum();
        let ng = f.ng * sign;
        let mut n = f.ns * sign;
        if wo.dot(n) <= 0.0 || !n.is_finite() {
            n = ng;
        }
        let (eta, coated) = match &self.model {
            Model::Pbr(m) => (m.eta(), m.has_coat()),
            Model::Whitted(m) => (m.eta(), false),
        };
        let base = tangent_frame(n, f.tangent);
        // the coat's frame only where there is a coat (its lobes are the only ones to read it)
        let coat = if coated {
            let mut nc = f.clearcoat_normal.unwrap_or(f.ns) * sign;
            if wo.dot(nc) <= 0.0 || !nc.is_finite() {
                nc = ng;
            }
            Frame::from_z(nc)
        } else {
            base
        };
        Some(Local {
            ng,
            base,
            coat,
            entering: s > 0.0,
            etap: if s > 0.0 { eta } else { 1.0 / eta },
        })
    }

    /// The lobes' selection probabilities for `wo` (summing to 1, or all 0).
    fn probabilities(&self, l: &Local, wo: Vec3) -> [f32; LOBES] {
        let mut w = match &self.model {
            Model::Pbr(m) => m.weights(l, wo),
            Model::Whitted(m) => m.weights(l, wo),
        };
        let sum: f32 = w.iter().map(|x| x.max(0.0)).sum();
        if !(sum > 0.0 && sum.is_finite()) {
            return [0.0; LOBES];
        }
        for x in &mut w {
            *x = x.max(0.0) / sum;
        }
        w
    }

    fn eval_f(&self, l: &Local, wo: Vec3, wi: Vec3) -> Rgb {
        match &self.model {
            Model::Pbr(m) => m.eval(l, wo, wi),
            Model::Whitted(m) => m.eval(l, wo, wi),
        }
    }

    /// The mixture pdf of the non-delta lobes at `wi`.
    fn mixture_pdf(&self, l: &Local, p: &[f32; LOBES], wo: Vec3, wi: Vec3) -> f32 {
        let lobes = self.lobes();
        let (wo_b, wi_b) = (l.base.to_local(wo), l.base.to_local(wi));
        let mut pdf = 0.0;
        if p[DIFFUSE] > 0.0 {
            pdf += p[DIFFUSE] * lambert::pdf_cosine(wi_b);
        }
        if p[SHEEN] > 0.0 {
            pdf += p[SHEEN] * lambert::pdf_uniform(wi_b);
        }
        if let (true, Some(g)) = (p[SPECULAR] > 0.0, lobes.spec) {
            pdf += p[SPECULAR] * g.pdf_reflect(wo_b, wi_b);
        }
        if let (true, Some(g)) = (p[TRANSMISSION] > 0.0, lobes.trans) {
            pdf += p[TRANSMISSION]
                * if lobes.thin {
                    g.pdf_reflect(wo_b, dielectric::mirror(wi_b))
                } else {
                    dielectric::pdf_refract(&g, l.etap, wo_b, wi_b)
                };
        }
        if let (true, Some(g)) = (p[COAT] > 0.0, lobes.coat) {
            pdf += p[COAT] * g.pdf_reflect(l.coat.to_local(wo), l.coat.to_local(wi));
        }
        if pdf.is_finite() {
            pdf
        } else {
            0.0
        }
    }

    /// A direction from non-delta lobe `lobe`, world space.
    fn sample_lobe(&self, lobe: usize, l: &Local, wo: Vec3, u: Vec2) -> Option<Vec3> {
        let lobes = self.lobes();
        let wo_b = l.base.to_local(wo);
        let wi_b = match lobe {
            DIFFUSE => lambert::sample_cosine(u),
            SHEEN => lambert::sample_uniform(u),
            SPECULAR => reflect(wo_b, lobes.spec?.sample_visible(wo_b, u)?),
            TRANSMISSION => {
                let m = lobes.trans?.sample_visible(wo_b, u)?;
                if lobes.thin {
                    dielectric::mirror(reflect(wo_b, m))
                } else {
                    refract(wo_b, m, l.etap)?
                }
            }
            COAT => {
                let wo_c = l.coat.to_local(wo);
                let wi_c = reflect(wo_c, lobes.coat?.sample_visible(wo_c, u)?);
                return l.coat.to_world(wi_c).try_normalize();
            }
            _ => return None,
        };
        l.base.to_world(wi_b).try_normalize()
    }

    /// The BSDF seen from `wo` (unit, world space, pointing away from the surface): its frame
    /// oriented and its lobes' probabilities chosen once, for the several evaluations and draws
    /// of one path vertex. `None` when `wo` lies in the geometric plane (or is not finite):
    /// nothing is scattered towards it.
    #[inline]
    pub fn towards(&self, wo: Vec3) -> Option<Towards<'_>> {
        let l = self.orient(wo)?;
        let p = self.probabilities(&l, wo);
        Some(Towards { bsdf: self, wo, l, p })
    }

    /// f(wo, wi) |cos(wi, ns)| and the solid-angle pdf with which `sample` would pick `wi`; both
    /// 0 for delta lobes. `wo`, `wi` unit, world space, pointing away from the surface; either
    /// side of the surface (transmission). As [`Towards::eval`].
    pub fn eval(&self, wo: Vec3, wi: Vec3) -> BsdfEval {
        self.towards(wo).map_or(BsdfEval { f: Rgb::BLACK, pdf: 0.0 }, |t| t.eval(wi))
    }

    /// The solid-angle pdf with which [`Bsdf::sample`] draws `wi` from a non-delta lobe.
    pub fn pdf(&self, wo: Vec3, wi: Vec3) -> f32 {
        self.towards(wo).map_or(0.0, |t| t.pdf(wi))
    }

    /// Picks a lobe by `uc` and draws from it: `Err(lobe)` for a delta lobe, `Ok(wi)` for a
    /// direction of a non-delta lobe (not yet checked against the BSDF's value there).
    fn draw(
        &self,
        l: &Local,
        p: &[f32; LOBES],
        wo: Vec3,
        uc: f32,
        u: Vec2,
    ) -> Option<Result<Vec3, usize>> {
        let mut lobe = LOBES;
        let mut acc = 0.0;
        for (k, &pk) in p.iter().enumerate() {
            if pk > 0.0 {
                lobe = k;
                acc += pk;
                if uc < acc {
                    break;
                }
            }
        }
        if lobe == LOBES {
            return None;
        }
        if is_delta(lobe) {
            return Some(Err(lobe));
        }
        let wi = self.sample_lobe(lobe, l, wo, u)?;
        let s = wi.dot(l.ng);
        (s != 0.0 && s.is_finite()).then_some(Ok(wi))
    }

    /// A direction drawn from the BSDF: `uc` in [0, 1) picks the lobe, `u` in [0, 1)^2 the
    /// direction. `None` when nothing is reflected or transmitted along the drawn direction. As
    /// [`Towards::sample`].
    pub fn sample(&self, wo: Vec3, uc: f32, u: Vec2) -> Option<BsdfSample> {
        self.towards(wo)?.sample(uc, u)
    }

    /// The raw draw of [`Bsdf::sample`] for the chi-square tests: the direction of a non-delta
    /// lobe even where the BSDF is 0 (its density is what [`Bsdf::pdf`] describes), `None` for
    /// delta lobes and failed draws.
    #[cfg(test)]
    fn draw_direction(&self, wo: Vec3, uc: f32, u: Vec2) -> Option<Vec3> {
        let l = self.orient(wo)?;
        let p = self.probabilities(&l, wo);
        self.draw(&l, &p, wo, uc, u)?.ok()
    }

    /// False when every lobe is a delta (light sampling is useless there).
    pub fn has_non_delta(&self) -> bool {
        match &self.model {
            Model::Pbr(m) => m.has_non_delta(),
            Model::Whitted(m) => m.has_non_delta(),
        }
    }
}

/// A [`Bsdf`] seen from one `wo` ([`Bsdf::towards`]): what [`Bsdf::eval`], [`Bsdf::pdf`] and
/// [`Bsdf::sample`] give, with the frame and the lobes' probabilities found once.
#[derive(Clone, Copy, Debug)]
pub struct Towards<'a> {
    bsdf: &'a Bsdf,
    wo: Vec3,
    l: Local,
    p: [f32; LOBES],
}

impl Towards<'_> {
    /// f(wo, wi) |cos(wi, ns)| and the solid-angle pdf with which [`Towards::sample`] would
    /// pick `wi` (both 0 for delta lobes); `wi` unit, world space, on either side.
    pub fn eval(&self, wi: Vec3) -> BsdfEval {
        let (b, l, wo) = (self.bsdf, &self.l, self.wo);
        let s = wi.dot(l.ng);
        if s == 0.0 || !s.is_finite() {
            return BsdfEval { f: Rgb::BLACK, pdf: 0.0 };
        }
        BsdfEval { f: b.eval_f(l, wo, wi), pdf: b.mixture_pdf(l, &self.p, wo, wi) }
    }

    /// The solid-angle pdf with which [`Towards::sample`] draws `wi` from a non-delta lobe.
    pub fn pdf(&self, wi: Vec3) -> f32 {
        let s = wi.dot(self.l.ng);
        if s == 0.0 || !s.is_finite() {
            return 0.0;
        }
        self.bsdf.mixture_pdf(&self.l, &self.p, self.wo, wi)
    }

    /// A direction drawn from the BSDF: `uc` in [0, 1) picks the lobe, `u` in [0, 1)^2 the
    /// direction. `None` when nothing is reflected or transmitted along the drawn direction.
    pub fn sample(&self, uc: f32, u: Vec2) -> Option<BsdfSample> {
        let (b, l, p, wo) = (self.bsdf, &self.l, &self.p, self.wo);
        let thin = b.lobes().thin;
        match b.draw(l, p, wo, uc, u)? {
            Err(lobe) => {
                let (wi, f) = match &b.model {
                    Model::Pbr(m) => m.delta(lobe, l, wo)?,
                    Model::Whitted(m) => m.delta(lobe, l, wo)?,
                };
                if f.is_black() {
                    return None;
                }
                let transmitted = wi.dot(l.ng) < 0.0;
                let eta = if transmitted && !thin { l.etap } else { 1.0 };
                Some(BsdfSample { wi, f, pdf: p[lobe], delta: true, transmitted, eta })
            }
            Ok(wi) => {
                let f = b.eval_f(l, wo, wi);
                let pdf = b.mixture_pdf(l, p, wo, wi);
                if f.is_black() || pdf.is_nan() || pdf <= 0.0 {
                    return None;
                }
                let transmitted = wi.dot(l.ng) < 0.0;
                let eta = if transmitted && !thin { l.etap } else { 1.0 };
                Some(BsdfSample { wi, f, pdf, delta: false, transmitted, eta })
            }
        }
    }
}

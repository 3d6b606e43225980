//! glTF 2.0's metallic-roughness material (Appendix B) with the KHR_materials_ior, _specular,
//! _transmission, _volume (thin-walled or not), _sheen, _clearcoat, _iridescence and
//! _anisotropy extensions, as one BSDF.
//!
//! The layering, with F the Schlick Fresnel at the microfacet normal m (the half vector):
//! ```text
//! metal      = F_metal(base_color) * specular_brdf
//! dielectric = (1 - max(F_d)) * mix(diffuse, base_color * specular_btdf, transmission)
//!              + F_d * specular_brdf
//! material   = mix(dielectric, metal, metallic)
//! sheen_layer= sheen_color * sheen_brdf + material * min(1 - max(sheen_color) E(wo),
//!                                                        1 - max(sheen_color) E(wi))
//! coated     = mix(sheen_layer, clearcoat_brdf, clearcoat * F_coat(wo . n_coat))
//! ```
//! with `F_d = specular * Schlick(F0, 1)`, `F0 = min(((ior - 1) / (ior + 1))^2 specular_color, 1)`
//! (KHR_materials_specular's `fresnel_mix`), `F_metal = Schlick(base_color, 1)`, and, with
//! iridescence, each Schlick term mixed with the thin-film Fresnel by the iridescence factor
//! (KHR_materials_iridescence). `specular_brdf` is GGX with the height-correlated Smith G2,
//! anisotropic per KHR_materials_anisotropy (alpha along the rotated tangent
//! `mix(alpha, 1, strength^2)`, alpha across it); `sheen_brdf` is the Charlie lobe
//! ([`super::sheen`], bounded so that it never reflects more than 1); `clearcoat_brdf` is an
//! isotropic GGX of alpha `clearcoat_roughness^2` about the clearcoat normal with F0 0.04 (ior 1.5, KHR_materials_clearcoat's `fresnel_coat`).
//!
//! Transmission:
//! - not thin-walled: the rough dielectric BTDF of Walter et al. 2007 ("Microfacet Models for
//!   Refraction through Rough Surfaces", EGSR, eq. 21, with the generalised half vector of
//!   eq. 16), tinted by `base_color`, with the radiance scaling 1 / eta^2 of non-symmetric
//!   transport (Veach 1997, section 5.2) that cancels when the path leaves the object again.
//!   Seen from inside (`wo` below the geometric normal), Schlick is evaluated with the cosine on
//!   the outside of the microfacet, and is 1 past the critical angle (total internal reflection).
//! - thin-walled: the light leaves on the other side without bending: the direction GGX would
//!   reflect, mirrored through the surface plane, spread by a roughness scaled by
//!   `clamp(2 ior - 2, 0, 1)` (as the Khronos glTF Sample Viewer does: a sheet of index 1 does
//!   not blur). The layer's weight is `(1 - max(F_d))`, as in the formula above.
//!
//! A lobe whose alpha is below [`super::microfacet::SMOOTH_ALPHA`] becomes a delta: mirror reflection,
//! refraction (or straight-through passage when thin-walled, or when `ior` is within 1e-3 of 1,
//! where refraction does not bend), clearcoat mirror. The Fresnel weights of those deltas are
//! evaluated at the macro normal.

use super::dielectric;
use super::fresnel::{iridescence, schlick};
use super::lambert::lambert_cos;
use super::microfacet::{refract, Ggx};
use super::sheen::{albedo, bounded_cos, MIN_SHEEN_ALPHA};
use super::{Lobes, Local, PbrParams, LOBES};
use crate::math::Rgb;
use glam::Vec3;

/// The least share of the lobe choice a lobe keeps while it can reflect at all, relative to its
/// largest possible weight: the estimates below come from `wo` alone and would otherwise starve
/// a lobe at angles where the estimate, but not the lobe, vanishes.
const FLOOR: f32 = 0.05;

/// The parameters of [`PbrParams`] sanitised (clamped into range, NaN to default) and turned into
/// what evaluation needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct PbrModel {
    base_color: Rgb,
    metallic: f32,
    ior: f32,
    /// F0 of the dielectric, before the `specular` weight.
    f0: Rgb,
    specular: f32,
    transmission: f32,
    thin: bool,
    sheen_color: Rgb,
    sheen_max: f32,
    sheen_alpha: f32,
    clearcoat: f32,
    iridescence: f32,
    film_ior: f32,
    film_nm: f32,
    lobes: Lobes,
}

/// `x` clamped to [lo, hi], NaN to `default`.
fn unit(x: f32, lo: f32, hi: f32, default: f32) -> f32 {
    if x.is_nan() {
        default
    } else {
        x.clamp(lo, hi)
    }
}

fn colour(c: Rgb, hi: f32) -> Rgb {
    Rgb::new(unit(c.r, 0.0, hi, 0.0), unit(c.g, 0.0, hi, 0.0), unit(c.b, 0.0, hi, 0.0))
}

fn avg(c: Rgb) -> f32 {
    (c.r + c.g + c.b) / 3.0
}

impl PbrModel {
    pub(super) fn new(p: &PbrParams) -> PbrModel {
        let base_color = colour(p.base_color, 1.0);
        let ior = unit(p.ior, 1.0, 10.0, 1.5);
        let specular_color = colour(p.specular_color, f32::MAX);
        let r0 = ((ior - 1.0) / (ior + 1.0)).powi(2);
        let f0 = Rgb::new(
            (r0 * specular_color.r).min(1.0),
            (r0 * specular_color.g).min(1.0),
            (r0 * specular_color.b).min(1.0),
        );
        let roughness = unit(p.roughness, 0.0, 1.0, 1.0);
        let alpha = roughness * roughness;
        let strength = unit(p.anisotropy, 0.0, 1.0, 0.0);
        // KHR_materials_anisotropy: alpha_t = mix(alpha, 1, strength^2), alpha_b = alpha
        let along = |a: f32| a + (1.0 - a) * strength * strength;
        let spec = Ggx::new(along(alpha), alpha);
        let thin = p.thin_walled;
        let transmission = unit(p.transmission, 0.0, 1.0, 0.0);
        let trans = if thin {
            let r = roughness * (2.0 * ior - 2.0).clamp(0.0, 1.0);
            Ggx::new(along(r * r), r * r)
        } else if ior - 1.0 < 1e-3 {
            None
        } else {
            spec
        };
        let clearcoat = unit(p.clearcoat, 0.0, 1.0, 0.0);
        let cr = unit(p.clearcoat_roughness, 0.0, 1.0, 0.0);
        let coat = Ggx::new(cr * cr, cr * cr);
        let sheen_color = colour(p.sheen_color, 1.0);
        PbrModel {
            base_color,
            metallic: unit(p.metallic, 0.0, 1.0, 1.0),
            ior,
            f0,
            specular: unit(p.specular, 0.0, 1.0, 1.0),
            transmission,
            thin,
            sheen_color,
            sheen_max: sheen_color.max_channel(),
            sheen_alpha: unit(p.sheen_roughness, MIN_SHEEN_ALPHA, 1.0, MIN_SHEEN_ALPHA),
            clearcoat,
            iridescence: unit(p.iridescence, 0.0, 1.0, 0.0),
            film_ior: unit(p.iridescence_ior, 1.0, 10.0, 1.3),
            film_nm: unit(p.iridescence_thickness, 0.0, 1e5, 400.0),
            lobes: Lobes { spec, trans, thin, coat },
        }
    }

    pub(super) fn lobes(&self) -> &Lobes {
        &self.lobes
    }

    /// The index ratio crossed by refraction: n of the far side over n of `wo`'s side.
    pub(super) fn eta(&self) -> f32 {
        self.ior
    }

    /// True when a clear coat covers the base (its lobes read the coat's frame).
    pub(super) fn has_coat(&self) -> bool {
        self.clearcoat > 0.0
    }

    /// True when the BSDF has a lobe that is not a delta.
    pub(super) fn has_non_delta(&self) -> bool {
        let dielectric = 1.0 - self.metallic;
        let diffuse = dielectric * (1.0 - self.transmission) * avg(self.base_color) > 0.0;
        let spec = self.lobes.spec.is_some() && (self.metallic > 0.0 || self.specular > 0.0);
        let trans = self.lobes.trans.is_some() && dielectric * self.transmission > 0.0;
        let coat = self.lobes.coat.is_some() && self.clearcoat > 0.0;
        diffuse || spec || trans || coat || self.sheen_max > 0.0
    }

    /// The Fresnel factors (dielectric, with the `specular` weight; metal) for the cosine
    /// `cos_m` between `wo` and the microfacet normal.
    fn fresnel(&self, cos_m: f32, inside: bool) -> (Rgb, Rgb) {
        let cos_m = cos_m.clamp(0.0, 1.0);
        let mut metal = schlick(self.base_color, 1.0, cos_m);
        if self.iridescence > 0.0 {
            let film = iridescence(self.film_ior, self.film_nm, cos_m, self.base_color);
            metal = mix(metal, film, self.iridescence);
        }
        // Schlick wants the cosine on the outside (the less dense side)
        let cos_out = if inside {
            match dielectric::outside_cosine(cos_m, self.ior) {
                Some(c) => c,
                None => return (Rgb::WHITE, metal),
            }
        } else {
            cos_m
        };
        let mut diel = schlick(self.f0, 1.0, cos_out);
        if self.iridescence > 0.0 {
            let film = iridescence(self.film_ior, self.film_nm, cos_out, self.f0);
            diel = mix(diel, film, self.iridescence);
        }
        (diel * self.specular, metal)
    }

    /// Whether `wo` sees the inside of a refracting (not thin-walled) dielectric.
    fn inside(&self, l: &Local) -> bool {
        !l.entering && !self.thin && self.transmission > 0.0
    }

    /// KHR_materials_clearcoat's `clearcoat * F_coat(wo . n_coat)`.
    fn coat_weight(&self, l: &Local, wo: Vec3) -> f32 {
        if self.clearcoat <= 0.0 {
            return 0.0;
        }
        let c = wo.dot(l.coat.z).abs();
        self.clearcoat * schlick(Rgb::splat(0.04), 1.0, c).r
    }

    /// KHR_materials_sheen's albedo scaling of the layers below the sheen.
    fn sheen_scale(&self, cos_o: f32, cos_i: f32) -> f32 {
        if self.sheen_max <= 0.0 {
            return 1.0;
        }
        let e = albedo(cos_o, self.sheen_alpha).max(albedo(cos_i.abs(), self.sheen_alpha));
        1.0 - self.sheen_max * e.min(1.0)
    }

    /// f(wo, wi) |cos(wi)| of the non-delta lobes, world directions on either side.
    pub(super) fn eval(&self, l: &Local, wo: Vec3, wi: Vec3) -> Rgb {
        let reflect = wi.dot(l.ng) > 0.0;
        let (wo_b, wi_b) = (l.base.to_local(wo), l.base.to_local(wi));
        let fc = self.coat_weight(l, wo);
        let dielectric = 1.0 - self.metallic;
        let inside = self.inside(l);
        let mut f = Rgb::BLACK;
        if reflect && wi_b.z > 0.0 {
            if let Some(m) = (wo_b + wi_b).try_normalize() {
                let (fd, fm) = self.fresnel(wo_b.dot(m), inside);
                let spec = self.lobes.spec.map_or(0.0, |g| g.reflect_cos(wo_b, wi_b, m));
                let diffuse =
                    lambert_cos(wi_b) * (1.0 - self.transmission) * (1.0 - fd.max_channel());
                let diel = self.base_color * diffuse + fd * spec;
                let base = diel * dielectric + fm * (spec * self.metallic);
                f = base * self.sheen_scale(wo_b.z, wi_b.z);
                if self.sheen_max > 0.0 {
                    f += self.sheen_color * bounded_cos(self.sheen_alpha, wo_b, wi_b);
                }
            }
        } else if !reflect && wi_b.z < 0.0 && dielectric * self.transmission > 0.0 {
            let t = match self.lobes.trans {
                Some(g) if self.thin => {
                    let mirrored = dielectric::mirror(wi_b);
                    match (wo_b + mirrored).try_normalize() {
                        Some(m) => {
                            let (fd, _) = self.fresnel(wo_b.dot(m), false);
                            (1.0 - fd.max_channel()) * g.reflect_cos(wo_b, mirrored, m)
                        }
                        None => 0.0,
                    }
                }
                Some(g) => self.refract_cos(&g, l.etap, inside, wo_b, wi_b),
                None => 0.0,
            };
            let scale = self.sheen_scale(wo_b.z, wi_b.z);
            f = self.base_color * (t * dielectric * self.transmission * scale);
        }
        f *= 1.0 - fc;
        if let (true, Some(g)) = (reflect && fc > 0.0, self.lobes.coat) {
            let (wo_c, wi_c) = (l.coat.to_local(wo), l.coat.to_local(wi));
            if let Some(m) = (wo_c + wi_c).try_normalize() {
                f += Rgb::splat(fc * g.reflect_cos(wo_c, wi_c, m));
            }
        }
        f
    }

    /// (1 - max(F_d)) times Walter et al. 2007's BTDF times |cos(wi)|, divided by eta^2
    /// (radiance), for `wo` above and `wi` below the local surface.
    fn refract_cos(&self, g: &Ggx, etap: f32, inside: bool, wo: Vec3, wi: Vec3) -> f32 {
        let Some(m) = dielectric::refraction_normal(etap, wo, wi) else { return 0.0 };
        let (fd, _) = self.fresnel(wo.dot(m), inside);
        (1.0 - fd.max_channel()) * dielectric::btdf_cos(g, etap, wo, wi, m)
    }

    /// The lobes' unnormalised selection weights for `wo`, in the order of [`LOBES`].
    pub(super) fn weights(&self, l: &Local, wo: Vec3) -> [f32; LOBES] {
        let wo_b = l.base.to_local(wo);
        let c = wo_b.z;
        let fc = self.coat_weight(l, wo);
        let e = if self.sheen_max > 0.0 { albedo(c, self.sheen_alpha).min(1.0) } else { 0.0 };
        let rest = (1.0 - fc) * (1.0 - self.sheen_max * e);
        let (fd, fm) = self.fresnel(c, self.inside(l));
        let dielectric = 1.0 - self.metallic;
        let floor = |v: f32, most: f32| v.max(FLOOR * most);
        let reflectance = dielectric * avg(fd) + self.metallic * avg(fm);
        let spec = rest * floor(reflectance, dielectric * self.specular + self.metallic);
        let body = dielectric * avg(self.base_color);
        let pass = 1.0 - fd.max_channel();
        let diffuse =
            rest * floor(body * (1.0 - self.transmission) * pass, body * (1.0 - self.transmission));
        let trans = rest * floor(body * self.transmission * pass, body * self.transmission);
        let sheen = (1.0 - fc) * floor(self.sheen_max * e, self.sheen_max);
        let mut w = [0.0; LOBES];
        w[super::DIFFUSE] = diffuse;
        w[super::SHEEN] = sheen;
        // a delta lobe's weight at wo is exact: no floor, so that its f / pdf varies least
        // and a lobe that cannot scatter (refraction past the critical angle) is never chosen
        let (s, t, k) = (&self.lobes.spec, &self.lobes.trans, &self.lobes.coat);
        if s.is_some() {
            w[super::SPECULAR] = spec;
        } else {
            w[super::DELTA_SPECULAR] = rest * reflectance;
        }
        if t.is_some() {
            w[super::TRANSMISSION] = trans;
        } else {
            w[super::DELTA_TRANSMISSION] = rest * body * self.transmission * pass;
        }
        w[if k.is_some() { super::COAT } else { super::DELTA_COAT }] = fc;
        w
    }

    /// The direction and weight of delta lobe `lobe` for `wo`, if it reflects or passes light.
    pub(super) fn delta(&self, lobe: usize, l: &Local, wo: Vec3) -> Option<(Vec3, Rgb)> {
        let wo_b = l.base.to_local(wo);
        let fc = self.coat_weight(l, wo);
        let dielectric = 1.0 - self.metallic;
        match lobe {
            super::DELTA_COAT => {
                let wi = super::microfacet::reflect(wo, l.coat.z);
                (wi.dot(l.ng) > 0.0).then_some((wi, Rgb::splat(fc)))
            }
            super::DELTA_SPECULAR => {
                let wi = l.base.to_world(Vec3::new(-wo_b.x, -wo_b.y, wo_b.z));
                if wi.dot(l.ng) <= 0.0 {
                    return None;
                }
                let (fd, fm) = self.fresnel(wo_b.z, self.inside(l));
                let w = (fd * dielectric + fm * self.metallic)
                    * ((1.0 - fc) * self.sheen_scale(wo_b.z, wo_b.z));
                Some((wi, w))
            }
            super::DELTA_TRANSMISSION => {
                let inside = self.inside(l);
                let (wi_b, radiance) = if self.thin {
                    (-wo_b, 1.0)
                } else {
                    (refract(wo_b, Vec3::Z, l.etap)?, 1.0 / (l.etap * l.etap))
                };
                let wi = l.base.to_world(wi_b);
                if wi.dot(l.ng) >= 0.0 {
                    return None;
                }
                let (fd, _) = self.fresnel(wo_b.z, inside);
                let scale = (1.0 - fc) * self.sheen_scale(wo_b.z, wi_b.z);
                let k =
                    dielectric * self.transmission * (1.0 - fd.max_channel()) * radiance * scale;
                Some((wi, self.base_color * k))
            }
            _ => None,
        }
    }
}

fn mix(a: Rgb, b: Rgb, t: f32) -> Rgb {
    a * (1.0 - t) + b * t
}

//! The sheen lobe of KHR_materials_sheen: the "Charlie" distribution and visibility of Conty
//! Estevez and Kulla 2017 ("Production Friendly Microfacet Sheen BRDF", SIGGRAPH course), and
//! the directional albedo E(cos theta) that the albedo-scaling layering needs, tabulated at first
//! use by numerical integration.

use glam::Vec3;
use std::f32::consts::PI;
use std::sync::OnceLock;

/// The smallest sheen alpha used: KHR_materials_sheen's alpha is the sheen roughness itself, and
/// at 0 the distribution is singular; below 0.01 the lobe's albedo is negligible anyway.
pub const MIN_SHEEN_ALPHA: f32 = 0.01;

/// The Charlie distribution D(m) = (2 + 1/alpha) sin(theta_m)^(1/alpha) / (2 pi) for the cosine
/// `cos_m` of the microfacet normal (Conty Estevez and Kulla 2017, eq. 2).
#[inline]
pub fn charlie_d(alpha: f32, cos_m: f32) -> f32 {
    let inv = 1.0 / alpha;
    let sin2 = (1.0 - cos_m * cos_m).max(0.0);
    (2.0 + inv) * crate::math::powf(sin2, 0.5 * inv) / (2.0 * PI)
}

/// The fitted exponent of the Charlie Lambda (Conty Estevez and Kulla 2017, table 1, blended by
/// (1 - alpha)^2 as the KHR_materials_sheen spec writes it).
fn l(x: f32, alpha: f32) -> f32 {
    let t = (1.0 - alpha) * (1.0 - alpha);
    let mix = |a1: f32, a0: f32| a1 + (a0 - a1) * t;
    let a = mix(21.5473, 25.3245);
    let b = mix(3.82987, 3.32435);
    let c = mix(0.19823, 0.16801);
    let d = mix(-1.97760, -1.27393);
    let e = mix(-4.32054, -4.85967);
    a / (1.0 + b * crate::math::powf(x.max(1e-7), c)) + d * x + e
}

/// Lambda of the Charlie microfibres for the cosine `cos` (in [0, 1]) of a direction
/// (Conty Estevez and Kulla 2017, eq. 3, with its symmetric extension above 0.5).
#[inline]
pub fn lambda(cos: f32, alpha: f32) -> f32 {
    let c = cos.abs();
    if c < 0.5 {
        l(c, alpha).exp()
    } else {
        (2.0 * l(0.5, alpha) - l(1.0 - c, alpha)).exp()
    }
}

/// f(wo, wi) cos(wi) of the sheen lobe with sheen colour 1, for unit local `wo`, `wi` in the
/// upper hemisphere: D V cos(wi) with V = 1 / ((1 + Lambda(wo) + Lambda(wi)) 4 cos(wo) cos(wi))
/// (the KHR_materials_sheen spec's "Charlie" visibility).
#[inline]
pub fn sheen_cos(alpha: f32, wo: Vec3, wi: Vec3) -> f32 {
    if wo.z <= 0.0 || wi.z <= 0.0 {
        return 0.0;
    }
    let Some(m) = (wo + wi).try_normalize() else { return 0.0 };
    let g = 1.0 / (1.0 + lambda(wo.z, alpha) + lambda(wi.z, alpha));
    charlie_d(alpha, m.z) * g / (4.0 * wo.z)
}

/// [`sheen_cos`] divided by max(1, E(wo), E(wi)): the Charlie lobe with its fitted visibility
/// reflects more than it receives at grazing angles for small alphas (E reaches 1.07 at
/// cos 0.01 for alpha 0.05, 1.9 for alpha 0.01, by the integration of [`albedo`]). Dividing by
/// the larger albedo keeps the lobe reciprocal and bounds its albedo by 1; it changes nothing
/// where both albedos are below 1.
#[inline]
pub fn bounded_cos(alpha: f32, wo: Vec3, wi: Vec3) -> f32 {
    let f = sheen_cos(alpha, wo, wi);
    if f <= 0.0 {
        return 0.0;
    }
    f / albedo(wo.z, alpha).max(albedo(wi.z, alpha)).max(1.0)
}

/// Number of cosines in the albedo table.
const NC: usize = 32;
/// Number of alphas in the albedo table (from [`MIN_SHEEN_ALPHA`] to 1, quadratically spaced).
const NA: usize = 24;

/// E(cos theta_o, alpha): the directional albedo of the sheen lobe of colour 1, the integral of
/// [`sheen_cos`] over the hemisphere, bilinear in a table over sqrt(cos) (nodes `(i + 0.5) / NC`,
/// dense at grazing angles where E changes fastest) and over sqrt(alpha - MIN_SHEEN_ALPHA) (dense
/// at small alphas, likewise). The table is computed once, deterministically
/// (a midpoint rule, 48 cosines by 48 azimuths over the half-sphere that symmetry needs).
pub fn albedo(cos: f32, alpha: f32) -> f32 {
    let t = table();
    let x = (cos.clamp(0.0, 1.0).sqrt() * NC as f32 - 0.5).clamp(0.0, (NC - 1) as f32);
    let y = (((alpha.clamp(MIN_SHEEN_ALPHA, 1.0) - MIN_SHEEN_ALPHA) / (1.0 - MIN_SHEEN_ALPHA))
        .sqrt()
        * (NA - 1) as f32)
        .clamp(0.0, (NA - 1) as f32);
    let (i, j) = ((x as usize).min(NC - 2), (y as usize).min(NA - 2));
    let (fx, fy) = (x - i as f32, y - j as f32);
    let at = |i: usize, j: usize| t[j * NC + i];
    let a = at(i, j) + (at(i + 1, j) - at(i, j)) * fx;
    let b = at(i, j + 1) + (at(i + 1, j + 1) - at(i, j + 1)) * fx;
    a + (b - a) * fy
}

fn table() -> &'static [f32; NC * NA] {
    static TABLE: OnceLock<[f32; NC * NA]> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t = [0.0; NC * NA];
        for j in 0..NA {
            let s = j as f32 / (NA - 1) as f32;
            let alpha = MIN_SHEEN_ALPHA + (1.0 - MIN_SHEEN_ALPHA) * s * s;
            for i in 0..NC {
                let c = ((i as f32 + 0.5) / NC as f32).powi(2);
                t[j * NC + i] = integrate(c, alpha);
            }
        }
        t
    })
}

/// The hemispherical integral of [`sheen_cos`] for `wo` at cosine `c`, by the midpoint rule in
/// (cos theta_i, phi_i) over phi in [0, pi] (the lobe is symmetric about the plane of `wo`).
fn integrate(c: f32, alpha: f32) -> f32 {
    const N: usize = 48;
    let wo = Vec3::new((1.0 - c * c).sqrt(), 0.0, c);
    let mut sum = 0.0f64;
    for a in 0..N {
        let z = (a as f32 + 0.5) / N as f32;
        let s = (1.0 - z * z).sqrt();
        for b in 0..N {
            let phi = PI * (b as f32 + 0.5) / N as f32;
            let wi = Vec3::new(s * phi.cos(), s * phi.sin(), z);
            sum += sheen_cos(alpha, wo, wi) as f64;
        }
    }
    // d(omega) = d(cos) d(phi), over phi in [0, pi] doubled
    (sum * 2.0 * std::f64::consts::PI / (N * N) as f64) as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn charlie_distribution_is_normalised_over_projected_normals() {
        for alpha in [0.1f32, 0.5, 1.0] {
            let n = 4000;
            let mut sum = 0.0f64;
            for i in 0..n {
                let z = (i as f32 + 0.5) / n as f32;
                sum += (charlie_d(alpha, z) * z) as f64;
            }
            let integral = sum * 2.0 * std::f64::consts::PI / n as f64;
            assert!((integral - 1.0).abs() < 0.01, "{alpha}: {integral}");
        }
    }

    #[test]
    fn albedo_table_matches_a_fresh_integration_between_nodes() {
        for j in 0..=10 {
            for i in 0..=10 {
                let (c, a) = (0.05 + 0.09 * i as f32, 0.05 + 0.095 * j as f32);
                let e = albedo(c, a);
                let direct = integrate(c, a);
                assert!(
                    (e - direct).abs() < 0.02 * direct.max(0.2),
                    "E({c}, {a}) = {e} vs {direct}"
                );
            }
        }
    }
}

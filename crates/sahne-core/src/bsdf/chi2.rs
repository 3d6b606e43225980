//! Test support: Pearson's chi-square test of a direction sampler against its pdf, in the
//! manner of pbrt-v4's `bsdfs_test.cpp` and Mitsuba 3's `chi2` module: the sphere is binned in
//! (cos theta, phi), expected counts come from integrating the pdf over each bin, bins expecting
//! fewer than 5 samples are pooled, and the statistic's p-value comes from the chi-square CDF
//! (the regularised incomplete gamma function).

use crate::math::Vec3;
use crate::sampler::Rng;
use std::f64::consts::PI;

/// ln Gamma(x) for x > 0 by Lanczos' approximation (g = 7, 9 terms; Numerical Recipes 3rd ed.,
/// section 6.1, and Godfrey's coefficients), accurate to about 1e-15.
pub fn ln_gamma(x: f64) -> f64 {
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        // reflection formula
        return (PI / (PI * x).sin()).ln() - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + 7.5;
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    0.5 * (2.0 * PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// The regularised upper incomplete gamma function Q(a, x) = Gamma(a, x) / Gamma(a): by its
/// series below x = a + 1 and by its continued fraction (modified Lentz) above (Numerical
/// Recipes 3rd ed., section 6.2).
pub fn gamma_q(a: f64, x: f64) -> f64 {
    if x <= 0.0 {
        return 1.0;
    }
    let ln_pre = a * x.ln() - x - ln_gamma(a);
    if x < a + 1.0 {
        let (mut sum, mut term, mut ap) = (1.0 / a, 1.0 / a, a);
        for _ in 0..10_000 {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if term.abs() < sum.abs() * 1e-15 {
                break;
            }
        }
        1.0 - sum * ln_pre.exp()
    } else {
        let tiny = 1e-300;
        let mut b = x + 1.0 - a;
        let mut c = 1.0 / tiny;
        let mut d = 1.0 / b;
        let mut h = d;
        for i in 1..10_000 {
            let an = -(i as f64) * (i as f64 - a);
            b += 2.0;
            d = an * d + b;
            if d.abs() < tiny {
                d = tiny;
            }
            c = b + an / c;
            if c.abs() < tiny {
                c = tiny;
            }
            d = 1.0 / d;
            let del = d * c;
            h *= del;
            if (del - 1.0).abs() < 1e-15 {
                break;
            }
        }
        ln_pre.exp() * h
    }
}

/// Pearson's statistic over `(observed, expected)` cells, cells expecting fewer than 5 pooled
/// (smallest first) until the pool expects 5; returns (statistic, degrees of freedom, p-value),
/// or an error when a cell that expects nothing was hit.
pub fn pearson(cells: &[(f64, f64)]) -> Result<(f64, usize, f64), String> {
    let mut sorted: Vec<(f64, f64)> = cells.to_vec();
    sorted.sort_by(|a, b| a.1.total_cmp(&b.1));
    let mut stat = 0.0;
    let mut n = 0usize;
    let (mut po, mut pe) = (0.0, 0.0);
    for &(o, e) in &sorted {
        if e <= 0.0 {
            if o > 0.0 {
                return Err(format!("{o} samples where the pdf is 0"));
            }
            continue;
        }
        if e < 5.0 || pe > 0.0 && pe < 5.0 {
            po += o;
            pe += e;
            if pe >= 5.0 {
                stat += (po - pe) * (po - pe) / pe;
                n += 1;
                po = 0.0;
                pe = 0.0;
            }
            continue;
        }
        stat += (o - e) * (o - e) / e;
        n += 1;
    }
    if pe > 0.0 {
        stat += (po - pe) * (po - pe) / pe;
        n += 1;
    }
    let dof = n.saturating_sub(1).max(1);
    Ok((stat, dof, gamma_q(dof as f64 / 2.0, stat / 2.0)))
}

/// Bins of cos theta over [-1, 1].
const NT: usize = 40;
/// Bins of phi over [0, 2 pi).
const NP: usize = 40;
/// Quadrature points per bin and dimension.
const SUB: usize = 8;

/// The direction of (cos theta, phi) about +z.
fn dir(z: f64, phi: f64) -> Vec3 {
    let s = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new((s * phi.cos()) as f32, (s * phi.sin()) as f32, z as f32)
}

/// The integral of `pdf` over each (cos theta, phi) bin, by the midpoint rule on a SUB x SUB
/// grid in (theta, phi) within the bin (d omega = sin theta d theta d phi), which resolves lobes
/// at the poles better than a grid in cos theta; in bin order `t * NP + p`.
pub fn bin_integrals(pdf: &dyn Fn(Vec3) -> f32) -> Vec<f64> {
    let dp = 2.0 * PI / (NP * SUB) as f64;
    let mut out = vec![0.0; NT * NP];
    for (t, row) in out.chunks_mut(NP).enumerate() {
        // theta runs from acos of the bin's upper cosine to acos of its lower one
        let z0 = -1.0 + 2.0 * t as f64 / NT as f64;
        let z1 = -1.0 + 2.0 * (t + 1) as f64 / NT as f64;
        let (th0, th1) = (z1.clamp(-1.0, 1.0).acos(), z0.clamp(-1.0, 1.0).acos());
        let dth = (th1 - th0) / SUB as f64;
        for (p, cell) in row.iter_mut().enumerate() {
            let mut sum = 0.0;
            for a in 0..SUB {
                let th = th0 + (a as f64 + 0.5) * dth;
                for b in 0..SUB {
                    let phi = ((p * SUB + b) as f64 + 0.5) * dp;
                    sum += pdf(dir(th.cos(), phi)) as f64 * th.sin();
                }
            }
            *cell = sum * dth * dp;
        }
    }
    out
}

/// The bin of unit direction `w`.
fn bin(w: Vec3) -> usize {
    let t = (((w.z as f64 + 1.0) / 2.0 * NT as f64) as usize).min(NT - 1);
    let phi = (w.y as f64).atan2(w.x as f64).rem_euclid(2.0 * PI);
    let p = ((phi / (2.0 * PI) * NP as f64) as usize).min(NP - 1);
    t * NP + p
}

/// Draws `n` times from `sample` (which gets the uniform numbers (uc, u) and returns a direction
/// or `None` for a delta lobe or a failed draw) and tests the counts against `pdf` with
/// Pearson's chi-square; `Err` (with the statistic) when the p-value is below `alpha`.
pub fn test(
    sample: &dyn Fn(f32, glam::Vec2) -> Option<Vec3>,
    pdf: &dyn Fn(Vec3) -> f32,
    n: usize,
    seed: u64,
    alpha: f64,
) -> Result<f64, String> {
    let mut rng = Rng::new(seed, 17, 29);
    let mut observed = vec![0.0f64; NT * NP];
    for _ in 0..n {
        let uc = rng.next_f32();
        let u = rng.next_vec2();
        if let Some(w) = sample(uc, u) {
            if !w.is_finite() || (w.length() - 1.0).abs() > 1e-3 {
                return Err(format!("sampled a non-unit direction {w}"));
            }
            observed[bin(w)] += 1.0;
        }
    }
    let expected = bin_integrals(pdf);
    let cells: Vec<(f64, f64)> =
        observed.iter().zip(&expected).map(|(&o, &e)| (o, e * n as f64)).collect();
    let (stat, dof, p) = pearson(&cells)?;
    if p < alpha {
        return Err(format!("chi2 = {stat:.1} with {dof} dof: p = {p:.3e}"));
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn incomplete_gamma_matches_known_chi_square_quantiles() {
        // chi-square upper tail: P(X > 3.841) = 0.05 for 1 dof, P(X > 18.307) = 0.05 for 10,
        // P(X > 124.342) = 0.05 for 100
        for (dof, x) in [(1.0, 3.841_459), (10.0, 18.307_04), (100.0, 124.342_1)] {
            let q = gamma_q(dof / 2.0, x / 2.0);
            assert!((q - 0.05).abs() < 1e-4, "{dof}: {q}");
        }
        assert!((ln_gamma(5.0) - 24f64.ln()).abs() < 1e-12);
        assert!((ln_gamma(0.5) - PI.sqrt().ln()).abs() < 1e-12);
    }

    #[test]
    fn chi_square_rejects_a_sampler_that_disagrees_with_its_pdf() {
        // uniform hemisphere samples tested against the cosine pdf
        let sample = |_: f32, u: glam::Vec2| Some(crate::bsdf::lambert::sample_uniform(u));
        let pdf = |w: Vec3| crate::bsdf::lambert::pdf_cosine(w);
        assert!(test(&sample, &pdf, 100_000, 1, 1e-3).is_err());
        let good = |w: Vec3| crate::bsdf::lambert::pdf_uniform(w);
        assert!(test(&sample, &good, 100_000, 1, 1e-3).is_ok());
    }
}

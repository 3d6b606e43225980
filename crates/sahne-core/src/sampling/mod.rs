//! Sampling distributions over discrete weights: [`Distribution1D`] (a piecewise-constant
//! function on [0, 1), sampled by inverting its CDF), [`Distribution2D`] (a piecewise-constant
//! function on [0, 1)^2, a marginal over rows and one conditional per row) and [`AliasTable`]
//! (Walker's alias method, Vose's construction: an index in O(1) from one uniform number).
//!
//! All three take non-negative weights: a negative, NaN or infinite weight counts as 0, and
//! when every weight is 0 the distribution is uniform (so that sampling never fails). An entry
//! of weight 0 is never drawn while any weight is positive. Tables are built in f64 and stored
//! in f32, in index order only, so the same weights always give the same tables and samples.

mod alias;
mod distribution;

pub use alias::AliasTable;
pub use distribution::{Distribution1D, Distribution2D};

/// A weight as the distributions take it: finite and positive, else 0.
#[inline]
fn sanitize(w: f32) -> f64 {
    if w.is_finite() && w > 0.0 {
        w as f64
    } else {
        0.0
    }
}

/// The largest f32 below 1: where a sample in [0, 1) is clamped to.
pub(crate) const ONE_MINUS_EPSILON: f32 = 1.0 - f32::EPSILON / 2.0;

/// Pearson's chi-square statistic of `observed` counts against `expected` counts, bins whose
/// expected count is below 5 pooled into one (the usual validity rule); with the number of
/// bins it was computed over (so degrees of freedom are that number minus 1). A bin expected
/// empty that holds a sample gives infinity.
#[cfg(test)]
pub(crate) fn chi_square(observed: &[u64], expected: &[f64]) -> (f64, usize) {
    assert_eq!(observed.len(), expected.len());
    let (mut chi2, mut bins) = (0.0, 0);
    let (mut pooled_obs, mut pooled_exp) = (0.0, 0.0);
    for (&o, &e) in observed.iter().zip(expected) {
        if e == 0.0 && o > 0 {
            return (f64::INFINITY, bins);
        }
        if e < 5.0 {
            pooled_obs += o as f64;
            pooled_exp += e;
        } else {
            chi2 += (o as f64 - e).powi(2) / e;
            bins += 1;
        }
    }
    if pooled_exp > 0.0 {
        chi2 += (pooled_obs - pooled_exp).powi(2) / pooled_exp;
        bins += 1;
    }
    (chi2, bins)
}

/// A chi-square threshold for `dof` degrees of freedom far in the tail: the mean plus 6
/// standard deviations (the chi-square distribution has mean `dof` and variance `2 dof`), so a
/// correct sampler passes for any fixed seed while a wrong pdf, with the sample counts the
/// tests use, exceeds it many times over.
#[cfg(test)]
pub(crate) fn chi_square_limit(dof: usize) -> f64 {
    let k = dof.max(1) as f64;
    k + 6.0 * (2.0 * k).sqrt() + 10.0
}

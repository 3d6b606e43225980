//! Walker's alias method with Vose's construction (M. D. Vose, "A Linear Algorithm for
//! Generating Random Numbers with a Given Distribution", IEEE TSE 17(9), 1991; also Pharr,
//! Jakob and Humphreys, "Physically Based Rendering", 4th ed., section A.1).

use super::{sanitize, ONE_MINUS_EPSILON};

/// A discrete distribution over `n` indices, sampled in O(1): uniform `u` picks bucket
/// `floor(u n)`, and the rest of `u n` chooses between the bucket's own index (with the
/// bucket's probability) and its alias.
///
/// Precision: a uniform f32 in [0, 1) has 24 bits; with `n = 2^k` buckets, `24 - k` of them
/// choose within the bucket, so probabilities are resolved to `2^(k - 24) / n`. Use it for
/// tables of up to some 2^16 entries (lights, not texels).
#[derive(Clone, Debug, PartialEq)]
pub struct AliasTable {
    /// Probability of keeping the bucket's own index, in [0, 1].
    prob: Vec<f32>,
    /// The other index of each bucket.
    alias: Vec<u32>,
    /// The normalised weights.
    pmf: Vec<f32>,
}

impl AliasTable {
    /// The table of `weights` (a negative, NaN or infinite weight counts as 0; all zero gives
    /// the uniform distribution). `None` when `weights` is empty or has more than `u32::MAX`
    /// entries.
    pub fn new(weights: &[f32]) -> Option<Self> {
        let n = weights.len();
        if n == 0 || u32::try_from(n).is_err() {
            return None;
        }
        let mut w: Vec<f64> = weights.iter().map(|&x| sanitize(x)).collect();
        let mut sum: f64 = w.iter().sum();
        if sum <= 0.0 {
            w.iter_mut().for_each(|x| *x = 1.0);
            sum = n as f64;
        }
        let pmf: Vec<f32> = w.iter().map(|&x| (x / sum) as f32).collect();
        // each index's probability times n: 1 is a full bucket
        let mut scaled: Vec<f64> = w.iter().map(|&x| x / sum * n as f64).collect();
        let mut prob = vec![1.0f32; n];
        let mut alias: Vec<u32> = (0..n as u32).collect();
        let (mut small, mut large): (Vec<u32>, Vec<u32>) =
            (0..n as u32).partition(|&i| scaled[i as usize] < 1.0);
        // Vose: fill each under-full bucket from an over-full index, which then has less left
        while let (Some(&s), Some(&l)) = (small.last(), large.last()) {
            small.pop();
            large.pop();
            prob[s as usize] = scaled[s as usize] as f32;
            alias[s as usize] = l;
            scaled[l as usize] = (scaled[l as usize] + scaled[s as usize]) - 1.0;
            if scaled[l as usize] < 1.0 {
                small.push(l);
            } else {
                large.push(l);
            }
        }
        // what is left is full up to rounding: prob stays 1 (and an index of weight 0 cannot
        // be left, since its bucket takes an alias while any other index has weight)
        for i in small.into_iter().chain(large) {
            prob[i as usize] = 1.0;
        }
        Some(AliasTable { prob, alias, pmf })
    }

    /// The number of indices (at least 1).
    pub fn len(&self) -> usize {
        self.pmf.len()
    }

    /// Always false: a table has at least one index.
    pub fn is_empty(&self) -> bool {
        self.pmf.is_empty()
    }

    /// An index drawn with probability [`AliasTable::pmf`] from uniform `u` in [0, 1) (clamped
    /// into it; NaN counts as 0); returns `(index, its probability)`.
    #[inline]
    pub fn sample(&self, u: f32) -> (usize, f32) {
        let u = if u >= 0.0 { u.min(ONE_MINUS_EPSILON) } else { 0.0 };
        let n = self.pmf.len();
        let scaled = u * n as f32;
        let bucket = (scaled as usize).min(n - 1);
        let rest = scaled - bucket as f32;
        let i = if rest < self.prob[bucket] { bucket } else { self.alias[bucket] as usize };
        (i, self.pmf[i])
    }

    /// The probability of index `i` (0 outside the table).
    #[inline]
    pub fn pmf(&self, i: usize) -> f32 {
        self.pmf.get(i).copied().unwrap_or(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampler::Rng;
    use crate::sampling::{chi_square, chi_square_limit};

    #[test]
    fn sampled_frequencies_match_the_weights_by_chi_square() {
        let weights = [1.0, 0.0, 3.0, 0.5, 2.0, 7.0, 0.0, 1.5, 0.01, 4.0];
        let table = AliasTable::new(&weights).unwrap();
        let total: f32 = weights.iter().sum();
        for (i, &w) in weights.iter().enumerate() {
            assert!((table.pmf(i) - w / total).abs() < 1e-7);
        }
        let n = 200_000;
        let mut counts = vec![0u64; weights.len()];
        let mut rng = Rng::new(11, 12, 13);
        for _ in 0..n {
            let (i, pmf) = table.sample(rng.next_f32());
            assert_eq!(pmf, table.pmf(i));
            counts[i] += 1;
        }
        assert_eq!(counts[1] + counts[6], 0, "an index of weight 0 is never drawn");
        let expected: Vec<f64> = weights.iter().map(|&w| n as f64 * (w / total) as f64).collect();
        let (chi2, k) = chi_square(&counts, &expected);
        assert!(chi2 < chi_square_limit(k - 1), "chi2 {chi2}");
    }

    #[test]
    fn each_index_has_the_probability_of_its_bucket_share_and_alias_shares() {
        // the probability of index i, summed exactly over the buckets: (prob of its own
        // bucket + the rest of each bucket aliased to it) / n
        let weights: Vec<f32> = (0..37).map(|i| ((i * 7919) % 13) as f32).collect();
        let t = AliasTable::new(&weights).unwrap();
        let n = weights.len() as f64;
        let mut p = vec![0.0f64; weights.len()];
        for b in 0..weights.len() {
            p[b] += t.prob[b] as f64 / n;
            p[t.alias[b] as usize] += (1.0 - t.prob[b] as f64) / n;
        }
        for (i, &pi) in p.iter().enumerate() {
            assert!((pi - t.pmf(i) as f64).abs() < 1e-6, "{i}: {pi} vs {}", t.pmf(i));
        }
    }

    #[test]
    fn all_zero_weights_are_uniform_and_no_weights_are_none() {
        let t = AliasTable::new(&[0.0, f32::NAN, -3.0]).unwrap();
        assert_eq!(
            (t.pmf(0), t.pmf(1), t.pmf(2), t.pmf(3)),
            (1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0, 0.0)
        );
        assert!(AliasTable::new(&[]).is_none());
        assert_eq!(t.sample(f32::NAN).0, 0);
        assert_eq!(t.sample(1.0).0, 2);
        assert_eq!(t.len(), 3);
    }
}

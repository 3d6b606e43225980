//! Piecewise-constant distributions in one and two dimensions, sampled by inverting their
//! cumulative distribution functions (Pharr, Jakob and Humphreys, "Physically Based Rendering",
//! 3rd ed., section 13.3.1 for one dimension and 13.6.7 for two).

use glam::Vec2;

use super::{sanitize, ONE_MINUS_EPSILON};

/// A piecewise-constant function on [0, 1): `n` equal steps, step `i` covering
/// `[i / n, (i + 1) / n)` with the weight `func[i]`, normalised into a density.
///
/// Invariants: at least one step; `cdf` has `n + 1` entries rising from exactly 0 to exactly 1;
/// every stored weight is finite and >= 0, and their sum `total` is positive (all-zero input is
/// stored as uniform weights of 1). `guide` has `g = ceil(n / GUIDE_STEPS)` entries: `guide[k]`
/// is the step that `u = k / g` falls in, where the search for any `u` in `[k / g, (k + 1) / g)`
/// starts (the "guide table" of Chen and Asau, "On generating random variates from an empirical
/// distribution", 1974): the steps between two entries hold a CDF rise of 1/g, so the expected
/// walk is `n / g` steps along one cache line, whatever the distribution's shape, where a binary
/// search costs log2(n) dependent reads.
#[derive(Clone, Debug, PartialEq)]
pub struct Distribution1D {
    func: Vec<f32>,
    cdf: Vec<f32>,
    guide: Vec<u32>,
    total: f32,
}

/// Steps per entry of a distribution's guide table: the expected walk of a search, and a
/// quarter of the CDF's memory.
const GUIDE_STEPS: usize = 4;

impl Distribution1D {
    /// The distribution of `weights` (a negative, NaN or infinite weight counts as 0; all zero
    /// gives the uniform distribution). `None` when `weights` is empty.
    pub fn new(weights: &[f32]) -> Option<Self> {
        if weights.is_empty() {
            return None;
        }
        let mut func: Vec<f32> = weights.iter().map(|&w| sanitize(w) as f32).collect();
        let mut sum: f64 = func.iter().map(|&w| w as f64).sum();
        if sum <= 0.0 {
            func.iter_mut().for_each(|w| *w = 1.0);
            sum = func.len() as f64;
        }
        let mut cdf = Vec::with_capacity(func.len() + 1);
        let mut running = 0.0f64;
        cdf.push(0.0);
        for &w in &func {
            running += w as f64;
            cdf.push((running / sum) as f32);
        }
        // exactly 1 at the end, whatever the rounding of the running sum
        if let Some(last) = cdf.last_mut() {
            *last = 1.0;
        }
        let n = func.len();
        let g = n.div_ceil(GUIDE_STEPS);
        let mut guide = Vec::with_capacity(g);
        let mut i = 0usize;
        for k in 0..g {
            // the last step whose CDF is at most k / g: a walk along the rising CDF
            let u = k as f32 / g as f32;
            while i + 1 < n && cdf[i + 1] <= u {
                i += 1;
            }
            guide.push(i as u32);
        }
        Some(Distribution1D { func, cdf, guide, total: sum as f32 })
    }

    /// The number of steps (at least 1).
    pub fn len(&self) -> usize {
        self.func.len()
    }

    /// Always false: a distribution has at least one step.
    pub fn is_empty(&self) -> bool {
        self.func.is_empty()
    }

    /// The sum of the stored weights.
    pub fn total(&self) -> f32 {
        self.total
    }

    /// The integral of the step function over [0, 1): the mean of the stored weights.
    pub fn integral(&self) -> f32 {
        self.total / self.func.len() as f32
    }

    /// The stored weight of step `i` (0 outside the steps).
    pub fn weight(&self, i: usize) -> f32 {
        self.func.get(i).copied().unwrap_or(0.0)
    }

    /// The step that uniform `u` falls in under the CDF: the last `i` with `cdf[i] <= u`, so a
    /// step of zero weight (no rise of the CDF) is never the answer while any weight is positive.
    #[inline]
    fn find(&self, u: f32) -> usize {
        let (n, g) = (self.func.len(), self.guide.len());
        // the guide's entry for u's bucket, then a walk to the answer: down while the CDF there
        // is above u (the bucket's rounding), up while the next step still starts at or below u
        let k = ((u * g as f32) as usize).min(g.saturating_sub(1));
        let mut i = self.guide.get(k).map_or(0, |&g| g as usize);
        while i > 0 && self.cdf[i] > u {
            i -= 1;
        }
        while i + 1 < n && self.cdf[i + 1] <= u {
            i += 1;
        }
        i
    }

    /// A point `x` in [0, 1) drawn with density `pdf(x)` from uniform `u` in [0, 1), by
    /// inverting the CDF (linear within a step); returns `(x, density at x, step index)`.
    /// The density is > 0.
    #[inline]
    pub fn sample_continuous(&self, u: f32) -> (f32, f32, usize) {
        let u = clamp_unit(u);
        let i = self.find(u);
        let (c0, c1) = (self.cdf[i], self.cdf[i + 1]);
        let du = if c1 > c0 { (u - c0) / (c1 - c0) } else { 0.0 };
        let x = ((i as f32 + du) / self.func.len() as f32).min(ONE_MINUS_EPSILON);
        (x, self.func[i] / self.integral(), i)
    }

    /// An index drawn with probability `pmf(i)` from uniform `u` in [0, 1); returns
    /// `(index, its probability)`.
    #[inline]
    pub fn sample_discrete(&self, u: f32) -> (usize, f32) {
        let i = self.find(clamp_unit(u));
        (i, self.func[i] / self.total)
    }

    /// The density [`Distribution1D::sample_continuous`] draws `x` with, for `x` in [0, 1]
    /// (clamped to the steps otherwise).
    #[inline]
    pub fn pdf(&self, x: f32) -> f32 {
        self.func[self.index_of(x)] / self.integral()
    }

    /// The probability [`Distribution1D::sample_discrete`] draws index `i` with (0 outside).
    #[inline]
    pub fn pmf(&self, i: usize) -> f32 {
        self.weight(i) / self.total
    }

    /// The step holding `x` in [0, 1] (NaN and values below 0 give step 0, values from 1 the last).
    #[inline]
    pub fn index_of(&self, x: f32) -> usize {
        // `as usize` saturates: NaN and negatives give 0
        ((x * self.func.len() as f32) as usize).min(self.func.len() - 1)
    }

    /// Bytes of heap this distribution holds.
    pub fn heap_bytes(&self) -> usize {
        (self.func.capacity() + self.cdf.capacity()) * std::mem::size_of::<f32>()
            + self.guide.capacity() * std::mem::size_of::<u32>()
    }
}

/// `u` clamped to [0, 1); NaN gives 0.
#[inline]
fn clamp_unit(u: f32) -> f32 {
    if u >= 0.0 {
        u.min(ONE_MINUS_EPSILON)
    } else {
        0.0
    }
}

/// A piecewise-constant function on [0, 1)^2 over an `nu x nv` grid of cells (`nu` columns
/// along u, `nv` rows along v), sampled as a marginal density over rows times a conditional
/// density within the chosen row.
///
/// Memory: two f32 per cell (the conditional weights and CDFs), plus two per row.
#[derive(Clone, Debug, PartialEq)]
pub struct Distribution2D {
    conditional: Vec<Distribution1D>,
    marginal: Distribution1D,
}

impl Distribution2D {
    /// The distribution of `weights`, row-major (`weights[v * nu + u]`, row `v` covering
    /// `[v / nv, (v + 1) / nv)`); weights count as in [`Distribution1D::new`]. `None` when the
    /// grid is empty or `weights.len() != nu * nv`.
    pub fn new(weights: &[f32], nu: usize, nv: usize) -> Option<Self> {
        if nu == 0 || nv == 0 || nu.checked_mul(nv) != Some(weights.len()) {
            return None;
        }
        let mut conditional = Vec::with_capacity(nv);
        let mut row_weights = Vec::with_capacity(nv);
        for row in weights.chunks_exact(nu) {
            let d = Distribution1D::new(row)?;
            // a row of all-zero weights is stored uniform, but its marginal weight stays 0
            let raw: f64 = row.iter().map(|&w| sanitize(w)).sum();
            row_weights.push(if raw > 0.0 { d.integral() } else { 0.0 });
            conditional.push(d);
        }
        let marginal = Distribution1D::new(&row_weights)?;
        Some(Distribution2D { conditional, marginal })
    }

    /// Columns (cells along u).
    pub fn nu(&self) -> usize {
        self.conditional[0].len()
    }

    /// Rows (cells along v).
    pub fn nv(&self) -> usize {
        self.conditional.len()
    }

    /// A point in [0, 1)^2 drawn with density [`Distribution2D::pdf`] from two uniform numbers
    /// (`u.y` picks the row, `u.x` the column); returns `(point, density, [column, row])`. The
    /// density, with respect to area in [0, 1)^2, is > 0.
    #[inline]
    pub fn sample_continuous(&self, u: Vec2) -> (Vec2, f32, [usize; 2]) {
        let (v, pdf_v, row) = self.marginal.sample_continuous(u.y);
        let (x, pdf_u, col) = self.conditional[row].sample_continuous(u.x);
        (Vec2::new(x, v), pdf_v * pdf_u, [col, row])
    }

    /// The density [`Distribution2D::sample_continuous`] draws `p` with (area measure on the
    /// unit square), for `p` in [0, 1]^2.
    #[inline]
    pub fn pdf(&self, p: Vec2) -> f32 {
        let row = self.marginal.index_of(p.y);
        self.cell_pdf([self.conditional[row].index_of(p.x), row])
    }

    /// The density of cell `[column, row]`: [`Distribution2D::pdf`] anywhere inside it (0
    /// outside the grid).
    #[inline]
    pub fn cell_pdf(&self, cell: [usize; 2]) -> f32 {
        match self.conditional.get(cell[1]) {
            // the same operations as `sample_continuous`, so both give the same bits
            Some(d) if cell[0] < d.len() => {
                (self.marginal.weight(cell[1]) / self.marginal.integral())
                    * (d.weight(cell[0]) / d.integral())
            }
            _ => 0.0,
        }
    }

    /// Bytes of heap this distribution holds.
    pub fn heap_bytes(&self) -> usize {
        self.conditional.capacity() * std::mem::size_of::<Distribution1D>()
            + self.conditional.iter().map(Distribution1D::heap_bytes).sum::<usize>()
            + self.marginal.heap_bytes()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampler::Rng;
    use crate::sampling::{chi_square, chi_square_limit};

    const WEIGHTS: [f32; 8] = [0.5, 0.0, 2.0, 1.0, 0.0, 4.0, 0.25, 3.0];

    /// The answer of `find` by binary search over the whole CDF.
    fn find_by_search(d: &Distribution1D, u: f32) -> usize {
        d.cdf.partition_point(|&c| c <= u).saturating_sub(1).min(d.func.len() - 1)
    }

    #[test]
    fn the_guided_search_finds_what_a_binary_search_finds() {
        // shapes that crowd the CDF's rise into few steps or spread it over many, runs of zero
        // weight, one step; u at the steps' CDF values, beside them, and at random
        let mut shapes: Vec<Vec<f32>> = vec![WEIGHTS.to_vec(), vec![1.0], vec![0.0, 0.0, 5.0]];
        let mut rng = Rng::new(11, 0, 0);
        for n in [2usize, 3, 17, 256, 1000] {
            shapes.push((0..n).map(|_| rng.next_f32()).collect());
            // a "sun": nearly all weight in one step, the rest tiny or zero
            shapes.push(
                (0..n)
                    .map(|i| {
                        if i == n / 3 {
                            1e6
                        } else if i % 2 == 0 {
                            1e-3
                        } else {
                            0.0
                        }
                    })
                    .collect(),
            );
            shapes.push((0..n).map(|i| (i % 7) as f32).collect());
        }
        for w in &shapes {
            let d = Distribution1D::new(w).unwrap();
            let mut us: Vec<f32> =
                d.cdf.iter().flat_map(|&c| [c, c.next_down(), c.next_up()]).collect();
            us.extend((0..2000).map(|_| rng.next_f32()));
            us.extend([0.0, ONE_MINUS_EPSILON]);
            for u in us.into_iter().map(clamp_unit) {
                assert_eq!(d.find(u), find_by_search(&d, u), "u = {u} in {} steps", w.len());
            }
        }
    }

    #[test]
    fn continuous_samples_follow_the_steps_by_chi_square() {
        let d = Distribution1D::new(&WEIGHTS).unwrap();
        // four bins per step, so that the inversion within a step is checked too
        let bins = 4 * WEIGHTS.len();
        let n = 200_000;
        let mut counts = vec![0u64; bins];
        let mut rng = Rng::new(1, 2, 3);
        for _ in 0..n {
            let (x, pdf, i) = d.sample_continuous(rng.next_f32());
            assert!((0.0..1.0).contains(&x));
            assert_eq!(i, d.index_of(x));
            assert_eq!(pdf, d.pdf(x));
            assert!(pdf > 0.0);
            counts[(x * bins as f32) as usize] += 1;
        }
        let total: f32 = WEIGHTS.iter().sum();
        let expected: Vec<f64> =
            (0..bins).map(|b| n as f64 * WEIGHTS[b / 4] as f64 / total as f64 / 4.0).collect();
        let (chi2, k) = chi_square(&counts, &expected);
        assert!(chi2 < chi_square_limit(k - 1), "chi2 {chi2} over {k} bins");
        assert_eq!(counts[4..8].iter().sum::<u64>(), 0, "a step of weight 0 is never drawn");
    }

    #[test]
    fn discrete_samples_follow_the_weights_by_chi_square() {
        let d = Distribution1D::new(&WEIGHTS).unwrap();
        let n = 100_000;
        let mut counts = vec![0u64; WEIGHTS.len()];
        let mut rng = Rng::new(4, 5, 6);
        for _ in 0..n {
            let (i, pmf) = d.sample_discrete(rng.next_f32());
            assert_eq!(pmf, d.pmf(i));
            counts[i] += 1;
        }
        let expected: Vec<f64> = (0..WEIGHTS.len()).map(|i| n as f64 * d.pmf(i) as f64).collect();
        let (chi2, k) = chi_square(&counts, &expected);
        assert!(chi2 < chi_square_limit(k - 1), "chi2 {chi2}");
        assert!((d.pmf(5) - 4.0 / 10.75).abs() < 1e-6);
        assert_eq!(d.pmf(99), 0.0);
    }

    #[test]
    fn the_density_integrates_to_one_and_the_cdf_inverts_monotonically() {
        let d = Distribution1D::new(&WEIGHTS).unwrap();
        let m = 10_000;
        let integral: f64 = (0..m).map(|i| d.pdf((i as f32 + 0.5) / m as f32) as f64).sum();
        assert!((integral / m as f64 - 1.0).abs() < 1e-5, "{integral}");
        assert!((d.integral() - 10.75 / 8.0).abs() < 1e-6);
        let mut last = 0.0;
        for i in 0..=1000 {
            let (x, _, _) = d.sample_continuous(i as f32 / 1000.0);
            assert!(x >= last, "x({i}) = {x} < {last}");
            last = x;
        }
        assert!(last < 1.0, "u = 1 is clamped below 1");
        // NaN and out-of-range uniforms are clamped, never a panic
        assert_eq!(d.sample_continuous(f32::NAN).0, 0.0);
        assert!(d.sample_continuous(7.0).0 < 1.0);
        assert_eq!(d.pdf(f32::NAN), d.pdf(0.0));
    }

    #[test]
    fn invalid_or_all_zero_weights_give_the_uniform_distribution() {
        let d = Distribution1D::new(&[0.0, -1.0, f32::NAN, f32::INFINITY]).unwrap();
        for i in 0..4 {
            assert_eq!(d.pmf(i), 0.25);
        }
        assert_eq!(d.pdf(0.3), 1.0);
        let d = Distribution1D::new(&[-2.0, 3.0, f32::NAN]).unwrap();
        assert_eq!((d.pmf(0), d.pmf(1), d.pmf(2)), (0.0, 1.0, 0.0));
        assert!(Distribution1D::new(&[]).is_none());
    }

    #[test]
    fn two_d_samples_follow_the_cell_weights_by_chi_square() {
        let (nu, nv) = (6, 4);
        #[rustfmt::skip]
        let w = [
            1.0, 2.0, 0.0, 0.5, 3.0, 1.0,
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, // a black row is never drawn
            4.0, 0.1, 0.1, 0.0, 8.0, 2.0,
            0.3, 0.3, 0.3, 0.3, 0.3, 0.3,
        ];
        let d = Distribution2D::new(&w, nu, nv).unwrap();
        assert_eq!((d.nu(), d.nv()), (nu, nv));
        let n = 200_000;
        let mut counts = vec![0u64; nu * nv];
        let mut rng = Rng::new(7, 8, 9);
        for _ in 0..n {
            let (p, pdf, [c, r]) = d.sample_continuous(rng.next_vec2());
            assert!((0.0..1.0).contains(&p.x) && (0.0..1.0).contains(&p.y));
            assert_eq!(((p.x * nu as f32) as usize, (p.y * nv as f32) as usize), (c, r));
            assert_eq!(pdf, d.pdf(p));
            assert_eq!(pdf, d.cell_pdf([c, r]));
            counts[r * nu + c] += 1;
        }
        let total: f32 = w.iter().sum();
        let expected: Vec<f64> = w.iter().map(|&x| n as f64 * (x / total) as f64).collect();
        let (chi2, k) = chi_square(&counts, &expected);
        assert!(chi2 < chi_square_limit(k - 1), "chi2 {chi2}");
        let cells: f32 = (0..nv)
            .flat_map(|r| (0..nu).map(move |c| [c, r]))
            .map(|cell| d.cell_pdf(cell) / (nu * nv) as f32)
            .sum();
        assert!((cells - 1.0).abs() < 1e-5, "the density integrates to {cells}");
        assert_eq!(d.pdf(Vec2::new(0.5, 0.3)), 0.0, "the black row has density 0");
        assert_eq!(d.cell_pdf([6, 0]), 0.0);
    }

    #[test]
    fn a_bad_grid_gives_none() {
        assert!(Distribution2D::new(&[1.0; 6], 4, 2).is_none());
        assert!(Distribution2D::new(&[], 0, 0).is_none());
        assert!(Distribution2D::new(&[1.0; 4], 2, 2).is_some());
    }

    #[test]
    fn a_4k_by_2k_distribution_takes_less_than_the_rgb_image() {
        // weights and CDF, 8 bytes a texel, and the guide, 1: 0.75 of the image's 12
        let (nu, nv) = (4096, 2048);
        let w: Vec<f32> = (0..nu * nv).map(|i| (i % 7) as f32).collect();
        let d = Distribution2D::new(&w, nu, nv).unwrap();
        let image_bytes = nu * nv * std::mem::size_of::<crate::math::Rgb>();
        let ratio = d.heap_bytes() as f64 / image_bytes as f64;
        assert!(ratio < 0.8, "{ratio}");
    }
}

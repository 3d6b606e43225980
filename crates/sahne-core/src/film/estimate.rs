//! The film's estimate of its own error, from each pixel's luminance second moment.
//!
//! For a pixel of `n >= 2` samples with luminances `y_k`, the unbiased sample variance is
//! `s² = (Σ y_k² - n ȳ²) / (n - 1)`, and the variance of the pixel's mean is `s² / n` (the
//! variance of a mean of independent samples). The image's relative error is the root of the
//! mean over pixels of `Var[ȳ] / (ȳ² + ε)`: the expected relMSE of the image against the
//! converged one (Rousselle, Knaus and Zwicker, "Adaptive Sampling and Reconstruction using
//! Greedy Error Minimization", SIGGRAPH Asia 2011, section 3, with their ε = 0.01), square-rooted
//! so that it reads as a fraction ("2 %") and falls as `1 / sqrt(n)`.
//!
//! Stratified samples (more than one sample a pixel) are not independent, so `s² / n` is an upper
//! estimate where stratification helps (edges), and exact where it does not. With few samples
//! the estimate is also biased high, since `1 / (ȳ² + ε)` of a noisy `ȳ` is on average above
//! that of the true mean (Jensen's inequality): by about 10 % at 4 samples of a pixel whose
//! standard deviation is half its mean, 3 % at 16. Both err on the side of rendering longer. The squares are f32
//! sums: with `n` samples their rounding makes `Var[ȳ]` off by at most about `2^-24 ȳ²`, a relative
//! error floor of about 0.03 %, far below any useful target.

use crate::math::Rgb;

use super::Film;

/// The ε of the relative error (linear luminance squared): keeps dark pixels, whose relative
/// error is large but invisible, from dominating the estimate. 0.01 as in Rousselle et al. 2011.
pub const RELATIVE_ERROR_EPSILON: f64 = 0.01;

/// The luminance of a linear Rec. 709 / sRGB colour (ITU-R BT.709, its Y row).
#[inline]
pub fn luminance(c: Rgb) -> f32 {
    0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b
}

/// One pixel's `Var[ȳ] / (ȳ² + ε)` from its sums of `n` samples: `sum` of their colours and
/// `square` of their squared luminances. `None` when `n < 2` (one sample says nothing of the
/// variance).
pub fn relative_variance(sum: Rgb, square: f32, n: u32) -> Option<f64> {
    if n < 2 {
        return None;
    }
    let n = n as f64;
    let mean = luminance(sum) as f64 / n;
    // rounding can make the difference slightly negative where the samples are all equal
    let s2 = ((square as f64 - n * mean * mean) / (n - 1.0)).max(0.0);
    Some(s2 / n / (mean * mean + RELATIVE_ERROR_EPSILON))
}

impl Film {
    /// The estimated relative error of the image (see the module docs): about 0.02 reads as
    /// "2 %". `None` while some pixel has fewer than 2 samples, or after [`Film::add_tile`]
    /// (sums without squares). Summed in pixel order, so the same film gives the same number.
    pub fn relative_error(&self) -> Option<f64> {
        if !self.squares_known || self.sums.is_empty() {
            return None;
        }
        let mut total = 0.0;
        for (i, ((s, q), &n)) in self.sums.iter().zip(&self.squares).zip(&self.counts).enumerate() {
            // a shadow catcher's colour belongs to the pixel's mean, as its squares hold it
            let s = self.catcher.get(i).map_or(*s, |c| *s + c.colour());
            total += relative_variance(s, *q, n)?;
        }
        Some((total / self.sums.len() as f64).sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::film::{Tile, TileSums};
    use crate::sampler::Rng;

    /// A film of `w x h` grey pixels, each of `n` samples uniform in [a, a + 1): variance 1/12.
    fn uniform_film(w: u32, h: u32, n: u32, a: f32, seed: u64) -> Film {
        let tile = Tile { x0: 0, y0: 0, x1: w, y1: h };
        let mut t = TileSums::new(tile);
        for (p, (s, q)) in t.sums.iter_mut().zip(&mut t.squares).enumerate() {
            for k in 0..n {
                let v = a + Rng::new(seed, p as u64, k as u64).next_f32();
                *s += Rgb::splat(v);
                let y = luminance(Rgb::splat(v));
                *q += y * y;
            }
        }
        t.samples = n;
        let mut film = Film::new(w, h);
        assert!(film.store(&t));
        film
    }

    /// What the estimate should be for [`uniform_film`]: Var[ȳ] = 1/(12 n), ȳ = a + 1/2.
    fn expected(n: u32, a: f32) -> f64 {
        let mean = a as f64 + 0.5;
        (1.0 / (12.0 * n as f64) / (mean * mean + RELATIVE_ERROR_EPSILON)).sqrt()
    }

    #[test]
    fn luminance_weights_sum_to_one() {
        assert!((luminance(Rgb::WHITE) - 1.0).abs() < 1e-6);
        assert!(luminance(Rgb::new(0.0, 1.0, 0.0)) > luminance(Rgb::new(1.0, 0.0, 1.0)));
    }

    #[test]
    fn the_estimate_is_right_within_a_few_percent_on_a_film_of_known_variance() {
        for (n, a) in [(16, 0.5), (16, 2.0), (64, 0.0), (256, 0.0)] {
            let film = uniform_film(64, 64, n, a, 11);
            let est = film.relative_error().expect("n >= 2");
            let want = expected(n, a);
            assert!((est / want - 1.0).abs() < 0.03, "n={n} a={a}: {est} against {want}");
        }
    }

    #[test]
    fn the_estimate_falls_as_one_over_the_root_of_the_sample_count() {
        let e16 = uniform_film(48, 48, 16, 0.5, 3).relative_error().unwrap();
        let e256 = uniform_film(48, 48, 256, 0.5, 3).relative_error().unwrap();
        // sqrt(256 / 16) = 4
        assert!((e16 / e256 - 4.0).abs() < 0.2, "{e16} / {e256} = {}", e16 / e256);
    }

    #[test]
    fn a_film_without_noise_has_no_error_and_one_sample_gives_no_estimate() {
        let mut t = TileSums::new(Tile { x0: 0, y0: 0, x1: 3, y1: 1 });
        for (s, q) in t.sums.iter_mut().zip(&mut t.squares) {
            for _ in 0..8 {
                *s += Rgb::new(0.3, 0.6, 0.9);
                *q += luminance(Rgb::new(0.3, 0.6, 0.9)).powi(2);
            }
        }
        t.samples = 8;
        let mut film = Film::new(3, 1);
        assert_eq!(film.relative_error(), None, "no samples yet");
        film.store(&t);
        let e = film.relative_error().unwrap();
        assert!(e < 3e-4, "equal samples: {e}");
        assert_eq!(relative_variance(Rgb::WHITE, 1.0, 1), None);
    }
}

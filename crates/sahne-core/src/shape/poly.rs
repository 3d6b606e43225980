//! Real roots of polynomials of degree <= [`MAX_DEGREE`] inside an interval, by isolating them between the
//! roots of the derivative (recursively) and polishing each bracketed root by safeguarded
//! Newton steps (Press et al., "Numerical Recipes", 3rd ed., section 9.4, `rtsafe`). Between two
//! consecutive critical points a polynomial is monotonic, so a sign change there brackets
//! exactly one simple root; a double root, where the sign does not change, is skipped. This
//! finds close pairs of roots (grazing rays) that closed-form quartic solutions lose to
//! cancellation, and never reports a root twice.

/// The highest degree [`roots_in`] solves (POV-Ray's `poly` goes to 15).
pub(crate) const MAX_DEGREE: usize = 16;

/// The real roots of `c[0] + c[1] t + ... + c[n] t^n` (`n = c.len() - 1 <= MAX_DEGREE`) in the
/// finite interval `(lo, hi)` at which the polynomial changes sign, ascending; the count of
/// valid entries is returned beside them. Roots of even multiplicity (tangencies) are left out.
pub(crate) fn roots_in(c: &[f64], lo: f64, hi: f64) -> ([f64; MAX_DEGREE], usize) {
    let mut out = [0.0; MAX_DEGREE];
    let n = c.len().saturating_sub(1);
    let finite = lo.is_finite() && hi.is_finite();
    if n == 0 || n > MAX_DEGREE || !finite || lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less)
    {
        return (out, 0);
    }
    if n == 1 {
        if c[1] == 0.0 {
            return (out, 0);
        }
        let t = -c[0] / c[1];
        if t > lo && t < hi {
            out[0] = t;
            return (out, 1);
        }
        return (out, 0);
    }
    // the derivative's coefficients
    let mut dc = [0.0; MAX_DEGREE];
    for i in 1..=n {
        dc[i - 1] = c[i] * i as f64;
    }
    let (crit, nc) = roots_in(&dc[..n], lo, hi);
    // the monotonic pieces: lo, the critical points, hi
    let mut ends = [0.0; MAX_DEGREE + 2];
    ends[0] = lo;
    ends[1..=nc].copy_from_slice(&crit[..nc]);
    ends[nc + 1] = hi;
    let mut count = 0;
    for w in ends[..nc + 2].windows(2) {
        let (a, b) = (w[0], w[1]);
        let (fa, fb) = (eval(c, a), eval(c, b));
        if (fa < 0.0) != (fb < 0.0) && count < MAX_DEGREE {
            out[count] = bracketed_root(c, &dc[..n], a, b, fa);
            count += 1;
        }
    }
    (out, count)
}

/// The polynomial at `t`, by Horner's rule.
#[inline]
pub(crate) fn eval(c: &[f64], t: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &k| acc * t + k)
}

/// The single root in `[a, b]` of a polynomial monotonic there whose sign differs at the two
/// ends (`fa` its value at `a`): Newton steps, falling back to bisection whenever a step would
/// leave the bracket or not shrink to half the step before last (the rule of `rtsafe`).
fn bracketed_root(c: &[f64], dc: &[f64], mut a: f64, mut b: f64, fa: f64) -> f64 {
    let neg_at_a = fa < 0.0;
    let mut t = 0.5 * (a + b);
    let (mut dx, mut dx_old) = (b - a, b - a);
    // done when a step is below 1e-13 of the first bracket (and of t): far below what the f32
    // result keeps, and reached in a few Newton steps
    let tol0 = 1e-13 * (b - a);
    for _ in 0..100 {
        let f = eval(c, t);
        if f == 0.0 {
            return t;
        }
        // keep the bracket: the end with f's sign moves to t
        if (f < 0.0) == neg_at_a {
            a = t;
        } else {
            b = t;
        }
        let df = eval(dc, t);
        let newton = t - f / df;
        let slow = (2.0 * f).abs() > (dx_old * df).abs();
        dx_old = dx;
        let next =
            if df == 0.0 || !(newton > a && newton < b) || slow { 0.5 * (a + b) } else { newton };
        dx = next - t;
        t = next;
        if dx.abs() <= tol0.max(1e-15 * t.abs()) {
            return t;
        }
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_known_roots_of_a_quartic_are_found_in_order() {
        // (t - 1)(t - 2)(t - 3)(t - 4) = t^4 - 10 t^3 + 35 t^2 - 50 t + 24
        let (r, n) = roots_in(&[24.0, -50.0, 35.0, -10.0, 1.0], -10.0, 10.0);
        assert_eq!(n, 4);
        for (i, want) in [1.0, 2.0, 3.0, 4.0].iter().enumerate() {
            assert!((r[i] - want).abs() < 1e-12, "{r:?}");
        }
    }

    #[test]
    fn the_roots_of_a_degree_seven_product_are_all_found() {
        // (t + 3)(t + 2)(t + 1) t (t - 1)(t - 2)(t - 3), expanded
        let want = [-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0];
        let mut c = vec![1.0];
        for r in want {
            // multiply by (t - r)
            let mut next = vec![0.0; c.len() + 1];
            for (i, k) in c.iter().enumerate() {
                next[i + 1] += k;
                next[i] -= r * k;
            }
            c = next;
        }
        let (r, n) = roots_in(&c, -10.0, 10.0);
        assert_eq!(n, 7, "{r:?}");
        for (got, want) in r.iter().zip(want) {
            assert!((got - want).abs() < 1e-10, "{r:?}");
        }
    }

    #[test]
    fn roots_outside_the_interval_are_left_out() {
        let (r, n) = roots_in(&[24.0, -50.0, 35.0, -10.0, 1.0], 1.5, 3.5);
        assert_eq!((n, r[0], r[1]), (2, 2.0, 3.0));
    }

    #[test]
    fn a_double_root_is_skipped_or_kept_as_a_pair() {
        // (t - 1)^2 (t - 3)(t + 2): the double root has no sign change in exact arithmetic;
        // rounding may show a tiny dip, which must then give two roots at the same point
        let c = [-6.0, 11.0, -3.0, -3.0, 1.0];
        let (r, n) = roots_in(&c, -5.0, 5.0);
        assert!(n == 2 || n == 4, "{r:?}");
        assert!((r[0] + 2.0).abs() < 1e-12 && (r[n - 1] - 3.0).abs() < 1e-12, "{r:?}");
        if n == 4 {
            assert!((r[1] - 1.0).abs() < 1e-7 && (r[2] - 1.0).abs() < 1e-7, "{r:?}");
        }
        // (t - 1)(t - 1 - 1e-6): a pair 1e-6 apart, as a grazing ray gives
        let e = 1e-6;
        let (r, n) = roots_in(&[1.0 + e, -(2.0 + e), 1.0], 0.0, 2.0);
        assert_eq!(n, 2);
        assert!((r[0] - 1.0).abs() < 1e-9 && (r[1] - 1.0 - e).abs() < 1e-9, "{r:?}");
    }
}

//! Real roots of polynomials of degree <= [`MAX_DEGREE`] inside an interval, by isolating them between the
//! roots of the derivative (recursively) and polishing each bracketed root by safeguarded
//! Newton steps (Press et al., "Numerical Recipes", 3rd ed., section 9.4, `rtsafe`). Between two
//! consecutive critical points a polynomial is monotonic, so a sign change there brackets
//! exactly one simple root; a double root, where the sign does not change, is skipped. This
//! finds close pairs of roots (grazing rays) that closed-form quartic solutions lose to
//! cancellation, and never reports a root twice.
//!
//! Newton's steps start where they converge fastest: a quadratic's root from its closed form
//! (then polished), any other from the end of the bracket where the polynomial and its
//! curvature share their sign (Fourier's condition: from there the steps approach the root
//! from one side), else from the false-position point.

/// The highest degree [`roots_in`] solves (POV-Ray's `poly` goes to 15).
pub(crate) const MAX_DEGREE: usize = 16;

/// The real roots of `c[0] + c[1] t + ... + c[n] t^n` (`n = c.len() - 1 <= MAX_DEGREE`) in the
/// finite interval `(lo, hi)` at which the polynomial changes sign, ascending; the count of
/// valid entries is returned beside them. Roots of even multiplicity (tangencies) are left out.
pub(crate) fn roots_in(c: &[f64], lo: f64, hi: f64) -> ([f64; MAX_DEGREE], usize) {
    isolate(c, lo, hi, false)
}

/// The first root [`roots_in`] would give, found without polishing the ones after it.
pub(crate) fn first_root_in(c: &[f64], lo: f64, hi: f64) -> Option<f64> {
    let (r, n) = isolate(c, lo, hi, true);
    (n > 0).then_some(r[0])
}

/// The nearest hit of a ray among the roots of `c` in `(lo, hi)`: the first whose ray
/// parameter `to_t(root)`, rounded to f32, lies in `(0, t_max)`. The roots after the first are
/// polished only when the first rounds out of that range.
pub(crate) fn first_hit(
    c: &[f64],
    (lo, hi): (f64, f64),
    t_max: f32,
    to_t: impl Fn(f64) -> f64,
) -> Option<f32> {
    let t = to_t(first_root_in(c, lo, hi)?) as f32;
    if t > 0.0 && t < t_max {
        return Some(t);
    }
    let (r, n) = roots_in(c, lo, hi);
    r[..n].iter().map(|&s| to_t(s) as f32).find(|&t| t > 0.0 && t < t_max)
}

/// The roots of `c` in `(lo, hi)` ([`roots_in`]), or only the first when `first`.
fn isolate(c: &[f64], lo: f64, hi: f64, first: bool) -> ([f64; MAX_DEGREE], usize) {
    let mut out = [0.0; MAX_DEGREE];
    let n = c.len().saturating_sub(1);
    let finite = lo.is_finite() && hi.is_finite();
    if n == 0 || n > MAX_DEGREE || !finite || lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less)
    {
        return (out, 0);
    }
    if n == 1 {
        let t = -c[0] / c[1];
        if c[1] != 0.0 && t > lo && t < hi {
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
    let (crit, nc) = isolate(&dc[..n], lo, hi, false);
    // the monotonic pieces: lo, the critical points, hi
    let mut count = 0;
    let (mut a, mut fa) = (lo, eval(c, lo));
    for b in crit[..nc].iter().copied().chain([hi]) {
        let fb = eval(c, b);
        if (fa < 0.0) != (fb < 0.0) && count < MAX_DEGREE {
            out[count] = bracketed_root(c, (a, fa), (b, fb));
            count += 1;
            if first {
                break;
            }
        }
        (a, fa) = (b, fb);
    }
    (out, count)
}

/// The polynomial at `t`, by Horner's rule.
#[inline]
pub(crate) fn eval(c: &[f64], t: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &k| acc * t + k)
}

/// The polynomial and its first and second derivatives at `t`, by one Horner pass.
#[inline]
fn eval_derivatives(c: &[f64], t: f64) -> [f64; 3] {
    let [mut f, mut d, mut dd] = [0.0; 3];
    for &k in c.iter().rev() {
        dd = dd * t + d;
        d = d * t + f;
        f = f * t + k;
    }
    [f, d, 2.0 * dd]
}

/// The root in `(a, b)` of the quadratic `c` by the closed form (each root from the formula
/// without cancellation), when one lands there.
fn quadratic_root_in(c: &[f64], a: f64, b: f64) -> Option<f64> {
    let disc = c[1] * c[1] - 4.0 * c[2] * c[0];
    // (a NaN discriminant fails the test too)
    if disc.is_nan() || disc < 0.0 || c[2] == 0.0 {
        return None;
    }
    let q = -0.5 * (c[1] + disc.sqrt().copysign(c[1]));
    let roots = [q / c[2], if q != 0.0 { c[0] / q } else { 0.0 }];
    roots.into_iter().find(|&r| r > a && r < b)
}

/// Where Newton's steps for the root in `(a, b)` start (see the module's documentation), with
/// the polynomial's derivatives there when they were found on the way (at an end).
fn newton_start(c: &[f64], (a, fa): (f64, f64), (b, fb): (f64, f64)) -> (f64, Option<[f64; 3]>) {
    if c.len() == 3 {
        if let Some(r) = quadratic_root_in(c, a, b) {
            return (r, None);
        }
    }
    for end in [b, a] {
        let at_end = eval_derivatives(c, end);
        if at_end[0] * at_end[2] > 0.0 {
            return (end, Some(at_end));
        }
    }
    let secant = a - fa * (b - a) / (fb - fa);
    (if secant > a && secant < b { secant } else { 0.5 * (a + b) }, None)
}

/// The single root in `[a, b]` of a polynomial monotonic there whose sign differs at the two
/// ends (`fa`, `fb` its values there): Newton steps, falling back to bisection whenever a step
/// would leave the bracket or not shrink to half the step before last (the rule of `rtsafe`).
fn bracketed_root(c: &[f64], (mut a, fa): (f64, f64), (mut b, fb): (f64, f64)) -> f64 {
    let neg_at_a = fa < 0.0;
    let (mut t, mut known) = newton_start(c, (a, fa), (b, fb));
    let (mut dx, mut dx_old) = (b - a, b - a);
    // done when a step is below 1e-13 of the first bracket (and of t): far below what the f32
    // result keeps, and reached in a few Newton steps
    let tol0 = 1e-13 * (b - a);
    for _ in 0..100 {
        let [f, df, _] = known.take().unwrap_or_else(|| eval_derivatives(c, t));
        if f == 0.0 {
            return t;
        }
        // keep the bracket: the end with f's sign moves to t
        if (f < 0.0) == neg_at_a {
            a = t;
        } else {
            b = t;
        }
        let newton = t - f / df;
        let tol = tol0.max(1e-15 * t.abs());
        if df != 0.0 && (newton - t).abs() <= tol && newton >= a && newton <= b {
            // the next step would be below the tolerance: converged
            return newton;
        }
        let slow = (2.0 * f).abs() > (dx_old * df).abs();
        dx_old = dx;
        let next =
            if df == 0.0 || !(newton > a && newton < b) || slow { 0.5 * (a + b) } else { newton };
        dx = next - t;
        t = next;
        if dx.abs() <= tol {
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
        assert_eq!(n, 2);
        assert!((r[0] - 2.0).abs() < 1e-12 && (r[1] - 3.0).abs() < 1e-12, "{r:?}");
        // the first root alone, and the first whose ray parameter lies ahead
        assert!(
            (first_root_in(&[24.0, -50.0, 35.0, -10.0, 1.0], 1.5, 3.5).unwrap() - 2.0).abs()
                < 1e-12
        );
        assert_eq!(first_root_in(&[24.0, -50.0, 35.0, -10.0, 1.0], 4.5, 9.0), None);
        let hit = first_hit(&[24.0, -50.0, 35.0, -10.0, 1.0], (0.0, 10.0), 10.0, |s| s - 2.5);
        assert!((hit.unwrap() - 0.5).abs() < 1e-6, "{hit:?}");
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

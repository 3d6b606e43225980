//! POV-Ray's polynomial surfaces (`quadric`, `cubic`, `quartic`, `poly`): the zero set of a
//! polynomial in x, y and z, intersected by substituting the ray (a univariate polynomial of
//! the same degree along it) and isolating its roots (`poly::roots_in`).

use glam::{DVec3, Vec3};

use super::implicit::{gradient_interaction, Line};
use super::poly::{eval, first_hit, roots_in, MAX_DEGREE};
use super::LineRoots;
use crate::geometry::{Ray, SurfaceInteraction};

/// The highest order of a [`PolySurface`] (POV-Ray's `poly` goes to 15).
pub const MAX_POLY_ORDER: u32 = 15;

/// How far along a line (object units from the point nearest the origin) roots are looked
/// for: a root farther than this is no part of any picture in f32.
const REACH: f64 = 1e9;

/// The surface `f(x, y, z) = 0` of a polynomial of order 2 to [`MAX_POLY_ORDER`], in object
/// space; the solid is where `f < 0` (POV-Ray's inside). Most such surfaces are unbounded:
/// their bounds are `None` (`Shape::bounds`), and scenes limit them by constructive solid
/// geometry.
///
/// The coefficients are in POV-Ray's documented order (the `poly` object of POV-Ray 3.7's
/// reference, section "Poly, Cubic and Quartic"): the monomials `x^i y^j z^k` with `i + j + k
/// <= order`, by descending `i`, then descending `j`, then descending `k`; for order 4 that is
/// `x^4, x^3 y, x^3 z, x^3, x^2 y^2, x^2 y z, x^2 y, x^2 z^2, ..., z, 1`. [`poly_len`] of
/// them.
#[derive(Clone, Debug, PartialEq)]
pub struct PolySurface {
    order: u32,
    coefficients: Vec<f64>,
    /// The non-zero terms: the exponents of x, y and z and the coefficient.
    terms: Vec<([u8; 3], f64)>,
}

/// The number of coefficients of a polynomial of `order` in three variables:
/// `(order + 1)(order + 2)(order + 3) / 6`.
pub fn poly_len(order: u32) -> usize {
    let n = order as usize;
    (n + 1) * (n + 2) * (n + 3) / 6
}

/// The exponents `[i, j, k]` of the monomials of `order`, in POV-Ray's order (see
/// [`PolySurface`]).
pub fn poly_exponents(order: u32) -> Vec<[u8; 3]> {
    let n = order.min(MAX_POLY_ORDER) as u8;
    let mut out = Vec::with_capacity(poly_len(order));
    for i in (0..=n).rev() {
        for j in (0..=n - i).rev() {
            for k in (0..=n - i - j).rev() {
                out.push([i, j, k]);
            }
        }
    }
    out
}

/// The coefficients of `(a + b s)^m` for `m` in `0..N` (`N` at most [`MAX_DEGREE`]), each as
/// `[c_0, c_1, ...]`.
fn binomial_powers<const N: usize>(a: f64, b: f64) -> [[f64; N]; N] {
    let mut out = [[0.0; N]; N];
    out[0][0] = 1.0;
    for m in 1..N {
        let (prev, rest) = out.split_at_mut(m);
        let (prev, cur) = (&prev[m - 1], &mut rest[0]);
        for k in 0..m {
            cur[k] += prev[k] * a;
            cur[k + 1] += prev[k] * b;
        }
    }
    out
}

impl PolySurface {
    /// The surface of `order` (2 to [`MAX_POLY_ORDER`]) with `coefficients` in POV-Ray's order;
    /// `None` when their count is not [`poly_len`]`(order)`, one is not finite, or all are 0.
    pub fn new(order: u32, coefficients: &[f64]) -> Option<Self> {
        if !(1..=MAX_POLY_ORDER).contains(&order) || coefficients.len() != poly_len(order) {
            return None;
        }
        if coefficients.iter().any(|c| !c.is_finite()) {
            return None;
        }
        let terms: Vec<([u8; 3], f64)> = poly_exponents(order)
            .into_iter()
            .zip(coefficients.iter().copied())
            .filter(|&(_, c)| c != 0.0)
            .collect();
        if terms.is_empty() {
            return None;
        }
        Some(PolySurface { order, coefficients: coefficients.to_vec(), terms })
    }

    /// The order (the highest total degree the coefficients allow).
    pub fn order(&self) -> u32 {
        self.order
    }

    /// The coefficients, in POV-Ray's order.
    pub fn coefficients(&self) -> &[f64] {
        &self.coefficients
    }

    /// The polynomial at `p`.
    pub fn value(&self, p: DVec3) -> f64 {
        let n = self.order as usize;
        let pw = |x: f64| {
            let mut out = [1.0; MAX_DEGREE];
            for m in 1..=n {
                out[m] = out[m - 1] * x;
            }
            out
        };
        let (px, py, pz) = (pw(p.x), pw(p.y), pw(p.z));
        self.terms
            .iter()
            .map(|&([i, j, k], c)| c * px[i as usize] * py[j as usize] * pz[k as usize])
            .sum()
    }

    /// The gradient of the polynomial at `p`: outwards, as the solid is where it is negative.
    pub fn gradient(&self, p: DVec3) -> DVec3 {
        let mut g = DVec3::ZERO;
        let pow = |x: f64, e: u8| if e == 0 { 1.0 } else { x.powi(e as i32) };
        for &([i, j, k], c) in &self.terms {
            let (xi, yj, zk) = (pow(p.x, i), pow(p.y, j), pow(p.z, k));
            if i > 0 {
                g.x += c * i as f64 * pow(p.x, i - 1) * yj * zk;
            }
            if j > 0 {
                g.y += c * j as f64 * xi * pow(p.y, j - 1) * zk;
            }
            if k > 0 {
                g.z += c * k as f64 * xi * yj * pow(p.z, k - 1);
            }
        }
        g
    }

    /// The polynomial along `line`, in its distance `s`: `c[0] + c[1] s + ...` (the count of
    /// coefficients beside them), with the leading coefficients that vanish (to rounding,
    /// against the largest) dropped.
    fn along(&self, line: &Line) -> ([f64; MAX_DEGREE], usize) {
        // tables the size of the order: the quartics of most scenes need 5 by 5
        if self.order <= 4 {
            self.along_sized::<5>(line)
        } else {
            self.along_sized::<MAX_DEGREE>(line)
        }
    }

    /// [`PolySurface::along`] with tables of `N > order` entries: each non-zero term
    /// `x^i y^j z^k`, with the coordinates linear in s, is the product of the three powers.
    fn along_sized<const N: usize>(&self, line: &Line) -> ([f64; MAX_DEGREE], usize) {
        let n = self.order as usize;
        let px = binomial_powers::<N>(line.p.x, line.dir.x);
        let py = binomial_powers::<N>(line.p.y, line.dir.y);
        let pz = binomial_powers::<N>(line.p.z, line.dir.z);
        let mut c = [0.0; MAX_DEGREE];
        let mut xy = [0.0; N];
        for &([i, j, k], coef) in &self.terms {
            let (i, j, k) = (i as usize, j as usize, k as usize);
            // (x(s)^i y(s)^j), then times z(s)^k, into c
            xy[..=i + j].fill(0.0);
            for a in 0..=i {
                for b in 0..=j {
                    xy[a + b] += px[i][a] * py[j][b];
                }
            }
            for a in 0..=i + j {
                let v = coef * xy[a];
                if v != 0.0 {
                    for b in 0..=k {
                        c[a + b] += v * pz[k][b];
                    }
                }
            }
        }
        let big = c[..=n].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut len = n + 1;
        while len > 1 && c[len - 1].abs() <= 1e-13 * big {
            len -= 1;
        }
        (c, len)
    }

    /// The roots along `ray` in ray parameters `(lo, hi)`, ascending, in the ray's parameter.
    fn roots(&self, ray: &Ray, lo: f64, hi: f64) -> ([f64; MAX_DEGREE], usize) {
        let Some((line, (c, len), (s0, s1))) = self.search(ray, lo, hi) else {
            return ([0.0; MAX_DEGREE], 0);
        };
        let (mut out, n) = roots_in(&c[..len], s0, s1);
        for s in &mut out[..n] {
            *s = line.t_of(*s);
        }
        (out, n)
    }

    /// The line of `ray`, the polynomial along it ([`PolySurface::along`]) and the interval of
    /// its distance that holds every root of ray parameter in `(lo, hi)` (within Cauchy's
    /// bound); `None` for a degenerate ray or a polynomial constant along it.
    #[allow(clippy::type_complexity)]
    fn search(
        &self,
        ray: &Ray,
        lo: f64,
        hi: f64,
    ) -> Option<(Line, ([f64; MAX_DEGREE], usize), (f64, f64))> {
        let line = Line::new(ray, DVec3::ZERO)?;
        let (c, len) = self.along(&line);
        let lead = c[len - 1];
        if len < 2 || lead == 0.0 {
            return None;
        }
        // Cauchy's bound: every real root has |s| <= 1 + max |c_i / c_n|
        let cauchy = 1.0 + c[..len - 1].iter().fold(0.0f64, |m, v| m.max((v / lead).abs()));
        let reach = cauchy.min(REACH) * (1.0 + 1e-9);
        let s = line.clip((-reach, reach), lo, hi)?;
        Some((line, (c, len), s))
    }

    /// Every parameter `t` (any sign) at which the ray's infinite line crosses the surface,
    /// ascending; a tangent line's double root is left out, so the inside state toggles at
    /// each root.
    pub fn line_roots(&self, ray: &Ray) -> LineRoots {
        let (r, n) = self.roots(ray, f64::NEG_INFINITY, f64::INFINITY);
        LineRoots::from_f64(r[..n].iter().copied())
    }

    /// The crossings of the ray's line at ray parameters in the finite interval `(lo, hi)`,
    /// ascending, and whether the line is inside the solid at `lo` (the polynomial's sign
    /// there, so that the state flips at each root as the walk of a CSG reads it); `None` for
    /// an infinite interval or a degenerate ray. The roots are isolated over the interval
    /// alone, not the whole line.
    pub fn line_roots_within(&self, ray: &Ray, lo: f64, hi: f64) -> Option<(bool, LineRoots)> {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return None;
        }
        let line = Line::new(ray, DVec3::ZERO)?;
        let (c, len) = self.along(&line);
        let c = &c[..len];
        let (s0, s1) = (line.s_of(lo), line.s_of(hi));
        let inside = eval(c, s0) < 0.0;
        let (r, n) = roots_in(c, s0, s1);
        Some((inside, LineRoots::from_f64(r[..n].iter().map(|&s| line.t_of(s)))))
    }

    /// The closest hit in `(0, t_max)`.
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<f32> {
        let (line, (c, len), s) = self.search(ray, 0.0, t_max as f64)?;
        first_hit(&c[..len], s, t_max, |s| line.t_of(s))
    }

    /// How many times the segment `(0, t_max)` of the ray crosses the surface.
    pub fn crossings(&self, ray: &Ray, t_max: f32) -> u32 {
        let (r, n) = self.roots(ray, 0.0, t_max as f64);
        r[..n].iter().map(|&t| t as f32).filter(|&t| t > 0.0 && t < t_max).count() as u32
    }

    /// Whether `p` lies inside the solid: the polynomial is negative there.
    pub fn contains(&self, p: Vec3) -> bool {
        self.value(p.as_dvec3()) < 0.0
    }

    /// The surface interaction at parameter `t`: the normal along the gradient.
    pub fn interaction(&self, ray: &Ray, t: f32) -> SurfaceInteraction {
        gradient_interaction(ray, t, self.gradient(ray.at(t).as_dvec3()))
    }
}

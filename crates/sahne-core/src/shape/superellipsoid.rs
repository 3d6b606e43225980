//! POV-Ray's `superellipsoid { <e, n> }` (Barr, "Superquadrics and Angle-Preserving
//! Transformations", IEEE CG&A 1981): the solid `(|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) <=
//! 1` inside the cube `[-1, 1]^3`, e the exponent across the xy plane (east-west), n the one
//! along z (north-south), as the POV-Ray 3.7 reference defines it.
//!
//! There is no closed form for the crossings: along the line, the gauge `G = F^(n/2)` (F the
//! left side above, so G is homogeneous of degree 1 and G >= max(|x|, |y|, |z|)) is searched
//! inside the cube. For e, n <= 2 the solid is convex and G convex along any line, so its
//! minimum (golden-section search, Press et al., "Numerical Recipes", 3rd ed., section 10.2)
//! splits the line into two monotonic parts with one crossing each at most; otherwise the line
//! is first split where it crosses the planes x = 0, y = 0, z = 0 and |x| = |y|, where G is
//! not smooth, each piece is cut in 8 equal parts, and each part is searched so (exact where G
//! is unimodal on the part, which leaves out only pairs of crossings closer than a part).
//! Crossings are polished by the Illinois variant of regula falsi (ibid., section 9.2).

use glam::{DVec3, Vec3};

use super::implicit::{gradient_interaction, Line};
use super::LineRoots;
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Bounds3;

/// A superellipsoid in object space, inside the cube `[-1, 1]^3` (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Superellipsoid {
    /// The east-west exponent `e` (across the xy plane), > 0: 1 round, towards 0 square,
    /// 2 a diamond.
    pub e: f32,
    /// The north-south exponent `n` (along z), > 0, likewise.
    pub n: f32,
}

/// The cube is searched a hair wider, so that a crossing on its face is kept (G exceeds 1 by
/// this much outside it).
const PAD: f64 = 1e-6;

/// The parts each smooth piece of the line is cut in for a non-convex solid (e or n > 2).
const SPLIT: usize = 8;

impl Superellipsoid {
    /// The superellipsoid of exponents `e` and `n`; `None` unless both are finite and > 0.
    pub fn new(e: f32, n: f32) -> Option<Self> {
        (e > 0.0 && n > 0.0 && e.is_finite() && n.is_finite()).then_some(Superellipsoid { e, n })
    }

    /// Object-space bounds: the unit cube `[-1, 1]^3`.
    pub fn bounds(&self) -> Bounds3 {
        Bounds3::new(Vec3::splat(-1.0), Vec3::splat(1.0))
    }

    /// `F(p)`, the left side of the defining inequality.
    fn f(&self, p: DVec3) -> f64 {
        let (e, n) = (self.e as f64, self.n as f64);
        let s = p.x.abs().powf(2.0 / e) + p.y.abs().powf(2.0 / e);
        s.powf(e / n) + p.z.abs().powf(2.0 / n)
    }

    /// The gauge `G(p) - 1`: negative inside, zero on the surface.
    fn g(&self, p: DVec3) -> f64 {
        self.f(p).powf(self.n as f64 * 0.5) - 1.0
    }

    #[cfg(test)]
    pub(crate) fn g_of(&self, p: DVec3) -> f64 {
        self.g(p)
    }

    /// The crossings along `line` within `(s0, s1)`, ascending, into `out`.
    fn crossings_in(&self, line: &Line, s0: f64, s1: f64, out: &mut LineRoots64) {
        let g = |s: f64| self.g(line.at(s));
        let convex = self.e <= 2.0 && self.n <= 2.0;
        let mut ends = [0.0; 8];
        ends[0] = s0;
        let mut m = 1;
        if !convex {
            // where the line crosses x = 0, y = 0, z = 0, x = y and x = -y
            let (p, d) = (line.p, line.dir);
            let cuts = [
                (p.x, d.x),
                (p.y, d.y),
                (p.z, d.z),
                (p.x - p.y, d.x - d.y),
                (p.x + p.y, d.x + d.y),
            ];
            for (a, b) in cuts {
                if b != 0.0 {
                    let s = -a / b;
                    if s > s0 && s < s1 {
                        ends[m] = s;
                        m += 1;
                    }
                }
            }
            ends[1..m].sort_unstable_by(f64::total_cmp);
        }
        ends[m] = s1;
        // a non-convex solid's gauge may have several dips on one smooth piece: each piece is
        // cut in SPLIT parts, searched alike
        let split = if convex { 1 } else { SPLIT };
        let pieces = ends[..=m].windows(2).flat_map(|w| {
            let (a, b) = (w[0], w[1]);
            (0..split).map(move |i| {
                let f = |i: usize| a + (b - a) * i as f64 / split as f64;
                (f(i), if i + 1 == split { b } else { f(i + 1) })
            })
        });
        let low = |a: f64, b: f64| self.g(lowest(line.at(a), line.at(b)));
        // the gauge at the last part's end, which the next part starts from
        let mut last = (f64::NAN, 0.0);
        for (a, b) in pieces {
            if b <= a {
                continue;
            }
            // a part whose lower bound is above the surface holds no crossing (the search below
            // would find its minimum above 0 too, and its ends outside)
            if low(a, b) > BOUND_MARGIN {
                continue;
            }
            let ga = if last.0 == a { last.1 } else { g(a) };
            let gb = g(b);
            last = (b, gb);
            match golden_min(&g, &low, a, b) {
                Some((mid, gm)) if gm < 0.0 => {
                    if ga >= 0.0 {
                        out.push(illinois(&g, a, mid, ga, gm));
                    }
                    if gb >= 0.0 {
                        out.push(illinois(&g, mid, b, gm, gb));
                    }
                }
                _ if (ga < 0.0) != (gb < 0.0) => {
                    // a piece that is not unimodal (e or n > 2): its ends still bracket a
                    // crossing
                    out.push(illinois(&g, a, b, ga, gb));
                }
                _ => {}
            }
        }
    }

    /// The crossings in ray parameters `(lo, hi)`, ascending, as ray parameters.
    fn roots(&self, ray: &Ray, lo: f64, hi: f64) -> LineRoots64 {
        let mut out = LineRoots64::default();
        let Some(line) = Line::new(ray, DVec3::ZERO) else { return out };
        let Some(span) = line.box_interval(DVec3::splat(-1.0 - PAD), DVec3::splat(1.0 + PAD))
        else {
            return out;
        };
        let Some((s0, s1)) = line.clip(span, lo, hi) else { return out };
        self.crossings_in(&line, s0, s1, &mut out);
        for t in &mut out.t[..out.n] {
            *t = line.t_of(*t);
        }
        out
    }

    /// Every parameter `t` (any sign) at which the ray's infinite line crosses the surface,
    /// ascending; a tangent line's touching point is left out.
    pub fn line_roots(&self, ray: &Ray) -> LineRoots {
        let r = self.roots(ray, f64::NEG_INFINITY, f64::INFINITY);
        LineRoots::from_f64(r.as_slice().iter().copied())
    }

    /// The closest hit in `(0, t_max)`.
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<f32> {
        let r = self.roots(ray, 0.0, t_max as f64);
        r.as_slice().iter().map(|&t| t as f32).find(|&t| t > 0.0 && t < t_max)
    }

    /// How many times the segment `(0, t_max)` of the ray crosses the surface.
    pub fn crossings(&self, ray: &Ray, t_max: f32) -> u32 {
        let r = self.roots(ray, 0.0, t_max as f64);
        r.as_slice().iter().map(|&t| t as f32).filter(|&t| t > 0.0 && t < t_max).count() as u32
    }

    /// Whether `p` lies inside the solid (its surface included).
    pub fn contains(&self, p: Vec3) -> bool {
        self.f(p.as_dvec3()) <= 1.0
    }

    /// The gradient direction of F at `p` (outwards), up to a positive factor.
    fn gradient(&self, p: DVec3) -> DVec3 {
        let (e, n) = (self.e as f64, self.n as f64);
        let (ax, ay, az) = (p.x.abs(), p.y.abs(), p.z.abs());
        let s = ax.powf(2.0 / e) + ay.powf(2.0 / e);
        // dF/dx = (2/n) S^(e/n - 1) |x|^(2/e - 1) sgn x, dF/dz = (2/n) |z|^(2/n - 1) sgn z; the
        // common 2/n is left out. On an axis plane a coordinate's own term is 0 (the exponent
        // may be negative there: a crease, whose side the other terms decide).
        let part =
            |a: f64, k: f64, sign: f64| if a > 0.0 { a.powf(k) * sign.signum() } else { 0.0 };
        let across = if s > 0.0 { s.powf(e / n - 1.0) } else { 0.0 };
        DVec3::new(
            across * part(ax, 2.0 / e - 1.0, p.x),
            across * part(ay, 2.0 / e - 1.0, p.y),
            part(az, 2.0 / n - 1.0, p.z),
        )
    }

    /// The surface interaction at parameter `t`: the normal along the gradient.
    pub fn interaction(&self, ray: &Ray, t: f32) -> SurfaceInteraction {
        let p = ray.at(t).as_dvec3();
        let mut g = self.gradient(p);
        if !(g.is_finite() && g != DVec3::ZERO) {
            // a corner where the terms overflow or vanish: the direction from the centre
            g = p;
        }
        gradient_interaction(ray, t, g)
    }
}

/// Up to 16 crossings in f64 (a line crosses at most 12 pieces' two each; kept small).
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct LineRoots64 {
    t: [f64; 16],
    n: usize,
}

impl LineRoots64 {
    fn push(&mut self, t: f64) {
        if self.n < self.t.len() {
            self.t[self.n] = t;
            self.n += 1;
        }
    }

    fn as_slice(&self) -> &[f64] {
        &self.t[..self.n]
    }
}

/// The gauge's lower bound must exceed 0 by this much to leave a part out: far above the
/// rounding of the points along the line, far below what a picture shows.
const BOUND_MARGIN: f64 = 1e-12;

/// The point whose coordinates are the smallest magnitudes each coordinate takes on the segment
/// from `p` to `q` (0 where it changes sign). G grows with each coordinate's magnitude, so G
/// there is a lower bound of G on the segment (the line is affine: each coordinate is monotonic
/// on it).
fn lowest(p: DVec3, q: DVec3) -> DVec3 {
    let pick = |a: f64, b: f64| if (a < 0.0) != (b < 0.0) { 0.0 } else { a.abs().min(b.abs()) };
    DVec3::new(pick(p.x, q.x), pick(p.y, q.y), pick(p.z, q.z))
}

/// The minimum of `g` on `[a, b]` for `g` unimodal there (golden-section search to 1e-10 of
/// the interval): its place and value. `None` when `low`, a lower bound of `g` on a bracket,
/// shows the minimum above 0 on the way (the place of the minimum is then not needed).
fn golden_min(
    g: &impl Fn(f64) -> f64,
    low: &impl Fn(f64, f64) -> f64,
    mut a: f64,
    mut b: f64,
) -> Option<(f64, f64)> {
    const R: f64 = 0.618_033_988_749_894_8; // (sqrt 5 - 1) / 2
                                            // 1e-10 of the interval, but no finer than f64 resolves at its place (a narrower bracket
                                            // would stop shrinking); and a cap on the steps all the same (each keeps 0.618 of it)
    let tol = (1e-10 * (b - a)).max(8.0 * f64::EPSILON * a.abs().max(b.abs()));
    let (mut x1, mut x2) = (b - R * (b - a), a + R * (b - a));
    let (mut g1, mut g2) = (g(x1), g(x2));
    for step in 0..200 {
        if b - a <= tol {
            break;
        }
        if g1 < g2 {
            b = x2;
            (x2, g2) = (x1, g1);
            x1 = b - R * (b - a);
            g1 = g(x1);
        } else {
            a = x1;
            (x1, g1) = (x2, g2);
            x2 = a + R * (b - a);
            g2 = g(x2);
        }
        if g1.min(g2) < 0.0 {
            // a point inside is found: it brackets both crossings already
            break;
        }
        // every third step, the bracket's lower bound may show the minimum above 0 already
        if step % 3 == 2 && low(a, b) > BOUND_MARGIN {
            return None;
        }
    }
    Some(if g1 < g2 { (x1, g1) } else { (x2, g2) })
}

/// The crossing of `g` in `[a, b]`, where its sign differs at the ends (`ga`, `gb` the values
/// there): regula falsi with the Illinois rule, to 1e-13 of the bracket.
pub(crate) fn illinois(
    g: &impl Fn(f64) -> f64,
    mut a: f64,
    mut b: f64,
    mut ga: f64,
    mut gb: f64,
) -> f64 {
    let tol = 1e-13 * (b - a).abs().max(1e-300);
    let mut side = 0i8;
    for _ in 0..100 {
        if (b - a).abs() <= tol {
            break;
        }
        let mut c = (a * gb - b * ga) / (gb - ga);
        if !(c > a.min(b) && c < a.max(b)) {
            c = 0.5 * (a + b);
        }
        let gc = g(c);
        if gc == 0.0 {
            return c;
        }
        if (gc < 0.0) == (gb < 0.0) {
            (b, gb) = (c, gc);
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        } else {
            (a, ga) = (c, gc);
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_minimum_search_ends_on_an_interval_finer_than_f64_resolves() {
        // a bracket of a few ulps at 1: 1e-10 of it is below f64's resolution there
        let (a, b) = (1.0, 1.0 + 4.0 * f64::EPSILON);
        let (m, gm) =
            golden_min(&|s: f64| (s - 1.0) * (s - 1.0) - 1e-40, &|_, _| f64::NEG_INFINITY, a, b)
                .unwrap();
        assert!((a..=b).contains(&m) && gm < 1e-30, "{m} {gm}");
        let r = illinois(&|s: f64| s - 1.0, 0.0, 3.0, -1.0, 2.0);
        assert!((r - 1.0).abs() < 1e-12, "{r}");
    }
}

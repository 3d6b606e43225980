use glam::{DVec2, DVec3, Vec2, Vec3};

use super::oriented;
use super::poly::roots_in;
use super::spline::SweepError;
use super::sweep::{around_y, mul_linear, turn_of, Crossings, LocalRay, Part, Swept};
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Bounds3;

/// A surface of revolution about +y, POV-Ray's `sor` ("POV-Ray 3.7 reference", section
/// 2.4.1.11): through points `(r_i, y_i)` with `y` increasing strictly from the second point to
/// the next-to-last (the first and last only differ from the point two places on), the squared radius is a
/// cubic in `y` on each span from `y_{i+1}` to `y_{i+2}`, taking `r^2` at both ends and the
/// slopes `d(r^2)/dy = 2 r_{i+1} (r_{i+2} - r_i) / (y_{i+2} - y_i)` (and likewise at the other
/// end), so the first and last points only set slopes. The solid is the points with `y` in
/// `[y_1, y_{n-2}]` and `x^2 + z^2 <= r^2(y)`, closed by flat discs at both ends unless `open`
/// (then only the side is there, and the shape is not a closed solid).
///
/// (u, v): u the angle about +y over 2 pi from +x towards -z; on the side v runs from 0 to 1
/// along the spans (each span an equal share, linear in `y` within it); on the base disc v runs
/// from -1 at the centre to 0 at the rim, on the top disc from 2 at the centre to 1 at the rim
/// (POV-Ray's mapping).
#[derive(Clone, Debug, PartialEq)]
pub struct Sor {
    spans: Vec<Span>,
    /// Whether the two end discs are left out.
    pub open: bool,
    r_max: f64,
}

/// One span: `r^2 = c0 + c1 w + c2 w^2 + c3 w^3`, `w = (y - y0) / (y1 - y0)` in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
struct Span {
    y0: f64,
    y1: f64,
    c: [f64; 4],
}

impl Span {
    fn r2(&self, w: f64) -> f64 {
        super::spline::horner(&self.c, w)
    }
}

impl Sor {
    /// The surface through `points` (`(r, y)`, at least 4, heights as documented on [`Sor`]).
    pub fn new(points: &[Vec2], open: bool) -> Result<Sor, SweepError> {
        let p: Vec<DVec2> = points.iter().map(|p| p.as_dvec2()).collect();
        if p.len() < 4 {
            return Err(SweepError::TooFewPoints { need: 4, got: p.len() });
        }
        if !p.iter().all(|p| p.is_finite()) {
            return Err(SweepError::NotFinite);
        }
        // POV-Ray's rule: the heights increase strictly from the second point to the
        // next-to-last; the first and last points, which only set slopes, need only differ in
        // height from the point two places on (the slopes divide by that difference)
        let n = p.len();
        let rising = p[1..n - 1].windows(2).all(|w| w[1].y > w[0].y);
        if !rising || p[2].y == p[0].y || p[n - 1].y == p[n - 3].y {
            return Err(SweepError::HeightsNotIncreasing);
        }
        let slope = |a: DVec2, b: DVec2, at: DVec2| 2.0 * at.x * (b.x - a.x) / (b.y - a.y);
        let spans: Vec<Span> = p
            .windows(4)
            .map(|q| {
                let h = q[2].y - q[1].y;
                let (k0, k1) = (q[1].x * q[1].x, q[2].x * q[2].x);
                let (m0, m1) = (slope(q[0], q[2], q[1]) * h, slope(q[1], q[3], q[2]) * h);
                // the cubic Hermite form in w (de Boor, "A Practical Guide to Splines", ch. IV)
                let c = [k0, m0, 3.0 * (k1 - k0) - 2.0 * m0 - m1, 2.0 * (k0 - k1) + m0 + m1];
                Span { y0: q[1].y, y1: q[2].y, c }
            })
            .collect();
        let mut r2_max = 0.0f64;
        for s in &spans {
            let (r, n) = roots_in(&[s.c[1], 2.0 * s.c[2], 3.0 * s.c[3]], 0.0, 1.0);
            for w in r[..n].iter().copied().chain([0.0, 1.0]) {
                r2_max = r2_max.max(s.r2(w));
            }
        }
        Ok(Sor { spans, open, r_max: r2_max.sqrt() })
    }

    fn y_range(&self) -> (f64, f64) {
        (self.spans[0].y0, self.spans[self.spans.len() - 1].y1)
    }

    /// The squared radii of the base and top discs.
    fn end_r2(&self) -> (f64, f64) {
        (self.spans[0].c[0], self.spans[self.spans.len() - 1].r2(1.0))
    }

    /// World-space bounds: the cylinder of the largest radius over the height.
    pub fn bounds(&self) -> Bounds3 {
        let (y0, y1) = self.y_range();
        let r = self.r_max as f32;
        Bounds3::new(Vec3::new(-r, y0 as f32, -r), Vec3::new(r, y1 as f32, r))
    }

    /// Whether `p` lies inside the solid (its surface included).
    pub fn contains(&self, p: Vec3) -> bool {
        let (y, rho2) = (p.y as f64, (p.x as f64).powi(2) + (p.z as f64).powi(2));
        let (ylo, yhi) = self.y_range();
        if !(y >= ylo && y <= yhi) {
            return false;
        }
        let s = self.spans.iter().find(|s| y <= s.y1).unwrap_or(&self.spans[0]);
        rho2 <= s.r2((y - s.y0) / (s.y1 - s.y0))
    }

    /// The surface interaction at parameter `t` of a hit on the drawn surface: on the side the
    /// outward normal is the gradient of `x^2 + z^2 - r^2(y)`.
    pub fn interaction(&self, ray: &Ray, t: f32) -> SurfaceInteraction {
        let p = ray.at(t);
        let part = self.crossings_of(ray).nearest(t).map_or(Part::Top, |(_, c)| c.part);
        let rho = (p.x * p.x + p.z * p.z).sqrt();
        let n = n_of(self, part, p);
        let (base, top) = self.end_r2();
        let v = match part {
            Part::Side(j, w) => (j as f64 + w) as f32 / self.spans.len() as f32,
            Part::Bottom => rho / (base.sqrt() as f32).max(f32::MIN_POSITIVE) - 1.0,
            Part::Top => 2.0 - rho / (top.sqrt() as f32).max(f32::MIN_POSITIVE),
        };
        let uv = Vec2::new(turn_of(p), v);
        oriented(ray, p, (n, n), uv, (around_y(p, n), 1.0))
    }
}

impl Swept for Sor {
    /// Every crossing of the line with the surface, the end discs included (marked undrawn
    /// when open).
    fn crossings_of(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::new();
        let (ylo, yhi) = self.y_range();
        let lo = DVec3::new(-self.r_max, ylo, -self.r_max);
        let hi = DVec3::new(self.r_max, yhi, self.r_max);
        let Some(l) = LocalRay::new(ray, (lo + hi) * 0.5) else { return out };
        let Some((u0, u1)) = l.box_range(lo, hi) else { return out };
        let (p, d) = (l.p, l.d);
        // x^2 + z^2 along the line: a u^2 + b u + c
        let (a, b, c) =
            (d.x * d.x + d.z * d.z, 2.0 * (p.x * d.x + p.z * d.z), p.x * p.x + p.z * p.z);
        let last = self.spans.len() - 1;
        for (j, s) in self.spans.iter().enumerate() {
            let h = s.y1 - s.y0;
            let (lo, hi) = if d.y != 0.0 {
                let (ua, ub) = ((s.y0 - p.y) / d.y, (s.y1 - p.y) / d.y);
                (ua.min(ub).max(u0), ua.max(ub).min(u1))
            } else if p.y >= s.y0 && (p.y < s.y1 || (j == last && p.y <= s.y1)) {
                (u0, u1)
            } else {
                continue;
            };
            if lo >= hi {
                continue;
            }
            // r^2(w(u)) with w = (p.y - y0) / h + (d.y / h) u, by Horner's rule on polynomials
            let (wa, wb) = ((p.y - s.y0) / h, d.y / h);
            let mut q = [s.c[3], 0.0, 0.0, 0.0];
            for k in (0..3).rev() {
                mul_linear(&mut q, 2 - k, wa, wb);
                q[0] += s.c[k];
            }
            let f = [c - q[0], b - q[1], a - q[2], -q[3]];
            let (r, n) = roots_in(&f, lo, hi);
            for &u in &r[..n] {
                out.push(l.t(u), Part::Side(j as u32, (wa + wb * u).clamp(0.0, 1.0)), true);
            }
        }
        if d.y != 0.0 {
            let (base, top) = self.end_r2();
            for (y, r2, part) in [(ylo, base, Part::Bottom), (yhi, top, Part::Top)] {
                let u = (y - p.y) / d.y;
                if (a * u + b) * u + c < r2 {
                    out.push(l.t(u), part, !self.open);
                }
            }
        }
        out.sort();
        out
    }
}

/// The outward unit normal at `p` on `part`.
fn n_of(s: &Sor, part: Part, p: Vec3) -> Vec3 {
    match part {
        Part::Side(j, w) => {
            let sp = &s.spans[j as usize];
            let dr2 = (sp.c[1] + w * (2.0 * sp.c[2] + w * 3.0 * sp.c[3])) / (sp.y1 - sp.y0);
            let g = DVec3::new(2.0 * p.x as f64, -dr2, 2.0 * p.z as f64);
            g.try_normalize().map_or(Vec3::Y, |g| g.as_vec3())
        }
        Part::Bottom => -Vec3::Y,
        Part::Top => Vec3::Y,
    }
}

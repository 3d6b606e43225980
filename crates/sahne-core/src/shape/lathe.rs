use glam::{DVec2, DVec3, Vec2, Vec3};

use super::oriented;
use super::poly::roots_in;
use super::spline::{bounds_of, curve_segments, Segment, SplineKind, SweepError};
use super::sweep::{around_y, mul, turn_of, Crossings, LocalRay, Part, Swept};
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Bounds3;

/// A lathe, POV-Ray's `lathe` ("POV-Ray 3.7 reference", section 2.4.1.6): a planar spline
/// curve `(r(s), y(s))` (see [`SplineKind`] for which points are control points) turned about
/// +y. The solid is POV-Ray's inside: a point at radius `rho` and height `y` is inside when the
/// half-line from `(rho, y)` towards growing `r` crosses the curve an odd number of times. For
/// a closed curve that is what the curve encloses; for an open one the rule closes the curve
/// by the two flat discs from its end points to the axis, which bound the solid (and a
/// constructive solid geometry cut shows them) but are not drawn, as in POV-Ray. (POV-Ray also
/// counts points nearer the axis than the curve's least radius as outside, which differs only
/// for open curves that keep away from the axis.) The curve's points should have `r >= 0`.
///
/// (u, v): u the angle about +y over 2 pi from +x towards -z; v runs from 0 to 1 along the
/// curve, each segment an equal share.
#[derive(Clone, Debug, PartialEq)]
pub struct Lathe {
    segments: Vec<Segment>,
    /// Each segment's bounds in the (r, y) plane.
    seg_bounds: Vec<(DVec2, DVec2)>,
    /// The implied end discs of an open curve: (height, radius) of the first and last point.
    ends: Option<[DVec2; 2]>,
    lo: DVec3,
    hi: DVec3,
}

impl Lathe {
    /// The lathe of the `kind` spline through `points` (`(r, y)`).
    pub fn new(kind: SplineKind, points: &[Vec2]) -> Result<Lathe, SweepError> {
        let p: Vec<DVec2> = points.iter().map(|p| p.as_dvec2()).collect();
        let segments = curve_segments(kind, &p)?;
        let (first, last) = (segments[0].at(0.0), segments[segments.len() - 1].at(1.0));
        let closed = (first - last).abs().max_element() < 1e-10;
        let seg_bounds: Vec<_> = segments.iter().map(Segment::bounds).collect();
        let (lo2, hi2) =
            bounds_of(&seg_bounds).ok_or(SweepError::TooFewPoints { need: 2, got: 0 })?;
        let r = lo2.x.abs().max(hi2.x.abs());
        Ok(Lathe {
            segments,
            seg_bounds,
            ends: (!closed).then_some([first, last]),
            lo: DVec3::new(-r, lo2.y, -r),
            hi: DVec3::new(r, hi2.y, r),
        })
    }

    /// World-space bounds: the cylinder of the largest radius over the curve's height.
    pub fn bounds(&self) -> Bounds3 {
        Bounds3::new(self.lo.as_vec3(), self.hi.as_vec3())
    }

    /// Whether the line may cross segment `j`'s surface: over the part of `(u0, u1)` where the
    /// line's height is within the segment's heights, its squared distance from the axis (`a
    /// u^2 + b u + c`) must reach into the segment's range of squared radii. A cheap test that
    /// spares the degree-6 root isolation of most segments a line passes far from (a crossing
    /// is a point of the segment's curve turned about the axis, so it meets both ranges).
    fn may_cross(
        &self,
        j: usize,
        l: &LocalRay,
        (u0, u1): (f64, f64),
        (a, b, c): (f64, f64, f64),
    ) -> bool {
        let (slo, shi) = self.seg_bounds[j];
        let (p, d) = (l.p, l.d);
        // the heights with a margin for rounding, relative to the lathe's size
        let m = 1e-9 * (self.hi - self.lo).max_element();
        let (ua, ub) = ((slo.y - m - p.y) / d.y, (shi.y + m - p.y) / d.y);
        let (lo, hi) = (ua.min(ub).max(u0), ua.max(ub).min(u1));
        if lo > hi {
            return false;
        }
        let rho2 = |u: f64| (a * u + b) * u + c;
        let vertex = if a > 0.0 { (-b / (2.0 * a)).clamp(lo, hi) } else { lo };
        let (min2, max2) = (rho2(vertex).min(rho2(lo)).min(rho2(hi)), rho2(lo).max(rho2(hi)));
        let r_max = slo.x.abs().max(shi.x.abs());
        let r_min = if slo.x > 0.0 {
            slo.x
        } else if shi.x < 0.0 {
            -shi.x
        } else {
            0.0
        };
        let tol = 1e-9 * (r_max * r_max + m);
        min2 <= r_max * r_max + tol && max2 >= r_min * r_min - tol
    }

    /// Whether `p` lies inside the solid, by the half-line rule documented on [`Lathe`].
    pub fn contains(&self, p: Vec3) -> bool {
        let q = DVec2::new(((p.x as f64).powi(2) + (p.z as f64).powi(2)).sqrt(), p.y as f64);
        // the implied discs need no count of their own: the parity of the curve's crossings
        // flips exactly where a point passes one of them (the half-line sweeps over an end)
        super::spline::inside_even_odd(&self.segments, &self.seg_bounds, q)
    }

    /// The surface interaction at parameter `t` of a hit on the drawn surface: the normal is
    /// the profile's normal turned about the axis, outwards by the parity of the crossing.
    pub fn interaction(&self, ray: &Ray, t: f32) -> SurfaceInteraction {
        let p = ray.at(t);
        let hits = self.crossings_of(ray);
        let (index, part) = hits.nearest(t).map_or((0, Part::Side(0, 0.0)), |(i, c)| (i, c.part));
        let rho = (p.x * p.x + p.z * p.z).sqrt();
        let across = if rho > 0.0 { Vec3::new(p.x / rho, 0.0, p.z / rho) } else { Vec3::X };
        let (n, v) = match part {
            Part::Side(j, s) => {
                let tan = self.segments[j as usize].tangent(s);
                let n = (across * tan.y as f32 - Vec3::Y * tan.x as f32).normalize_or(Vec3::Y);
                (n, (j as f64 + s) as f32 / self.segments.len() as f32)
            }
            Part::Bottom => (Vec3::Y, 0.0),
            Part::Top => (Vec3::Y, 1.0),
        };
        // the line enters the solid at its even crossings (it starts outside)
        let entering = index % 2 == 0;
        let n = if (ray.dir.dot(n) < 0.0) == entering { n } else { -n };
        let uv = Vec2::new(turn_of(p), v);
        oriented(ray, p, (n, n), uv, (around_y(p, n), 1.0))
    }
}

impl Swept for Lathe {
    /// Every crossing of the line with the surface, sorted; the implied end discs undrawn.
    fn crossings_of(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::new();
        let Some(l) = LocalRay::new(ray, (self.lo + self.hi) * 0.5) else { return out };
        let Some((u0, u1)) = l.box_range(self.lo, self.hi) else { return out };
        let (p, d) = (l.p, l.d);
        // x^2 + z^2 along the line: a u^2 + b u + c
        let (a, b, c) =
            (d.x * d.x + d.z * d.z, 2.0 * (p.x * d.x + p.z * d.z), p.x * p.x + p.z * p.z);
        // the heights the line passes inside the box
        let (ya, yb) = (p.y + d.y * u0, p.y + d.y * u1);
        let (ylo, yhi) = (ya.min(yb), ya.max(yb));
        // below this slope the line is taken as level at the height of its restart point,
        // which moves the hits by at most 1e-7 of the box's size: the polynomial in s below
        // has a double root there and no longer separates the pair
        let level = d.y.abs() < 1e-7;
        for (j, (seg, (slo, shi))) in self.segments.iter().zip(&self.seg_bounds).enumerate() {
            if shi.y < ylo || slo.y > yhi {
                continue;
            }
            if !level && !self.may_cross(j, &l, (u0, u1), (a, b, c)) {
                continue;
            }
            let w = [seg.y[0] - p.y, seg.y[1], seg.y[2], seg.y[3]];
            if level {
                let (r, n) = roots_in(&w, 0.0, 1.0);
                for &s in &r[..n] {
                    let rad = seg.at(s).x;
                    let (q, m) = roots_in(&[c - rad * rad, b, a], u0, u1);
                    for &u in &q[..m] {
                        out.push(l.t(u), Part::Side(j as u32, s), true);
                    }
                }
                continue;
            }
            // with u = w(s) / d.y: a w^2 + b d.y w + d.y^2 (c - r(s)^2) = 0, degree 6 in s
            let mut ww = [0.0; 7];
            mul(&w, &w, &mut ww);
            let mut rr = [0.0; 7];
            mul(&seg.x, &seg.x, &mut rr);
            let dy2 = d.y * d.y;
            let mut f = [0.0; 7];
            for k in 0..7 {
                let lin = if k < 4 { b * d.y * w[k] } else { 0.0 };
                f[k] = a * ww[k] + lin - dy2 * rr[k];
            }
            f[0] += dy2 * c;
            let (r, n) = roots_in(&f, 0.0, 1.0);
            for &s in &r[..n] {
                let u = super::spline::horner(&w, s) / d.y;
                out.push(l.t(u), Part::Side(j as u32, s), true);
            }
        }
        if let (Some(ends), false) = (self.ends, d.y == 0.0) {
            for (e, part) in ends.iter().zip([Part::Bottom, Part::Top]) {
                let u = (e.y - p.y) / d.y;
                if (a * u + b) * u + c < e.x * e.x {
                    out.push(l.t(u), part, false);
                }
            }
        }
        out.sort();
        out
    }
}

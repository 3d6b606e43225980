use glam::{DVec2, DVec3, Vec2, Vec3};

use super::oriented;
use super::poly::roots_in;
use super::spline::{
    bounds_of, inside_even_odd, outline_segments, Segment, SplineKind, SweepError,
};
use super::sweep::{Crossings, LocalRay, Part, Swept};
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Bounds3;

/// How a [`Prism`]'s outline is swept along y.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sweep {
    /// The outline unchanged at every height.
    Linear,
    /// The outline as it is at height 1, scaled by the height: a cone to the apex at the
    /// origin.
    Conic,
}

/// A prism, POV-Ray's `prism` ("POV-Ray 3.7 reference", section 2.4.1.9): an outline in the
/// x-z plane (one or more closed sub-curves of a [`SplineKind`], the point `(a, b)` being
/// `x = a, z = b`; inside by the even-odd rule over all of them) swept along y from `h1` to
/// `h2`, closed by the outline's region at both heights unless `open` (then only the sides are
/// there, and the shape is not a closed solid).
///
/// (u, v): on the sides u runs from 0 to 1 along the outline (each segment an equal share) and
/// v from 0 at `h1` to 1 at `h2`; on the ends (u, v) is the point's place across the outline's
/// bounds in x and z.
#[derive(Clone, Debug, PartialEq)]
pub struct Prism {
    segments: Vec<Segment>,
    /// Each segment's bounds in the outline's plane.
    seg_bounds: Vec<(DVec2, DVec2)>,
    /// The sweep.
    pub sweep: Sweep,
    /// The lower height.
    pub h1: f32,
    /// The upper height, > `h1`.
    pub h2: f32,
    /// Whether the two end faces are left out.
    pub open: bool,
    outline: (DVec2, DVec2),
    lo: DVec3,
    hi: DVec3,
}

impl Prism {
    /// The prism of the `kind` outline through `points` (`(x, z)`) from height `h1` to `h2`
    /// (in either order; for a conic sweep the heights should not straddle 0, where the cone
    /// has its apex).
    pub fn new(
        kind: SplineKind,
        sweep: Sweep,
        h1: f32,
        h2: f32,
        points: &[Vec2],
        open: bool,
    ) -> Result<Prism, SweepError> {
        if !(h1.is_finite() && h2.is_finite()) {
            return Err(SweepError::NotFinite);
        }
        if h1 == h2 {
            return Err(SweepError::FlatPrism);
        }
        let (h1, h2) = (h1.min(h2), h1.max(h2));
        let p: Vec<DVec2> = points.iter().map(|p| p.as_dvec2()).collect();
        let segments = outline_segments(kind, &p)?;
        let seg_bounds: Vec<_> = segments.iter().map(Segment::bounds).collect();
        let outline = bounds_of(&seg_bounds).ok_or(SweepError::TooFewPoints { need: 3, got: 0 })?;
        let (lo2, hi2) = match sweep {
            Sweep::Linear => outline,
            Sweep::Conic => {
                let (a, b) = (outline.0 * h1 as f64, outline.1 * h1 as f64);
                let (c, d) = (outline.0 * h2 as f64, outline.1 * h2 as f64);
                (a.min(b).min(c).min(d), a.max(b).max(c).max(d))
            }
        };
        let lo = DVec3::new(lo2.x, h1 as f64, lo2.y);
        let hi = DVec3::new(hi2.x, h2 as f64, hi2.y);
        Ok(Prism { segments, seg_bounds, sweep, h1, h2, open, outline, lo, hi })
    }

    /// World-space bounds: tight in y, the outline's bounds across.
    pub fn bounds(&self) -> Bounds3 {
        Bounds3::new(self.lo.as_vec3(), self.hi.as_vec3())
    }

    /// The outline's point at height `y` for the point `(x, z)` there.
    fn in_outline(&self, x: f64, y: f64, z: f64) -> bool {
        match self.sweep {
            Sweep::Linear => inside_even_odd(&self.segments, &self.seg_bounds, DVec2::new(x, z)),
            Sweep::Conic => {
                y != 0.0
                    && inside_even_odd(&self.segments, &self.seg_bounds, DVec2::new(x / y, z / y))
            }
        }
    }

    /// Whether `p` lies inside the solid: between the heights and inside the outline there.
    pub fn contains(&self, p: Vec3) -> bool {
        let q = p.as_dvec3();
        q.y >= self.h1 as f64 && q.y <= self.h2 as f64 && self.in_outline(q.x, q.y, q.z)
    }

    /// The surface interaction at parameter `t` of a hit on the drawn surface: the normal is
    /// outwards by the parity of the crossing along the line.
    pub fn interaction(&self, ray: &Ray, t: f32) -> SurfaceInteraction {
        let p = ray.at(t);
        let hits = self.crossings_of(ray);
        let (index, part) = hits.nearest(t).map_or((0, Part::Top), |(i, c)| (i, c.part));
        let (n, dpdu, uv) = match part {
            Part::Side(j, s) => {
                let seg = &self.segments[j as usize];
                let (q, tan) = (seg.at(s), seg.tangent(s));
                let along = Vec3::new(tan.x as f32, 0.0, tan.y as f32);
                let n = match self.sweep {
                    Sweep::Linear => Vec3::new(tan.y as f32, 0.0, -tan.x as f32),
                    // (dp/ds) x (dp/dy) of p = y (X(s), 1, Z(s))
                    Sweep::Conic => along.cross(Vec3::new(q.x as f32, 1.0, q.y as f32)),
                };
                let v = (p.y - self.h1) / (self.h2 - self.h1);
                let u = (j as f64 + s) as f32 / self.segments.len() as f32;
                (n.normalize_or(Vec3::X), along, Vec2::new(u, v))
            }
            Part::Bottom | Part::Top => {
                let y = if part == Part::Top { self.h2 } else { self.h1 };
                let k = if self.sweep == Sweep::Conic { y } else { 1.0 };
                let (lo, hi) = (self.outline.0.as_vec2() * k, self.outline.1.as_vec2() * k);
                let at = (Vec2::new(p.x, p.z) - lo.min(hi))
                    / (hi - lo).abs().max(Vec2::splat(f32::MIN_POSITIVE));
                (Vec3::Y, Vec3::X, at)
            }
        };
        // the line enters the solid at its even crossings (it starts outside)
        let entering = index % 2 == 0;
        let n = if (ray.dir.dot(n) < 0.0) == entering { n } else { -n };
        let dpdu =
            (dpdu - n * n.dot(dpdu)).try_normalize().unwrap_or_else(|| n.any_orthonormal_vector());
        oriented(ray, p, (n, n), uv, (dpdu, 1.0))
    }
}

impl Swept for Prism {
    /// Every crossing of the line with the surface, sorted; the ends undrawn when open.
    fn crossings_of(&self, ray: &Ray) -> Crossings {
        let mut out = Crossings::new();
        let Some(l) = LocalRay::new(ray, (self.lo + self.hi) * 0.5) else { return out };
        let Some((u0, u1)) = l.box_range(self.lo, self.hi) else { return out };
        let (p, d) = (l.p, l.d);
        let (h1, h2) = (self.h1 as f64, self.h2 as f64);
        // the sides: the points (X, Z) of the outline on one line of its plane, a X + b Z + c =
        // 0 (for the linear sweep the line's shadow; for the conic one the plane through the
        // apex and the line, met at height 1)
        let (a, b, c) = match self.sweep {
            Sweep::Linear => (-d.z, d.x, d.z * p.x - d.x * p.z),
            Sweep::Conic => (p.y * d.z - p.z * d.y, p.x * d.y - p.y * d.x, p.z * d.x - p.x * d.z),
        };
        let flat = d.x * d.x + d.z * d.z;
        // a linear sweep: the box of the line's shadow on the outline's plane within the
        // prism's box, which a segment's bounds must meet for the line to cross its side
        let shadow = match self.sweep {
            Sweep::Linear => {
                let (q0, q1) = (
                    DVec2::new(p.x, p.z) + DVec2::new(d.x, d.z) * u0,
                    DVec2::new(p.x, p.z) + DVec2::new(d.x, d.z) * u1,
                );
                let m = 1e-9 * (self.hi - self.lo).max_element();
                Some((q0.min(q1) - m, q0.max(q1) + m))
            }
            _ => None,
        };
        if a != 0.0 || b != 0.0 {
            for (j, (seg, (lo, hi))) in self.segments.iter().zip(&self.seg_bounds).enumerate() {
                if let Some((s0, s1)) = shadow {
                    if hi.x < s0.x || lo.x > s1.x || hi.y < s0.y || lo.y > s1.y {
                        continue;
                    }
                }
                // the line misses a segment whose bounds lie wholly on one side of it
                let side = |x: f64, z: f64| a * x + b * z + c > 0.0;
                let corners =
                    [side(lo.x, lo.y), side(lo.x, hi.y), side(hi.x, lo.y), side(hi.x, hi.y)];
                if corners.iter().all(|&k| k) || corners.iter().all(|&k| !k) {
                    continue;
                }
                let f: [f64; 4] = std::array::from_fn(|k| a * seg.x[k] + b * seg.y[k]);
                let f = [f[0] + c, f[1], f[2], f[3]];
                let (r, n) = roots_in(&f, 0.0, 1.0);
                for &s in &r[..n] {
                    let q = seg.at(s);
                    let u = match self.sweep {
                        Sweep::Linear if flat > 0.0 => {
                            ((q.x - p.x) * d.x + (q.y - p.z) * d.z) / flat
                        }
                        Sweep::Linear => continue,
                        Sweep::Conic => {
                            // (p + u d) = y (X, 1, Z): solve the better-conditioned component
                            let (k1, k2) = (d.x - d.y * q.x, d.z - d.y * q.y);
                            if k1.abs() >= k2.abs() && k1 != 0.0 {
                                (p.y * q.x - p.x) / k1
                            } else if k2 != 0.0 {
                                (p.y * q.y - p.z) / k2
                            } else {
                                continue;
                            }
                        }
                    };
                    let y = p.y + d.y * u;
                    if y >= h1 && y <= h2 {
                        out.push(l.t(u), Part::Side(j as u32, s), true);
                    }
                }
            }
        }
        if d.y != 0.0 {
            for (h, part) in [(h1, Part::Bottom), (h2, Part::Top)] {
                let u = (h - p.y) / d.y;
                let q = p + d * u;
                if self.in_outline(q.x, h, q.z) {
                    out.push(l.t(u), part, !self.open);
                }
            }
        }
        out.sort();
        out
    }
}

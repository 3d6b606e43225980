//! POV-Ray's `blob`: the solid where a sum of field components exceeds a threshold. Each
//! component has POV-Ray's documented field `strength (1 - d^2 / r^2)^2` within its radius `r`
//! of its centre point (a sphere) or of its segment (a cylinder, with round ends), and none
//! beyond. Along a line, `d^2` is a quadratic in the distance `s` on each part of a component
//! (the sphere; a cylinder's tube and its two end spheres, split where the line crosses the
//! planes of the segment's ends), so the field is one quartic between consecutive ends of
//! these parts: each such interval is solved exactly (`poly::roots_in`).

use glam::{DVec3, Vec3};

use super::implicit::{gradient_interaction, Line};
use super::poly::roots_in;
use super::LineRoots;
use crate::geometry::{Ray, SurfaceInteraction};
use crate::math::Bounds3;

/// One field component of a [`Blob`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BlobComponent {
    /// Field around a point.
    Sphere {
        /// The centre.
        center: Vec3,
        /// The radius of influence, > 0.
        radius: f32,
        /// The field at the centre (negative subtracts), not 0.
        strength: f32,
    },
    /// Field around the segment from `base` to `cap` (round at both ends).
    Cylinder {
        /// One end of the segment.
        base: Vec3,
        /// The other end, not equal to `base`.
        cap: Vec3,
        /// The radius of influence, > 0.
        radius: f32,
        /// The field on the segment (negative subtracts), not 0.
        strength: f32,
    },
}

impl BlobComponent {
    fn radius(&self) -> f64 {
        match *self {
            BlobComponent::Sphere { radius, .. } | BlobComponent::Cylinder { radius, .. } => {
                radius as f64
            }
        }
    }

    fn strength(&self) -> f64 {
        match *self {
            BlobComponent::Sphere { strength, .. } | BlobComponent::Cylinder { strength, .. } => {
                strength as f64
            }
        }
    }

    fn bounds(&self) -> Bounds3 {
        match *self {
            BlobComponent::Sphere { center, radius, .. } => {
                Bounds3::new(center - Vec3::splat(radius), center + Vec3::splat(radius))
            }
            BlobComponent::Cylinder { base, cap, radius, .. } => Bounds3::new(
                base.min(cap) - Vec3::splat(radius),
                base.max(cap) + Vec3::splat(radius),
            ),
        }
    }

    /// The point of the component's centre (point or segment) closest to `p`.
    fn closest(&self, p: DVec3) -> DVec3 {
        match *self {
            BlobComponent::Sphere { center, .. } => center.as_dvec3(),
            BlobComponent::Cylinder { base, cap, .. } => {
                let (a, b) = (base.as_dvec3(), cap.as_dvec3());
                let ab = b - a;
                let f = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
                a + ab * f
            }
        }
    }
}

/// A blob: the solid where the summed field of its components exceeds `threshold`.
#[derive(Clone, Debug, PartialEq)]
pub struct Blob {
    threshold: f64,
    components: Vec<BlobComponent>,
    bounds: Bounds3,
    anchor: DVec3,
}

/// A part of a component along a line: where it acts (`s0..s1`) and its field there as a
/// quartic in `s`.
#[derive(Clone, Copy, Debug)]
struct Part {
    s0: f64,
    s1: f64,
    c: [f64; 5],
    /// The squared distance along the line, `q[0] + q[1] s + q[2] s^2` (`q[2] >= 0`).
    q: [f64; 3],
    r2: f64,
    k: f64,
}

impl Part {
    /// The most this part's field reaches on `[a, b]` (within the part): at the least squared
    /// distance there, the vertex of the quadratic clamped into the interval; 0 for a
    /// negative component (it only lowers the sum).
    fn peak(&self, a: f64, b: f64) -> f64 {
        if self.k <= 0.0 {
            return 0.0;
        }
        let [c0, c1, c2] = self.q;
        let s = if c2 > 0.0 {
            (-c1 / (2.0 * c2)).clamp(a, b)
        } else if c1 > 0.0 {
            a
        } else {
            b
        };
        let u = (1.0 - (c0 + (c1 + c2 * s) * s) / self.r2).clamp(0.0, 1.0);
        self.k * u * u
    }
}

/// The interval of `s` where `c0 + c1 s + c2 s^2 < r2`, with `c2 >= 0`.
fn below(c0: f64, c1: f64, c2: f64, r2: f64) -> Option<(f64, f64)> {
    if c2 <= 1e-12 {
        // constant along the line (to rounding): everywhere or nowhere; the caller clips
        return (c0 < r2).then_some((f64::NEG_INFINITY, f64::INFINITY));
    }
    let (b, c) = (c1 / (2.0 * c2), (c0 - r2) / c2);
    let disc = b * b - c;
    if disc <= 0.0 {
        return None;
    }
    let q = disc.sqrt();
    Some((-b - q, -b + q))
}

/// The quartic `k (1 - q(s) / r2)^2` for the quadratic `q = c0 + c1 s + c2 s^2`.
fn field(k: f64, c0: f64, c1: f64, c2: f64, r2: f64) -> [f64; 5] {
    let (u0, u1, u2) = (1.0 - c0 / r2, -c1 / r2, -c2 / r2);
    [k * u0 * u0, k * 2.0 * u0 * u1, k * (u1 * u1 + 2.0 * u0 * u2), k * 2.0 * u1 * u2, k * u2 * u2]
}

impl Blob {
    /// The blob of `components` and `threshold` (> 0); `None` when the threshold or a
    /// component is not valid (radius <= 0, strength 0, a cylinder's ends equal, not finite),
    /// or no component has a positive strength (the blob would be empty).
    pub fn new(threshold: f32, components: Vec<BlobComponent>) -> Option<Self> {
        if !(threshold > 0.0 && threshold.is_finite()) {
            return None;
        }
        let mut bounds: Option<Bounds3> = None;
        for c in &components {
            let (r, k) = (c.radius(), c.strength());
            let ends_ok = match *c {
                BlobComponent::Sphere { center, .. } => center.is_finite(),
                BlobComponent::Cylinder { base, cap, .. } => {
                    base.is_finite() && cap.is_finite() && base != cap
                }
            };
            if !(r > 0.0 && r.is_finite() && k != 0.0 && k.is_finite() && ends_ok) {
                return None;
            }
            // only positive components can lift the field above the threshold
            if k > 0.0 {
                let b = c.bounds();
                bounds = Some(bounds.map_or(b, |a| a.union(b)));
            }
        }
        let bounds = bounds?;
        let anchor = (0.5 * (bounds.min + bounds.max)).as_dvec3();
        Some(Blob { threshold: threshold as f64, components, bounds, anchor })
    }

    /// The threshold, > 0.
    pub fn threshold(&self) -> f32 {
        self.threshold as f32
    }

    /// The components.
    pub fn components(&self) -> &[BlobComponent] {
        &self.components
    }

    /// World-space bounds: those of the components of positive strength.
    pub fn bounds(&self) -> Bounds3 {
        self.bounds
    }

    /// The summed field at `p`.
    pub fn density(&self, p: DVec3) -> f64 {
        self.components
            .iter()
            .map(|c| {
                let (r2, d2) = (c.radius() * c.radius(), (p - c.closest(p)).length_squared());
                if d2 < r2 {
                    let u = 1.0 - d2 / r2;
                    c.strength() * u * u
                } else {
                    0.0
                }
            })
            .sum()
    }

    /// The parts of every component along `line`, in `s` (relative to the anchor).
    fn parts(&self, line: &Line, out: &mut Vec<Part>) {
        let anchor = self.anchor;
        let sphere = |center: DVec3, r2: f64, k: f64, clip: (f64, f64), out: &mut Vec<Part>| {
            let w = line.p - center;
            let (c0, c1) = (w.length_squared(), 2.0 * w.dot(line.dir));
            if let Some((a, b)) = below(c0, c1, 1.0, r2) {
                let (a, b) = (a.max(clip.0), b.min(clip.1));
                if a < b {
                    let c = field(k, c0, c1, 1.0, r2);
                    out.push(Part { s0: a, s1: b, c, q: [c0, c1, 1.0], r2, k });
                }
            }
        };
        let all = (f64::NEG_INFINITY, f64::INFINITY);
        for comp in &self.components {
            let (r, k) = (comp.radius(), comp.strength());
            let r2 = r * r;
            match *comp {
                BlobComponent::Sphere { center, .. } => {
                    sphere(center.as_dvec3() - anchor, r2, k, all, out)
                }
                BlobComponent::Cylinder { base, cap, .. } => {
                    let (a, b) = (base.as_dvec3() - anchor, cap.as_dvec3() - anchor);
                    let h = (b - a).length();
                    let axis = (b - a) / h;
                    let w = line.p - a;
                    // the height along the axis, z0 + z1 s; the tube is 0 <= z <= h
                    let (z0, z1) = (w.dot(axis), line.dir.dot(axis));
                    let (below_a, above_b, tube) = if z1.abs() > 0.0 {
                        let (sa, sb) = (-z0 / z1, (h - z0) / z1);
                        let (lo, hi) = (sa.min(sb), sa.max(sb));
                        // the end sphere at `base` acts where z < 0, the one at `cap` where z > h
                        let (at_a, at_b) = if z1 > 0.0 {
                            ((f64::NEG_INFINITY, lo), (hi, f64::INFINITY))
                        } else {
                            ((hi, f64::INFINITY), (f64::NEG_INFINITY, lo))
                        };
                        (Some(at_a), Some(at_b), Some((lo, hi)))
                    } else if z0 < 0.0 {
                        (Some(all), None, None)
                    } else if z0 > h {
                        (None, Some(all), None)
                    } else {
                        (None, None, Some(all))
                    };
                    if let Some(clip) = below_a {
                        sphere(a, r2, k, clip, out);
                    }
                    if let Some(clip) = above_b {
                        sphere(b, r2, k, clip, out);
                    }
                    if let Some(clip) = tube {
                        // the squared distance from the axis line: |w + s d|^2 - (z0 + z1 s)^2
                        let c0 = w.length_squared() - z0 * z0;
                        let c1 = 2.0 * (w.dot(line.dir) - z0 * z1);
                        let c2 = (1.0 - z1 * z1).max(0.0);
                        if let Some((s0, s1)) = below(c0, c1, c2, r2) {
                            let (s0, s1) = (s0.max(clip.0), s1.min(clip.1));
                            if s0 < s1 {
                                let c = field(k, c0, c1, c2, r2);
                                out.push(Part { s0, s1, c, q: [c0, c1, c2], r2, k });
                            }
                        }
                    }
                }
            }
        }
    }

    /// The crossings in ray parameters `(lo, hi)`, ascending, as ray parameters, into `out`.
    fn roots(&self, ray: &Ray, lo: f64, hi: f64, out: &mut LineRoots) {
        let Some(line) = Line::new(ray, self.anchor) else { return };
        let (bmin, bmax) = (self.bounds.min.as_dvec3(), self.bounds.max.as_dvec3());
        let pad = 1e-6 * (bmax - bmin).max_element();
        let Some(span) = line.box_interval(bmin - self.anchor - pad, bmax - self.anchor + pad)
        else {
            return;
        };
        let Some((s0, s1)) = line.clip(span, lo, hi) else { return };
        let mut parts = Vec::with_capacity(2 * self.components.len());
        self.parts(&line, &mut parts);
        let mut ends: Vec<f64> =
            parts.iter().flat_map(|p| [p.s0, p.s1]).filter(|&s| s > s0 && s < s1).collect();
        ends.push(s0);
        ends.push(s1);
        ends.sort_unstable_by(f64::total_cmp);
        ends.dedup();
        for w in ends.windows(2) {
            let (a, b) = (w[0], w[1]);
            let mid = 0.5 * (a + b);
            let active = || parts.iter().filter(|p| p.s0 <= mid && p.s1 >= mid);
            // the sum of the parts' peaks bounds the field here: below the threshold (by a
            // margin over rounding), the interval holds no crossing and needs no roots
            let peak: f64 = active().map(|p| p.peak(a, b)).sum();
            if peak < self.threshold * (1.0 - 1e-9) {
                continue;
            }
            let mut c = [-self.threshold, 0.0, 0.0, 0.0, 0.0];
            for p in active() {
                for (ci, pi) in c.iter_mut().zip(p.c) {
                    *ci += pi;
                }
            }
            let (r, n) = roots_in(&c, a, b);
            for &s in &r[..n] {
                if !out.push(line.t_of(s) as f32) {
                    return;
                }
            }
        }
    }

    /// Every parameter `t` (any sign) at which the ray's infinite line crosses the surface,
    /// ascending (up to [`super::MAX_LINE_ROOTS`]); a tangent line's touching point is left
    /// out.
    pub fn line_roots(&self, ray: &Ray) -> LineRoots {
        let mut out = LineRoots::EMPTY;
        self.roots(ray, f64::NEG_INFINITY, f64::INFINITY, &mut out);
        out
    }

    /// The closest hit in `(0, t_max)`.
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<f32> {
        let mut out = LineRoots::EMPTY;
        self.roots(ray, 0.0, t_max as f64, &mut out);
        out.iter().copied().find(|&t| t > 0.0 && t < t_max)
    }

    /// How many times the segment `(0, t_max)` of the ray crosses the surface.
    pub fn crossings(&self, ray: &Ray, t_max: f32) -> u32 {
        let mut out = LineRoots::EMPTY;
        self.roots(ray, 0.0, t_max as f64, &mut out);
        out.iter().filter(|&&t| t > 0.0 && t < t_max).count() as u32
    }

    /// Whether `p` lies inside: the field there exceeds the threshold.
    pub fn contains(&self, p: Vec3) -> bool {
        self.density(p.as_dvec3()) > self.threshold
    }

    /// The surface interaction at parameter `t`: the normal against the field's gradient,
    /// `sum 4 k / r^2 (1 - d^2 / r^2) (p - q)` over the components acting at `p` (q the
    /// closest point of the component's centre).
    pub fn interaction(&self, ray: &Ray, t: f32) -> SurfaceInteraction {
        let p = ray.at(t).as_dvec3();
        let mut g = DVec3::ZERO;
        for c in &self.components {
            let q = c.closest(p);
            let r2 = c.radius() * c.radius();
            let d2 = (p - q).length_squared();
            if d2 < r2 {
                g += (p - q) * (4.0 * c.strength() / r2 * (1.0 - d2 / r2));
            }
        }
        gradient_interaction(ray, t, g)
    }
}

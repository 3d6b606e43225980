//! POV-Ray's ways with lights, as measured on POV-Ray 3.7's own pictures (16-bit linear output
//! of a white plane, `ambient 0 diffuse 1`, seen straight on; see `povray_tests.rs` for the
//! measured values):
//!
//! - a spotlight's `tightness` multiplies its light by `cos^tightness` of the angle from the
//!   axis (the smooth step between `radius` and `falloff` is the one of [`super::Light::Spot`]);
//! - a `cylinder` light is a parallel beam: full within `radius` of the axis, a smooth step
//!   `3x^2 - 2x^3` of `x = (falloff - r) / (falloff - radius)` to 0 at `falloff`, times
//!   `(1 - r / falloff)^tightness`; it lights only what is in front of its plane;
//! - a `parallel` (and `cylinder`) light's shadow rays end on the plane through its position
//!   across its axis, and its fading counts the distance from that plane;
//! - an `area_light` (Sahne's `model = "povray"`) is shaded as a point light at its centre
//!   (direction, fading and a spotlight's cone are the centre's); only its shadow comes from
//!   its `nu x nv` points,
//!   which lie on the lattice through its edges (`-u/2 .. u/2` in `nu - 1` steps) and weigh
//!   as the trapezoid rule over it (a corner `1 / (4 (nu - 1) (nv - 1))`);
//! - `circular` moves each lattice point radially onto the ellipse inscribed in the
//!   parallelogram: `(x, y)` in `[-1, 1]^2` to `(x, y) max(|x|, |y|) / |(x, y)|`;
//! - a jittered lattice point moves at random by up to half a lattice step each way, kept
//!   within the area;
//! - `orient` turns the area across the direction from the shaded point to the centre.

use glam::Vec3;

use super::{faded, point_sample, smoothstep, spot_falloff, Falloff, LightSample};
use crate::math::Rgb;
use crate::sampler::Rng;

/// The cylinder of a POV-Ray `cylinder` light, distances from its axis in scene units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Beam {
    /// Full light within this distance of the axis, >= 0.
    pub radius: f32,
    /// No light beyond this distance, >= `radius` and > 0.
    pub falloff: f32,
    /// The exponent of `(1 - r / falloff)`, >= 0 (0: none).
    pub tightness: f32,
}

impl Beam {
    /// The fraction of the light at distance `r` (>= 0) from the axis.
    #[inline]
    pub fn factor(&self, r: f32) -> f32 {
        if r >= self.falloff {
            return 0.0;
        }
        let edge = if r <= self.radius {
            1.0
        } else {
            smoothstep((self.falloff - r) / (self.falloff - self.radius))
        };
        if self.tightness == 0.0 {
            edge
        } else {
            edge * crate::math::powf(1.0 - r / self.falloff, self.tightness)
        }
    }
}

/// A spotlight's cone on an area light (POV-Ray's area spotlight), judged from the centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpotCone {
    /// Unit vector along the cone's axis, away from the light.
    pub axis: Vec3,
    /// Cosine of the half-angle of the full cone (POV-Ray's `falloff`).
    pub cos_outer: f32,
    /// Cosine of the half-angle of full light (POV-Ray's `radius`).
    pub cos_inner: f32,
    /// POV-Ray's `tightness` (0: none).
    pub tightness: f32,
}

impl SpotCone {
    /// The fraction of the light sent along the unit direction `d` (away from the light).
    #[inline]
    pub fn factor(&self, d: Vec3) -> f32 {
        let cos = d.dot(self.axis);
        spot_falloff(cos, self.cos_outer, self.cos_inner) * tight(cos, self.tightness)
    }
}

/// The options of an area light beyond Sahne's plain one: POV-Ray's model, and its
/// `circular`, `orient`, `jitter`, spotlight cone and fading (see the module's docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AreaOptions {
    /// POV-Ray's model: shaded from the centre (direction, cone and fading), shadowed by the
    /// edge lattice with trapezoid weights. Otherwise Sahne's: one point in each of the
    /// `nu x nv` cells, each shading by itself (its direction, and the cone and fading seen
    /// from it), with `1 / (nu nv)` of the light.
    pub povray: bool,
    /// The points mapped onto the ellipse inscribed in the parallelogram.
    pub circular: bool,
    /// The area turned to face each shaded point (POV-Ray asks for `circular` and edges of
    /// one length with it; the lengths of `u` and `v` are kept).
    pub orient: bool,
    /// Each point moved at random: within its cell (Sahne's), or within half a lattice step
    /// each way, kept in the area (POV-Ray's). Without, Sahne's points are the cells' centres.
    pub jitter: bool,
    /// A spotlight's cone (POV-Ray's area spotlight).
    pub cone: Option<SpotCone>,
    /// Fall-off with the distance.
    pub falloff: Falloff,
    /// POV-Ray's `adaptive` level (POV-Ray's model only): the shadow is sampled by blocks of
    /// the lattice, starting from its four corners, each block split in four (down to single
    /// cells) while it is coarser than this level or its corners disagree (see
    /// [`Adaptive`]). `None`: every lattice point.
    pub adaptive: Option<u32>,
}

/// POV-Ray's adaptive sampling of an area light's shadow over its `nu x nv` lattice: a block
/// (at first the whole lattice) is shadowed as the mean of its four corners, unless it spans
/// more than one cell and either it is less than `level` splits deep or two of its corners'
/// light (the light's colour times the shadow) differ by more than [`Adaptive::THRESHOLD`]
/// (summed over the channels); then it is the mean of its halves or quarters, split at the
/// middle lattice line. Over a lattice of `2^k + 1` points split to single cells everywhere
/// this gives the trapezoid weights of the full lattice.
pub struct Adaptive {
    /// The lattice.
    pub n: (u32, u32),
    /// The level below which blocks are split whatever their corners.
    pub level: u32,
}

/// A block of the lattice still to do: its first and last columns and rows, its depth and
/// its weight.
type Block = (u32, u32, u32, u32, u32, f32);

/// The buffers of [`Adaptive::run`], kept by each thread between shading points.
#[derive(Default)]
struct Scratch {
    seen: Vec<Option<Rgb>>,
    weights: Vec<f32>,
    blocks: Vec<Block>,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::default();
}

impl Adaptive {
    /// How far two corners' light may differ (the sum of the channels' differences) for a
    /// block to be taken as their mean (POV-Ray's).
    pub const THRESHOLD: f32 = 0.1;

    /// Runs the sampling: `shadow(k)` is asked once for each lattice point `k = i + nu j` the
    /// blocks look at (the shadow's transmittance towards it; `color` times it is the light
    /// compared), then `weighed(k, w, shadow)` is told each such point's weight (all of them
    /// sum to 1). Returns the weighted mean of the shadows.
    pub fn run(
        &self,
        color: Rgb,
        mut shadow: impl FnMut(u32) -> Rgb,
        mut weighed: impl FnMut(u32, f32, Rgb),
    ) -> Rgb {
        SCRATCH.with(|cell| {
            // a nested run (none is expected: shadow rays do not shade) takes fresh buffers
            let mut fresh = Scratch::default();
            let mut held = cell.try_borrow_mut();
            let scratch = match held.as_deref_mut() {
                Ok(s) => s,
                Err(_) => &mut fresh,
            };
            let (nu, nv) = self.n;
            let count = (nu * nv) as usize;
            let Scratch { seen, weights, blocks } = scratch;
            seen.clear();
            seen.resize(count, None);
            weights.clear();
            weights.resize(count, 0.0);
            blocks.clear();
            blocks.push((0, nu - 1, 0, nv - 1, 0, 1.0));
            let mut at = |i: u32, j: u32| {
                *seen[(i + nu * j) as usize].get_or_insert_with(|| shadow(i + nu * j))
            };
            while let Some((i0, i1, j0, j1, depth, w)) = blocks.pop() {
                let corners = [(i0, j0), (i1, j0), (i0, j1), (i1, j1)];
                let light = corners.map(|(i, j)| color * at(i, j));
                let (split_u, split_v) = (i1 - i0 > 1, j1 - j0 > 1);
                let differ = || {
                    (0..4).any(|a| {
                        (a + 1..4).any(|b| {
                            let (x, y) = (light[a], light[b]);
                            (x.r - y.r).abs() + (x.g - y.g).abs() + (x.b - y.b).abs()
                                > Self::THRESHOLD
                        })
                    })
                };
                if (split_u || split_v) && (depth < self.level || differ()) {
                    let (im, jm) = ((i0 + i1) / 2, (j0 + j1) / 2);
                    let us: &[(u32, u32)] =
                        if split_u { &[(i0, im), (im, i1)] } else { &[(i0, i1)] };
                    let vs: &[(u32, u32)] =
                        if split_v { &[(j0, jm), (jm, j1)] } else { &[(j0, j1)] };
                    let part = w / (us.len() * vs.len()) as f32;
                    for &(a, b) in us {
                        for &(c, d) in vs {
                            blocks.push((a, b, c, d, depth + 1, part));
                        }
                    }
                } else {
                    for (i, j) in corners {
                        weights[(i + nu * j) as usize] += 0.25 * w;
                    }
                }
            }
            let mut mean = Rgb::BLACK;
            for (k, (s, &w)) in seen.iter().zip(weights.iter()).enumerate() {
                if let Some(s) = *s {
                    mean += s * w;
                    weighed(k as u32, w, s);
                }
            }
            mean
        })
    }
}

/// The trapezoid weight of lattice point `i` of `n`.
#[inline]
fn weight(i: u32, n: u32) -> f32 {
    if n == 1 {
        1.0
    } else if i == 0 || i == n - 1 {
        0.5 / (n - 1) as f32
    } else {
        1.0 / (n - 1) as f32
    }
}

/// The lattice coordinate in [-1, 1] of point `i` of `n` (0 for a single one).
#[inline]
fn lattice(i: u32, n: u32) -> f32 {
    if n == 1 {
        0.0
    } else {
        2.0 * i as f32 / (n - 1) as f32 - 1.0
    }
}

/// `(x, y)` of the square `[-1, 1]^2` moved radially onto the unit disc, the square's boundary
/// onto the circle (POV-Ray's `circular`, measured).
#[inline]
pub fn square_to_disc(x: f32, y: f32) -> (f32, f32) {
    let len = (x * x + y * y).sqrt();
    if len == 0.0 {
        return (0.0, 0.0);
    }
    let s = x.abs().max(y.abs()) / len;
    (x * s, y * s)
}

impl AreaOptions {
    /// The light from `center` (the light's, or a sample's) arriving at `p` (cone and
    /// fading), `None` when none does.
    #[inline]
    pub fn shade(&self, center: Vec3, intensity: Rgb, p: Vec3) -> Option<Rgb> {
        let d = center - p;
        let mut li = intensity;
        if let Some(cone) = self.cone {
            let f = cone.factor((-d).try_normalize()?);
            (f > 0.0).then_some(())?;
            li *= f;
        }
        Some(faded(li, self.falloff, d.length_squared()))
    }

    /// The edge vectors as seen from `p`: `u` and `v` themselves, or with `orient` two
    /// vectors of their lengths across the direction from `p` to `center`.
    #[inline]
    pub fn axes(&self, center: Vec3, u: Vec3, v: Vec3, p: Vec3) -> (Vec3, Vec3) {
        if !self.orient {
            return (u, v);
        }
        match (center - p).try_normalize() {
            Some(n) => {
                let (a, b) = n.any_orthonormal_pair();
                (a * u.length(), b * v.length())
            }
            None => (u, v),
        }
    }

    /// Sample `k` of the `n.0 x n.1` as seen from `p` (see the module's docs).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn sample(
        &self,
        center: Vec3,
        u: Vec3,
        v: Vec3,
        n: (u32, u32),
        intensity: Rgb,
        p: Vec3,
        k: u32,
        rng: &mut Rng,
    ) -> Option<LightSample> {
        let (nu, nv) = n;
        let (i, j) = (k % nu, k / nu);
        let (mut x, mut y, w);
        if self.povray {
            (x, y) = (lattice(i, nu), lattice(j, nv));
            if self.jitter {
                // one lattice step is 2 / (n - 1) of [-1, 1]; a single point moves over all
                // of it (kept within the area)
                let (su, sv) = (2.0 / (nu.max(2) - 1) as f32, 2.0 / (nv.max(2) - 1) as f32);
                x = (x + (rng.next_f32() - 0.5) * su).clamp(-1.0, 1.0);
                y = (y + (rng.next_f32() - 0.5) * sv).clamp(-1.0, 1.0);
            }
            w = weight(i, nu) * weight(j, nv);
        } else {
            let (a, b) = if self.jitter { (rng.next_f32(), rng.next_f32()) } else { (0.5, 0.5) };
            x = 2.0 * (i as f32 + a) / nu as f32 - 1.0;
            y = 2.0 * (j as f32 + b) / nv as f32 - 1.0;
            w = 1.0 / (nu * nv) as f32;
        }
        if self.circular {
            (x, y) = square_to_disc(x, y);
        }
        let (eu, ev) = self.axes(center, u, v, p);
        let q = center + 0.5 * x * eu + 0.5 * y * ev;
        let from = if self.povray { center } else { q };
        let li = self.shade(from, intensity * w, p)?;
        let wi = (from - p).try_normalize()?;
        Some(LightSample { point: Some(q), wi, li })
    }
}

/// `cos^tightness` (POV-Ray's spotlight `tightness`), 1 for a tightness of 0.
#[inline]
pub(super) fn tight(cos: f32, tightness: f32) -> f32 {
    if tightness == 0.0 {
        1.0
    } else {
        crate::math::powf(cos.max(0.0), tightness)
    }
}

/// A parallel or cylinder light seen from `p` (see [`super::Light::Parallel`]).
#[inline]
pub(super) fn parallel(
    position: Vec3,
    to_light: Vec3,
    beam: Option<Beam>,
    intensity: Rgb,
    falloff: Falloff,
    p: Vec3,
) -> Option<LightSample> {
    // how far the light's plane is in front of p, along the way to the light
    let along = (position - p).dot(to_light);
    let mut li = intensity;
    if let Some(b) = beam {
        (along > 0.0).then_some(())?;
        let r = ((p - position) + along * to_light).length();
        let f = b.factor(r);
        (f > 0.0).then_some(())?;
        li *= f;
    }
    li = faded(li, falloff, along * along);
    if along > 0.0 {
        let foot = p + along * to_light;
        let mut s = point_sample(foot, foot - p, li)?;
        // the direction exactly, not rebuilt from the foot
        s.wi = to_light;
        Some(s)
    } else {
        // behind the plane (a parallel light only): POV-Ray lights it, its shadow rays here
        // go on without end as a directional light's
        Some(LightSample { point: None, wi: to_light, li })
    }
}

#[cfg(test)]
#[path = "povray_tests.rs"]
mod tests;

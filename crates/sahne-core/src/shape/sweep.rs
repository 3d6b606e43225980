//! What the swept solids ([`super::Sor`], [`super::Lathe`], [`super::Prism`]) share: the ray
//! set up in f64 near the shape, and the list of every crossing of the ray's line with the
//! surface, each with the part it lies on. `intersect`, `crossings`, `line_roots` and
//! `interaction` are all read from that one list, so they agree.

use glam::{DVec3, Vec3};

use super::LineRoots;
use crate::geometry::Ray;

/// Where on a swept surface a crossing lies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Part {
    /// The swept side: the curve segment and its parameter `s` in [0, 1].
    Side(u32, f64),
    /// The flat end at the lower height.
    Bottom,
    /// The flat end at the upper height.
    Top,
}

/// One crossing: the ray parameter, the part, and whether the part is drawn (a lathe's
/// implied end discs and an open shape's ends bound the solid without being drawn).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Crossing {
    pub t: f64,
    pub part: Part,
    pub drawn: bool,
}

/// The most crossings kept for one line; past it the farthest from the ray's origin are
/// dropped (the crossings come per segment, not in order, so the list keeps the nearest).
const CAP: usize = 64;

/// Every crossing of a line with a swept surface, in the ray's own parameter.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Crossings {
    c: [Crossing; CAP],
    n: usize,
}

/// A swept solid (sor, lathe, prism): from every crossing of a line with its closed surface
/// follow the line's roots, the nearest hit and the number of crossings.
pub(crate) trait Swept {
    /// Every crossing of the line of `ray` with the closed surface (the implied end discs and
    /// an open shape's ends included, not drawn), ascending.
    fn crossings_of(&self, ray: &Ray) -> Crossings;

    /// Every parameter `t` (any sign) at which the line crosses the closed surface, ascending.
    fn line_roots(&self, ray: &Ray) -> LineRoots {
        self.crossings_of(ray).line_roots()
    }

    /// The closest hit on the drawn surface in `(0, t_max)`.
    fn intersect(&self, ray: &Ray, t_max: f32) -> Option<f32> {
        self.crossings_of(ray).drawn_in(t_max).next()
    }

    /// How many times the segment `(0, t_max)` of the ray crosses the drawn surface.
    fn crossings(&self, ray: &Ray, t_max: f32) -> u32 {
        self.crossings_of(ray).drawn_in(t_max).count() as u32
    }
}

impl Crossings {
    pub fn new() -> Self {
        Crossings { c: [Crossing { t: 0.0, part: Part::Bottom, drawn: false }; CAP], n: 0 }
    }

    pub fn push(&mut self, t: f64, part: Part, drawn: bool) {
        if !t.is_finite() {
            return;
        }
        let c = Crossing { t, part, drawn };
        if self.n < CAP {
            self.c[self.n] = c;
            self.n += 1;
            return;
        }
        // full: the new crossing replaces the farthest one if it is nearer
        let far = |x: &Crossing| x.t.abs();
        let worst = (0..CAP).max_by(|&i, &j| far(&self.c[i]).total_cmp(&far(&self.c[j])));
        match worst {
            Some(w) if far(&self.c[w]) > t.abs() => self.c[w] = c,
            _ => {}
        }
    }

    /// Sorts by `t`.
    pub fn sort(&mut self) {
        self.c[..self.n].sort_unstable_by(|a, b| a.t.total_cmp(&b.t));
    }

    pub fn as_slice(&self) -> &[Crossing] {
        &self.c[..self.n]
    }

    /// The crossings of the closed solid (drawn or not) as line roots.
    pub fn line_roots(&self) -> LineRoots {
        LineRoots::from_f64(self.as_slice().iter().map(|c| c.t))
    }

    /// The drawn crossings in `(0, t_max)`, as f32 ray parameters.
    pub fn drawn_in(&self, t_max: f32) -> impl Iterator<Item = f32> + '_ {
        self.as_slice()
            .iter()
            .filter(|c| c.drawn)
            .map(|c| c.t as f32)
            .filter(move |&t| t > 0.0 && t < t_max)
    }

    /// The crossing nearest to `t`, with its index in the sorted list.
    pub fn nearest(&self, t: f32) -> Option<(usize, Crossing)> {
        let t = t as f64;
        self.as_slice()
            .iter()
            .copied()
            .enumerate()
            .filter(|(_, c)| c.drawn)
            .min_by(|a, b| (a.1.t - t).abs().total_cmp(&(b.1.t - t).abs()))
    }
}

/// A ray in f64 in a shape's own space, restarted from the point of its line nearest to the
/// shape's centre with a unit direction, so that the polynomials along it have the size of
/// the shape and not of the origin's distance (a far camera loses no digits).
#[derive(Clone, Copy, Debug)]
pub(crate) struct LocalRay {
    /// The restart point, shape space.
    pub p: DVec3,
    /// The unit direction.
    pub d: DVec3,
    shift: f64,
    len: f64,
}

impl LocalRay {
    /// `None` for a zero or non-finite direction.
    pub fn new(ray: &Ray, center: DVec3) -> Option<Self> {
        let o = ray.origin.as_dvec3();
        let d = ray.dir.as_dvec3();
        let len = d.length();
        if !(len > 0.0 && len.is_finite() && o.is_finite()) {
            return None;
        }
        let shift = -(o - center).dot(d) / (len * len);
        Some(LocalRay { p: o + d * shift, d: d / len, shift, len })
    }

    /// The original ray's parameter of the distance `u` from the restart point.
    #[inline]
    pub fn t(&self, u: f64) -> f64 {
        self.shift + u / self.len
    }

    /// The range of `u` in which the line is inside the box `[lo, hi]`, widened by a hair so
    /// that roots on the box's faces stay in; `None` when the line misses it.
    pub fn box_range(&self, lo: DVec3, hi: DVec3) -> Option<(f64, f64)> {
        let (mut u0, mut u1) = (f64::NEG_INFINITY, f64::INFINITY);
        for i in 0..3 {
            if self.d[i] == 0.0 {
                if self.p[i] < lo[i] || self.p[i] > hi[i] {
                    return None;
                }
                continue;
            }
            let (a, b) = ((lo[i] - self.p[i]) / self.d[i], (hi[i] - self.p[i]) / self.d[i]);
            u0 = u0.max(a.min(b));
            u1 = u1.min(a.max(b));
        }
        let pad = 1e-9 * (hi - lo).max_element().max(1e-30);
        (u0 <= u1 && u0.is_finite() && u1.is_finite()).then_some((u0 - pad, u1 + pad))
    }
}

/// The unit `dpdu` of a surface of revolution about +y at `p` with normal `n`: the direction
/// of growing angle `u` (from +x towards -z, as on spheres), made orthogonal to `n`.
pub(crate) fn around_y(p: Vec3, n: Vec3) -> Vec3 {
    let t = Vec3::new(p.z, 0.0, -p.x);
    let t = t - n * n.dot(t);
    t.try_normalize().unwrap_or_else(|| n.any_orthonormal_vector())
}

/// The angle of `p` about +y over 2 pi, in [0, 1), from +x towards -z.
pub(crate) fn turn_of(p: Vec3) -> f32 {
    let a = (-p.z).atan2(p.x) / std::f32::consts::TAU;
    if a < 0.0 {
        a + 1.0
    } else {
        a
    }
}

/// The product of a polynomial (constant term first, `deg` its degree) and `a + b x`, in
/// place; `c` must have room for one more term.
pub(crate) fn mul_linear(c: &mut [f64], deg: usize, a: f64, b: f64) {
    c[deg + 1] = 0.0;
    for k in (0..=deg).rev() {
        c[k + 1] += b * c[k];
        c[k] *= a;
    }
}

/// The product of two polynomials (constant term first).
pub(crate) fn mul(a: &[f64], b: &[f64], out: &mut [f64]) {
    out.iter_mut().for_each(|x| *x = 0.0);
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomial_products_expand_as_by_hand() {
        // (1 + 2x)(3 - x) = 3 + 5x - 2x^2
        let mut c = [1.0, 2.0, 0.0];
        mul_linear(&mut c, 1, 3.0, -1.0);
        assert_eq!(c, [3.0, 5.0, -2.0]);
        let mut out = [0.0; 4];
        mul(&[1.0, 1.0], &[1.0, 0.0, 1.0], &mut out);
        assert_eq!(out, [1.0, 1.0, 1.0, 1.0]);
    }

    #[test]
    fn a_full_list_keeps_the_nearest_crossings() {
        let mut c = Crossings::new();
        for i in (0..CAP as i32 + 10).rev() {
            c.push(i as f64, Part::Top, true);
        }
        c.sort();
        assert_eq!(c.as_slice().len(), CAP);
        assert_eq!((c.as_slice()[0].t, c.as_slice()[CAP - 1].t), (0.0, (CAP - 1) as f64));
    }

    #[test]
    fn a_local_ray_restarts_near_the_centre_and_maps_back() {
        let r = Ray::new(Vec3::new(-100.0, 1.0, 0.0), Vec3::new(2.0, 0.0, 0.0));
        let l = LocalRay::new(&r, DVec3::ZERO).unwrap();
        assert_eq!(l.p, DVec3::new(0.0, 1.0, 0.0));
        assert_eq!(l.t(4.0), 52.0);
        let (u0, u1) = l.box_range(DVec3::splat(-2.0), DVec3::splat(2.0)).unwrap();
        assert!((u0 + 2.0).abs() < 1e-6 && (u1 - 2.0).abs() < 1e-6);
        assert!(l.box_range(DVec3::splat(2.0), DVec3::splat(3.0)).is_none());
    }
}

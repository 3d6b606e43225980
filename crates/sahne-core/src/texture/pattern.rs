//! Solid patterns: a colour from a function of the point in 3D, as POV-Ray's pattern pigments
//! make it (POV-Ray 3.7 manual, section 3.5.11, "Patterns"). The point is taken into the
//! pattern's own space (its transform, and the object's, undone), the pattern gives a value,
//! frequency, phase and a wave shape it, and a colour map turns it into a colour; the
//! checker gives one of a list of colours instead.
//!
//! The patterns' formulas in pattern space, (x, y, z) and r = |p| (POV-Ray's left-handed
//! axes, as the reader keeps them there):
//! gradient `p . a / |a|`; onion `r`; spherical `max(0, 1 - r)`; cylindrical
//! `max(0, 1 - sqrt(x^2 + z^2))`; boxed `max(0, 1 - max(|x|, |y|, |z|))`; planar
//! `max(0, 1 - |y|)`; leopard `(sin x + sin y + sin z)^2 / 9`; wood `sqrt(x^2 + y^2)` and
//! marble `x` (both with the triangle wave by default); radial `atan2(x, z) / 2 pi + 3/4`;
//! spiral1 `sqrt(x^2 + y^2) + n atan2(y, x) / 2 pi + z + 1/4` for n arms (triangle wave by
//! default); spiral2 `T(r) - T(r + z + n atan2(-x, y) / 2 pi)` with `r = sqrt(x^2 + y^2)` and
//! T the triangle wave (itself triangle-waved by default). These were checked value by value against POV-Ray 3.7's pictures of each pattern
//! on a plane (a grey ramp from 0 to 1, read back from its PNG).
//!
//! The noise patterns (see [`super::noise`]) have POV-Ray's character, not its values: bozo
//! `noise(p)`; granite `min(1, sum_{i<6} |n(4 2^i p)| / 2^i)`; wrinkles `(sum_{i<10}
//! n(2^i p) / 2^i) / 2 + 1/2`; agate `(1 + sin(pi (z + 3 turbulence(p)))) / 2`; dents `noise(p)^3`;
//! crackle `min(1, F2 - F1)` of cellular noise; ripples and waves the mean of `(1 + cos(2 pi
//! d)) / 2` (waves: divided by `1 + d`) over ten centres in the unit cube, `d` the distance to
//! each. `n` is the signed noise. A turbulence warp ([`Turbulence`]) moves the point before
//! any pattern.

use glam::{Affine3A, Vec3};

use super::noise::{self, Octaves};
use crate::math::Rgb;

/// What a pattern computes at a point of its space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Pattern {
    /// Along a direction (unit vector).
    Gradient(Vec3),
    /// Concentric spheres.
    Onion,
    /// One at the centre, falling to 0 at distance 1.
    Spherical,
    /// One on the y axis, falling to 0 at distance 1.
    Cylindrical,
    /// One at the centre, falling to 0 on the faces of the cube of side 2.
    Boxed,
    /// One on the plane y = 0, falling to 0 at distance 1.
    Planar,
    /// Regular spots.
    Leopard,
    /// Concentric cylinders around the z axis.
    Wood,
    /// Bands along x.
    Marble,
    /// The angle around the y axis, in turns.
    Radial,
    /// A spiral around the z axis with this many arms.
    Spiral1(f32),
    /// Two spirals around the z axis winding against each other, with this many arms.
    Spiral2(f32),
    /// Cubes of side 1 alternating between two colours.
    Checker,
    /// Noise (POV-Ray's bozo, spotted, bumps).
    Bozo,
    /// Fractal noise of many fine octaves.
    Granite,
    /// Turbulent bands along z.
    Agate,
    /// Fractal noise of ten octaves.
    Wrinkles,
    /// Cubed noise: mostly low, with sharp rises.
    Dents,
    /// Cellular noise: the cells' borders.
    Crackle,
    /// Concentric rings around ten centres.
    Ripples,
    /// Rings around ten centres, fading with the distance.
    Waves,
    /// Hexagons of side 1 in the x-z plane, corners on the x axis, three colours: 0 for the
    /// one centred at the origin (POV-Ray's `hexagon`, measured on its pictures).
    Hexagon,
    /// Bricks of `size` with mortar of thickness `mortar` (0) between them (1): POV-Ray's
    /// `brick`, rows along y, every other row shifted by half a brick along x and the rows in
    /// between by half along z (measured on its pictures).
    Brick {
        /// A brick and its mortar, per axis.
        size: Vec3,
        /// The mortar's thickness.
        mortar: f32,
    },
}

/// The ten centres of ripples and waves: fixed points of the unit cube.
const CENTRES: [Vec3; 10] = [
    Vec3::new(0.52, 0.18, 0.83),
    Vec3::new(0.07, 0.64, 0.29),
    Vec3::new(0.91, 0.41, 0.11),
    Vec3::new(0.33, 0.97, 0.58),
    Vec3::new(0.68, 0.03, 0.47),
    Vec3::new(0.15, 0.36, 0.94),
    Vec3::new(0.79, 0.72, 0.66),
    Vec3::new(0.44, 0.55, 0.02),
    Vec3::new(0.26, 0.09, 0.38),
    Vec3::new(0.97, 0.88, 0.75),
];

/// A turbulence warp: the point moves by `amount` (per axis) times the vector turbulence of
/// its `octaves` before the pattern is computed (POV-Ray's `turbulence octaves omega lambda`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turbulence {
    /// The displacement's scale per axis.
    pub amount: Vec3,
    /// The octaves of the sum.
    pub octaves: Octaves,
}

impl Pattern {
    /// The pattern's own value at `p`, before frequency, phase and wave.
    pub fn value(&self, p: Vec3) -> f32 {
        use std::f32::consts::TAU;
        match *self {
            Pattern::Gradient(a) => p.dot(a),
            Pattern::Onion => p.length(),
            Pattern::Spherical => (1.0 - p.length()).max(0.0),
            Pattern::Cylindrical => (1.0 - (p.x * p.x + p.z * p.z).sqrt()).max(0.0),
            Pattern::Boxed => (1.0 - p.abs().max_element()).max(0.0),
            Pattern::Planar => (1.0 - p.y.abs()).max(0.0),
            Pattern::Leopard => {
                let s = p.x.sin() + p.y.sin() + p.z.sin();
                s * s / 9.0
            }
            Pattern::Wood => (p.x * p.x + p.y * p.y).sqrt(),
            Pattern::Marble => p.x,
            Pattern::Radial => p.x.atan2(p.z) / TAU + 0.75,
            Pattern::Spiral1(arms) => {
                (p.x * p.x + p.y * p.y).sqrt() + arms * p.y.atan2(p.x) / TAU + p.z + 0.25
            }
            Pattern::Spiral2(arms) => {
                let r = (p.x * p.x + p.y * p.y).sqrt();
                let turn = (-p.x).atan2(p.y) / TAU;
                let tri = |v: f32| Wave::Triangle.apply(v);
                tri(r) - tri(r + p.z + arms * turn)
            }
            Pattern::Checker => {
                // a point on a face belongs to the cube above it, as on the format's checker
                let q = (p + Vec3::splat(1e-6)).floor();
                ((q.x as i64 + q.y as i64 + q.z as i64).rem_euclid(2)) as f32
            }
            Pattern::Hexagon => hexagon(p.x, p.z),
            Pattern::Brick { size, mortar } => {
                let row = (p.y / size.y).floor();
                let odd = (row as i64).rem_euclid(2) == 1;
                let joint = |v: f32, s: f32| (v.rem_euclid(s)) >= s - mortar;
                let x = p.x + if odd { 0.5 * size.x } else { 0.0 };
                let z = p.z + if odd { 0.0 } else { 0.5 * size.z };
                let mortar = joint(p.y, size.y) || joint(x, size.x) || joint(z, size.z);
                if mortar {
                    0.0
                } else {
                    1.0
                }
            }
            Pattern::Bozo => noise::noise(p),
            Pattern::Granite => fractal(p * 4.0, 6),
            Pattern::Wrinkles => {
                let o = Octaves { octaves: 10, omega: 0.5, lambda: 2.0 };
                (0.5 + 0.5 * o.signed_sum(p)).clamp(0.0, 1.0)
            }
            Pattern::Agate => {
                let t = Octaves::default().turbulence(p);
                0.5 + 0.5 * (std::f32::consts::PI * (p.z + 3.0 * t)).sin()
            }
            Pattern::Dents => noise::noise(p).powi(3),
            Pattern::Crackle => {
                let (d1, d2) = noise::cells(p);
                (d2 - d1).min(1.0)
            }
            Pattern::Ripples | Pattern::Waves => {
                let fade = matches!(self, Pattern::Waves);
                let sum: f32 = CENTRES
                    .iter()
                    .map(|c| {
                        let d = (p - *c).length();
                        let ring = 0.5 + 0.5 * (TAU * d).cos();
                        if fade {
                            ring / (1.0 + d)
                        } else {
                            ring
                        }
                    })
                    .sum();
                sum / CENTRES.len() as f32
            }
        }
    }

    /// Whether the pattern is made of noise (its values are Sahne's, not POV-Ray's).
    pub fn is_noise(&self) -> bool {
        matches!(
            self,
            Pattern::Bozo
                | Pattern::Granite
                | Pattern::Agate
                | Pattern::Wrinkles
                | Pattern::Dents
                | Pattern::Crackle
        )
    }

    /// The wave a pattern takes when none is given: the triangle for wood, marble, spiral1
    /// and spiral2, the ramp for the others.
    pub fn default_wave(&self) -> Wave {
        match self {
            Pattern::Wood | Pattern::Marble | Pattern::Spiral1(_) | Pattern::Spiral2(_) => {
                Wave::Triangle
            }
            _ => Wave::Ramp,
        }
    }
}

/// The colour index (0, 1, 2) of the hexagon of side 1 around `(x, z)`: hexagons centred at
/// `(1.5 q, sqrt(3) (r + q / 2))` for integers q, r, coloured `(r - q) mod 3`.
fn hexagon(x: f32, z: f32) -> f32 {
    // axial coordinates, then the nearest hexagon by rounding in cube coordinates
    let q = x / 1.5;
    let r = z / 3f32.sqrt() - 0.5 * q;
    let s = -q - r;
    let (mut rq, mut rr, rs) = (q.round(), r.round(), s.round());
    let (dq, dr, ds) = ((rq - q).abs(), (rr - r).abs(), (rs - s).abs());
    if dq > dr && dq > ds {
        rq = -rr - rs;
    } else if dr > ds {
        rr = -rq - rs;
    }
    ((rr - rq) as i64).rem_euclid(3) as f32
}

/// `min(1, sum_{i < n} |signed_noise(2^i p)| / 2^i)`.
fn fractal(p: Vec3, n: u32) -> f32 {
    Octaves { octaves: n, omega: 0.5, lambda: 2.0 }.turbulence(p).min(1.0)
}

/// How a pattern's value, after frequency and phase, becomes a place in the colour map.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Wave {
    /// The fractional part: 0 up to 1, then 0 again.
    Ramp,
    /// Up from 0 to 1 and back down, once per unit.
    Triangle,
    /// `(1 + sin(2 pi v)) / 2`.
    Sine,
    /// `|sin(pi v)|`.
    Scallop,
    /// The ramp eased at both ends, `3 f^2 - 2 f^3`.
    Cubic,
    /// The ramp raised to a power.
    Poly(f32),
}

impl Wave {
    /// The wave at `v`.
    pub fn apply(self, v: f32) -> f32 {
        let f = v - v.floor();
        match self {
            Wave::Ramp => f,
            Wave::Triangle => {
                if f < 0.5 {
                    2.0 * f
                } else {
                    2.0 - 2.0 * f
                }
            }
            Wave::Sine => 0.5 + 0.5 * (std::f32::consts::TAU * v).sin(),
            Wave::Scallop => (std::f32::consts::PI * v).sin().abs(),
            Wave::Cubic => f * f * (3.0 - 2.0 * f),
            Wave::Poly(e) => f.powf(e),
        }
    }
}

/// A solid pattern's colour: where its space is, how its value is shaped and which colours it
/// takes.
#[derive(Clone, Debug, PartialEq)]
pub struct SolidPattern {
    /// What is computed.
    pub pattern: Pattern,
    /// From world space to the pattern's space.
    pub to_pattern: Affine3A,
    /// Shapes the value.
    pub wave: Wave,
    /// The value is multiplied by this, then `phase` is added, before the wave.
    pub frequency: f32,
    /// See `frequency`.
    pub phase: f32,
    /// The colours: a map for every pattern but the checker, a list of two for the checker.
    pub colors: Colors,
    /// A warp of the point before the pattern, if any.
    pub turbulence: Option<Turbulence>,
}

/// The colours a pattern takes.
#[derive(Clone, Debug, PartialEq)]
pub enum Colors {
    /// Values in [0, 1] ascending, each with its colour: between two entries the colour is
    /// interpolated linearly, below the first and above the last it is theirs. Two entries at
    /// one value make a sharp edge.
    Map(Vec<(f32, Rgb)>),
    /// One colour per value of a pattern of whole values (the checker's 0 and 1).
    List(Vec<Rgb>),
    /// As `Map`, with a texture per entry (POV-Ray's `pigment_map`): between two entries the
    /// colours of their textures at the point are interpolated.
    TextureMap(Vec<(f32, super::Texture)>),
    /// As `List`, with a texture per value (a checker of two patterns).
    TextureList(Vec<super::Texture>),
}

impl Colors {
    /// The colour at value `v` of world point `p` (where the entries' textures are read).
    pub fn at(&self, v: f32, p: Vec3) -> Rgb {
        match self {
            Colors::List(list) => list.get(whole(v, list.len())).copied().unwrap_or(Rgb::BLACK),
            Colors::Map(map) => match between(map, v, |e| e.0) {
                Some(((a, b), t)) => a.1 * (1.0 - t) + b.1 * t,
                None => Rgb::BLACK,
            },
            Colors::TextureList(list) => {
                list.get(whole(v, list.len())).map_or(Rgb::BLACK, |t| t.eval(p, glam::Vec2::ZERO))
            }
            Colors::TextureMap(map) => {
                let Some(((a, b), t)) = between(map, v, |e| e.0) else {
                    return Rgb::BLACK;
                };
                let ca = a.1.eval(p, glam::Vec2::ZERO);
                if t == 0.0 {
                    return ca;
                }
                ca * (1.0 - t) + b.1.eval(p, glam::Vec2::ZERO) * t
            }
        }
    }
}

/// The index of whole value `v` in a list of `len`, clamped to it.
fn whole(v: f32, len: usize) -> usize {
    (v.max(0.0) as usize).min(len.saturating_sub(1))
}

/// The entries of an ascending map around `v` and how far `v` is from the first to the second:
/// below the first entry and above the last, that entry twice; `None` for an empty map.
pub(crate) fn between<E>(map: &[E], v: f32, at: impl Fn(&E) -> f32) -> Option<((&E, &E), f32)> {
    let i = map.partition_point(|e| at(e) <= v);
    if i == 0 || i == map.len() {
        let e = map.get(i.saturating_sub(1))?;
        return Some(((e, e), 0.0));
    }
    let (a, b) = (&map[i - 1], &map[i]);
    let t = if at(b) > at(a) { (v - at(a)) / (at(b) - at(a)) } else { 1.0 };
    Some(((a, b), t))
}

impl SolidPattern {
    /// The colour at world point `p`.
    pub fn eval(&self, p: Vec3) -> Rgb {
        self.colors.at(self.shaped(self.to_pattern.transform_point3(p)), p)
    }

    /// The value at pattern-space point `q`, after frequency, phase and wave.
    #[inline]
    pub fn shaped(&self, q: Vec3) -> f32 {
        let q = match &self.turbulence {
            Some(t) => q + t.amount * t.octaves.vector_turbulence(q),
            None => q,
        };
        let v = self.pattern.value(q);
        match self.pattern {
            Pattern::Checker | Pattern::Hexagon | Pattern::Brick { .. } => v,
            _ => self.wave.apply(v * self.frequency + self.phase),
        }
    }
}

/// A solid pattern used as a bump map (POV-Ray's `normal { pattern amount }`): the shading
/// normal leans away from the direction in which the pattern's value grows.
///
/// With `g` the gradient of the shaped value in pattern space (central differences over
/// `BUMP_STEP`), turned into world space as a direction of the same length, the normal becomes
/// `normalize(n - BUMP_SCALE amount (g - (g . n) n))`. The lean does not depend on the
/// pattern's scale, and `BUMP_SCALE` is POV-Ray's: both were measured on its pictures of a plane
/// with `normal { gradient x, A }` under a light along the normal (`tan` of the lean is 0.134 A
/// at every scale) and from the side (the normal leans towards -x).
#[derive(Clone, Debug, PartialEq)]
pub struct SolidBump {
    /// The pattern (its colours are not used).
    pub pattern: SolidPattern,
    /// How far the normal leans.
    pub amount: f32,
    /// Pattern space to world, as directions: the inverse of the pattern's linear part.
    to_world: glam::Mat3A,
}

/// The lean of a bump per unit of amount and of gradient (POV-Ray's, measured).
pub const BUMP_SCALE: f32 = 0.134;
/// The step of the central differences, in pattern space: POV-Ray's default `accuracy`, so that
/// a wave's jump shows as the same thin line it draws there.
const BUMP_STEP: f32 = 0.02;

impl SolidBump {
    /// A bump of `pattern`, leaning by `amount`.
    pub fn new(pattern: SolidPattern, amount: f32) -> SolidBump {
        let to_world = pattern.to_pattern.matrix3.inverse();
        SolidBump { pattern, amount, to_world }
    }

    /// The unit normal `n` (outward) at world point `p`, perturbed.
    pub fn perturb(&self, n: Vec3, p: Vec3) -> Vec3 {
        let sp = &self.pattern;
        let q = sp.to_pattern.transform_point3(p);
        let d = |e: Vec3| (sp.shaped(q + e) - sp.shaped(q - e)) / (2.0 * BUMP_STEP);
        let g = Vec3::new(d(Vec3::X * BUMP_STEP), d(Vec3::Y * BUMP_STEP), d(Vec3::Z * BUMP_STEP));
        let len = g.length();
        if !(len > 0.0 && len.is_finite()) {
            return n;
        }
        let gw = (self.to_world * glam::Vec3A::from(g)).normalize_or_zero() * len;
        let gw = Vec3::from(gw);
        let t = gw - gw.dot(n) * n;
        (n - t * (BUMP_SCALE * self.amount)).normalize_or(n)
    }
}

/// Pattern `p` in world space, with its default wave and a map from black at 0 to white at 1
/// (the tests' pattern).
#[cfg(test)]
pub(crate) fn grey(p: Pattern) -> SolidPattern {
    SolidPattern {
        pattern: p,
        to_pattern: Affine3A::IDENTITY,
        wave: p.default_wave(),
        frequency: 1.0,
        phase: 0.0,
        colors: Colors::Map(vec![(0.0, Rgb::BLACK), (1.0, Rgb::WHITE)]),
        turbulence: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::Texture;
    use std::sync::Arc;

    #[test]
    fn a_gradient_ramps_along_its_axis_and_repeats() {
        let g = grey(Pattern::Gradient(Vec3::X));
        assert!((g.eval(Vec3::new(0.25, 7.0, -3.0)).r - 0.25).abs() < 1e-6);
        assert!((g.eval(Vec3::new(1.75, 0.0, 0.0)).r - 0.75).abs() < 1e-5);
        assert!((g.eval(Vec3::new(-0.25, 0.0, 0.0)).r - 0.75).abs() < 1e-6);
    }

    #[test]
    fn the_transform_moves_the_pattern() {
        let mut g = grey(Pattern::Onion);
        // a pattern scaled by 2 in the world: its space is the world halved
        g.to_pattern = Affine3A::from_scale(Vec3::splat(0.5));
        assert!((g.eval(Vec3::new(1.0, 0.0, 0.0)).r - 0.5).abs() < 1e-6);
    }

    #[test]
    fn frequency_and_phase_come_before_the_wave() {
        let mut g = grey(Pattern::Gradient(Vec3::X));
        g.frequency = 2.0;
        g.phase = 0.1;
        assert!((g.eval(Vec3::new(0.2, 0.0, 0.0)).r - 0.5).abs() < 1e-6);
        g.wave = Wave::Triangle;
        assert!((g.eval(Vec3::new(0.4, 0.0, 0.0)).r - 0.2).abs() < 1e-5);
    }

    #[test]
    fn a_map_interpolates_between_entries_and_keeps_its_ends() {
        let m = Colors::Map(vec![
            (0.2, Rgb::BLACK),
            (0.6, Rgb::new(1.0, 0.0, 0.0)),
            (0.6, Rgb::new(0.0, 0.0, 1.0)),
        ]);
        assert_eq!(m.at(0.0, Vec3::ZERO), Rgb::BLACK);
        assert!((m.at(0.4, Vec3::ZERO).r - 0.5).abs() < 1e-6);
        assert_eq!(m.at(0.7, Vec3::ZERO), Rgb::new(0.0, 0.0, 1.0));
        assert_eq!(m.at(0.59999, Vec3::ZERO).b, 0.0);
    }

    #[test]
    fn a_texture_map_blends_the_textures_of_its_entries_at_the_point() {
        let stripes = Texture::Pattern(Arc::new(grey(Pattern::Gradient(Vec3::Y))));
        let red = Texture::Constant(Rgb::new(1.0, 0.0, 0.0));
        let mut g = grey(Pattern::Gradient(Vec3::X));
        g.colors = Colors::TextureMap(vec![(0.0, red), (1.0, stripes)]);
        // x = 0.25 is a quarter of the way to the stripes, which are 0.5 grey at y = 0.5
        let c = g.eval(Vec3::new(0.25, 0.5, 0.0));
        assert!((c.r - 0.875).abs() < 1e-5 && (c.g - 0.125).abs() < 1e-5, "{c:?}");
        let mut list = grey(Pattern::Checker);
        list.colors = Colors::TextureList(vec![
            Texture::Constant(Rgb::WHITE),
            Texture::Pattern(Arc::new(g.clone())),
        ]);
        assert_eq!(list.eval(Vec3::new(0.5, 0.5, 0.5)), Rgb::WHITE);
        assert_eq!(list.eval(Vec3::new(1.5, 0.5, 0.5)), g.eval(Vec3::new(1.5, 0.5, 0.5)));
        assert_eq!(Colors::TextureMap(vec![]).at(0.5, Vec3::ZERO), Rgb::BLACK);
    }

    #[test]
    fn the_checker_alternates_cubes_of_side_one() {
        let mut c = grey(Pattern::Checker);
        c.colors = Colors::List(vec![Rgb::WHITE, Rgb::BLACK]);
        assert_eq!(c.eval(Vec3::new(0.5, 0.5, 0.5)), Rgb::WHITE);
        assert_eq!(c.eval(Vec3::new(1.5, 0.5, 0.5)), Rgb::BLACK);
        assert_eq!(c.eval(Vec3::new(-0.5, 0.5, 0.5)), Rgb::BLACK);
        assert_eq!(c.eval(Vec3::new(-0.5, -0.5, 0.5)), Rgb::WHITE);
    }

    #[test]
    fn spiral2_takes_the_values_read_off_povrays_pictures() {
        // POV-Ray 3.7, `plane { z, Z pigment { spiral2 N ramp_wave color_map { [0 rgb 0]
        // [1 rgb 1] } } }` seen along z, 16-bit linear PNGs: (x, y, z, arms, value)
        let read = [
            (0.894531, 0.003906, 0.0, 1.0, 0.5014),
            (1.089844, 0.003906, 0.0, 1.0, 0.8605),
            (0.347656, 0.589844, 0.0, 1.0, 0.8305),
            (-0.824219, -1.128906, 0.0, 1.0, 0.3903),
            (0.003906, -1.675781, 0.0, 1.0, 0.2961),
            (2.28125, -0.40625, 0.3, 1.0, 0.9561),
            (-2.09375, 2.71875, 0.3, 1.0, 0.5350),
            (2.28125, -0.40625, 0.0, 3.0, 0.6683),
            (-2.09375, 2.71875, 0.0, 3.0, 0.3528),
        ];
        for (x, y, z, arms, want) in read {
            let v = Wave::Ramp.apply(Pattern::Spiral2(arms).value(Vec3::new(x, y, z)));
            assert!((v - want).abs() < 2e-3, "({x}, {y}, {z}) arms {arms}: {v} != {want}");
        }
        assert_eq!(Pattern::Spiral2(5.0).default_wave(), Wave::Triangle);
    }

    #[test]
    fn bounded_patterns_fall_from_one_to_zero() {
        for p in [Pattern::Spherical, Pattern::Cylindrical, Pattern::Boxed, Pattern::Planar] {
            assert!((p.value(Vec3::ZERO) - 1.0).abs() < 1e-6, "{p:?}");
            assert_eq!(p.value(Vec3::splat(3.0)), 0.0, "{p:?}");
        }
        assert!((Pattern::Boxed.value(Vec3::new(0.5, -0.25, 0.1)) - 0.5).abs() < 1e-6);
    }

    #[test]
    fn a_bump_leans_the_normal_against_the_gradient_by_povrays_measure() {
        let mut pattern = grey(Pattern::Gradient(Vec3::X));
        for scale in [1.0, 4.0] {
            pattern.to_pattern = Affine3A::from_scale(Vec3::splat(1.0 / scale));
            let b = SolidBump::new(pattern.clone(), 2.0);
            let n = b.perturb(Vec3::Z, Vec3::new(0.3 * scale, 0.2, 0.0));
            // tan of the lean 0.134 * 2, towards -x, at any scale
            assert!((n.x / n.z + 0.268).abs() < 1e-3, "{n:?} at scale {scale}");
            assert!(n.y.abs() < 1e-6 && (n.length() - 1.0).abs() < 1e-5);
        }
    }

    #[test]
    fn waves_stay_in_zero_one() {
        for w in
            [Wave::Ramp, Wave::Triangle, Wave::Sine, Wave::Scallop, Wave::Cubic, Wave::Poly(2.0)]
        {
            for i in -50..50 {
                let v = w.apply(i as f32 * 0.137);
                assert!((0.0..=1.0).contains(&v), "{w:?} {v}");
            }
        }
    }

    #[test]
    fn noise_patterns_stay_in_the_unit_interval_and_vary() {
        let mut rng = crate::sampler::Rng::new(11, 2, 3);
        for p in [
            Pattern::Bozo,
            Pattern::Granite,
            Pattern::Agate,
            Pattern::Wrinkles,
            Pattern::Dents,
            Pattern::Crackle,
            Pattern::Ripples,
            Pattern::Waves,
        ] {
            let (mut lo, mut hi) = (f32::INFINITY, f32::NEG_INFINITY);
            for _ in 0..2000 {
                let q = Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 8.0 - 4.0;
                let v = p.value(q);
                assert!((0.0..=1.0).contains(&v), "{p:?} at {q}: {v}");
                (lo, hi) = (lo.min(v), hi.max(v));
            }
            assert!(hi - lo > 0.2, "{p:?} varies: {lo}..{hi}");
        }
    }

    #[test]
    fn hexagons_and_bricks_are_where_povray_draws_them() {
        // read from POV-Ray's pictures of the patterns on planes (see the module docs)
        let hex = |x: f32, z: f32| Pattern::Hexagon.value(Vec3::new(x, 5.0, z));
        assert_eq!(hex(0.0, 0.0), 0.0);
        assert_eq!(hex(0.95, 0.0), 0.0);
        assert_eq!(hex(0.0, 0.8), 0.0);
        assert_eq!(hex(0.0, 1.0), 1.0);
        assert_eq!(hex(0.0, -1.0), 2.0);
        assert_eq!(hex(1.5, 0.866), 2.0);
        assert_eq!(hex(1.5, -0.866), 1.0);
        assert_eq!(hex(-1.5, 2.6), 0.0);
        let brick = Pattern::Brick { size: Vec3::new(8.0, 3.0, 4.5), mortar: 0.5 };
        let b = |x: f32, y: f32, z: f32| brick.value(Vec3::new(x, y, z));
        assert_eq!(b(1.0, 1.0, 0.0), 1.0);
        // mortar: the top of a row, the end of a brick, the end along z
        assert_eq!(b(1.0, 2.7, 0.0), 0.0);
        assert_eq!(b(7.7, 1.0, 1.0), 0.0);
        assert_eq!(b(3.7, 1.0, 1.0), 1.0);
        // the next row is shifted by half a brick along x ...
        assert_eq!(b(3.7, 4.0, 1.0), 0.0);
        assert_eq!(b(7.7, 4.0, 1.0), 1.0);
        // ... and rows of the other parity by half along z
        assert_eq!(b(1.0, 4.0, 4.2), 0.0);
        assert_eq!(b(1.0, 1.0, 2.0), 0.0);
        assert_eq!(b(1.0, 1.0, 4.2), 1.0);
    }

    #[test]
    fn a_turbulence_warp_moves_the_point_before_the_pattern() {
        let mut warped = grey(Pattern::Gradient(Vec3::X));
        let q = Vec3::new(0.3, 0.4, 0.5);
        assert_eq!(warped.shaped(q), 0.3);
        let octaves = Octaves::default();
        warped.turbulence = Some(Turbulence { amount: Vec3::new(0.5, 0.0, 0.0), octaves });
        let want = 0.3 + 0.5 * octaves.vector_turbulence(q).x;
        assert!((warped.shaped(q) - want.rem_euclid(1.0)).abs() < 1e-6);
        assert_ne!(warped.shaped(q), 0.3);
    }
}

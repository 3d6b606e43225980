//! Light from infinitely far away, all around: an equirectangular (latitude-longitude) image
//! or a constant colour, importance-sampled by luminance times solid angle.
//!
//! The lookup convention is the scene format's ("The environment"): a unit direction `d` in
//! the environment's own frame looks up the image at
//! `u = 0.5 + atan2(d.z, d.x) / (2 pi)`, `v = 0.5 - asin(d.y) / pi`, `(0, 0)` being the
//! top-left corner: the image's centre lies towards +x, `u = 0.75` towards +z, the top row is
//! +y. With the polar angle `theta = pi v` from +y and `phi = 2 pi (u - 1/2)`,
//! `d = (sin theta cos phi, cos theta, sin theta sin phi)`.
//!
//! `rotate` turns the environment about +y by the right-hand rule (a positive angle turns +z
//! towards +x): what was seen towards a direction `d` is seen towards `R(rotate) d` afterwards,
//! with `R(a) (x, y, z) = (x cos a + z sin a, y, z cos a - x sin a)`.
//!
//! The radiance of a direction is the value of the texel it falls in (no filtering), so that
//! the light's sampling density, built over the same texels, is positive wherever the radiance
//! is and `radiance / pdf` is the same within a texel up to the `sin theta` of the point. A
//! filtered lookup would need a density that also covers the texels around each bright one.

mod studio;
#[cfg(test)]
mod tests;

use std::f32::consts::PI;
use std::sync::Arc;

use glam::{Vec2, Vec3};

use crate::film::Image;
use crate::math::Rgb;
use crate::sampling::Distribution2D;

/// One direction drawn from an [`Environment`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnvSample {
    /// Unit world direction towards the environment (the light travels along `-wi`).
    pub wi: Vec3,
    /// The radiance arriving from `wi`, intensity included: the value of the texel `wi` was
    /// drawn in, which is what [`Environment::radiance`] gives for `wi` (but for a `wi` on a
    /// texel's border, which rounding may put in the neighbour).
    pub radiance: Rgb,
    /// The density `wi` was drawn with, per steradian; > 0, and [`Environment::pdf`] of `wi`
    /// up to rounding.
    pub pdf: f32,
}

/// What the environment is made of.
#[derive(Clone, PartialEq)]
enum Source {
    /// The same radiance from every direction.
    Constant(Rgb),
    /// Texels (intensity applied, non-negative and finite) and their sampling distribution
    /// over (u, v): luminance times `sin theta` of the texel's row. Shared: an environment
    /// turned another way is a cheap copy.
    Image { image: Arc<Image>, distribution: Arc<Distribution2D> },
}

/// Light from infinitely far away, all around: an equirectangular (latitude-longitude) image,
/// or a constant colour, times `intensity`, turned by `rotate` about +y (right-hand rule).
/// See the module documentation for the lookup convention.
#[derive(Clone, PartialEq)]
pub struct Environment {
    source: Source,
    /// cos and sin of the rotation about +y.
    cos_rot: f32,
    sin_rot: f32,
    mean_luminance: f32,
    /// A solid pattern of the direction, and its intensity: the exact radiance (the image is
    /// its table, for sampling).
    pattern: Option<(Arc<crate::texture::SolidPattern>, f32)>,
}

impl std::fmt::Debug for Environment {
    // a summary: the texels of a 4k image are not worth printing
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let mut s = f.debug_struct("Environment");
        match &self.source {
            Source::Constant(c) => s.field("color", c),
            Source::Image { image, .. } => s.field("image", &(image.width, image.height)),
        };
        s.field("rotate_radians", &self.sin_rot.atan2(self.cos_rot))
            .field("mean_luminance", &self.mean_luminance)
            .finish()
    }
}

/// The luminance of linear Rec. 709 / sRGB primaries (ITU-R BT.709-6, item 3.3).
#[inline]
fn luminance(c: Rgb) -> f32 {
    0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b
}

/// A channel as the environment keeps it: finite and >= 0, else 0.
#[inline]
fn clean(x: f32) -> f32 {
    if x.is_finite() && x > 0.0 {
        x
    } else {
        0.0
    }
}

/// A colour with every channel [`clean`].
fn clean_rgb(c: Rgb) -> Rgb {
    Rgb::new(clean(c.r), clean(c.g), clean(c.b))
}

/// The image coordinates `(u, v)` in [0, 1]^2 of unit direction `d` in the environment's frame:
/// `u = 0.5 + atan2(d.z, d.x) / (2 pi)`, `v = 0.5 - asin(d.y) / pi` (the format's convention).
#[inline]
pub fn direction_to_uv(d: Vec3) -> Vec2 {
    let u = 0.5 + d.z.atan2(d.x) * (0.5 / PI);
    let v = 0.5 - d.y.clamp(-1.0, 1.0).asin() / PI;
    Vec2::new(u, v)
}

/// The unit direction in the environment's frame at image coordinates `uv`, the inverse of
/// [`direction_to_uv`]: polar angle `theta = pi v` from +y, `phi = 2 pi (u - 1/2)` from +x
/// towards +z.
#[inline]
pub fn uv_to_direction(uv: Vec2) -> Vec3 {
    let (sin_t, cos_t) = (PI * uv.y).sin_cos();
    let (sin_p, cos_p) = (2.0 * PI * (uv.x - 0.5)).sin_cos();
    Vec3::new(sin_t * cos_p, cos_t, sin_t * sin_p)
}

impl Environment {
    /// An environment from an equirectangular image of linear RGB radiance (row 0 at the top,
    /// +y), times `intensity`, turned by `rotate_radians` about +y. Negative, NaN or infinite
    /// texels (and intensities) count as 0; an image without texels is black everywhere.
    pub fn from_image(image: Image, intensity: f32, rotate_radians: f32) -> Environment {
        let (w, h) = (image.width as usize, image.height as usize);
        let scale = clean(intensity);
        let pixels: Vec<Rgb> = image.pixels.iter().map(|&p| clean_rgb(p * scale)).collect();
        let rotated = |source| Environment::rotated(source, rotate_radians);
        if w == 0 || h == 0 || pixels.len() != w * h {
            return rotated(Source::Constant(Rgb::BLACK));
        }
        // weights: luminance times sin(theta) at the row's centre (the row's solid angle per
        // texel, up to a constant); the mean over the sphere uses the exact solid angle
        let mut weights = Vec::with_capacity(w * h);
        let mut sum = 0.0f64;
        for (row, texels) in pixels.chunks_exact(w).enumerate() {
            let sin_theta = (PI * (row as f32 + 0.5) / h as f32).sin();
            let (t0, t1) = (row as f64 / h as f64, (row + 1) as f64 / h as f64);
            let band = (std::f64::consts::PI * t0).cos() - (std::f64::consts::PI * t1).cos();
            let mut row_sum = 0.0f64;
            for &p in texels {
                let l = luminance(p);
                weights.push(l * sin_theta);
                row_sum += l as f64;
            }
            sum += row_sum * band;
        }
        // sum of L * texel solid angle (2 pi / w * band) over 4 pi
        let mean = (sum / (2.0 * w as f64)) as f32;
        let Some(distribution) = Distribution2D::new(&weights, w, h) else {
            return rotated(Source::Constant(Rgb::BLACK));
        };
        let image = Image { width: image.width, height: image.height, pixels };
        let (image, distribution) = (Arc::new(image), Arc::new(distribution));
        let mut env = rotated(Source::Image { image, distribution });
        env.mean_luminance = mean;
        env
    }

    /// The same radiance `color` from every direction (uniform sampling: pdf `1 / (4 pi)`).
    /// Negative or non-finite channels count as 0.
    pub fn constant(color: Rgb) -> Environment {
        Environment::rotated(Source::Constant(clean_rgb(color)), 0.0)
    }

    /// The same light turned by `rotate_radians` about +y instead (its texels and their
    /// distribution are shared, not copied).
    pub fn turned(&self, rotate_radians: f32) -> Environment {
        let a = if rotate_radians.is_finite() { rotate_radians } else { 0.0 };
        let (sin_rot, cos_rot) = a.sin_cos();
        Environment { cos_rot, sin_rot, ..self.clone() }
    }

    fn rotated(source: Source, rotate_radians: f32) -> Environment {
        let a = if rotate_radians.is_finite() { rotate_radians } else { 0.0 };
        let mean_luminance = match &source {
            Source::Constant(c) => luminance(*c),
            Source::Image { .. } => 0.0,
        };
        let (sin_rot, cos_rot) = a.sin_cos();
        Environment { source, cos_rot, sin_rot, mean_luminance, pattern: None }
    }

    /// A sky whose colour in direction `d` is the solid pattern at the point `d` of the unit
    /// sphere (POV-Ray's `sky_sphere`), times `intensity`, turned by `rotate_radians` about +y.
    /// The radiance is the pattern's, exactly; sampling draws from its table of `width x
    /// width / 2` texels, and the pdf is that table's.
    pub fn from_pattern(
        pattern: Arc<crate::texture::SolidPattern>,
        intensity: f32,
        rotate_radians: f32,
        width: u32,
    ) -> Environment {
        let (w, h) = (width.max(2), (width / 2).max(1));
        let mut pixels = Vec::with_capacity((w * h) as usize);
        for y in 0..h {
            for x in 0..w {
                let uv = Vec2::new((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32);
                pixels.push(pattern.eval(uv_to_direction(uv)));
            }
        }
        let mut env = Environment::from_image(
            Image { width: w, height: h, pixels },
            intensity,
            rotate_radians,
        );
        env.pattern = Some((pattern, clean(intensity)));
        env
    }

    /// The image behind the environment (intensity applied), or `None` for a constant colour.
    pub fn image(&self) -> Option<&Image> {
        match &self.source {
            Source::Image { image, .. } => Some(image),
            Source::Constant(_) => None,
        }
    }

    /// World direction to the environment's frame: `R(-rotate)`.
    #[inline]
    fn to_local(&self, d: Vec3) -> Vec3 {
        let (c, s) = (self.cos_rot, self.sin_rot);
        Vec3::new(c * d.x - s * d.z, d.y, s * d.x + c * d.z)
    }

    /// The environment's frame to world: `R(rotate)`.
    #[inline]
    fn to_world(&self, d: Vec3) -> Vec3 {
        let (c, s) = (self.cos_rot, self.sin_rot);
        Vec3::new(c * d.x + s * d.z, d.y, c * d.z - s * d.x)
    }

    /// The texel `[column, row]` holding image coordinates `uv` (clamped to the image).
    #[inline]
    fn texel_of(image: &Image, uv: Vec2) -> [usize; 2] {
        // `as usize` saturates: NaN and negatives give 0
        let x = ((uv.x * image.width as f32) as usize).min(image.width as usize - 1);
        let y = ((uv.y * image.height as f32) as usize).min(image.height as usize - 1);
        [x, y]
    }

    /// Radiance arriving from unit world direction `dir` (the light travels along `-dir`).
    #[inline]
    pub fn radiance(&self, dir: Vec3) -> Rgb {
        if let Some((p, k)) = &self.pattern {
            return clean_rgb(p.eval(self.to_local(dir)) * *k);
        }
        match &self.source {
            Source::Constant(c) => *c,
            Source::Image { image, .. } => {
                let [x, y] = Environment::texel_of(image, direction_to_uv(self.to_local(dir)));
                image.pixels[y * image.width as usize + x]
            }
        }
    }

    /// A direction drawn in proportion to luminance x solid angle of each texel (importance
    /// sampling; uniform on the sphere for a constant colour), from two uniform numbers in
    /// [0, 1). `None` only when the drawn point falls exactly on a pole (density undefined).
    ///
    /// Density: with `p(u, v)` from the 2D distribution, `pdf = p(u, v) / (2 pi^2 sin theta)`,
    /// as `d omega = sin theta d theta d phi = 2 pi^2 sin theta du dv` (Pharr, Jakob and
    /// Humphreys, "Physically Based Rendering", 3rd ed., section 14.2.4).
    #[inline]
    pub fn sample(&self, u: Vec2) -> Option<EnvSample> {
        match &self.source {
            Source::Constant(c) => {
                // uniform on the sphere: y uniform in [-1, 1] (Archimedes), phi uniform
                let y = 1.0 - 2.0 * u.x;
                let r = (1.0 - y * y).max(0.0).sqrt();
                let (s, co) = (2.0 * PI * u.y).sin_cos();
                let wi = Vec3::new(r * co, y, r * s);
                Some(EnvSample { wi, radiance: *c, pdf: 1.0 / (4.0 * PI) })
            }
            Source::Image { image, distribution } => {
                let (uv, pdf_uv, [x, y]) = distribution.sample_continuous(u);
                let local = uv_to_direction(uv);
                let sin_theta = (PI * uv.y).sin();
                if !(sin_theta > 0.0 && pdf_uv > 0.0) {
                    return None;
                }
                let pdf = pdf_uv / (2.0 * PI * PI * sin_theta);
                let wi = self.to_world(local).normalize();
                let radiance = match &self.pattern {
                    Some(_) => self.radiance(wi),
                    None => image.pixels[y * image.width as usize + x],
                };
                Some(EnvSample { wi, radiance, pdf })
            }
        }
    }

    /// The solid-angle density [`Environment::sample`] gives unit world direction `dir`
    /// (0 at the poles, where the image's density in (u, v) has no solid angle to spread over).
    #[inline]
    pub fn pdf(&self, dir: Vec3) -> f32 {
        match &self.source {
            Source::Constant(_) => 1.0 / (4.0 * PI),
            Source::Image { distribution, .. } => {
                let local = self.to_local(dir);
                let sin_theta = (local.x * local.x + local.z * local.z).sqrt();
                if sin_theta.is_nan() || sin_theta <= 0.0 {
                    return 0.0;
                }
                distribution.pdf(direction_to_uv(local)) / (2.0 * PI * PI * sin_theta)
            }
        }
    }

    /// Mean radiance over the sphere, as luminance (`1 / (4 pi)` times the integral of the
    /// luminance over all directions), for choosing lights by power.
    pub fn mean_luminance(&self) -> f32 {
        self.mean_luminance
    }
}

//! The built-in "studio" environment: soft boxes over a dim grey room, made as an image at
//! construction (no file needed).

use std::sync::OnceLock;

use glam::{Vec2, Vec3};

use super::{uv_to_direction, Environment};
use crate::film::Image;
use crate::math::Rgb;

/// Width of the studio image in texels (and half of it, its height).
const WIDTH: u32 = 512;

/// The room's radiance above the horizon (walls and ceiling), at the horizon and straight up.
const WALL_HORIZON: f32 = 0.12;
const WALL_ZENITH: f32 = 0.16;
/// The room's radiance below the horizon: the floor, darker than the walls.
const FLOOR: f32 = 0.04;
/// Half the height (in `y` of the unit direction) of the soft band between floor and walls.
const HORIZON_BLEND: f32 = 0.04;

/// A rectangular soft box seen from the origin: the rectangle `|x| <= half.x`, `|y| <= half.y`
/// in the plane at distance 1 along `toward` (x along `right`, y along `up`), its edges
/// feathered over `feather` (same units) on both sides.
struct SoftBox {
    /// Elevation of the box's centre above the horizon, degrees.
    elevation: f32,
    /// Azimuth of the centre, degrees from +z (the front, where the default camera is) towards +x.
    azimuth: f32,
    /// Half-width and half-height in the box's plane at distance 1.
    half: Vec2,
    /// Width of the feathered edge.
    feather: f32,
    /// Radiance inside (neutral grey).
    radiance: f32,
}

/// The key light: a large box above the front, a little to the right (+x).
const KEY: SoftBox = SoftBox {
    elevation: 50.0,
    azimuth: 30.0,
    half: Vec2::new(0.55, 0.38),
    feather: 0.08,
    radiance: 3.7,
};
/// The fill light: a dimmer box low on the left (-x) side.
const FILL: SoftBox = SoftBox {
    elevation: 15.0,
    azimuth: -90.0,
    half: Vec2::new(0.4, 0.4),
    feather: 0.08,
    radiance: 1.0,
};
/// The rim light: a tall narrow strip behind (-z).
const RIM: SoftBox = SoftBox {
    elevation: 25.0,
    azimuth: 180.0,
    half: Vec2::new(0.07, 0.6),
    feather: 0.03,
    radiance: 3.0,
};

/// 1 below `a - f`, 0 above `a + f`, a smoothstep between.
fn inside(t: f32, a: f32, f: f32) -> f32 {
    let s = ((t - (a - f)) / (2.0 * f)).clamp(0.0, 1.0);
    1.0 - s * s * (3.0 - 2.0 * s)
}

impl SoftBox {
    /// The unit direction of the box's centre.
    fn toward(&self) -> Vec3 {
        let (el, az) = (self.elevation.to_radians(), self.azimuth.to_radians());
        Vec3::new(el.cos() * az.sin(), el.sin(), el.cos() * az.cos())
    }

    /// How much of the box covers unit direction `d`, in [0, 1].
    fn coverage(&self, d: Vec3) -> f32 {
        let c = self.toward();
        let cos = d.dot(c);
        if cos <= 0.0 {
            return 0.0;
        }
        let right = Vec3::Y.cross(c).normalize();
        let up = c.cross(right);
        let p = d / cos;
        inside(p.dot(right).abs(), self.half.x, self.feather)
            * inside(p.dot(up).abs(), self.half.y, self.feather)
    }
}

/// The studio's radiance towards unit direction `d` (before `intensity`).
fn studio_radiance(d: Vec3) -> f32 {
    let s = ((d.y + HORIZON_BLEND) / (2.0 * HORIZON_BLEND)).clamp(0.0, 1.0);
    let above = s * s * (3.0 - 2.0 * s);
    let wall = WALL_HORIZON + (WALL_ZENITH - WALL_HORIZON) * d.y.max(0.0);
    let mut l = FLOOR + (wall - FLOOR) * above;
    for b in [&KEY, &FILL, &RIM] {
        // the boxes hang in front of the walls: their light replaces the wall's
        let k = b.coverage(d);
        l += (b.radiance - l) * k;
    }
    l
}

/// The studio image, `WIDTH x WIDTH / 2` texels, each the radiance at its centre.
pub(super) fn studio_image() -> Image {
    let (w, h) = (WIDTH, WIDTH / 2);
    let mut pixels = Vec::with_capacity(w as usize * h as usize);
    for y in 0..h {
        for x in 0..w {
            let uv = Vec2::new((x as f32 + 0.5) / w as f32, (y as f32 + 0.5) / h as f32);
            pixels.push(Rgb::splat(studio_radiance(uv_to_direction(uv))));
        }
    }
    Image::from_pixels(w, h, pixels)
}

impl Environment {
    /// The built-in "studio": soft boxes over a dim grey room, no file needed: a procedural
    /// 512 x 256 image made at construction (the same texels every time), times `intensity`,
    /// turned by `rotate_radians` about +y like any environment. All neutral grey:
    ///
    /// - walls 0.12 at the horizon to 0.16 straight up; the floor (below the horizon) 0.04;
    /// - the key box, radiance 3.7: centre 50 degrees up, 30 degrees from the front (+z)
    ///   towards +x, 1.1 x 0.76 at distance 1 (0.69 sr);
    /// - the fill box, radiance 1.0: 15 degrees up on the -x side, 0.8 x 0.8 (0.55 sr, a
    ///   little of it below the horizon);
    /// - the rim strip, radiance 3.0: 25 degrees up behind (-z), 0.14 x 1.2 (0.14 sr).
    ///
    /// The boxes' edges are feathered (a smoothstep over 0.08, 0.03 for the rim), and where a
    /// box is, its radiance replaces the wall's. A white diffuse floor facing +y under it (at
    /// intensity 1, nothing in the way) has radiance `E / pi` = 0.80: 0.58 from the key,
    /// 0.045 from the fill, 0.056 from the rim and 0.11 from the room around them (measured by
    /// quadrature, and tested).
    pub fn studio(intensity: f32, rotate_radians: f32) -> Environment {
        // made once at intensity 1 (its image and distribution are a noticeable part of
        // building a product's scene, which a viewer does for every change), then turned
        static UNIT: OnceLock<Environment> = OnceLock::new();
        if intensity == 1.0 {
            let unit = UNIT.get_or_init(|| Environment::from_image(studio_image(), 1.0, 0.0));
            return unit.turned(rotate_radians);
        }
        Environment::from_image(studio_image(), intensity, rotate_radians)
    }
}

//! The wide projections: fisheye, ultra-wide, panoramic, cylindrical and spherical cameras, as
//! POV-Ray 3.7 defines them (manual 3.4.2.2, "Types of projection"). Their mapping from the film
//! to directions was measured on POV-Ray's own pictures: a sky whose colour is the direction
//! (three renders, one per axis, 16 bits, linear) read back at every pixel, and each formula
//! below agrees with it to 2e-5 for several angles and right/up/direction lengths.
//!
//! The film point is `(x0, y0)` in [-1, 1]^2 (left to right, bottom to top), `a` the picture's
//! aspect (width / height), and `F`, `R`, `U` the camera's unit forward, right and up vectors.

use glam::{Vec2, Vec3};

/// A wide projection and its angles (radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Wide {
    /// Equidistant fisheye: the angle from `F` grows with the distance from the centre,
    /// `theta = r angle / 2` with `r = |(a x0, y0)|`; the circle `r = 1` (as high as the
    /// picture) spans `angle`, up to 2 pi. Outside it the camera sees nothing (black).
    Fisheye {
        /// The full angle across the circle.
        angle: f32,
    },
    /// Ultra-wide angle: `theta_x = x0 angle / 2`, `theta_y = y0 angle / (2 a)`, the direction
    /// `sin theta_x R + sin theta_y U + cos theta_x cos theta_y F` (normalised).
    UltraWide {
        /// The horizontal angle, up to 2 pi.
        angle: f32,
    },
    /// Panoramic: longitude `x0 pi / 2` and latitude `y0 pi / 2` over a horizontal half circle
    /// stretched by the aspect: `cos(lat) (cos(lon) F + sin(lon) a R) + sin(lat) U`.
    Panoramic,
    /// Cylindrical, POV-Ray's `cylinder 1..4`: `vertical` cylinders turn about `U` through the
    /// horizontal `angle` (`theta = x0 angle / 2`) and rise with `y0 length / 2` (type 1; type 3
    /// moves the eye up by `y0 length / 2` instead, rays level); horizontal ones (types 2 and 4)
    /// turn about `R` with `y0` and rise or move along `R` by `x0 length / 2`.
    Cylinder {
        /// A vertical cylinder (types 1 and 3) or a horizontal one (2 and 4).
        vertical: bool,
        /// The eye moves along the axis (types 3 and 4) instead of the rays leaning.
        moving: bool,
        /// The angle the cylinder's turn spans.
        angle: f32,
        /// The length of the axis the picture spans, at unit distance (POV-Ray's `up` length
        /// for a vertical cylinder, `right` for a horizontal one).
        length: f32,
    },
    /// Spherical (equirectangular): longitude `x0 h / 2`, latitude `y0 v / 2`.
    Spherical {
        /// The horizontal angle, up to 2 pi.
        h: f32,
        /// The vertical angle, up to pi.
        v: f32,
    },
}

impl Wide {
    /// Whether the film point `(x0, y0)` sees anything (false outside a fisheye's circle).
    #[inline]
    pub fn sees(&self, p: Vec2, aspect: f32) -> bool {
        match self {
            Wide::Fisheye { .. } => Vec2::new(p.x * aspect, p.y).length_squared() <= 1.0,
            _ => true,
        }
    }

    /// The ray's origin offset (in `R`, `U` units) and its direction in the camera's frame
    /// (`x` along `R`, `y` along `U`, `z` along `F`), unit, for film point `p = (x0, y0)`.
    pub fn local(&self, p: Vec2, aspect: f32) -> (Vec2, Vec3) {
        let (x0, y0) = (p.x, p.y);
        match *self {
            Wide::Fisheye { angle } => {
                let q = Vec2::new(x0 * aspect, y0);
                let r = q.length();
                let theta = r * 0.5 * angle;
                let (s, c) = theta.sin_cos();
                let across = if r > 0.0 { q / r } else { Vec2::ZERO };
                (Vec2::ZERO, Vec3::new(s * across.x, s * across.y, c))
            }
            Wide::UltraWide { angle } => {
                let (sx, cx) = (0.5 * x0 * angle).sin_cos();
                let (sy, cy) = (0.5 * y0 * angle / aspect).sin_cos();
                (Vec2::ZERO, Vec3::new(sx, sy, cx * cy).normalize())
            }
            Wide::Panoramic => {
                let (so, co) = (x0 * std::f32::consts::FRAC_PI_2).sin_cos();
                let (sl, cl) = (y0 * std::f32::consts::FRAC_PI_2).sin_cos();
                (Vec2::ZERO, Vec3::new(cl * so * aspect, sl, cl * co).normalize())
            }
            Wide::Cylinder { vertical, moving, angle, length } => {
                // the turn and the offset along the axis, in the cylinder's own terms
                let (turn, along) =
                    if vertical { (x0, 0.5 * y0 * length) } else { (y0, 0.5 * x0 * length) };
                let (s, c) = (0.5 * turn * angle).sin_cos();
                let lean = if moving { 0.0 } else { along };
                let offset = if moving { along } else { 0.0 };
                let (d, o) = if vertical {
                    (Vec3::new(s, lean, c), Vec2::new(0.0, offset))
                } else {
                    (Vec3::new(lean, s, c), Vec2::new(offset, 0.0))
                };
                (o, d.normalize())
            }
            Wide::Spherical { h, v } => {
                let (so, co) = (0.5 * x0 * h).sin_cos();
                let (sl, cl) = (0.5 * y0 * v).sin_cos();
                (Vec2::ZERO, Vec3::new(cl * so, sl, cl * co))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Directions read from POV-Ray 3.7's pictures (see the module docs): 64x48 pixels, right
    // x*4/3, up y, direction z; the pixel's film point and the direction POV-Ray traced there,
    // in Sahne's right-handed frame (x right, y up, z forward).
    fn film(px: f32, py: f32) -> Vec2 {
        Vec2::new(2.0 * (px + 0.5) / 64.0 - 1.0, 1.0 - 2.0 * (py + 0.5) / 48.0)
    }

    fn close(got: Vec3, want: [f32; 3]) {
        assert!((got - Vec3::from(want)).length() < 1e-4, "{got} against {want:?}");
    }

    #[test]
    fn each_projection_traces_the_direction_povray_traces() {
        let a = 4.0 / 3.0;
        let deg = |d: f32| d.to_radians();
        let cases: [(Wide, (f32, f32), [f32; 3]); 6] = [
            (Wide::Fisheye { angle: deg(180.0) }, (18.0, 7.0), [-0.623499, 0.762081, 0.174578]),
            (Wide::UltraWide { angle: deg(200.0) }, (4.0, 21.0), [-0.988434, 0.134691, 0.069566]),
            (Wide::Panoramic, (27.0, 13.0), [-0.223346, 0.627436, 0.745968]),
            (
                Wide::Cylinder { vertical: true, moving: false, angle: deg(100.0), length: 1.0 },
                (35.0, 2.0),
                [0.086992, 0.408774, 0.908476],
            ),
            (
                Wide::Cylinder { vertical: false, moving: false, angle: deg(100.0), length: a },
                (31.0, 22.0),
                [-0.010422, 0.054520, 0.998474],
            ),
            (
                Wide::Spherical { h: deg(300.0), v: deg(200.0) },
                (14.0, 44.0),
                [-0.079149, -0.996796, 0.011093],
            ),
        ];
        for (w, (px, py), want) in cases {
            let (o, d) = w.local(film(px, py), a);
            assert_eq!(o, Vec2::ZERO);
            close(d, want);
        }
    }

    #[test]
    fn moving_cylinders_shift_the_eye_and_keep_the_rays_level() {
        // POV-Ray: up y*0.5 (vertical), right x*3 (horizontal); the eye's offsets read off a
        // plane's pattern in its pictures: 0.5 v |up|, 0.5 u |right|
        let angle = 100f32.to_radians();
        let w = Wide::Cylinder { vertical: true, moving: true, angle, length: 0.5 };
        let (o, d) = w.local(film(0.0, 0.0), 4.0 / 3.0);
        close(d, [-0.757198, 0.0, 0.653162]);
        assert!((o - Vec2::new(0.0, 0.244831)).length() < 1e-4, "{o}");
        let h = Wide::Cylinder { vertical: false, moving: true, angle, length: 3.0 };
        let (o, d) = h.local(film(0.0, 0.0), 4.0 / 3.0);
        close(d, [0.0, 0.754238, 0.656611]);
        assert!((o.x - -1.476539).abs() < 1e-4, "{o}");
    }

    #[test]
    fn a_fisheye_sees_only_inside_its_circle() {
        let w = Wide::Fisheye { angle: std::f32::consts::PI };
        assert!(w.sees(Vec2::new(0.0, 0.99), 4.0 / 3.0));
        assert!(!w.sees(Vec2::new(0.99, 0.0), 4.0 / 3.0));
        assert!(!w.sees(Vec2::new(-0.9, 0.9), 1.0));
        assert!(Wide::Panoramic.sees(Vec2::ONE, 2.0));
    }
}

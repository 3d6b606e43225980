//! The camera: a pinhole, or a thin lens for depth of field, orthographic, or one of the wide
//! projections ([`Wide`]). It makes rays; it never renders.

mod wide;

pub use wide::Wide;

use glam::{Vec2, Vec3};

use crate::geometry::{Ray, RayDifferential};
use crate::sampler::concentric_disc;

/// A perspective camera looking from `position` towards `look_at`, with a vertical field of
/// view. Pixel (0, 0) is the top-left corner of the image; film coordinates are continuous pixel
/// coordinates, so the centre of pixel (i, j) is (i + 0.5, j + 0.5).
#[derive(Clone, Debug, PartialEq)]
pub struct Camera {
    origin: Vec3,
    forward: Vec3,
    right: Vec3,
    up: Vec3,
    half_height: f32,
    half_width: f32,
    width: f32,
    height: f32,
    aperture: f32,
    focus_distance: f32,
    /// Orthographic: rays leave the image plane in parallel, and `half_width`/`half_height`
    /// are the half sizes of the view in world units.
    ortho: bool,
    /// A wide projection instead of the pinhole's (no lens).
    wide: Option<Wide>,
}

/// Why a camera cannot be made.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CameraError {
    /// `look_at` equals `position`.
    NoViewDirection,
    /// `up` is zero or parallel to the view direction.
    UpParallelToView,
    /// The field of view is not in (0, 180) degrees.
    BadFov,
}

impl Camera {
    /// A camera for an image of `width x height` pixels. `fov_y` is the vertical field of view
    /// in radians, `aperture` the lens radius (0 for a pinhole) and `focus_distance` the distance
    /// along the view direction that is in focus.
    pub fn new(
        position: Vec3,
        look_at: Vec3,
        up: Vec3,
        fov_y: f32,
        aperture: f32,
        focus_distance: f32,
        width: u32,
        height: u32,
    ) -> Result<Self, CameraError> {
        let forward = (look_at - position).try_normalize().ok_or(CameraError::NoViewDirection)?;
        let right = forward.cross(up).try_normalize().ok_or(CameraError::UpParallelToView)?;
        if !(fov_y > 0.0 && fov_y < std::f32::consts::PI) {
            return Err(CameraError::BadFov);
        }
        let up = right.cross(forward);
        let half_height = (0.5 * fov_y).tan();
        let half_width = half_height * width as f32 / height as f32;
        Ok(Camera {
            origin: position,
            forward,
            right,
            up,
            half_height,
            half_width,
            width: width as f32,
            height: height as f32,
            aperture,
            focus_distance,
            ortho: false,
            wide: None,
        })
    }

    /// An orthographic camera: parallel rays along the view direction from the plane through
    /// `position`, which shows `view_height` world units from top to bottom (the width by the
    /// image's aspect). No depth of field.
    pub fn orthographic(
        position: Vec3,
        look_at: Vec3,
        up: Vec3,
        view_height: f32,
        width: u32,
        height: u32,
    ) -> Result<Self, CameraError> {
        if !(view_height > 0.0 && view_height.is_finite()) {
            return Err(CameraError::BadFov);
        }
        // a pinhole of some field of view, then its sizes in world units
        let mut c = Camera::new(position, look_at, up, 1.0, 0.0, 1.0, width, height)?;
        c.half_height = 0.5 * view_height;
        c.half_width = c.half_height * width as f32 / height as f32;
        c.ortho = true;
        Ok(c)
    }

    /// A camera of a wide projection ([`Wide`]) from `position` towards `look_at`: its angles
    /// are in the projection; no depth of field, no ray differentials (textures seen through it
    /// are not filtered), no projection of points back onto the film.
    pub fn wide(
        position: Vec3,
        look_at: Vec3,
        up: Vec3,
        wide: Wide,
        width: u32,
        height: u32,
    ) -> Result<Self, CameraError> {
        let mut c = Camera::new(position, look_at, up, 1.0, 0.0, 1.0, width, height)?;
        c.wide = Some(wide);
        Ok(c)
    }

    /// The film point `film` in [-1, 1]^2, left to right and bottom to top.
    #[inline]
    fn unit_film(&self, film: Vec2) -> Vec2 {
        Vec2::new(2.0 * film.x / self.width - 1.0, 1.0 - 2.0 * film.y / self.height)
    }

    /// Whether the film point sees the scene: false only outside a fisheye's circle, where
    /// the picture is black.
    #[inline]
    pub fn sees(&self, film: Vec2) -> bool {
        match &self.wide {
            Some(w) => w.sees(self.unit_film(film), self.width / self.height),
            None => true,
        }
    }

    /// The eye point (an orthographic camera's centre of its image plane).
    pub fn position(&self) -> Vec3 {
        self.origin
    }

    /// The ray through film point `film` (continuous pixel coordinates); `lens` in [0, 1)^2
    /// picks the point on the lens when the aperture is open.
    #[inline]
    pub fn generate_ray(&self, film: Vec2, lens: Vec2) -> Ray {
        if let Some(w) = &self.wide {
            let (o, d) = w.local(self.unit_film(film), self.width / self.height);
            let origin = self.origin + o.x * self.right + o.y * self.up;
            return Ray::new(origin, d.x * self.right + d.y * self.up + d.z * self.forward);
        }
        let sx = (2.0 * film.x / self.width - 1.0) * self.half_width;
        let sy = (1.0 - 2.0 * film.y / self.height) * self.half_height;
        if self.ortho {
            return Ray::new(self.origin + sx * self.right + sy * self.up, self.forward);
        }
        let dir = (self.forward + sx * self.right + sy * self.up).normalize();
        if self.aperture <= 0.0 {
            return Ray::new(self.origin, dir);
        }
        let focus = self.origin + dir * (self.focus_distance / dir.dot(self.forward));
        let l = concentric_disc(lens) * self.aperture;
        let origin = self.origin + l.x * self.right + l.y * self.up;
        Ray::new(origin, (focus - origin).normalize())
    }

    /// The ray through film point `film` and its neighbours through `film + (1, 0)` and
    /// `film + (0, 1)`, with the same lens point.
    pub fn generate_ray_differential(&self, film: Vec2, lens: Vec2) -> (Ray, RayDifferential) {
        let ray = self.generate_ray(film, lens);
        let rx = self.generate_ray(film + Vec2::X, lens);
        let ry = self.generate_ray(film + Vec2::Y, lens);
        let d = RayDifferential {
            rx_origin: rx.origin,
            rx_dir: rx.dir,
            ry_origin: ry.origin,
            ry_dir: ry.dir,
        };
        (ray, d)
    }

    /// The neighbours of camera ray `ray` (one this camera made, through any film point and lens
    /// point): the rays one pixel to the right and one pixel down, through the same lens point,
    /// at this camera's pixel spacing (a larger image has closer neighbours). A pinhole's rays
    /// start at the eye and leave along `D + dx right` and `D - dy up`, `D` the ray's direction
    /// scaled to unit depth and `dx`, `dy` one pixel of the film at unit distance; a thin lens's
    /// rays all pass through the point where the ray meets the plane of focus, moved by one
    /// pixel there (pbrt-v4, `ThinLensCamera`, section 5.2.3). `None` for a ray that does not
    /// look forwards.
    pub fn differential(&self, ray: &Ray) -> Option<RayDifferential> {
        if self.wide.is_some() {
            return None;
        }
        let depth = ray.dir.dot(self.forward);
        if depth.is_nan() || depth <= 0.0 {
            return None;
        }
        let (dx, dy) = self.pixel_steps();
        if self.ortho {
            // the neighbours start one pixel over, in parallel
            return Some(RayDifferential {
                rx_origin: ray.origin + dx,
                rx_dir: ray.dir,
                ry_origin: ray.origin + dy,
                ry_dir: ray.dir,
            });
        }
        let (rx_dir, ry_dir) = if self.aperture <= 0.0 {
            let d = ray.dir / depth;
            (d + dx, d + dy)
        } else {
            // the ray meets the plane of focus at `f`; the lens point is its origin
            let off = (ray.origin - self.origin).dot(self.forward);
            let f = ray.at((self.focus_distance - off) / depth) - ray.origin;
            (f + dx * self.focus_distance, f + dy * self.focus_distance)
        };
        let (rx_dir, ry_dir) = (rx_dir.try_normalize()?, ry_dir.try_normalize()?);
        Some(RayDifferential { rx_origin: ray.origin, rx_dir, ry_origin: ray.origin, ry_dir })
    }

    /// The neighbours of the pinhole ray from the eye to `p`: the footprint a pixel of this
    /// camera would have on a surface at `p` seen directly (pbrt-v4's
    /// `Camera::Approximate_dp_dxy`), for points that secondary rays reach. `None` for a point
    /// behind the camera.
    pub fn differential_towards(&self, p: Vec3) -> Option<RayDifferential> {
        if self.wide.is_some() {
            return None;
        }
        if self.ortho {
            let depth = (p - self.origin).dot(self.forward);
            if depth.is_nan() || depth <= 0.0 {
                return None;
            }
            let o = p - self.forward * depth;
            let (dx, dy) = self.pixel_steps();
            let d = self.forward;
            return Some(RayDifferential {
                rx_origin: o + dx,
                rx_dir: d,
                ry_origin: o + dy,
                ry_dir: d,
            });
        }
        let dir = (p - self.origin).try_normalize()?;
        let depth = dir.dot(self.forward);
        if depth.is_nan() || depth <= 0.0 {
            return None;
        }
        let (dx, dy) = self.pixel_steps();
        let d = dir / depth;
        let (rx_dir, ry_dir) = ((d + dx).try_normalize()?, (d + dy).try_normalize()?);
        Some(RayDifferential { rx_origin: self.origin, rx_dir, ry_origin: self.origin, ry_dir })
    }

    /// One pixel to the right and one pixel down, on the film plane at unit distance (in world
    /// units on an orthographic camera's plane).
    #[inline]
    fn pixel_steps(&self) -> (Vec3, Vec3) {
        let dx = self.right * (2.0 * self.half_width / self.width);
        let dy = self.up * (-2.0 * self.half_height / self.height);
        (dx, dy)
    }

    /// Where a world point lands on the film (continuous pixel coordinates), if it lies in front
    /// of the camera. The inverse of [`Camera::generate_ray`] for a pinhole; `None` for a wide
    /// projection.
    pub fn project(&self, p: Vec3) -> Option<Vec2> {
        if self.wide.is_some() {
            return None;
        }
        let d = p - self.origin;
        let z = d.dot(self.forward);
        if z <= 1e-6 {
            return None;
        }
        let z = if self.ortho { 1.0 } else { z };
        let sx = d.dot(self.right) / z / self.half_width;
        let sy = d.dot(self.up) / z / self.half_height;
        Some(Vec2::new((sx + 1.0) * 0.5 * self.width, (1.0 - sy) * 0.5 * self.height))
    }

    /// The unit viewing direction.
    pub fn forward(&self) -> Vec3 {
        self.forward
    }

    /// The segment from `a` to `b` projected into the image: the part in front of the camera
    /// (clipped at a small distance before the eye), or `None` when all of it lies behind.
    pub fn project_segment(&self, a: Vec3, b: Vec3) -> Option<(Vec2, Vec2)> {
        const NEAR: f32 = 1e-3;
        let (za, zb) = ((a - self.origin).dot(self.forward), (b - self.origin).dot(self.forward));
        if za < NEAR && zb < NEAR {
            return None;
        }
        let clip = |p: Vec3, zp: f32, q: Vec3, zq: f32| {
            if zp >= NEAR {
                p
            } else {
                p + (q - p) * ((NEAR - zp) / (zq - zp))
            }
        };
        let (a2, b2) = (clip(a, za, b, zb), clip(b, zb, a, za));
        Some((self.project(a2)?, self.project(b2)?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cam(aperture: f32) -> Camera {
        Camera::new(Vec3::ZERO, -Vec3::Z, Vec3::Y, 90f32.to_radians(), aperture, 2.0, 200, 100)
            .unwrap()
    }

    #[test]
    fn centre_ray_looks_along_view_direction_and_corners_span_the_fov() {
        let c = cam(0.0);
        assert!(
            (c.generate_ray(Vec2::new(100.0, 50.0), Vec2::ZERO).dir - -Vec3::Z).length() < 1e-6
        );
        let top = c.generate_ray(Vec2::new(100.0, 0.0), Vec2::ZERO).dir;
        assert!((top.y / -top.z - 1.0).abs() < 1e-5, "vertical half-angle 45 degrees");
        let left = c.generate_ray(Vec2::new(0.0, 50.0), Vec2::ZERO).dir;
        assert!((left.x / left.z - 2.0).abs() < 1e-5, "aspect 2 widens the horizontal view");
    }

    #[test]
    fn project_inverts_generate_ray() {
        let c = cam(0.0);
        let film = Vec2::new(37.0, 81.5);
        let r = c.generate_ray(film, Vec2::ZERO);
        assert!((c.project(r.at(5.0)).unwrap() - film).length() < 1e-3);
    }

    #[test]
    fn thin_lens_rays_meet_at_the_focus_distance() {
        let c = cam(0.5);
        let film = Vec2::new(120.0, 40.0);
        let a = c.generate_ray(film, Vec2::new(0.1, 0.9));
        let b = c.generate_ray(film, Vec2::new(0.8, 0.3));
        let pa = a.at(2.0 / a.dir.dot(-Vec3::Z));
        let pb = b.at(2.0 / b.dir.dot(-Vec3::Z));
        assert!((pa - pb).length() < 1e-4);
    }

    #[test]
    fn a_camera_rays_neighbours_are_the_rays_through_the_next_pixels() {
        for aperture in [0.0, 0.5] {
            let c = cam(aperture);
            for (film, lens) in
                [(Vec2::new(30.5, 70.5), Vec2::new(0.2, 0.7)), (Vec2::ZERO, Vec2::ONE)]
            {
                let (ray, want) = c.generate_ray_differential(film, lens);
                let got = c.differential(&ray).unwrap();
                assert!((got.rx_dir - want.rx_dir).length() < 1e-5, "{aperture}: {got:?} {want:?}");
                assert!((got.ry_dir - want.ry_dir).length() < 1e-5, "{aperture}: {got:?} {want:?}");
                assert!((got.rx_origin - want.rx_origin).length() < 1e-5);
                assert!((got.ry_origin - want.ry_origin).length() < 1e-5);
            }
        }
        // twice the pixels: half the step
        let big = Camera::new(Vec3::ZERO, -Vec3::Z, Vec3::Y, 1.5, 0.0, 2.0, 400, 200).unwrap();
        let small = Camera::new(Vec3::ZERO, -Vec3::Z, Vec3::Y, 1.5, 0.0, 2.0, 200, 100).unwrap();
        let r = Ray::new(Vec3::ZERO, -Vec3::Z);
        let step = |c: &Camera| (c.differential(&r).unwrap().rx_dir - r.dir).length();
        assert!((step(&small) / step(&big) - 2.0).abs() < 1e-3);
        // towards a point: the pinhole ray's neighbours
        let c = cam(0.0);
        let p = Vec3::new(1.0, -0.5, -4.0);
        let ray = Ray::new(Vec3::ZERO, p.normalize());
        assert_eq!(c.differential_towards(p), c.differential(&ray));
        assert!(c.differential_towards(Vec3::Z).is_none());
    }

    #[test]
    fn a_wide_camera_turns_its_local_directions_into_the_world() {
        // looking along -z, up y: right is +x
        let w = Wide::Panoramic;
        let c = Camera::wide(Vec3::ZERO, -Vec3::Z, Vec3::Y, w, 64, 48).unwrap();
        let r = c.generate_ray(Vec2::new(32.0, 24.0), Vec2::ZERO);
        assert!((r.dir - -Vec3::Z).length() < 1e-6, "{r:?}");
        // the left edge of a panoramic camera looks a quarter turn left
        let left = c.generate_ray(Vec2::new(0.0, 24.0), Vec2::ZERO);
        assert!((left.dir - -Vec3::X).length() < 1e-5, "{left:?}");
        assert!(c.project(Vec3::new(0.0, 0.0, -5.0)).is_none());
        assert!(c.differential(&r).is_none());
        let fish =
            Camera::wide(Vec3::ZERO, -Vec3::Z, Vec3::Y, Wide::Fisheye { angle: 3.0 }, 64, 48)
                .unwrap();
        assert!(fish.sees(Vec2::new(32.0, 1.0)) && !fish.sees(Vec2::new(1.0, 1.0)));
        assert!(c.sees(Vec2::new(1.0, 1.0)));
    }

    #[test]
    fn degenerate_cameras_are_refused() {
        let e = |p, l, u| Camera::new(p, l, u, 1.0, 0.0, 1.0, 10, 10).unwrap_err();
        assert_eq!(e(Vec3::ZERO, Vec3::ZERO, Vec3::Y), CameraError::NoViewDirection);
        assert_eq!(e(Vec3::ZERO, Vec3::Y, Vec3::Y), CameraError::UpParallelToView);
    }

    #[test]
    fn an_orthographic_camera_sends_parallel_rays_over_its_view_height() {
        let c = Camera::orthographic(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y, 4.0, 200, 100)
            .unwrap();
        let top = c.generate_ray(Vec2::new(100.0, 0.0), Vec2::ZERO);
        let corner = c.generate_ray(Vec2::new(0.0, 100.0), Vec2::ZERO);
        assert_eq!(top.dir, -Vec3::Z);
        assert_eq!(corner.dir, -Vec3::Z);
        assert!((top.origin - Vec3::new(0.0, 2.0, 5.0)).length() < 1e-5, "{top:?}");
        assert!((corner.origin - Vec3::new(-4.0, -2.0, 5.0)).length() < 1e-5, "{corner:?}");
        // project is its inverse
        let p = c.project(Vec3::new(1.0, -1.0, -20.0)).unwrap();
        let r = c.generate_ray(p, Vec2::ZERO);
        assert!((r.origin.truncate() - glam::Vec2::new(1.0, -1.0)).length() < 1e-4, "{r:?}");
        let d = c.differential(&r).unwrap();
        assert_eq!(d.rx_dir, r.dir);
        assert!((d.rx_origin - r.origin - Vec3::new(8.0 / 200.0, 0.0, 0.0)).length() < 1e-5);
        assert!(Camera::orthographic(Vec3::ZERO, -Vec3::Z, Vec3::Y, 0.0, 10, 10).is_err());
    }
}

//! The camera of a scene's `[camera]` keys: the one conversion from the description to a
//! [`Camera`], used by [`crate::build`] and by the front ends that move the camera without
//! rebuilding the scene (the page's orbit, zoom and pan, and its previews at a lower
//! resolution).

use crate::desc::CameraDesc;
use crate::desc::ProjectionDesc;
use sahne_core::camera::{Camera, CameraError, Wide};
use sahne_core::math::Vec3;

/// Where the camera is and how it sees: the format's `[camera]` keys, angles in degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// The eye.
    pub position: Vec3,
    /// The point looked at.
    pub look_at: Vec3,
    /// The up direction (need not be unit length or orthogonal to the view).
    pub up: Vec3,
    /// Vertical field of view, degrees.
    pub fov: f32,
    /// Lens radius; 0 for a pinhole.
    pub aperture: f32,
    /// Distance in focus, along the view direction.
    pub focus_distance: f32,
    /// An orthographic camera's view height (see `camera.view_height`); `None` for a
    /// perspective one. Not part of [`View::to_array`]: the page's camera moves are
    /// perspective.
    pub view_height: Option<f32>,
    /// A wide projection (see `camera.projection`); like `view_height`, not part of
    /// [`View::to_array`].
    pub wide: Option<ProjectionDesc>,
}

impl View {
    /// The view of a scene's `[camera]`: degrees and `f64` as the file has them, made `f32`; the
    /// focus distance defaults to the distance from `position` to `look_at`.
    pub fn from_desc(c: &CameraDesc) -> View {
        let v3 = |a: &[f64; 3]| Vec3::new(a[0] as f32, a[1] as f32, a[2] as f32);
        let (position, look_at) = (v3(&c.position), v3(&c.look_at));
        View {
            position,
            look_at,
            up: v3(&c.up),
            fov: c.fov as f32,
            aperture: c.aperture as f32,
            focus_distance: c.focus_distance.map_or((look_at - position).length(), |f| f as f32),
            view_height: c.view_height.map(|h| h as f32),
            wide: c.projection,
        }
    }

    /// The view from the 12 numbers of [`View::to_array`].
    pub fn from_array(a: &[f32]) -> Option<View> {
        if a.len() != 12 || a.iter().any(|v| !v.is_finite()) {
            return None;
        }
        Some(View {
            position: Vec3::new(a[0], a[1], a[2]),
            look_at: Vec3::new(a[3], a[4], a[5]),
            up: Vec3::new(a[6], a[7], a[8]),
            fov: a[9],
            aperture: a[10],
            focus_distance: a[11],
            view_height: None,
            wide: None,
        })
    }

    /// `[position, look_at, up, fov, aperture, focus_distance]` as 12 numbers.
    pub fn to_array(&self) -> Vec<f32> {
        let mut v = Vec::with_capacity(12);
        v.extend_from_slice(&self.position.to_array());
        v.extend_from_slice(&self.look_at.to_array());
        v.extend_from_slice(&self.up.to_array());
        v.extend_from_slice(&[self.fov, self.aperture, self.focus_distance]);
        v
    }

    /// The camera of this view for an image of `width x height` pixels (a side of 0 counts as
    /// 1); the error names the `[camera]` key at fault.
    pub fn camera(&self, width: u32, height: u32) -> Result<Camera, String> {
        if let Some(w) = self.wide {
            let (width, height) = (width.max(1), height.max(1));
            let w = wide(w, width as f32 / height as f32);
            return Camera::wide(self.position, self.look_at, self.up, w, width, height)
                .map_err(|e| message(e, "projection angles must be positive"));
        }
        if let Some(h) = self.view_height {
            return Camera::orthographic(
                self.position,
                self.look_at,
                self.up,
                h,
                width.max(1),
                height.max(1),
            )
            .map_err(|e| message(e, "view_height must be positive"));
        }
        Camera::new(
            self.position,
            self.look_at,
            self.up,
            self.fov.to_radians(),
            self.aperture,
            self.focus_distance,
            width.max(1),
            height.max(1),
        )
        .map_err(|e| message(e, "fov must lie strictly between 0 and 180"))
    }
}

/// The core's projection of `camera.projection` for a picture of `aspect`, angles in radians.
fn wide(p: ProjectionDesc, aspect: f32) -> Wide {
    let rad = |a: f64| (a as f32).to_radians();
    match p {
        ProjectionDesc::Fisheye { angle } => Wide::Fisheye { angle: rad(angle) },
        ProjectionDesc::UltraWide { angle } => Wide::UltraWide { angle: rad(angle) },
        ProjectionDesc::Panoramic => Wide::Panoramic,
        ProjectionDesc::Cylinder { angle, horizontal, moving, length } => Wide::Cylinder {
            vertical: !horizontal,
            moving,
            angle: rad(angle),
            length: length.map_or(if horizontal { aspect } else { 1.0 }, |l| l as f32),
        },
        ProjectionDesc::Spherical { angle, v_angle } => {
            Wide::Spherical { h: rad(angle), v: rad(v_angle) }
        }
    }
}

/// The message of a camera that cannot be made; `size` says what is wrong with its field of
/// view or view height.
fn message(e: CameraError, size: &str) -> String {
    match e {
        CameraError::NoViewDirection => "camera: look_at equals position".to_string(),
        CameraError::UpParallelToView => {
            "camera: up is zero or parallel to the view direction".to_string()
        }
        CameraError::BadFov => format!("camera: {size}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_camera_keys_take_the_format_defaults() {
        let c = CameraDesc { position: [0.0, 0.0, 5.0], ..CameraDesc::default() };
        let v = View::from_desc(&c);
        assert_eq!(v.look_at, Vec3::new(0.0, 0.0, -1.0));
        assert_eq!(v.up, Vec3::Y);
        assert_eq!(v.fov, 60.0);
        assert_eq!(v.focus_distance, 6.0);
    }

    #[test]
    fn views_round_trip_through_arrays() {
        let c = CameraDesc { position: [1.0, 2.0, 3.0], fov: 45.5, ..CameraDesc::default() };
        let v = View::from_desc(&c);
        assert_eq!(View::from_array(&v.to_array()), Some(v));
        assert_eq!(View::from_array(&[0.0; 11]), None);
    }

    #[test]
    fn a_degenerate_view_names_its_problem() {
        let c = CameraDesc { look_at: [0.0; 3], ..CameraDesc::default() };
        assert!(View::from_desc(&c).camera(10, 10).unwrap_err().contains("look_at"));
    }
}

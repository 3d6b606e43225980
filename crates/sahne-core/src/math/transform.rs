use glam::{Mat3, Vec3};

use super::Bounds3;

/// An affine map `p -> linear * p + translation`, kept together with its inverse.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// The linear part.
    pub linear: Mat3,
    /// The translation.
    pub translation: Vec3,
    /// The inverse of `linear`.
    pub inv_linear: Mat3,
}

impl Default for Transform {
    fn default() -> Self {
        Transform::IDENTITY
    }
}

impl Transform {
    /// The identity map.
    pub const IDENTITY: Transform =
        Transform { linear: Mat3::IDENTITY, translation: Vec3::ZERO, inv_linear: Mat3::IDENTITY };

    /// The format's transform: scale, then rotation about x, then y, then z (angles in radians,
    /// right-hand rule), then translation. Returns `None` when a scale factor is zero.
    pub fn from_srt(scale: Vec3, rotate: Vec3, translate: Vec3) -> Option<Self> {
        if scale.cmpeq(Vec3::ZERO).any() || !scale.is_finite() {
            return None;
        }
        let rot = Mat3::from_rotation_z(rotate.z)
            * Mat3::from_rotation_y(rotate.y)
            * Mat3::from_rotation_x(rotate.x);
        let linear = rot * Mat3::from_diagonal(scale);
        let inv_linear = Mat3::from_diagonal(scale.recip()) * rot.transpose();
        Some(Transform { linear, translation: translate, inv_linear })
    }

    /// The inverse map.
    pub fn inverse(&self) -> Transform {
        Transform {
            linear: self.inv_linear,
            translation: -(self.inv_linear * self.translation),
            inv_linear: self.linear,
        }
    }

    /// Maps a point.
    #[inline]
    pub fn point(&self, p: Vec3) -> Vec3 {
        self.linear * p + self.translation
    }

    /// Maps a direction (no translation).
    #[inline]
    pub fn vector(&self, v: Vec3) -> Vec3 {
        self.linear * v
    }

    /// Maps a surface normal: by the inverse transpose, not normalised.
    #[inline]
    pub fn normal(&self, n: Vec3) -> Vec3 {
        self.inv_linear.transpose() * n
    }

    /// The bounds of the mapped box.
    pub fn bounds(&self, b: &Bounds3) -> Bounds3 {
        Bounds3::from_points(b.corners().map(|c| self.point(c)))
    }

    /// When the map is a similarity (rotation and one positive uniform scale, plus translation),
    /// its scale factor.
    pub fn uniform_scale(&self) -> Option<f32> {
        let cols = [self.linear.x_axis, self.linear.y_axis, self.linear.z_axis];
        let s = cols[0].length();
        let same = cols.iter().all(|c| (c.length() - s).abs() <= 1e-5 * s);
        let orthogonal = cols[0].dot(cols[1]).abs() <= 1e-5 * s * s
            && cols[1].dot(cols[2]).abs() <= 1e-5 * s * s
            && cols[0].dot(cols[2]).abs() <= 1e-5 * s * s;
        (same && orthogonal && self.linear.determinant() > 0.0).then_some(s)
    }

    /// True when the linear part is diagonal (scale only, no rotation).
    pub fn is_axis_aligned(&self) -> bool {
        let m = self.linear;
        m.x_axis.y == 0.0
            && m.x_axis.z == 0.0
            && m.y_axis.x == 0.0
            && m.y_axis.z == 0.0
            && m.z_axis.x == 0.0
            && m.z_axis.y == 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f32::consts::FRAC_PI_2;

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() < 1e-5
    }

    #[test]
    fn rotations_follow_the_right_hand_rule() {
        let ry =
            Transform::from_srt(Vec3::ONE, Vec3::new(0.0, FRAC_PI_2, 0.0), Vec3::ZERO).unwrap();
        assert!(close(ry.vector(Vec3::Z), Vec3::X), "+y turns +z towards +x");
        let rx =
            Transform::from_srt(Vec3::ONE, Vec3::new(FRAC_PI_2, 0.0, 0.0), Vec3::ZERO).unwrap();
        assert!(close(rx.vector(Vec3::Y), Vec3::Z), "+x turns +y towards +z");
        let rz =
            Transform::from_srt(Vec3::ONE, Vec3::new(0.0, 0.0, FRAC_PI_2), Vec3::ZERO).unwrap();
        assert!(close(rz.vector(Vec3::X), Vec3::Y), "+z turns +x towards +y");
    }

    #[test]
    fn scale_comes_before_rotation_and_translation_last() {
        let t = Transform::from_srt(
            Vec3::new(2.0, 1.0, 1.0),
            Vec3::new(0.0, 0.0, FRAC_PI_2),
            Vec3::new(0.0, 0.0, 5.0),
        )
        .unwrap();
        assert!(close(t.point(Vec3::X), Vec3::new(0.0, 2.0, 5.0)));
        let back = t.inverse().point(t.point(Vec3::new(0.3, -0.2, 0.7)));
        assert!(close(back, Vec3::new(0.3, -0.2, 0.7)));
    }

    #[test]
    fn zero_scale_is_refused_and_similarity_is_detected() {
        assert!(Transform::from_srt(Vec3::new(1.0, 0.0, 1.0), Vec3::ZERO, Vec3::ZERO).is_none());
        let t = Transform::from_srt(Vec3::splat(3.0), Vec3::new(0.3, 0.2, 0.1), Vec3::ONE).unwrap();
        assert!((t.uniform_scale().unwrap() - 3.0).abs() < 1e-5);
        let n = Transform::from_srt(Vec3::new(1.0, 2.0, 1.0), Vec3::ZERO, Vec3::ZERO).unwrap();
        assert!(n.uniform_scale().is_none() && n.is_axis_aligned());
    }
}

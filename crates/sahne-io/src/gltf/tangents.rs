//! glTF's `TANGENT` attribute taken into scene space.

use sahne_core::math::{Mat3, Vec3};

/// The tangents `raw` (xyz along increasing u, w the bitangent's sign) mapped by the linear
/// map `m` into scene space. A tangent is a direction along the surface, so it maps by `m`
/// itself (normals map by its inverse transpose), and is normalised. Where `m` mirrors, the
/// bitangent `normal x tangent * w` lands on the other side: `(Ma) x (Mb) = det(M) M^-T (a x
/// b)`, so w takes the sign of the determinant. A w that is not negative counts as +1; a
/// tangent that is not finite or is zero becomes zero (the renderer then derives one from the
/// texture coordinates).
pub(crate) fn to_scene(raw: impl Iterator<Item = [f32; 4]>, m: &Mat3) -> Vec<[f32; 4]> {
    let mirror = if m.determinant() < 0.0 { -1.0 } else { 1.0 };
    raw.map(|[x, y, z, w]| {
        let t = (*m * Vec3::new(x, y, z)).normalize_or_zero();
        let t = if t.is_finite() { t } else { Vec3::ZERO };
        let sign = if w < 0.0 { -1.0 } else { 1.0 };
        [t.x, t.y, t.z, sign * mirror]
    })
    .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tangents_map_by_the_matrix_and_a_mirror_flips_their_sign() {
        let scale = Mat3::from_diagonal(Vec3::new(2.0, 1.0, 1.0));
        let t = to_scene([[1.0, 1.0, 0.0, 1.0]].into_iter(), &scale);
        let want = Vec3::new(2.0, 1.0, 0.0).normalize();
        assert!((Vec3::new(t[0][0], t[0][1], t[0][2]) - want).length() < 1e-6);
        assert_eq!(t[0][3], 1.0);
        let mirror = Mat3::from_diagonal(Vec3::new(-1.0, 1.0, 1.0));
        let t = to_scene([[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, -1.0]].into_iter(), &mirror);
        assert_eq!(t, vec![[-1.0, 0.0, 0.0, -1.0], [0.0, 1.0, 0.0, 1.0]]);
        let bad = to_scene([[f32::NAN, 0.0, 0.0, 1.0], [0.0; 4]].into_iter(), &Mat3::IDENTITY);
        assert_eq!(bad, vec![[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0]]);
    }
}

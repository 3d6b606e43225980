//! glTF's `TANGENT` attribute taken into scene space, and MikkTSpace tangents for a primitive
//! that needs them and gives none.

use bevy_mikktspace::{Geometry, Ops, TangentSpace};
use sahne_core::math::{Mat3, Vec2, Vec3};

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

/// MikkTSpace's square root and arc cosine from `libm`, so that the tangents are the same bits
/// on every platform (the page's wasm module included).
struct PortableOps;

impl Ops for PortableOps {
    fn sqrt(x: f32) -> f32 {
        libm::sqrtf(x)
    }

    fn acos(x: f32) -> f32 {
        libm::acosf(x)
    }
}

/// A primitive's triangles as MikkTSpace reads them, and the tangents it writes, per vertex.
struct Faces<'a> {
    positions: &'a [Vec3],
    normals: &'a [Vec3],
    uvs: &'a [Vec2],
    triangles: &'a [[u32; 3]],
    tangents: Vec<[f32; 4]>,
}

impl Faces<'_> {
    fn vertex(&self, face: usize, vert: usize) -> usize {
        self.triangles[face][vert] as usize
    }
}

impl Geometry<PortableOps> for Faces<'_> {
    fn num_faces(&self) -> usize {
        self.triangles.len()
    }

    fn num_vertices_of_face(&self, _face: usize) -> usize {
        3
    }

    fn position(&self, face: usize, vert: usize) -> [f32; 3] {
        self.positions[self.vertex(face, vert)].to_array()
    }

    fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
        self.normals[self.vertex(face, vert)].to_array()
    }

    fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
        self.uvs[self.vertex(face, vert)].to_array()
    }

    fn set_tangent(&mut self, t: Option<TangentSpace>, face: usize, vert: usize) {
        let i = self.vertex(face, vert);
        // a vertex that MikkTSpace could not give a tangent keeps zero: the renderer then
        // derives one from the triangle's texture coordinates
        if let Some(t) = t {
            self.tangents[i] = t.tangent_encoded();
        }
    }
}

/// The tangents that glTF asks for when a primitive has a normal map but no `TANGENT`: the
/// MikkTSpace ones (Mikkelsen 2008, as Blender bakes normal maps) of its local `positions`,
/// `normals` and texture coordinates `uvs` (Sahne's, v up, as Blender's), one per vertex: xyz
/// along increasing u, w the side of the bitangent (`normal x tangent * w`, along increasing
/// v). MikkTSpace gives each corner of each triangle its tangent; a vertex shared by triangles
/// takes its last corner's (they agree, except where the file shares a vertex across a seam).
/// Empty when the slices do not fit each other.
pub(crate) fn mikktspace(
    positions: &[Vec3],
    normals: &[Vec3],
    uvs: &[Vec2],
    triangles: &[[u32; 3]],
) -> Vec<[f32; 4]> {
    let n = positions.len();
    if normals.len() != n || uvs.len() != n || triangles.iter().flatten().any(|&i| i as usize >= n)
    {
        return Vec::new();
    }
    let mut faces = Faces { positions, normals, uvs, triangles, tangents: vec![[0.0; 4]; n] };
    match bevy_mikktspace::generate_tangents(&mut faces) {
        Ok(()) => faces.tangents,
        Err(_) => Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mikktspace_tangents_run_along_u_and_their_sign_follows_v() {
        // a unit square in the xy plane facing +z, u along +x and v along +y
        let positions = [Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y];
        let normals = [Vec3::Z; 4];
        let uvs = [Vec2::ZERO, Vec2::X, Vec2::ONE, Vec2::Y];
        let tris = [[0, 1, 2], [0, 2, 3]];
        for t in mikktspace(&positions, &normals, &uvs, &tris) {
            assert!((Vec3::new(t[0], t[1], t[2]) - Vec3::X).length() < 1e-5, "{t:?}");
            // normal x tangent = +y, along increasing v
            assert_eq!(t[3], 1.0);
        }
        // v running down (mirrored texture): the bitangent is on the other side
        let flipped = [Vec2::Y, Vec2::ONE, Vec2::X, Vec2::ZERO];
        for t in mikktspace(&positions, &normals, &flipped, &tris) {
            assert!((Vec3::new(t[0], t[1], t[2]) - Vec3::X).length() < 1e-5, "{t:?}");
            assert_eq!(t[3], -1.0);
        }
        // u running along +y: the tangent follows it
        let turned = [Vec2::ZERO, Vec2::Y, Vec2::ONE, Vec2::X];
        for t in mikktspace(&positions, &normals, &turned, &tris) {
            assert!((Vec3::new(t[0], t[1], t[2]) - Vec3::Y).length() < 1e-5, "{t:?}");
        }
        assert!(mikktspace(&positions, &normals[..3], &uvs, &tris).is_empty());
    }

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

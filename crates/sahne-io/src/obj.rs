use std::io::{BufReader, Cursor};

use sahne_core::math::{Vec2, Vec3};

use crate::IoError;

/// A triangle mesh read from a file, in object space. `normals`, `uvs` and `colors` are either
/// empty or as long as `positions`; all share `indices`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshData {
    /// Vertex positions.
    pub positions: Vec<Vec3>,
    /// Vertex normals (not necessarily unit), or empty.
    pub normals: Vec<Vec3>,
    /// Vertex texture coordinates, or empty.
    pub uvs: Vec<Vec2>,
    /// Vertex colours (linear RGB), multiplying the material's colour; or empty.
    pub colors: Vec<sahne_core::math::Rgb>,
    /// Triangles, as indices of their three corners.
    pub indices: Vec<[u32; 3]>,
}

/// Parses a Wavefront OBJ file: every object and group in it, polygons triangulated as fans,
/// with its normals (`vn`) and texture coordinates (`vt`) where every face has them.
/// Material libraries are not read: the scene gives the material.
pub fn parse_obj(bytes: &[u8]) -> Result<MeshData, IoError> {
    let opts = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
    let mut reader = BufReader::new(Cursor::new(bytes));
    let (models, _materials) =
        tobj::load_obj_buf(&mut reader, &opts, |_| Err(tobj::LoadError::OpenFileFailed))
            .map_err(|e| IoError::Mesh(format!("not a valid OBJ file: {e}")))?;
    let all_normals = models.iter().all(|m| !m.mesh.normals.is_empty());
    let all_uvs = models.iter().all(|m| !m.mesh.texcoords.is_empty());
    let mut out = MeshData::default();
    for m in &models {
        let mesh = &m.mesh;
        let base = out.positions.len() as u32;
        let n = mesh.positions.len() / 3;
        out.positions.extend(mesh.positions.chunks_exact(3).map(|p| Vec3::new(p[0], p[1], p[2])));
        if all_normals {
            if mesh.normals.len() != 3 * n {
                return Err(IoError::Mesh(format!(
                    "object `{}` has {} normals for {n} vertices",
                    m.name,
                    mesh.normals.len() / 3
                )));
            }
            out.normals.extend(mesh.normals.chunks_exact(3).map(|p| Vec3::new(p[0], p[1], p[2])));
        }
        if all_uvs {
            if mesh.texcoords.len() != 2 * n {
                return Err(IoError::Mesh(format!(
                    "object `{}` has {} texture coordinates for {n} vertices",
                    m.name,
                    mesh.texcoords.len() / 2
                )));
            }
            out.uvs.extend(mesh.texcoords.chunks_exact(2).map(|p| Vec2::new(p[0], p[1])));
        }
        for tri in mesh.indices.chunks_exact(3) {
            let t = [tri[0], tri[1], tri[2]];
            if t.iter().any(|&i| i as usize >= n) {
                return Err(IoError::Mesh(format!(
                    "object `{}`: a face refers to a vertex that does not exist",
                    m.name
                )));
            }
            out.indices.push(t.map(|i| i + base));
        }
    }
    if out.indices.is_empty() {
        return Err(IoError::Mesh("the OBJ file has no faces".into()));
    }
    if out.positions.iter().any(|p| !p.is_finite()) {
        return Err(IoError::Mesh("a vertex position is not a finite number".into()));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quad_with_normals_and_uvs_becomes_two_triangles() {
        let obj = b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n\
                    f 1/1/1 2/2/1 3/3/1 4/4/1\n";
        let m = parse_obj(obj).unwrap();
        assert_eq!(m.indices.len(), 2);
        assert_eq!(m.normals.len(), m.positions.len());
        assert_eq!(m.uvs.len(), m.positions.len());
    }

    #[test]
    fn faces_without_normals_give_flat_mesh() {
        let m = parse_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        assert!(m.normals.is_empty() && m.uvs.is_empty());
        assert_eq!(m.indices, vec![[0, 1, 2]]);
    }

    #[test]
    fn broken_files_are_errors_not_panics() {
        assert!(parse_obj(b"").is_err());
        assert!(parse_obj(b"v 0 0 0\nf 1 2 3\n").is_err());
        assert!(parse_obj(b"v a b c\nf 1 1 1\n").is_err());
        assert!(parse_obj(&[0xff, 0xfe, 0x00]).is_err());
    }
}

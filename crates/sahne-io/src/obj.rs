//! Wavefront OBJ meshes. Files of millions of triangles are common in product views, so the file
//! is read as chunks of whole lines on all threads ([`sahne_core::par`]) and the chunks are then
//! joined: each chunk keeps its own vertices and faces, and faces given with relative (negative)
//! indices are resolved once the chunks before them are counted.

use sahne_core::math::{Vec2, Vec3};

use crate::limits::over;
use crate::{IoError, Limits};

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

/// Files smaller than this are read in one piece.
const CHUNK_BYTES: usize = 1 << 20;
/// A face corner without a texture coordinate or normal.
const NONE: u32 = u32::MAX;

/// Parses a Wavefront OBJ file: the faces of every object and group in it (polygons
/// triangulated as fans), with its normals (`vn`) and texture coordinates (`vt`) where every face
/// corner has them. Statements that make no surface (`o`, `g`, `s`, `usemtl`, `mtllib`, `l`,
/// `p`, ...) are skipped: the scene gives the material. Errors name the line.
/// Within [`Limits::DEFAULT`].
pub fn parse_obj(bytes: &[u8]) -> Result<MeshData, IoError> {
    parse_obj_with_limits(bytes, &Limits::DEFAULT)
}

/// As [`parse_obj`], refusing a file of more than `limits.max_triangles` triangles (counted
/// after the faces are read, before the mesh is joined).
pub fn parse_obj_with_limits(bytes: &[u8], limits: &Limits) -> Result<MeshData, IoError> {
    let chunks = split_lines(bytes, sahne_core::par::threads() * 4);
    let parts = sahne_core::par::map(&chunks, |&(a, b)| read_chunk(&bytes[a..b], a == 0));
    let triangles: u64 = parts.iter().flatten().map(|c| c.p.len() as u64 / 3).sum();
    if triangles > limits.max_triangles {
        let m = over("the number of triangles", triangles, limits.max_triangles, "max_triangles");
        return Err(IoError::Mesh(m));
    }
    join(parts).map_err(|(line, message)| {
        IoError::Mesh(match line {
            Some(l) => format!("line {l}: {message}"),
            None => message,
        })
    })
}

/// Byte ranges of about `pieces` chunks of whole lines (one below [`CHUNK_BYTES`] per chunk).
fn split_lines(bytes: &[u8], pieces: usize) -> Vec<(usize, usize)> {
    let size = (bytes.len() / pieces.max(1)).max(CHUNK_BYTES);
    let mut out = Vec::new();
    let mut start = 0;
    while start < bytes.len() {
        let mut end = (start + size).min(bytes.len());
        // end after a newline, so that no line is cut
        while end < bytes.len() && bytes[end - 1] != b'\n' {
            end += 1;
        }
        out.push((start, end));
        start = end;
    }
    out
}

/// Which list a face corner's index refers to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Attr {
    Position,
    Uv,
    Normal,
}

/// What one chunk of lines holds. Face corners are kept as three lists of indices (of
/// positions, and of uvs and normals, which stay empty until a corner has one); absolute
/// indices count from the start of the file, relative ones wait in `relative` until the
/// vertices of the chunks before are counted.
#[derive(Default)]
struct Chunk {
    positions: Vec<Vec3>,
    uvs: Vec<Vec2>,
    normals: Vec<Vec3>,
    p: Vec<u32>,
    t: Vec<u32>,
    n: Vec<u32>,
    /// (list, corner, index counted from this chunk's first vertex (may be negative), line).
    relative: Vec<(Attr, u32, i64, u32)>,
    /// The largest absolute index into each list, with its line, to check against the totals.
    largest: [Option<(u32, u32)>; 3],
    /// Newlines in the chunk: the lines before the next one.
    newlines: usize,
}

/// A face corner's index into one list, as written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Index {
    /// Counted from the start of the file (0-based).
    Absolute(u32),
    /// Counted from the chunk's first entry of the list (before it when negative).
    Relative(i64),
    /// Not given.
    None,
}

type LineError = (Option<usize>, String);

/// Reads the lines of one chunk. Line numbers in errors count from the chunk's start;
/// relative indices resolve at once in the `first` chunk.
fn read_chunk(text: &[u8], first: bool) -> Result<Chunk, (usize, String)> {
    let mut c = Chunk::default();
    let mut corners: Vec<[Index; 3]> = Vec::new();
    for (i, line) in text.split(|&b| b == b'\n').enumerate() {
        c.newlines = i;
        let at = |e: String| (i + 1, e);
        let mut tok = line.split(|b| b.is_ascii_whitespace()).filter(|t| !t.is_empty());
        let Some(key) = tok.next() else { continue };
        match key {
            b"v" => {
                let p = vec3(&mut tok).map_err(at)?;
                if !p.is_finite() {
                    return Err(at("a vertex position is not a finite number".into()));
                }
                c.positions.push(p);
            }
            b"vn" => c.normals.push(vec3(&mut tok).map_err(at)?),
            b"vt" => {
                let u = number(tok.next()).map_err(at)?;
                let v = match tok.next() {
                    Some(t) => number(Some(t)).map_err(at)?,
                    None => 0.0,
                };
                c.uvs.push(Vec2::new(u, v));
            }
            b"f" => {
                corners.clear();
                for t in tok {
                    corners.push(c.corner(t, first).map_err(at)?);
                }
                if corners.len() < 3 {
                    return Err(at(format!(
                        "a face needs at least 3 vertices, this one has {}",
                        corners.len()
                    )));
                }
                for k in 1..corners.len() - 1 {
                    for corner in [corners[0], corners[k], corners[k + 1]] {
                        c.push_corner(corner, i as u32 + 1);
                    }
                }
            }
            _ => {} // comments and statements that make no surface
        }
    }
    let len = c.p.len();
    for list in [&mut c.t, &mut c.n] {
        if !list.is_empty() {
            list.resize(len, NONE);
        }
    }
    Ok(c)
}

impl Chunk {
    /// One face corner `v`, `v/t`, `v//n` or `v/t/n`: its indices of position, uv and normal.
    fn corner(&self, tok: &[u8], first: bool) -> Result<[Index; 3], String> {
        let mut parts = tok.split(|&b| b == b'/');
        let p = parts.next().unwrap_or_default();
        let (t, n) = (parts.next().unwrap_or_default(), parts.next().unwrap_or_default());
        if parts.next().is_some() {
            return Err(format!("`{}` is not a face vertex", String::from_utf8_lossy(tok)));
        }
        let p = self.index(p, Attr::Position, first)?;
        let t = if t.is_empty() { Index::None } else { self.index(t, Attr::Uv, first)? };
        let n = if n.is_empty() { Index::None } else { self.index(n, Attr::Normal, first)? };
        Ok([p, t, n])
    }

    /// A 1-based index, or a negative one counted back from the last entry read (resolved at
    /// once in the file's first chunk).
    fn index(&self, tok: &[u8], attr: Attr, first: bool) -> Result<Index, String> {
        let what = || format!("`{}` is not a vertex index", String::from_utf8_lossy(tok));
        let (neg, digits) = match tok.split_first() {
            Some((b'-', rest)) => (true, rest),
            _ => (false, tok),
        };
        if digits.is_empty() || digits.len() > 10 || !digits.iter().all(u8::is_ascii_digit) {
            return Err(what());
        }
        let k = digits.iter().fold(0i64, |a, &d| a * 10 + (d - b'0') as i64);
        if k == 0 {
            return Err("vertex index 0: OBJ counts vertices from 1".into());
        }
        if !neg {
            return Ok(Index::Absolute(u32::try_from(k - 1).map_err(|_| what())?));
        }
        let local = self.count(attr) as i64 - k;
        if !first {
            return Ok(Index::Relative(local));
        }
        u32::try_from(local)
            .map(Index::Absolute)
            .map_err(|_| format!("index -{k} goes back past the first {}", attr.noun()))
    }

    fn count(&self, attr: Attr) -> usize {
        match attr {
            Attr::Position => self.positions.len(),
            Attr::Uv => self.uvs.len(),
            Attr::Normal => self.normals.len(),
        }
    }

    /// Appends a triangle corner of a face on `line`. The uv and normal lists are filled in
    /// only from the first corner that has one (with `NONE` for the corners before).
    fn push_corner(&mut self, corner: [Index; 3], line: u32) {
        let k = self.p.len();
        let attrs = [Attr::Position, Attr::Uv, Attr::Normal];
        let [p, t, n] = corner.map(|i| match i {
            Index::Absolute(v) => v,
            Index::Relative(_) => 0, // a placeholder until `join`
            Index::None => NONE,
        });
        for (attr, i) in attrs.into_iter().zip(corner) {
            match i {
                Index::Absolute(v) => {
                    let l = &mut self.largest[attr as usize];
                    if l.is_none_or(|(m, _)| v > m) {
                        *l = Some((v, line));
                    }
                }
                Index::Relative(local) => self.relative.push((attr, k as u32, local, line)),
                Index::None => {}
            }
        }
        self.p.push(p);
        for (list, v) in [(&mut self.t, t), (&mut self.n, n)] {
            if v != NONE {
                list.resize(k, NONE);
                list.push(v);
            }
        }
    }
}

impl Attr {
    fn noun(self) -> &'static str {
        match self {
            Attr::Position => "vertex",
            Attr::Uv => "texture coordinate",
            Attr::Normal => "normal",
        }
    }
}

/// Joins the chunks in file order into one mesh; the first error in the file wins.
fn join(parts: Vec<Result<Chunk, (usize, String)>>) -> Result<MeshData, LineError> {
    let mut line0 = 0; // lines before the chunk
    let mut all = Chunk::default();
    for part in parts {
        let mut c = part.map_err(|(l, e)| (Some(line0 + l), e))?;
        let base = [all.positions.len(), all.uvs.len(), all.normals.len()];
        let corner0 = all.p.len();
        for &(attr, corner, local, line) in &c.relative {
            let i = base[attr as usize] as i64 + local;
            let i = u32::try_from(i).map_err(|_| {
                let l = Some(line0 + line as usize);
                (l, format!("a relative vertex index goes back past the first {}", attr.noun()))
            })?;
            let k = corner as usize;
            match attr {
                Attr::Position => c.p[k] = i,
                Attr::Uv => c.t[k] = i,
                Attr::Normal => c.n[k] = i,
            }
        }
        for (slot, &l) in c.largest.iter().enumerate() {
            if let Some((i, line)) = l {
                if all.largest[slot].is_none_or(|(m, _)| i > m) {
                    all.largest[slot] = Some((i, (line0 + line as usize) as u32));
                }
            }
        }
        all.positions.append(&mut c.positions);
        all.uvs.append(&mut c.uvs);
        all.normals.append(&mut c.normals);
        for (list, mut more) in [(&mut all.t, c.t), (&mut all.n, c.n)] {
            if !more.is_empty() || !list.is_empty() {
                list.resize(corner0, NONE);
                if more.is_empty() {
                    more.resize(c.p.len(), NONE);
                }
                list.append(&mut more);
            }
        }
        all.p.append(&mut c.p);
        line0 += c.newlines;
    }
    let counts = [all.positions.len(), all.uvs.len(), all.normals.len()];
    for (slot, attr) in [Attr::Position, Attr::Uv, Attr::Normal].into_iter().enumerate() {
        let Some((i, line)) = all.largest[slot] else { continue };
        if i as usize >= counts[slot] {
            return Err((
                Some(line as usize),
                format!(
                    "a face refers to {} {}, but the file has {}",
                    attr.noun(),
                    i + 1,
                    counts[slot]
                ),
            ));
        }
    }
    if all.p.is_empty() {
        return Err((None, "the OBJ file has no faces".into()));
    }
    Ok(single_index(all))
}

/// One index per corner for positions, uvs and normals together: uvs and normals are kept only
/// when every corner has one, and a vertex is made for each distinct (position, uv, normal).
fn single_index(c: Chunk) -> MeshData {
    let has_t = !c.t.is_empty() && !c.t.contains(&NONE);
    let has_n = !c.n.is_empty() && !c.n.contains(&NONE);
    let triangles = |idx: &[u32]| idx.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
    if !has_t && !has_n {
        return MeshData { indices: triangles(&c.p), positions: c.positions, ..Default::default() };
    }
    let mut map = std::collections::HashMap::with_capacity(c.positions.len());
    let mut out = MeshData::default();
    let mut idx = Vec::with_capacity(c.p.len());
    for k in 0..c.p.len() {
        let key = (c.p[k], if has_t { c.t[k] } else { NONE }, if has_n { c.n[k] } else { NONE });
        let v = *map.entry(key).or_insert_with(|| {
            out.positions.push(c.positions[key.0 as usize]);
            if has_t {
                out.uvs.push(c.uvs[key.1 as usize]);
            }
            if has_n {
                out.normals.push(c.normals[key.2 as usize]);
            }
            out.positions.len() as u32 - 1
        });
        idx.push(v);
    }
    out.indices = triangles(&idx);
    out
}

fn number(tok: Option<&[u8]>) -> Result<f32, String> {
    let tok = tok.ok_or("a number is missing")?;
    std::str::from_utf8(tok)
        .ok()
        .and_then(|s| s.parse::<f32>().ok())
        .ok_or_else(|| format!("`{}` is not a number", String::from_utf8_lossy(tok)))
}

fn vec3<'a>(tok: &mut impl Iterator<Item = &'a [u8]>) -> Result<Vec3, String> {
    Ok(Vec3::new(number(tok.next())?, number(tok.next())?, number(tok.next())?))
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

    fn message(bytes: &[u8]) -> String {
        parse_obj(bytes).unwrap_err().to_string()
    }

    #[test]
    fn errors_name_the_line() {
        let tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
        assert!(message(format!("{tri}\nv 1 x 0\n").as_bytes()).contains("line 5: `x` is not"));
        assert!(message(format!("{tri}f 1 2 4\n").as_bytes()).contains("line 4: a face refers"));
        assert!(message(format!("{tri}f 1 2 0\n").as_bytes()).contains("line 4: vertex index 0"));
        assert!(message(format!("{tri}f 1 -4 3\n").as_bytes()).contains("line 4:"));
        assert!(message(format!("{tri}f 1 2\n").as_bytes()).contains("line 4: a face needs"));
        assert!(message(format!("{tri}v inf 0 0\n").as_bytes()).contains("not a finite"));
        assert!(message(tri.as_bytes()).contains("no faces"));
    }

    #[test]
    fn a_texture_coordinate_may_give_u_alone() {
        let m = parse_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5\nf 1/1 2/1 3/1\n").unwrap();
        assert_eq!(m.uvs, vec![Vec2::new(0.5, 0.0); 3]);
    }

    #[test]
    fn relative_indices_count_back_from_the_last_vertex() {
        let m = parse_obj(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -1 -2\n").unwrap();
        let tri = |t: [u32; 3]| t.map(|i| m.positions[i as usize]);
        assert_eq!(tri(m.indices[0]), [Vec3::ZERO, Vec3::X, Vec3::Y]);
        assert_eq!(tri(m.indices[1]), [Vec3::ZERO, Vec3::splat(5.0), Vec3::Y]);
    }

    /// A mesh written as many chunks as it would be in a file of megabytes.
    fn grid(n: usize, relative: bool, with_attrs: bool) -> String {
        let mut s = String::from("# grid\no grid\n");
        for j in 0..=n {
            for i in 0..=n {
                s.push_str(&format!(
                    "v {} {} {}\r\n",
                    i as f32 * 0.5,
                    j as f32 * 0.25,
                    (i * j) % 7
                ));
                if with_attrs {
                    s.push_str(&format!("vt {} {}\nvn 0 0 1\n", i as f32 / n as f32, j as f32));
                }
            }
            if j == 0 {
                continue;
            }
            s.push_str("g row\nusemtl m\n");
            for i in 0..n {
                let k = |a: usize, b: usize| b * (n + 1) + a + 1;
                let total = (j + 1) * (n + 1);
                let r = |x: usize| {
                    let i = if relative { format!("-{}", total + 1 - x) } else { x.to_string() };
                    if with_attrs {
                        format!("{i}/{i}/{i}")
                    } else {
                        i
                    }
                };
                let c = [k(i, j - 1), k(i + 1, j - 1), k(i + 1, j), k(i, j)];
                s.push_str(&format!("f {} {} {} {}\n", r(c[0]), r(c[1]), r(c[2]), r(c[3])));
            }
        }
        s
    }

    #[test]
    fn a_file_read_in_chunks_is_the_file_read_whole() {
        for (relative, attrs) in [(false, false), (true, false), (false, true), (true, true)] {
            let text = grid(300, relative, attrs);
            assert!(text.len() > 2 * CHUNK_BYTES, "{} bytes", text.len());
            let whole = join(vec![Ok(read_chunk(text.as_bytes(), true).unwrap())]).unwrap();
            let chunked = parse_obj(text.as_bytes()).unwrap();
            assert_eq!(chunked, whole, "relative {relative}, attributes {attrs}");
            assert_eq!(chunked.indices.len(), 2 * 300 * 300);
            let absolute = parse_obj(grid(300, false, attrs).as_bytes()).unwrap();
            assert_eq!(chunked, absolute);
        }
    }

    #[test]
    fn an_error_in_a_later_chunk_names_its_line_in_the_file() {
        let mut text = grid(300, false, false);
        let lines = text.lines().count();
        text.push_str("f 1 2 x\n");
        assert!(text.len() > 2 * CHUNK_BYTES);
        let e = message(text.as_bytes());
        assert!(e.contains(&format!("line {}: `x` is not a vertex index", lines + 1)), "{e}");
    }

    #[test]
    fn the_same_triangles_as_tobj() {
        let samples = [
            grid(12, false, true),
            grid(9, true, false),
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nvn 1 0 0\n\
             f 1//1 2//1 3//2 4//2 5//1\nf 5//2 4//1 1//1\n"
                .to_string(),
            "v 0 0 0 1\nv 1 0 0 1\nv 0 1 0\nvt 0.5 0\nvt 1 1 0\nvt 0 1\nf 1/1 2/2 3/3\n\
             o second\nv 2 2 2\nf 1/3 -1/2 3/1\n"
                .to_string(),
        ];
        for text in samples {
            let ours = parse_obj(text.as_bytes()).unwrap();
            let opts =
                tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
            let mut reader = std::io::BufReader::new(std::io::Cursor::new(text.as_bytes()));
            let (models, _) =
                tobj::load_obj_buf(&mut reader, &opts, |_| Err(tobj::LoadError::OpenFileFailed))
                    .unwrap();
            let mut theirs = Vec::new();
            for m in &models {
                let mesh = &m.mesh;
                for &i in &mesh.indices {
                    let i = i as usize;
                    let p = &mesh.positions[3 * i..3 * i + 3];
                    let n = mesh.normals.get(3 * i..3 * i + 3).unwrap_or(&[]);
                    let t = mesh.texcoords.get(2 * i..2 * i + 2).unwrap_or(&[]);
                    theirs.push([p, n, t].concat());
                }
            }
            let mut mine = Vec::new();
            for &i in ours.indices.iter().flatten() {
                let i = i as usize;
                let mut v = ours.positions[i].to_array().to_vec();
                if !ours.normals.is_empty() {
                    v.extend(ours.normals[i].to_array());
                }
                if !ours.uvs.is_empty() {
                    v.extend(ours.uvs[i].to_array());
                }
                mine.push(v);
            }
            assert_eq!(mine, theirs, "{text}");
        }
    }
}

//! Objects made of triangles: `smooth_triangle`, `mesh { triangle { } smooth_triangle { } }`,
//! `mesh2 { vertex_vectors normal_vectors face_indices normal_indices }` and `polygon`
//! (POV-Ray 3.7 manual, sections 3.4.5.2.5-3.4.5.2.6 and 3.4.5.3.6), as Sahne's triangles.
//!
//! A polygon's points are split into parts where a point repeats the first point of its part
//! (POV-Ray's rule); the parts are filled by the even-odd rule, as POV-Ray fills them (a part
//! inside another is a hole), each hole bridged to its outline, and cut into triangles by ear
//! clipping in the polygon's plane (Meisters, "Polygons have ears", 1975). The triangles of a
//! mesh take the mesh's texture; their own textures and mesh2's `texture_list` and
//! `uv_vectors` are warnings.

use crate::block::{Block, Item};
use crate::error::{Loc, PovError};
use crate::value::Value;

/// A triangle: its corners and, for a smooth one, its corner normals (POV-Ray space).
pub(super) type Tri = ([[f64; 3]; 3], Option<[[f64; 3]; 3]>);

fn vec3(v: &Value, loc: &Loc) -> Result<[f64; 3], PovError> {
    v.vec3().map_err(|m| PovError::new(loc.clone(), m))
}

/// The values of a block, in order, with their places (words and blocks are skipped).
fn values(b: &Block) -> Vec<(&Value, &Loc)> {
    b.items
        .iter()
        .filter_map(|i| match i {
            Item::Value(v, l) => Some((v, l)),
            _ => None,
        })
        .collect()
}

/// The corners (and normals) of a `triangle` or `smooth_triangle` block.
pub(super) fn triangle(b: &Block) -> Result<Tri, PovError> {
    let v = values(b);
    let smooth = b.kind == "smooth_triangle";
    let need = if smooth { 6 } else { 3 };
    if v.len() < need {
        let what = if smooth { "three corners, each with its normal" } else { "three corners" };
        return Err(PovError::new(b.loc.clone(), format!("`{}` needs {what}", b.kind)));
    }
    let at = |i: usize| vec3(v[i].0, v[i].1);
    if smooth {
        Ok(([at(0)?, at(2)?, at(4)?], Some([at(1)?, at(3)?, at(5)?])))
    } else {
        Ok(([at(0)?, at(1)?, at(2)?], None))
    }
}

/// The triangles of a `mesh` block, and warnings (their places and texts).
pub(super) fn mesh(b: &Block, warn: &mut Vec<(Loc, String)>) -> Result<Vec<Tri>, PovError> {
    let mut out = Vec::new();
    for i in &b.items {
        if let Item::Block(t) = i {
            if matches!(t.kind.as_str(), "triangle" | "smooth_triangle") {
                out.push(triangle(t)?);
                if t.items.iter().any(|i| matches!(i, Item::Block(_) | Item::Word(..))) {
                    warn.push((
                        t.loc.clone(),
                        "a mesh triangle's own texture is not rendered".into(),
                    ));
                }
            }
        }
    }
    Ok(out)
}

/// The numbered list of a mesh2 block (`vertex_vectors { 3, <..>, <..>, <..> }`): its entries.
fn list<'b>(b: &'b Block, loc: &Loc) -> Result<Vec<(&'b Value, &'b Loc)>, PovError> {
    let v = values(b);
    let Some(((n, _), rest)) = v.split_first() else {
        return Err(PovError::new(loc.clone(), format!("`{}` needs its count first", b.kind)));
    };
    let n = n.float().map_err(|m| PovError::new(b.loc.clone(), m))?;
    if !(n >= 0.0 && n as usize <= rest.len()) {
        let msg = format!("`{}` says {n} entries and has {}", b.kind, rest.len());
        return Err(PovError::new(b.loc.clone(), msg));
    }
    Ok(rest.to_vec())
}

/// The triangles of a `mesh2` block.
pub(super) fn mesh2(b: &Block, warn: &mut Vec<(Loc, String)>) -> Result<Vec<Tri>, PovError> {
    let find = |k: &str| {
        b.items.iter().find_map(|i| match i {
            Item::Block(x) if x.kind == k => Some(x.clone()),
            _ => None,
        })
    };
    let Some(vb) = find("vertex_vectors") else {
        return Err(PovError::new(b.loc.clone(), "`mesh2` needs `vertex_vectors`"));
    };
    let Some(fb) = find("face_indices") else {
        return Err(PovError::new(b.loc.clone(), "`mesh2` needs `face_indices`"));
    };
    let points: Vec<[f64; 3]> =
        list(&vb, &b.loc)?.iter().map(|(v, l)| vec3(v, l)).collect::<Result<_, _>>()?;
    let normals: Option<Vec<[f64; 3]>> = match find("normal_vectors") {
        Some(nb) => {
            Some(list(&nb, &b.loc)?.iter().map(|(v, l)| vec3(v, l)).collect::<Result<_, _>>()?)
        }
        None => None,
    };
    // face entries are vectors; a texture index (a float) may follow each
    let triples = |blk: &Block| -> Result<Vec<([usize; 3], Loc)>, PovError> {
        let mut t = Vec::new();
        for (v, l) in list(blk, &b.loc)? {
            if let Value::Vector(c) = v {
                let idx = |x: f64| x.max(0.0) as usize;
                if c.len() < 3 || c.iter().any(|x| *x < 0.0 || x.fract() != 0.0) {
                    return Err(PovError::new(l.clone(), "a face is three whole indices"));
                }
                t.push(([idx(c[0]), idx(c[1]), idx(c[2])], l.clone()));
            }
        }
        Ok(t)
    };
    let faces = triples(&fb)?;
    let normal_faces = match find("normal_indices") {
        Some(nb) => Some(triples(&nb)?),
        // without normal_indices the normals are the vertices' own
        None => None,
    };
    for k in ["uv_vectors", "texture_list", "uv_indices"] {
        if let Some(x) = find(k) {
            warn.push((x.loc.clone(), format!("mesh2 `{k}` is not rendered")));
        }
    }
    let get = |list: &[[f64; 3]], i: usize, loc: &Loc| {
        list.get(i).copied().ok_or_else(|| {
            PovError::new(loc.clone(), format!("index {i} is outside the {} entries", list.len()))
        })
    };
    let mut out = Vec::with_capacity(faces.len());
    for (k, (f, loc)) in faces.iter().enumerate() {
        let p = [get(&points, f[0], loc)?, get(&points, f[1], loc)?, get(&points, f[2], loc)?];
        let n = match (&normals, &normal_faces) {
            (Some(ns), Some(nf)) => {
                let (g, l) = nf.get(k).ok_or_else(|| {
                    PovError::new(loc.clone(), "normal_indices has fewer faces than face_indices")
                })?;
                Some([get(ns, g[0], l)?, get(ns, g[1], l)?, get(ns, g[2], l)?])
            }
            (Some(ns), None) => {
                Some([get(ns, f[0], loc)?, get(ns, f[1], loc)?, get(ns, f[2], loc)?])
            }
            _ => None,
        };
        out.push((p, n));
    }
    Ok(out)
}

/// The triangles of a `polygon { n, p1 .. pn }` block.
pub(super) fn polygon(b: &Block) -> Result<Vec<Tri>, PovError> {
    let v = values(b);
    let Some(((n, _), rest)) = v.split_first() else {
        return Err(PovError::new(b.loc.clone(), "`polygon` needs its number of points"));
    };
    let n = n.float().map_err(|m| PovError::new(b.loc.clone(), m))?;
    if !(n >= 3.0 && n as usize <= rest.len()) {
        return Err(PovError::new(
            b.loc.clone(),
            format!("`polygon` says {n} points and has {}", rest.len()),
        ));
    }
    let pts: Vec<[f64; 3]> =
        rest[..n as usize].iter().map(|(v, l)| vec3(v, l)).collect::<Result<_, _>>()?;
    // parts: a part ends where its first point comes again
    let mut parts: Vec<Vec<[f64; 3]>> = Vec::new();
    let mut cur: Vec<[f64; 3]> = Vec::new();
    for p in pts {
        if cur.len() >= 3 && cur[0] == p {
            parts.push(std::mem::take(&mut cur));
        } else {
            cur.push(p);
        }
    }
    if cur.len() >= 3 {
        parts.push(cur);
    }
    Ok(fill_even_odd(&parts).into_iter().map(|t| (t, None)).collect())
}

/// The plane of a polygon as a projection: the two axes kept and the sign that keeps the
/// winding counter-clockwise (from Newell's normal of `p`).
fn projection(p: &[[f64; 3]]) -> (usize, usize, f64) {
    let mut nrm = [0.0; 3];
    for i in 0..p.len() {
        let (a, b) = (p[i], p[(i + 1) % p.len()]);
        nrm[0] += (a[1] - b[1]) * (a[2] + b[2]);
        nrm[1] += (a[2] - b[2]) * (a[0] + b[0]);
        nrm[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    // drop the axis the normal is largest along
    let k = (0..3).max_by(|&i, &j| nrm[i].abs().total_cmp(&nrm[j].abs())).unwrap_or(2);
    let (u, w) = [(1, 2), (2, 0), (0, 1)][k];
    (u, w, if nrm[k] < 0.0 { -1.0 } else { 1.0 })
}

fn signed_area(q: &[(f64, f64)]) -> f64 {
    let n = q.len();
    (0..n).map(|i| q[i].0 * q[(i + 1) % n].1 - q[(i + 1) % n].0 * q[i].1).sum::<f64>() / 2.0
}

/// Whether `x` lies inside the outline `q` (crossing parity).
fn inside(q: &[(f64, f64)], x: (f64, f64)) -> bool {
    let mut c = false;
    for i in 0..q.len() {
        let (a, b) = (q[i], q[(i + 1) % q.len()]);
        if (a.1 > x.1) != (b.1 > x.1) && x.0 < a.0 + (x.1 - a.1) / (b.1 - a.1) * (b.0 - a.0) {
            c = !c;
        }
    }
    c
}

/// Whether segments ab and cd cross (touching at an end does not count).
fn crosses(a: (f64, f64), b: (f64, f64), c: (f64, f64), d: (f64, f64)) -> bool {
    let o = |p: (f64, f64), q: (f64, f64), r: (f64, f64)| {
        (q.0 - p.0) * (r.1 - p.1) - (q.1 - p.1) * (r.0 - p.0)
    };
    o(a, b, c) * o(a, b, d) < 0.0 && o(c, d, a) * o(c, d, b) < 0.0
}

/// Triangles filling the parts of a polygon by the even-odd rule, as POV-Ray fills them: a
/// part inside an odd number of others is a hole, joined to the part around it by a bridge to
/// the nearest corner it reaches without crossing an edge (Eberly, "Triangulation by ear
/// clipping", 2002), then the whole is ear-clipped.
fn fill_even_odd(parts: &[Vec<[f64; 3]>]) -> Vec<[[f64; 3]; 3]> {
    let Some(big) = parts.iter().max_by_key(|p| p.len()) else { return Vec::new() };
    let (u, w, s) = projection(big);
    let flat = |p: &[[f64; 3]]| -> Vec<(f64, f64)> { p.iter().map(|v| (v[u], s * v[w])).collect() };
    let q: Vec<Vec<(f64, f64)>> = parts.iter().map(|p| flat(p)).collect();
    // how many parts each part lies in
    let depth: Vec<usize> = (0..parts.len())
        .map(|i| (0..parts.len()).filter(|&j| j != i && inside(&q[j], q[i][0])).count())
        .collect();
    let mut out = Vec::new();
    for (i, outer) in parts.iter().enumerate() {
        if depth[i] % 2 == 1 {
            continue;
        }
        // a counter-clockwise outline and clockwise holes (those directly inside it)
        let mut poly: Vec<[f64; 3]> = outer.clone();
        if signed_area(&q[i]) < 0.0 {
            poly.reverse();
        }
        let mut holes: Vec<Vec<[f64; 3]>> = (0..parts.len())
            .filter(|&j| depth[j] == depth[i] + 1 && inside(&q[i], q[j][0]))
            .map(|j| {
                let mut h = parts[j].clone();
                if signed_area(&q[j]) > 0.0 {
                    h.reverse();
                }
                h
            })
            .collect();
        // the hole reaching furthest along the first axis first
        let reach = |h: &Vec<[f64; 3]>| h.iter().map(|v| v[u]).fold(f64::MIN, f64::max);
        holes.sort_by(|a, b| reach(b).total_cmp(&reach(a)));
        for (k, hole) in holes.iter().enumerate() {
            let (hq, pq) = (flat(hole), flat(&poly));
            let mi = (0..hq.len()).max_by(|&a, &b| hq[a].0.total_cmp(&hq[b].0)).unwrap_or(0);
            let m = hq[mi];
            let later: Vec<Vec<(f64, f64)>> = holes[k + 1..].iter().map(|h| flat(h)).collect();
            let ring = |r: &[(f64, f64)], a, b| {
                (0..r.len()).any(|e| crosses(a, b, r[e], r[(e + 1) % r.len()]))
            };
            let blocked =
                |a, b| ring(&pq, a, b) || ring(&hq, a, b) || later.iter().any(|r| ring(r, a, b));
            let dist = |j: usize| (pq[j].0 - m.0).powi(2) + (pq[j].1 - m.1).powi(2);
            let best = (0..pq.len())
                .filter(|&j| !blocked(m, pq[j]))
                .min_by(|&a, &b| dist(a).total_cmp(&dist(b)));
            let Some(j) = best else { continue };
            let mut merged = poly[..=j].to_vec();
            merged.extend((0..=hole.len()).map(|t| hole[(mi + t) % hole.len()]));
            merged.extend_from_slice(&poly[j..]);
            poly = merged;
        }
        out.extend(ear_clip(&poly));
    }
    out
}

/// Triangles covering the simple polygon `p` (ear clipping in the plane of Newell's normal).
fn ear_clip(p: &[[f64; 3]]) -> Vec<[[f64; 3]; 3]> {
    let (u, w, s) = projection(p);
    let q: Vec<(f64, f64)> = p.iter().map(|v| (v[u], s * v[w])).collect();
    let cross = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| {
        (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
    };
    let mut idx: Vec<usize> = (0..p.len()).collect();
    let mut out = Vec::new();
    let mut guard = 0;
    while idx.len() > 3 && guard < 4 * p.len() * p.len() {
        guard += 1;
        let n = idx.len();
        let ear = (0..n).find(|&i| {
            let (a, b, c) = (q[idx[(i + n - 1) % n]], q[idx[i]], q[idx[(i + 1) % n]]);
            if cross(a, b, c) <= 0.0 {
                return false;
            }
            idx.iter().all(|&j| {
                let x = q[j];
                [a, b, c].contains(&x)
                    || !(cross(a, b, x) >= 0.0 && cross(b, c, x) >= 0.0 && cross(c, a, x) >= 0.0)
            })
        });
        // no ear (a degenerate or self-crossing outline): cut at the first corner
        let i = ear.unwrap_or(0);
        out.push([p[idx[(i + n - 1) % n]], p[idx[i]], p[idx[(i + 1) % n]]]);
        idx.remove(i);
    }
    if idx.len() == 3 {
        out.push([p[idx[0]], p[idx[1]], p[idx[2]]]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area(t: &[[f64; 3]; 3]) -> f64 {
        let (a, b, c) = (t[0], t[1], t[2]);
        let (u, v) =
            ([b[0] - a[0], b[1] - a[1], b[2] - a[2]], [c[0] - a[0], c[1] - a[1], c[2] - a[2]]);
        let x = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
        0.5 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
    }

    #[test]
    fn a_part_inside_another_is_a_hole() {
        // a square of side 4 with a square hole of side 2, as the "O" of polygon.pov
        let outer = vec![[0.0, 0.0, 0.0], [4.0, 0.0, 0.0], [4.0, 4.0, 0.0], [0.0, 4.0, 0.0]];
        let hole = vec![[1.0, 1.0, 0.0], [3.0, 1.0, 0.0], [3.0, 3.0, 0.0], [1.0, 3.0, 0.0]];
        let t = fill_even_odd(&[outer.clone(), hole]);
        let total: f64 = t.iter().map(area).sum();
        assert!((total - 12.0).abs() < 1e-9, "{total} in {} triangles", t.len());
        for tri in &t {
            let q: Vec<(f64, f64)> = tri.iter().map(|v| (v[0], v[1])).collect();
            assert!(!inside(&q, (2.0, 2.0)), "{tri:?} covers the hole");
        }
        // two parts apart are both filled
        let apart = vec![[10.0, 0.0, 0.0], [11.0, 0.0, 0.0], [11.0, 1.0, 0.0]];
        let t = fill_even_odd(&[outer, apart]);
        assert!((t.iter().map(area).sum::<f64>() - 16.5).abs() < 1e-9);
    }

    #[test]
    fn ear_clipping_covers_a_concave_outline_exactly() {
        // an L of area 3, in the xz plane, both windings
        let l = [
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [2.0, 0.0, 1.0],
            [1.0, 0.0, 1.0],
            [1.0, 0.0, 2.0],
            [0.0, 0.0, 2.0],
        ];
        for pts in [l.to_vec(), l.iter().rev().copied().collect()] {
            let t = ear_clip(&pts);
            assert_eq!(t.len(), 4);
            let total: f64 = t.iter().map(area).sum();
            assert!((total - 3.0).abs() < 1e-12, "{total}");
        }
    }
}

//! POV-Ray's implicit surfaces and patches (POV-Ray 3.7 reference, sections "Poly, Cubic and
//! Quartic", "Quadric", "Superquadric Ellipsoid", "Blob", "Bicubic Patch"): `quadric`, `cubic`
//! and `quartic` become Sahne's `poly` of order 2, 3 and 4 (a quadric's ten coefficients put in
//! the poly's order), `poly` keeps its order; `superellipsoid` and `blob` become Sahne's
//! objects of those names; a `bicubic_patch` becomes smooth triangles, the patch evaluated on a
//! grid of `2^u_steps` by `2^v_steps` cells (type 0 as type 1; `flatness` is not needed then).

use super::super::Cursor;
use super::Cx;
use crate::block::{Block, Item};
use crate::error::{Loc, PovError};
use crate::transform::Affine;

/// A blob component in POV-Ray's space: its centre (or a cylinder's base), a cylinder's cap,
/// radius and strength.
pub(super) type Component = ([f64; 3], Option<[f64; 3]>, f64, f64);

/// The most cells a patch is cut in along each side (2^6): finer grids of smooth triangles
/// look the same at any picture size these scenes are drawn at, and cost memory.
const MAX_PATCH_STEPS: u32 = 6;

/// The order and the coefficients (POV-Ray's order) of a `quadric`, `cubic`, `quartic` or
/// `poly` block, read from `c`.
pub(super) fn poly(kind: &str, c: &mut Cursor) -> Result<(u32, Vec<f64>), PovError> {
    let at = c.block.loc.clone();
    let (order, coefficients) = match kind {
        "quadric" => {
            let (a, d, g) = (c.vec3("<A, B, C>")?, c.vec3("<D, E, F>")?, c.vec3("<G, H, I>")?);
            let j = c.float("J")?;
            // A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J, in the
            // poly's order x^2, xy, xz, x, y^2, yz, y, z^2, z, 1
            (2, vec![a[0], d[0], d[1], g[0], a[1], d[2], g[1], a[2], g[2], j])
        }
        "cubic" | "quartic" => {
            let (v, loc) = c.value("the coefficients")?;
            let v = v.components().map_err(|m| PovError::new(loc, m))?;
            (if kind == "cubic" { 3 } else { 4 }, v)
        }
        _ => {
            let order = c.float("the order")?;
            let (v, loc) = c.value("the coefficients")?;
            let v = v.components().map_err(|m| PovError::new(loc.clone(), m))?;
            if !(2.0..=15.0).contains(&order) || order.fract() != 0.0 {
                return Err(PovError::new(
                    loc,
                    format!("a poly's order must be 2 to 15, found {order}"),
                ));
            }
            (order as u32, v)
        }
    };
    let want = exponents(order).len();
    if coefficients.len() != want {
        let msg = format!(
            "`{kind}` of order {order} needs {want} coefficients, found {}",
            coefficients.len()
        );
        return Err(PovError::new(at, msg));
    }
    Ok((order, coefficients))
}

/// The exponents `[i, j, k]` of the monomials `x^i y^j z^k` of `order`, in POV-Ray's order:
/// descending `i`, then `j`, then `k` (as Sahne's `poly` takes them).
fn exponents(order: u32) -> Vec<[u32; 3]> {
    let n = order;
    let mut out = Vec::new();
    for i in (0..=n).rev() {
        for j in (0..=n - i).rev() {
            for k in (0..=n - i - j).rev() {
                out.push([i, j, k]);
            }
        }
    }
    out
}

/// The coefficients of the polynomial seen in the space mirrored in z: the terms of odd powers
/// of z change sign.
pub(super) fn mirrored_poly(order: u32, c: &[f64]) -> Vec<f64> {
    exponents(order).iter().zip(c).map(|(e, &v)| if e[2] % 2 == 1 { -v } else { v }).collect()
}

/// The `<e, n>` of a `superellipsoid` block.
pub(super) fn superellipsoid(c: &mut Cursor) -> Result<(f64, f64), PovError> {
    let (v, loc) = c.value("the exponents <e, n>")?;
    let v = v.components().map_err(|m| PovError::new(loc.clone(), m))?;
    match v[..] {
        [e, n, ..] if e > 0.0 && n > 0.0 => Ok((e, n)),
        // a float is promoted to a vector of it, as POV-Ray promotes it
        [e] if e > 0.0 => Ok((e, e)),
        _ => Err(PovError::new(loc, "a superellipsoid needs exponents <e, n> > 0")),
    }
}

/// Whether `w` is a word of the object `kind` itself (besides its transforms and textures),
/// read with its values from `c`: `sturm` of the polynomials and blobs (Sahne's root isolation
/// is robust anyway), a blob's `threshold`, `component` and `hierarchy` (its bounding tree),
/// a patch's `type`, `flatness`, `u_steps`, `v_steps`, and `accuracy`/`precision` words.
pub(super) fn own_word(kind: &str, w: &str, c: &mut Cursor) -> bool {
    match (kind, w) {
        // an `object` of a declared polynomial may say `sturm` too
        ("quadric" | "cubic" | "quartic" | "poly" | "blob" | "object", "sturm") => true,
        ("blob", "hierarchy") => {
            c.opt_value();
            true
        }
        ("blob", "threshold") => {
            c.opt_value();
            true
        }
        ("blob", "component") => {
            for _ in 0..3 {
                c.opt_value();
            }
            true
        }
        _ => false,
    }
}

/// Whether block `inner` is a part of the object `kind` itself (a blob's components).
pub(super) fn own_block(kind: &str, inner: &str) -> bool {
    kind == "blob" && matches!(inner, "sphere" | "cylinder")
}

impl Cx {
    /// The threshold and components of a `blob` block: `threshold t`, `component s, r, <c>`,
    /// `sphere { <c>, r, [strength] s }` and `cylinder { <a>, <b>, r, [strength] s }`, a
    /// component's own translate, rotate and scale (uniform) applied to it; a component's own
    /// texture is a warning (the blob's texture is drawn).
    pub(super) fn blob(&mut self, b: &Block) -> Result<(f64, Vec<Component>), PovError> {
        let mut c = Cursor::new(b);
        let mut threshold = 1.0;
        let mut out = Vec::new();
        while let Some(item) = c.next() {
            match item {
                Item::Word(w, _) if w == "threshold" => threshold = c.float("the threshold")?,
                Item::Word(w, _) if w == "component" => {
                    let (s, r) = (c.float("the strength")?, c.float("the radius")?);
                    out.push((c.vec3("the centre")?, None, r, s));
                }
                Item::Block(inner) if own_block("blob", &inner.kind) => {
                    out.push(self.blob_component(inner)?)
                }
                _ => {}
            }
        }
        if threshold <= 0.0 {
            return Err(PovError::new(b.loc.clone(), "a blob's threshold must be positive"));
        }
        Ok((threshold, out))
    }

    fn blob_component(&mut self, b: &Block) -> Result<Component, PovError> {
        let mut c = Cursor::new(b);
        let a = c.vec3("the centre")?;
        let cap = if b.kind == "cylinder" { Some(c.vec3("the other end")?) } else { None };
        let r = c.float("the radius")?;
        if let Some(Item::Word(w, _)) = c.items.get(c.i) {
            if w == "strength" {
                c.i += 1;
            }
        }
        let s = c.float("the strength")?;
        let mut m = Affine::IDENTITY;
        while let Some(item) = c.next() {
            match item {
                Item::Word(w, loc) => match self.transform_word(w, loc, &mut c)? {
                    Some(t) => m = m.then(&t),
                    None => {
                        c.opt_value();
                        self.warn(loc, format!("`{w}` of a blob component is not rendered"));
                    }
                },
                other => self.warn(
                    &other.loc(),
                    "a blob component's own texture is not rendered: the blob's is",
                ),
            }
        }
        let k = match m.to_srt() {
            Some(srt) if srt.scale.iter().all(|&s| (s.abs() - srt.scale[0].abs()).abs() < 1e-9) => {
                srt.scale[0].abs()
            }
            _ => {
                self.warn(
                    &b.loc,
                    "a blob component scaled unevenly is drawn with its radius scaled by the mean",
                );
                let d = m.l;
                let det = d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1])
                    - d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0])
                    + d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
                det.abs().cbrt()
            }
        };
        Ok((m.point(a), cap.map(|p| m.point(p)), r * k, s))
    }
}

/// The smooth triangles of a `bicubic_patch` block read from `c` (its words and its 16 control
/// points, four rows of four), with `warn` for what is approximated.
pub(super) fn bicubic(
    c: &mut Cursor,
    warn: &mut Vec<(Loc, String)>,
) -> Result<Vec<super::super::mesh::Tri>, PovError> {
    let (mut us, mut vs) = (3.0, 3.0);
    while let Some(Item::Word(w, loc)) = c.items.get(c.i) {
        c.i += 1;
        match w.as_str() {
            "type" | "flatness" | "accuracy" => {
                c.float("a number")?;
            }
            "u_steps" => us = c.float("a number")?,
            "v_steps" => vs = c.float("a number")?,
            _ => {
                c.i -= 1;
                break;
            }
        }
        let _ = loc;
    }
    let mut p = [[0.0; 3]; 16];
    for (i, q) in p.iter_mut().enumerate() {
        *q = c.vec3(&format!("control point {}", i + 1))?;
    }
    let steps = |s: f64| (s.max(0.0).round() as u32).min(MAX_PATCH_STEPS);
    let (nu, nv) = (1usize << steps(us), 1usize << steps(vs));
    if us > MAX_PATCH_STEPS as f64 || vs > MAX_PATCH_STEPS as f64 {
        let msg = format!("a patch is cut in at most {0} by {0} cells here", 1 << MAX_PATCH_STEPS);
        warn.push((c.block.loc.clone(), msg));
    }
    Ok(patch_triangles(&p, nu, nv))
}

/// The cubic Bernstein polynomials at `t` and their derivatives.
fn bernstein(t: f64) -> ([f64; 4], [f64; 4]) {
    let s = 1.0 - t;
    (
        [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t],
        [-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t],
    )
}

/// The point and normal (`dP/du x dP/dv`, unit; zero where the patch is degenerate) of the
/// Bezier patch of control points `p` (row `j` = v, column `i` = u) at `(u, v)`.
fn patch_at(p: &[[f64; 3]; 16], u: f64, v: f64) -> ([f64; 3], [f64; 3]) {
    let ((bu, du), (bv, dv)) = (bernstein(u), bernstein(v));
    let (mut pt, mut pu, mut pv) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    for j in 0..4 {
        for i in 0..4 {
            let q = p[4 * j + i];
            for k in 0..3 {
                pt[k] += bu[i] * bv[j] * q[k];
                pu[k] += du[i] * bv[j] * q[k];
                pv[k] += bu[i] * dv[j] * q[k];
            }
        }
    }
    (pt, unit(cross(pu, pv)))
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if l > 0.0 && l.is_finite() {
        v.map(|c| c / l)
    } else {
        [0.0; 3]
    }
}

/// The `2 nu nv` smooth triangles of the patch on a grid of `nu` by `nv` cells, wound so that
/// their faces turn to `dP/du x dP/dv`; a corner where the patch is degenerate takes its
/// triangle's face normal.
pub(super) fn patch_triangles(
    p: &[[f64; 3]; 16],
    nu: usize,
    nv: usize,
) -> Vec<super::super::mesh::Tri> {
    let grid: Vec<([f64; 3], [f64; 3])> = (0..=nv)
        .flat_map(|j| (0..=nu).map(move |i| (i as f64 / nu as f64, j as f64 / nv as f64)))
        .map(|(u, v)| patch_at(p, u, v))
        .collect();
    let at = |i: usize, j: usize| grid[j * (nu + 1) + i];
    let mut out = Vec::with_capacity(2 * nu * nv);
    for j in 0..nv {
        for i in 0..nu {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            for [x, y, z] in [[a, b, c], [a, c, d]] {
                let sub = |p: [f64; 3], q: [f64; 3]| [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
                let face = unit(cross(sub(y.0, x.0), sub(z.0, x.0)));
                if face == [0.0; 3] {
                    continue; // a degenerate cell's collapsed half
                }
                let n = [x.1, y.1, z.1].map(|n| if n == [0.0; 3] { face } else { n });
                out.push(([x.0, y.0, z.0], Some(n)));
            }
        }
    }
    out
}

/// Whether `kind` is one of the objects this module reads.
pub(super) fn is_implicit(kind: &str) -> bool {
    matches!(
        kind,
        "quadric" | "cubic" | "quartic" | "poly" | "superellipsoid" | "blob" | "bicubic_patch"
    )
}

impl Cx {
    /// The shape of an object block `b` whose kind [`is_implicit`], its own values read from
    /// `c` (the cursor is left at the modifiers).
    pub(super) fn implicit_shape(
        &mut self,
        b: &Block,
        c: &mut Cursor,
    ) -> Result<super::Shape, PovError> {
        Ok(match b.kind.as_str() {
            "superellipsoid" => {
                let (e, n) = superellipsoid(c)?;
                super::Shape::Superellipsoid(e, n)
            }
            "blob" => {
                let (t, comps) = self.blob(b)?;
                super::Shape::Blob(t, comps)
            }
            "bicubic_patch" => {
                let mut notes = Vec::new();
                let tris = bicubic(c, &mut notes)?;
                for (loc, msg) in notes {
                    self.warn(&loc, msg);
                }
                super::Shape::Mesh(tris)
            }
            kind => {
                let (order, coefficients) = poly(kind, c)?;
                super::Shape::Poly(order, coefficients)
            }
        })
    }
}

/// Why a blob makes no solid, if it does not.
pub(super) fn degenerate_blob(comps: &[Component]) -> Option<&'static str> {
    if comps.iter().any(|&(a, cap, r, s)| r.is_nan() || r <= 0.0 || s == 0.0 || cap == Some(a)) {
        Some("a component needs a radius > 0, a strength not 0 and two different ends")
    } else if !comps.iter().any(|c| c.3 > 0.0) {
        Some("no component has a positive strength")
    } else {
        None
    }
}

//! POV-Ray's `sor`, `lathe` and `prism` ("POV-Ray 3.7 reference", sections 2.4.1.11, 2.4.1.6
//! and 2.4.1.9) as Sahne's objects of the same names. POV-Ray's `sturm` (a slower, surer root
//! solver) is read and ignored: Sahne isolates every real root of these polynomials anyway
//! (between the roots of their derivatives).

use sahne_scene::desc::{
    LatheDesc, ObjectDesc, PrismDesc, SorDesc, SplineDesc, SweepDesc, TransformDesc,
};
use sahne_scene::values::MaterialRef;

use super::super::Cursor;
use crate::block::Item;
use crate::error::PovError;

/// The most points one sweep takes.
const MAX_POINTS: usize = 1 << 16;

/// A swept solid read from its block, in POV-Ray's local space.
pub(super) enum Sweep {
    /// Points `<r, y>`, open.
    Sor(Vec<[f64; 2]>, bool),
    /// The spline and its points `<r, y>`.
    Lathe(SplineDesc, Vec<[f64; 2]>),
    /// The spline, the sweep, the two heights, the points `<x, z>`, open.
    Prism(SplineDesc, SweepDesc, [f64; 2], Vec<[f64; 2]>, bool),
}

/// The spline a keyword names.
fn spline(w: &str) -> Option<SplineDesc> {
    Some(match w {
        "linear_spline" => SplineDesc::Linear,
        "quadratic_spline" => SplineDesc::Quadratic,
        "cubic_spline" => SplineDesc::Cubic,
        "bezier_spline" => SplineDesc::Bezier,
        _ => return None,
    })
}

/// Reads the shape of a `sor`, `lathe` or `prism` block (`kind`) up to its last point: the
/// leading spline and sweep keywords, the heights of a prism, the count and the points.
pub(super) fn read(kind: &str, c: &mut Cursor) -> Result<Sweep, PovError> {
    let (mut sp, mut sweep) = (SplineDesc::Linear, SweepDesc::Linear);
    while let Some(Item::Word(w, loc)) = c.items.get(c.i) {
        match (spline(w), w.as_str()) {
            (Some(s), _) if kind != "sor" => sp = s,
            (_, "linear_sweep") if kind == "prism" => sweep = SweepDesc::Linear,
            (_, "conic_sweep") if kind == "prism" => sweep = SweepDesc::Conic,
            _ => return Err(PovError::new(loc.clone(), format!("unexpected `{w}` in `{kind}`"))),
        }
        c.i += 1;
    }
    let heights = if kind == "prism" {
        [c.float("the first height")?, c.float("the second height")?]
    } else {
        [0.0; 2]
    };
    let (n, loc) = c.value("the number of points")?;
    let n = n.float().map_err(|m| PovError::new(loc.clone(), m))?;
    if !(n >= 0.0 && n.fract() == 0.0 && n <= MAX_POINTS as f64) {
        let msg = format!("the number of points must be a whole number up to {MAX_POINTS}");
        return Err(PovError::new(loc, msg));
    }
    let mut points = Vec::with_capacity(n as usize);
    for _ in 0..n as usize {
        let (v, loc) = c.value("a point")?;
        match v.components() {
            Ok(p) if p.len() >= 2 => points.push([p[0], p[1]]),
            Ok(_) => return Err(PovError::new(loc, "a point needs two components <u, v>")),
            Err(m) => return Err(PovError::new(loc, m)),
        }
    }
    Ok(match kind {
        "sor" => Sweep::Sor(points, false),
        "lathe" => Sweep::Lathe(sp, points),
        _ => Sweep::Prism(sp, sweep, heights, points, false),
    })
}

/// Takes the modifier word `w` of a sweep (`open` of a sor or prism, `sturm`); false for any
/// other word.
pub(super) fn modifier(s: &mut Sweep, w: &str) -> bool {
    match (s, w) {
        (Sweep::Sor(_, open) | Sweep::Prism(.., open), "open") => {
            *open = true;
            true
        }
        (_, "sturm") => true,
        _ => false,
    }
}

/// Sahne's object of the sweep. POV-Ray's sor and lathe turn about y, as Sahne's: the z mirror
/// into Sahne's right-handed space keeps them; a prism's outline point `<a, b>` lies at
/// `x = a, z = b`, mirrored to `z = -b`.
pub(super) fn object(
    s: &Sweep,
    material: Option<MaterialRef>,
    transform: Option<Box<TransformDesc>>,
    mirror: bool,
) -> ObjectDesc {
    match s {
        Sweep::Sor(points, open) => ObjectDesc::Sor(SorDesc {
            name: None,
            material,
            transform,
            points: points.clone(),
            open: *open,
        }),
        Sweep::Lathe(spline, points) => ObjectDesc::Lathe(LatheDesc {
            name: None,
            material,
            transform,
            spline: *spline,
            points: points.clone(),
        }),
        Sweep::Prism(spline, sweep, [h1, h2], points, open) => {
            let flip = if mirror { -1.0 } else { 1.0 };
            ObjectDesc::Prism(PrismDesc {
                name: None,
                material,
                transform,
                spline: *spline,
                sweep: *sweep,
                bottom: *h1,
                top: *h2,
                points: points.iter().map(|&[a, b]| [a, b * flip]).collect(),
                open: *open,
            })
        }
    }
}

/// Why the sweep makes no solid, if it does not (POV-Ray stops at such points; Sahne warns
/// and leaves the object out).
pub(super) fn problem(s: &Sweep) -> Option<String> {
    sahne_scene::sweep_problem(&object(s, None, None, false))
}

/// Whether the sweep is an open sor or prism, which encloses no volume.
pub(super) fn is_open(s: &Sweep) -> bool {
    matches!(s, Sweep::Sor(_, true) | Sweep::Prism(.., true))
}

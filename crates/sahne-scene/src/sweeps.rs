//! The core's swept solids of `sor`, `lathe` and `prism` objects, and the problems of their
//! keys: validation and building ask the same constructors, so a file that validates builds.

use sahne_core::math::Vec2;
use sahne_core::shape::{Lathe, Prism, Shape, Sor, SplineKind, Sweep, SweepError};

use crate::desc::{ObjectDesc, SplineDesc, SweepDesc};
use crate::error::KeyPath;

fn kind(s: SplineDesc) -> SplineKind {
    match s {
        SplineDesc::Linear => SplineKind::Linear,
        SplineDesc::Quadratic => SplineKind::Quadratic,
        SplineDesc::Cubic => SplineKind::Cubic,
        SplineDesc::Bezier => SplineKind::Bezier,
    }
}

fn points(p: &[[f64; 2]]) -> Vec<Vec2> {
    p.iter().map(|&[a, b]| Vec2::new(a as f32, b as f32)).collect()
}

/// The shape of a `sor`, `lathe` or `prism` object before its transform, or why there is
/// none; `None` for other objects.
pub(crate) fn sweep_shape(o: &ObjectDesc) -> Option<Result<Shape, SweepError>> {
    Some(match o {
        ObjectDesc::Sor(s) => Sor::new(&points(&s.points), s.open).map(|s| Shape::Sor(Box::new(s))),
        ObjectDesc::Lathe(l) => {
            Lathe::new(kind(l.spline), &points(&l.points)).map(|l| Shape::Lathe(Box::new(l)))
        }
        ObjectDesc::Prism(p) => {
            let sweep = match p.sweep {
                SweepDesc::Linear => Sweep::Linear,
                SweepDesc::Conic => Sweep::Conic,
            };
            let (h1, h2) = (p.bottom, p.top);
            Prism::new(kind(p.spline), sweep, h1 as f32, h2 as f32, &points(&p.points), p.open)
                .map(|p| Shape::Prism(Box::new(p)))
        }
        _ => return None,
    })
}

/// The problems of a `sor`, `lathe` or `prism` object at `path`, each at the key (or the
/// point) at fault.
pub(crate) fn problems(o: &ObjectDesc, path: &KeyPath) -> Vec<(KeyPath, String)> {
    let (pts, radii): (&[[f64; 2]], bool) = match o {
        ObjectDesc::Sor(s) => (&s.points, true),
        ObjectDesc::Lathe(l) => (&l.points, true),
        ObjectDesc::Prism(p) => (&p.points, false),
        _ => return Vec::new(),
    };
    let at = path.key("points");
    let mut out = Vec::new();
    for (i, q) in pts.iter().enumerate() {
        if !q.iter().all(|c| c.is_finite() && c.abs() < f32::MAX as f64) {
            out.push((at.index(i), format!("must hold finite numbers, found {q:?}")));
        } else if radii && q[0] < 0.0 {
            out.push((
                at.index(i),
                format!("the radius (first number) must be >= 0, found {}", q[0]),
            ));
        }
    }
    if let ObjectDesc::Prism(p) = o {
        for (key, h) in [("bottom", p.bottom), ("top", p.top)] {
            if !h.is_finite() {
                out.push((path.key(key), format!("must be a finite number, found {h}")));
            }
        }
        if p.sweep == SweepDesc::Conic && p.bottom * p.top < 0.0 {
            out.push((
                path.key("top"),
                format!(
                    "a conic sweep's heights must lie on one side of 0, found bottom {} and top {}",
                    p.bottom, p.top
                ),
            ));
        }
    }
    if !out.is_empty() {
        return out;
    }
    match sweep_shape(o) {
        Some(Err(SweepError::HeightsNotIncreasing)) => {
            let n = pts.len();
            let msg = match (2..n - 1).find(|&i| pts[i][1] <= pts[i - 1][1]) {
                Some(i) => (
                    i,
                    format!(
                        "the heights (second numbers) must increase strictly from the second \
                         point to the next-to-last: {} follows {}",
                        pts[i][1],
                        pts[i - 1][1]
                    ),
                ),
                None if pts[2][1] == pts[0][1] => {
                    (0, "the first point's height must differ from the third's".to_string())
                }
                None => (
                    n - 1,
                    "the last point's height must differ from the one two before it".to_string(),
                ),
            };
            out.push((at.index(msg.0), msg.1));
        }
        Some(Err(SweepError::FlatPrism)) => {
            out.push((path.key("top"), "must differ from bottom".to_string()))
        }
        Some(Err(e)) => out.push((at, e.to_string())),
        _ => {}
    }
    out
}

/// Why a `sor`, `lathe` or `prism` object makes no solid (the first of its problems, with the
/// key path below the object), if it does not; `None` for valid ones and other objects. For
/// readers of other formats, which leave such an object out with a warning.
pub fn sweep_problem(o: &ObjectDesc) -> Option<String> {
    problems(o, &KeyPath::root()).into_iter().next().map(|(k, m)| {
        let k = k.to_string();
        if k.is_empty() {
            m
        } else {
            format!("{k}: {m}")
        }
    })
}

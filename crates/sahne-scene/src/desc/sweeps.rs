//! `type = "sor"`, `"lathe"` and `"prism"` (additions to the format, after POV-Ray's objects of
//! the same names): solids swept from spline curves.

use serde::{Deserialize, Serialize};

use super::{ObjectCommon, TransformDesc};
use crate::values::MaterialRef;

/// `spline` of a `lathe` or `prism`: how the points are joined.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SplineDesc {
    /// `"linear"` (default): straight segments between consecutive points.
    #[default]
    Linear,
    /// `"quadratic"`: curves through the points; a curve's first point only sets its slope.
    Quadratic,
    /// `"cubic"`: Catmull-Rom curves through the points; a curve's first and last points only
    /// set slopes.
    Cubic,
    /// `"bezier"`: cubic Bezier segments of 4 points each (end, control, control, end).
    Bezier,
}

/// `sweep` of a `prism`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SweepDesc {
    /// `"linear"` (default): the outline unchanged at every height.
    #[default]
    Linear,
    /// `"conic"`: the outline as given at height 1, scaled by the height (a cone from the
    /// origin).
    Conic,
}

object_desc!(
    /// `type = "sor"`: a surface of revolution about +y through `points` `[r, y]` (at least 4,
    /// `y` increasing strictly from the second point to the next-to-last; the first and last
    /// point differ in `y` from the point two places on): `r^2` is a smooth cubic of `y` between the second and the
    /// next-to-last point, the first and last points setting the slopes at the ends. Closed by
    /// flat discs at both ends unless `open`.
    SorDesc {
        /// `[[r, y], ...]`: radius >= 0 and height.
        points: Vec<[f64; 2]>,
        /// Whether the two end discs are left out; default false.
        #[serde(default)]
        open: bool,
    }
);

object_desc!(
    /// `type = "lathe"`: the spline through `points` `[r, y]` turned about +y. A closed curve
    /// encloses the solid; an open one is closed by flat discs from its ends to the axis,
    /// which bound the solid (a `csg` cut shows them) but are not drawn.
    LatheDesc {
        /// `"linear"` (default), `"quadratic"`, `"cubic"` or `"bezier"`.
        #[serde(default)]
        spline: SplineDesc,
        /// `[[r, y], ...]`, radius >= 0: at least 2 (linear), 3 (quadratic) or 4 (cubic, and a
        /// multiple of 4 for bezier).
        points: Vec<[f64; 2]>,
    }
);

object_desc!(
    /// `type = "prism"`: an outline in the x-z plane (`[x, z]` points; one or more closed
    /// sub-curves, each ending where its first point repeats; inside by the even-odd rule)
    /// swept along y from `bottom` to `top`. Closed by the outline's region at both heights unless
    /// `open`.
    PrismDesc {
        /// `"linear"` (default), `"quadratic"`, `"cubic"` or `"bezier"`.
        #[serde(default)]
        spline: SplineDesc,
        /// `"linear"` (default) or `"conic"`.
        #[serde(default)]
        sweep: SweepDesc,
        /// The height of one end face (POV-Ray's `height1`).
        bottom: f64,
        /// The height of the other end face, not `bottom` (for a conic sweep, on the same
        /// side of 0).
        top: f64,
        /// `[[x, z], ...]`: at least 3 (linear), 4 (quadratic, bezier) or 5 (cubic); a multiple
        /// of 4 for bezier.
        points: Vec<[f64; 2]>,
        /// Whether the two end faces are left out; default false.
        #[serde(default)]
        open: bool,
    }
);

//! The implicit surfaces (additions to the format, after POV-Ray's `poly`, `superellipsoid` and
//! `blob`).

use serde::{Deserialize, Serialize};

use super::{ObjectCommon, TransformDesc, Vec3Desc};
use crate::values::MaterialRef;

fn one() -> f64 {
    1.0
}

object_desc!(
    /// `type = "poly"`: the surface `f(x, y, z) = 0` of a polynomial of `order` 2 to 15, the
    /// solid where `f < 0`; unbounded unless the polynomial closes it (limit it by a `csg`
    /// intersection). POV-Ray's `quadric`, `cubic`, `quartic` and `poly`.
    PolyDesc {
        /// The order, 2 to 15.
        order: u32,
        /// The coefficients of the monomials `x^i y^j z^k` (`i + j + k <= order`), by
        /// descending `i`, then `j`, then `k` (POV-Ray's order): `(order + 1)(order + 2)(order
        /// + 3) / 6` of them, not all 0.
        coefficients: Vec<f64>,
    }
);

object_desc!(
    /// `type = "superellipsoid"`: `(|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) <= 1`, inside the
    /// cube `[-1, 1]^3` (POV-Ray's `superellipsoid { <e, n> }`); the transform places it.
    SuperellipsoidDesc {
        /// `[e, n]`, both > 0: e across the xy plane, n along z; 1 is round, towards 0 square.
        exponents: [f64; 2],
    }
);

/// A component of a `blob`: a sphere (`center`) or a cylinder with round ends (`base` and
/// `cap`), whose field `strength (1 - d^2 / radius^2)^2` acts within `radius` of it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BlobComponentDesc {
    /// The centre of a sphere component (not with `base` and `cap`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center: Option<Vec3Desc>,
    /// One end of a cylinder component.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<Vec3Desc>,
    /// The other end of a cylinder component, not equal to `base`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cap: Option<Vec3Desc>,
    /// The radius of influence, > 0.
    pub radius: f64,
    /// The field at the centre, not 0 (negative subtracts); default 1.
    #[serde(default = "one")]
    pub strength: f64,
}

object_desc!(
    /// `type = "blob"`: the solid where the summed field of `components` exceeds `threshold`
    /// (POV-Ray's `blob`).
    BlobDesc {
        /// The field on the surface, > 0; default 1.
        #[serde(default = "one")]
        threshold: f64,
        /// The components, at least one of positive strength.
        components: Vec<BlobComponentDesc>,
    }
);

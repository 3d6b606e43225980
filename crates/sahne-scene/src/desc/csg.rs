//! `type = "csg"` (an addition to the format): constructive solid geometry.

use serde::{Deserialize, Serialize};

use super::{is_false, ObjectCommon, ObjectDesc, TransformDesc};
use crate::values::MaterialRef;

/// `operation` of a `csg` object.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CsgOperationDesc {
    /// `"union"`: inside any child; every child's surface is drawn, also inside the others.
    Union,
    /// `"merge"`: inside any child, without the surfaces inside other children.
    Merge,
    /// `"intersection"`: inside every child.
    Intersection,
    /// `"difference"`: inside the first child and outside all the others.
    Difference,
}

object_desc!(
    /// `type = "csg"`, an addition to the format: the solid made of `children` by `operation`.
    /// The csg's `material` is the default of children without one; its `transform` applies to
    /// all of them (after their own).
    CsgDesc {
        /// `"union"`, `"merge"`, `"intersection"` or `"difference"`.
        operation: CsgOperationDesc,
        /// The operands, at least one: closed solids (`sphere`, `box`, `plane` as the half-space
        /// behind its normal, `csg`), each with its own optional `material`, `transform` and
        /// `inverse`.
        children: Vec<CsgChildDesc>,
        /// The complement: the outside becomes the inside; default false.
        #[serde(default, skip_serializing_if = "is_false")]
        inverse: bool,
    }
);

/// A child of a `csg`: an object table with, besides its type's keys, `inverse` and
/// `clip_only`.
#[derive(Clone, Debug, PartialEq)]
pub struct CsgChildDesc {
    /// The object.
    pub object: ObjectDesc,
    /// `inverse`: the complement of the object; default false.
    pub inverse: bool,
    /// `clip_only`: the child cuts the solid but its own surface is never drawn, so the solid
    /// is open where it cuts (POV-Ray's `clipped_by`); default false.
    pub clip_only: bool,
}

impl Serialize for CsgChildDesc {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        #[derive(Serialize)]
        struct Flat<'a> {
            #[serde(flatten)]
            object: &'a ObjectDesc,
            #[serde(skip_serializing_if = "is_false")]
            inverse: bool,
            #[serde(skip_serializing_if = "is_false")]
            clip_only: bool,
        }
        let (object, inverse, clip_only) = (&self.object, self.inverse, self.clip_only);
        Flat { object, inverse, clip_only }.serialize(s)
    }
}

impl<'de> Deserialize<'de> for CsgChildDesc {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::Error;
        // a child is small: read it whole (as a TOML table, which keeps NaN for validation to
        // report), take its own keys out, and read the rest as the object it is
        let mut t = toml::Table::deserialize(d)?;
        let mut flag = |key: &str| match t.remove(key) {
            None => Ok(false),
            Some(toml::Value::Boolean(b)) => Ok(b),
            Some(other) => Err(D::Error::custom(format!(
                "`{key}` must be true or false, found {}",
                other.type_str()
            ))),
        };
        let (inverse, clip_only) = (flag("inverse")?, flag("clip_only")?);
        let object = ObjectDesc::deserialize(toml::Value::Table(t))
            .map_err(|e| D::Error::custom(e.message()))?;
        Ok(CsgChildDesc { object, inverse, clip_only })
    }
}

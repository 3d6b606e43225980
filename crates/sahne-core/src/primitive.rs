//! A primitive: a shape with its material and the scene object it came from.

use crate::shape::Shape;

/// A shape with the index of its material and of the scene object (in file order) it belongs
/// to; a mesh object has one primitive per triangle.
#[derive(Clone, Debug, PartialEq)]
pub struct Primitive {
    /// The geometry, in world space.
    pub shape: Shape,
    /// Index into the scene's materials.
    pub material: u32,
    /// Index of the object in the scene file's `objects`.
    pub object: u32,
}

//! Acceleration structures: a bounding volume hierarchy over bounded primitives.

mod bvh;

pub use bvh::Bvh;

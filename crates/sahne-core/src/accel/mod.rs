//! Acceleration structures: a bounding volume hierarchy over bounded primitives.

mod bvh;
mod wide;

pub use bvh::Bvh;

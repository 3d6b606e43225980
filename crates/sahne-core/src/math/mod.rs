//! Vectors, colours, transforms and bounds.
//!
//! Conventions, fixed once here and matching `scene-format.md`:
//! - right-handed coordinates, +y up; the default camera looks along -z;
//! - angles are degrees in scene files and radians in code;
//! - `wo` and `wi` point away from the surface; `ng` is the geometric normal, `ns` the shading
//!   normal, and `front_face` says whether the ray arrived on the side `ng` points to;
//! - transforms are named `world_from_object`, `object_from_world`;
//! - colour is the linear [`Rgb`] type, never a bare vector;
//! - the primary ray has depth 1, as in the format's `max_depth`.

mod bounds;
mod frame;
mod rgb;
mod transform;

pub use bounds::{Bounds3, GAMMA_3};
pub use frame::Frame;
pub use glam::{Affine2, Mat3, Vec2, Vec3};
pub use rgb::Rgb;
pub use transform::Transform;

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

/// `x` to the power `y`, for `x > 0` (the Phong highlight). Natively this is `f32::powf`. On
/// wasm32 `f32::powf` is a software routine (musl's) that is slow there and, in some cases, one
/// unit in the last place away from the correctly rounded power; there it is `exp2(y log2 x)`
/// in f64 instead, whose extra bits make its rounding to f32 the correctly rounded power but for
/// rare cases, as glibc's `powf` is. So the browser's pixels come closer to the native ones, not
/// further (figures: docs/benchmarks.md, "Figures behind the code's shape").
#[inline]
pub fn powf(x: f32, y: f32) -> f32 {
    #[cfg(target_arch = "wasm32")]
    {
        powf_f64(x, y)
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        x.powf(y)
    }
}

/// `powf` through f64: `exp2(y log2 x)`, rounded once to f32. A power that rounds to 0 in f32
/// is known from `x`'s exponent alone, without the logarithm: for `x < 2^-k`, `log2 x < -k`,
/// and below `2^-150` every power rounds to 0 (most of a sharp highlight's lobe).
#[inline]
pub fn powf_f64(x: f32, y: f32) -> f32 {
    // x in [2^-e, 2^(1-e)) for a normal x; subnormals are below 2^-126 too
    let e = 127 - (x.to_bits() >> 23) as i32;
    if e > 1 && ((e - 1) as f32) * y >= 150.0 {
        return 0.0;
    }
    ((y as f64) * (x as f64).log2()).exp2() as f32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn powf_through_f64_rounds_to_zero_exactly_where_the_power_does() {
        for y in [1.0f32, 3.0, 10.0, 37.5, 40.0, 75.0, 149.0, 150.0, 151.0, 200.0, 1000.0] {
            // every normal power of two up to 1, and the floats on either side of each
            for k in 0..=126u32 {
                let p = f32::from_bits((127 - k) << 23);
                for x in [p, f32::from_bits(p.to_bits() - 1), f32::from_bits(p.to_bits() + 1)] {
                    if x <= 0.0 || x > 1.0 {
                        continue;
                    }
                    let exact = (x as f64).powf(y as f64) as f32;
                    assert_eq!(powf_f64(x, y).to_bits(), exact.to_bits(), "{x}^{y}");
                }
            }
        }
        assert_eq!(powf_f64(1e-45, 1.0), 1e-45, "a subnormal to the first power");
        assert_eq!(powf_f64(1e-45, 2.0), 0.0);
    }

    #[test]
    fn powf_through_f64_is_the_correctly_rounded_power() {
        for y in [0.0f32, 1.0, 5.5, 40.0, 200.0] {
            for i in 1..20_000u32 {
                let x = i as f32 / 20_000.0;
                let exact = (x as f64).powf(y as f64) as f32;
                assert_eq!(powf_f64(x, y), exact, "{x}^{y}");
                let native = x.powf(y);
                assert!((native.to_bits() as i64 - exact.to_bits() as i64).abs() <= 1, "{x}^{y}");
            }
        }
    }
}

//! glTF animations as the importer keeps them, and their samplers evaluated at a time: the
//! keyframes of one node property (translation, rotation, scale or morph weights) with STEP,
//! LINEAR (spherical for rotations) or CUBICSPLINE interpolation, as the glTF 2.0 specification
//! defines them (section 3.11 "Animations" and Appendix C "Animation Sampler Interpolation
//! Modes").

/// What a channel animates on its node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AnimTarget {
    /// The node's translation, 3 values.
    Translation,
    /// The node's rotation, a unit quaternion (x, y, z, w), 4 values.
    Rotation,
    /// The node's scale, 3 values.
    Scale,
    /// The morph target weights of the node's mesh, one value per target.
    Weights,
}

/// How a sampler interpolates between its keyframes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// The value of the last keyframe at or before the time is held.
    Step,
    /// Linear between keyframes; rotations by spherical linear interpolation (slerp).
    Linear,
    /// A cubic Hermite spline through the keyframes, with an in- and an out-tangent per key
    /// (in units per second, scaled by the key interval).
    CubicSpline,
}

/// One channel of an animation: a node's property over time.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    /// The glTF node index it animates.
    pub node: usize,
    /// The property it animates.
    pub target: AnimTarget,
    /// How it interpolates.
    pub interpolation: Interpolation,
    /// Keyframe times, seconds, finite and strictly increasing, at least one.
    pub times: Vec<f32>,
    /// The keyframes' values, `width` floats per element, key after key: one element per key
    /// for STEP and LINEAR, three (in-tangent, value, out-tangent) for CUBICSPLINE.
    pub values: Vec<f32>,
    /// Floats per element: 3 (translation, scale), 4 (rotation) or the number of morph targets.
    pub width: usize,
}

/// A glTF animation: channels that play together.
#[derive(Clone, Debug, PartialEq)]
pub struct Animation {
    /// Its name, if any (names need not be unique).
    pub name: Option<String>,
    /// Its channels (those the importer could read; the others are named in the model's
    /// warnings).
    pub channels: Vec<Channel>,
}

impl Animation {
    /// The time of its last keyframe, seconds (0 without channels): glTF animations start at 0
    /// and, past their keys, hold the last value.
    pub fn duration(&self) -> f32 {
        self.channels.iter().filter_map(|c| c.times.last().copied()).fold(0.0, f32::max)
    }
}

impl super::Model {
    /// The model posed by the animation `key` (its name, or its index: as
    /// [`super::Model::animation_index`] finds it) at `time` seconds, clamped to the animation's
    /// `[0, duration]` (glTF animations start at 0 and hold their first and last values
    /// outside their keys, so the clamp changes no pose; it keeps a huge time finite in `f32`).
    /// This is what `sahne render --animation KEY --animation-time T` and the browser viewer's
    /// `animation`/`animation_time` options render. The error names the animations the file
    /// has (callers put the file's name in front); a time that is not finite is an error too.
    pub fn posed_by(&self, key: &str, time: f64) -> Result<super::Model, String> {
        let Some(i) = self.animation_index(key) else {
            let names = self.animation_labels();
            return Err(if names.is_empty() {
                format!("no animation `{key}`: the file has no animations")
            } else {
                format!(
                    "no animation `{key}`; the file's animations are {} (or their index, 0 to {})",
                    names.join(", "),
                    names.len() - 1
                )
            });
        };
        if !time.is_finite() {
            return Err(format!(
                "the animation time must be a finite number of seconds, found {time}"
            ));
        }
        let duration = self.animations[i].duration() as f64;
        Ok(self.posed(i, time.clamp(0.0, duration) as f32))
    }
}

impl Channel {
    /// The property's value at `time` seconds, `width` floats into `out`: before the first key
    /// the first value, after the last one the last value. Rotations come out normalised.
    pub fn sample(&self, time: f32, out: &mut [f32]) {
        let w = self.width;
        let n = self.times.len();
        let cubic = self.interpolation == Interpolation::CubicSpline;
        // the value element of key k (the middle one of three for CUBICSPLINE)
        let value = |k: usize| -> &[f32] {
            let e = if cubic { 3 * k + 1 } else { k };
            self.values.get(e * w..(e + 1) * w).unwrap_or(&[])
        };
        let len = w.min(out.len());
        let out = &mut out[..len];
        // the key interval [k, k + 1] that holds the time
        let k = self.times.partition_point(|&t| t <= time);
        if n == 0 {
            return;
        }
        if k == 0 || k >= n || !time.is_finite() {
            let last = if k == 0 || time.is_nan() { 0 } else { n - 1 };
            copy(out, value(last));
            return;
        }
        let k = k - 1;
        let (t0, t1) = (self.times[k], self.times[k + 1]);
        let dt = t1 - t0;
        let s = ((time - t0) / dt).clamp(0.0, 1.0);
        match self.interpolation {
            Interpolation::Step => copy(out, value(k)),
            Interpolation::Linear if self.target == AnimTarget::Rotation => {
                slerp(value(k), value(k + 1), s, out)
            }
            Interpolation::Linear => {
                for ((o, &a), &b) in out.iter_mut().zip(value(k)).zip(value(k + 1)) {
                    *o = a + (b - a) * s;
                }
            }
            Interpolation::CubicSpline => {
                // glTF 2.0 Appendix C: p(s) = (2s³ - 3s² + 1) v_k + (s³ - 2s² + s) Δt b_k
                //   + (-2s³ + 3s²) v_k+1 + (s³ - s²) Δt a_k+1, with b_k the out-tangent of
                //   key k and a_k+1 the in-tangent of key k + 1
                let el = |e: usize| self.values.get(e * w..(e + 1) * w).unwrap_or(&[]);
                let (v0, b0) = (el(3 * k + 1), el(3 * k + 2));
                let (a1, v1) = (el(3 * (k + 1)), el(3 * (k + 1) + 1));
                let (s2, s3) = (s * s, s * s * s);
                let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
                let h10 = s3 - 2.0 * s2 + s;
                let h01 = -2.0 * s3 + 3.0 * s2;
                let h11 = s3 - s2;
                for (i, o) in out.iter_mut().enumerate() {
                    let g = |x: &[f32]| x.get(i).copied().unwrap_or(0.0);
                    *o = h00 * g(v0) + h10 * dt * g(b0) + h01 * g(v1) + h11 * dt * g(a1);
                }
                if self.target == AnimTarget::Rotation {
                    normalize(out);
                }
            }
        }
    }
}

fn copy(out: &mut [f32], v: &[f32]) {
    for (o, &x) in out.iter_mut().zip(v) {
        *o = x;
    }
}

fn normalize(q: &mut [f32]) {
    let len = q.iter().map(|x| x * x).sum::<f32>().sqrt();
    if len > 0.0 && len.is_finite() {
        q.iter_mut().for_each(|x| *x /= len);
    }
}

/// Spherical linear interpolation of unit quaternions `a` to `b` at `s` in [0, 1] along the
/// shorter arc (glTF 2.0 Appendix C, "Spherical Linear Interpolation"; Shoemake 1985):
/// `a sin((1 - s) θ) / sin θ + b sin(s θ) / sin θ` with `cos θ = |a · b|`, `b` negated when
/// `a · b < 0`; nearly parallel quaternions are interpolated linearly and normalised, where
/// `sin θ` is too small to divide by.
pub fn slerp(a: &[f32], b: &[f32], s: f32, out: &mut [f32]) {
    let dot: f32 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let (sign, d) = if dot < 0.0 { (-1.0, -dot) } else { (1.0, dot) };
    let (wa, wb) = if d > 0.9995 {
        (1.0 - s, s)
    } else {
        let theta = d.min(1.0).acos();
        let sin = theta.sin();
        (((1.0 - s) * theta).sin() / sin, (s * theta).sin() / sin)
    };
    for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
        *o = wa * x + wb * sign * y;
    }
    normalize(out);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn channel(target: AnimTarget, i: Interpolation, times: &[f32], values: &[f32]) -> Channel {
        let width = match target {
            AnimTarget::Rotation => 4,
            AnimTarget::Weights => 1,
            _ => 3,
        };
        Channel {
            node: 0,
            target,
            interpolation: i,
            times: times.to_vec(),
            values: values.to_vec(),
            width,
        }
    }

    #[test]
    fn linear_translation_is_interpolated_and_clamped_at_both_ends() {
        let c = channel(
            AnimTarget::Translation,
            Interpolation::Linear,
            &[1.0, 3.0],
            &[0.0, 0.0, 0.0, 4.0, 2.0, -2.0],
        );
        let mut out = [0.0; 3];
        c.sample(1.5, &mut out);
        assert_eq!(out, [1.0, 0.5, -0.5]);
        c.sample(0.0, &mut out);
        assert_eq!(out, [0.0, 0.0, 0.0]);
        c.sample(9.0, &mut out);
        assert_eq!(out, [4.0, 2.0, -2.0]);
    }

    #[test]
    fn step_holds_the_value_of_the_key_before() {
        let c =
            channel(AnimTarget::Weights, Interpolation::Step, &[0.0, 1.0, 2.0], &[0.0, 1.0, 0.5]);
        let mut out = [9.0];
        c.sample(0.99, &mut out);
        assert_eq!(out, [0.0]);
        c.sample(1.0, &mut out);
        assert_eq!(out, [1.0]);
        c.sample(1.7, &mut out);
        assert_eq!(out, [1.0]);
    }

    #[test]
    fn slerp_halfway_between_two_rotations_about_y_is_the_half_angle() {
        let h = std::f32::consts::FRAC_1_SQRT_2;
        // identity to 90 degrees about y; halfway: 45 degrees
        let c = channel(
            AnimTarget::Rotation,
            Interpolation::Linear,
            &[0.0, 1.0],
            &[0.0, 0.0, 0.0, 1.0, 0.0, h, 0.0, h],
        );
        let mut q = [0.0; 4];
        c.sample(0.5, &mut q);
        let half = std::f32::consts::FRAC_PI_8;
        let want = [0.0, half.sin(), 0.0, half.cos()];
        for (a, b) in q.iter().zip(want) {
            assert!((a - b).abs() < 1e-6, "{q:?} vs {want:?}");
        }
    }

    #[test]
    fn slerp_takes_the_shorter_arc() {
        let (a, b) = ([0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, -1.0]);
        let mut q = [0.0; 4];
        slerp(&a, &b, 0.5, &mut q);
        assert!((q[3].abs() - 1.0).abs() < 1e-6, "{q:?}");
    }

    #[test]
    fn cubic_spline_is_the_hermite_curve_with_tangents_scaled_by_the_interval() {
        // keys at 0 and 2: values 0 and 1, out-tangent of the first 1, in-tangent of the second
        // 3 (units per second); s = 0.5 at t = 1:
        // h00 = 0.5, h10 = 0.125, h01 = 0.5, h11 = -0.125, dt = 2:
        // 0.5 * 0 + 0.125 * 2 * 1 + 0.5 * 1 - 0.125 * 2 * 3 = 0.25 + 0.5 - 0.75 = 0
        let c = channel(
            AnimTarget::Weights,
            Interpolation::CubicSpline,
            &[0.0, 2.0],
            &[7.0, 0.0, 1.0, 3.0, 1.0, 7.0],
        );
        let mut out = [9.0];
        c.sample(1.0, &mut out);
        assert!(out[0].abs() < 1e-6, "{out:?}");
        // s = 0.25 at t = 0.5: h00 = 0.84375, h10 = 0.140625, h01 = 0.15625, h11 = -0.046875
        c.sample(0.5, &mut out);
        let want = 0.140625 * 2.0 + 0.15625 - 0.046875 * 2.0 * 3.0;
        assert!((out[0] - want).abs() < 1e-6, "{out:?} vs {want}");
        c.sample(2.5, &mut out);
        assert_eq!(out, [1.0]);
    }

    #[test]
    fn the_duration_is_the_last_key_of_any_channel() {
        let a = Animation {
            name: None,
            channels: vec![
                channel(AnimTarget::Weights, Interpolation::Step, &[0.0, 1.5], &[0.0, 1.0]),
                channel(AnimTarget::Weights, Interpolation::Step, &[0.5, 4.0], &[0.0, 1.0]),
            ],
        };
        assert_eq!(a.duration(), 4.0);
    }
}

use std::ops::{Add, AddAssign, Div, Mul, MulAssign};

/// A linear RGB colour (or radiance, or reflectance): components are >= 0 in valid scenes and
/// may exceed 1 for bright lights.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rgb {
    /// Red.
    pub r: f32,
    /// Green.
    pub g: f32,
    /// Blue.
    pub b: f32,
}

impl Rgb {
    /// Black.
    pub const BLACK: Rgb = Rgb::new(0.0, 0.0, 0.0);
    /// White: 1 in every channel.
    pub const WHITE: Rgb = Rgb::new(1.0, 1.0, 1.0);

    /// A colour from its three linear components.
    pub const fn new(r: f32, g: f32, b: f32) -> Self {
        Rgb { r, g, b }
    }

    /// The same value in all three channels.
    pub const fn splat(v: f32) -> Self {
        Rgb::new(v, v, v)
    }

    /// True when every channel is exactly zero.
    pub fn is_black(self) -> bool {
        self.r == 0.0 && self.g == 0.0 && self.b == 0.0
    }

    /// The largest channel.
    pub fn max_channel(self) -> f32 {
        self.r.max(self.g).max(self.b)
    }

    /// The channels as an array `[r, g, b]`.
    pub fn to_array(self) -> [f32; 3] {
        [self.r, self.g, self.b]
    }

    /// Converts one sRGB-encoded channel in [0, 1] to linear (IEC 61966-2-1).
    pub fn srgb_to_linear(c: f32) -> f32 {
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    }

    /// Converts one linear channel to sRGB encoding, clamped to [0, 1] (IEC 61966-2-1).
    pub fn linear_to_srgb(c: f32) -> f32 {
        let c = c.clamp(0.0, 1.0);
        if c <= 0.003_130_8 {
            c * 12.92
        } else {
            1.055 * c.powf(1.0 / 2.4) - 0.055
        }
    }

    /// The colour as 8-bit sRGB, clamped to [0, 1] first: each channel is the 8-bit code whose
    /// interval of sRGB values holds the channel's encoding, which is as exact as encoding with
    /// `powf` and rounding, and much faster (a table of buckets of the linear range, each
    /// holding at most one boundary between codes).
    #[inline]
    pub fn to_srgb8(self) -> [u8; 3] {
        let t = Srgb8Table::get();
        [t.code(self.r), t.code(self.g), t.code(self.b)]
    }
}

/// Buckets of the linear range [0, 1] in [`Srgb8Table`]: enough that no bucket holds more than
/// one boundary between codes (the steepest part of the curve, 12.92 x 255 codes per unit, puts
/// 0.8 of a code in a bucket).
const SRGB8_BUCKETS: usize = 4096;

/// What 8-bit sRGB encoding needs: the 255 linear values where codes change (code `k` begins at
/// `srgb_to_linear((k - 0.5) / 255)`), and the code at the start of each of
/// [`SRGB8_BUCKETS`] equal buckets of [0, 1], so that a value's code is its bucket's code or,
/// past the one boundary the bucket may hold, the next.
struct Srgb8Table {
    bounds: [f32; 255],
    start: [u8; SRGB8_BUCKETS + 1],
}

impl Srgb8Table {
    fn get() -> &'static Srgb8Table {
        static TABLE: std::sync::OnceLock<Srgb8Table> = std::sync::OnceLock::new();
        TABLE.get_or_init(|| {
            let mut bounds = [0.0; 255];
            for (k, b) in bounds.iter_mut().enumerate() {
                *b = ((k as f64 + 0.5) / 255.0).pipe_srgb_to_linear() as f32;
            }
            let mut start = [0; SRGB8_BUCKETS + 1];
            for (i, s) in start.iter_mut().enumerate() {
                let c = i as f32 / SRGB8_BUCKETS as f32;
                *s = bounds.partition_point(|&b| b <= c) as u8;
            }
            Srgb8Table { bounds, start }
        })
    }

    /// The code of linear value `c`: the number of boundaries at or below it. `c * BUCKETS` is
    /// exact (a power of two), so `c` lies in its bucket and its code is at least the bucket's;
    /// NaN and negative values fall in bucket 0 and stay at code 0.
    #[inline]
    fn code(&self, c: f32) -> u8 {
        let i = ((c * SRGB8_BUCKETS as f32) as usize).min(SRGB8_BUCKETS);
        let mut k = self.start[i] as usize;
        while k < 255 && self.bounds[k] <= c {
            k += 1;
        }
        k as u8
    }
}

/// sRGB decoding in f64, for the boundaries of the 8-bit codes.
trait SrgbF64 {
    fn pipe_srgb_to_linear(self) -> f64;
}

impl SrgbF64 for f64 {
    fn pipe_srgb_to_linear(self) -> f64 {
        if self <= 0.04045 {
            self / 12.92
        } else {
            ((self + 0.055) / 1.055).powf(2.4)
        }
    }
}

impl From<[f32; 3]> for Rgb {
    fn from(c: [f32; 3]) -> Self {
        Rgb::new(c[0], c[1], c[2])
    }
}

impl Add for Rgb {
    type Output = Rgb;
    fn add(self, o: Rgb) -> Rgb {
        Rgb::new(self.r + o.r, self.g + o.g, self.b + o.b)
    }
}

impl AddAssign for Rgb {
    fn add_assign(&mut self, o: Rgb) {
        *self = *self + o;
    }
}

impl Mul for Rgb {
    type Output = Rgb;
    fn mul(self, o: Rgb) -> Rgb {
        Rgb::new(self.r * o.r, self.g * o.g, self.b * o.b)
    }
}

impl Mul<f32> for Rgb {
    type Output = Rgb;
    fn mul(self, s: f32) -> Rgb {
        Rgb::new(self.r * s, self.g * s, self.b * s)
    }
}

impl Mul<Rgb> for f32 {
    type Output = Rgb;
    fn mul(self, c: Rgb) -> Rgb {
        c * self
    }
}

impl MulAssign<f32> for Rgb {
    fn mul_assign(&mut self, s: f32) {
        *self = *self * s;
    }
}

impl Div<f32> for Rgb {
    type Output = Rgb;
    fn div(self, s: f32) -> Rgb {
        Rgb::new(self.r / s, self.g / s, self.b / s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_round_trips_through_linear() {
        for i in 0..=255u32 {
            let c = i as f32 / 255.0;
            let back = Rgb::linear_to_srgb(Rgb::srgb_to_linear(c));
            assert!((back - c).abs() < 1e-5, "{c} -> {back}");
        }
    }

    #[test]
    fn srgb8_codes_match_encoding_and_rounding() {
        let mut worst = 0;
        for i in 0..=100_000 {
            let c = i as f32 / 100_000.0;
            let direct = (Rgb::linear_to_srgb(c) * 255.0 + 0.5) as u8;
            let fast = Rgb::splat(c).to_srgb8()[0];
            worst = worst.max(direct.abs_diff(fast));
        }
        assert!(worst <= 1, "codes differ by {worst}");
        assert_eq!(Rgb::splat(f32::NAN).to_srgb8(), [0, 0, 0]);
        assert_eq!(Rgb::splat(1.0).to_srgb8(), [255, 255, 255]);
    }

    #[test]
    fn srgb8_buckets_give_the_codes_of_a_search_among_all_boundaries() {
        let t = Srgb8Table::get();
        let search = |c: f32| t.bounds.partition_point(|&b| b <= c) as u8;
        // every boundary and the floats just beside it
        for &b in &t.bounds {
            for c in [f32::from_bits(b.to_bits() - 1), b, f32::from_bits(b.to_bits() + 1)] {
                assert_eq!(t.code(c), search(c), "{c:e}");
            }
        }
        // a sweep over the float bit patterns of [0, 1.01]
        let end = 1.01f32.to_bits();
        for bits in (0..end).step_by(331) {
            let c = f32::from_bits(bits);
            assert_eq!(t.code(c), search(c), "{c:e}");
        }
        // no bucket holds two boundaries
        for w in t.start.windows(2) {
            assert!(w[1] - w[0] <= 1);
        }
        for c in [f32::INFINITY, f32::NEG_INFINITY, f32::MAX, -0.0, f32::MIN_POSITIVE] {
            assert_eq!(t.code(c), search(c), "{c:e}");
        }
    }

    #[test]
    fn srgb8_clamps_out_of_range_values() {
        assert_eq!(Rgb::new(-1.0, 0.5, 7.0).to_srgb8(), [0, 188, 255]);
    }
}

//! Random numbers keyed by (seed, pixel, sample), and pixel sample positions.
//!
//! Every random number a pixel sample uses comes from its own generator, seeded by a hash of
//! (seed, pixel index, sample index). So a pixel's samples never depend on the order in which
//! threads, workers or tiles render: the image is the same at any thread count.

use glam::Vec2;

/// splitmix64's finaliser (Steele, Lea and Flood, "Fast Splittable Pseudorandom Number
/// Generators", OOPSLA 2014): a bijective 64-bit mix.
fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A PCG32 generator (O'Neill, "PCG: A Family of Simple Fast Space-Efficient Statistically Good
/// Algorithms for Random Number Generation", 2014).
#[derive(Clone, Debug)]
pub struct Rng {
    state: u64,
    inc: u64,
}

impl Rng {
    /// The generator of sample `sample` of pixel `pixel` under `seed`.
    #[inline]
    pub fn new(seed: u64, pixel: u64, sample: u64) -> Self {
        let key = mix64(seed ^ mix64(pixel.wrapping_add(0x9E37_79B9_7F4A_7C15) ^ mix64(sample)));
        let mut rng = Rng { state: 0, inc: (mix64(key ^ 0xDA3E_39CB_94B9_5BDB) << 1) | 1 };
        rng.next_u32();
        rng.state = rng.state.wrapping_add(key);
        rng.next_u32();
        rng
    }

    /// The next 32 random bits.
    #[inline]
    pub fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.state = old.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(self.inc);
        let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
        let rot = (old >> 59) as u32;
        xorshifted.rotate_right(rot)
    }

    /// A uniform number in [0, 1).
    #[inline]
    pub fn next_f32(&mut self) -> f32 {
        (self.next_u32() >> 8) as f32 * (1.0 / 16_777_216.0)
    }

    /// Two uniform numbers in [0, 1).
    #[inline]
    pub fn next_vec2(&mut self) -> Vec2 {
        let x = self.next_f32();
        Vec2::new(x, self.next_f32())
    }
}

/// The position inside the pixel of sample `k` of `n`: the centre when `n == 1`, otherwise a
/// jittered point in cell `k` of an `nx x ny` grid with `nx * ny = n` and `nx` the largest
/// divisor of `n` not above its square root (a prime `n` gives strips).
pub fn pixel_offset(k: u32, n: u32, rng: &mut Rng) -> Vec2 {
    if n <= 1 {
        return Vec2::splat(0.5);
    }
    let mut nx = (n as f64).sqrt() as u32;
    while n % nx != 0 {
        nx -= 1;
    }
    let ny = n / nx;
    let (i, j) = (k % nx, k / nx);
    let jitter = rng.next_vec2();
    Vec2::new((i as f32 + jitter.x) / nx as f32, (j as f32 + jitter.y) / ny as f32)
}

/// A point on the unit disc from a point of the unit square, by Shirley and Chiu's concentric
/// map ("A Low Distortion Map Between Disk and Square", JGT 2(3), 1997).
pub fn concentric_disc(u: Vec2) -> Vec2 {
    let o = 2.0 * u - Vec2::ONE;
    if o == Vec2::ZERO {
        return Vec2::ZERO;
    }
    let (r, theta) = if o.x.abs() > o.y.abs() {
        (o.x, std::f32::consts::FRAC_PI_4 * (o.y / o.x))
    } else {
        (o.y, std::f32::consts::FRAC_PI_2 - std::f32::consts::FRAC_PI_4 * (o.x / o.y))
    };
    r * Vec2::new(theta.cos(), theta.sin())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_key_gives_same_stream_and_other_keys_differ() {
        let a: Vec<u32> = (0..4)
            .map({
                let mut r = Rng::new(7, 100, 3);
                move |_| r.next_u32()
            })
            .collect();
        let b: Vec<u32> = (0..4)
            .map({
                let mut r = Rng::new(7, 100, 3);
                move |_| r.next_u32()
            })
            .collect();
        assert_eq!(a, b);
        assert_ne!(Rng::new(7, 100, 4).next_u32(), a[0]);
        assert_ne!(Rng::new(8, 100, 3).next_u32(), a[0]);
        assert_ne!(Rng::new(7, 101, 3).next_u32(), a[0]);
    }

    #[test]
    fn uniform_numbers_stay_in_unit_interval_with_mean_one_half() {
        let mut r = Rng::new(0, 0, 0);
        let n = 100_000;
        let mut sum = 0.0f64;
        for _ in 0..n {
            let x = r.next_f32();
            assert!((0.0..1.0).contains(&x));
            sum += x as f64;
        }
        assert!((sum / n as f64 - 0.5).abs() < 0.01);
    }

    #[test]
    fn pixel_samples_fall_in_their_own_strata() {
        let mut r = Rng::new(0, 0, 0);
        assert_eq!(pixel_offset(0, 1, &mut r), Vec2::splat(0.5));
        for k in 0..6 {
            let p = pixel_offset(k, 6, &mut r); // 2 x 3 grid
            let (i, j) = (k % 2, k / 2);
            assert!(p.x >= i as f32 / 2.0 && p.x < (i + 1) as f32 / 2.0);
            assert!(p.y >= j as f32 / 3.0 && p.y < (j + 1) as f32 / 3.0);
        }
    }

    #[test]
    fn concentric_disc_stays_inside_unit_disc() {
        let mut r = Rng::new(0, 0, 0);
        for _ in 0..1000 {
            assert!(concentric_disc(r.next_vec2()).length() <= 1.0 + 1e-6);
        }
    }
}

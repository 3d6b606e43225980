//! Solid noise for the noise patterns (POV-Ray's `bozo granite agate wrinkles dents crackle
//! ripples waves` and `turbulence`): Perlin's improved gradient noise (K. Perlin, "Improving
//! Noise", SIGGRAPH 2002: a quintic fade, gradients along the 12 edges of a cube picked by a
//! permutation of 256 entries), its sums over octaves (fractal sums and turbulence, Perlin,
//! "An Image Synthesizer", SIGGRAPH 1985), and cellular noise (S. Worley, "A Cellular Texture
//! Basis Function", SIGGRAPH 1996). The permutation is Sahne's own (a fixed shuffle by
//! SplitMix64), so the patterns have POV-Ray's character but not its exact values.

use glam::Vec3;

/// The permutation, twice over so that `P[P[i] + j]` needs no wrap.
static PERM: [u8; 512] = permutation();

/// A fixed shuffle of 0..=255 (Fisher-Yates driven by SplitMix64 from seed 1), at compile time.
const fn permutation() -> [u8; 512] {
    let mut p = [0u8; 256];
    let mut i = 0;
    while i < 256 {
        p[i] = i as u8;
        i += 1;
    }
    let mut state: u64 = 1;
    let mut k = 255;
    while k > 0 {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        let j = (z % (k as u64 + 1)) as usize;
        let t = p[k];
        p[k] = p[j];
        p[j] = t;
        k -= 1;
    }
    let mut out = [0u8; 512];
    let mut i = 0;
    while i < 512 {
        out[i] = p[i & 255];
        i += 1;
    }
    out
}

#[inline]
fn fade(t: f32) -> f32 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

#[inline]
fn lerp(t: f32, a: f32, b: f32) -> f32 {
    a + t * (b - a)
}

/// The dot product of the gradient picked by `hash` with `(x, y, z)` (Perlin 2002's `grad`).
#[inline]
fn grad(hash: u8, x: f32, y: f32, z: f32) -> f32 {
    let h = hash & 15;
    let u = if h < 8 { x } else { y };
    let v = if h < 4 {
        y
    } else if h == 12 || h == 14 {
        x
    } else {
        z
    };
    (if h & 1 == 0 { u } else { -u }) + (if h & 2 == 0 { v } else { -v })
}

/// Gradient noise at `p`, in about [-1, 1], 0 at every lattice point, smooth (C2) everywhere.
pub fn signed_noise(p: Vec3) -> f32 {
    let f = p.floor();
    // the lattice cell, wrapped to the permutation's period (any integer, negative included)
    let (xi, yi, zi) =
        ((f.x as i64 & 255) as usize, (f.y as i64 & 255) as usize, (f.z as i64 & 255) as usize);
    let (x, y, z) = (p.x - f.x, p.y - f.y, p.z - f.z);
    let (u, v, w) = (fade(x), fade(y), fade(z));
    let a = PERM[xi] as usize + yi;
    let (aa, ab) = (PERM[a] as usize + zi, PERM[a + 1] as usize + zi);
    let b = PERM[xi + 1] as usize + yi;
    let (ba, bb) = (PERM[b] as usize + zi, PERM[b + 1] as usize + zi);
    lerp(
        w,
        lerp(
            v,
            lerp(u, grad(PERM[aa], x, y, z), grad(PERM[ba], x - 1.0, y, z)),
            lerp(u, grad(PERM[ab], x, y - 1.0, z), grad(PERM[bb], x - 1.0, y - 1.0, z)),
        ),
        lerp(
            v,
            lerp(u, grad(PERM[aa + 1], x, y, z - 1.0), grad(PERM[ba + 1], x - 1.0, y, z - 1.0)),
            lerp(
                u,
                grad(PERM[ab + 1], x, y - 1.0, z - 1.0),
                grad(PERM[bb + 1], x - 1.0, y - 1.0, z - 1.0),
            ),
        ),
    )
}

/// Noise in [0, 1] with mean 1/2: POV-Ray's `bozo`.
#[inline]
pub fn noise(p: Vec3) -> f32 {
    (0.5 + 0.5 * signed_noise(p)).clamp(0.0, 1.0)
}

/// A vector of three independent noises in about [-1, 1] (the same noise at three far
/// offsets).
#[inline]
pub fn vector_noise(p: Vec3) -> Vec3 {
    Vec3::new(
        signed_noise(p),
        signed_noise(p + Vec3::new(31.416, 47.853, 12.793)),
        signed_noise(p + Vec3::new(-71.205, 23.319, -57.411)),
    )
}

/// The shape of a sum of noise over octaves: `octaves` terms, each at `lambda` times the
/// frequency and `omega` times the amplitude of the one before (POV-Ray's defaults 6, 2, 1/2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Octaves {
    /// How many terms, >= 1.
    pub octaves: u32,
    /// The amplitude ratio between terms.
    pub omega: f32,
    /// The frequency ratio between terms.
    pub lambda: f32,
}

impl Default for Octaves {
    fn default() -> Self {
        Octaves { octaves: 6, omega: 0.5, lambda: 2.0 }
    }
}

impl Octaves {
    /// `sum_i omega^i |signed_noise(lambda^i p)|`: Perlin's turbulence.
    pub fn turbulence(&self, p: Vec3) -> f32 {
        let (mut sum, mut amp, mut q) = (0.0, 1.0, p);
        for _ in 0..self.octaves.max(1) {
            sum += amp * signed_noise(q).abs();
            amp *= self.omega;
            q *= self.lambda;
        }
        sum
    }

    /// `sum_i omega^i signed_noise(lambda^i p)`: fractal (1/f) noise.
    pub fn signed_sum(&self, p: Vec3) -> f32 {
        let (mut sum, mut amp, mut q) = (0.0, 1.0, p);
        for _ in 0..self.octaves.max(1) {
            sum += amp * signed_noise(q);
            amp *= self.omega;
            q *= self.lambda;
        }
        sum
    }

    /// `sum_i omega^i vector_noise(lambda^i p)`: the displacement of a turbulence warp.
    pub fn vector_turbulence(&self, p: Vec3) -> Vec3 {
        let (mut sum, mut amp, mut q) = (Vec3::ZERO, 1.0, p);
        for _ in 0..self.octaves.max(1) {
            sum += amp * vector_noise(q);
            amp *= self.omega;
            q *= self.lambda;
        }
        sum
    }
}

/// Worley's cellular noise at `p`: the distances to the nearest and the second nearest of one
/// jittered feature point per unit cell.
pub fn cells(p: Vec3) -> (f32, f32) {
    let c = p.floor();
    let (mut d1, mut d2) = (f32::INFINITY, f32::INFINITY);
    for dz in -1..=1 {
        for dy in -1..=1 {
            for dx in -1..=1 {
                let cell = c + Vec3::new(dx as f32, dy as f32, dz as f32);
                let d = (cell + feature(cell) - p).length();
                if d < d1 {
                    d2 = d1;
                    d1 = d;
                } else if d < d2 {
                    d2 = d;
                }
            }
        }
    }
    (d1, d2)
}

/// The feature point of the unit cell at `cell` (integer corner), in [0, 1)^3 from it.
fn feature(cell: Vec3) -> Vec3 {
    let h = |k: usize| {
        let x = (cell.x as i64 & 255) as usize;
        let y = (cell.y as i64 & 255) as usize;
        let z = (cell.z as i64 & 255) as usize;
        PERM[PERM[PERM[x + k] as usize + y] as usize + z] as f32 / 256.0
    };
    Vec3::new(h(0), h(1), h(2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_permutation_holds_each_byte_once() {
        let mut seen = [false; 256];
        for &b in &PERM[..256] {
            assert!(!seen[b as usize]);
            seen[b as usize] = true;
        }
        assert_eq!(PERM[..256], PERM[256..]);
    }

    #[test]
    fn noise_is_zero_on_the_lattice_bounded_and_continuous() {
        for p in [Vec3::ZERO, Vec3::new(3.0, -7.0, 12.0), Vec3::new(-300.0, 5.0, 256.0)] {
            assert_eq!(signed_noise(p), 0.0);
        }
        let mut rng = crate::sampler::Rng::new(7, 1, 2);
        let (mut lo, mut hi, mut sum) = (0f32, 0f32, 0.0);
        let n = 20_000;
        for _ in 0..n {
            let p = Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 40.0 - 20.0;
            let v = signed_noise(p);
            (lo, hi, sum) = (lo.min(v), hi.max(v), sum + v);
            // continuity: a step of 1e-3 moves the value by little
            let w = signed_noise(p + Vec3::splat(1e-3));
            assert!((v - w).abs() < 1e-2, "{p}: {v} {w}");
        }
        assert!(lo > -1.1 && hi < 1.1, "{lo} {hi}");
        assert!(lo < -0.5 && hi > 0.5, "the noise spans its range: {lo} {hi}");
        assert!((sum / n as f32).abs() < 0.02, "mean {}", sum / n as f32);
    }

    #[test]
    fn turbulence_sums_its_octaves_and_cells_order_their_distances() {
        let p = Vec3::new(0.37, 1.21, -2.53);
        let one = Octaves { octaves: 1, ..Octaves::default() };
        assert_eq!(one.turbulence(p), signed_noise(p).abs());
        let two = Octaves { octaves: 2, ..Octaves::default() };
        assert_eq!(two.turbulence(p), signed_noise(p).abs() + 0.5 * signed_noise(p * 2.0).abs());
        let (d1, d2) = cells(p);
        assert!(d1 <= d2 && d2 < 2.0 * 3f32.sqrt(), "{d1} {d2}");
        // at a feature point the nearest distance is 0
        let c = Vec3::new(4.0, -2.0, 9.0);
        assert!(cells(c + feature(c)).0 < 1e-6);
    }
}

//! Affine transforms in POV-Ray's space and their conversion to Sahne's.
//!
//! POV-Ray's `rotate <a, b, c>` turns about x by `a`, then y by `b`, then z by `c` degrees
//! with the left-hand rule in its left-handed space (manual 3.3.1.10, "Transformations"); its
//! numbers are the usual rotation matrices. Sahne's space is the mirror image in z
//! ([`Affine::mirror_z`]): a transform `M` of POV-Ray's space is `F M F` in Sahne's, with
//! `F = diag(1, 1, -1)`. Sahne's `transform` is scale, then rotation about x, y, z (right-hand
//! rule), then translation: [`Affine::to_srt`] finds those for any transform without shear.

/// `p -> l p + t`: a 3x3 matrix (rows) and a translation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Affine {
    /// The linear part, `l[row][col]`.
    pub l: [[f64; 3]; 3],
    /// The translation.
    pub t: [f64; 3],
}

/// A scale, rotation (degrees about x, then y, then z, right-hand rule) and translation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Srt {
    /// Per-axis factors (negative for a mirror).
    pub scale: [f64; 3],
    /// Degrees about x, then y, then z.
    pub rotate: [f64; 3],
    /// The translation.
    pub translate: [f64; 3],
}

impl Affine {
    /// The identity.
    pub const IDENTITY: Affine =
        Affine { l: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], t: [0.0; 3] };

    /// A translation by `v`.
    pub fn translate(v: [f64; 3]) -> Affine {
        Affine { t: v, ..Affine::IDENTITY }
    }

    /// A per-axis scale.
    pub fn scale(s: [f64; 3]) -> Affine {
        Affine { l: [[s[0], 0.0, 0.0], [0.0, s[1], 0.0], [0.0, 0.0, s[2]]], t: [0.0; 3] }
    }

    /// POV-Ray's `rotate <a, b, c>` (degrees): about x, then y, then z.
    pub fn rotate(deg: [f64; 3]) -> Affine {
        let [a, b, c] = deg.map(f64::to_radians);
        let rx = [[1.0, 0.0, 0.0], [0.0, a.cos(), -a.sin()], [0.0, a.sin(), a.cos()]];
        let ry = [[b.cos(), 0.0, b.sin()], [0.0, 1.0, 0.0], [-b.sin(), 0.0, b.cos()]];
        let rz = [[c.cos(), -c.sin(), 0.0], [c.sin(), c.cos(), 0.0], [0.0, 0.0, 1.0]];
        Affine { l: mul(rz, mul(ry, rx)), t: [0.0; 3] }
    }

    /// `next` applied after `self`.
    pub fn then(&self, next: &Affine) -> Affine {
        Affine { l: mul(next.l, self.l), t: add(apply(next.l, self.t), next.t) }
    }

    /// The image of the point `p`.
    pub fn point(&self, p: [f64; 3]) -> [f64; 3] {
        add(apply(self.l, p), self.t)
    }

    /// The image of a normal (by the inverse transpose), or `None` for a singular transform.
    pub fn normal(&self, n: [f64; 3]) -> Option<[f64; 3]> {
        let inv = inverse(self.l)?;
        Some([0, 1, 2].map(|i| inv[0][i] * n[0] + inv[1][i] * n[1] + inv[2][i] * n[2]))
    }

    /// `F self F`: the same transform seen in the space mirrored in z.
    pub fn mirror_z(&self) -> Affine {
        let f = [1.0, 1.0, -1.0];
        let mut out = *self;
        for (r, row) in out.l.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v *= f[r] * f[c];
            }
        }
        out.t[2] = -out.t[2];
        out
    }

    /// Whether this is the identity.
    pub fn is_identity(&self) -> bool {
        *self == Affine::IDENTITY
    }

    /// Scale, rotation and translation equal to this transform, or `None` when it shears
    /// (its columns are not orthogonal) or is singular.
    pub fn to_srt(&self) -> Option<Srt> {
        let col = |c: usize| [self.l[0][c], self.l[1][c], self.l[2][c]];
        let mut s = [0.0; 3];
        let mut r = [[0.0; 3]; 3];
        for c in 0..3 {
            let v = col(c);
            let len = dot(v, v).sqrt();
            if len < 1e-12 {
                return None;
            }
            s[c] = len;
            for row in 0..3 {
                r[row][c] = v[row] / len;
            }
        }
        for (a, b) in [(0, 1), (0, 2), (1, 2)] {
            let (ca, cb) = ([r[0][a], r[1][a], r[2][a]], [r[0][b], r[1][b], r[2][b]]);
            if dot(ca, cb).abs() > 1e-9 {
                return None;
            }
        }
        if det(r) < 0.0 {
            s[0] = -s[0];
            for row in r.iter_mut() {
                row[0] = -row[0];
            }
        }
        // R = Rz(c) Ry(b) Rx(a): R[2][0] = -sin b, R[2][1] = cos b sin a, R[2][2] = cos b cos a,
        // R[1][0] = sin c cos b, R[0][0] = cos c cos b (the product of the three matrices).
        let b = (-r[2][0]).clamp(-1.0, 1.0).asin();
        let (a, c) = if b.cos().abs() > 1e-9 {
            (r[2][1].atan2(r[2][2]), r[1][0].atan2(r[0][0]))
        } else {
            // Gimbal lock: only a - c (or a + c) is defined; take a = 0.
            (0.0, (-r[0][1]).atan2(r[1][1]))
        };
        Some(Srt { scale: s, rotate: [a, b, c].map(f64::to_degrees), translate: self.t })
    }
}

fn mul(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    let mut o = [[0.0; 3]; 3];
    for (r, row) in o.iter_mut().enumerate() {
        for (c, v) in row.iter_mut().enumerate() {
            *v = (0..3).map(|k| a[r][k] * b[k][c]).sum();
        }
    }
    o
}

fn apply(l: [[f64; 3]; 3], p: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|r| l[r][0] * p[0] + l[r][1] * p[1] + l[r][2] * p[2])
}

fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn det(m: [[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

fn inverse(m: [[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let d = det(m);
    if d.abs() < 1e-300 {
        return None;
    }
    let c =
        |r0: usize, r1: usize, c0: usize, c1: usize| m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0];
    Some([
        [c(1, 2, 1, 2) / d, -c(0, 2, 1, 2) / d, c(0, 1, 1, 2) / d],
        [-c(1, 2, 0, 2) / d, c(0, 2, 0, 2) / d, -c(0, 1, 0, 2) / d],
        [c(1, 2, 0, 1) / d, -c(0, 2, 0, 1) / d, c(0, 1, 0, 1) / d],
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn near(a: [f64; 3], b: [f64; 3]) -> bool {
        (0..3).all(|i| (a[i] - b[i]).abs() < 1e-9)
    }

    #[test]
    fn rotate_about_y_takes_z_toward_x_as_pov_ray_does() {
        // Manual: `rotate <0, 90, 0>` turns +z to +x (left-hand rule about +y).
        assert!(near(Affine::rotate([0.0, 90.0, 0.0]).point([0.0, 0.0, 1.0]), [1.0, 0.0, 0.0]));
        assert!(near(Affine::rotate([0.0, 0.0, 90.0]).point([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]));
    }

    #[test]
    fn srt_rebuilds_the_same_transform() {
        let m = Affine::scale([2.0, 3.0, 0.5])
            .then(&Affine::rotate([10.0, -35.0, 70.0]))
            .then(&Affine::translate([1.0, 2.0, 3.0]));
        let s = m.to_srt().unwrap();
        let back = Affine::scale(s.scale)
            .then(&Affine::rotate(s.rotate))
            .then(&Affine::translate(s.translate));
        for p in [[1.0, 0.0, 0.0], [0.3, -2.0, 5.0]] {
            assert!(near(back.point(p), m.point(p)));
        }
        let gimbal = Affine::rotate([20.0, 90.0, 40.0]);
        let s = gimbal.to_srt().unwrap();
        assert!(near(
            Affine::rotate(s.rotate).point([0.2, 0.5, 0.7]),
            gimbal.point([0.2, 0.5, 0.7])
        ));
    }

    #[test]
    fn a_shear_has_no_srt() {
        let shear = Affine::scale([1.0, 2.0, 1.0]).then(&Affine::rotate([0.0, 0.0, 45.0]));
        assert!(shear.to_srt().is_some());
        let shear = Affine::rotate([0.0, 0.0, 45.0]).then(&Affine::scale([1.0, 2.0, 1.0]));
        assert!(shear.to_srt().is_none());
    }

    #[test]
    fn mirroring_conjugates_the_transform() {
        let m = Affine::rotate([0.0, 30.0, 0.0]).then(&Affine::translate([1.0, 2.0, 3.0]));
        let f = |p: [f64; 3]| [p[0], p[1], -p[2]];
        let p = [0.5, -1.0, 2.0];
        assert!(near(m.mirror_z().point(f(p)), f(m.point(p))));
    }

    #[test]
    fn normals_stay_perpendicular_under_scale() {
        let m = Affine::scale([1.0, 4.0, 1.0]);
        let n = m.normal([1.0, 1.0, 0.0]).unwrap();
        // The plane x + y = 0 holds <1, -1, 0>, scaled to <1, -4, 0>.
        assert!((n[0] * 1.0 + n[1] * -4.0).abs() < 1e-12);
    }
}

//! Points drawn uniformly over a shape's surface, for the path tracer's light sampling of
//! emitting surfaces (pbrt-v4, "Physically Based Rendering", 4th ed., section 6.5).

use glam::{Vec2, Vec3};

use super::{AaBox, Cone, Disc, Shape, Sphere, Torus, Triangle};

/// A point on a surface with the surface's outward (front-face) unit normal there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceSample {
    /// The point, world space.
    pub p: Vec3,
    /// The unit normal of the front face at `p`: outwards for spheres, boxes, cones and tori
    /// (an open cone's outer side), the side the vertices run counter-clockwise from for
    /// triangles, `normal` for discs.
    pub n: Vec3,
    /// The shape-specific hit parameters of `p` (a [`crate::geometry::Hit`]'s `uv`: the
    /// barycentrics of vertices 1 and 2 for triangles, unused otherwise).
    pub hit_uv: Vec2,
}

impl Shape {
    /// The surface area, for shapes that can be sampled; `None` for planes, implicit surfaces
    /// (polynomials, superellipsoids, blobs) and transformed shapes (which emitting surfaces light only when a path meets them).
    pub fn area(&self) -> Option<f32> {
        match self {
            Shape::Sphere(s) => Some(4.0 * std::f32::consts::PI * s.radius * s.radius),
            Shape::Disc(d) => {
                Some(std::f32::consts::PI * (d.radius * d.radius - d.inner_radius * d.inner_radius))
            }
            Shape::Triangle(t) => Some(0.5 * (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]).length()),
            Shape::AaBox(b) => {
                let e = b.max - b.min;
                Some(2.0 * (e.x * e.y + e.y * e.z + e.z * e.x))
            }
            Shape::Cone(c) => Some(cone_areas(c).iter().sum()),
            Shape::Torus(t) => {
                Some(4.0 * std::f32::consts::PI.powi(2) * t.major_radius * t.minor_radius)
            }
            Shape::Plane(_)
            | Shape::Poly(_)
            | Shape::Superellipsoid(_)
            | Shape::Blob(_)
            | Shape::Transformed(_)
            | Shape::Csg(_) => None,
            // no closed form for the swept shapes' areas: they light only what meets them
            Shape::Sor(_) | Shape::Lathe(_) | Shape::Prism(_) => None,
        }
    }

    /// A point drawn uniformly by area from `u` in [0, 1)^2; `None` where [`Shape::area`] is.
    pub fn sample_area(&self, u: Vec2) -> Option<SurfaceSample> {
        match self {
            Shape::Sphere(s) => Some(sphere(s, u)),
            Shape::Disc(d) => Some(disc(d, u)),
            Shape::Triangle(t) => Some(triangle(t, u)),
            Shape::AaBox(b) => Some(aabox(b, u)),
            Shape::Cone(c) => Some(cone(c, u)),
            Shape::Torus(t) => Some(torus(t, u)),
            Shape::Plane(_)
            | Shape::Poly(_)
            | Shape::Superellipsoid(_)
            | Shape::Blob(_)
            | Shape::Transformed(_)
            | Shape::Csg(_) => None,
            Shape::Sor(_) | Shape::Lathe(_) | Shape::Prism(_) => None,
        }
    }
}

fn sphere(s: &Sphere, u: Vec2) -> SurfaceSample {
    let z = 1.0 - 2.0 * u.x;
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = 2.0 * std::f32::consts::PI * u.y;
    let n = Vec3::new(r * phi.cos(), r * phi.sin(), z);
    SurfaceSample { p: s.center + s.radius * n, n, hit_uv: Vec2::ZERO }
}

fn disc(d: &Disc, u: Vec2) -> SurfaceSample {
    let n = d.normal.normalize();
    let f = crate::math::Frame::from_z(n);
    // uniform on the ring: radius from the inverse of the area's cdf
    let (r0, r1) = (d.inner_radius, d.radius);
    let r = (r0 * r0 + u.x * (r1 * r1 - r0 * r0)).max(0.0).sqrt();
    let phi = 2.0 * std::f32::consts::PI * u.y;
    let p = d.center + f.to_world(Vec3::new(r * phi.cos(), r * phi.sin(), 0.0));
    SurfaceSample { p, n, hit_uv: Vec2::ZERO }
}

fn triangle(t: &Triangle, u: Vec2) -> SurfaceSample {
    // uniform barycentrics (pbrt-v4's SampleUniformTriangle, after Heitz 2019)
    let (b0, b1) = if u.x < u.y {
        let b0 = u.x / 2.0;
        (b0, u.y - b0)
    } else {
        let b1 = u.y / 2.0;
        (u.x - b1, b1)
    };
    let [p0, p1, p2] = t.p;
    let p = b0 * p0 + b1 * p1 + (1.0 - b0 - b1) * p2;
    let n = (p1 - p0).cross(p2 - p0).normalize_or_zero();
    SurfaceSample { p, n, hit_uv: Vec2::new(b1, 1.0 - b0 - b1) }
}

fn aabox(b: &AaBox, u: Vec2) -> SurfaceSample {
    let e = b.max - b.min;
    let faces = [e.y * e.z, e.y * e.z, e.z * e.x, e.z * e.x, e.x * e.y, e.x * e.y];
    let total: f32 = faces.iter().sum();
    // pick a face by area with u.x, and reuse what is left of u.x along the face
    let mut x = u.x * total;
    let mut face = 5;
    for (i, a) in faces.iter().enumerate() {
        if x < *a || i == 5 {
            face = i;
            break;
        }
        x -= a;
    }
    let s = (x / faces[face].max(f32::MIN_POSITIVE)).clamp(0.0, 1.0);
    let axis = face / 2;
    let (a1, a2) = ((axis + 1) % 3, (axis + 2) % 3);
    let mut p = Vec3::ZERO;
    let mut n = Vec3::ZERO;
    p[axis] = if face % 2 == 0 { b.min[axis] } else { b.max[axis] };
    n[axis] = if face % 2 == 0 { -1.0 } else { 1.0 };
    p[a1] = b.min[a1] + s * e[a1];
    p[a2] = b.min[a2] + u.y * e[a2];
    SurfaceSample { p, n, hit_uv: Vec2::ZERO }
}

/// The areas of a cone's side, base end and cap end (the ends 0 when open): the side of a
/// frustum is `pi (r0 + r1) L`, with `L` its slant height.
fn cone_areas(c: &Cone) -> [f32; 3] {
    let pi = std::f32::consts::PI;
    let (r0, r1) = (c.base_radius, c.cap_radius);
    let slant = (c.height * c.height + (r1 - r0) * (r1 - r0)).sqrt();
    let ends = if c.open { 0.0 } else { 1.0 };
    [pi * (r0 + r1) * slant, ends * pi * r0 * r0, ends * pi * r1 * r1]
}

fn cone(c: &Cone, u: Vec2) -> SurfaceSample {
    let areas = cone_areas(c);
    let total: f32 = areas.iter().sum();
    let phi = 2.0 * std::f32::consts::PI * u.y;
    let radial = c.axis_u * phi.cos() + c.axis_v * phi.sin();
    let (r0, r1) = (c.base_radius, c.cap_radius);
    // the part by area with u.x, and what is left of u.x across the part
    let x = u.x * total;
    if x < areas[0] || areas[1] + areas[2] <= 0.0 {
        // the side: the height fraction f has density proportional to r(f) = r0 + (r1 - r0) f;
        // its cdf (r0 f + (r1 - r0) f^2 / 2) / ((r0 + r1) / 2) = s, solved in the form without
        // cancellation when r1 is near r0
        let s = (x / areas[0].max(f32::MIN_POSITIVE)).clamp(0.0, 1.0);
        let root = r0 + (r0 * r0 + s * (r1 * r1 - r0 * r0)).max(0.0).sqrt();
        let f = if root > 0.0 { (s * (r0 + r1) / root).clamp(0.0, 1.0) } else { 0.0 };
        let k = (r1 - r0) / c.height;
        let p = c.base + radial * (r0 + (r1 - r0) * f) + c.axis * (f * c.height);
        let n = (radial - c.axis * k).normalize();
        return SurfaceSample { p, n, hit_uv: Vec2::ZERO };
    }
    // an end: uniform on its disc
    let (x, area, center, r, n) = if x < areas[0] + areas[1] {
        (x - areas[0], areas[1], c.base, r0, -c.axis)
    } else {
        (x - areas[0] - areas[1], areas[2], c.cap, r1, c.axis)
    };
    let s = (x / area.max(f32::MIN_POSITIVE)).clamp(0.0, 1.0);
    SurfaceSample { p: center + radial * (r * s.sqrt()), n, hit_uv: Vec2::ZERO }
}

fn torus(t: &Torus, u: Vec2) -> SurfaceSample {
    let tau = std::f32::consts::TAU;
    let (big, r) = (t.major_radius, t.minor_radius);
    // the area element is (R + r cos phi) dtheta dphi: theta uniform, phi by inverting its cdf
    // (R phi + r sin phi) / (2 pi R) = u.x, which is monotonic (R > r), by Newton steps
    let target = tau * big * u.x;
    let mut phi = tau * u.x;
    for _ in 0..8 {
        let g = big * phi + r * phi.sin() - target;
        phi = (phi - g / (big + r * phi.cos())).clamp(0.0, tau);
    }
    let theta = tau * u.y;
    let across = Vec3::new(theta.cos(), 0.0, -theta.sin());
    let n = across * phi.cos() + Vec3::Y * phi.sin();
    SurfaceSample { p: t.center + across * big + n * r, n, hit_uv: Vec2::ZERO }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampler::Rng;

    #[test]
    fn samples_lie_on_the_surface_with_its_outward_normal() {
        let shapes = [
            Shape::Sphere(Sphere { center: Vec3::new(1.0, 2.0, 3.0), radius: 2.0 }),
            Shape::Disc(Disc {
                center: Vec3::ZERO,
                normal: Vec3::Y,
                radius: 2.0,
                inner_radius: 1.0,
            }),
            Shape::AaBox(AaBox { min: Vec3::ZERO, max: Vec3::new(1.0, 2.0, 3.0) }),
        ];
        let mut rng = Rng::new(1, 2, 3);
        for s in &shapes {
            let b = s.bounds().unwrap();
            for _ in 0..200 {
                let q = s.sample_area(rng.next_vec2()).unwrap();
                assert!((q.n.length() - 1.0).abs() < 1e-5);
                let grown = crate::math::Bounds3 {
                    min: b.min - Vec3::splat(1e-4),
                    max: b.max + Vec3::splat(1e-4),
                };
                assert!(grown.contains(q.p), "{q:?} outside {b:?}");
            }
        }
        let sphere = Sphere { center: Vec3::ZERO, radius: 2.0 };
        let q = Shape::Sphere(sphere).sample_area(Vec2::new(0.3, 0.7)).unwrap();
        assert!((q.p.length() - 2.0).abs() < 1e-5 && q.p.normalize().dot(q.n) > 0.9999);
    }

    #[test]
    fn cone_and_torus_samples_lie_on_the_surface_with_the_area_density() {
        let pointed =
            Cone::new(Vec3::new(0.5, 0.0, 0.0), 1.0, Vec3::new(0.5, 3.0, 0.0), 0.0, false).unwrap();
        let tube = Cone::cylinder(Vec3::ZERO, Vec3::new(1.0, 1.0, 0.0), 0.5, true).unwrap();
        let ring = Torus { center: Vec3::new(0.0, 1.0, 0.0), major_radius: 1.0, minor_radius: 0.5 };
        let mut rng = Rng::new(4, 5, 6);
        let n = 20_000;
        let (mut base, mut side, mut height) = (0, 0, 0.0);
        let mut outer = 0;
        for _ in 0..n {
            for c in [&pointed, &tube] {
                let q = cone(c, rng.next_vec2());
                assert!((q.n.length() - 1.0).abs() < 1e-4);
                // a step along the normal leaves the solid, one against it enters it, away
                // from the rims (where a step inwards can leave through the other part)
                let rel = q.p - c.base;
                let z = rel.dot(c.axis) / c.height;
                let rho = (rel - c.axis * rel.dot(c.axis)).length();
                let end = q.n.dot(c.axis).abs() > 0.999;
                let rim = if end {
                    rho > 0.99 * c.base_radius.max(c.cap_radius)
                } else {
                    !(0.01..0.99).contains(&z)
                };
                let eps = 1e-3;
                assert!(
                    rim || (!c.contains(q.p + q.n * eps) && c.contains(q.p - q.n * eps)),
                    "{q:?}"
                );
            }
            let q = cone(&pointed, rng.next_vec2());
            if q.n.y < -0.99 {
                base += 1;
            } else {
                side += 1;
                height += q.p.y / 3.0;
            }
            let q = torus(&ring, rng.next_vec2());
            let rel = q.p - ring.center;
            let rho = (rel.x * rel.x + rel.z * rel.z).sqrt();
            assert!((((rho - 1.0).powi(2) + rel.y * rel.y).sqrt() - 0.5).abs() < 1e-4);
            outer += (rho > 1.0) as u32;
        }
        // the base's share of the area: pi / (pi + pi sqrt(10)); the side's mean height
        // fraction (r0 + 2 r1) / (3 (r0 + r1)) = 1/3; the outer half of the torus's share
        // 1/2 + r / (pi R)
        let share = base as f32 / n as f32;
        assert!((share - 1.0 / (1.0 + 10f32.sqrt())).abs() < 0.01, "{share}");
        let mean = height / side as f32;
        assert!((mean - 1.0 / 3.0).abs() < 0.01, "{mean}");
        let outer = outer as f32 / n as f32;
        assert!((outer - (0.5 + 0.5 / std::f32::consts::PI)).abs() < 0.015, "{outer}");
        let area = Shape::Torus(ring).area().unwrap();
        assert!((area - 2.0 * std::f32::consts::PI.powi(2)).abs() < 1e-4);
    }

    #[test]
    fn the_mean_of_uniform_triangle_samples_is_the_centroid() {
        let t = Triangle {
            p: [Vec3::ZERO, Vec3::new(4.0, 0.0, 0.0), Vec3::new(0.0, 2.0, 0.0)],
            mesh: 0,
            index: 0,
        };
        let mut rng = Rng::new(9, 9, 9);
        let n = 20_000;
        let mut sum = Vec3::ZERO;
        for _ in 0..n {
            sum += triangle(&t, rng.next_vec2()).p;
        }
        let mean = sum / n as f32;
        assert!((mean - Vec3::new(4.0 / 3.0, 2.0 / 3.0, 0.0)).length() < 0.03, "{mean}");
        assert_eq!(Shape::Triangle(t).area(), Some(4.0));
    }
}

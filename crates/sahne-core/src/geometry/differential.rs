//! Ray differentials (Igehy, "Tracing Ray Differentials", SIGGRAPH 1999): a ray's neighbours
//! through the next pixel in x and in y, followed to a surface to find how far one pixel reaches
//! there, in space and in texture coordinates, and on through mirrors and refractions. The
//! formulas are pbrt's: `SurfaceInteraction::ComputeDifferentials` of pbrt-v4 (Pharr, Jakob and
//! Humphreys, "Physically Based Rendering", 4th ed., section 10.1.3) and the specular
//! reflection and transmission differentials of pbrt-v3 (3rd ed., section 10.1.3).

use glam::{Vec2, Vec3};

use super::SurfaceInteraction;
use crate::texture::UvFootprint;

/// The neighbours of a ray: the rays through the next pixel to the right (x) and the next one
/// down (y), with the same lens point. Directions need not be unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RayDifferential {
    /// Origin of the x neighbour.
    pub rx_origin: Vec3,
    /// Direction of the x neighbour.
    pub rx_dir: Vec3,
    /// Origin of the y neighbour.
    pub ry_origin: Vec3,
    /// Direction of the y neighbour.
    pub ry_dir: Vec3,
}

/// How one pixel step moves a surface point: in space (world units, in the tangent plane) and
/// in texture coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointDifferentials {
    /// dp/dx.
    pub dpdx: Vec3,
    /// dp/dy.
    pub dpdy: Vec3,
    /// d(u, v)/dx and d(u, v)/dy.
    pub footprint: UvFootprint,
}

/// Largest derivative kept, in texture units per pixel: beyond it a footprint means nothing
/// (pbrt-v4 clamps to the same).
const MAX_DUV: f32 = 1e8;

/// d(u, v)/dx and d(u, v)/dy from dp/du, dp/dv and dp/dx, dp/dy: the least-squares solution of
/// `dp/dx = dp/du du/dx + dp/dv dv/dx` (the normal equations, pbrt-v4 section 10.1.3). None
/// where dp/du and dp/dv span no plane.
pub fn footprint_of(dpduv: [Vec3; 2], dpdx: Vec3, dpdy: Vec3) -> UvFootprint {
    let [dpdu, dpdv] = dpduv;
    let (a00, a01, a11) = (dpdu.dot(dpdu), dpdu.dot(dpdv), dpdv.dot(dpdv));
    let inv_det = 1.0 / (a00 * a11 - a01 * a01);
    if !inv_det.is_finite() {
        return UvFootprint::NONE;
    }
    let solve = |d: Vec3| {
        let (b0, b1) = (dpdu.dot(d), dpdv.dot(d));
        let du = (a11 * b0 - a01 * b1) * inv_det;
        let dv = (a00 * b1 - a01 * b0) * inv_det;
        let keep = |x: f32| if x.is_finite() { x.clamp(-MAX_DUV, MAX_DUV) } else { 0.0 };
        Vec2::new(keep(du), keep(dv))
    };
    UvFootprint { duvdx: solve(dpdx), duvdy: solve(dpdy) }
}

impl RayDifferential {
    /// The differentials at `si`, where the ray hit: each neighbour meets the plane through
    /// `si.p` of normal `si.ng` (the surface to first order). `None` where a neighbour runs
    /// parallel to it, or the result is not finite.
    pub fn at(&self, si: &SurfaceInteraction) -> Option<PointDifferentials> {
        let n = si.ng;
        let d = n.dot(si.p);
        let hit = |o: Vec3, dir: Vec3| {
            let t = (d - n.dot(o)) / n.dot(dir);
            t.is_finite().then(|| o + dir * t - si.p)
        };
        let dpdx = hit(self.rx_origin, self.rx_dir)?;
        let dpdy = hit(self.ry_origin, self.ry_dir)?;
        if !(dpdx.is_finite() && dpdy.is_finite()) {
            return None;
        }
        Some(PointDifferentials { dpdx, dpdy, footprint: footprint_of(si.dpduv, dpdx, dpdy) })
    }

    /// dn/dx and dn/dy of the shading normal `n` (on the side of `wo`) at `si`.
    fn normal_differentials(si: &SurfaceInteraction, d: &PointDifferentials, n: Vec3) -> [Vec3; 2] {
        let [dndu, dndv] = si.dnduv;
        let (fx, fy) = (d.footprint.duvdx, d.footprint.duvdy);
        let sign = if n.dot(si.ns) < 0.0 { -1.0 } else { 1.0 };
        [(dndu * fx.x + dndv * fx.y) * sign, (dndu * fy.x + dndv * fy.y) * sign]
    }

    /// The neighbours of the mirror reflection `wi` of `wo` about the shading normal `n` (unit,
    /// on the side of `wo`, which points away from the surface), for a ray that arrived with
    /// these differentials and hit `si` with `d` (pbrt-v3, `SpecularReflect`):
    /// `wi' = wi - dwo + 2 ((wo . n) dn + d(wo . n) n)`.
    pub fn reflected(
        &self,
        si: &SurfaceInteraction,
        d: &PointDifferentials,
        wo: Vec3,
        n: Vec3,
        wi: Vec3,
    ) -> RayDifferential {
        let [dndx, dndy] = Self::normal_differentials(si, d, n);
        let dir = |rdir: Vec3, dn: Vec3| {
            let dwo = -rdir.normalize_or_zero() - wo;
            let ddn = dwo.dot(n) + wo.dot(dn);
            wi - dwo + 2.0 * (wo.dot(n) * dn + ddn * n)
        };
        RayDifferential {
            rx_origin: si.p + d.dpdx,
            rx_dir: dir(self.rx_dir, dndx),
            ry_origin: si.p + d.dpdy,
            ry_dir: dir(self.ry_dir, dndy),
        }
    }

    /// The neighbours of the refraction `wi` of `wo` through the shading normal `n` (unit, on
    /// the side of `wo`) with the ratio of indices `eta = n_from / n_to` (pbrt-v3,
    /// `SpecularTransmit`): with `mu = eta (wo . n) - |wi . n|`,
    /// `wi' = wi - eta dwo + mu dn + dmu n`, `dmu = (eta - eta^2 (wo . n) / |wi . n|) d(wo . n)`.
    pub fn refracted(
        &self,
        si: &SurfaceInteraction,
        d: &PointDifferentials,
        wo: Vec3,
        n: Vec3,
        eta: f32,
        wi: Vec3,
    ) -> RayDifferential {
        let [dndx, dndy] = Self::normal_differentials(si, d, n);
        let (cos_o, cos_i) = (wo.dot(n), wi.dot(n).abs());
        let mu = eta * cos_o - cos_i;
        let dir = |rdir: Vec3, dn: Vec3| {
            let dwo = -rdir.normalize_or_zero() - wo;
            let ddn = dwo.dot(n) + wo.dot(dn);
            let dmu = (eta - eta * eta * cos_o / cos_i) * ddn;
            wi - eta * dwo + mu * dn + dmu * n
        };
        RayDifferential {
            rx_origin: si.p + d.dpdx,
            rx_dir: dir(self.rx_dir, dndx),
            ry_origin: si.p + d.dpdy,
            ry_dir: dir(self.ry_dir, dndy),
        }
    }

    /// True when every part is finite.
    pub fn is_finite(&self) -> bool {
        self.rx_origin.is_finite()
            && self.rx_dir.is_finite()
            && self.ry_origin.is_finite()
            && self.ry_dir.is_finite()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::Camera;
    use crate::geometry::Ray;
    use crate::shape::{Plane, Sphere};

    fn camera() -> Camera {
        let (eye, at) = (Vec3::new(0.3, 2.0, 4.0), Vec3::new(0.0, 0.0, -3.0));
        Camera::new(eye, at, Vec3::Y, 50f32.to_radians(), 0.0, 1.0, 320, 240).unwrap()
    }

    fn close(got: Vec2, want: Vec2, tol: f32) -> bool {
        (got - want).length() <= tol * want.length()
    }

    #[test]
    fn a_planes_footprint_is_the_uv_step_to_the_neighbouring_pixels() {
        let c = camera();
        let floor = Plane { point: Vec3::ZERO, normal: Vec3::Y };
        let uv_at = |film: Vec2| {
            let r = c.generate_ray(film, Vec2::ZERO);
            floor.interaction(&r, floor.intersect(&r, f32::INFINITY).unwrap()).uv
        };
        for film in [Vec2::new(160.5, 200.5), Vec2::new(20.5, 150.5), Vec2::new(300.5, 130.5)] {
            let ray = c.generate_ray(film, Vec2::ZERO);
            let si = floor.interaction(&ray, floor.intersect(&ray, f32::INFINITY).unwrap());
            let fp = c.differential(&ray).unwrap().at(&si).unwrap().footprint;
            // central differences: exact to second order on the plane's projective map
            let dx = (uv_at(film + Vec2::X) - uv_at(film - Vec2::X)) * 0.5;
            let dy = (uv_at(film + Vec2::Y) - uv_at(film - Vec2::Y)) * 0.5;
            assert!(close(fp.duvdx, dx, 0.03), "{film}: {} vs {dx}", fp.duvdx);
            assert!(close(fp.duvdy, dy, 0.03), "{film}: {} vs {dy}", fp.duvdy);
            // farther pixels (higher on the film) have larger footprints
        }
        let near = c.differential(&c.generate_ray(Vec2::new(160.5, 230.5), Vec2::ZERO)).unwrap();
        let far = c.differential(&c.generate_ray(Vec2::new(160.5, 125.5), Vec2::ZERO)).unwrap();
        let fp = |d: RayDifferential, film: Vec2| {
            let r = c.generate_ray(film, Vec2::ZERO);
            let si = floor.interaction(&r, floor.intersect(&r, f32::INFINITY).unwrap());
            d.at(&si).unwrap().footprint.duvdy.length()
        };
        assert!(
            fp(far, Vec2::new(160.5, 125.5)) > 5.0 * fp(near, Vec2::new(160.5, 230.5)),
            "towards the horizon the footprint grows"
        );
    }

    #[test]
    fn a_spheres_footprint_is_the_uv_step_to_the_neighbouring_pixels() {
        let c = camera();
        let ball = Sphere { center: Vec3::new(0.0, 0.5, -2.0), radius: 1.2 };
        let target = c.project(Vec3::new(0.4, 0.9, -0.9)).unwrap();
        let uv_at = |film: Vec2| {
            let r = c.generate_ray(film, Vec2::ZERO);
            ball.interaction(&r, ball.intersect(&r, f32::INFINITY).unwrap(), true).uv
        };
        let ray = c.generate_ray(target, Vec2::ZERO);
        let si = ball.interaction(&ray, ball.intersect(&ray, f32::INFINITY).unwrap(), true);
        let fp = c.differential(&ray).unwrap().at(&si).unwrap().footprint;
        let dx = (uv_at(target + Vec2::X) - uv_at(target - Vec2::X)) * 0.5;
        let dy = (uv_at(target + Vec2::Y) - uv_at(target - Vec2::Y)) * 0.5;
        assert!(close(fp.duvdx, dx, 0.05), "{} vs {dx}", fp.duvdx);
        assert!(close(fp.duvdy, dy, 0.05), "{} vs {dy}", fp.duvdy);
    }

    #[test]
    fn through_a_flat_mirror_the_footprint_is_the_mirrored_cameras() {
        let c = camera();
        // a mirror across the view (the plane z = -3, facing the camera), the floor y = 0
        let mirror = Plane { point: Vec3::new(0.0, 0.0, -3.0), normal: Vec3::Z };
        let floor = Plane { point: Vec3::ZERO, normal: Vec3::Y };
        let flip = |v: Vec3| Vec3::new(v.x, v.y, -v.z);
        let mirrored_point = |p: Vec3| Vec3::new(p.x, p.y, -6.0 - p.z);
        for film in [Vec2::new(160.5, 60.5), Vec2::new(40.5, 90.5)] {
            let (ray, diff) = c.generate_ray_differential(film, Vec2::ZERO);
            let si = mirror.interaction(&ray, mirror.intersect(&ray, f32::INFINITY).unwrap());
            let d = diff.at(&si).unwrap();
            let (wo, n) = (-ray.dir, si.ns);
            let wi = ray.dir - 2.0 * ray.dir.dot(n) * n;
            let reflected = diff.reflected(&si, &d, wo, n, wi);
            let bounce = Ray::new(si.p, wi);
            let t = floor.intersect(&bounce, f32::INFINITY).expect("the floor in the mirror");
            let hit = floor.interaction(&bounce, t);
            let got = reflected.at(&hit).unwrap().footprint;
            // the mirrored camera: its eye behind the mirror, its rays the mirror images of the
            // camera's, meeting the floor without a bounce
            let eye = mirrored_point(c.position());
            let image = RayDifferential {
                rx_origin: eye,
                rx_dir: flip(diff.rx_dir),
                ry_origin: eye,
                ry_dir: flip(diff.ry_dir),
            };
            let direct = Ray::new(eye, flip(ray.dir));
            let t2 = floor.intersect(&direct, f32::INFINITY).unwrap();
            let hit2 = floor.interaction(&direct, t2);
            assert!((hit2.p - hit.p).length() < 1e-3, "the same floor point");
            let want = image.at(&hit2).unwrap().footprint;
            assert!(close(got.duvdx, want.duvdx, 0.01), "{film}: {} vs {}", got.duvdx, want.duvdx);
            assert!(close(got.duvdy, want.duvdy, 0.01), "{film}: {} vs {}", got.duvdy, want.duvdy);
        }
    }

    #[test]
    fn a_curved_mirror_spreads_the_footprint_as_its_neighbours_reflections_do() {
        let c = camera();
        let ball = Sphere { center: Vec3::new(0.0, 1.0, -1.0), radius: 0.8 };
        let floor = Plane { point: Vec3::ZERO, normal: Vec3::Y };
        let bounce = |r: Ray| {
            let si = ball.interaction(&r, ball.intersect(&r, f32::INFINITY)?, true);
            let wi = r.dir - 2.0 * r.dir.dot(si.ns) * si.ns;
            Some((si, wi))
        };
        let uv_at = |film: Vec2| {
            let (si, wi) = bounce(c.generate_ray(film, Vec2::ZERO)).unwrap();
            let r = Ray::new(si.p, wi);
            floor.interaction(&r, floor.intersect(&r, f32::INFINITY).unwrap()).uv
        };
        // a point on the ball's lower half, which sees the floor
        let film = c.project(Vec3::new(0.25, 0.45, -0.6)).unwrap();
        let (ray, diff) = c.generate_ray_differential(film, Vec2::ZERO);
        let (si, wi) = bounce(ray).unwrap();
        let d = diff.at(&si).unwrap();
        let reflected = diff.reflected(&si, &d, -ray.dir, si.ns, wi);
        let r = Ray::new(si.p, wi);
        let hit = floor.interaction(&r, floor.intersect(&r, f32::INFINITY).unwrap());
        let got = reflected.at(&hit).unwrap().footprint;
        let dx = (uv_at(film + Vec2::X) - uv_at(film - Vec2::X)) * 0.5;
        let dy = (uv_at(film + Vec2::Y) - uv_at(film - Vec2::Y)) * 0.5;
        assert!(close(got.duvdx, dx, 0.05), "{} vs {dx}", got.duvdx);
        assert!(close(got.duvdy, dy, 0.05), "{} vs {dy}", got.duvdy);
    }

    #[test]
    fn a_refracted_footprint_follows_snells_law_to_the_neighbours() {
        // a glass slab's top face y = 0 (ior 1.5) and a floor inside it at y = -1
        let c = camera();
        let top = Plane { point: Vec3::ZERO, normal: Vec3::Y };
        let floor = Plane { point: Vec3::new(0.0, -1.0, 0.0), normal: Vec3::Y };
        let eta = 1.0 / 1.5;
        let through = |r: Ray| {
            let si = top.interaction(&r, top.intersect(&r, f32::INFINITY).unwrap());
            // Snell's law: the tangential part scales by eta, the normal part keeps unit length
            let (n, d) = (si.ns, r.dir);
            let tangential = (d - n * d.dot(n)) * eta;
            let wi = tangential - n * (1.0 - tangential.length_squared()).sqrt();
            (si, wi)
        };
        let uv_at = |film: Vec2| {
            let (si, wi) = through(c.generate_ray(film, Vec2::ZERO));
            let r = Ray::new(si.p, wi);
            floor.interaction(&r, floor.intersect(&r, f32::INFINITY).unwrap()).uv
        };
        let film = Vec2::new(150.5, 180.5);
        let (ray, diff) = c.generate_ray_differential(film, Vec2::ZERO);
        let (si, wi) = through(ray);
        let d = diff.at(&si).unwrap();
        let refracted = diff.refracted(&si, &d, -ray.dir, si.ns, eta, wi);
        let r = Ray::new(si.p, wi);
        let hit = floor.interaction(&r, floor.intersect(&r, f32::INFINITY).unwrap());
        let got = refracted.at(&hit).unwrap().footprint;
        let dx = (uv_at(film + Vec2::X) - uv_at(film - Vec2::X)) * 0.5;
        let dy = (uv_at(film + Vec2::Y) - uv_at(film - Vec2::Y)) * 0.5;
        assert!(close(got.duvdx, dx, 0.03), "{} vs {dx}", got.duvdx);
        assert!(close(got.duvdy, dy, 0.03), "{} vs {dy}", got.duvdy);
        // without the refraction's change of direction the footprint would be smaller
        let straight =
            RayDifferential { rx_origin: si.p + d.dpdx, ry_origin: si.p + d.dpdy, ..diff };
        let naive = straight.at(&hit).unwrap().footprint;
        assert!(!close(naive.duvdy, dy, 0.1), "{} vs {dy}", naive.duvdy);
    }

    #[test]
    fn no_footprint_where_the_surface_has_no_texture_partials() {
        let si_fp = footprint_of([Vec3::ZERO; 2], Vec3::X, Vec3::Y);
        assert!(si_fp.is_none());
        let fp = footprint_of([Vec3::X * 2.0, Vec3::Z], Vec3::X, Vec3::Z * 0.5);
        assert_eq!((fp.duvdx, fp.duvdy), (Vec2::new(0.5, 0.0), Vec2::new(0.0, 0.5)));
    }
}

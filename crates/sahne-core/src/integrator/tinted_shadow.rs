//! Shadow rays through filtered surfaces, as POV-Ray casts them: each surface crossed lets
//! through what its refracted ray would carry, `k_t lerp(1, C, filter)` per channel (POV-Ray's
//! `filter * C + transmit`, "POV-Ray 3.7 reference", pigment, "Color Expressions"), and the
//! light fades along the stretches inside a fading solid. Only for scenes whose materials ask
//! for it (`filter_shadows`); the others keep `Scene::transmittance`.

use crate::geometry::{spawn_ray, Ray};
use crate::math::Rgb;
use crate::scene::Scene;

/// The most surfaces a shadow ray is followed through; past them it is blocked.
const MAX_CROSSINGS: usize = 64;

/// The light that passes along the segment `(0, t_max)` of `ray`, per channel: the product over
/// the surfaces met of their factor (k_t, or `k_t lerp(1, C, filter)` with `filter_shadows`),
/// times the fade of each stretch that ends on the inside of a fading solid. Black as soon as an
/// opaque surface is met. CSG objects are crossed at each boundary, with that leaf's material.
pub(crate) fn tinted_transmittance(scene: &Scene, ray: &Ray, t_max: f32) -> Rgb {
    let mut s = Rgb::WHITE;
    let mut ray = *ray;
    let mut t_max = t_max;
    let len = ray.dir.length();
    for _ in 0..MAX_CROSSINGS {
        let Some(hit) = scene.intersect(&ray, t_max) else { return s };
        let m = scene.whitted_material_at(&hit);
        if m.transparency <= 0.0 && m.see_through.is_none() && !m.no_shadow {
            return Rgb::BLACK;
        }
        let si = scene.interaction(&ray, &hit, m.filter_shadows && m.color.needs_uv());
        let (kt, filter) = m.see_through_at(si.p);
        let mut f = Rgb::splat(if m.no_shadow { 1.0 } else { kt });
        if m.filter_shadows && !m.no_shadow {
            if filter > 0.0 {
                let c = m.color.eval(si.p, si.uv) * si.vertex_color;
                f = (Rgb::splat(1.0 - filter) + c * filter) * kt;
            }
            if let (false, Some(fade)) = (si.front_face, &m.fade) {
                f = f * fade.transmittance(hit.t * len);
            }
        }
        s = s * f;
        if s.is_black() {
            return Rgb::BLACK;
        }
        let next = spawn_ray(si.p, si.ng, ray.dir);
        t_max -= (next.origin - ray.origin).dot(ray.dir) / (len * len);
        if t_max <= 0.0 {
            return s;
        }
        ray = next;
    }
    Rgb::BLACK
}

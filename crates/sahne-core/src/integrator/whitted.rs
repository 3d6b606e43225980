use glam::Vec3;

use super::tinted_shadow::tinted_transmittance;
use super::{Integrator, RayStats, Sample};
use crate::geometry::{spawn_ray, spawn_ray_to, Hit, Ray, RayDifferential, SurfaceInteraction};
use crate::light::LightSample;
use crate::material::{Layering, WhittedMaterial};
use crate::math::Rgb;
use crate::raytree::{RayHit, RayKind, RayNode, Recorder, ShadowTest};
use crate::sampler::Rng;
use crate::scene::Scene;

/// The recursive ray tracer of Whitted ("An Improved Illumination Model for Shaded Display",
/// CACM 23(6), 1980), exactly as `scene-format.md` defines it:
///
/// ```text
/// I = k_a A C + emission
///   + sum over lights and light samples of S L (k_d C max(0, N.L) + k_s max(0, R.V)^n)
///   + k_r trace(reflected) + k_t trace(refracted)
/// ```
///
/// A ray deeper than `max_depth` adds nothing; a ray that hits nothing brings the background, or
/// the scene's environment in its direction (camera rays see it when it is visible, reflected
/// and refracted rays always).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Whitted {
    /// The depth limit of the ray tree; the primary ray has depth 1.
    pub max_depth: u32,
}

/// Which terms of the Whitted sum are traced: all of them by default. Turning terms off shows,
/// step by step, what each adds (the web page's lesson mode).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WhittedOptions {
    /// Shade with the surface colour alone (no light at all): what the primary rays see.
    pub flat: bool,
    /// Ambient, emission and the direct light of every light (diffuse and specular).
    pub local: bool,
    /// Shadow rays: without them every light sample counts as unblocked (S = 1).
    pub shadows: bool,
    /// The reflected ray (k_r).
    pub reflection: bool,
    /// The refracted ray (k_t).
    pub refraction: bool,
    /// Each light once: an area light as a point at its centre with all of its intensity,
    /// instead of its `nu x nv` samples (a cheap first preview); off by default.
    pub one_sample_per_light: bool,
}

impl Default for WhittedOptions {
    fn default() -> Self {
        WhittedOptions {
            flat: false,
            local: true,
            shadows: true,
            reflection: true,
            refraction: true,
            one_sample_per_light: false,
        }
    }
}

/// [`Whitted`] with some terms turned off ([`WhittedOptions`]), as an [`Integrator`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WhittedWith {
    /// The integrator and its depth limit.
    pub whitted: Whitted,
    /// The terms traced.
    pub options: WhittedOptions,
}

impl Integrator for WhittedWith {
    fn radiance(&self, scene: &Scene, ray: Ray, rng: &mut Rng, stats: &mut RayStats) -> Rgb {
        let mut ctx = Ctx { scene, rng, stats, tree: None, opts: self.options };
        self.whitted.camera_ray::<false>(&mut ctx, ray)
    }
}

struct Ctx<'a> {
    opts: WhittedOptions,
    scene: &'a Scene,
    rng: &'a mut Rng,
    stats: &'a mut RayStats,
    tree: Option<&'a mut Recorder>,
}

impl Integrator for Whitted {
    fn radiance(&self, scene: &Scene, ray: Ray, rng: &mut Rng, stats: &mut RayStats) -> Rgb {
        let mut ctx = Ctx { scene, rng, stats, tree: None, opts: WhittedOptions::default() };
        self.camera_ray::<false>(&mut ctx, ray)
    }

    /// On a transparent background the coverage is whether the camera ray meets anything (one
    /// more ray: the format's Whitted tracer has no alpha of its own; what it sees through a
    /// refracting surface counts as covered). Otherwise [`Integrator::radiance`] at alpha 1.
    /// Shadow catchers are the path tracer's: Whitted shades them as their material.
    fn sample(&self, scene: &Scene, ray: Ray, rng: &mut Rng, stats: &mut RayStats) -> Sample {
        let rgb = self.radiance(scene, ray, rng, stats);
        if !scene.transparent_background() {
            return Sample::opaque(rgb);
        }
        stats.rays += 1;
        if visible_hit(scene, ray, RayKind::Primary).0.is_some() {
            Sample { rgb, alpha: 1.0, catcher: None }
        } else {
            // premultiplied: nothing covered, no colour (whatever the background's colour)
            Sample { rgb: Rgb::BLACK, alpha: 0.0, catcher: None }
        }
    }
}

impl Whitted {
    /// Traces a primary ray exactly as [`Integrator::radiance`] does (same random numbers,
    /// same result to the bit), and records its ray tree.
    pub fn trace_tree(
        &self,
        scene: &Scene,
        ray: Ray,
        rng: &mut Rng,
        stats: &mut RayStats,
    ) -> (Rgb, RayNode) {
        let mut rec = Recorder::default();
        let mut ctx =
            Ctx { scene, rng, stats, tree: Some(&mut rec), opts: WhittedOptions::default() };
        let color = self.camera_ray::<true>(&mut ctx, ray);
        let root =
            rec.root.take().unwrap_or_else(|| empty_node(RayKind::Primary, 1, ray, Rgb::WHITE));
        (color, root)
    }

    /// A camera ray's colour: traced with its differentials, then taken from the scene's colour
    /// space to linear ([`Scene::to_linear`]; the recorded tree keeps the scene's space).
    #[inline]
    fn camera_ray<const R: bool>(&self, c: &mut Ctx, ray: Ray) -> Rgb {
        let diff = primary_differential(c.scene, &ray);
        let color = self.trace::<R>(c, ray, diff, 1, RayKind::Primary, Rgb::WHITE, 1.0);
        c.scene.to_linear(color)
    }

    /// Traces one ray, with its differentials when textures are filtered; `R` says whether its
    /// tree is recorded (compiled away when not).
    fn trace<const R: bool>(
        &self,
        c: &mut Ctx,
        ray: Ray,
        diff: Option<RayDifferential>,
        depth: u32,
        kind: RayKind,
        weight: Rgb,
        share: f32,
    ) -> Rgb {
        if depth > self.max_depth {
            return Rgb::BLACK;
        }
        c.stats.rays += 1;
        let (hit, ray, passed) = visible_hit(c.scene, ray, kind);
        let Some((hit, m)) = hit else {
            // the environment, where the scene has one: seen by camera rays when it is visible,
            // always in reflections and through glass (it lights nothing here: the ambient term
            // stands for light from all around)
            let bg = match c.scene.environment() {
                Some(env) if depth > 1 || c.scene.environment_visible() => {
                    env.radiance(ray.dir.normalize())
                }
                _ => c.scene.background(),
            };
            let bg = match c.scene.fog() {
                Some(f) => f.apply(bg, f32::INFINITY),
                None => bg,
            };
            if let Some(t) = recorder::<R>(c) {
                let mut node = empty_node(kind, depth, ray, weight);
                node.local = bg;
                node.color = bg;
                t.attach(node);
            }
            return bg;
        };
        let uv = m.color.needs_uv() || m.layers.iter().any(|l| l.color.needs_uv());
        let mut si = c.scene.interaction(&ray, &hit, uv);
        let unbumped = si.ns;
        if let Some(b) = &m.bump {
            si.ns = b.perturb(si.ns, si.p);
        }
        // the pixel's footprint here: for this surface's texture, and for the rays it sends on
        let dp = diff.and_then(|d| d.at(&si));
        if let Some(dp) = dp {
            si.footprint = dp.footprint;
        }
        let mut total = if c.opts.local && !c.opts.flat { m.emission } else { Rgb::BLACK };
        let scene = c.scene;
        if let Some(t) = recorder::<R>(c) {
            let mut node = empty_node(kind, depth, ray, weight);
            let object = scene.primitive(hit.prim).object;
            let n = if si.ns.dot(ray.dir) > 0.0 { -si.ns } else { si.ns };
            node.hit =
                Some(RayHit { object, t: hit.t, point: si.p, normal: n, inside: !si.front_face });
            node.local = total;
            t.open(node);
        }
        // the layers top first, each lit by what the ones above let through; a material
        // without layers is its own only layer
        let mut through = Rgb::WHITE;
        let mut n = si.ns;
        for layer in m.layers.iter().rev().chain(std::iter::once(m)) {
            if !m.layers.is_empty() {
                si.ns = layer.bump.as_ref().map_or(unbumped, |b| b.perturb(unbumped, si.p));
            }
            let layered = Layered { material: layer, through, blended: m.layering };
            through = self.shade::<R>(c, &ray, diff, dp, &si, depth, share, layered, &mut total);
            n = if si.ns.dot(ray.dir) > 0.0 { -si.ns } else { si.ns };
            if through.is_black() {
                break;
            }
        }
        if !through.is_black() && depth < self.max_depth && c.opts.refraction {
            // Snell's law with the ratio decided by the geometric side the ray arrives from
            let eta = if si.front_face { 1.0 / m.ior } else { m.ior };
            let w = through;
            let (dir, kind) = match refract(ray.dir, n, eta) {
                Some(t) => (t, RayKind::Refracted),
                None => (reflect(ray.dir, n), RayKind::TotalInternalReflection),
            };
            let td = follow(diff, dp, |d, dp| match kind {
                RayKind::Refracted => d.refracted(&si, dp, -ray.dir, n, eta, dir),
                _ => d.reflected(&si, dp, -ray.dir, n, dir),
            });
            if let Some(s) = kept(share, c.scene.bailout(), w) {
                let ray = spawn_ray(si.p, si.ng, dir);
                total += self.trace::<R>(c, ray, td, depth + 1, kind, w, s) * w;
            }
        }
        let travelled = passed + hit.t * ray.dir.length();
        if let (false, Some(f)) = (si.front_face, &m.fade) {
            // the ray travelled inside the solid from its last crossing to this one
            total = total * f.transmittance(travelled);
        }
        if let Some(f) = c.scene.fog() {
            total = f.apply(total, travelled);
        }
        if let Some(t) = recorder::<R>(c) {
            t.close(total);
        }
        total
    }

    /// Shades one layer of a surface at `si` (its shading normal already leaned by the layer's
    /// bump): its ambient, direct light and mirror reflection added to `total`, weighted as
    /// [`Layering`] says. Returns what the layer lets through to the ones below, `T k_t lerp(1, C,
    /// filter)`.
    #[allow(clippy::too_many_arguments)]
    fn shade<const R: bool>(
        &self,
        c: &mut Ctx,
        ray: &Ray,
        diff: Option<RayDifferential>,
        dp: Option<crate::geometry::PointDifferentials>,
        si: &SurfaceInteraction,
        depth: u32,
        share: f32,
        layer: Layered,
        total: &mut Rgb,
    ) -> Rgb {
        let Layered { material: m, through, blended } = layer;
        let n = if si.ns.dot(ray.dir) > 0.0 { -si.ns } else { si.ns };
        let color = m.color.eval_filtered(si.p, si.uv, si.footprint, &c.scene.filtering())
            * si.vertex_color;
        let (kt, filter) = m.see_through_at(si.p);
        // the share of the layer that is there: scales ambient and diffuse where the
        // transparency varies over the surface (elsewhere the scene already has)
        let opaque = if m.see_through.is_some() { 1.0 - kt } else { 1.0 };
        let weight = match blended {
            Layering::Blended => through * opaque,
            Layering::Stacked => through,
        };
        let local = if c.opts.flat {
            color * through * opaque
        } else if c.opts.local {
            c.scene.ambient() * color * (m.ambient * opaque) * through
        } else {
            Rgb::BLACK
        };
        *total += local;
        if let Some(t) = recorder::<R>(c) {
            t.add_local(local);
        }
        if c.opts.local && !c.opts.flat {
            let lit = Lit { color, diffuse: opaque, weight: through, highlight: weight };
            self.direct::<R>(c, si, n, -ray.dir, depth, m, lit, total);
        }
        // the mirror ray's weight, known before what the layer lets through, which
        // `conserve_energy` reduces by it
        let refl = if m.reflects() {
            let cos_i = (-ray.dir.dot(n)).clamp(0.0, 1.0);
            let eta = if si.front_face { m.ior } else { 1.0 / m.ior };
            m.reflection_weight(color, cos_i, eta)
        } else {
            Rgb::BLACK
        };
        if m.reflects() && depth < self.max_depth && c.opts.reflection {
            let r = reflect(ray.dir, n);
            let w = match blended {
                Layering::Blended => refl * weight,
                Layering::Stacked => refl,
            };
            let rd = follow(diff, dp, |d, dp| d.reflected(si, dp, -ray.dir, n, r));
            let reflected = spawn_ray(si.p, si.ng, r);
            if let Some(s) = kept(share, c.scene.bailout(), w) {
                let kind = RayKind::Reflected;
                let l = self.trace::<R>(c, reflected, rd, depth + 1, kind, w, s);
                let e = m.reflection_exponent;
                let l = if e == 1.0 {
                    l
                } else {
                    // POV-Ray's reflection `exponent`: its pictures raise the reflected light
                    // to 1 / exponent, per channel
                    let p = |x: f32| crate::math::powf(x.max(0.0), 1.0 / e);
                    Rgb::new(p(l.r), p(l.g), p(l.b))
                };
                *total += l * w;
            }
        }
        if kt <= 0.0 {
            return Rgb::BLACK;
        }
        let pass = if filter > 0.0 {
            (Rgb::splat(1.0 - filter) + color * filter) * kt
        } else {
            Rgb::splat(kt)
        };
        let pass = if m.conserve_energy {
            // what passes keeps what the surface does not reflect (POV-Ray 3.7's pictures:
            // the diffuse light keeps all of it)
            let keep = |r: f32| (1.0 - r).max(0.0);
            pass * Rgb::new(keep(refl.r), keep(refl.g), keep(refl.b))
        } else {
            pass
        };
        through * pass
    }

    /// Adds `S L (k_d C N.L + k_s (R.V)^n)` of every light sample to `total`, one by one (the
    /// order the ray tree's parts add up in), the diffuse term weighted by `lit.diffuse` and
    /// `lit.weight`, the highlight by `lit.highlight`.
    fn direct<const R: bool>(
        &self,
        c: &mut Ctx,
        si: &SurfaceInteraction,
        n: Vec3,
        v: Vec3,
        depth: u32,
        m: &WhittedMaterial,
        lit: Lit,
        total: &mut Rgb,
    ) {
        let Lit { color, diffuse, weight, highlight } = lit;
        let tint = m.reflection_tint(color);
        let plain_tint = m.highlight_metallic.is_none() && !m.metallic_fresnel;
        // the light a sample brings before its shadow: `L_l (k_d C N.L + k_s (R.V)^n)`
        let unshadowed = |ls: &LightSample| {
            let ndl = n.dot(ls.wi);
            if ndl <= 0.0 {
                return Rgb::BLACK;
            }
            let lambert =
                if m.brilliance == 1.0 { ndl } else { crate::math::powf(ndl, m.brilliance) };
            let mut local = color * (m.diffuse * diffuse * lambert) * weight;
            if m.specular > 0.0 {
                // Phong's cosine of R and V, or Blinn's of N and the half vector
                let cos = if m.blinn {
                    n.dot((ls.wi + v).normalize_or_zero())
                } else {
                    (2.0 * ndl * n - ls.wi).dot(v)
                };
                if cos > 0.0 {
                    let tint = if plain_tint { tint } else { m.highlight_tint(color, ndl) };
                    let spec = m.specular * crate::math::powf(cos, m.shininess);
                    local += tint * spec * highlight;
                }
            }
            ls.li * local
        };
        let one = c.opts.one_sample_per_light;
        for (li, light) in c.scene.lights().iter().enumerate() {
            let shadowless = c.scene.is_shadowless(li);
            if let (Some(adaptive), false) = (light.adaptive(), one) {
                // POV-Ray's adaptive area light: shaded once from its centre, its shadow the
                // weighted mean over the lattice points the blocks look at
                let Some(whole) = light.sample_whole(si.p, c.rng) else { continue };
                let lit = unshadowed(&whole);
                if lit.is_black() {
                    continue;
                }
                // the tests themselves are kept only for the ray tree being recorded
                let (nu, nv) = adaptive.n;
                let mut tests = if R { vec![None; (nu * nv) as usize] } else { Vec::new() };
                let shadow = |k: u32| {
                    let Some(ls) = light.sample(si.p, k, c.rng) else { return Rgb::BLACK };
                    let (s, tinted, ray, first) = self.shadow::<R>(c, si, &ls, shadowless);
                    if R {
                        tests[k as usize] = Some((ls, s, ray, first));
                    }
                    tinted.unwrap_or(Rgb::splat(s))
                };
                let mut weighed = Vec::new();
                let through = adaptive.run(whole.li, shadow, |k, w, _| {
                    if R {
                        weighed.push((k, w));
                    }
                });
                *total += lit * through;
                for (k, w) in weighed {
                    let Some((ls, s, ray, first)) = tests[k as usize] else { continue };
                    let test = (li as u32, k, ls.point, s);
                    record_shadow::<R>(c, depth, ray, first, lit * w, test);
                }
                continue;
            }
            for k in 0..if one { 1 } else { light.sample_count() } {
                let ls = if one {
                    light.sample_whole(si.p, c.rng)
                } else {
                    light.sample(si.p, k, c.rng)
                };
                let Some(ls) = ls else { continue };
                let unshadowed = unshadowed(&ls);
                if unshadowed.is_black() {
                    continue;
                }
                let (s, tinted, ray, first) = self.shadow::<R>(c, si, &ls, shadowless);
                *total += match tinted {
                    Some(t) => unshadowed * t,
                    None => unshadowed * s,
                };
                record_shadow::<R>(c, depth, ray, first, unshadowed, (li as u32, k, ls.point, s));
            }
        }
    }

    /// The shadow term S towards a light sample: 1 when nothing is in between, multiplied by the
    /// k_t of every surface crossed (`Scene::transmittance`). Returns S, S per channel where
    /// the scene has tinted shadows ([`tinted_transmittance`]; S is then its largest channel),
    /// the shadow ray, and, when a ray tree is being recorded, the first surface the ray meets.
    #[inline(always)]
    fn shadow<const R: bool>(
        &self,
        c: &mut Ctx,
        si: &SurfaceInteraction,
        ls: &LightSample,
        shadowless: bool,
    ) -> (f32, Option<Rgb>, Ray, Option<RayHit>) {
        let (ray, t_max) = match ls.point {
            Some(q) => spawn_ray_to(si.p, si.ng, q),
            None => (spawn_ray(si.p, si.ng, ls.wi), f32::INFINITY),
        };
        if !c.opts.shadows || shadowless {
            return (1.0, None, ray, None);
        }
        c.stats.rays += 1;
        let scene = c.scene;
        let (s, tinted) = if scene.tinted_shadows() {
            let t = tinted_transmittance(scene, &ray, t_max);
            (t.max_channel(), Some(t))
        } else {
            (scene.transmittance(&ray, t_max), None)
        };
        let first = if R && c.tree.is_some() {
            scene.intersect(&ray, t_max).map(|h| {
                let hsi = scene.interaction(&ray, &h, false);
                RayHit {
                    object: scene.primitive(h.prim).object,
                    t: h.t,
                    point: hsi.p,
                    normal: if hsi.ng.dot(ray.dir) > 0.0 { -hsi.ng } else { hsi.ng },
                    inside: !hsi.front_face,
                }
            })
        } else {
            None
        };
        (s, tinted, ray, first)
    }
}

/// One layer of a surface as it is shaded: the layer, the light the layers above let through,
/// and how layers are weighted.
#[derive(Clone, Copy)]
struct Layered<'a> {
    material: &'a WhittedMaterial,
    through: Rgb,
    blended: Layering,
}

/// The colour a layer is lit with and the weights of its terms (see [`Whitted::direct`]).
#[derive(Clone, Copy)]
struct Lit {
    color: Rgb,
    /// Scales k_d: the share of the layer that is there.
    diffuse: f32,
    /// Weights the diffuse term: what the layers above let through.
    weight: Rgb,
    /// Weights the highlight.
    highlight: Rgb,
}

/// The ray's nearest hit on a surface that rays of its kind see, with its material, the ray
/// that found it and the distance it went before that ray's origin: surfaces hidden from
/// mirror rays (`no_reflection`) or camera rays (`no_image`) are passed, the ray going on along
/// the same line from just behind each.
fn visible_hit(
    scene: &Scene,
    mut ray: Ray,
    kind: RayKind,
) -> (Option<(Hit, &WhittedMaterial)>, Ray, f32) {
    let mut passed = 0.0;
    while let Some(hit) = scene.intersect(&ray, f32::INFINITY) {
        let m = scene.whitted_material_at(&hit);
        let hidden = match kind {
            RayKind::Primary => m.no_image,
            RayKind::Reflected => m.no_reflection,
            _ => false,
        };
        if !hidden {
            return (Some((hit, m)), ray, passed);
        }
        let si = scene.interaction(&ray, &hit, false);
        let next = spawn_ray(si.p, si.ng, ray.dir);
        passed += (next.origin - ray.origin).length();
        ray = next;
    }
    (None, ray, passed)
}

/// A ray's share of the pixel when it is sent on with weight `w`, against the scene's cut-off
/// `bailout` (0 unless set: none is cut).
#[inline]
fn kept(share: f32, bailout: f32, w: Rgb) -> Option<f32> {
    let s = share * w.r.max(w.g).max(w.b);
    (s >= bailout).then_some(s)
}

/// The differentials of a primary ray: the camera's, when the scene filters textures (and
/// none otherwise, which leaves scenes without images exactly as they were).
#[inline]
fn primary_differential(scene: &Scene, ray: &Ray) -> Option<RayDifferential> {
    if scene.filters_textures() {
        scene.camera().differential(ray)
    } else {
        None
    }
}

/// The differentials of a secondary ray, from its parent's and the point's: `None` when either
/// is unknown or the result is not finite (then lookups further on take the finest level).
#[inline]
fn follow(
    diff: Option<RayDifferential>,
    dp: Option<crate::geometry::PointDifferentials>,
    f: impl FnOnce(&RayDifferential, &crate::geometry::PointDifferentials) -> RayDifferential,
) -> Option<RayDifferential> {
    let (d, dp) = (diff?, dp?);
    Some(f(&d, &dp)).filter(RayDifferential::is_finite)
}

/// The recorder, when this trace records one.
#[inline(always)]
fn recorder<'a, const R: bool>(c: &'a mut Ctx) -> Option<&'a mut Recorder> {
    if R {
        c.tree.as_deref_mut()
    } else {
        None
    }
}

/// Records a shadow test in the ray tree being recorded, if any: `color` the light it lets
/// through unshadowed, `test` the light's index, the sample's, its point and the
/// transmittance found.
fn record_shadow<const R: bool>(
    c: &mut Ctx,
    depth: u32,
    ray: Ray,
    first: Option<RayHit>,
    color: Rgb,
    (light, sample, light_point, transmittance): (u32, u32, Option<Vec3>, f32),
) {
    if let Some(t) = recorder::<R>(c) {
        let mut node = empty_node(RayKind::Shadow, depth, ray, Rgb::splat(transmittance));
        node.color = color;
        node.hit = first;
        let first_occluder = first.map(|h| h.object);
        node.shadow =
            Some(ShadowTest { light, sample, light_point, transmittance, first_occluder });
        t.attach(node);
    }
}

fn empty_node(kind: RayKind, depth: u32, ray: Ray, weight: Rgb) -> RayNode {
    RayNode {
        kind,
        depth,
        origin: ray.origin,
        dir: ray.dir,
        hit: None,
        weight,
        color: Rgb::BLACK,
        local: Rgb::BLACK,
        shadow: None,
        children: Vec::new(),
    }
}

/// `d` mirrored about the unit normal `n`.
#[inline]
pub fn reflect(d: Vec3, n: Vec3) -> Vec3 {
    d - 2.0 * d.dot(n) * n
}

/// The refracted direction of unit `d` at unit normal `n` (facing against `d`) with the ratio of
/// indices `eta = n_from / n_to`, by Snell's law; `None` on total internal reflection.
#[inline]
pub fn refract(d: Vec3, n: Vec3, eta: f32) -> Option<Vec3> {
    let cos_i = -d.dot(n);
    let k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
    if k < 0.0 {
        return None;
    }
    Some((eta * d + (eta * cos_i - k.sqrt()) * n).normalize())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refraction_obeys_snell_and_total_internal_reflection_happens_past_critical_angle() {
        let n = Vec3::Y;
        let theta = 30f32.to_radians();
        let d = Vec3::new(theta.sin(), -theta.cos(), 0.0);
        let t = refract(d, n, 1.0 / 1.5).unwrap();
        // sin(theta_t) = sin(theta_i) / 1.5
        assert!((t.x - theta.sin() / 1.5).abs() < 1e-6);
        // from inside glass at 60 degrees (critical angle 41.8) the light reflects totally
        let theta = 60f32.to_radians();
        let d = Vec3::new(theta.sin(), -theta.cos(), 0.0);
        assert!(refract(d, n, 1.5).is_none());
    }

    #[test]
    fn reflection_mirrors_about_the_normal() {
        let r = reflect(Vec3::new(1.0, -1.0, 0.0), Vec3::Y);
        assert_eq!(r, Vec3::new(1.0, 1.0, 0.0));
    }
}

//! The built scene: primitives under a BVH, unbounded planes beside it, materials, lights,
//! camera and environment. Ready to render; it holds no file names or paths.

use crate::accel::Bvh;
use crate::camera::Camera;
use crate::geometry::{Hit, Ray, SurfaceInteraction};
use crate::light::environment::Environment;
use crate::light::{Emitters, EmittingSurface, Light, LightHit};
use crate::material::{Material, WhittedMaterial};
use crate::math::{Bounds3, Rgb};
use crate::primitive::Primitive;
use crate::shape::{Mesh, RayQuery, Shape};
use crate::texture::{FilterMode, Filtering, PyramidRequests, Pyramids};

/// What a scene file's object was, for summaries, messages and picking.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ObjectInfo {
    /// The object's `name`, if it has one.
    pub name: Option<String>,
    /// Its `type` in the format (`sphere`, `mesh`, ...).
    pub kind: &'static str,
    /// Number of triangles it contributes (meshes and triangles).
    pub triangles: usize,
}

impl ObjectInfo {
    /// The name, or `type #index` when the object has none.
    pub fn label(&self, index: usize) -> String {
        match &self.name {
            Some(n) => n.clone(),
            None => format!("{} #{index}", self.kind),
        }
    }
}

/// Everything a scene is made of, before acceleration.
#[derive(Clone, Debug)]
pub struct SceneParts {
    /// All primitives, bounded and unbounded, in any order.
    pub primitives: Vec<Primitive>,
    /// Shading data of meshes, indexed by [`crate::shape::Triangle::mesh`].
    pub meshes: Vec<Mesh>,
    /// Materials, indexed by [`Primitive::material`].
    pub materials: Vec<Material>,
    /// Light sources.
    pub lights: Vec<Light>,
    /// The camera.
    pub camera: Camera,
    /// Colour of rays that hit nothing.
    pub background: Rgb,
    /// Global ambient light A.
    pub ambient: Rgb,
    /// The file's objects, indexed by [`Primitive::object`].
    pub objects: Vec<ObjectInfo>,
}

/// A scene ready to render.
#[derive(Clone, Debug)]
pub struct Scene {
    /// Bounded primitives in BVH order, followed by the unbounded ones.
    prims: Vec<Primitive>,
    bounded: usize,
    bvh: Bvh,
    meshes: Vec<Mesh>,
    materials: Vec<Material>,
    /// `materials` as the Whitted integrator reads them (see [`Material::to_whitted`]).
    whitted: Vec<WhittedMaterial>,
    lights: Vec<Light>,
    camera: Camera,
    background: Rgb,
    ambient: Rgb,
    objects: Vec<ObjectInfo>,
    /// Light from all around, for the path tracer.
    environment: Option<Environment>,
    /// Camera rays that escape see the environment (else the background).
    environment_visible: bool,
    /// What gives off light, chosen by power (the path tracer's light sampling).
    emitters: Emitters,
    /// Some material may let light through where its alpha is below 1.
    any_partial: bool,
    /// Some transparent "whitted" material has `filter_shadows`.
    tinted_shadows: bool,
    any_transparent: bool,
    /// Whether any primitive is a triangle.
    triangles: bool,
    /// The MIP pyramids of the materials' images (both readings of them).
    pyramids: Pyramids,
    /// How image textures are filtered.
    texture_filter: FilterMode,
    /// Camera rays that escape give alpha 0 (`render.background = "transparent"`).
    transparent_background: bool,
    /// Per material: a shadow catcher (`shadow_catcher = true`); empty when none is.
    catchers: Vec<bool>,
    /// Fog filling the scene (the Whitted integrator's).
    fog: Option<crate::integrator::Fog>,
    /// The Whitted integrator's cut-off of rays whose share of the pixel is below it (POV-Ray's
    /// `adc_bailout`); 0: none.
    bailout: f32,
    /// Per light: it casts no shadows (POV-Ray's `shadowless`); empty when every light does.
    shadowless: Vec<bool>,
    /// The gamma of the space the scene's colours are in (POV-Ray's `assumed_gamma`); 1:
    /// linear.
    assumed_gamma: f32,
}

impl Scene {
    /// Builds the BVH over the bounded primitives and keeps planes in a short list beside it.
    pub fn new(parts: SceneParts) -> Scene {
        Scene::new_with(parts, false)
    }

    /// As [`Scene::new`] with the BVH built the quick way ([`Bvh::build_quick_with`]): the same
    /// hits, found somewhat slower, for a scene rendered once at low resolution.
    pub fn new_quick(parts: SceneParts) -> Scene {
        Scene::new_with(parts, true)
    }

    fn new_with(parts: SceneParts, quick: bool) -> Scene {
        // planes are few: take them out of the list, and put the rest in the BVH's order
        let mut prims = parts.primitives;
        let unbounded: Vec<Primitive> =
            prims.iter().filter(|p| p.shape.bounds().is_none()).cloned().collect();
        prims.retain(|p| p.shape.bounds().is_some());
        let bounds = |i: usize| prims[i].shape.bounds().unwrap_or_default();
        let (bvh, order) = if quick {
            Bvh::build_quick_with(prims.len(), bounds)
        } else {
            Bvh::build_with(prims.len(), bounds)
        };
        // gathered in parallel: a permutation in place follows its cycles one cache miss at a time
        prims = crate::par::map(&order, |&i| prims[i as usize].clone());
        let bounded = prims.len();
        prims.extend(unbounded);
        let whitted: Vec<WhittedMaterial> =
            parts.materials.iter().map(Material::to_whitted).collect();
        let any_transparent = whitted.iter().any(|m| m.transparency > 0.0);
        // a see-through map's transparency varies over the surface: the walk reads it there
        let tinted_shadows = whitted
            .iter()
            .any(|m| m.filter_shadows && (m.transparency > 0.0 || m.see_through.is_some()));
        let triangles = prims.iter().any(|p| matches!(p.shape, Shape::Triangle(_)));
        let any_partial = parts.materials.iter().any(
            |m| matches!(m, Material::Pbr(p) if p.alpha_mode != crate::material::AlphaMode::Opaque),
        );
        let mut requests = PyramidRequests::default();
        parts.materials.iter().for_each(|m| m.request_pyramids(&mut requests));
        whitted.iter().for_each(|m| m.color.request_pyramids(&mut requests));
        let pyramids = Pyramids::build(requests);
        let surfaces = emitting_surfaces(&prims, &parts.materials);
        let emitters = Emitters::new(&parts.lights, &surfaces, prims.len(), None, bvh.bounds());
        Scene {
            prims,
            bounded,
            bvh,
            meshes: parts.meshes,
            materials: parts.materials,
            whitted,
            lights: parts.lights,
            camera: parts.camera,
            background: parts.background,
            ambient: parts.ambient,
            objects: parts.objects,
            environment: None,
            environment_visible: true,
            emitters,
            any_partial,
            tinted_shadows,
            any_transparent,
            triangles,
            pyramids,
            texture_filter: FilterMode::default(),
            transparent_background: false,
            fog: None,
            shadowless: Vec::new(),
            bailout: 0.0,
            assumed_gamma: 1.0,
            catchers: Vec::new(),
        }
    }

    /// How image textures are filtered ([`FilterMode::Ewa`] unless set).
    pub fn texture_filter(&self) -> FilterMode {
        self.texture_filter
    }

    /// Sets how image textures are filtered: [`FilterMode::Bilinear`] looks every image up at
    /// its finest level, as before filtering.
    pub fn set_texture_filter(&mut self, mode: FilterMode) {
        self.texture_filter = mode;
    }

    /// True when image lookups are filtered: some material has an image and filtering is on.
    /// Integrators follow ray differentials only then, so that scenes without images render
    /// exactly as they did without filtering, and as fast.
    #[inline]
    pub fn filters_textures(&self) -> bool {
        self.texture_filter != FilterMode::Bilinear && !self.pyramids.is_empty()
    }

    /// What material lookups filter with (the emission texture included).
    #[inline]
    pub fn filtering(&self) -> Filtering<'_> {
        Filtering { pyramids: &self.pyramids, mode: self.texture_filter, emission: true }
    }

    /// `ray` prepared for the shapes of this scene (the triangle test's set-up only when there
    /// are triangles).
    #[inline]
    fn query(&self, ray: &Ray) -> RayQuery {
        if self.triangles {
            RayQuery::new(*ray)
        } else {
            RayQuery::for_quadrics(*ray)
        }
    }

    /// The closest hit in `(0, t_max)`.
    #[inline]
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        let q = self.query(ray);
        let mut best = self
            .bvh
            .closest(ray.origin, q.inv_dir, t_max, |i, t_max| {
                self.prims[i as usize].shape.intersect(&q, t_max).map(|(t, uv)| (t, (i, uv)))
            })
            .map(|(t, (prim, uv))| Hit { t, prim, uv });
        let mut t_max = best.map_or(t_max, |h| h.t);
        for (i, p) in self.prims[self.bounded..].iter().enumerate() {
            if let Some((t, uv)) = p.shape.intersect(&q, t_max) {
                t_max = t;
                best = Some(Hit { t, prim: (self.bounded + i) as u32, uv });
            }
        }
        best
    }

    /// True when anything lies on the ray in `(0, t_max)`.
    #[inline]
    pub fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        let q = self.query(ray);
        self.prims[self.bounded..].iter().any(|p| p.shape.intersect(&q, t_max).is_some())
            || self.bvh.any(ray.origin, q.inv_dir, t_max, |i, t_max| {
                self.prims[i as usize].shape.intersect(&q, t_max).is_some()
            })
    }

    /// The format's shadow term along the segment `(0, t_max)` of the ray: the product of the
    /// k_t of every surface crossed (0 as soon as an opaque one is met).
    #[inline]
    pub fn transmittance(&self, ray: &Ray, t_max: f32) -> f32 {
        let q = self.query(ray);
        let mut s = 1.0f32;
        let mut cross = |p: &Primitive, t_max: f32| {
            if let Shape::Csg(c) = &p.shape {
                // each crossing of a CSG is a leaf's surface, with that leaf's k_t
                c.for_each_crossing(&q.ray, t_max, |m| {
                    s *= self.shadow_kt(m);
                    s == 0.0
                });
                return s == 0.0;
            }
            let n = p.shape.crossings(&q, t_max);
            if n > 0 {
                let kt = self.shadow_kt(p.material);
                s *= if n == 1 { kt } else { kt.powi(n as i32) };
            }
            s == 0.0
        };
        for p in &self.prims[self.bounded..] {
            if cross(p, t_max) {
                return 0.0;
            }
        }
        if self
            .bvh
            .any(ray.origin, q.inv_dir, t_max, |i, t_max| cross(&self.prims[i as usize], t_max))
        {
            return 0.0;
        }
        s
    }

    /// Whether `p` lies inside one of the scene's solids (POV-Ray's `inside`); a surface without
    /// an inside (a triangle, a disc) contains nothing.
    pub fn contains(&self, p: glam::Vec3) -> bool {
        self.prims.iter().any(|prim| match &prim.shape {
            Shape::Csg(c) => c.contains(p),
            shape => shape.contains(p) == Some(true),
        })
    }

    /// The factor of a shadow ray crossing a surface of material `m`: its k_t, or 1 when it
    /// casts no shadow.
    #[inline]
    fn shadow_kt(&self, m: u32) -> f32 {
        let w = &self.whitted[m as usize];
        if w.no_shadow {
            1.0
        } else {
            w.transparency
        }
    }

    /// The fraction of light that passes along the segment `(0, t_max)` of the ray: 0 when an
    /// opaque surface lies on it, and where surfaces are only partly there (alpha), the product
    /// of what each lets through. The path tracer's shadow rays.
    pub fn visibility(&self, ray: &Ray, t_max: f32) -> f32 {
        if !self.any_partial {
            return if self.occluded(ray, t_max) { 0.0 } else { 1.0 };
        }
        let mut ray = *ray;
        let mut t_max = t_max;
        let mut v = 1.0f32;
        for _ in 0..64 {
            let Some(hit) = self.intersect(&ray, t_max) else { return v };
            let m = self.material_at(&hit);
            let si = self.interaction(&ray, &hit, m.needs_uv());
            let c = m.at(&si).coverage;
            v *= 1.0 - c;
            if v <= 0.0 {
                return 0.0;
            }
            let origin = crate::geometry::offset_point(si.p, si.ng, ray.dir);
            t_max -= (origin - ray.origin).length() / ray.dir.length();
            if t_max <= 0.0 {
                return v;
            }
            ray = Ray::new(origin, ray.dir);
        }
        0.0
    }

    /// The nearest area light that `ray` meets in `(0, t_max)`, with its index: area lights
    /// are seen by the path tracer's rays (not by Whitted's).
    #[inline]
    pub fn light_hit(&self, ray: &Ray, t_max: f32) -> Option<(u32, LightHit)> {
        let mut best: Option<(u32, LightHit)> = None;
        for (i, l) in self.lights.iter().enumerate() {
            let t = best.map_or(t_max, |(_, h)| h.t);
            if let Some(h) = l.hit(ray, t) {
                best = Some((i as u32, h));
            }
        }
        best
    }

    /// The environment, if the scene has one.
    pub fn environment(&self) -> Option<&Environment> {
        self.environment.as_ref()
    }

    /// True when camera rays that escape see the environment.
    pub fn environment_visible(&self) -> bool {
        self.environment_visible
    }

    /// Sets the light from all around (or none), and whether camera rays see it.
    pub fn set_environment(&mut self, environment: Option<Environment>, visible: bool) {
        let surfaces = emitting_surfaces(&self.prims, &self.materials);
        let lum = environment.as_ref().map(Environment::mean_luminance);
        self.emitters =
            Emitters::new(&self.lights, &surfaces, self.prims.len(), lum, self.bounds());
        self.environment = environment;
        self.environment_visible = visible;
    }

    /// The fog filling the scene, if any.
    #[inline]
    pub fn fog(&self) -> Option<&crate::integrator::Fog> {
        self.fog.as_ref()
    }

    /// The gamma of the space the scene's colours are in (see [`Scene::set_assumed_gamma`]).
    #[inline]
    pub fn assumed_gamma(&self) -> f32 {
        self.assumed_gamma
    }

    /// Says the scene's colours are in a space of gamma `g` (POV-Ray's `assumed_gamma`): the
    /// Whitted integrator computes in that space and its result `v` is taken to linear as
    /// `v^g` (clamped at 0) before the picture is encoded, so that 0.5 lit at full strength is
    /// written as 0.5 of the 8-bit range when `g` is 2.2, as POV-Ray writes it.
    pub fn set_assumed_gamma(&mut self, g: f32) {
        self.assumed_gamma = g;
    }

    /// `c`, computed in the scene's colour space, in linear terms (see
    /// [`Scene::set_assumed_gamma`]).
    #[inline]
    pub fn to_linear(&self, c: Rgb) -> Rgb {
        if self.assumed_gamma == 1.0 {
            return c;
        }
        let g = self.assumed_gamma;
        Rgb::new(c.r.max(0.0).powf(g), c.g.max(0.0).powf(g), c.b.max(0.0).powf(g))
    }

    /// Sets the fog (the Whitted integrator's; the path tracer ignores it).
    pub fn set_fog(&mut self, fog: Option<crate::integrator::Fog>) {
        self.fog = fog;
    }

    /// Sets the cut-off of the Whitted ray tree (POV-Ray's `adc_bailout`): a reflected or
    /// refracted ray whose share of the pixel (the product of the weights `k_r` and `k_t` of
    /// the surfaces on its way, its largest channel) is below `bailout` is not traced. 0 (the
    /// default) traces every ray to the depth limit.
    pub fn set_bailout(&mut self, bailout: f32) {
        self.bailout = bailout.max(0.0);
    }

    /// The Whitted cut-off (see [`Scene::set_bailout`]).
    #[inline]
    pub fn bailout(&self) -> f32 {
        self.bailout
    }

    /// Marks the lights that cast no shadows (POV-Ray's `shadowless`), one flag per light in
    /// the order of [`Scene::lights`]: the Whitted integrator lights with them as if nothing
    /// stood in their way. The path tracer ignores it.
    pub fn set_shadowless(&mut self, shadowless: Vec<bool>) {
        self.shadowless = shadowless;
    }

    /// Whether light `i` casts no shadows (see [`Scene::set_shadowless`]).
    #[inline]
    pub fn is_shadowless(&self, i: usize) -> bool {
        self.shadowless.get(i).copied().unwrap_or(false)
    }

    /// True when camera rays that escape give alpha 0 (`render.background = "transparent"`).
    #[inline]
    pub fn transparent_background(&self) -> bool {
        self.transparent_background
    }

    /// Sets whether camera rays that escape give alpha 0 and no colour.
    pub fn set_transparent_background(&mut self, transparent: bool) {
        self.transparent_background = transparent;
    }

    /// Marks the materials of the given indices (into [`Scene::materials`]) as shadow
    /// catchers: seen by the path tracer's camera rays as what lies behind them darkened by the
    /// shadows the other objects cast (see `integrator::CatcherSample`), and as their material
    /// by every other ray. Indices past the materials are ignored.
    pub fn set_shadow_catchers(&mut self, materials: &[u32]) {
        let mut c = vec![false; self.materials.len()];
        for &m in materials {
            if let Some(slot) = c.get_mut(m as usize) {
                *slot = true;
            }
        }
        self.catchers = if c.iter().any(|&b| b) { c } else { Vec::new() };
    }

    /// True when some material is a shadow catcher.
    #[inline]
    pub fn has_shadow_catcher(&self) -> bool {
        !self.catchers.is_empty()
    }

    /// True when the primitive's material is a shadow catcher.
    #[inline]
    pub fn is_shadow_catcher(&self, prim: u32) -> bool {
        !self.catchers.is_empty()
            && self.catchers.get(self.prims[prim as usize].material as usize).copied() == Some(true)
    }

    /// What gives off light, as the path tracer samples it.
    pub fn emitters(&self) -> &Emitters {
        &self.emitters
    }

    /// The surface interaction at a hit of `ray`; texture coordinates only when `want_uv`.
    pub fn interaction(&self, ray: &Ray, hit: &Hit, want_uv: bool) -> SurfaceInteraction {
        self.prims[hit.prim as usize].shape.interaction(ray, hit.t, hit.uv, &self.meshes, want_uv)
    }

    /// The primitive at an index reported by a hit.
    pub fn primitive(&self, index: u32) -> &Primitive {
        &self.prims[index as usize]
    }

    /// The material of a primitive (of a CSG: its default material; for a hit, see
    /// [`Scene::material_at`]).
    pub fn material_of(&self, prim: u32) -> &Material {
        &self.materials[self.prims[prim as usize].material as usize]
    }

    /// The material at a hit: the primitive's, or for constructive solid geometry the one of
    /// the leaf hit.
    #[inline]
    pub fn material_at(&self, hit: &Hit) -> &Material {
        &self.materials[self.material_index(hit)]
    }

    /// The material at a hit as the Whitted integrator reads it (see [`Scene::material_at`]).
    #[inline]
    pub fn whitted_material_at(&self, hit: &Hit) -> &WhittedMaterial {
        &self.whitted[self.material_index(hit)]
    }

    #[inline]
    fn material_index(&self, hit: &Hit) -> usize {
        let p = &self.prims[hit.prim as usize];
        let m = match &p.shape {
            Shape::Csg(c) => c.leaf_material(hit.uv).unwrap_or(p.material),
            _ => p.material,
        };
        m as usize
    }

    /// The material of a primitive as the Whitted integrator reads it.
    #[inline]
    pub fn whitted_material_of(&self, prim: u32) -> &WhittedMaterial {
        &self.whitted[self.prims[prim as usize].material as usize]
    }

    /// All materials.
    pub fn materials(&self) -> &[Material] {
        &self.materials
    }

    /// The light sources.
    pub fn lights(&self) -> &[Light] {
        &self.lights
    }

    /// The camera.
    pub fn camera(&self) -> &Camera {
        &self.camera
    }

    /// Replaces the camera (for another resolution or view) without rebuilding the BVH.
    pub fn set_camera(&mut self, camera: Camera) {
        self.camera = camera;
    }

    /// Colour of rays that hit nothing.
    pub fn background(&self) -> Rgb {
        self.background
    }

    /// Global ambient light.
    pub fn ambient(&self) -> Rgb {
        self.ambient
    }

    /// The file's objects.
    pub fn objects(&self) -> &[ObjectInfo] {
        &self.objects
    }

    /// True when some material has `transparency > 0`, so shadow rays must look past surfaces.
    pub fn any_transparent(&self) -> bool {
        self.any_transparent
    }

    /// True when some transparent material tints the shadows it casts (`filter_shadows`): the
    /// Whitted integrator's shadow rays then follow every surface they cross.
    pub fn tinted_shadows(&self) -> bool {
        self.tinted_shadows
    }

    /// Number of primitives (triangles count one each).
    pub fn primitive_count(&self) -> usize {
        self.prims.len()
    }

    /// Number of primitives kept outside the BVH (planes).
    pub fn unbounded_count(&self) -> usize {
        self.prims.len() - self.bounded
    }

    /// Bounds of all bounded geometry (planes excluded).
    pub fn bounds(&self) -> Bounds3 {
        self.bvh.bounds()
    }
}

/// The primitives whose material emits and whose shape can be sampled by area.
fn emitting_surfaces(prims: &[Primitive], materials: &[Material]) -> Vec<EmittingSurface> {
    let emissive: Vec<bool> = materials.iter().map(Material::is_emissive).collect();
    if !emissive.iter().any(|&e| e) {
        return Vec::new();
    }
    let mut out = Vec::new();
    for (i, p) in prims.iter().enumerate() {
        if !emissive.get(p.material as usize).copied().unwrap_or(false) {
            continue;
        }
        let Some(area) = p.shape.area().filter(|a| *a > 0.0) else { continue };
        let (radiance, two_sided) = match &materials[p.material as usize] {
            Material::Whitted(m) => (m.emission, false),
            Material::Pbr(m) => {
                let mean = m.emission_texture.as_ref().map_or(Rgb::WHITE, |t| {
                    let [r, g, b, _] = t.data.raw_mean;
                    let lin = |c: f32| Rgb::srgb_to_linear(c);
                    Rgb::new(lin(r), lin(g), lin(b))
                });
                (m.emission * mean, m.double_sided)
            }
        };
        out.push(EmittingSurface { prim: i as u32, area, radiance, two_sided });
    }
    out
}

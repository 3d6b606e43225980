//! The built scene: primitives under a BVH, unbounded planes beside it, materials, lights,
//! camera and environment. Ready to render; it holds no file names or paths.

use crate::accel::Bvh;
use crate::camera::Camera;
use crate::geometry::{Hit, Ray, SurfaceInteraction};
use crate::light::Light;
use crate::material::Material;
use crate::math::{Bounds3, Rgb};
use crate::primitive::Primitive;
use crate::shape::{Mesh, RayQuery, Shape};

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
    lights: Vec<Light>,
    camera: Camera,
    background: Rgb,
    ambient: Rgb,
    objects: Vec<ObjectInfo>,
    any_transparent: bool,
    /// Whether any primitive is a triangle.
    triangles: bool,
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
        let any_transparent = parts.materials.iter().any(|m| m.transparency > 0.0);
        let triangles = prims.iter().any(|p| matches!(p.shape, Shape::Triangle(_)));
        Scene {
            prims,
            bounded,
            bvh,
            meshes: parts.meshes,
            materials: parts.materials,
            lights: parts.lights,
            camera: parts.camera,
            background: parts.background,
            ambient: parts.ambient,
            objects: parts.objects,
            any_transparent,
            triangles,
        }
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
            let n = p.shape.crossings(&q, t_max);
            if n > 0 {
                let kt = self.materials[p.material as usize].transparency;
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

    /// The surface interaction at a hit of `ray`; texture coordinates only when `want_uv`.
    pub fn interaction(&self, ray: &Ray, hit: &Hit, want_uv: bool) -> SurfaceInteraction {
        self.prims[hit.prim as usize].shape.interaction(ray, hit.t, hit.uv, &self.meshes, want_uv)
    }

    /// The primitive at an index reported by a hit.
    pub fn primitive(&self, index: u32) -> &Primitive {
        &self.prims[index as usize]
    }

    /// The material of a primitive.
    pub fn material_of(&self, prim: u32) -> &Material {
        &self.materials[self.prims[prim as usize].material as usize]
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

    /// Number of primitives (triangles count one each).
    pub fn primitive_count(&self) -> usize {
        self.prims.len()
    }

    /// Number of primitives kept outside the BVH (planes).
    pub fn unbounded_count(&self) -> usize {
        self.prims.len() - self.bounded
    }

    /// Number of BVH nodes.
    pub fn bvh_node_count(&self) -> usize {
        self.bvh.node_count()
    }

    /// Bounds of all bounded geometry (planes excluded).
    pub fn bounds(&self) -> Bounds3 {
        self.bvh.bounds()
    }

    /// Checks the BVH against the primitives it holds.
    pub fn validate_bvh(&self) -> Result<(), String> {
        let b: Vec<Bounds3> =
            self.prims[..self.bounded].iter().filter_map(|p| p.shape.bounds()).collect();
        self.bvh.validate(&b)
    }

    /// Brute-force closest hit over every primitive, for tests of the BVH.
    pub fn intersect_brute_force(&self, ray: &Ray, mut t_max: f32) -> Option<Hit> {
        let q = self.query(ray);
        let mut best = None;
        for (i, p) in self.prims.iter().enumerate() {
            if let Some((t, uv)) = p.shape.intersect(&q, t_max) {
                t_max = t;
                best = Some(Hit { t, prim: i as u32, uv });
            }
        }
        best
    }

    /// True when the primitive is a plane.
    pub fn is_unbounded(&self, prim: u32) -> bool {
        matches!(self.prims[prim as usize].shape, Shape::Plane(_))
    }
}

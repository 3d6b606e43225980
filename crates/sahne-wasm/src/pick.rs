//! Parts under the pointer and hotspots for `<sahne-viewer>`: which glTF part (node, mesh,
//! primitive, material) a camera ray through a film point hits, where and with which normal;
//! the part under every pixel of a small image (the hover highlight); and whether points of the
//! model can be seen from the camera (hotspots).
//!
//! The studio places the model's `mesh` object without a transform (`sahne_scene::studio`), so
//! the scene's world space is the glTF scene's space: positions and normals need no inverse.
//! Each non-empty part of the model becomes one core mesh, in part order, and its triangles
//! keep their index in the part (`sahne_scene` `place_model`), so a triangle's mesh index names
//! its part.

use std::sync::Arc;

use sahne_core::geometry::{Hit, Ray};
use sahne_core::math::{Vec2, Vec3};
use sahne_core::scene::Scene;
use sahne_core::shape::Shape;
use sahne_io::gltf::Model;
use serde_json::{json, Value};
use wasm_bindgen::prelude::*;

use crate::Renderer;

/// A point is hidden when something lies between the camera and it closer than this fraction
/// of its distance short of it: hotspots are given to a few digits, a little off the surface.
pub const VISIBLE_TOLERANCE: f32 = 0.01;

/// What maps a studio scene's triangles back to the model's parts.
#[derive(Clone, Debug)]
pub(crate) struct PartMap {
    model: Arc<Model>,
    /// The scene object of the model (the studio's first).
    object: u32,
    /// The scene mesh index of the first non-empty part.
    first_mesh: u32,
    /// Part index by scene mesh index minus `first_mesh` (empty and hidden parts make no mesh).
    parts: Vec<usize>,
    /// How the studio shows the parts.
    looks: PartLooks,
}

/// How a studio shows a model's parts: its variant, the parts it places and the material each
/// shows (as the build placed them), and where it places the model.
#[derive(Clone, Debug)]
pub(crate) struct PartLooks {
    /// The variant the studio shows.
    pub variant: Option<usize>,
    /// Model space to the scene's (the studio's `orientation` and `scale`).
    pub to_world: sahne_core::math::Transform,
    /// The parts left out and the materials given (`hidden_parts`, `part_materials`).
    pub choice: sahne_scene::PartChoice,
}

impl PartMap {
    /// The map of `scene`, a studio whose object `object` is `model` shown as `looks` says.
    pub(crate) fn new(model: Arc<Model>, scene: &Scene, object: u32, looks: PartLooks) -> PartMap {
        let first_mesh = (0..scene.primitive_count() as u32)
            .filter_map(|i| {
                let p = scene.primitive(i);
                match &p.shape {
                    Shape::Triangle(t) if p.object == object => Some(t.mesh),
                    _ => None,
                }
            })
            .min()
            .unwrap_or(0);
        let parts = model
            .parts
            .iter()
            .enumerate()
            .filter(|(i, p)| !p.mesh.indices.is_empty() && !looks.choice.hidden.contains(i))
            .map(|(i, _)| i);
        PartMap { parts: parts.collect(), model, object, first_mesh, looks }
    }

    /// The part and the triangle within it of scene primitive `prim`, if it is the model's.
    fn part_of(&self, scene: &Scene, prim: u32) -> Option<(usize, u32)> {
        let p = scene.primitive(prim);
        if p.object != self.object {
            return None;
        }
        let Shape::Triangle(t) = &p.shape else { return None };
        let k = t.mesh.checked_sub(self.first_mesh)? as usize;
        Some((*self.parts.get(k)?, t.index))
    }
}

/// A camera ray's hit on a part of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct PartHit {
    /// Index into the model's parts.
    pub part: usize,
    /// Index of the triangle in the part's `mesh.indices`.
    pub triangle: u32,
    /// Barycentric coordinates `(b1, b2)` of the triangle's corners 1 and 2.
    pub bary: Vec2,
    /// The hit point, model (glTF scene) space.
    pub position: Vec3,
    /// The shading normal (unit, interpolated from the vertex normals; the geometric one for a
    /// flat part), model space, turned to face the camera.
    pub normal: Vec3,
    /// Distance from the camera along the ray.
    pub t: f32,
}

impl Renderer {
    /// The camera ray through film point `(x, y)` of a `width x height` image.
    fn camera_ray(&mut self, width: u32, height: u32, x: f32, y: f32) -> Option<Ray> {
        self.use_camera(width, height).ok()?;
        Some(self.scene.camera().generate_ray(Vec2::new(x, y), Vec2::splat(0.5)))
    }

    /// The part of the model under film point `(x, y)` of a `width x height` image (the
    /// centre of pixel (i, j) is (i + 0.5, j + 0.5)); `None` on a miss, on the floor or the
    /// background, and in a renderer not made from a model.
    pub fn part_hit(&mut self, width: u32, height: u32, x: f32, y: f32) -> Option<PartHit> {
        self.parts.as_ref()?;
        let ray = self.camera_ray(width, height, x, y)?;
        let hit = self.scene.intersect(&ray, f32::INFINITY)?;
        let (part, triangle) = self.parts.as_ref()?.part_of(&self.scene, hit.prim)?;
        Some(self.part_hit_of(&ray, &hit, part, triangle))
    }

    fn part_hit_of(&self, ray: &Ray, hit: &Hit, part: usize, triangle: u32) -> PartHit {
        let si = self.scene.interaction(ray, hit, false);
        let normal = if si.ns.dot(ray.dir) > 0.0 { -si.ns } else { si.ns };
        // back into model space
        let (position, normal) = match self.parts.as_ref().map(|m| m.looks.to_world.inverse()) {
            Some(to_model) => (to_model.point(si.p), to_model.normal(normal).normalize_or_zero()),
            None => (si.p, normal),
        };
        PartHit { part, triangle, bary: hit.uv, position, normal, t: hit.t }
    }

    /// [`Renderer::part_hit`] as model-viewer users expect it: `part`, `node`, `nodeName`,
    /// `mesh`, `meshName`, `primitive`, `material` (glTF index the part shows: its
    /// `part_materials` one, else its variant's; null for the default material), `materialName`, `position` and `normal` (`[x, y, z]`, model
    /// space; the shading normal facing the camera), `uv` (`[u, v]` of TEXCOORD_0 as the file
    /// gives it, or null), `surface` (see [`surface_string`]) and `distance`.
    pub fn part_hit_value(&mut self, width: u32, height: u32, x: f32, y: f32) -> Option<Value> {
        let h = self.part_hit(width, height, x, y)?;
        let map = self.parts.as_ref()?;
        let model = &map.model;
        let p = model.parts.get(h.part)?;
        let material = map
            .looks
            .choice
            .materials
            .get(&h.part)
            .copied()
            .or_else(|| p.material_in(map.looks.variant));
        let material_name =
            material.and_then(|m| model.materials.get(m)).and_then(|m| m.name.clone());
        let corners = p.mesh.indices.get(h.triangle as usize).copied();
        let weights = [1.0 - h.bary.x - h.bary.y, h.bary.x, h.bary.y];
        let uv = corners.filter(|_| !p.mesh.uvs.is_empty()).and_then(|c| {
            let mut uv = Vec2::ZERO;
            for (&i, w) in c.iter().zip(weights) {
                uv += *p.mesh.uvs.get(i as usize)? * w;
            }
            // Sahne's v is up: glTF's runs down the image
            Some([uv.x, 1.0 - uv.y])
        });
        let o = &p.origin;
        Some(json!({
            "part": h.part,
            "node": o.node,
            "nodeName": o.node_name,
            "mesh": o.mesh,
            "meshName": o.mesh_name,
            "primitive": o.primitive,
            "material": material,
            "materialName": material_name,
            "position": h.position.to_array(),
            "normal": h.normal.to_array(),
            "uv": uv,
            "surface": corners.map(|c| surface_string(o.node, o.primitive, c, weights)),
            "distance": h.t,
        }))
    }

    /// The part index under every pixel of a `w x h` image that covers the same view as the
    /// `width x height` film (one ray through each pixel's centre), -1 where no part is; rows
    /// from the top.
    pub fn part_ids(&mut self, width: u32, height: u32, w: u32, h: u32) -> Vec<i32> {
        let mut out = vec![-1; w as usize * h as usize];
        if self.parts.is_none() || self.use_camera(width, height).is_err() {
            return out;
        }
        let (sx, sy) = (width as f32 / w.max(1) as f32, height as f32 / h.max(1) as f32);
        for j in 0..h {
            for i in 0..w {
                let film = Vec2::new((i as f32 + 0.5) * sx, (j as f32 + 0.5) * sy);
                let ray = self.scene.camera().generate_ray(film, Vec2::splat(0.5));
                let part = self.scene.intersect(&ray, f32::INFINITY).and_then(|hit| {
                    self.parts.as_ref().and_then(|m| m.part_of(&self.scene, hit.prim))
                });
                if let Some((part, _)) = part {
                    out[(j * w + i) as usize] = part as i32;
                }
            }
        }
        out
    }

    /// For each point given as 6 numbers (position, then normal; model space, placed as the
    /// studio places the model), 1 when the
    /// camera of a `width x height` film sees it: the normal faces the camera (a zero normal
    /// always does) and a ray from the camera to it hits nothing short of it by more than
    /// [`VISIBLE_TOLERANCE`] of its distance (the floor included); else 0. A trailing partial
    /// point is left out.
    pub fn points_visible(&mut self, width: u32, height: u32, points: &[f32]) -> Vec<u8> {
        if self.use_camera(width, height).is_err() {
            return vec![0; points.len() / 6];
        }
        let scene = &self.scene;
        let eye = scene.camera().position();
        let to_world = self.parts.as_ref().map(|m| m.looks.to_world);
        points
            .chunks_exact(6)
            .map(|c| {
                let (p, n) = (Vec3::new(c[0], c[1], c[2]), Vec3::new(c[3], c[4], c[5]));
                let (p, n) = match &to_world {
                    Some(t) => (t.point(p), t.normal(n)),
                    None => (p, n),
                };
                let d = p - eye;
                let dist = d.length();
                if !(dist.is_finite() && dist > 0.0) || n.dot(-d) < 0.0 {
                    return 0;
                }
                let ray = Ray::new(eye, d / dist);
                u8::from(scene.intersect(&ray, dist * (1.0 - VISIBLE_TOLERANCE)).is_none())
            })
            .collect()
    }
}

/// model-viewer's surface of a hit: `"NODE PRIMITIVE A B C WA WB WC"`: the node index (-1
/// without one), the primitive index, the triangle's three vertex indices in the primitive,
/// and the barycentric weights of those vertices (the hit point is `WA*A + WB*B + WC*C`).
pub fn surface_string(node: Option<usize>, primitive: usize, c: [u32; 3], w: [f32; 3]) -> String {
    let node = node.map_or(-1, |n| n as i64);
    format!("{node} {primitive} {} {} {} {} {} {}", c[0], c[1], c[2], w[0], w[1], w[2])
}

#[wasm_bindgen]
impl Renderer {
    /// The part of the model under film point `(x, y)` of a `width x height` image, as JSON
    /// text (see the Rust `part_hit_value`), or `undefined` on a miss, the floor or the
    /// background.
    #[wasm_bindgen(js_name = pickPart)]
    pub fn pick_part(&mut self, width: u32, height: u32, x: f32, y: f32) -> Option<String> {
        self.part_hit_value(width, height, x, y).map(|v| v.to_string())
    }

    /// The part under every pixel of a `w x h` image of the view of a `width x height` film:
    /// an `Int32Array`, -1 where no part is.
    #[wasm_bindgen(js_name = partIds)]
    pub fn part_ids_js(&mut self, width: u32, height: u32, w: u32, h: u32) -> Vec<i32> {
        self.part_ids(width, height, w, h)
    }

    /// For points as a `Float32Array` of 6 numbers each (position, normal; model space), a
    /// `Uint8Array`: 1 where the camera sees the point (see the Rust `points_visible`).
    #[wasm_bindgen(js_name = pointsVisible)]
    pub fn points_visible_js(&mut self, width: u32, height: u32, points: &[f32]) -> Vec<u8> {
        self.points_visible(width, height, points)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ModelFile;
    use sahne_io::MemoryResolver;

    /// Two unit boxes, nodes `left` (centre (-1, 0.5, 0)) and `right` (centre (1, 0.5, 0)),
    /// both placing mesh 0 (`box`) with materials `grey`; `right`'s mesh has a second primitive
    /// (`lid`, material `red`, a square just above the box).
    pub(crate) fn boxes() -> (Vec<u8>, MemoryResolver) {
        let mut pos = Vec::new();
        let mut nrm = Vec::new();
        let mut idx: Vec<u16> = Vec::new();
        // each face: 4 corners with the face's normal
        let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
            ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
            ([-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
            ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]),
            ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
            ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
            ([0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]),
        ];
        for (n, u, v) in faces {
            let base = (pos.len() / 3) as u16;
            for (a, b) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                for k in 0..3 {
                    pos.push(0.5 * (n[k] + a * u[k] + b * v[k]));
                    nrm.push(n[k]);
                }
            }
            idx.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
        }
        let lid_pos = [-0.3f32, 0.7, -0.3, 0.3, 0.7, -0.3, 0.3, 0.7, 0.3, -0.3, 0.7, 0.3];
        let mut bin = Vec::new();
        for f in pos.iter().chain(&nrm).chain(&lid_pos) {
            bin.extend_from_slice(&f.to_le_bytes());
        }
        for i in idx.iter().chain(&[0u16, 2, 1, 0, 3, 2]) {
            bin.extend_from_slice(&i.to_le_bytes());
        }
        let n = pos.len() / 3;
        let (pb, lb) = (4 * pos.len(), 4 * lid_pos.len());
        let ib = 2 * idx.len();
        let doc = json!({
            "asset": { "version": "2.0" },
            "scene": 0,
            "scenes": [{ "nodes": [0, 1] }],
            "nodes": [
                { "name": "left", "mesh": 0, "translation": [-1, 0.5, 0] },
                { "name": "right", "mesh": 1, "translation": [1, 0.5, 0] }
            ],
            "meshes": [
                { "name": "box", "primitives": [
                    { "attributes": { "POSITION": 0, "NORMAL": 1 }, "indices": 2, "material": 0 }] },
                { "name": "box-with-lid", "primitives": [
                    { "attributes": { "POSITION": 0, "NORMAL": 1 }, "indices": 2, "material": 0 },
                    { "attributes": { "POSITION": 3 }, "indices": 4, "material": 1 }] }
            ],
            "materials": [{ "name": "grey" }, { "name": "red", "doubleSided": true }],
            "buffers": [{ "uri": "b.bin", "byteLength": bin.len() }],
            "bufferViews": [
                { "buffer": 0, "byteOffset": 0, "byteLength": pb },
                { "buffer": 0, "byteOffset": pb, "byteLength": pb },
                { "buffer": 0, "byteOffset": 2 * pb + lb, "byteLength": ib },
                { "buffer": 0, "byteOffset": 2 * pb, "byteLength": lb },
                { "buffer": 0, "byteOffset": 2 * pb + lb + ib, "byteLength": 12 }
            ],
            "accessors": [
                { "bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3",
                  "min": [-0.5, -0.5, -0.5], "max": [0.5, 0.5, 0.5] },
                { "bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3" },
                { "bufferView": 2, "componentType": 5123, "count": idx.len(), "type": "SCALAR" },
                { "bufferView": 3, "componentType": 5126, "count": 4, "type": "VEC3",
                  "min": [-0.3, 0.7, -0.3], "max": [0.3, 0.7, 0.3] },
                { "bufferView": 4, "componentType": 5123, "count": 6, "type": "SCALAR" }
            ]
        });
        let mut assets = MemoryResolver::new();
        assets.insert("b.bin", bin);
        (serde_json::to_vec(&doc).unwrap(), assets)
    }

    const W: u32 = 64;
    const H: u32 = 48;

    /// A studio renderer of the boxes seen from the front (+z), with its camera's view.
    fn renderer() -> (Renderer, View) {
        let (bytes, assets) = boxes();
        let m = ModelFile::import(&bytes, "boxes.gltf", &assets).unwrap();
        let mut r = m.studio_renderer(r#"{ "width": 64, "height": 48, "orbit": [0, 0] }"#).unwrap();
        // a camera straight in front, at the boxes' mid height
        let v = View {
            position: Vec3::new(0.0, 0.5, 6.0),
            look_at: Vec3::new(0.0, 0.5, 0.0),
            up: Vec3::Y,
            fov: 40.0,
            aperture: 0.0,
            focus_distance: 6.0,
            view_height: None,
            wide: None,
        };
        r.set_view_native(v);
        (r, v)
    }

    use sahne_scene::View;

    impl Renderer {
        fn set_view_native(&mut self, v: View) {
            self.view = Some(v);
        }
    }

    /// The film point of model-space point `p` in the test's view.
    fn film_of(r: &mut Renderer, p: Vec3) -> (f32, f32) {
        r.use_camera(W, H).unwrap();
        let q = r.scene.camera().project(p).unwrap();
        (q.x, q.y)
    }

    #[test]
    fn a_pick_names_the_part_its_node_mesh_primitive_and_material() {
        let (mut r, _) = renderer();
        let (x, y) = film_of(&mut r, Vec3::new(1.0, 0.5, 0.5));
        let v = r.part_hit_value(W, H, x, y).unwrap();
        assert_eq!((v["nodeName"].as_str(), v["node"].as_u64()), (Some("right"), Some(1)), "{v}");
        assert_eq!((v["meshName"].as_str(), v["mesh"].as_u64()), (Some("box-with-lid"), Some(1)));
        assert_eq!((v["primitive"].as_u64(), v["materialName"].as_str()), (Some(0), Some("grey")));
        let p: Vec<f64> = serde_json::from_value(v["position"].clone()).unwrap();
        assert!(
            (p[0] - 1.0).abs() < 0.05 && (p[1] - 0.5).abs() < 0.05 && (p[2] - 0.5).abs() < 1e-4
        );
        let n: Vec<f64> = serde_json::from_value(v["normal"].clone()).unwrap();
        assert!((n[2] - 1.0).abs() < 1e-5, "the front face's normal: {n:?}");
        assert_eq!(v["uv"], Value::Null, "the boxes have no texture coordinates");
        let s = v["surface"].as_str().unwrap();
        assert!(s.starts_with("1 0 "), "{s}");
        let w: f32 = s.split(' ').skip(5).map(|x| x.parse::<f32>().unwrap()).sum();
        assert!((w - 1.0).abs() < 1e-5, "{s}");
        let (x, y) = film_of(&mut r, Vec3::new(-1.0, 0.5, 0.5));
        assert_eq!(r.part_hit_value(W, H, x, y).unwrap()["nodeName"], "left");
    }

    #[test]
    fn a_pick_knows_the_parts_the_options_hide_and_the_materials_they_give() {
        let (bytes, assets) = boxes();
        let m = ModelFile::import(&bytes, "boxes.gltf", &assets).unwrap();
        let options = r#"{ "width": 64, "height": 48, "orbit": [0, 0],
            "hidden_parts": ["left"], "part_materials": { "right": "red" } }"#;
        let mut r = m.studio_renderer(options).unwrap();
        let (_, v) = renderer();
        r.set_view_native(v);
        // the right box is the first part placed now: it must still be named `right`
        let (x, y) = film_of(&mut r, Vec3::new(1.0, 0.5, 0.5));
        let hit = r.part_hit_value(W, H, x, y).unwrap();
        assert_eq!((hit["nodeName"].as_str(), hit["part"].as_u64()), (Some("right"), Some(1)));
        assert_eq!(
            (hit["material"].as_u64(), hit["materialName"].as_str()),
            (Some(1), Some("red"))
        );
        let (x, y) = film_of(&mut r, Vec3::new(-1.0, 0.5, 0.5));
        assert!(r.part_hit_value(W, H, x, y).is_none(), "the hidden box is not there");
    }

    #[test]
    fn a_turned_model_is_picked_and_seen_in_its_own_space() {
        let (bytes, assets) = boxes();
        let m = ModelFile::import(&bytes, "boxes.gltf", &assets).unwrap();
        // yaw 180 degrees: the boxes' backs (-z) face the camera, `left` is on the right
        let options =
            r#"{ "width": 64, "height": 48, "orbit": [0, 0], "orientation": [0, 0, 180] }"#;
        let mut r = m.studio_renderer(options).unwrap();
        let (_, v) = renderer();
        r.set_view_native(v);
        let (x, y) = film_of(&mut r, Vec3::new(1.0, 0.5, 0.5));
        let hit = r.part_hit_value(W, H, x, y).unwrap();
        assert_eq!(hit["nodeName"], "left", "{hit}");
        let p: Vec<f32> = serde_json::from_value(hit["position"].clone()).unwrap();
        let n: Vec<f32> = serde_json::from_value(hit["normal"].clone()).unwrap();
        // in the model's space: the left box's back face, facing -z
        assert!((p[0] + 1.0).abs() < 0.05 && (p[2] + 0.5).abs() < 1e-3, "{p:?}");
        assert!((n[2] + 1.0).abs() < 1e-4, "{n:?}");
        // a hotspot on the back face (model space) is seen now, one on the front is not
        let back = [-1.0, 0.5, -0.501, 0.0, 0.0, -1.0];
        let front = [-1.0, 0.5, 0.501, 0.0, 0.0, 1.0];
        assert_eq!(r.points_visible(W, H, &[back, front].concat()), [1, 0]);
    }

    #[test]
    fn the_lid_is_the_second_primitive_and_the_background_is_no_part() {
        let (mut r, _) = renderer();
        // from above, the lid (a square at y 0.7 over the right box) is what is seen
        r.set_view_native(View {
            position: Vec3::new(1.0, 6.0, 1.0),
            look_at: Vec3::new(1.0, 0.5, 0.0),
            up: Vec3::Y,
            fov: 40.0,
            aperture: 0.0,
            focus_distance: 5.5,
            view_height: None,
            wide: None,
        });
        let (x, y) = film_of(&mut r, Vec3::new(1.0, 1.2, 0.0));
        let v = r.part_hit_value(W, H, x, y).unwrap();
        assert_eq!((v["nodeName"].as_str(), v["primitive"].as_u64()), (Some("right"), Some(1)));
        assert_eq!((v["material"].as_u64(), v["materialName"].as_str()), (Some(1), Some("red")));
        let n: Vec<f64> = serde_json::from_value(v["normal"].clone()).unwrap();
        assert!(n[1] > 0.99, "the flat lid's normal faces the camera: {n:?}");
        assert!(r.part_hit_value(W, H, 0.5, 0.5).is_none(), "a corner sees the background");
        let (mut r, _) = renderer();
        assert!(r.part_hit_value(W, H, 0.5, 0.5).is_none());
        // the bottom row sees the studio's floor (object 1), which is no part
        let (x, y) = (W as f32 / 2.0, H as f32 - 0.5);
        assert_eq!(r.hit(x, y).map(|h| h.1), Some(1), "the floor is under the bottom row");
        assert!(r.part_hit_value(W, H, x, y).is_none());
    }

    #[test]
    fn the_id_buffer_holds_each_boxs_part_where_it_is_seen() {
        let (mut r, _) = renderer();
        let (w, h) = (32, 24);
        let ids = r.part_ids(W, H, w, h);
        let at = |r: &mut Renderer, p: Vec3| {
            let (x, y) = film_of(r, p);
            let (i, j) = ((x / 2.0) as u32, (y / 2.0) as u32);
            ids[(j * w + i) as usize]
        };
        assert_eq!(at(&mut r, Vec3::new(-1.0, 0.5, 0.5)), 0, "left");
        assert_eq!(at(&mut r, Vec3::new(1.0, 0.5, 0.5)), 1, "right");
        assert_eq!(ids[0], -1, "the top left corner is background");
        let (left, right) =
            (ids.iter().filter(|&&i| i == 0).count(), ids.iter().filter(|&&i| i == 1).count());
        assert!(left > 20 && right > 20 && left.abs_diff(right) < left / 4, "{left} {right}");
        // the same picks as one ray each
        let mut same = 0;
        for j in 0..h {
            for i in 0..w {
                let hit = r.part_hit(W, H, 2.0 * i as f32 + 1.0, 2.0 * j as f32 + 1.0);
                same += usize::from(hit.map_or(-1, |h| h.part as i32) == ids[(j * w + i) as usize]);
            }
        }
        assert_eq!(same, (w * h) as usize);
    }

    #[test]
    fn a_point_behind_a_box_or_facing_away_is_not_visible_and_one_in_front_is() {
        let (mut r, _) = renderer();
        let z = Vec3::Z;
        let pts = |list: &[(Vec3, Vec3)]| -> Vec<f32> {
            list.iter().flat_map(|(p, n)| p.to_array().into_iter().chain(n.to_array())).collect()
        };
        let list = [
            (Vec3::new(1.0, 0.5, 0.5), z),          // right's front face
            (Vec3::new(1.0, 0.5, -0.5), -z),        // its back face
            (Vec3::new(1.0, 0.5, 0.5), -z),         // the front face, normal away
            (Vec3::new(1.0, 0.5, -0.6), z),         // behind the box, facing the camera
            (Vec3::new(0.0, 0.5, 0.0), Vec3::ZERO), // between the boxes, no normal
            (Vec3::new(-1.0, 0.5, 0.505), z),       // left's front face, a little off it
            (Vec3::new(-1.0, 0.5, 0.49), z),        // and a little inside it: within the tolerance
            (Vec3::new(-1.0, 0.5, 0.3), z),         // well inside it
        ];
        assert_eq!(r.points_visible(W, H, &pts(&list)), vec![1, 0, 0, 0, 1, 1, 1, 0]);
        // seen from behind, the back face is visible and the front one is not
        r.set_view_native(View {
            position: Vec3::new(0.0, 0.5, -6.0),
            look_at: Vec3::new(0.0, 0.5, 0.0),
            up: Vec3::Y,
            fov: 40.0,
            aperture: 0.0,
            focus_distance: 6.0,
            view_height: None,
            wide: None,
        });
        assert_eq!(r.points_visible(W, H, &pts(&list[..2])), vec![0, 1]);
        assert!(r.points_visible(W, H, &[1.0; 5]).is_empty(), "a partial point is left out");
    }
}

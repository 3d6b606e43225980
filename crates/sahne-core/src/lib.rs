//! Sahne's renderer as pure computation: shapes, a BVH, materials and textures, lights, camera,
//! film and integrators. No files, no clocks, no threads required (rayon only behind the
//! `parallel` feature), so the same code runs natively and in WebAssembly.
//!
//! Scenes are usually built from a scene file by `sahne-scene`; here one is made by hand:
//!
//! ```
//! use std::sync::atomic::AtomicBool;
//! use sahne_core::{camera::Camera, integrator::Whitted, light::{Falloff, Light},
//!     material::Material, math::{Rgb, Vec3}, primitive::Primitive,
//!     render::{render, RenderSettings}, scene::{Scene, SceneParts}, shape::{Shape, Sphere}};
//!
//! let camera = Camera::new(Vec3::new(0.0, 0.0, 3.0), Vec3::ZERO, Vec3::Y,
//!     60f32.to_radians(), 0.0, 3.0, 32, 24).unwrap();
//! let scene = Scene::new(SceneParts {
//!     primitives: vec![Primitive {
//!         shape: Shape::Sphere(Sphere { center: Vec3::ZERO, radius: 1.0 }), material: 0, object: 0 }],
//!     meshes: vec![],
//!     materials: vec![Material::default()],
//!     lights: vec![Light::Point { position: Vec3::new(5.0, 5.0, 5.0), intensity: Rgb::WHITE,
//!         falloff: Falloff::None }],
//!     camera, background: Rgb::BLACK, ambient: Rgb::WHITE, objects: vec![],
//! });
//! let settings = RenderSettings { width: 32, height: 24, samples: 1, seed: 0, tile_size: 16 };
//! let (image, stats) = render(&scene, &Whitted { max_depth: 5 }, &settings,
//!     &AtomicBool::new(false), &|_| {}).unwrap();
//! assert!(image.get(16, 12).r > 0.0);   // the sphere, lit
//! assert_eq!(image.get(0, 0), Rgb::BLACK); // the background
//! assert!(stats.rays >= 32 * 24);
//! ```
#![deny(missing_docs)]

pub mod accel;
pub mod bsdf;
pub mod camera;
pub mod film;
pub mod geometry;
pub mod integrator;
pub mod light;
pub mod material;
pub mod math;
pub mod par;
pub mod primitive;
pub mod raytree;
pub mod render;
pub mod sampler;
pub mod sampling;
pub mod scene;
pub mod shape;
pub mod texture;

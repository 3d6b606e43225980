//! Rendering: tiles of pixels, each pixel sample keyed by (seed, pixel, sample), so that the
//! image is bit-identical at any thread count, tile size or tile order.

use std::ops::Range;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

use glam::Vec2;

use crate::film::{Film, Image, Tile};
use crate::geometry::Ray;
use crate::integrator::{Integrator, RayStats, SampleLayers, Whitted};
use crate::math::Rgb;
use crate::sampler::{pixel_offset, Rng};
use crate::scene::Scene;

/// How to render, apart from the scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RenderSettings {
    /// Image width in pixels; must match the scene's camera.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// Samples per pixel: 1 takes the pixel centre, more take stratified jittered points.
    pub samples: u32,
    /// The random seed.
    pub seed: u64,
    /// Side of a square tile, in pixels.
    pub tile_size: u32,
}

/// The result of rendering one tile: sums of `samples` samples per pixel, in tile row order.
#[derive(Clone, Debug, PartialEq)]
pub struct TileOutput {
    /// Which pixels.
    pub tile: Tile,
    /// Sum of the samples of each pixel.
    pub sums: Vec<Rgb>,
    /// How many samples each sum holds.
    pub samples: u32,
    /// Rays cast for the tile.
    pub stats: RayStats,
}

/// The primary ray of sample `k` of pixel `(x, y)`, and the generator that its tracing goes on
/// with: the one definition of a pixel sample, shared by rendering and by the ray-tree view.
pub fn pixel_sample(
    scene: &Scene,
    settings: &RenderSettings,
    x: u32,
    y: u32,
    k: u32,
) -> (Ray, Rng) {
    let pixel = y as u64 * settings.width as u64 + x as u64;
    let mut rng = Rng::new(settings.seed, pixel, k as u64);
    let offset = pixel_offset(k, settings.samples, &mut rng);
    let lens = rng.next_vec2();
    let film = Vec2::new(x as f32, y as f32) + offset;
    (scene.camera().generate_ray(film, lens), rng)
}

/// Renders samples `samples` (of `settings.samples`) of every pixel of `tile`.
pub fn render_tile(
    scene: &Scene,
    integrator: &impl Integrator,
    settings: &RenderSettings,
    tile: Tile,
    samples: Range<u32>,
) -> TileOutput {
    render_rows(scene, integrator, settings, tile, samples, &AtomicBool::new(false))
}

/// [`render_tile`] that can be stopped: `cancel` is read before each row of the tile, so a tile
/// of deep ray trees stops within one row of being cancelled (a server's time limit, a client
/// that went away). `None` when `cancel` was raised before the tile's last row began; otherwise
/// exactly the output of [`render_tile`], to the bit.
pub fn render_tile_cancellable(
    scene: &Scene,
    integrator: &impl Integrator,
    settings: &RenderSettings,
    tile: Tile,
    samples: Range<u32>,
    cancel: &AtomicBool,
) -> Option<TileOutput> {
    let out = render_rows(scene, integrator, settings, tile, samples, cancel);
    (out.sums.len() == tile.area()).then_some(out)
}

/// The rows of `tile`, top to bottom, until `cancel` is raised: then `sums` is short.
fn render_rows(
    scene: &Scene,
    integrator: &impl Integrator,
    settings: &RenderSettings,
    tile: Tile,
    samples: Range<u32>,
    cancel: &AtomicBool,
) -> TileOutput {
    let mut stats = RayStats::default();
    let mut sums = Vec::with_capacity(tile.area());
    for y in tile.y0..tile.y1 {
        if cancel.load(Ordering::Relaxed) {
            break;
        }
        for x in tile.x0..tile.x1 {
            let mut sum = Rgb::BLACK;
            for k in samples.clone() {
                let (ray, mut rng) = pixel_sample(scene, settings, x, y, k);
                let l = integrator.radiance(scene, ray, &mut rng, &mut stats);
                // a NaN or infinity from a degenerate surface must not spread over the image
                if l.r.is_finite() && l.g.is_finite() && l.b.is_finite() {
                    sum += l;
                }
            }
            sums.push(sum);
        }
    }
    TileOutput { tile, sums, samples: samples.len() as u32, stats }
}

/// Totals of a render.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RenderStats {
    /// Rays cast.
    pub rays: u64,
    /// Tiles rendered.
    pub tiles: usize,
}

/// Renders the whole image, tile by tile, on all threads of the current rayon pool when the
/// `parallel` feature is on. `on_tile` is called once per finished tile, from any thread. When
/// `cancel` becomes true, every tile stops within a row (see [`render_tile_cancellable`]) and
/// `None` is returned.
pub fn render(
    scene: &Scene,
    integrator: &impl Integrator,
    settings: &RenderSettings,
    cancel: &AtomicBool,
    on_tile: &(dyn Fn(&TileOutput) + Sync),
) -> Option<(Image, RenderStats)> {
    let tiles = Tile::grid(settings.width, settings.height, settings.tile_size);
    // every tile writes its means straight into the one image (no film of sums and counts, no
    // list of all tiles' outputs: at 1920x1080 those were 60 MB of fresh pages to fault in)
    let width = settings.width as usize;
    let pixels = Mutex::new(vec![Rgb::BLACK; width * settings.height as usize]);
    let work = |tile: &Tile| {
        let all = 0..settings.samples;
        let out = render_tile_cancellable(scene, integrator, settings, *tile, all, cancel)?;
        on_tile(&out);
        let mut px = pixels.lock().unwrap_or_else(|e| e.into_inner());
        for (row, sums) in out.sums.chunks_exact(tile.width() as usize).enumerate() {
            let start = (tile.y0 as usize + row) * width + tile.x0 as usize;
            for (p, s) in px[start..start + sums.len()].iter_mut().zip(sums) {
                *p = Film::mean(*s, out.samples);
            }
        }
        Some(out.stats.rays)
    };
    #[cfg(feature = "parallel")]
    let rays: Option<Vec<u64>> = {
        use rayon::prelude::*;
        tiles.par_iter().map(work).collect()
    };
    #[cfg(not(feature = "parallel"))]
    let rays: Option<Vec<u64>> = tiles.iter().map(work).collect();
    let rays = rays?;
    if cancel.load(Ordering::Relaxed) {
        return None;
    }
    let stats = RenderStats { rays: rays.iter().sum(), tiles: rays.len() };
    let pixels = pixels.into_inner().unwrap_or_else(|e| e.into_inner());
    Some((Image::from_pixels(settings.width, settings.height, pixels), stats))
}

/// A render taken apart at the primary hit ([`SampleLayers`]), one image per part: each the mean
/// of the pixel's samples, so that the colour layers add up to `beauty` up to float rounding.
#[derive(Clone, Debug, PartialEq)]
pub struct LayerImages {
    /// The picture itself: the same pixels as [`render`] gives.
    pub beauty: Image,
    /// Ambient light and emission at the primary hit.
    pub ambient: Image,
    /// Direct light at the primary hit, one image per light of the scene.
    pub lights: Vec<Image>,
    /// What the primary hit's reflected ray brings back, times k_r.
    pub reflection: Image,
    /// What the primary hit's refracted ray brings back, times k_t.
    pub refraction: Image,
    /// The background where primary rays hit nothing.
    pub background: Image,
    /// The depth of the ray tree (mean over the pixel's samples), in every channel.
    pub depth: Image,
}

impl LayerImages {
    /// The colour layers with their names, in the order they add up: `ambient`, `light-0`, ...,
    /// `reflection`, `refraction`, `background` (not `beauty` nor `depth`).
    pub fn colour_layers(&self) -> Vec<(String, &Image)> {
        let mut v = vec![("ambient".to_string(), &self.ambient)];
        for (i, l) in self.lights.iter().enumerate() {
            v.push((format!("light-{i}"), l));
        }
        v.push(("reflection".into(), &self.reflection));
        v.push(("refraction".into(), &self.refraction));
        v.push(("background".into(), &self.background));
        v
    }
}

/// The per-pixel sums of the [`SampleLayers`] of samples `samples` of the pixels of `tile`, in
/// tile row order (the `beauty` sums are those of [`render_tile`], to the bit), and the rays
/// cast.
pub fn render_tile_layers(
    scene: &Scene,
    integrator: &Whitted,
    settings: &RenderSettings,
    tile: Tile,
    samples: Range<u32>,
) -> (Vec<SampleLayers>, RayStats) {
    let mut stats = RayStats::default();
    let lights = scene.lights().len();
    let mut out = Vec::with_capacity(tile.area());
    for y in tile.y0..tile.y1 {
        for x in tile.x0..tile.x1 {
            let mut sum = SampleLayers::zero(lights);
            for k in samples.clone() {
                let (ray, mut rng) = pixel_sample(scene, settings, x, y, k);
                let l = integrator.radiance_layers(scene, ray, &mut rng, &mut stats);
                // skipped as the render skips it
                let b = l.beauty;
                if b.r.is_finite() && b.g.is_finite() && b.b.is_finite() {
                    sum.add(&l);
                }
            }
            out.push(sum);
        }
    }
    (out, stats)
}

/// Renders the whole image taken apart into layers, in parallel as [`render`] does; `None` when
/// `cancel` became true.
pub fn render_layers(
    scene: &Scene,
    integrator: &Whitted,
    settings: &RenderSettings,
    cancel: &AtomicBool,
    on_tile: &(dyn Fn(&Tile) + Sync),
) -> Option<(LayerImages, RenderStats)> {
    let tiles = Tile::grid(settings.width, settings.height, settings.tile_size);
    let work = |tile: &Tile| {
        if cancel.load(Ordering::Relaxed) {
            return None;
        }
        let out = render_tile_layers(scene, integrator, settings, *tile, 0..settings.samples);
        on_tile(tile);
        Some((*tile, out))
    };
    #[cfg(feature = "parallel")]
    let outputs: Vec<_> = {
        use rayon::prelude::*;
        tiles.par_iter().map(work).collect()
    };
    #[cfg(not(feature = "parallel"))]
    let outputs: Vec<_> = tiles.iter().map(work).collect();
    let (w, h) = (settings.width, settings.height);
    let n = w as usize * h as usize;
    let lights = scene.lights().len();
    let mut px = vec![SampleLayers::zero(lights); n];
    let mut stats = RenderStats::default();
    for out in outputs {
        let (tile, (layers, s)) = out?;
        for (row, y) in (tile.y0..tile.y1).enumerate() {
            for (col, x) in (tile.x0..tile.x1).enumerate() {
                px[y as usize * w as usize + x as usize] =
                    layers[row * tile.width() as usize + col].scaled(settings.samples as f32);
            }
        }
        stats.rays += s.rays;
        stats.tiles += 1;
    }
    if cancel.load(Ordering::Relaxed) {
        return None;
    }
    let image =
        |f: &dyn Fn(&SampleLayers) -> Rgb| Image::from_pixels(w, h, px.iter().map(f).collect());
    Some((
        LayerImages {
            beauty: image(&|l| l.beauty),
            ambient: image(&|l| l.ambient),
            lights: (0..lights).map(|i| image(&|l: &SampleLayers| l.lights[i])).collect(),
            reflection: image(&|l| l.reflection),
            refraction: image(&|l| l.refraction),
            background: image(&|l| l.background),
            depth: image(&|l| Rgb::splat(l.depth)),
        },
        stats,
    ))
}

#[cfg(test)]
mod tests {
    use std::sync::atomic::AtomicUsize;

    use super::*;
    use crate::camera::Camera;
    use crate::light::{Falloff, Light};
    use crate::material::Material;
    use crate::math::Vec3;
    use crate::primitive::Primitive;
    use crate::scene::SceneParts;
    use crate::shape::{Shape, Sphere};

    const W: u32 = 24;
    const H: u32 = 16;

    fn sphere_scene() -> Scene {
        let camera =
            Camera::new(Vec3::new(0.0, 0.0, 3.0), Vec3::ZERO, Vec3::Y, 1.0, 0.0, 3.0, W, H)
                .unwrap();
        Scene::new(SceneParts {
            primitives: vec![Primitive {
                shape: Shape::Sphere(Sphere { center: Vec3::ZERO, radius: 1.0 }),
                material: 0,
                object: 0,
            }],
            meshes: vec![],
            materials: vec![Material::default()],
            lights: vec![Light::Point {
                position: Vec3::new(5.0, 5.0, 5.0),
                intensity: Rgb::WHITE,
                falloff: Falloff::None,
            }],
            camera,
            background: Rgb::BLACK,
            ambient: Rgb::WHITE,
            objects: vec![],
        })
    }

    fn settings(samples: u32) -> RenderSettings {
        RenderSettings { width: W, height: H, samples, seed: 7, tile_size: 8 }
    }

    /// Counts its samples and raises `cancel` at the first one, as a client that goes away
    /// while the tile's first row is being rendered.
    struct CancelAtFirstSample<'a> {
        cancel: &'a AtomicBool,
        calls: AtomicUsize,
    }

    impl Integrator for CancelAtFirstSample<'_> {
        fn radiance(&self, _: &Scene, _: Ray, _: &mut Rng, _: &mut RayStats) -> Rgb {
            self.calls.fetch_add(1, Ordering::Relaxed);
            self.cancel.store(true, Ordering::Relaxed);
            Rgb::WHITE
        }
    }

    #[test]
    fn a_tile_cancelled_in_its_first_row_stops_after_that_row() {
        let scene = sphere_scene();
        let cancel = AtomicBool::new(false);
        let counting = CancelAtFirstSample { cancel: &cancel, calls: AtomicUsize::new(0) };
        let tile = Tile { x0: 0, y0: 0, x1: W, y1: H };
        let out = render_tile_cancellable(&scene, &counting, &settings(3), tile, 0..3, &cancel);
        assert!(out.is_none(), "a cancelled tile has no output");
        // one row of W pixels, 3 samples each; not the W x H x 3 of the whole tile
        assert_eq!(counting.calls.load(Ordering::Relaxed), W as usize * 3);
    }

    #[test]
    fn a_tile_cancelled_before_it_starts_renders_no_sample() {
        let scene = sphere_scene();
        let cancel = AtomicBool::new(true);
        let counting = CancelAtFirstSample { cancel: &cancel, calls: AtomicUsize::new(0) };
        let tile = Tile { x0: 0, y0: 0, x1: W, y1: H };
        assert!(
            render_tile_cancellable(&scene, &counting, &settings(1), tile, 0..1, &cancel).is_none()
        );
        assert_eq!(counting.calls.load(Ordering::Relaxed), 0);
        let cancelled = render(&scene, &Whitted { max_depth: 5 }, &settings(1), &cancel, &|_| {});
        assert!(cancelled.is_none());
    }

    #[test]
    fn a_tile_not_cancelled_is_the_same_as_render_tile_to_the_bit() {
        let scene = sphere_scene();
        let whitted = Whitted { max_depth: 5 };
        let s = settings(4);
        let tile = Tile { x0: 8, y0: 0, x1: 16, y1: 8 };
        let plain = render_tile(&scene, &whitted, &s, tile, 1..4);
        let watched =
            render_tile_cancellable(&scene, &whitted, &s, tile, 1..4, &AtomicBool::new(false));
        assert_eq!(watched.as_ref(), Some(&plain));
        assert!(plain.sums.iter().any(|p| p.r > 0.0), "the tile shows the lit sphere");
    }

    #[test]
    fn a_render_is_the_film_of_its_tiles() {
        let scene = sphere_scene();
        let whitted = Whitted { max_depth: 5 };
        let s = settings(3);
        let (image, stats) =
            render(&scene, &whitted, &s, &AtomicBool::new(false), &|_| {}).expect("not cancelled");
        let mut film = Film::new(W, H);
        let mut rays = 0;
        for tile in Tile::grid(W, H, s.tile_size) {
            let out = render_tile(&scene, &whitted, &s, tile, 0..3);
            film.add_tile(&tile, &out.sums, out.samples);
            rays += out.stats.rays;
        }
        assert_eq!(image, film.image());
        assert_eq!(stats, RenderStats { rays, tiles: 6 });
        assert!(image.pixels.iter().any(|p| p.g > 0.0), "the image shows the lit sphere");
    }

    #[cfg(feature = "parallel")]
    #[test]
    fn a_render_is_bit_identical_at_any_thread_count() {
        let scene = sphere_scene();
        let whitted = Whitted { max_depth: 5 };
        let go = || render(&scene, &whitted, &settings(2), &AtomicBool::new(false), &|_| {});
        let pool = |n| rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
        let one = pool(1).install(go).unwrap();
        let three = pool(3).install(go).unwrap();
        assert_eq!(one.0, three.0);
        assert_eq!(one.1, three.1);
    }
}

//! Rendering: tiles of pixels, each pixel sample keyed by (seed, pixel, sample), so that the
//! image is bit-identical at any thread count, tile size or tile order.

mod passes;
mod progressive;

use std::ops::Range;
use std::sync::atomic::{AtomicBool, Ordering};

use glam::Vec2;

pub use passes::{Passes, MAX_PASS_SAMPLES};
pub use progressive::{render_onto, render_pass, PassOutcome, Strata};

use crate::film::{Film, Image, Tile, TileSums};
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
    pixel_sample_in(scene, settings, x, y, k, (k, settings.samples))
}

/// [`pixel_sample`] with the sample in cell `stratum.0` of a jittered grid of `stratum.1` cells
/// (see [`pixel_offset`]) instead of cell `k` of `settings.samples`; its random numbers are still
/// those of sample `k`.
pub fn pixel_sample_in(
    scene: &Scene,
    settings: &RenderSettings,
    x: u32,
    y: u32,
    k: u32,
    stratum: (u32, u32),
) -> (Ray, Rng) {
    let (film, lens, rng) = film_sample(settings, x, y, k, stratum);
    (scene.camera().generate_ray(film, lens), rng)
}

/// [`pixel_sample_in`], with `None` for a sample the camera does not see (outside a fisheye's
/// circle, which is black).
pub fn pixel_sample_seen(
    scene: &Scene,
    settings: &RenderSettings,
    x: u32,
    y: u32,
    k: u32,
    stratum: (u32, u32),
) -> (Option<Ray>, Rng) {
    let (film, lens, rng) = film_sample(settings, x, y, k, stratum);
    let camera = scene.camera();
    (camera.sees(film).then(|| camera.generate_ray(film, lens)), rng)
}

/// The film and lens points of sample `k` of pixel `(x, y)` in its stratum, and the sample's
/// random numbers after them.
fn film_sample(
    settings: &RenderSettings,
    x: u32,
    y: u32,
    k: u32,
    stratum: (u32, u32),
) -> (Vec2, Vec2, Rng) {
    let pixel = y as u64 * settings.width as u64 + x as u64;
    let mut rng = Rng::new(settings.seed, pixel, k as u64);
    let offset = pixel_offset(stratum.0, stratum.1, &mut rng);
    let lens = rng.next_vec2();
    (Vec2::new(x as f32, y as f32) + offset, lens, rng)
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
    let mut fresh = TileSums::new(tile);
    let (stats, rows) = progressive::continue_rows(
        scene,
        integrator,
        settings,
        &mut fresh,
        samples.clone(),
        Strata::Whole,
        cancel,
    );
    let mut sums = fresh.sums;
    sums.truncate(rows as usize * tile.width() as usize);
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
/// `parallel` feature is on: one [`render_pass`] of all samples onto a fresh [`Film`]. `on_tile`
/// is called once per finished tile, from any thread. When `cancel` becomes true, every tile
/// stops within a row (see [`render_tile_cancellable`]) and `None` is returned.
pub fn render(
    scene: &Scene,
    integrator: &impl Integrator,
    settings: &RenderSettings,
    cancel: &AtomicBool,
    on_tile: &(dyn Fn(&TileOutput) + Sync),
) -> Option<(Image, RenderStats)> {
    let mut film = Film::new(settings.width, settings.height);
    let report = |t: TileSums, stats| {
        on_tile(&TileOutput { tile: t.tile, sums: t.sums, samples: t.samples, stats });
    };
    let all = 0..settings.samples;
    let outcome =
        render_pass(scene, integrator, settings, &mut film, all, Strata::Whole, cancel, &report);
    if !outcome.complete || cancel.load(Ordering::Relaxed) {
        return None;
    }
    Some((film.into_image(), outcome.stats))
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
        let images = std::iter::once(&self.ambient).chain(&self.lights).chain([
            &self.reflection,
            &self.refraction,
            &self.background,
        ]);
        // the names between `beauty` and `depth`
        let names = crate::integrator::layer_names(self.lights.len());
        names[1..names.len() - 1].iter().cloned().zip(images).collect()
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

    #[test]
    fn a_render_in_passes_is_the_one_pass_render_to_the_bit() {
        let scene = sphere_scene();
        let whitted = Whitted { max_depth: 5 };
        let s = settings(7);
        let (one, stats) =
            render(&scene, &whitted, &s, &AtomicBool::new(false), &|_| {}).expect("not cancelled");
        let mut film = Film::new(W, H);
        let mut rays = 0;
        for pass in Passes::new(7).ranges() {
            let out = render_pass(
                &scene,
                &whitted,
                &s,
                &mut film,
                pass,
                Strata::Whole,
                &AtomicBool::new(false),
                &|_, _| {},
            );
            assert!(out.complete);
            rays += out.stats.rays;
        }
        assert_eq!(film.sample_range(), (7, 7));
        let bits = |i: &Image| {
            i.pixels.iter().flat_map(|p| p.to_array().map(f32::to_bits)).collect::<Vec<_>>()
        };
        assert_eq!(bits(&film.image()), bits(&one));
        assert_eq!(rays, stats.rays);
        assert!(film.relative_error().is_some_and(|e| e > 0.0), "jittered samples differ");
    }

    #[test]
    fn a_cancelled_pass_keeps_whole_tiles_and_resumes_where_it_stopped() {
        let scene = sphere_scene();
        let whitted = Whitted { max_depth: 5 };
        let s = settings(2);
        let mut film = Film::new(W, H);
        let first = render_pass(
            &scene,
            &whitted,
            &s,
            &mut film,
            0..1,
            Strata::Whole,
            &AtomicBool::new(false),
            &|_, _| {},
        );
        assert!(first.complete);
        let cancel = AtomicBool::new(false);
        let seen = AtomicUsize::new(0);
        // raised after the first tile is in: the others stop before their first row
        let stop = |_: TileSums, _| {
            seen.fetch_add(1, Ordering::Relaxed);
            cancel.store(true, Ordering::Relaxed);
        };
        let rayon_one =
            || render_pass(&scene, &whitted, &s, &mut film, 1..2, Strata::Whole, &cancel, &stop);
        #[cfg(feature = "parallel")]
        let part =
            rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap().install(rayon_one);
        #[cfg(not(feature = "parallel"))]
        let part = rayon_one();
        assert!(!part.complete);
        assert_eq!(seen.load(Ordering::Relaxed), part.stats.tiles);
        assert!(part.stats.tiles < 6);
        assert_eq!(film.sample_range(), (1, 2));
        let rest = render_pass(
            &scene,
            &whitted,
            &s,
            &mut film,
            1..2,
            Strata::Whole,
            &AtomicBool::new(false),
            &|_, _| {},
        );
        assert!(rest.complete);
        assert_eq!(rest.stats.tiles + part.stats.tiles, 6);
        let (one, _) = render(&scene, &whitted, &s, &AtomicBool::new(false), &|_| {}).unwrap();
        assert_eq!(film.image(), one);
    }

    #[test]
    fn a_tile_rendered_onto_its_sums_matches_the_film_rgba() {
        let scene = sphere_scene();
        let whitted = Whitted { max_depth: 5 };
        let s = settings(3);
        let tile = Tile { x0: 8, y0: 0, x1: 16, y1: 8 };
        let mut sums = TileSums::new(tile);
        let no = AtomicBool::new(false);
        render_onto(&scene, &whitted, &s, &mut sums, 0..1, Strata::Whole, &no).unwrap();
        render_onto(&scene, &whitted, &s, &mut sums, 1..3, Strata::Whole, &no).unwrap();
        assert_eq!(sums.samples, 3);
        assert_eq!(sums.sums, render_tile(&scene, &whitted, &s, tile, 0..3).sums);
        let mut film = Film::new(W, H);
        assert!(film.store(&sums));
        assert_eq!(film.rgba8_rect(&tile).unwrap(), sums.rgba8());
    }

    #[test]
    fn per_pass_strata_spread_every_pass_over_the_whole_pixel() {
        // one pixel, 8 samples in passes 0..1, 1..2, 2..4, 4..8: every pass of n samples has one
        // in each of its n cells; the whole grid of 8 would put the first 4 in the top half
        let scene = sphere_scene();
        let s = settings(8);
        let mut tops = [0, 0];
        for (i, strata) in [Strata::Whole, Strata::PerPass].into_iter().enumerate() {
            for pass in Passes::new(8).ranges() {
                for k in pass.clone() {
                    let cell = strata.cell(k, &pass, &s);
                    let mut rng = Rng::new(s.seed, 0, k as u64);
                    let off = pixel_offset(cell.0, cell.1, &mut rng);
                    if k < 4 && off.y < 0.5 {
                        tops[i] += 1;
                    }
                }
            }
        }
        assert_eq!(tops[0], 4, "the whole grid's first 4 samples are its top half");
        assert!(tops[1] < 4, "per pass, the first 4 samples reach the bottom half");
        let whitted = Whitted { max_depth: 5 };
        let tile = Tile { x0: 0, y0: 0, x1: W, y1: H };
        let mut per_pass = TileSums::new(tile);
        let no = AtomicBool::new(false);
        for pass in Passes::new(8).ranges() {
            render_onto(&scene, &whitted, &s, &mut per_pass, pass, Strata::PerPass, &no).unwrap();
        }
        let whole = render_tile(&scene, &whitted, &s, tile, 0..8);
        assert_ne!(per_pass.sums, whole.sums, "other sample positions");
        let mean = |v: &[Rgb]| v.iter().map(|p| p.g as f64).sum::<f64>() / v.len() as f64;
        let (a, b) = (mean(&per_pass.sums), mean(&whole.sums));
        assert!((a / b - 1.0).abs() < 0.05, "the same picture on average: {a} {b}");
    }

    #[test]
    fn a_sphere_on_a_transparent_background_is_covered_in_the_middle_only() {
        let mut scene = sphere_scene();
        scene.set_transparent_background(true);
        let s = settings(64);
        let path = crate::integrator::IntegratorKind::Path(crate::integrator::PathTracer::new(3));
        let whitted = crate::integrator::IntegratorKind::Whitted(Whitted { max_depth: 3 });
        for integrator in [path, whitted] {
            let go = || {
                let mut film = Film::new(W, H);
                let all = 0..s.samples;
                let no = AtomicBool::new(false);
                let out = render_pass(
                    &scene,
                    &integrator,
                    &s,
                    &mut film,
                    all,
                    Strata::Whole,
                    &no,
                    &|_, _| {},
                );
                assert!(out.complete);
                film
            };
            let film = go();
            let alpha = film.alpha();
            let at = |x: u32, y: u32| alpha[(y * W + x) as usize];
            let name = integrator.name();
            assert_eq!(at(W / 2, H / 2), 1.0, "{name}: the middle is covered");
            for (x, y) in [(0, 0), (W - 1, 0), (0, H - 1), (W - 1, H - 1)] {
                assert_eq!(at(x, y), 0.0, "{name}: corner {x},{y}");
                assert_eq!(film.image().get(x, y), Rgb::BLACK, "{name}: no colour where uncovered");
            }
            let edge = alpha.iter().filter(|&&a| a > 0.05 && a < 0.95).count();
            assert!(edge >= 8, "{name}: {edge} pixels of the silhouette partly covered");
            assert!(!film.is_opaque());
            assert_eq!(go(), film, "{name}: the same film again");
        }
        // and on an opaque background every pixel is covered, the colour as before
        scene.set_transparent_background(false);
        let whitted = Whitted { max_depth: 3 };
        let mut film = Film::new(W, H);
        let no = AtomicBool::new(false);
        render_pass(&scene, &whitted, &s, &mut film, 0..64, Strata::Whole, &no, &|_, _| {});
        assert!(film.is_opaque());
    }
}

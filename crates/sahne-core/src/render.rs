//! Rendering: tiles of pixels, each pixel sample keyed by (seed, pixel, sample), so that the
//! image is bit-identical at any thread count, tile size or tile order.

use std::ops::Range;
use std::sync::atomic::{AtomicBool, Ordering};

use glam::Vec2;

use crate::film::{Film, Image, Tile};
use crate::geometry::Ray;
use crate::integrator::{Integrator, RayStats};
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
    let mut stats = RayStats::default();
    let mut sums = Vec::with_capacity(tile.area());
    for y in tile.y0..tile.y1 {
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
/// `cancel` becomes true, the remaining tiles are skipped and `None` is returned.
pub fn render(
    scene: &Scene,
    integrator: &impl Integrator,
    settings: &RenderSettings,
    cancel: &AtomicBool,
    on_tile: &(dyn Fn(&TileOutput) + Sync),
) -> Option<(Image, RenderStats)> {
    let tiles = Tile::grid(settings.width, settings.height, settings.tile_size);
    let work = |tile: &Tile| {
        if cancel.load(Ordering::Relaxed) {
            return None;
        }
        let out = render_tile(scene, integrator, settings, *tile, 0..settings.samples);
        on_tile(&out);
        Some(out)
    };
    #[cfg(feature = "parallel")]
    let outputs: Vec<Option<TileOutput>> = {
        use rayon::prelude::*;
        tiles.par_iter().map(work).collect()
    };
    #[cfg(not(feature = "parallel"))]
    let outputs: Vec<Option<TileOutput>> = tiles.iter().map(work).collect();
    let mut film = Film::new(settings.width, settings.height);
    let mut stats = RenderStats::default();
    for out in outputs {
        let out = out?;
        film.add_tile(&out.tile, &out.sums, out.samples);
        stats.rays += out.stats.rays;
        stats.tiles += 1;
    }
    if cancel.load(Ordering::Relaxed) {
        return None;
    }
    Some((film.image(), stats))
}

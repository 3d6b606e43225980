//! Sahne in the browser. Each Web Worker of the page holds one [`Renderer`]: a scene loaded from
//! its text and the files sent with it, which renders any tile it is handed and answers which
//! object lies under a pixel. No clocks and no threads: the page times and schedules the work.
//!
//! From JavaScript (after `wasm-bindgen --target web`):
//!
//! ```js
//! import init, { Renderer, srgb8Thresholds } from './pkg/sahne_wasm.js';
//! await init();
//! const r = new Renderer(text, 'toml', { 'meshes/bunny.obj': bytes }, 'bunny.toml',
//!     { width: 160 });
//! const sums = r.renderTile(r.width(), r.height(), r.samples(), 0, 0, 64, 64, 0, 1);
//! // sums: Float32Array of 64 * 64 * r.sumStride() floats: the linear RGB sums of sample 0 of
//! // every pixel (and, in a scene with a shadow catcher, the catcher's sums after each)
//! ```
//!
//! The same calls work natively on the rlib, which the unit tests use:
//!
//! ```
//! let text = "version = 1\n[render]\nwidth = 8\nheight = 6\n\
//!     [[objects]]\ntype = \"sphere\"\ncenter = [0, 0, -3]\nradius = 1\n\
//!     [[lights]]\ntype = \"point\"\nposition = [0, 5, 0]\n";
//! let mut r = sahne_wasm::Renderer::load(text, "toml", Default::default(), "a.toml",
//!     &Default::default()).unwrap();
//! let sums = r.render_tile_sums(8, 6, 1, 0, 0, 8, 6, 0, 1).unwrap();
//! assert_eq!(sums.len(), 8 * 6 * 3);
//! assert_eq!(r.pick(4.0, 3.0), 0);
//! ```
#![deny(missing_docs)]

mod animation;
mod assets;
mod convert;
mod display;
mod model;
mod overrides;
mod page;
mod pick;
mod pixels;
mod pov;
mod srgb;

use std::ops::Range;
use std::sync::atomic::AtomicBool;

use sahne_core::camera::Camera;
use sahne_core::film::tone::Display;
use sahne_core::film::{relative_variance, Tile, TileSums};
use sahne_core::integrator::{
    sampled_path_json, CatcherSample, IntegratorKind, PathTracer, RayStats, Whitted,
    WhittedOptions, WhittedWith,
};
use sahne_core::math::{Rgb, Vec2, Vec3};
use sahne_core::raytree::json::node_json;
use sahne_core::render::{
    pixel_sample, render_onto, render_tile_layers, Passes, RenderSettings, Strata,
};
use sahne_core::scene::Scene;
use sahne_io::{AssetResolver, MemoryResolver};
use wasm_bindgen::prelude::*;

pub use animation::AnimationKey;
pub use model::{ModelFile, ModelOptions};
pub use pick::{surface_string, PartHit, VISIBLE_TOLERANCE};
pub use pov::{pov_to_scene, PovScene};
pub use sahne_scene::View;
pub use sahne_scene::{Format, Overrides, SceneSummary};

/// Installs the panic hook, so that a bug shows its message in the console instead of
/// `RuntimeError: unreachable`.
#[wasm_bindgen(start)]
pub fn start() {
    #[cfg(feature = "console_error_panic_hook")]
    console_error_panic_hook::set_once();
}

/// The format `format` names (`"toml"`, `"json"` or a file name).
fn format_of(format: &str) -> Result<Format, String> {
    Format::from_name(format)
        .ok_or_else(|| format!("unknown scene format `{format}`: expected `toml` or `json`"))
}

/// A loaded scene, ready to render tiles. The camera can be moved (orbit, zoom, pan) and the
/// image resized without rebuilding the BVH.
#[wasm_bindgen]
pub struct Renderer {
    scene: Scene,
    integrator: IntegratorKind,
    settings: RenderSettings,
    /// The camera as the scene built it, and the size it was built for.
    built_camera: Camera,
    built_size: (u32, u32),
    /// The file's camera keys, and the page's view (`None`: the file's camera).
    file_view: View,
    view: Option<View>,
    /// What `scene.camera()` was made for: view and image size.
    current: (Option<View>, u32, u32),
    last_rays: u64,
    /// The terms traced and the depth limit of the lesson mode (`None`: the scene's own).
    terms: WhittedOptions,
    lesson_depth: Option<u32>,
    /// The lesson mode's path traced steps: the path tracer at this depth limit instead of the
    /// terms (`None`: the terms, or the scene's own integrator).
    lesson_path_depth: Option<u32>,
    /// Which layer tiles render: 0 the picture, else an index into [`Renderer::layer_names`].
    layer: u32,
    /// Exposure and tone map of the 8-bit picture (`render.exposure`, `render.tone_map`).
    display: Display,
    /// The squared sample luminances summed per pixel by the last tile (the film's squares, for
    /// the error estimate), in tile row order; zeros for a layer.
    squares: Vec<f32>,
    /// What the scene holds, counted as `sahne check` counts it.
    summary: SceneSummary,
    /// Floats a pixel of the page's film ([`pixels`]): 3, or 13 with a shadow catcher.
    stride: usize,
    /// The model's parts by the scene's triangles, in a studio made from a [`ModelFile`].
    parts: Option<pick::PartMap>,
}

impl Renderer {
    /// Loads a scene from its text (`format`: `toml`, `json` or a file name), with the files it
    /// refers to. `file` names the scene in error messages, and `overrides` replace `[render]`
    /// keys as the CLI's options do. The error is the text the CLI prints.
    pub fn load(
        text: &str,
        format: &str,
        assets: MemoryResolver,
        file: &str,
        overrides: &Overrides,
    ) -> Result<Renderer, String> {
        let desc = sahne_scene::parse_with_overrides(
            text,
            format_of(format)?,
            file,
            overrides,
            sahne_scene::OverrideSource::Js,
            &sahne_io::Limits::DEFAULT,
        )
        .map_err(|e| e.to_string())?;
        Renderer::from_desc(desc, &assets, file, &sahne_scene::Models::new())
    }

    /// Builds a parsed scene description, with glTF `models` read already (a studio's model);
    /// its other files come from `assets`.
    pub fn from_desc(
        desc: sahne_scene::SceneDesc,
        assets: &dyn AssetResolver,
        file: &str,
        models: &sahne_scene::Models,
    ) -> Result<Renderer, String> {
        Renderer::from_desc_with(desc, assets, file, models, false)
    }

    /// As [`Renderer::from_desc`]; with `quick`, the BVH is built the quick way
    /// (`sahne_scene::build_quick_with`: the same pictures, for a first preview).
    pub fn from_desc_with(
        desc: sahne_scene::SceneDesc,
        assets: &dyn AssetResolver,
        file: &str,
        models: &sahne_scene::Models,
        quick: bool,
    ) -> Result<Renderer, String> {
        let file_view = View::from_desc(&desc.camera);
        let (built, summary) = sahne_scene::build_summarized(
            desc,
            assets,
            file,
            models,
            quick,
            &sahne_io::Limits::DEFAULT,
        )
        .map_err(|e| e.to_string())?;
        let settings = built.settings;
        let display = built.display;
        let built_camera = built.scene.camera().clone();
        let size = (settings.width, settings.height);
        let stride =
            if built.scene.has_shadow_catcher() { pixels::WITH_CATCHER } else { pixels::PLAIN };
        Ok(Renderer {
            stride,
            scene: built.scene,
            integrator: built.integrator,
            settings,
            built_camera,
            built_size: size,
            file_view,
            view: None,
            current: (None, size.0, size.1),
            last_rays: 0,
            terms: WhittedOptions::default(),
            lesson_depth: None,
            lesson_path_depth: None,
            layer: 0,
            display,
            squares: Vec::new(),
            summary,
            parts: None,
        })
    }

    /// Makes `scene.camera()` the camera of the current view for a `width x height` image.
    fn use_camera(&mut self, width: u32, height: u32) -> Result<(), String> {
        let key = (self.view, width, height);
        if key == self.current {
            return Ok(());
        }
        let camera = if self.view.is_none() && (width, height) == self.built_size {
            self.built_camera.clone()
        } else {
            self.view.unwrap_or(self.file_view).camera(width, height)?
        };
        self.scene.set_camera(camera);
        self.current = key;
        Ok(())
    }

    /// The linear RGB sums (3 floats per pixel, tile rows from the top) of samples
    /// `sample_start..sample_end` of `total` for the pixels `[x0, x1) x [y0, y1)` of the image
    /// rendered at `width x height`. `total` decides the jitter pattern: 1 takes pixel centres.
    pub fn render_tile_sums(
        &mut self,
        width: u32,
        height: u32,
        total: u32,
        x0: u32,
        y0: u32,
        x1: u32,
        y1: u32,
        sample_start: u32,
        sample_end: u32,
    ) -> Result<Vec<f32>, String> {
        let tile = Tile { x0, y0, x1, y1 };
        self.tile_sums(width, height, total, tile, sample_start..sample_end, None)
    }

    /// As [`Renderer::render_tile_sums`], continuing the tile's running `sums` (3 floats a
    /// pixel) and `squares` (1) of samples `0..sample_start`: the result holds samples
    /// `0..sample_end`, the same f32 additions as one pass from sample 0, so that a page that
    /// hands each tile's sums back for its next pass ends in the CLI's image to the bit. For a
    /// layer the pass's sums are added to `sums`.
    pub fn continue_tile_sums(
        &mut self,
        width: u32,
        height: u32,
        total: u32,
        tile: Tile,
        samples: Range<u32>,
        sums: &[f32],
        squares: &[f32],
    ) -> Result<Vec<f32>, String> {
        self.tile_sums(width, height, total, tile, samples, Some((sums, squares)))
    }

    fn tile_sums(
        &mut self,
        width: u32,
        height: u32,
        total: u32,
        tile: Tile,
        samples: Range<u32>,
        before: Option<(&[f32], &[f32])>,
    ) -> Result<Vec<f32>, String> {
        let Tile { x0, y0, x1, y1 } = tile;
        let (sample_start, sample_end) = (samples.start, samples.end);
        if width == 0 || height == 0 || x0 >= x1 || y0 >= y1 || x1 > width || y1 > height {
            return Err(format!(
                "tile [{x0}, {x1}) x [{y0}, {y1}) does not fit an image of {width}x{height}"
            ));
        }
        if sample_start >= sample_end || total == 0 {
            return Err(format!("empty sample range {sample_start}..{sample_end} of {total}"));
        }
        if let Some((sums, squares)) = before {
            if sums.len() != self.stride * tile.area() || squares.len() != tile.area() {
                return Err(format!(
                    "{} sums and {} squares do not fit a tile of {} pixels",
                    sums.len(),
                    squares.len(),
                    tile.area()
                ));
            }
        }
        self.use_camera(width, height)?;
        let settings = RenderSettings { width, height, samples: total, ..self.settings };
        if self.layer > 0 {
            let mut sums = Vec::with_capacity(self.stride * tile.area());
            for c in self.layer_sums(&settings, tile, samples).chunks_exact(3) {
                pixels::write(&mut sums, Rgb::new(c[0], c[1], c[2]), None, self.stride);
            }
            if let Some((before, _)) = before {
                sums.iter_mut().zip(before).for_each(|(s, b)| *s += b);
            }
            self.squares = vec![0.0; tile.area()];
            return Ok(sums);
        }
        // the core film's tile sums, continued from `before` (or begun at `sample_start`: the
        // pass's own sums): the same additions as `render_tile`, and the squares of the error
        // estimate come with them
        let mut out = TileSums { samples: sample_start, ..TileSums::new(tile) };
        if let Some((sums, squares)) = before {
            let mut catcher = Vec::new();
            for (o, px) in out.sums.iter_mut().zip(sums.chunks_exact(self.stride)) {
                let (sum, c) = pixels::read(px);
                *o = sum;
                catcher.extend(c);
            }
            // the catcher's sums go on only where a sample met it (else the film's are empty)
            if catcher.iter().any(|c| *c != CatcherSample::default()) {
                out.catcher = catcher;
            }
            out.squares.copy_from_slice(squares);
        }
        let never = AtomicBool::new(false);
        let plain = self.terms == WhittedOptions::default() && self.lesson_depth.is_none();
        // the lesson's terms are Whitted's: a path traced scene shows them with the Whitted
        // integrator (the page says so), never the path tracer's picture under a lesson title
        let stats = if let Some(max_depth) = self.lesson_path_depth {
            let pt = match self.integrator {
                IntegratorKind::Path(p) => PathTracer { max_depth, ..p },
                IntegratorKind::Whitted(_) => PathTracer::new(max_depth),
            };
            render_onto(&self.scene, &pt, &settings, &mut out, samples, Strata::Whole, &never)
        } else if plain {
            render_onto(
                &self.scene,
                &self.integrator,
                &settings,
                &mut out,
                samples,
                Strata::Whole,
                &never,
            )
        } else {
            let whitted =
                Whitted { max_depth: self.lesson_depth.unwrap_or(self.integrator.max_depth()) };
            let integrator = WhittedWith { whitted, options: self.terms };
            render_onto(
                &self.scene,
                &integrator,
                &settings,
                &mut out,
                samples,
                Strata::Whole,
                &never,
            )
        };
        // never cancelled, so every row is done
        self.last_rays = stats.map_or(0, |s| s.rays);
        self.squares = out.squares;
        // the catcher's own sums go with the colour's, so that its shadow ratio is taken over
        // all of a pixel's samples, as the core's film takes it
        let mut flat = Vec::with_capacity(self.stride * out.sums.len());
        for (i, c) in out.sums.iter().enumerate() {
            pixels::write(&mut flat, *c, out.catcher.get(i), self.stride);
        }
        Ok(flat)
    }

    /// The closest hit under the film point `(x, y)` of the full-size image: hit point, object
    /// index and distance along the ray.
    pub fn hit(&mut self, x: f32, y: f32) -> Option<(Vec3, u32, f32)> {
        self.use_camera(self.settings.width, self.settings.height).ok()?;
        let ray = self.scene.camera().generate_ray(Vec2::new(x, y), Vec2::splat(0.5));
        let hit = self.scene.intersect(&ray, f32::INFINITY)?;
        Some((ray.at(hit.t), self.scene.primitive(hit.prim).object, hit.t))
    }
}

impl Renderer {
    /// The names of the layers: `beauty` (the picture), `ambient` (with emission), `light-N`
    /// per light, `reflection`, `refraction`, `background` and `depth` (the ray tree's depth
    /// over `max_depth`, grey), as `sahne render --layers` writes them.
    pub fn layer_names(&self) -> Vec<String> {
        sahne_core::integrator::layer_names(self.scene.lights().len())
    }

    /// The sums of layer `self.layer` over `samples` for the pixels of `tile`.
    fn layer_sums(
        &mut self,
        settings: &RenderSettings,
        tile: Tile,
        samples: Range<u32>,
    ) -> Vec<f32> {
        let whitted = Whitted { max_depth: self.integrator.max_depth() };
        let (sums, stats) = render_tile_layers(&self.scene, &whitted, settings, tile, samples);
        self.last_rays = stats.rays;
        let (k, max_depth) = (self.layer as usize, self.integrator.max_depth());
        sums.iter().flat_map(|l| l.layer(k, max_depth).to_array()).collect()
    }

    /// The ray tree of sample `sample` of pixel `(x, y)` of the full-size image in the current
    /// view, as `sahne raytree --json` prints it (the same object, compact); for a path traced
    /// scene the sampled path (`integrator: "path"`, see
    /// `sahne_core::integrator::sampled_path_json`).
    pub fn ray_tree_json(&mut self, x: u32, y: u32, sample: u32) -> Result<String, String> {
        let s = self.settings;
        if x >= s.width || y >= s.height {
            return Err(format!("pixel ({x}, {y}) is outside the {}x{} image", s.width, s.height));
        }
        if sample >= s.samples {
            return Err(format!("sample {sample} but the pixel has {} samples", s.samples));
        }
        self.use_camera(s.width, s.height)?;
        let (ray, mut rng) = pixel_sample(&self.scene, &s, x, y, sample);
        let whitted = match &self.integrator {
            IntegratorKind::Whitted(w) => w,
            IntegratorKind::Path(pt) => {
                // the film's own sample, as `sahne raytree --json` prints it
                let path = pt.trace_path(&self.scene, ray, &mut rng, &mut RayStats::default());
                return Ok(sampled_path_json(&self.scene, &path).to_string());
            }
        };
        let (_, root) = whitted.trace_tree(&self.scene, ray, &mut rng, &mut RayStats::default());
        Ok(node_json(&self.scene, &root).to_string())
    }
}

#[wasm_bindgen]
impl Renderer {
    /// The ray tree of sample `sample` of pixel `(x, y)` (integer pixel of the full-size image,
    /// in the current view) as JSON text in the shape of `sahne raytree --json`: every node has
    /// `kind`, `depth`, `origin`, `direction`, `hit`, `weight`, `color`, `local`, `shadow` and
    /// `children`. For a path traced scene, the sampled path instead: `integrator` ("path"),
    /// `origin`, `direction`, `radiance`, `vertices` (each with `point`, `throughput`,
    /// `emission`, `light`, `bsdf`, `roulette`) and `end`. Throws for a pixel or sample outside
    /// the image.
    #[wasm_bindgen(js_name = rayTree)]
    pub fn ray_tree(&mut self, x: u32, y: u32, sample: u32) -> Result<String, JsError> {
        self.ray_tree_json(x, y, sample).map_err(|e| JsError::new(&e))
    }

    /// The world segment `a`-`b` (6 numbers) projected into the full-size image of the current
    /// view: `[x0, y0, x1, y1]` in pixels, clipped where it passes behind the camera, or
    /// `undefined` when it lies wholly behind.
    #[wasm_bindgen(js_name = projectSegment)]
    pub fn project_segment(&mut self, seg: &[f32]) -> Option<Vec<f32>> {
        if seg.len() != 6 || seg.iter().any(|v| !v.is_finite()) {
            return None;
        }
        self.use_camera(self.settings.width, self.settings.height).ok()?;
        let a = Vec3::new(seg[0], seg[1], seg[2]);
        let b = Vec3::new(seg[3], seg[4], seg[5]);
        let (p, q) = self.scene.camera().project_segment(a, b)?;
        Some(vec![p.x, p.y, q.x, q.y])
    }

    /// Loads a scene: `format` is `"toml"`, `"json"` or a file name; `assets` a `Map` or object
    /// from the paths the scene refers to (meshes, textures) to `Uint8Array`s; `file` (optional)
    /// names the scene in messages; `overrides` (optional) is an object with any of `width`,
    /// `height`, `samples`, `max_depth`, `seed`, like the CLI's options. Throws an `Error` whose
    /// message is the CLI's text.
    #[wasm_bindgen(constructor)]
    pub fn new(
        text: &str,
        format: &str,
        assets: JsValue,
        file: Option<String>,
        overrides: JsValue,
    ) -> Result<Renderer, JsError> {
        let files = assets::from_js(&assets).map_err(|e| JsError::new(&e))?;
        let overrides = overrides::from_js(&overrides).map_err(|e| JsError::new(&e))?;
        let fmt = format_of(format).map_err(|e| JsError::new(&e))?;
        let file = file.unwrap_or_else(|| fmt.default_file().to_string());
        Renderer::load(text, format, files, &file, &overrides).map_err(|e| JsError::new(&e))
    }

    /// Image width in pixels (the file's `render.width`, or its override).
    pub fn width(&self) -> u32 {
        self.settings.width
    }

    /// Image height in pixels.
    pub fn height(&self) -> u32 {
        self.settings.height
    }

    /// Samples per pixel of the final image.
    pub fn samples(&self) -> u32 {
        self.settings.samples
    }

    /// See [`Renderer::render_tile_sums`]: a `Float32Array` of 3 linear sums per pixel.
    #[wasm_bindgen(js_name = renderTile)]
    pub fn render_tile(
        &mut self,
        width: u32,
        height: u32,
        total: u32,
        x0: u32,
        y0: u32,
        x1: u32,
        y1: u32,
        sample_start: u32,
        sample_end: u32,
    ) -> Result<Vec<f32>, JsError> {
        self.render_tile_sums(width, height, total, x0, y0, x1, y1, sample_start, sample_end)
            .map_err(|e| JsError::new(&e))
    }

    /// See [`Renderer::continue_tile_sums`]: the tile's running sums (`Float32Array`, 3 a pixel)
    /// and squares (1 a pixel) of samples `0..sample_start` continued to `sample_end`.
    #[wasm_bindgen(js_name = continueTile)]
    pub fn continue_tile(
        &mut self,
        width: u32,
        height: u32,
        total: u32,
        x0: u32,
        y0: u32,
        x1: u32,
        y1: u32,
        sample_start: u32,
        sample_end: u32,
        sums: &[f32],
        squares: &[f32],
    ) -> Result<Vec<f32>, JsError> {
        let tile = Tile { x0, y0, x1, y1 };
        self.continue_tile_sums(width, height, total, tile, sample_start..sample_end, sums, squares)
            .map_err(|e| JsError::new(&e))
    }

    /// Which terms of the Whitted sum the next tiles trace (the lesson mode): `flat` (the
    /// surface colour, unlit), `local` (ambient, emission, direct light), `shadows`,
    /// `reflection`, `refraction`; `max_depth` 0 keeps the scene's depth limit. All on with 0
    /// is the normal render. `one_sample_per_light` (optional, default false) takes each area
    /// light as one point at its centre (`WhittedOptions::one_sample_per_light`: a cheap
    /// preview).
    #[wasm_bindgen(js_name = setTerms)]
    pub fn set_terms(
        &mut self,
        flat: bool,
        local: bool,
        shadows: bool,
        reflection: bool,
        refraction: bool,
        max_depth: u32,
        one_sample_per_light: Option<bool>,
    ) {
        let one_sample_per_light = one_sample_per_light.unwrap_or(false);
        self.terms =
            WhittedOptions { flat, local, shadows, reflection, refraction, one_sample_per_light };
        self.lesson_depth = (max_depth > 0).then_some(max_depth);
    }

    /// The lesson mode's path traced steps: the next tiles are path traced with depth limit
    /// `max_depth` (the format's counting: 1 is direct light only, 2 one bounce more), whatever
    /// `setTerms` said; 0 goes back to the terms (and the scene's own integrator).
    #[wasm_bindgen(js_name = setPathDepth)]
    pub fn set_path_depth(&mut self, max_depth: u32) {
        self.lesson_path_depth = (max_depth > 0).then_some(max_depth);
    }

    /// Which layer the next tiles render: an index into `layerNames()` (0: the picture).
    #[wasm_bindgen(js_name = setLayer)]
    pub fn set_layer(&mut self, layer: u32) {
        self.layer = layer.min(self.layer_names().len() as u32 - 1);
    }

    /// The layers' names as a JSON array (see `sahne render --layers`): `beauty`, `ambient`,
    /// `light-0`..., `reflection`, `refraction`, `background`, `depth`.
    #[wasm_bindgen(js_name = layerNames)]
    pub fn layer_names_json(&self) -> String {
        serde_json::Value::from(self.layer_names()).to_string()
    }

    /// The scene's depth limit of the ray tree (`render.max_depth`, or its override).
    #[wasm_bindgen(js_name = maxDepth)]
    pub fn max_depth(&self) -> u32 {
        self.integrator.max_depth()
    }

    /// The sums of the squared luminance of each pixel's samples in the last `renderTile` call
    /// (one float a pixel, tile rows from the top; the core film's squares, `TileSums::squares`):
    /// with the sums they give the film's error estimate (`relativeError`). Zeros for a layer.
    #[wasm_bindgen(js_name = lastSquares)]
    pub fn last_squares(&self) -> Vec<f32> {
        self.squares.clone()
    }

    /// The 8-bit sRGB RGBA pixels of `sums` (3 linear floats a pixel, `samples` samples each)
    /// as the CLI's PNG shows them: the mean through the scene's exposure and tone map, then
    /// `Rgb::to_srgb8`. The same bytes as `srgb8Rgba` when the display is the identity.
    #[wasm_bindgen(js_name = displayRgba)]
    pub fn display_rgba(&self, sums: &[f32], samples: u32) -> Vec<u8> {
        display::rgba(sums, self.stride, samples, &self.display)
    }

    /// Floats a pixel in the sums that `renderTile` and `continueTile` return and take: 3 (the
    /// colour), or 13 in a scene with a shadow catcher (the catcher's own sums after them, so
    /// that its shadow ratio is taken over all of a pixel's samples, as the CLI's film takes
    /// it). `displayRgbaCounts` and `relativeError` read either from the arrays' lengths.
    #[wasm_bindgen(js_name = sumStride)]
    pub fn sum_stride(&self) -> u32 {
        self.stride as u32
    }

    /// The scene's `render.exposure`, stops.
    pub fn exposure(&self) -> f32 {
        self.display.exposure
    }

    /// The scene's `render.tone_map`: `none`, `aces` or `neutral`.
    #[wasm_bindgen(js_name = toneMap)]
    pub fn tone_map(&self) -> String {
        display::tone_map_name(self.display.tone_map).into()
    }

    /// The integrator the scene renders with: `whitted` or `path`. Lesson mode, layers and the
    /// ray tree show the Whitted integrator only.
    #[wasm_bindgen(js_name = integratorName)]
    pub fn integrator_name(&self) -> String {
        if self.integrator.whitted().is_some() { "whitted" } else { "path" }.into()
    }

    /// Rays cast by the last `renderTile` call.
    #[wasm_bindgen(js_name = lastRays)]
    pub fn last_rays(&self) -> f64 {
        self.last_rays as f64
    }

    /// Moves the camera: 12 numbers, `[position, look_at, up, fov (degrees), aperture,
    /// focus_distance]`. Only the camera is rebuilt. Throws on a degenerate view.
    #[wasm_bindgen(js_name = setView)]
    pub fn set_view(&mut self, view: &[f32]) -> Result<(), JsError> {
        let v =
            View::from_array(view).ok_or_else(|| JsError::new("a view is 12 finite numbers"))?;
        v.camera(self.settings.width, self.settings.height).map_err(|e| JsError::new(&e))?;
        self.view = Some(v);
        Ok(())
    }

    /// The same as `setView`, under the name of `Scene::set_camera`.
    #[wasm_bindgen(js_name = setCamera)]
    pub fn set_camera(&mut self, view: &[f32]) -> Result<(), JsError> {
        self.set_view(view)
    }

    /// Back to the scene file's own camera.
    #[wasm_bindgen(js_name = resetView)]
    pub fn reset_view(&mut self) {
        self.view = None;
    }

    /// The current view as 12 numbers (see `setView`); the file's camera until one is set.
    pub fn view(&self) -> Vec<f32> {
        self.view.unwrap_or(self.file_view).to_array()
    }

    /// The file's camera as 12 numbers.
    #[wasm_bindgen(js_name = fileView)]
    pub fn file_view(&self) -> Vec<f32> {
        self.file_view.to_array()
    }

    /// Index (in the file's `objects`) of the object under pixel position `(x, y)` of the
    /// full-size image (continuous coordinates: the centre of pixel (i, j) is (i + 0.5,
    /// j + 0.5)), or -1 where the ray hits nothing.
    pub fn pick(&mut self, x: f32, y: f32) -> i32 {
        self.hit(x, y).map_or(-1, |(_, object, _)| object as i32)
    }

    /// `[x, y, z, object, t]` of the closest hit under `(x, y)`, or `undefined`.
    #[wasm_bindgen(js_name = hitPoint)]
    pub fn hit_point(&mut self, x: f32, y: f32) -> Option<Vec<f32>> {
        self.hit(x, y).map(|(p, object, t)| vec![p.x, p.y, p.z, object as f32, t])
    }

    /// Number of objects in the file.
    #[wasm_bindgen(js_name = objectCount)]
    pub fn object_count(&self) -> u32 {
        self.scene.objects().len() as u32
    }

    /// Number of primitives (a mesh counts one per triangle).
    #[wasm_bindgen(js_name = primitiveCount)]
    pub fn primitive_count(&self) -> u32 {
        self.scene.primitive_count() as u32
    }

    /// What the scene holds, as JSON text: `sahne_scene::SceneSummary` (objects, kinds,
    /// triangles, primitives, planes, materials, lights, textures, environment, integrator,
    /// width, height, samples, max_depth, seed, bounds), counted as `sahne check` and
    /// `/api/check` count it.
    #[wasm_bindgen(js_name = summary)]
    pub fn summary_json(&self) -> String {
        serde_json::to_string(&self.summary).unwrap_or_default()
    }
}

/// Checks a scene's syntax and keys without building it (no assets needed). Throws the CLI's
/// message.
#[wasm_bindgen(js_name = checkScene)]
pub fn check_scene(text: &str, format: &str, file: Option<String>) -> Result<(), JsError> {
    let fmt = format_of(format).map_err(|e| JsError::new(&e))?;
    let file = file.unwrap_or_else(|| fmt.default_file().to_string());
    sahne_scene::parse(text, fmt, &file).map(|_| ()).map_err(|e| JsError::new(&e.to_string()))
}

/// The format of a scene: `"toml"` or `"json"`, from `name` (a file name, or `"toml"` or
/// `"json"`) when it says, else from the text (`{` first: JSON). The page asks this instead of
/// guessing, so that it decides as the CLI and the server do.
#[wasm_bindgen(js_name = sceneFormat)]
pub fn scene_format(name: Option<String>, text: &str) -> String {
    Format::detect(None, name.as_deref(), text).name().to_string()
}

/// The scene document as JSON text with the same keys (TOML is converted, JSON normalised):
/// what the editor keeps and edits.
#[wasm_bindgen(js_name = sceneToJson)]
pub fn scene_to_json(text: &str, format: &str) -> Result<String, JsError> {
    let fmt = format_of(format).map_err(|e| JsError::new(&e))?;
    convert::to_json_value(text, fmt).map(|v| v.to_string()).map_err(|e| JsError::new(&e))
}

/// A POV-Ray scene (`text`, named `file`) converted into a scene document: JSON text
/// `{"toml": "...", "warnings": [{"message", "file", "line", "column", "text"}]}`. Includes
/// come from `files` only (a `Map` or object from relative path to bytes or text). Throws the
/// reader's located message (`file:line:column: message`).
#[wasm_bindgen(js_name = povToScene)]
pub fn pov_to_scene_js(text: &str, file: &str, files: JsValue) -> Result<String, JsError> {
    let files = assets::entries(&files).map_err(|e| JsError::new(&e))?;
    pov::pov_to_scene(text, file, files)
        .map(|s| s.to_json().to_string())
        .map_err(|e| JsError::new(&e))
}

/// The 8-bit sRGB RGBA pixels (alpha 255) of linear `sums` (3 floats a pixel, as `renderTile`
/// returns them) of `samples` samples each: every sum divided by `samples`, then encoded as the
/// CLI's PNG is (`Film::image`, `Rgb::to_srgb8`). A worker encodes a pass's first tiles with it,
/// so the page's main thread only copies bytes.
#[wasm_bindgen(js_name = srgb8Rgba)]
pub fn srgb8_rgba(sums: &[f32], samples: u32, stride: Option<u32>) -> Vec<u8> {
    match stride.unwrap_or(3) as usize {
        pixels::WITH_CATCHER => {
            display::rgba(sums, pixels::WITH_CATCHER, samples, &Display::default())
        }
        _ => srgb::rgba(sums, samples),
    }
}

/// [`Renderer::display_rgba`] with a sample count per pixel (`counts`, a `Uint32Array`; a
/// pixel without samples is black) and the display given: `exposure` in stops, `tone_map`
/// `none`, `aces` or `neutral`. The page encodes its accumulated pixels with it when the scene's
/// display is not the identity. Throws for an unknown tone map.
#[wasm_bindgen(js_name = displayRgbaCounts)]
pub fn display_rgba_counts(
    sums: &[f32],
    counts: &[u32],
    exposure: f32,
    tone_map: &str,
) -> Result<Vec<u8>, JsError> {
    let tone_map = display::tone_map_of(tone_map)
        .ok_or_else(|| JsError::new(&format!("unknown tone map `{tone_map}`")))?;
    let stride = pixels::stride_of(sums.len(), counts.len()).unwrap_or(pixels::PLAIN);
    Ok(display::rgba_counts(sums, stride, counts, &Display { exposure, tone_map }))
}

/// The samples per pixel after each pass of a render of `total` samples: the core's one pass
/// schedule (`render::Passes`), `1, 2, 4, 8, 16, 32, 48, ...`, ending at `total`.
#[wasm_bindgen(js_name = passEnds)]
pub fn pass_ends(total: u32) -> Vec<u32> {
    Passes::new(total).ends()
}

/// The film's estimated relative error (`Film::relative_error`: about 0.02 reads as 2 %) of
/// the pixels' `sums` (3 floats a pixel), `squares` (1) and sample `counts` (1), summed in
/// pixel order. `undefined` while a pixel has fewer than 2 samples, or when the lengths
/// disagree.
#[wasm_bindgen(js_name = relativeError)]
pub fn relative_error(sums: &[f32], squares: &[f32], counts: &[u32]) -> Option<f64> {
    relative_error_of(sums, squares, counts)
}

fn relative_error_of(sums: &[f32], squares: &[f32], counts: &[u32]) -> Option<f64> {
    let stride = pixels::stride_of(sums.len(), counts.len())?;
    if counts.is_empty() || squares.len() != counts.len() {
        return None;
    }
    let mut total = 0.0;
    for ((px, &q), &n) in sums.chunks_exact(stride).zip(squares).zip(counts) {
        total += relative_variance(pixels::estimate_sum(px), q, n)?;
    }
    Some((total / counts.len() as f64).sqrt())
}

/// `t[v]` (v = 0..=255): the smallest linear value that 8-bit sRGB encodes to at least `v`, as
/// `Rgb::to_srgb8` does; the page encodes its accumulated pixels with it.
#[wasm_bindgen(js_name = srgb8Thresholds)]
pub fn srgb8_thresholds() -> Vec<f32> {
    srgb::thresholds()
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = "version = 1\n[render]\nwidth = 16\nheight = 12\n\
        [camera]\nposition = [0, 0, 4]\nlook_at = [0, 0, 0]\n\
        [[objects]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1\n\
        [[lights]]\ntype = \"point\"\nposition = [0, 5, 5]\n";

    fn load() -> Renderer {
        Renderer::load(SCENE, "toml", MemoryResolver::new(), "t.toml", &Overrides::default())
            .unwrap()
    }

    #[test]
    fn a_view_equal_to_the_file_camera_renders_the_same_pixels() {
        let mut r = load();
        let a = r.render_tile_sums(16, 12, 1, 0, 0, 16, 12, 0, 1).unwrap();
        r.view = Some(r.file_view);
        let b = r.render_tile_sums(16, 12, 1, 0, 0, 16, 12, 0, 1).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn pick_finds_the_sphere_in_the_middle_and_nothing_in_the_corner() {
        let mut r = load();
        assert_eq!(r.pick(8.0, 6.0), 0);
        assert_eq!(r.pick(0.5, 0.5), -1);
        let (p, _, t) = r.hit(8.0, 6.0).unwrap();
        assert!((p.z - 1.0).abs() < 1e-3 && (t - 3.0).abs() < 1e-3, "{p} {t}");
    }

    #[test]
    fn moving_the_view_changes_the_picture_and_resetting_restores_it() {
        let mut r = load();
        let a = r.render_tile_sums(16, 12, 1, 0, 0, 16, 12, 0, 1).unwrap();
        let mut v = r.file_view;
        v.position = Vec3::new(2.0, 0.0, 4.0);
        r.view = Some(v);
        let b = r.render_tile_sums(16, 12, 1, 0, 0, 16, 12, 0, 1).unwrap();
        assert_ne!(a, b);
        r.reset_view();
        assert_eq!(a, r.render_tile_sums(16, 12, 1, 0, 0, 16, 12, 0, 1).unwrap());
    }

    #[test]
    fn previews_render_at_any_size_and_bad_tiles_are_refused() {
        let mut r = load();
        assert_eq!(r.render_tile_sums(4, 3, 1, 0, 0, 4, 3, 0, 1).unwrap().len(), 36);
        assert!(r.render_tile_sums(16, 12, 1, 0, 0, 17, 12, 0, 1).is_err());
        assert!(r.render_tile_sums(16, 12, 1, 0, 0, 16, 12, 1, 1).is_err());
    }

    #[test]
    fn overrides_change_the_size_as_the_cli_options_do() {
        let o =
            Overrides { width: Some(8), height: Some(6), samples: Some(4), ..Overrides::default() };
        let mut r = Renderer::load(SCENE, "toml", MemoryResolver::new(), "t.toml", &o).unwrap();
        assert_eq!((r.width(), r.height(), r.samples()), (8, 6, 4));
        assert_eq!(r.pick(4.0, 3.0), 0);
    }

    #[test]
    fn an_out_of_range_override_is_named_by_its_key_in_the_pages_object() {
        let o = Overrides { samples: Some(0), ..Overrides::default() };
        let e = Renderer::load(SCENE, "toml", MemoryResolver::new(), "t.toml", &o).err();
        assert_eq!(e.as_deref(), Some("t.toml:overrides.samples: must be at least 1"));
    }

    #[test]
    fn the_summary_is_the_scene_crates_and_the_format_is_detected_as_elsewhere() {
        let r = load();
        let v: serde_json::Value = serde_json::from_str(&r.summary_json()).unwrap();
        assert_eq!(v["objects"], r.object_count());
        assert_eq!(v["integrator"], "whitted");
        assert_eq!(scene_format(Some("a.JSON".into()), ""), "json");
        assert_eq!(scene_format(None, " {\"version\": 1}"), "json");
        assert_eq!(scene_format(Some("untitled".into()), "version = 1"), "toml");
    }

    #[test]
    fn the_ray_tree_of_a_pixel_is_its_colour_in_a_one_sample_render() {
        let mut r = load();
        let sums = r.render_tile_sums(16, 12, 1, 0, 0, 16, 12, 0, 1).unwrap();
        for (x, y) in [(8, 6), (0, 0), (10, 4)] {
            let tree: serde_json::Value =
                serde_json::from_str(&r.ray_tree_json(x, y, 0).unwrap()).unwrap();
            assert_eq!(tree["kind"], "primary");
            let i = (y * 16 + x) as usize * 3;
            for c in 0..3 {
                assert_eq!(tree["color"][c].as_f64().unwrap() as f32, sums[i + c], "({x}, {y})");
            }
        }
        assert!(r.ray_tree_json(16, 0, 0).is_err());
        assert!(r.ray_tree_json(0, 0, 1).is_err());
        // the eye ray of the centre projects onto the centre pixel; behind the camera, nothing
        let seg = r.project_segment(&[0.0, 0.0, 3.0, 0.0, 0.0, 0.0]).unwrap();
        assert!((seg[2] - 8.0).abs() < 1e-3 && (seg[3] - 6.0).abs() < 1e-3, "{seg:?}");
        assert!(r.project_segment(&[0.0, 0.0, 5.0, 1.0, 0.0, 6.0]).is_none());
        let clipped = r.project_segment(&[0.0, 0.0, 0.0, 0.0, 0.0, 8.0]).unwrap();
        assert!(clipped.iter().all(|v| v.is_finite()), "{clipped:?}");
    }

    #[test]
    fn lesson_terms_change_the_picture_and_all_on_is_the_render() {
        let mut r = load();
        let full = r.render_tile_sums(16, 12, 1, 0, 0, 16, 12, 0, 1).unwrap();
        r.set_terms(true, false, false, false, false, 0, None);
        let flat = r.render_tile_sums(16, 12, 1, 0, 0, 16, 12, 0, 1).unwrap();
        assert_ne!(flat, full);
        // the sphere is white and unlit: exactly its colour
        let i = (6 * 16 + 8) * 3;
        assert_eq!(&flat[i..i + 3], &[1.0, 1.0, 1.0]);
        r.set_terms(false, true, true, true, true, 5, None);
        assert_eq!(r.render_tile_sums(16, 12, 1, 0, 0, 16, 12, 0, 1).unwrap(), full);
        r.set_terms(false, true, true, true, true, 0, None);
        assert_eq!(r.render_tile_sums(16, 12, 1, 0, 0, 16, 12, 0, 1).unwrap(), full);
    }

    #[test]
    fn layers_add_up_to_the_picture() {
        let mut r = load();
        let full = r.render_tile_sums(16, 12, 2, 0, 0, 16, 12, 0, 2).unwrap();
        let names = r.layer_names();
        assert_eq!(names.len(), 7, "{names:?}");
        let mut sum = vec![0f32; full.len()];
        for (i, name) in names.iter().enumerate() {
            r.set_layer(i as u32);
            let l = r.render_tile_sums(16, 12, 2, 0, 0, 16, 12, 0, 2).unwrap();
            if name == "beauty" {
                assert_eq!(l, full);
            } else if name != "depth" {
                sum.iter_mut().zip(&l).for_each(|(s, v)| *s += v);
            }
        }
        for (s, f) in sum.iter().zip(&full) {
            assert!((s - f).abs() <= 1e-5 * f.max(1.0), "{s} {f}");
        }
    }

    const PATH: &str = "version = 1\n[render]\nwidth = 16\nheight = 12\nsamples = 4\n\
        integrator = \"path\"\nexposure = 1\ntone_map = \"aces\"\n\
        [camera]\nposition = [0, 0, 4]\nlook_at = [0, 0, 0]\n\
        [environment]\ncolor = [0.5, 0.6, 0.7]\n\
        [[objects]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = 1\n\
        material = { model = \"pbr\", base_color = [0.8, 0.2, 0.2], roughness = 0.4 }\n";

    #[test]
    fn a_path_traced_tile_is_the_core_films_tile_with_its_squares() {
        let mut r =
            Renderer::load(PATH, "toml", MemoryResolver::new(), "p.toml", &Overrides::default())
                .unwrap();
        assert_eq!((r.integrator_name().as_str(), r.tone_map().as_str()), ("path", "aces"));
        assert_eq!(r.exposure(), 1.0);
        // the core film rendered by the CLI's pass schedule: the page's tiles must equal it
        let built = sahne_scene::build(
            sahne_scene::parse(PATH, sahne_scene::Format::Toml, "p.toml").unwrap(),
            &MemoryResolver::new(),
            "p.toml",
        )
        .unwrap();
        let tile = Tile { x0: 0, y0: 0, x1: 16, y1: 12 };
        let mut film = TileSums::new(tile);
        for range in Passes::new(4).ranges() {
            let never = AtomicBool::new(false);
            render_onto(
                &built.scene,
                &built.integrator,
                &built.settings,
                &mut film,
                range,
                Strata::Whole,
                &never,
            )
            .unwrap();
        }
        let sums = r.render_tile_sums(16, 12, 4, 0, 0, 16, 12, 0, 4).unwrap();
        let core: Vec<f32> = film.sums.iter().flat_map(|c| c.to_array()).collect();
        // one pass of 4 samples against 1 + 1 + 2: the same additions, in the same order
        assert_eq!(sums, core);
        assert_eq!(r.last_squares(), film.squares);
        assert!(film.squares.iter().any(|&q| q > 0.0));
        // the picture is the film through the scene's display, not the plain encoding
        let rgba = r.display_rgba(&sums, 4);
        let mut expected = Vec::new();
        for s in &film.sums {
            let [a, b, c] = built.display.apply(sahne_core::film::Film::mean(*s, 4)).to_srgb8();
            expected.extend_from_slice(&[a, b, c, 255]);
        }
        assert_eq!(rgba, expected);
        assert_ne!(rgba, srgb::rgba(&sums, 4));
        // the inspector's sampled paths of a pixel are the film's samples of it
        let (x, y) = (8, 6);
        let mut sum = [0f32; 3];
        for k in 0..4 {
            let v: serde_json::Value =
                serde_json::from_str(&r.ray_tree_json(x, y, k).unwrap()).unwrap();
            assert_eq!(v["integrator"], "path");
            assert!(!v["vertices"].as_array().unwrap().is_empty(), "the sphere is hit");
            for (c, s) in sum.iter_mut().enumerate() {
                *s += v["radiance"][c].as_f64().unwrap() as f32;
            }
        }
        let at = 3 * (y * 16 + x) as usize;
        assert_eq!(sum.as_slice(), &sums[at..at + 3]);
    }

    #[test]
    fn the_lessons_path_depth_renders_the_path_tracer_at_that_depth() {
        // the sphere on a floor: light bounces between them
        let text = format!(
            "{PATH}[[objects]]\ntype = \"plane\"\nnormal = [0, 1, 0]\npoint = [0, -1, 0]\n\
             material = {{ model = \"pbr\", base_color = [0.8, 0.8, 0.8], roughness = 0.9 }}\n"
        );
        let mut r =
            Renderer::load(&text, "toml", MemoryResolver::new(), "p.toml", &Overrides::default())
                .unwrap();
        let full = r.render_tile_sums(16, 12, 4, 0, 0, 16, 12, 0, 4).unwrap();
        // the lesson's Whitted terms are ignored while a path depth is set
        r.set_terms(true, false, false, false, false, 1, None);
        r.set_path_depth(r.max_depth());
        assert_eq!(r.render_tile_sums(16, 12, 4, 0, 0, 16, 12, 0, 4).unwrap(), full);
        r.set_path_depth(1);
        let direct = r.render_tile_sums(16, 12, 4, 0, 0, 16, 12, 0, 4).unwrap();
        // direct light only: no light from the floor on the sphere nor from the sphere on the
        // floor, so less light in all
        let total = |v: &[f32]| v.iter().map(|&x| x as f64).sum::<f64>();
        assert!(total(&direct) < 0.97 * total(&full), "{} {}", total(&direct), total(&full));
        r.set_path_depth(0);
        r.set_terms(false, true, true, true, true, 0, None);
        assert_eq!(r.render_tile_sums(16, 12, 4, 0, 0, 16, 12, 0, 4).unwrap(), full);
    }

    #[test]
    fn tiles_continued_pass_by_pass_end_in_the_one_pass_tile_to_the_bit() {
        let mut r =
            Renderer::load(PATH, "toml", MemoryResolver::new(), "p.toml", &Overrides::default())
                .unwrap();
        let tile = Tile { x0: 3, y0: 2, x1: 13, y1: 9 };
        let one = r.continue_tile_sums(16, 12, 8, tile, 0..8, &[0.0; 210], &[0.0; 70]).unwrap();
        let one_squares = r.last_squares();
        let (mut sums, mut squares) = (vec![0.0; 210], vec![0.0; 70]);
        let mut added = vec![0.0f32; 210];
        for range in Passes::new(8).ranges() {
            // the page's old way, each pass's own sums added: not the one-pass tile
            let pass = r.tile_sums(16, 12, 8, tile, range.clone(), None).unwrap();
            added.iter_mut().zip(&pass).for_each(|(a, p)| *a += p);
            sums = r.continue_tile_sums(16, 12, 8, tile, range, &sums, &squares).unwrap();
            squares = r.last_squares();
        }
        assert_eq!(sums, one);
        assert_eq!(squares, one_squares);
        assert_ne!(added, one, "adding passes' own sums rounds differently (the test can fail)");
        assert!(r.continue_tile_sums(16, 12, 8, tile, 0..1, &[0.0; 3], &[0.0]).is_err());
    }

    #[test]
    fn a_shadow_catchers_ratio_is_taken_over_all_passes_as_the_cli_takes_it() {
        // a sphere over a catching floor, lit by a point light and the environment
        let text = format!(
            "{PATH}[[objects]]\ntype = \"plane\"\nnormal = [0, 1, 0]\npoint = [0, -1, 0]\n\
             material = {{ model = \"pbr\", base_color = [0.8, 0.8, 0.8], shadow_catcher = true }}\n\
             [[lights]]\ntype = \"point\"\nposition = [1, 4, 2]\nintensity = 20\n"
        )
        .replace("position = [0, 0, 4]", "position = [0, 1, 4]");
        let mut r =
            Renderer::load(&text, "toml", MemoryResolver::new(), "c.toml", &Overrides::default())
                .unwrap();
        assert_eq!(r.sum_stride() as usize, pixels::WITH_CATCHER);
        let (n, area) = (8u32, 16 * 12);
        let tile = Tile { x0: 0, y0: 0, x1: 16, y1: 12 };
        let (mut sums, mut squares) = (vec![0.0; 13 * area], vec![0.0; area]);
        let mut per_pass = vec![Rgb::BLACK; area];
        for range in Passes::new(n).ranges() {
            let pass = r.tile_sums(16, 12, n, tile, range.clone(), None).unwrap();
            for (p, px) in per_pass.iter_mut().zip(pass.chunks_exact(13)) {
                // the page's old way: each pass's catcher resolved on its own
                let (sum, c) = pixels::read(px);
                *p += c.map_or(sum, |c| sum + c.colour());
            }
            sums = r.continue_tile_sums(16, 12, n, tile, range, &sums, &squares).unwrap();
            squares = r.last_squares();
        }
        // the CLI's image of the same scene
        let desc = sahne_scene::parse(&text, sahne_scene::Format::Toml, "c.toml").unwrap();
        let built = sahne_scene::build(desc, &MemoryResolver::new(), "c.toml").unwrap();
        let settings = RenderSettings { samples: n, ..built.settings };
        let mut film = TileSums::new(tile);
        for range in Passes::new(n).ranges() {
            let never = AtomicBool::new(false);
            render_onto(
                &built.scene,
                &built.integrator,
                &settings,
                &mut film,
                range,
                Strata::Whole,
                &never,
            )
            .unwrap();
        }
        assert!(!film.catcher.is_empty(), "the camera sees the catcher");
        let cli: Vec<Rgb> = (0..area).map(|i| film.pixel(i).0).collect();
        let page: Vec<Rgb> = sums.chunks_exact(13).map(|px| pixels::mean(px, n)).collect();
        assert_eq!(page, cli);
        let old: Vec<Rgb> = per_pass.iter().map(|&s| sahne_core::film::Film::mean(s, n)).collect();
        assert_ne!(old, cli, "a ratio per pass differs (the test can fail)");
        // and the page's 8-bit pixels are the CLI's
        let counts = vec![n; area];
        let display = Display::default();
        assert_eq!(
            display::rgba_counts(&sums, 13, &counts, &display),
            cli.iter()
                .flat_map(|c| {
                    let [r, g, b] = c.to_srgb8();
                    [r, g, b, 255]
                })
                .collect::<Vec<u8>>()
        );
        assert!(relative_error_of(&sums, &squares, &counts).is_some());
    }

    #[test]
    fn the_error_estimate_is_the_films_and_falls_with_more_samples() {
        let mut r =
            Renderer::load(PATH, "toml", MemoryResolver::new(), "p.toml", &Overrides::default())
                .unwrap();
        let error = |r: &mut Renderer, n: u32| {
            let sums = r.render_tile_sums(16, 12, n, 0, 0, 16, 12, 0, n).unwrap();
            relative_error_of(&sums, &r.last_squares(), &[n; 16 * 12]).unwrap()
        };
        assert_eq!(relative_error_of(&[0.0; 6], &[0.0; 2], &[1, 1]), None);
        assert_eq!(relative_error_of(&[0.0; 6], &[0.0; 1], &[2, 2]), None);
        let (e4, e64) = (error(&mut r, 4), error(&mut r, 64));
        assert!(e4 > 0.0 && e64 < e4 * 0.5, "{e4} {e64}");
        assert_eq!(pass_ends(70), vec![1, 2, 4, 8, 16, 32, 48, 64, 70]);
    }

    #[test]
    fn scene_errors_carry_the_file_name() {
        let bad = SCENE.replace("radius = 1", "radius = -1");
        let e =
            Renderer::load(&bad, "toml", MemoryResolver::new(), "bad.toml", &Overrides::default())
                .err()
                .unwrap();
        assert!(e.starts_with("bad.toml:"), "{e}");
        assert!(e.contains("radius"), "{e}");
    }
}

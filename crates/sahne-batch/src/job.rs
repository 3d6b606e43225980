//! The job file: what a batch renders (`docs/batch.md`). A TOML document with an output
//! pattern, `[defaults]` and one `[[product]]` table per glTF model or scene file.

use std::path::{Path, PathBuf};

use sahne_scene::desc::{IntegratorDesc, ToneMapDesc};
use serde::Deserialize;
use toml::Spanned;

use crate::pattern::Pattern;

/// The most products a job may list.
pub const MAX_PRODUCTS: usize = 100_000;
/// The most turntable frames of one product.
pub const MAX_FRAMES: u32 = 3600;
/// The most bytes of a job file.
pub const MAX_JOB_BYTES: u64 = 16 << 20;

/// A problem with the job file, located as `file:line:column`.
#[derive(Debug, thiserror::Error)]
#[error("{file}:{line}:{column}: {message}")]
pub struct JobError {
    /// The job file, as named on the command line.
    pub file: String,
    /// 1-based line (0 when the problem is with the file as a whole).
    pub line: u32,
    /// 1-based column.
    pub column: u32,
    /// What is wrong.
    pub message: String,
}

/// Settings of a product (in `[[product]]`) or of all products (in `[defaults]`); every one is
/// optional, a product's own over the defaults over Sahne's own (listed in `docs/batch.md`).
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Options {
    /// `{product}` in the pattern: by default the file's name without its extension.
    pub name: Option<Spanned<String>>,
    /// A glTF model (`.gltf`, `.glb`), relative to the job file.
    pub model: Option<Spanned<String>>,
    /// Instead of `model`: a scene file (`.toml`, `.json`), relative to the job file.
    pub scene: Option<Spanned<String>>,
    /// The model's material variants to render: a list of names, or `"all"`; by default the
    /// model as it loads (`{variant}` is then `default`).
    pub variants: Option<Spanned<Variants>>,
    /// Turntable frames in one full turn (1: one picture).
    pub frames: Option<Spanned<u32>>,
    /// The first frame's azimuth, degrees from the model's front (+z) towards +x.
    pub azimuth: Option<f64>,
    /// The camera's elevation, degrees in [-90, 90].
    pub elevation: Option<Spanned<f64>>,
    /// Moves the fitted camera closer (> 1) or further away (< 1).
    pub zoom: Option<Spanned<f64>>,
    /// Image width, pixels.
    pub width: Option<u32>,
    /// Image height, pixels (a product's default: its width).
    pub height: Option<u32>,
    /// Samples per pixel (with `noise`, the most a pixel gets).
    pub samples: Option<u32>,
    /// Stop a picture after the pass where its estimated relative error is under this.
    pub noise: Option<Spanned<f64>>,
    /// Random seed.
    pub seed: Option<u64>,
    /// Depth limit of the ray tree.
    pub max_depth: Option<u32>,
    /// `whitted` or `path`.
    pub integrator: Option<IntegratorDesc>,
    /// An equirectangular image (`.hdr`, `.exr`) relative to the job file, or `studio`.
    pub environment: Option<Spanned<String>>,
    /// Exposure in stops.
    pub exposure: Option<f64>,
    /// `none`, `aces` or `neutral`.
    pub tone_map: Option<ToneMapDesc>,
    /// `"#rrggbb"`, or `transparent` (products only).
    pub background: Option<Spanned<String>>,
    /// The floor that catches a product's shadow (default true).
    pub floor: Option<bool>,
    /// A model's animation to pose it by, by name or index (every frame takes the pose).
    pub animation: Option<Spanned<String>>,
    /// The time in the animation, seconds (default 0).
    pub animation_time: Option<Spanned<f64>>,
}

/// `variants`: which of a model's variants.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Variants {
    /// These, by name.
    Named(Vec<String>),
    /// `"all"`: every variant the model has.
    Word(String),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JobFile {
    output: Spanned<String>,
    sheet: Option<Spanned<String>>,
    #[serde(default)]
    defaults: Options,
    #[serde(default)]
    product: Vec<Spanned<Options>>,
}

/// What a product is made from.
#[derive(Clone, Debug, PartialEq)]
pub enum SourceFile {
    /// A glTF model, shown in the studio.
    Model(PathBuf),
    /// A scene file, with its own camera and lights.
    Scene(PathBuf),
}

/// One product of the job, its settings merged with the defaults.
#[derive(Clone, Debug)]
pub struct Product {
    /// `{product}`.
    pub name: String,
    /// Its model or scene, resolved against the job file's folder.
    pub source: SourceFile,
    /// Its settings.
    pub options: Options,
    /// Where its table starts in the job file (`file:line:column`), for messages.
    pub at: String,
}

/// A job, read and checked.
#[derive(Clone, Debug)]
pub struct Job {
    /// The job file, as named.
    pub file: String,
    /// Its folder: paths in it are relative to this.
    pub dir: PathBuf,
    /// The pattern of each picture's path.
    pub output: Pattern,
    /// The pattern of each product and variant's sprite sheet, if asked for.
    pub sheet: Option<Pattern>,
    /// The products, in the file's order.
    pub products: Vec<Product>,
}

impl Job {
    /// Reads the job file at `path`.
    pub fn read(path: &Path) -> Result<Job, JobError> {
        let file = path.display().to_string();
        let whole = |message: String| JobError { file: file.clone(), line: 0, column: 0, message };
        let bytes = sahne_io::read_file_with_limits(
            path,
            &sahne_io::Limits { max_file_bytes: MAX_JOB_BYTES, ..sahne_io::Limits::DEFAULT },
        )
        .map_err(|e| whole(format!("cannot read the job file: {e}")))?;
        let text = String::from_utf8(bytes)
            .map_err(|e| whole(format!("the job file is not UTF-8 text: {e}")))?;
        let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
        Job::parse(&text, &file, dir)
    }

    /// Reads a job from its text; `dir` is the folder its paths are relative to.
    pub fn parse(text: &str, file: &str, dir: &Path) -> Result<Job, JobError> {
        let at = |span: std::ops::Range<usize>, message: String| {
            let (line, column) = sahne_scene::line_col(text, span.start);
            JobError { file: file.to_string(), line, column, message }
        };
        let doc: JobFile = toml::from_str(text)
            .map_err(|e| at(e.span().unwrap_or(0..0), e.message().to_string()))?;
        let output = Pattern::new(doc.output.get_ref())
            .map_err(|m| at(doc.output.span(), format!("output: {m}")))?;
        let sheet = match &doc.sheet {
            Some(s) => {
                Some(Pattern::new(s.get_ref()).map_err(|m| at(s.span(), format!("sheet: {m}")))?)
            }
            None => None,
        };
        if doc.product.is_empty() {
            return Err(at(0..0, "the job lists no [[product]]".into()));
        }
        if doc.product.len() > MAX_PRODUCTS {
            let n = doc.product.len();
            return Err(at(0..0, format!("the job lists {n} products, more than {MAX_PRODUCTS}")));
        }
        let d = &doc.defaults;
        let misplaced = [("name", &d.name), ("model", &d.model), ("scene", &d.scene)];
        for (key, value) in misplaced {
            if let Some(v) = value {
                let msg = format!("defaults.{key}: `{key}` belongs in a [[product]]");
                return Err(at(v.span(), msg));
            }
        }
        check_options(d, "defaults", &at)?;
        let mut products: Vec<Product> = Vec::with_capacity(doc.product.len());
        for (i, p) in doc.product.iter().enumerate() {
            let span = p.span();
            let o = merge(p.get_ref(), d);
            let key = format!("product[{i}]");
            check_options(&o, &key, &at)?;
            let source = match (&o.model, &o.scene) {
                (Some(m), None) => {
                    if !sahne_io::gltf::is_gltf_path(m.get_ref()) {
                        let msg =
                            format!("{key}.model: `{}` is not a .gltf or .glb file", m.get_ref());
                        return Err(at(m.span(), msg));
                    }
                    SourceFile::Model(dir.join(m.get_ref()))
                }
                (None, Some(s)) => {
                    if sahne_scene::Format::from_path(s.get_ref()).is_none() {
                        let msg =
                            format!("{key}.scene: `{}` is not a .toml or .json file", s.get_ref());
                        return Err(at(s.span(), msg));
                    }
                    if let Some(k) = model_keys_set(p.get_ref()).first() {
                        let msg =
                            format!("{key}.{k}: applies to glTF models only, not to a scene file");
                        return Err(at(span.clone(), msg));
                    }
                    SourceFile::Scene(dir.join(s.get_ref()))
                }
                (Some(_), Some(s)) => {
                    return Err(at(s.span(), format!("{key}: give `model` or `scene`, not both")))
                }
                (None, None) => {
                    return Err(at(
                        span,
                        format!("{key}: a product needs `model` (glTF) or `scene`"),
                    ))
                }
            };
            let name = match &o.name {
                Some(n) => {
                    let v = n.get_ref();
                    if v.is_empty() || v.contains(['/', '\\', '\0']) || v == "." || v == ".." {
                        let msg = format!("{key}.name: `{v}` cannot be part of a path");
                        return Err(at(n.span(), msg));
                    }
                    v.clone()
                }
                None => match &source {
                    SourceFile::Model(f) | SourceFile::Scene(f) => {
                        f.file_stem().map_or("product".into(), |s| s.to_string_lossy().into_owned())
                    }
                },
            };
            if let Some(twin) = products.iter().find(|q| q.name == name) {
                let msg =
                    format!("{key}: the name `{name}` is taken by the product at {}", twin.at);
                return Err(at(span, msg));
            }
            let (line, column) = sahne_scene::line_col(text, span.start);
            products.push(Product {
                name,
                source,
                options: o,
                at: format!("{file}:{line}:{column}"),
            });
        }
        Ok(Job { file: file.to_string(), dir: dir.to_path_buf(), output, sheet, products })
    }
}

/// The keys for models only that `p` sets.
fn model_keys_set(p: &Options) -> Vec<&'static str> {
    let set = [
        ("variants", p.variants.is_some()),
        ("frames", p.frames.is_some()),
        ("zoom", p.zoom.is_some()),
        ("elevation", p.elevation.is_some()),
        ("azimuth", p.azimuth.is_some()),
        ("floor", p.floor.is_some()),
        ("animation", p.animation.is_some()),
        ("animation_time", p.animation_time.is_some()),
    ];
    set.into_iter().filter(|&(_, on)| on).map(|(k, _)| k).collect()
}

/// `p`'s settings, each taken from `d` where `p` lacks it.
fn merge(p: &Options, d: &Options) -> Options {
    macro_rules! pick {
        ($($f:ident),*) => { Options { $($f: p.$f.clone().or_else(|| d.$f.clone()),)* } };
    }
    pick!(
        name,
        model,
        scene,
        variants,
        frames,
        azimuth,
        elevation,
        zoom,
        width,
        height,
        samples,
        noise,
        seed,
        max_depth,
        integrator,
        environment,
        exposure,
        tone_map,
        background,
        floor,
        animation,
        animation_time
    )
}

/// The checks of values that TOML's types do not make.
fn check_options(
    o: &Options,
    key: &str,
    at: &impl Fn(std::ops::Range<usize>, String) -> JobError,
) -> Result<(), JobError> {
    if let Some(f) = &o.frames {
        if !(1..=MAX_FRAMES).contains(f.get_ref()) {
            let msg =
                format!("{key}.frames: must be between 1 and {MAX_FRAMES}, found {}", f.get_ref());
            return Err(at(f.span(), msg));
        }
    }
    if let Some(e) = &o.elevation {
        if !(-90.0..=90.0).contains(e.get_ref()) {
            let msg = format!(
                "{key}.elevation: must be between -90 and 90 degrees, found {}",
                e.get_ref()
            );
            return Err(at(e.span(), msg));
        }
    }
    if let Some(z) = &o.zoom {
        if !(z.get_ref().is_finite() && *z.get_ref() > 0.0) {
            return Err(at(
                z.span(),
                format!("{key}.zoom: must be above 0, found {}", z.get_ref()),
            ));
        }
    }
    if let Some(n) = &o.noise {
        if !(n.get_ref().is_finite() && *n.get_ref() > 0.0) {
            let msg = format!(
                "{key}.noise: must be a relative error above 0 (0.02 is 2%), found {}",
                n.get_ref()
            );
            return Err(at(n.span(), msg));
        }
    }
    if let Some(t) = &o.animation_time {
        if !(t.get_ref().is_finite() && *t.get_ref() >= 0.0) {
            let msg =
                format!("{key}.animation_time: must be 0 or more seconds, found {}", t.get_ref());
            return Err(at(t.span(), msg));
        }
        if o.animation.is_none() {
            return Err(at(t.span(), format!("{key}.animation_time: needs `animation`")));
        }
    }
    if let Some(v) = &o.variants {
        match v.get_ref() {
            Variants::Word(w) if w != "all" => {
                let msg =
                    format!("{key}.variants: expected a list of names or \"all\", found \"{w}\"");
                return Err(at(v.span(), msg));
            }
            Variants::Named(names) if names.is_empty() => {
                return Err(at(v.span(), format!("{key}.variants: the list is empty")));
            }
            _ => {}
        }
    }
    if let Some(b) = &o.background {
        let v = b.get_ref();
        if !v.eq_ignore_ascii_case("transparent")
            && sahne_scene::values::parse_hex_color(v).is_none()
        {
            let msg =
                format!("{key}.background: expected \"#rrggbb\" or \"transparent\", found \"{v}\"");
            return Err(at(b.span(), msg));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Job, JobError> {
        Job::parse(text, "job.toml", Path::new("jobs"))
    }

    #[test]
    fn a_job_merges_each_products_settings_over_the_defaults() {
        let job = parse(
            "output = \"out/{product}/{variant}/{frame:03}.png\"\n\
             [defaults]\nwidth = 200\nframes = 8\n\
             [[product]]\nmodel = \"shoe.glb\"\nvariants = [\"beach\"]\n\
             [[product]]\nname = \"lamp\"\nmodel = \"m/lamp.gltf\"\nframes = 1\nwidth = 64\n\
             [[product]]\nscene = \"paper.toml\"\n",
        )
        .unwrap();
        let [shoe, lamp, paper] = &job.products[..] else { panic!("three products") };
        assert_eq!(shoe.name, "shoe");
        assert_eq!(shoe.source, SourceFile::Model(PathBuf::from("jobs/shoe.glb")));
        assert_eq!(
            (shoe.options.width, *shoe.options.frames.as_ref().unwrap().get_ref()),
            (Some(200), 8)
        );
        assert_eq!((lamp.name.as_str(), lamp.options.width), ("lamp", Some(64)));
        assert_eq!(*lamp.options.frames.as_ref().unwrap().get_ref(), 1);
        assert_eq!(paper.source, SourceFile::Scene(PathBuf::from("jobs/paper.toml")));
        assert_eq!(shoe.at, "job.toml:5:1", "where its table begins");
    }

    #[test]
    fn every_problem_is_located_in_the_job_file() {
        let cases = [
            ("output = \"a.png\"\n[[product]]\nmodel = \"a.glb\"\nframs = 3\n", "job.toml:4:1", "unknown field `frams`"),
            ("output = \"{prodct}.png\"\n[[product]]\nmodel = \"a.glb\"\n", "job.toml:1:10", "{prodct}"),
            ("output = \"a.png\"\n[[product]]\nmodel = \"a.glb\"\nframes = 0\n", "job.toml:4:10", "frames"),
            ("output = \"a.png\"\n[[product]]\nmodel = \"a.obj\"\n", "job.toml:3:9", "not a .gltf"),
            ("output = \"a.png\"\n[[product]]\nname = \"x\"\n", "job.toml:2:1", "needs `model`"),
            ("output = \"a.png\"\n", "job.toml:1:1", "no [[product]]"),
            ("output = \"{product}.png\"\n[[product]]\nmodel = \"a.glb\"\n[[product]]\nmodel = \"b/a.glb\"\n", "job.toml:4:1", "taken"),
            ("output = \"a.png\"\n[[product]]\nscene = \"s.toml\"\nframes = 4\n", "job.toml:2:1", "glTF models only"),
            ("output = \"a.png\"\n[[product]]\nmodel = \"a.glb\"\nvariants = \"some\"\n", "job.toml:4:12", "\"all\""),
            ("output = \"a.png\"\n[[product]]\nmodel = \"a.glb\"\nbackground = \"red\"\n", "job.toml:4:14", "#rrggbb"),
            ("output = \"a.png\"\n[defaults]\nmodel = \"a.glb\"\n[[product]]\nmodel = \"a.glb\"\n", "job.toml:3:9", "belongs in a [[product]]"),
            ("output = \"a.png\"\n[[product]]\nmodel = \"a.glb\"\nanimation_time = 1\n", "job.toml:4:18", "needs `animation`"),
            ("output = \"a.png\"\n[[product]]\nmodel = \"a.glb\"\nanimation = \"x\"\nanimation_time = -1\n", "job.toml:5:18", "0 or more"),
        ];
        for (text, place, words) in cases {
            let e = parse(text).map(|_| ()).unwrap_err().to_string();
            assert!(e.starts_with(place) && e.contains(words), "{text:?}: {e}");
        }
    }
}

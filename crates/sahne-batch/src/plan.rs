//! A product made ready: its files gathered (read once, hashed), its model imported, and one
//! [`Output`] for each of its variants and frames.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use sahne_io::gltf::Model;
use sahne_io::AssetResolver;
use sahne_scene::studio::DEFAULT_ORBIT;
use sahne_scene::Built;

use crate::bundle::{sha256_hex, Bundle, Gather};
use crate::job::{Job, Options, Product, SourceFile, Variants};
use crate::pattern::Fields;
use crate::task::{build, Kind, Shot, TaskError, TaskSpec, DEFAULT_WIDTH};

/// `{variant}` of a model shown as it loads.
pub const DEFAULT_VARIANT: &str = "default";

/// One picture to make.
#[derive(Clone, Debug)]
pub struct Output {
    /// The product's name.
    pub product: String,
    /// The variant's name (`default`: none chosen).
    pub variant: String,
    /// The turntable frame.
    pub frame: u32,
    /// Where it goes.
    pub path: PathBuf,
    /// What it is.
    pub spec: TaskSpec,
    /// [`TaskSpec::key`].
    pub key: String,
}

/// A sprite sheet of one product and variant's frames.
#[derive(Clone, Debug)]
pub struct Sheet {
    /// The product's name.
    pub product: String,
    /// The variant's name.
    pub variant: String,
    /// Where it goes (its layout beside it, as `.json`).
    pub path: PathBuf,
    /// The frames' files and keys, in order.
    pub frames: Vec<(PathBuf, String)>,
    /// The frames' keys hashed together.
    pub key: String,
    /// The first frame's azimuth and the step, degrees.
    pub azimuth: [f64; 2],
    /// The elevation, degrees.
    pub elevation: f64,
}

/// A product ready to render.
pub struct Prepared {
    /// Its files.
    pub bundle: Bundle,
    /// Its model, imported once.
    pub model: Option<Arc<Model>>,
    /// A scene file's picture, built once while gathering its files.
    pub built: Option<Built>,
    /// Its pictures.
    pub outputs: Vec<Output>,
    /// Its sprite sheets.
    pub sheets: Vec<Sheet>,
}

/// The environment image the options name, resolved against the job's folder.
fn environment_file(job: &Job, o: &Options) -> Option<PathBuf> {
    o.environment.as_ref().map(|e| e.get_ref()).filter(|e| *e != "studio").map(|e| job.dir.join(e))
}

/// Reads a product's files and lists its pictures. A problem is the product's, named with its
/// place in the job file.
pub fn prepare(job: &Job, p: &Product) -> Result<Prepared, TaskError> {
    let at = |e: String| TaskError::Input(format!("product `{}` ({}): {e}", p.name, p.at));
    let o = &p.options;
    let (file, kind) = match &p.source {
        SourceFile::Model(f) => (f, Kind::Model),
        SourceFile::Scene(f) => (f, Kind::Scene),
    };
    let dir = file.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let main = file.file_name().map_or("scene".into(), |n| n.to_string_lossy().into_owned());
    let env = environment_file(job, o);
    let gather = Gather::new(dir, env.as_deref());
    let mut shot = Shot {
        width: o.width,
        height: o.height,
        samples: o.samples,
        noise: o.noise.as_ref().map(|n| *n.get_ref()),
        seed: o.seed,
        max_depth: o.max_depth,
        integrator: o.integrator,
        environment: o.environment.as_ref().map(|e| match gather.environment_path() {
            Some(path) => path.to_string(),
            None => e.get_ref().clone(),
        }),
        exposure: o.exposure,
        tone_map: o.tone_map,
        variant: None,
        orbit: None,
        zoom: o.zoom.as_ref().map(|z| *z.get_ref()),
        background: None,
        transparent: false,
        no_floor: o.floor == Some(false),
        turntable: false,
        pose: None,
    };
    if let Some(b) = &o.background {
        match sahne_scene::values::parse_hex_color(b.get_ref()) {
            Some(c) => shot.background = Some(c),
            None => shot.transparent = true,
        }
    }
    if let Some(path) = gather.environment_path() {
        gather.load(path).map_err(|e| at(format!("environment: {e}")))?;
    }
    let main_bytes = gather.load(&main).map_err(|e| at(e.to_string()))?;
    let mut out = Prepared {
        bundle: Bundle::new(),
        model: None,
        built: None,
        outputs: Vec::new(),
        sheets: Vec::new(),
    };
    let mut pictures: Vec<(String, Option<String>, u32, Shot)> = Vec::new();
    match kind {
        Kind::Scene => {
            let spec = TaskSpec {
                kind,
                main: main.clone(),
                files: Default::default(),
                shot: shot.clone(),
            };
            // building reads the meshes, textures and environment the scene names
            let built = build(&spec, &gather, None).map_err(|e| at(e.to_string()))?;
            shot.width = Some(built.settings.width);
            shot.height = Some(built.settings.height);
            out.built = Some(built);
            pictures.push((DEFAULT_VARIANT.into(), None, 0, shot));
        }
        Kind::Model => {
            let model = sahne_io::gltf::import_gltf(&main_bytes, &main, &gather)
                .map_err(|e| at(e.to_string()))?;
            let variants: Vec<Option<String>> = match o.variants.as_ref().map(|v| v.get_ref()) {
                None => vec![None],
                Some(Variants::Word(_)) if model.variants.is_empty() => vec![None],
                Some(Variants::Word(_)) => model.variants.iter().cloned().map(Some).collect(),
                Some(Variants::Named(names)) => {
                    for n in names {
                        if model.variant_index(n).is_none() {
                            let has = if model.variants.is_empty() {
                                "the model has no variants".to_string()
                            } else {
                                format!(
                                    "it has {}",
                                    model
                                        .variants
                                        .iter()
                                        .map(|v| format!("`{v}`"))
                                        .collect::<Vec<_>>()
                                        .join(", ")
                                )
                            };
                            return Err(at(format!(
                                "variants: `{n}` is not a variant of {main}: {has}"
                            )));
                        }
                    }
                    names.iter().cloned().map(Some).collect()
                }
            };
            if let Some(a) = &o.animation {
                let Some(index) = model.animation_index(a.get_ref()) else {
                    let has = if model.animations.is_empty() {
                        "the model has no animations".to_string()
                    } else {
                        let names = model.animation_labels();
                        format!("it has {}", names.join(", "))
                    };
                    return Err(at(format!(
                        "animation: `{}` is not an animation of {main}: {has}",
                        a.get_ref()
                    )));
                };
                shot.pose = Some((index, o.animation_time.as_ref().map_or(0.0, |t| *t.get_ref())));
            }
            let frames = o.frames.as_ref().map_or(1, |f| *f.get_ref());
            let az0 = o.azimuth.unwrap_or(DEFAULT_ORBIT[0]);
            let el = o.elevation.as_ref().map_or(DEFAULT_ORBIT[1], |e| *e.get_ref());
            let width = o.width.unwrap_or(DEFAULT_WIDTH);
            shot.width = Some(width);
            shot.height = Some(o.height.unwrap_or(width));
            for v in &variants {
                for i in 0..frames {
                    let mut s = shot.clone();
                    s.variant = v.clone();
                    s.orbit = Some([az0 + 360.0 * i as f64 / frames as f64, el]);
                    s.turntable = frames > 1;
                    let name = v.clone().unwrap_or_else(|| DEFAULT_VARIANT.into());
                    pictures.push((name, v.clone(), i, s));
                }
            }
            out.model = Some(Arc::new(model));
            let step = 360.0 / frames as f64;
            if let Some(sheet) = &job.sheet {
                // frames and key filled below, once the frames' keys are known
                for v in &variants {
                    let name = v.clone().unwrap_or_else(|| DEFAULT_VARIANT.into());
                    let f = Fields {
                        product: &p.name,
                        variant: &name,
                        frame: 0,
                        width,
                        height: o.height.unwrap_or(width),
                    };
                    out.sheets.push(Sheet {
                        path: job.dir.join(sheet.fill(&f)),
                        product: p.name.clone(),
                        frames: Vec::new(),
                        key: String::new(),
                        variant: name,
                        azimuth: [az0, step],
                        elevation: el,
                    });
                }
            }
        }
    }
    out.bundle = gather.bundle();
    let files = out.bundle.hashes();
    for (variant, _, frame, s) in pictures {
        let fields = Fields {
            product: &p.name,
            variant: &variant,
            frame,
            width: s.width.unwrap_or(DEFAULT_WIDTH),
            height: s.height.unwrap_or(DEFAULT_WIDTH),
        };
        let path = job.dir.join(job.output.fill(&fields));
        if let Some(twin) = out.outputs.iter().find(|q| q.path == path) {
            let msg = format!(
                "the output pattern `{}` gives {} to both {}/{} and {variant}/{frame}: add {{variant}} or {{frame}} to it",
                job.output.as_str(),
                path.display(),
                twin.variant,
                twin.frame
            );
            return Err(at(msg));
        }
        let spec = TaskSpec { kind, main: main.clone(), files: files.clone(), shot: s };
        let key = spec.key();
        out.outputs.push(Output { product: p.name.clone(), variant, frame, path, spec, key });
    }
    for sheet in &mut out.sheets {
        let frames = out.outputs.iter().filter(|o| o.variant == sheet.variant);
        sheet.frames = frames.map(|o| (o.path.clone(), o.key.clone())).collect();
        let keys: Vec<&str> = sheet.frames.iter().map(|(_, k)| k.as_str()).collect();
        let keys = keys.join("\n");
        sheet.key =
            sha256_hex(format!("sheet {:?} {}\n{keys}", sheet.azimuth, sheet.elevation).as_bytes());
    }
    Ok(out)
}

//! glTF models on the command line: read one, set up its studio, build it.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::anyhow;
use clap::Args;
use sahne_io::gltf::{import_gltf, Model};
use sahne_scene::studio::{studio, Studio, StudioOptions};
use sahne_scene::{Built, Models};

use crate::input::Overrides;
use crate::{bad_input, Failure};

/// Options for rendering a glTF model directly (`.gltf` or `.glb`).
#[derive(Args, Debug, Clone, Default)]
pub struct ModelArgs {
    /// Camera azimuth and elevation around the model, in degrees (default 30,20; azimuth 0
    /// looks at the model's front, +z).
    #[arg(long, value_name = "AZIMUTH,ELEVATION", value_parser = parse_orbit, allow_hyphen_values = true)]
    pub orbit: Option<[f64; 2]>,
    /// Move the fitted camera closer (> 1) or further away (< 1).
    #[arg(long, value_name = "F", value_parser = parse_zoom)]
    pub zoom: Option<f64>,
    /// Background: a colour, "#rrggbb" (sRGB) or "r,g,b" (linear), or "transparent" (alpha 0
    /// where camera rays escape, and the floor's shadow alone in the alpha channel: the .png
    /// and .exr then carry an alpha channel). Scene files too: replaces render.background.
    #[arg(long, value_name = "COLOUR|transparent", value_parser = parse_background)]
    pub background: Option<BackgroundArg>,
    /// The material variant to show (KHR_materials_variants), by name.
    #[arg(long, value_name = "NAME")]
    pub variant: Option<String>,
    /// The file's camera to look through, by name or index.
    #[arg(long, value_name = "NAME|INDEX")]
    pub camera: Option<String>,
    /// Use the studio's camera and lights even where the file has its own.
    #[arg(long)]
    pub studio: bool,
    /// Leave out the floor that catches the model's shadow.
    #[arg(long)]
    pub no_floor: bool,
    /// Pose the model by its glTF animation NAME (or index; `sahne check` lists them) at
    /// --animation-time. Without it the model is shown as its file places it.
    #[arg(long, value_name = "NAME|INDEX")]
    pub animation: Option<String>,
    /// With --animation: the time in the animation, in seconds (default 0); before its start
    /// or past its end the first or last pose is held.
    #[arg(long, value_name = "SECONDS", value_parser = parse_animation_time, requires = "animation")]
    pub animation_time: Option<f64>,
    /// Turn the model, as the viewer's and model-viewer's `orientation`: roll, pitch and
    /// yaw in degrees (yaw about +y first, then pitch, positive turning the front down, then
    /// roll). The studio fits the turned model; the file's cameras are not used.
    #[arg(long, value_name = "ROLL,PITCH,YAW", value_parser = parse_orientation, allow_hyphen_values = true)]
    pub orientation: Option<[f64; 3]>,
    /// Scale the model along x, y and z ("X,Y,Z", or one factor for all), as the viewer's
    /// `scale`; no factor zero.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_scale, allow_hyphen_values = true)]
    pub scale: Option<[f64; 3]>,
}

/// `--background`: a colour or `transparent`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BackgroundArg {
    /// A linear RGB colour.
    Color([f64; 3]),
    /// Alpha 0 where camera rays escape.
    Transparent,
}

impl ModelArgs {
    /// True when any option for models only is given (`--background` applies to scene files
    /// too).
    pub fn any(&self) -> bool {
        self.orbit.is_some()
            || self.zoom.is_some()
            || self.variant.is_some()
            || self.camera.is_some()
            || self.studio
            || self.no_floor
            || self.animation.is_some()
            || self.orientation.is_some()
            || self.scale.is_some()
    }

    /// The studio options these arguments and `overrides` ask for, with `width` and `samples`
    /// as defaults.
    pub fn studio_options(&self, o: &Overrides, width: u32, samples: u32) -> StudioOptions {
        StudioOptions {
            width: o.width.unwrap_or(width),
            height: o.height,
            samples: o.samples.unwrap_or(samples),
            max_depth: o.max_depth.unwrap_or(5),
            orbit: self.orbit,
            zoom: self.zoom.unwrap_or(1.0),
            background: match self.background {
                Some(BackgroundArg::Color(c)) => Some(c),
                _ => None,
            },
            variant: self.variant.clone(),
            camera: self.camera.clone(),
            studio_only: self.studio,
            no_floor: self.no_floor,
            turntable: false,
            integrator: o.integrator.map_or(sahne_scene::desc::IntegratorDesc::Path, Into::into),
            environment: None,
            orientation: self.orientation,
            scale: self.scale,
        }
    }

    /// Puts `--background` into a scene's `render.background` (a studio's colour is already
    /// there; `transparent` is put now).
    pub fn background_into(&self, d: &mut sahne_scene::SceneDesc) {
        use sahne_scene::desc::BackgroundDesc;
        match self.background {
            Some(BackgroundArg::Color(c)) => {
                d.render.background = BackgroundDesc::Color(sahne_scene::values::ColorDesc(c));
            }
            Some(BackgroundArg::Transparent) => d.render.background = BackgroundDesc::Transparent,
            None => {}
        }
    }
}

fn parse_background(s: &str) -> Result<BackgroundArg, String> {
    if s.trim().eq_ignore_ascii_case("transparent") {
        return Ok(BackgroundArg::Transparent);
    }
    parse_colour(s).map(BackgroundArg::Color).map_err(|e| format!("{e}, or \"transparent\""))
}

fn parse_orbit(s: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let nums: Option<Vec<f64>> = parts.iter().map(|p| p.parse::<f64>().ok()).collect();
    match nums.as_deref() {
        Some(&[az, el]) if az.is_finite() && (-90.0..=90.0).contains(&el) => Ok([az, el]),
        Some(&[_, el]) if el.is_finite() => {
            Err(format!("the elevation must be between -90 and 90 degrees, found {el}"))
        }
        _ => Err(format!("expected AZIMUTH,ELEVATION in degrees (for example 30,20), found `{s}`")),
    }
}

/// Comma-separated finite numbers.
fn numbers(s: &str) -> Option<Vec<f64>> {
    s.split(',').map(|x| x.trim().parse::<f64>().ok().filter(|v| v.is_finite())).collect()
}

fn parse_orientation(s: &str) -> Result<[f64; 3], String> {
    match numbers(s).as_deref() {
        Some(&[r, p, y]) => Ok([r, p, y]),
        _ => Err(format!("expected ROLL,PITCH,YAW in degrees (for example 0,-90,0), found `{s}`")),
    }
}

fn parse_scale(s: &str) -> Result<[f64; 3], String> {
    let k = match numbers(s).as_deref() {
        Some(&[k]) => [k; 3],
        Some(&[x, y, z]) => [x, y, z],
        _ => return Err(format!("expected X,Y,Z or one factor (for example 2), found `{s}`")),
    };
    if k.contains(&0.0) {
        return Err(format!("a scale factor must not be zero, found `{s}`"));
    }
    Ok(k)
}

fn parse_animation_time(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(t) if t.is_finite() && t.abs() <= 1e9 => Ok(t),
        _ => Err(format!("expected a time in seconds, such as 1.5, found `{s}`")),
    }
}

fn parse_zoom(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(z) if z.is_finite() && z > 0.0 => Ok(z),
        _ => Err(format!("expected a positive number, found `{s}`")),
    }
}

fn parse_colour(s: &str) -> Result<[f64; 3], String> {
    if let Some(c) = sahne_scene::values::parse_hex_color(s) {
        return Ok(c);
    }
    let nums: Option<Vec<f64>> = s.split(',').map(|p| p.trim().parse::<f64>().ok()).collect();
    match nums.as_deref() {
        Some(&[r, g, b]) if [r, g, b].iter().all(|c| c.is_finite() && *c >= 0.0) => Ok([r, g, b]),
        _ => Err(format!("expected \"#rrggbb\" or r,g,b (linear, each >= 0), found `{s}`")),
    }
}

/// A model read from disk, with what it needs to build scenes around it.
pub struct LoadedModel {
    /// The model.
    pub model: Arc<Model>,
    /// Its file name, as the studio's `mesh` object names it.
    pub name: String,
    /// The path as given, for messages.
    pub shown: String,
    /// The folder it is in, where its `.bin` and image files are.
    pub dir: PathBuf,
}

/// Reads a glTF model; every problem is bad input.
pub fn load_model(path: &Path) -> Result<LoadedModel, Failure> {
    let shown = path.display().to_string();
    let bytes = std::fs::read(path)
        .map_err(|e| bad_input(anyhow!("{shown}: cannot read the model file: {e}")))?;
    let name = path.file_name().map_or("model.glb".into(), |n| n.to_string_lossy().into_owned());
    let dir = path.parent().map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    let dir = if dir.as_os_str().is_empty() { PathBuf::from(".") } else { dir };
    let assets = sahne_io::DirResolver::new(&dir);
    let model = import_gltf(&bytes, &name, &assets).map_err(|e| bad_input(anyhow!("{e}")))?;
    Ok(LoadedModel { model: Arc::new(model), name, shown, dir })
}

impl LoadedModel {
    /// The model posed by `--animation` at `--animation-time` (as it is without
    /// `--animation`); an animation the file does not have is bad input that names the ones it
    /// has.
    pub fn posed(self, args: &ModelArgs) -> Result<LoadedModel, Failure> {
        let Some(key) = &args.animation else { return Ok(self) };
        let time = args.animation_time.unwrap_or(0.0);
        let posed = self
            .model
            .posed_by(key, time)
            .map_err(|e| bad_input(anyhow!("{}: {e}", self.shown)))?;
        let model = Arc::new(posed);
        Ok(LoadedModel { model, ..self })
    }

    /// Prints the importer's warnings.
    pub fn warn(&self, quiet: bool) {
        if !quiet {
            for w in &self.model.warnings {
                eprintln!("warning: {}: {w}", self.shown);
            }
        }
    }

    /// The studio for these options.
    pub fn studio(&self, o: &StudioOptions) -> Result<Studio, Failure> {
        studio(&self.model, &self.name, o).map_err(|e| bad_input(anyhow!("{e}")))
    }

    /// Builds a studio scene around the model (read once, not again).
    pub fn build(&self, studio: &Studio) -> Result<Built, Failure> {
        let assets = sahne_io::DirResolver::new(&self.dir);
        let mut models = Models::new();
        models.insert(self.name.clone(), self.model.clone());
        sahne_scene::build_with(studio.desc.clone(), &assets, &self.shown, &models)
            .map_err(bad_input)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn option_values_are_parsed_or_explained() {
        assert_eq!(parse_orbit("-45, 10").unwrap(), [-45.0, 10.0]);
        assert!(parse_orbit("10,95").unwrap_err().contains("elevation"));
        assert!(parse_orbit("10").is_err());
        assert!(parse_zoom("0").is_err());
        assert_eq!(parse_animation_time("-0.5").unwrap(), -0.5);
        assert!(parse_animation_time("inf").is_err());
        assert!(parse_animation_time("1s").is_err());
        assert_eq!(parse_colour("1,0.5,0").unwrap(), [1.0, 0.5, 0.0]);
        assert!((parse_colour("#ffffff").unwrap()[0] - 1.0).abs() < 1e-9);
        assert!(parse_colour("red").is_err());
    }
}

//! `sahne convert`: a POV-Ray scene written in Sahne's own format.

use std::path::PathBuf;

use anyhow::anyhow;
use clap::Args;

use crate::input::{convert_pov, Overrides};
use crate::{bad_input, Failure};

/// Arguments of `sahne convert`.
#[derive(Args, Debug)]
pub struct ConvertArgs {
    /// The POV-Ray scene (.pov).
    pub scene: PathBuf,
    /// The scene file to write: .toml or .json.
    #[arg(short, long)]
    pub output: PathBuf,
    /// Image width in pixels (POV-Ray's `image_width`; the height follows the camera's
    /// aspect unless given).
    #[arg(long)]
    pub width: Option<u32>,
    /// Image height in pixels (`image_height`).
    #[arg(long)]
    pub height: Option<u32>,
    #[command(flatten)]
    pub pov: crate::input::PovArgs,
    #[command(flatten)]
    pub limits: crate::limits::LimitArgs,
}

/// Converts the scene and writes it; what the format cannot express is listed on stderr and,
/// in a TOML file, as comments at its top.
pub fn run(args: ConvertArgs) -> Result<(), Failure> {
    let name = args.scene.display().to_string();
    if !name.to_ascii_lowercase().ends_with(".pov") {
        return Err(bad_input(anyhow!("{name}: `sahne convert` reads POV-Ray scenes (.pov)")));
    }
    let out = args.output.display().to_string();
    let format = sahne_scene::Format::from_path(&out).ok_or_else(|| {
        bad_input(anyhow!("{out}: unknown scene format: expected a .toml or .json file"))
    })?;
    let overrides = Overrides {
        width: args.width,
        height: args.height,
        pov: args.pov.clone(),
        ..Overrides::default()
    };
    let mut converted = convert_pov(&args.scene, &overrides, &args.limits.limits())?;
    if let Some(w) = args.width {
        converted.desc.render.width = w;
    }
    if let Some(h) = args.height {
        converted.desc.render.height = h;
    }
    for w in &converted.warnings {
        eprintln!("{w}");
    }
    let text = match format {
        sahne_scene::Format::Json => serde_json::to_string_pretty(&converted.desc)
            .map_err(|e| anyhow!("cannot write the scene: {e}"))?,
        sahne_scene::Format::Toml => {
            let body = toml::to_string(&converted.desc)
                .map_err(|e| anyhow!("cannot write the scene: {e}"))?;
            let mut head = format!("# Converted from {name} by sahne convert.\n");
            if !converted.warnings.is_empty() {
                head.push_str("# Not expressed in this file:\n");
                for w in &converted.warnings {
                    head.push_str(&format!("#   {w}\n"));
                }
            }
            head + "\n" + &body
        }
    };
    sahne_io::write_atomically(&args.output, text.as_bytes())
        .map_err(|e| anyhow!("{out}: cannot write: {e}"))?;
    eprintln!("{name} -> {out} ({} warning(s))", converted.warnings.len());
    Ok(())
}

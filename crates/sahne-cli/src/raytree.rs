//! `sahne raytree`: the ray tree of one pixel sample, as text or JSON.

use std::path::PathBuf;

use anyhow::anyhow;
use clap::Args;
use sahne_core::integrator::RayStats;
use sahne_core::math::Rgb;
use sahne_core::raytree::json::{label, node_json};
use sahne_core::raytree::{RayKind, RayNode};
use sahne_core::render::pixel_sample;
use sahne_core::scene::Scene;

use crate::input::{load, Overrides};
use crate::{bad_input, Failure};

/// Arguments of `sahne raytree`.
#[derive(Args, Debug)]
pub struct RaytreeArgs {
    /// The scene file (.toml or .json).
    pub scene: PathBuf,
    /// The pixel, as X,Y from the top-left corner.
    #[arg(long, value_name = "X,Y", value_parser = parse_pixel)]
    pub pixel: (u32, u32),
    /// Which of the pixel's samples (0-based).
    #[arg(long, default_value_t = 0)]
    pub sample: u32,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub overrides: Overrides,
}

fn parse_pixel(s: &str) -> Result<(u32, u32), String> {
    let (x, y) = s.split_once(',').ok_or("expected X,Y (for example 400,300)")?;
    let p = |v: &str| v.trim().parse::<u32>().map_err(|e| format!("`{v}`: {e}"));
    Ok((p(x)?, p(y)?))
}

/// Traces and prints the tree.
pub fn run(args: RaytreeArgs) -> Result<(), Failure> {
    let built = load(&args.scene, &args.overrides)?;
    let s = built.settings;
    let (x, y) = args.pixel;
    if x >= s.width || y >= s.height {
        return Err(bad_input(anyhow!(
            "--pixel {x},{y} is outside the {}x{} image",
            s.width,
            s.height
        )));
    }
    if args.sample >= s.samples {
        return Err(bad_input(anyhow!(
            "--sample {} but the pixel has {} samples (0..{})",
            args.sample,
            s.samples,
            s.samples
        )));
    }
    let Some(whitted) = built.integrator.whitted() else {
        return Err(bad_input(anyhow!(
            "raytree shows the whitted integrator's ray tree; this scene is path traced (use --integrator whitted)"
        )));
    };
    let (ray, mut rng) = pixel_sample(&built.scene, &s, x, y, args.sample);
    let (_, root) = whitted.trace_tree(&built.scene, ray, &mut rng, &mut RayStats::default());
    if args.json {
        println!("{}", serde_json::to_string_pretty(&node_json(&built.scene, &root))?);
    } else {
        println!("pixel ({x}, {y}), sample {} of {}: {} rays", args.sample, s.samples, root.len());
        print_text(&built.scene, &root, 0);
    }
    Ok(())
}

fn rgb_text(c: Rgb) -> String {
    format!("({:.4}, {:.4}, {:.4})", c.r, c.g, c.b)
}

fn print_text(scene: &Scene, n: &RayNode, indent: usize) {
    let pad = "  ".repeat(indent);
    let what = match (n.kind, &n.hit, &n.shadow) {
        (RayKind::Shadow, _, Some(s)) => {
            let to = s
                .light_point
                .map_or("direction".into(), |p| format!("[{:.3}, {:.3}, {:.3}]", p.x, p.y, p.z));
            let state = match (s.transmittance, s.first_occluder) {
                (0.0, Some(o)) => format!("blocked by {}", label(scene, o)),
                (t, Some(o)) => format!("through {} (S = {t:.4})", label(scene, o)),
                _ => "unblocked".to_string(),
            };
            format!("light {} sample {} at {to}: {state}", s.light, s.sample)
        }
        (_, Some(h), _) => format!(
            "hit {} at t = {:.4}, p = [{:.3}, {:.3}, {:.3}]{}",
            label(scene, h.object),
            h.t,
            h.point.x,
            h.point.y,
            h.point.z,
            if h.inside { " (from inside)" } else { "" }
        ),
        _ => "missed: background".to_string(),
    };
    println!(
        "{pad}{} depth {} weight {} -> color {}: {what}",
        n.kind.name(),
        n.depth,
        rgb_text(n.weight),
        rgb_text(n.color)
    );
    for ch in &n.children {
        print_text(scene, ch, indent + 1);
    }
}

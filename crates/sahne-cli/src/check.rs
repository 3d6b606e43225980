//! `sahne check`.

use std::collections::BTreeMap;
use std::path::PathBuf;

use clap::Args;

use crate::input::{load, Overrides};
use crate::Failure;

/// Arguments of `sahne check`.
#[derive(Args, Debug)]
pub struct CheckArgs {
    /// The scene file (.toml or .json).
    pub scene: PathBuf,
}

/// Validates, builds and prints a summary.
pub fn run(args: CheckArgs) -> Result<(), Failure> {
    let built = load(&args.scene, &Overrides::default())?;
    let scene = &built.scene;
    let mut kinds: BTreeMap<&str, usize> = BTreeMap::new();
    for o in scene.objects() {
        *kinds.entry(o.kind).or_default() += 1;
    }
    let triangles: usize = scene.objects().iter().map(|o| o.triangles).sum();
    let kinds: Vec<String> = kinds.iter().map(|(k, n)| format!("{n} {k}")).collect();
    let b = scene.bounds();
    let s = built.settings;
    println!("{}: ok", args.scene.display());
    println!("  objects:    {} ({})", scene.objects().len(), kinds.join(", "));
    println!("  triangles:  {triangles}");
    println!(
        "  primitives: {} ({} in the BVH, {} planes)",
        scene.primitive_count(),
        scene.primitive_count() - scene.unbounded_count(),
        scene.unbounded_count()
    );
    println!("  materials:  {}", scene.materials().len() - 1);
    println!("  lights:     {}", scene.lights().len());
    if b.is_empty() {
        println!("  bounds:     none (only unbounded objects)");
    } else {
        println!(
            "  bounds:     [{:.4}, {:.4}, {:.4}] .. [{:.4}, {:.4}, {:.4}]",
            b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z
        );
    }
    println!(
        "  render:     {}x{}, {} spp, max depth {}, seed {}",
        s.width, s.height, s.samples, built.integrator.max_depth, s.seed
    );
    Ok(())
}

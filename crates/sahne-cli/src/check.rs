//! `sahne check`.

use std::path::PathBuf;

use clap::Args;

use sahne_io::gltf::{AlphaMode, AnimTarget, PbrMaterial, Projection};

use crate::input::{load_summary, Overrides};
use crate::model::load_model;
use crate::Failure;

/// Arguments of `sahne check`.
#[derive(Args, Debug)]
pub struct CheckArgs {
    /// The scene file (.toml, .json or a POV-Ray .pov), or a glTF model (.gltf or .glb).
    pub scene: PathBuf,
    #[command(flatten)]
    pub pov: crate::input::PovArgs,
    #[command(flatten)]
    pub limits: crate::limits::LimitArgs,
}

/// Validates, builds and prints a summary.
pub fn run(args: CheckArgs) -> Result<(), Failure> {
    if sahne_io::gltf::is_gltf_path(&args.scene.to_string_lossy()) {
        return check_model(&args);
    }
    let overrides = Overrides { pov: args.pov.clone(), ..Overrides::default() };
    let s = load_summary(&args.scene, &overrides, &args.limits.limits())?;
    let kinds: Vec<String> = s.kinds.iter().map(|(k, n)| format!("{n} {k}")).collect();
    println!("{}: ok", args.scene.display());
    println!("  objects:    {} ({})", s.objects, kinds.join(", "));
    println!("  triangles:  {}", s.triangles);
    println!(
        "  primitives: {} ({} in the BVH, {} planes)",
        s.primitives,
        s.primitives - s.planes,
        s.planes
    );
    println!("  materials:  {}", s.materials);
    println!("  textures:   {}", s.textures);
    println!("  lights:     {}", s.lights);
    match s.bounds {
        None => println!("  bounds:     none (only unbounded objects)"),
        Some(b) => println!(
            "  bounds:     [{:.4}, {:.4}, {:.4}] .. [{:.4}, {:.4}, {:.4}]",
            b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2]
        ),
    }
    println!(
        "  render:     {}x{}, {} spp, {}, max depth {}, seed {}{}",
        s.width,
        s.height,
        s.samples,
        s.integrator,
        s.max_depth,
        s.seed,
        if s.environment { ", environment" } else { "" }
    );
    Ok(())
}

/// Reads a glTF model and prints what it holds.
fn check_model(args: &CheckArgs) -> Result<(), Failure> {
    let loaded = load_model(&args.scene)?;
    let m = &loaded.model;
    let b = m.bounds();
    println!("{}: ok", args.scene.display());
    println!("  triangles:  {} (in {} parts)", m.triangle_count(), m.parts.len());
    if b.is_empty() {
        println!("  bounds:     none (no triangles)");
    } else {
        println!(
            "  bounds:     [{:.4}, {:.4}, {:.4}] .. [{:.4}, {:.4}, {:.4}]",
            b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z
        );
    }
    println!("  materials:  {}", m.materials.len());
    for (i, p) in m.materials.iter().enumerate() {
        println!("    {i}: {}", describe(p));
    }
    if m.variants.is_empty() {
        println!("  variants:   none");
    } else {
        let names: Vec<String> = m.variants.iter().map(|v| format!("`{v}`")).collect();
        println!("  variants:   {} ({})", m.variants.len(), names.join(", "));
    }
    println!("  lights:     {}", m.lights.len());
    for l in &m.lights {
        let name = l.name.as_deref().map_or(String::new(), |n| format!(" `{n}`"));
        println!("    {:?}{name}, intensity {}", l.kind, l.intensity);
    }
    println!("  cameras:    {}", m.cameras.len());
    for (i, c) in m.cameras.iter().enumerate() {
        let name = c.name.as_ref().or(c.node_name.as_ref());
        let name = name.map_or(String::new(), |n| format!(" `{n}`"));
        let kind = match c.projection {
            Projection::Perspective { yfov, .. } => {
                format!("perspective, vertical fov {:.1} degrees", yfov.to_degrees())
            }
            Projection::Orthographic { xmag, ymag } => format!("orthographic {xmag} x {ymag}"),
        };
        println!("    {i}{name}: {kind}");
    }
    println!("  animations: {}", m.animations.len());
    for (i, a) in m.animations.iter().enumerate() {
        let name = a.name.as_deref().map_or(String::new(), |n| format!(" `{n}`"));
        let n = a.channels.len();
        let mut targets: Vec<&str> = Vec::new();
        for c in &a.channels {
            let t = match c.target {
                AnimTarget::Translation => "translation",
                AnimTarget::Rotation => "rotation",
                AnimTarget::Scale => "scale",
                AnimTarget::Weights => "morph weights",
            };
            if !targets.contains(&t) {
                targets.push(t);
            }
        }
        println!(
            "    {i}{name}: {:.3} s, {n} channel{} ({})",
            a.duration(),
            if n == 1 { "" } else { "s" },
            targets.join(", ")
        );
    }
    for w in &m.warnings {
        println!("  warning:    {w}");
    }
    Ok(())
}

fn describe(p: &PbrMaterial) -> String {
    let mut s = match &p.name {
        Some(n) => format!("`{n}`"),
        None => "(unnamed)".into(),
    };
    let [r, g, b, a] = p.base_color;
    s.push_str(&format!(
        ": base colour [{r:.3}, {g:.3}, {b:.3}, {a:.3}], metallic {}, roughness {}",
        p.metallic, p.roughness
    ));
    if let Some(t) = &p.base_color_texture {
        s.push_str(&format!(", texture images[{}]", t.image));
    }
    if p.alpha_mode != AlphaMode::Opaque {
        s.push_str(
            &format!(", alpha {:?}", p.alpha_mode).to_ascii_uppercase().replace("ALPHA", "alpha"),
        );
    }
    if p.transmission > 0.0 {
        s.push_str(&format!(", transmission {}, ior {}", p.transmission, p.ior));
    }
    if p.emissive.iter().any(|&e| e > 0.0) {
        s.push_str(&format!(", emissive {:?}", p.emissive));
    }
    if p.unlit {
        s.push_str(", unlit");
    }
    s
}

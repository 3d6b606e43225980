//! `sahne raytree`: the ray tree of one pixel sample (Whitted), or the path that the path
//! tracer sampled for it, as text or JSON.

use std::path::PathBuf;

use anyhow::anyhow;
use clap::Args;
use sahne_core::integrator::{
    sampled_path_json, IntegratorKind, LightOutcome, PathEnd, PathTracer, RayStats, SampledPath,
};
use sahne_core::light::Emitter;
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
    let (ray, mut rng) = pixel_sample(&built.scene, &s, x, y, args.sample);
    let whitted = match &built.integrator {
        IntegratorKind::Whitted(w) => w,
        IntegratorKind::Path(pt) => {
            // the film's own sample: the same ray and random numbers as `sahne render`
            let path = pt.trace_path(&built.scene, ray, &mut rng, &mut RayStats::default());
            if args.json {
                let v = sampled_path_json(&built.scene, &path);
                println!("{}", serde_json::to_string_pretty(&v)?);
            } else {
                print_path(&built.scene, pt, &path, (x, y), args.sample, s.samples);
            }
            return Ok(());
        }
    };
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

fn v3(p: sahne_core::math::Vec3) -> String {
    format!("[{:.3}, {:.3}, {:.3}]", p.x, p.y, p.z)
}

fn emitter_text(scene: &Scene, e: Emitter) -> String {
    match e {
        Emitter::Light(i) => format!("light {i}"),
        Emitter::Surface(prim) => format!("emitter {}", label(scene, scene.primitive(prim).object)),
        Emitter::Environment => "the environment".to_string(),
    }
}

/// The sampled path as text: each vertex with its emission, light sample, BSDF sample and
/// roulette, then the end; every `+` line is a part of the radiance, in the renderer's order.
fn print_path(
    scene: &Scene,
    pt: &PathTracer,
    p: &SampledPath,
    (x, y): (u32, u32),
    sample: u32,
    samples: u32,
) {
    println!(
        "pixel ({x}, {y}), sample {sample} of {samples}: path of {} vertices (max_depth {}) -> radiance {}",
        p.vertices.len(),
        pt.max_depth,
        rgb_text(p.radiance)
    );
    println!("camera ray from {} along {}", v3(p.origin), v3(p.direction));
    for (i, vx) in p.vertices.iter().enumerate() {
        println!(
            "vertex {} depth {}: hit {} at p = {}, n = {}{}, throughput {}",
            i + 1,
            vx.depth,
            label(scene, vx.object),
            v3(vx.point),
            v3(vx.normal),
            if vx.front_face { "" } else { " (from inside)" },
            rgb_text(vx.throughput)
        );
        if let Some(e) = &vx.emission {
            println!(
                "  emission {} x MIS {:.4} -> + {}",
                rgb_text(e.le),
                e.weight,
                rgb_text(e.contribution)
            );
        }
        if let Some(l) = &vx.light {
            let towards =
                l.point.map_or(format!("along {}", v3(l.wi)), |q| format!("at {}", v3(q)));
            let what = match l.outcome {
                LightOutcome::NoSample => "no sample".to_string(),
                LightOutcome::Skipped => "left to BSDF sampling".to_string(),
                LightOutcome::BsdfZero => "the BSDF is zero there".to_string(),
                LightOutcome::Shadowed => "shadowed".to_string(),
                LightOutcome::Lit if l.visibility < 1.0 => {
                    format!("lit, visibility {:.4}", l.visibility)
                }
                LightOutcome::Lit => "lit".to_string(),
            };
            let pdfs = if l.delta {
                "delta light".to_string()
            } else {
                format!("pdf {:.4}, BSDF pdf {:.4}, MIS {:.4}", l.pdf, l.bsdf_pdf, l.weight)
            };
            println!(
                "  light sample: {} (chosen with p = {:.4}) {towards}, {pdfs}: {what}, Li {} -> + {}",
                emitter_text(scene, l.emitter),
                l.pmf,
                rgb_text(l.li),
                rgb_text(l.contribution)
            );
        }
        if let Some(b) = &vx.bsdf {
            println!(
                "  BSDF sample: {} along {}, pdf {:.4}, f cos {} -> throughput x {}",
                b.lobe(),
                v3(b.wi),
                b.pdf,
                rgb_text(b.f),
                rgb_text(b.weight)
            );
        }
        if let Some(r) = &vx.roulette {
            let fate = if r.survived { "survived (throughput / q)" } else { "stopped" };
            println!("  Russian roulette: q = {:.4}, {fate}", r.q);
        }
    }
    match &p.end {
        PathEnd::Escaped { direction, environment, emission: e } => println!(
            "end: escaped along {} to {}: {} x MIS {:.4} -> + {}",
            v3(*direction),
            if *environment { "the environment" } else { "the background" },
            rgb_text(e.le),
            e.weight,
            rgb_text(e.contribution)
        ),
        PathEnd::HitLight { light, point, emission: e } => println!(
            "end: met light {light} at {}: {} x MIS {:.4} -> + {}",
            v3(*point),
            rgb_text(e.le),
            e.weight,
            rgb_text(e.contribution)
        ),
        PathEnd::Unlit => println!("end: an unlit surface"),
        PathEnd::MaxDepth => println!(
            "end: max_depth {} reached (the last vertex gathered direct light)",
            pt.max_depth
        ),
        PathEnd::Roulette => println!("end: stopped by Russian roulette"),
        PathEnd::Absorbed => println!("end: absorbed (no direction to go on in)"),
        PathEnd::PassThroughLimit => println!("end: too many partly covered surfaces crossed"),
    }
    println!("sum of the + parts = radiance {}", rgb_text(p.sum_of_parts()));
}

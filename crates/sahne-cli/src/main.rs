//! `sahne`: render, check and inspect scene files. Exit codes: 0 done, 2 bad input (scene or
//! arguments), 1 anything else.

mod batch;
mod check;
mod converge;
mod convert;
mod farm;
mod input;
mod layers;
mod limits;
mod model;
mod progress;
mod raytree;
mod render;
mod serve;
mod turntable;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// A failure, sorted by whose it is: the user's input, or anything else.
#[derive(Debug)]
pub enum Failure {
    /// A bad scene or argument: exit code 2.
    Input(anyhow::Error),
    /// A render or I/O failure: exit code 1.
    Other(anyhow::Error),
}

impl<E: Into<anyhow::Error>> From<E> for Failure {
    fn from(e: E) -> Self {
        Failure::Other(e.into())
    }
}

/// Makes any error a bad-input failure.
pub fn bad_input(e: impl Into<anyhow::Error>) -> Failure {
    Failure::Input(e.into())
}

const EXAMPLES: &str = "\
Examples:
  sahne render scenes/paper.toml -o paper.png
  sahne render scenes/paper.toml -o paper.exr --width 1920 --height 1080 --samples 16
  sahne check scenes/textures.toml
  sahne render shoe.glb -o shoe.png --orbit 45,20 --variant beach
  sahne turntable shoe.glb --frames 36 -o spin
  sahne batch catalogue.toml
  sahne raytree scenes/paper.toml --pixel 400,300 --json";

#[derive(Parser)]
#[command(name = "sahne", version, about = "Sahne: a ray tracer for scene files (TOML or JSON)", after_help = EXAMPLES)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Render a scene, or a glTF model in a studio, to a PNG (8-bit sRGB) or EXR (linear float)
    /// image.
    #[command(
        after_help = "Examples:\n  sahne render scenes/paper.toml -o paper.png\n  sahne render scene.json -o out.exr --samples 64 --threads 2\n  sahne render shoe.glb -o shoe.png --orbit 45,20 --zoom 1.2 --variant beach\n  sahne render lamp.gltf -o lamp.png --camera 0 --background '#ffffff'"
    )]
    Render(Box<render::RenderArgs>),
    /// Validate a scene and print a summary (objects, triangles, lights, bounds); for a glTF
    /// model, its triangles, bounds, materials, variants, lights and cameras.
    #[command(after_help = "Examples:\n  sahne check scenes/mesh.toml\n  sahne check shoe.glb")]
    Check(check::CheckArgs),
    /// Write a POV-Ray scene (.pov) in Sahne's own format (.toml or .json), listing what the
    /// format cannot express.
    #[command(
        after_help = "Examples:\n  sahne convert scene.pov -o scene.toml\n  sahne convert scene.pov -o scene.json --include ~/pov/include --strict"
    )]
    Convert(convert::ConvertArgs),
    /// Print the ray tree that the Whitted integrator traced for one pixel.
    #[command(
        after_help = "Examples:\n  sahne raytree scenes/paper.toml --pixel 400,300\n  sahne raytree scenes/paper.toml --pixel 400,300 --samples 1 --json"
    )]
    Raytree(raytree::RaytreeArgs),
    /// Render a glTF model spinning: one PNG per frame and a sprite sheet for a web page.
    #[command(
        after_help = "Examples:\n  sahne turntable shoe.glb --frames 36 -o spin\n  sahne turntable shoe.gltf --frames 24 -o spin --orbit 0,15 --variant beach"
    )]
    Turntable(turntable::TurntableArgs),
    /// Serve the web app (viewer and editor) and the HTTP render API.
    #[command(
        after_help = "Examples:\n  sahne serve\n  sahne serve --addr 127.0.0.1:9000 --threads 2 --max-samples 256"
    )]
    Serve(serve::ServeArgs),
    /// Render a catalogue from a job file: products in their variants and turntable frames,
    /// skipping what is up to date; on this machine, or on a farm with --nats.
    #[command(
        after_help = "Examples:\n  sahne batch catalogue.toml\n  sahne batch catalogue.toml --force --report out/report.json\n  sahne batch catalogue.toml --nats nats://farm:4222"
    )]
    Batch(batch::BatchArgs),
    /// Work for a farm: pull tasks from a NATS JetStream server, render them, store the sums.
    #[command(
        after_help = "Examples:\n  sahne worker --nats nats://farm:4222\n  sahne worker --nats nats://farm:4222 --threads 8 --nats-user render --nats-password secret"
    )]
    Worker(farm::WorkerArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Render(a) => render::run(*a),
        Command::Check(a) => check::run(a),
        Command::Convert(a) => convert::run(a),
        Command::Raytree(a) => raytree::run(a),
        Command::Serve(a) => serve::run(a),
        Command::Turntable(a) => turntable::run(a),
        Command::Batch(a) => batch::run(a),
        Command::Worker(a) => farm::worker(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
        Err(Failure::Other(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}

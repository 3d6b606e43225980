//! The farm on the command line: `--nats` and its credentials, `sahne worker`, and
//! `sahne render --nats` in bands.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use anyhow::anyhow;
use clap::Args;
use sahne_batch::bundle::Gather;
use sahne_batch::farm::{Connect, Farm, WorkerOptions};
use sahne_batch::job::Job;
use sahne_batch::local::{Event, RunOptions};
use sahne_batch::report::Report;
use sahne_batch::state::State;
use sahne_batch::task::{build, tile_rows, Kind, Shot, TaskError, TaskSpec};

use crate::{bad_input, Failure};

/// How to reach a NATS JetStream server (`docs/farm.md`).
#[derive(Args, Debug, Clone, Default)]
pub struct FarmArgs {
    /// Send the work to the farm behind this NATS server (`nats://HOST:4222`).
    #[arg(long, value_name = "URL")]
    pub nats: Option<String>,
    /// NATS user (with --nats-password, or $SAHNE_NATS_PASSWORD).
    #[arg(long, value_name = "NAME", requires = "nats")]
    pub nats_user: Option<String>,
    /// NATS password.
    #[arg(long, value_name = "PASSWORD", env = "SAHNE_NATS_PASSWORD", hide_env_values = true)]
    pub nats_password: Option<String>,
    /// NATS token (or $SAHNE_NATS_TOKEN).
    #[arg(long, value_name = "TOKEN", env = "SAHNE_NATS_TOKEN", hide_env_values = true)]
    pub nats_token: Option<String>,
    /// Require TLS.
    #[arg(long, requires = "nats")]
    pub nats_tls: bool,
    /// A root certificate (PEM) to trust the NATS server by.
    #[arg(long, value_name = "PEM", requires = "nats")]
    pub nats_ca: Option<PathBuf>,
    /// A client certificate (PEM), with --nats-key.
    #[arg(long, value_name = "PEM", requires = "nats_key")]
    pub nats_cert: Option<PathBuf>,
    /// The client certificate's key (PEM).
    #[arg(long, value_name = "PEM", requires = "nats_cert")]
    pub nats_key: Option<PathBuf>,
}

impl FarmArgs {
    /// The server's URL, when the farm is asked for.
    pub fn url(&self) -> Option<&str> {
        self.nats.as_deref()
    }

    /// How to connect.
    pub fn connect(&self) -> Connect {
        Connect {
            url: self.nats.clone().unwrap_or_default(),
            user: self
                .nats_user
                .clone()
                .map(|u| (u, self.nats_password.clone().unwrap_or_default())),
            token: self.nats_token.clone(),
            tls: self.nats_tls,
            ca: self.nats_ca.clone(),
            client_cert: self.nats_cert.clone().zip(self.nats_key.clone()),
        }
    }
}

/// `sahne batch --nats`.
pub fn submit_job(
    args: &FarmArgs,
    job: &Job,
    state: &State,
    opts: RunOptions,
    tell: &dyn Fn(Event),
) -> Result<Report, Failure> {
    Ok(sahne_batch::farm::submit_job(&args.connect(), job, state, opts, tell)?)
}

/// Arguments of `sahne worker`.
#[derive(Args, Debug)]
pub struct WorkerArgs {
    #[command(flatten)]
    pub farm: FarmArgs,
    /// Render threads (default: all cores).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=1024))]
    pub threads: Option<u64>,
    /// Seconds the server waits for a sign of life before it gives a task to another worker
    /// (set when the first worker makes the consumer).
    #[arg(long, default_value_t = 30, value_parser = clap::value_parser!(u64).range(1..=3600))]
    pub ack_wait: u64,
    /// This worker's name in task states (default: host name and process id).
    #[arg(long)]
    pub name: Option<String>,
    /// Stop after this many tasks.
    #[arg(long)]
    pub max_tasks: Option<usize>,
    /// Stop after this many seconds without a task.
    #[arg(long, value_name = "SECONDS")]
    pub idle_exit: Option<u64>,
}

/// Works until SIGTERM or Ctrl-C: the task in hand is then given back at once.
pub fn worker(a: WorkerArgs) -> Result<(), Failure> {
    if a.farm.url().is_none() {
        return Err(bad_input(anyhow!("a worker needs --nats URL")));
    }
    let name = a.name.clone().unwrap_or_else(|| {
        let host = std::fs::read_to_string("/etc/hostname").unwrap_or_default();
        format!("{}-{}", host.trim(), std::process::id())
    });
    let opts = WorkerOptions {
        name,
        threads: a.threads.unwrap_or(0) as usize,
        ack_wait: Duration::from_secs(a.ack_wait),
        max_tasks: a.max_tasks,
        idle_exit: a.idle_exit.map(Duration::from_secs),
    };
    let rt = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build()?;
    let done = rt.block_on(async {
        let farm = Farm::open(&a.farm.connect()).await?;
        let stop = Arc::new(AtomicBool::new(false));
        let flag = stop.clone();
        tokio::spawn(async move {
            let mut term =
                tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()).ok();
            let term = async {
                match term.as_mut() {
                    Some(t) => t.recv().await,
                    None => std::future::pending().await,
                }
            };
            tokio::select! {
                _ = term => {},
                _ = tokio::signal::ctrl_c() => {},
            }
            flag.store(true, Ordering::Relaxed);
        });
        eprintln!("worker {} waiting for tasks at {}", opts.name, a.farm.url().unwrap_or_default());
        sahne_batch::farm::work(&farm, &opts, stop).await
    })?;
    eprintln!("worker: {done} tasks done");
    Ok(())
}

/// `sahne render SCENE --nats`: the frame in bands of `band_rows` tile rows.
pub fn render_bands(
    farm: &FarmArgs,
    scene: &Path,
    overrides: &crate::input::Overrides,
    band_rows: u32,
    out: &Path,
) -> Result<(), Failure> {
    let shown = scene.display().to_string();
    if sahne_io::gltf::is_gltf_path(&shown) {
        return Err(bad_input(anyhow!(
            "{shown}: --nats renders scene files; a model's pictures go through `sahne batch`"
        )));
    }
    let format = sahne_io::ImageFormat::from_path(&out.to_string_lossy()).ok_or_else(|| {
        bad_input(anyhow!("{}: the output must end in .png or .exr", out.display()))
    })?;
    let dir = scene.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let main = scene.file_name().map_or("scene".into(), |n| n.to_string_lossy().into_owned());
    let gather =
        Gather::new(dir, overrides.environment.as_deref().filter(|e| *e != Path::new("studio")));
    let environment = match (&overrides.environment, gather.environment_path()) {
        (_, Some(p)) => Some(p.to_string()),
        (Some(_), None) => Some("studio".to_string()),
        (None, None) => None,
    };
    let shot = Shot {
        width: overrides.width,
        height: overrides.height,
        samples: overrides.samples,
        seed: overrides.seed,
        max_depth: overrides.max_depth,
        integrator: overrides.integrator.map(Into::into),
        environment,
        exposure: overrides.exposure,
        tone_map: overrides.tone_map.map(Into::into),
        ..Default::default()
    };
    let mut spec = TaskSpec { kind: Kind::Scene, main, files: Default::default(), shot };
    let input = |e: TaskError| match e {
        TaskError::Input(m) => bad_input(anyhow!("{m}")),
        TaskError::Other(m) => Failure::Other(anyhow!("{m}")),
    };
    if let Some(p) = gather.environment_path() {
        sahne_io::AssetResolver::load(&gather, p)
            .map_err(|e| bad_input(anyhow!("--environment: {e}")))?;
    }
    // built here once, to read every file it needs and to know its rows
    let built = build(&spec, &gather, None).map_err(input)?;
    let rows = tile_rows(&built);
    drop(built);
    let bundle = gather.bundle();
    spec.files = bundle.hashes();
    let bytes =
        sahne_batch::farm::render_bands(&farm.connect(), &spec, &bundle, rows, band_rows, format)?
            .map_err(input)?;
    crate::render::write_atomically(out, &bytes)
}

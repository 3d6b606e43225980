//! `sahne worker`: pulls tasks one at a time, builds each from the files the task names (by
//! hash, fetched once and kept), renders it, stores its sums and state, and only then
//! acknowledges it.

use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use async_nats::jetstream::consumer::{pull, AckPolicy};
use async_nats::jetstream::AckKind;
use futures_util::StreamExt;
use sahne_io::gltf::Model;

use super::{doing, retry, Farm, FarmError, FarmTask, TaskState, CONSUMER, MAX_DELIVER, TASKS};
use crate::bundle::Bundle;
use crate::task::{build, render, TaskError};

/// How a worker runs.
#[derive(Clone, Debug)]
pub struct WorkerOptions {
    /// Its name in task states.
    pub name: String,
    /// Render threads (0: all cores).
    pub threads: usize,
    /// How long the server waits for an acknowledgement before it delivers a task again,
    /// when this worker makes the consumer.
    pub ack_wait: Duration,
    /// Stop after this many tasks (for tests and benchmarks; `None`: never).
    pub max_tasks: Option<usize>,
    /// Stop when idle this long (`None`: never).
    pub idle_exit: Option<Duration>,
}

/// The files and model a worker keeps between tasks.
#[derive(Default)]
struct Cache {
    files: HashMap<String, Arc<Vec<u8>>>,
    /// The last model imported: its main file's hash and the model.
    model: Option<(String, Arc<Model>)>,
}

/// Works until `stop` is raised (then a task being rendered is given back at once, to be
/// delivered to another worker), or as `opts` says. Returns the tasks done.
pub async fn work(
    farm: &Farm,
    opts: &WorkerOptions,
    stop: Arc<AtomicBool>,
) -> Result<usize, FarmError> {
    let stream = doing("opening the task stream", retry(|| farm.js.get_stream(TASKS)).await)?;
    let cfg = pull::Config {
        durable_name: Some(CONSUMER.into()),
        ack_policy: AckPolicy::Explicit,
        ack_wait: opts.ack_wait,
        max_deliver: MAX_DELIVER,
        ..Default::default()
    };
    let consumer = doing(
        "opening the workers' consumer",
        retry(|| stream.get_or_create_consumer(CONSUMER, cfg.clone())).await,
    )?;
    let pool = rayon::ThreadPoolBuilder::new().num_threads(opts.threads).build().map_err(|e| {
        FarmError { what: "starting render threads".into(), message: e.to_string() }
    })?;
    let pool = Arc::new(pool);
    let mut cache = Cache::default();
    let mut done = 0;
    let mut idle_since = Instant::now();
    while !stop.load(Ordering::Relaxed) && opts.max_tasks.is_none_or(|m| done < m) {
        if opts.idle_exit.is_some_and(|d| idle_since.elapsed() > d) {
            break;
        }
        let batch =
            consumer.fetch().max_messages(1).expires(Duration::from_secs(1)).messages().await;
        let Ok(mut batch) = batch else {
            // the server is away: try again soon
            tokio::time::sleep(Duration::from_millis(250)).await;
            continue;
        };
        while let Some(msg) = batch.next().await {
            let Ok(msg) = msg else { break };
            idle_since = Instant::now();
            let delivered = msg.info().map_or(1, |i| i.delivered);
            let task: FarmTask = match serde_json::from_slice(&msg.payload) {
                Ok(t) => t,
                Err(e) => {
                    eprintln!("worker: a task that is not one ({e}): dropped");
                    let _ = msg.double_ack_with(AckKind::Term).await;
                    continue;
                }
            };
            match one(farm, &task, &mut cache, &pool, &stop, &msg, opts.ack_wait).await {
                Ok(Some(seconds)) if seconds < 0.0 => {
                    // made before (its worker died before the ack): its state stands
                    let _ = msg.double_ack().await;
                }
                Ok(Some(seconds)) => {
                    let state = TaskState::Done { seconds, worker: opts.name.clone() };
                    farm.set_state(&task.id, &state).await?;
                    let _ = msg.double_ack().await;
                    done += 1;
                }
                // stopped: the task goes back at once (confirmed by the server before the worker
                // goes: a Nak only buffered would be lost with the process, and the task would
                // wait out its ack wait)
                Ok(None) => {
                    let _ = msg.double_ack_with(AckKind::Nak(None)).await;
                }
                Err(TaskError::Input(e)) => {
                    eprintln!("worker: task {} failed for good: {e}", task.id);
                    farm.set_state(&task.id, &TaskState::Failed { error: e, bad_input: true })
                        .await?;
                    let _ = msg.double_ack_with(AckKind::Term).await;
                }
                Err(TaskError::Other(e)) if delivered >= MAX_DELIVER => {
                    eprintln!("worker: task {} failed {delivered} times: {e}", task.id);
                    farm.set_state(&task.id, &TaskState::Failed { error: e, bad_input: false })
                        .await?;
                    let _ = msg.double_ack_with(AckKind::Term).await;
                }
                Err(TaskError::Other(e)) => {
                    eprintln!("worker: task {} failed, to be tried again: {e}", task.id);
                    let _ = msg.ack_with(AckKind::Nak(Some(Duration::from_secs(1)))).await;
                }
            }
        }
    }
    // whatever is still buffered (a Nak, an "in progress") reaches the server before the
    // process ends
    let _ = farm.client.flush().await;
    Ok(done)
}

/// Makes one task: `Some(seconds)` once its sums are stored (`Some(-1.0)`: they were stored
/// before), `None` when stopped.
async fn one(
    farm: &Farm,
    task: &FarmTask,
    cache: &mut Cache,
    pool: &Arc<rayon::ThreadPool>,
    stop: &Arc<AtomicBool>,
    msg: &async_nats::jetstream::Message,
    ack_wait: Duration,
) -> Result<Option<f64>, TaskError> {
    let other = |e: FarmError| TaskError::Other(e.to_string());
    // delivered again after its worker stored it but died before the ack: nothing to do
    if matches!(farm.state(&task.id).await.map_err(other)?, Some(TaskState::Done { .. }))
        && farm.results.info(&task.id).await.is_ok()
    {
        return Ok(Some(-1.0));
    }
    let start = Instant::now();
    let mut bundle = Bundle::new();
    for (path, hash) in &task.spec.files {
        let bytes = match cache.files.get(hash) {
            Some(b) => b.clone(),
            None => {
                let b = Arc::new(farm.get_asset(hash).await.map_err(other)?);
                cache.files.insert(hash.clone(), b.clone());
                b
            }
        };
        bundle.insert(path.clone(), bytes);
    }
    let main_hash = task.spec.files.get(&task.spec.main).cloned().unwrap_or_default();
    let model = cache.model.as_ref().filter(|(h, _)| *h == main_hash).map(|(_, m)| m.clone());
    let (spec, band, pool2) = (task.spec.clone(), task.band.clone(), pool.clone());
    let cancel = Arc::new(AtomicBool::new(false));
    let cancel2 = cancel.clone();
    let job = tokio::task::spawn_blocking(move || {
        pool2.install(|| {
            let model = match (model, spec.kind) {
                (Some(m), _) => Some(m),
                (None, crate::task::Kind::Model) => {
                    let bytes = sahne_io::AssetResolver::load(&bundle, &spec.main)
                        .map_err(|e| TaskError::Input(e.to_string()))?;
                    let m = sahne_io::gltf::import_gltf(&bytes, &spec.main, &bundle)
                        .map_err(|e| TaskError::Input(e.to_string()))?;
                    Some(Arc::new(m))
                }
                (None, crate::task::Kind::Scene) => None,
            };
            let built = build(&spec, &bundle, model.clone())?;
            let sums =
                render(&built, if band.is_some() { None } else { spec.shot.noise }, band, &cancel2);
            Ok::<_, TaskError>((sums, model))
        })
    });
    tokio::pin!(job);
    // "in progress" well within the ack wait, so that a live worker keeps its task; a stop is
    // looked for four times a second
    let every = (ack_wait / 3).max(Duration::from_millis(100));
    let mut last = Instant::now();
    let mut tick = tokio::time::interval(Duration::from_millis(250));
    let (sums, model) = loop {
        tokio::select! {
            r = &mut job => break r.map_err(|e| TaskError::Other(format!("the render stopped: {e}")))??,
            _ = tick.tick() => {
                if stop.load(Ordering::Relaxed) {
                    cancel.store(true, Ordering::Relaxed);
                }
                if last.elapsed() >= every {
                    last = Instant::now();
                    let _ = msg.ack_with(AckKind::Progress).await;
                }
            }
        }
    };
    if let Some(m) = model {
        cache.model = Some((main_hash, m));
    }
    let Some(sums) = sums else { return Ok(None) };
    let bytes = sums.to_bytes();
    doing("storing the sums", farm.results.put(task.id.as_str(), &mut &bytes[..]).await)
        .map_err(other)?;
    Ok(Some(start.elapsed().as_secs_f64()))
}

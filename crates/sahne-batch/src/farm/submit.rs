//! Sending work to the farm and putting the answers together: a job's pictures
//! (`sahne batch --nats`) or one large frame in bands (`sahne render --nats`).

use std::collections::{BTreeMap, HashMap};
use std::time::{Duration, Instant};

use async_nats::HeaderMap;
use futures_util::StreamExt;
use sahne_io::ImageFormat;

use super::{
    doing, read_object, retry, task_id, Connect, Farm, FarmError, FarmTask, TaskState, TASK_SUBJECT,
};
use crate::bundle::Bundle;
use crate::job::Job;
use crate::local::{entry, fail, failed_product, make_sheet, save, Event, RunOptions};
use crate::plan::{prepare, Output, Sheet};
use crate::report::{Entry, Report, Status};
use crate::state::State;
use crate::sums::{assemble, Sums};
use crate::task::{Band, TaskError, TaskSpec};

/// What became of a task sent.
pub type Submitted = Result<Sums, TaskError>;

/// A fresh job id: the time and the process, in hex.
fn job_id() -> String {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos());
    format!("{:x}{:x}", nanos, std::process::id())
}

/// Puts the bundle's files into the object store (each once).
async fn upload(farm: &Farm, bundle: &Bundle) -> Result<(), FarmError> {
    for (_, bytes) in bundle.files() {
        farm.put_asset(bytes).await?;
    }
    Ok(())
}

/// Sends `tasks` (those already done on the farm are taken as they are) and hands each one's
/// outcome to `done` as it comes, until all have come.
pub async fn run_tasks(
    farm: &Farm,
    tasks: Vec<FarmTask>,
    mut done: impl FnMut(&FarmTask, Submitted),
) -> Result<(), FarmError> {
    let mut waiting: HashMap<String, FarmTask> = HashMap::new();
    // watch before sending, so that no answer can come unseen
    let mut watch = doing("watching task states", farm.jobs.watch("task.>").await)?;
    for t in tasks {
        if waiting.contains_key(&t.id) {
            continue;
        }
        match farm.state(&t.id).await? {
            Some(TaskState::Done { .. }) if farm.results.info(&t.id).await.is_ok() => {
                let r = fetch(farm, &t.id).await;
                done(&t, r);
                continue;
            }
            // a failure of an earlier job is tried again
            Some(_) => {
                let _ = farm.jobs.delete(format!("task.{}", t.id)).await;
            }
            None => {}
        }
        let payload: bytes::Bytes = serde_json::to_vec(&t).unwrap_or_default().into();
        let mut headers = HeaderMap::new();
        headers.insert("Nats-Msg-Id", t.id.as_str());
        let subject = format!("{TASK_SUBJECT}.{}", t.job);
        let sent = retry(|| async {
            let ack = farm
                .js
                .publish_with_headers(subject.clone(), headers.clone(), payload.clone())
                .await?;
            ack.await.map_err(|e| async_nats::Error::from(e.to_string()))
        })
        .await;
        doing("sending a task", sent)?;
        waiting.insert(t.id.clone(), t);
    }
    let mut rescan = tokio::time::interval(Duration::from_secs(2));
    while !waiting.is_empty() {
        let id = tokio::select! {
            e = watch.next() => match e {
                Some(Ok(entry)) => entry.key.strip_prefix("task.").map(str::to_string),
                // the server went away: watch again once it is back, and look at every task
                _ => {
                    tokio::time::sleep(Duration::from_millis(250)).await;
                    if let Ok(w) = farm.jobs.watch("task.>").await {
                        watch = w;
                    }
                    None
                }
            },
            _ = rescan.tick() => None,
        };
        let ids: Vec<String> = match id {
            Some(id) => vec![id],
            None => waiting.keys().cloned().collect(),
        };
        for id in ids {
            if !waiting.contains_key(&id) {
                continue;
            }
            let outcome = match farm.state(&id).await {
                Ok(Some(TaskState::Done { .. })) => fetch(farm, &id).await,
                Ok(Some(TaskState::Failed { error, bad_input })) => {
                    Err(if bad_input { TaskError::Input(error) } else { TaskError::Other(error) })
                }
                _ => continue,
            };
            if let Some(t) = waiting.remove(&id) {
                done(&t, outcome);
            }
        }
    }
    Ok(())
}

/// The sums of a task done.
async fn fetch(farm: &Farm, id: &str) -> Submitted {
    let bytes =
        read_object(&farm.results, id).await.map_err(|e| TaskError::Other(e.to_string()))?;
    Sums::from_bytes(&bytes).map_err(|e| TaskError::Other(format!("the sums of task {id}: {e}")))
}

/// A runtime for the farm's client.
fn runtime() -> Result<tokio::runtime::Runtime, FarmError> {
    doing(
        "starting the farm client",
        tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build(),
    )
}

/// `sahne batch --nats`: the job's pictures rendered by the farm's workers, written here as
/// [`crate::local::run_local`] writes them (same files, same state, same report).
pub fn submit_job(
    c: &Connect,
    job: &Job,
    state: &State,
    opts: RunOptions,
    tell: &dyn Fn(Event),
) -> Result<Report, FarmError> {
    let start = Instant::now();
    let rt = runtime()?;
    rt.block_on(async {
        let farm = Farm::open(c).await?;
        let id = job_id();
        let mut slots: Vec<Option<Entry>> = Vec::new();
        let mut pictures: BTreeMap<String, Vec<(usize, Output)>> = BTreeMap::new();
        let mut sheets: Vec<(usize, Sheet)> = Vec::new();
        let mut tasks = Vec::new();
        for p in &job.products {
            let prepared = match prepare(job, p) {
                Ok(prep) => prep,
                Err(e) => {
                    tell(Event::Planned(1));
                    let e = failed_product(&p.name, &e);
                    tell(Event::Finished(&e));
                    slots.push(Some(e));
                    continue;
                }
            };
            tell(Event::Planned(prepared.outputs.len() + prepared.sheets.len()));
            upload(&farm, &prepared.bundle).await?;
            for o in &prepared.outputs {
                if !opts.force && state.is_current(&o.path, &o.key) {
                    let e = entry(o, Status::Skipped);
                    tell(Event::Finished(&e));
                    slots.push(Some(e));
                    continue;
                }
                let band = None;
                let t = FarmTask {
                    job: id.clone(),
                    id: task_id(&o.spec, &band),
                    spec: o.spec.clone(),
                    band,
                };
                pictures.entry(t.id.clone()).or_default().push((slots.len(), o.clone()));
                slots.push(None);
                tasks.push(t);
            }
            for s in prepared.sheets {
                sheets.push((slots.len(), s));
                slots.push(None);
            }
        }
        let record = serde_json::json!({ "job": job.file, "tasks": tasks.len() });
        let _ = farm
            .jobs
            .put(format!("job.{id}"), serde_json::to_vec(&record).unwrap_or_default().into())
            .await;
        let started = Instant::now();
        run_tasks(&farm, tasks, |t, outcome| {
            for (slot, o) in pictures.remove(&t.id).unwrap_or_default() {
                let mut e = entry(&o, Status::Rendered);
                let made = outcome.clone().and_then(|sums| save(&o, &sums, state));
                e.seconds = started.elapsed().as_secs_f64();
                let e = match made {
                    Ok(()) => e,
                    Err(err) => fail(e, &err),
                };
                tell(Event::Finished(&e));
                slots[slot] = Some(e);
            }
        })
        .await?;
        for (slot, sheet) in &sheets {
            let e = make_sheet(sheet, state, opts);
            tell(Event::Finished(&e));
            slots[*slot] = Some(e);
        }
        let mut report = Report { job: job.file.clone(), on: c.url.clone(), ..Default::default() };
        slots.into_iter().flatten().for_each(|e| report.push(e));
        report.seconds = start.elapsed().as_secs_f64();
        Ok(report)
    })
}

/// `sahne render --nats`: one picture in bands of `band_rows` tile rows (of `rows`), each a
/// task, put together here and encoded as `format`: the picture `sahne render` makes, to the
/// bit.
pub fn render_bands(
    c: &Connect,
    spec: &TaskSpec,
    bundle: &Bundle,
    rows: u32,
    band_rows: u32,
    format: ImageFormat,
) -> Result<Result<Vec<u8>, TaskError>, FarmError> {
    let rt = runtime()?;
    rt.block_on(async {
        let farm = Farm::open(c).await?;
        upload(&farm, bundle).await?;
        let job = job_id();
        let bands: Vec<Band> = (0..rows)
            .step_by(band_rows.max(1) as usize)
            .map(|r| r..(r + band_rows).min(rows))
            .collect();
        let tasks: Vec<FarmTask> = bands
            .into_iter()
            .map(|b| {
                let band = Some(b);
                FarmTask { job: job.clone(), id: task_id(spec, &band), spec: spec.clone(), band }
            })
            .collect();
        let mut parts = Vec::new();
        let mut failed = None;
        run_tasks(&farm, tasks, |_, outcome| match outcome {
            Ok(s) => parts.push(s),
            Err(e) => failed = Some(e),
        })
        .await?;
        if let Some(e) = failed {
            return Ok(Err(e));
        }
        Ok(assemble(&parts, format).map_err(TaskError::Other))
    })
}

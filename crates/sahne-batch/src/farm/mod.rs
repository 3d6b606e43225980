//! A job's pictures on many machines through NATS JetStream (`docs/farm.md`):
//! - tasks (a picture, or a band of tile rows of a large one) in the work-queue stream
//!   `SAHNE_TASKS`, pulled one at a time by the durable consumer `sahne-workers`;
//! - the pictures' files in the object store `sahne-assets`, named by their SHA-256, put once
//!   and cached by each worker;
//! - each task's sums in the object store `sahne-results`, named by the task's id (its
//!   content key, and band), so that a task done twice writes the same object;
//! - each task's state (done, or failed and why) and each job's record in the key-value bucket
//!   `sahne-jobs`.
//!
//! A worker acknowledges a task only after its sums and state are stored, and tells the server
//! "in progress" while it renders, so that a task is delivered again only when its worker died.

mod submit;
mod worker;

use std::path::PathBuf;
use std::time::Duration;

use async_nats::jetstream::{self, kv, object_store, stream};
use serde::{Deserialize, Serialize};
use tokio::io::AsyncReadExt;

pub use submit::{render_bands, run_tasks, submit_job, Submitted};
pub use worker::{work, WorkerOptions};

use crate::bundle::sha256_hex;
use crate::task::{Band, TaskSpec};

/// The work-queue stream of tasks.
pub const TASKS: &str = "SAHNE_TASKS";
/// The subjects of tasks: `sahne.task.JOB`.
pub const TASK_SUBJECT: &str = "sahne.task";
/// The workers' durable pull consumer.
pub const CONSUMER: &str = "sahne-workers";
/// The object store of the pictures' files.
pub const ASSETS: &str = "sahne-assets";
/// The object store of the tasks' sums.
pub const RESULTS: &str = "sahne-results";
/// The key-value bucket of task states and job records.
pub const JOBS: &str = "sahne-jobs";
/// How often a task is delivered before it counts as failed.
pub const MAX_DELIVER: i64 = 5;

/// How to reach the NATS server: its URL and, passed through to NATS, the credentials and TLS.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Connect {
    /// `nats://HOST:4222` (or `tls://`).
    pub url: String,
    /// User and password.
    pub user: Option<(String, String)>,
    /// An authentication token.
    pub token: Option<String>,
    /// Require TLS.
    pub tls: bool,
    /// A root certificate (PEM) to trust the server by.
    pub ca: Option<PathBuf>,
    /// A client certificate and its key (PEM), for servers that verify clients.
    pub client_cert: Option<(PathBuf, PathBuf)>,
}

/// A farm error, with what was being done.
#[derive(Debug, thiserror::Error)]
#[error("{what}: {message}")]
pub struct FarmError {
    /// What was being done.
    pub what: String,
    /// The error.
    pub message: String,
}

/// `result.map_err` that names what was done.
pub(crate) fn doing<T, E: std::fmt::Display>(what: &str, r: Result<T, E>) -> Result<T, FarmError> {
    r.map_err(|e| FarmError { what: what.to_string(), message: e.to_string() })
}

/// A task as it travels: a picture or a band of one, and the job it belongs to.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FarmTask {
    /// The job that sent it.
    pub job: String,
    /// [`task_id`] of `spec` and `band`.
    pub id: String,
    /// The picture.
    pub spec: TaskSpec,
    /// Its tile rows, or all of it.
    pub band: Option<Band>,
}

/// A task's id: its picture's key and its band (`KEY` or `KEY-ROW0-ROW1`).
pub fn task_id(spec: &TaskSpec, band: &Option<Band>) -> String {
    match band {
        Some(b) => format!("{}-{}-{}", spec.key(), b.start, b.end),
        None => spec.key(),
    }
}

/// A task's state in `sahne-jobs` under `task.ID`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "state", rename_all = "lowercase")]
pub enum TaskState {
    /// Its sums are in `sahne-results`.
    Done {
        /// Seconds its render took.
        seconds: f64,
        /// The worker's name.
        worker: String,
    },
    /// It could not be made.
    Failed {
        /// Why.
        error: String,
        /// The input's fault: it was not tried again.
        bad_input: bool,
    },
}

/// The farm's streams and buckets, made if missing.
#[derive(Clone)]
pub struct Farm {
    /// The connection.
    pub client: async_nats::Client,
    /// JetStream.
    pub js: jetstream::Context,
    /// `sahne-assets`.
    pub assets: object_store::ObjectStore,
    /// `sahne-results`.
    pub results: object_store::ObjectStore,
    /// `sahne-jobs`.
    pub jobs: kv::Store,
}

impl Farm {
    /// Connects and opens (or makes) the stream and buckets. The connection reconnects for
    /// as long as the process lives.
    pub async fn open(c: &Connect) -> Result<Farm, FarmError> {
        let mut o = async_nats::ConnectOptions::new()
            .name("sahne")
            .max_reconnects(None)
            .connection_timeout(Duration::from_secs(5));
        if let Some((u, p)) = &c.user {
            o = o.user_and_password(u.clone(), p.clone());
        }
        if let Some(t) = &c.token {
            o = o.token(t.clone());
        }
        if c.tls {
            o = o.require_tls(true);
        }
        if let Some(ca) = &c.ca {
            o = o.add_root_certificates(ca.clone());
        }
        if let Some((cert, key)) = &c.client_cert {
            o = o.add_client_certificate(cert.clone(), key.clone());
        }
        let client = doing(&format!("connecting to {}", c.url), connect(o, &c.url).await)?;
        let js = jetstream::new(client.clone());
        let tasks = stream::Config {
            name: TASKS.into(),
            subjects: vec![format!("{TASK_SUBJECT}.>")],
            retention: stream::RetentionPolicy::WorkQueue,
            storage: stream::StorageType::File,
            duplicate_window: Duration::from_secs(120),
            ..Default::default()
        };
        doing("opening the task stream", retry(|| js.get_or_create_stream(tasks.clone())).await)?;
        let assets = open_objects(&js, ASSETS).await?;
        let results = open_objects(&js, RESULTS).await?;
        // the bucket's stream made by the key-value conventions (`KV_NAME` over
        // `$KV.NAME.>`, one value a key), as the client's own `create_key_value` makes it:
        // that call first asks for the account's details, which Debian's server 2.9 answers
        // in a form the client does not read
        let bucket = stream::Config {
            name: format!("KV_{JOBS}"),
            subjects: vec![format!("$KV.{JOBS}.>")],
            max_messages_per_subject: 1,
            storage: stream::StorageType::File,
            allow_rollup: true,
            deny_delete: true,
            allow_direct: true,
            discard: stream::DiscardPolicy::New,
            ..Default::default()
        };
        doing("opening the job bucket", retry(|| js.get_or_create_stream(bucket.clone())).await)?;
        let jobs = doing("opening the job bucket", js.get_key_value(JOBS).await)?;
        Ok(Farm { client, js, assets, results, jobs })
    }

    /// Puts `bytes` into `sahne-assets` under their SHA-256, unless it is there.
    pub async fn put_asset(&self, bytes: &[u8]) -> Result<String, FarmError> {
        let hash = sha256_hex(bytes);
        if self.assets.info(&hash).await.is_ok() {
            return Ok(hash);
        }
        doing("storing a file", self.assets.put(hash.as_str(), &mut &bytes[..]).await)?;
        Ok(hash)
    }

    /// The file `hash` from `sahne-assets`, checked against its hash.
    pub async fn get_asset(&self, hash: &str) -> Result<Vec<u8>, FarmError> {
        let bytes = read_object(&self.assets, hash).await?;
        if sha256_hex(&bytes) != hash {
            return Err(FarmError {
                what: format!("the file {hash}"),
                message: "its bytes are not its hash".into(),
            });
        }
        Ok(bytes)
    }

    /// The state of task `id`, if it has one.
    pub async fn state(&self, id: &str) -> Result<Option<TaskState>, FarmError> {
        let v = doing("reading a task's state", self.jobs.get(format!("task.{id}")).await)?;
        Ok(v.and_then(|b| serde_json::from_slice(&b).ok()))
    }

    /// Sets the state of task `id`.
    pub async fn set_state(&self, id: &str, s: &TaskState) -> Result<(), FarmError> {
        let json = serde_json::to_vec(s).unwrap_or_default();
        doing("storing a task's state", self.jobs.put(format!("task.{id}"), json.into()).await)
            .map(|_| ())
    }
}

/// Connects, trying again for a minute while the server is not there yet (a farm starting up);
/// refused credentials, TLS and a bad URL fail at once.
async fn connect(
    o: async_nats::ConnectOptions,
    url: &str,
) -> Result<async_nats::Client, async_nats::ConnectError> {
    use async_nats::ConnectErrorKind as K;
    let deadline = tokio::time::Instant::now() + Duration::from_secs(60);
    loop {
        match o.clone().connect(url).await {
            Ok(c) => return Ok(c),
            Err(e)
                if matches!(e.kind(), K::Io | K::TimedOut | K::Dns)
                    && tokio::time::Instant::now() < deadline =>
            {
                tokio::time::sleep(Duration::from_millis(250)).await;
            }
            Err(e) => return Err(e),
        }
    }
}

/// Reads the whole object `name`.
pub async fn read_object(
    store: &object_store::ObjectStore,
    name: &str,
) -> Result<Vec<u8>, FarmError> {
    let mut obj = doing(&format!("fetching {name}"), store.get(name).await)?;
    let mut bytes = Vec::new();
    doing(&format!("reading {name}"), obj.read_to_end(&mut bytes).await)?;
    Ok(bytes)
}

async fn open_objects(
    js: &jetstream::Context,
    name: &str,
) -> Result<object_store::ObjectStore, FarmError> {
    if let Ok(s) = js.get_object_store(name).await {
        return Ok(s);
    }
    let cfg = object_store::Config {
        bucket: name.into(),
        storage: stream::StorageType::File,
        ..Default::default()
    };
    match js.create_object_store(cfg).await {
        Ok(s) => Ok(s),
        // made by another process meanwhile
        Err(e) => js
            .get_object_store(name)
            .await
            .map_err(|_| FarmError { what: format!("opening {name}"), message: e.to_string() }),
    }
}

/// `f` tried again while the server is starting or restarting (up to a minute).
pub(crate) async fn retry<T, E, F, Fut>(mut f: F) -> Result<T, E>
where
    F: FnMut() -> Fut,
    Fut: std::future::Future<Output = Result<T, E>>,
{
    let mut wait = Duration::from_millis(100);
    let deadline = tokio::time::Instant::now() + Duration::from_secs(60);
    loop {
        match f().await {
            Ok(v) => return Ok(v),
            Err(e) if tokio::time::Instant::now() + wait > deadline => return Err(e),
            Err(_) => {
                tokio::time::sleep(wait).await;
                wait = (wait * 2).min(Duration::from_secs(2));
            }
        }
    }
}

//! The farm's own cost per task, without rendering: N tiny tasks sent through a NATS server by
//! the submitter's code (`run_tasks`), taken by K simulated workers that do what a worker does
//! around a render (pull one, fetch nothing, store a result and a state, acknowledge).
//!
//! `cargo run --release -p sahne-batch --example farm_throughput -- nats://127.0.0.1:4222 100000 16`

use std::sync::Arc;
use std::time::{Duration, Instant};

use async_nats::jetstream::consumer::{pull, AckPolicy};
use futures_util::StreamExt;
use sahne_batch::farm::{run_tasks, task_id, Connect, Farm, FarmTask, TaskState, CONSUMER, TASKS};
use sahne_batch::task::{Kind, Shot, TaskSpec};

#[tokio::main]
async fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let url = args.get(1).cloned().unwrap_or_else(|| "nats://127.0.0.1:4222".into());
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(10_000);
    let k: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(8);
    let farm = Farm::open(&Connect { url, ..Default::default() }).await?;
    let stream = farm.js.get_stream(TASKS).await?;
    let cfg = pull::Config {
        durable_name: Some(CONSUMER.into()),
        ack_policy: AckPolicy::Explicit,
        ack_wait: Duration::from_secs(30),
        ..Default::default()
    };
    let consumer = Arc::new(stream.get_or_create_consumer(CONSUMER, cfg).await?);
    // the sums of a one-pixel picture
    let mut tile =
        sahne_core::film::TileSums::new(sahne_core::film::Tile { x0: 0, y0: 0, x1: 1, y1: 1 });
    tile.samples = 1;
    let sums = sahne_batch::sums::Sums {
        width: 1,
        height: 1,
        transparent: false,
        display: Default::default(),
        tiles: vec![tile],
    };
    let result = Arc::new(sums.to_bytes());
    for w in 0..k {
        let (farm, consumer, result) = (farm.clone(), consumer.clone(), result.clone());
        tokio::spawn(async move {
            loop {
                let Ok(mut batch) = consumer
                    .fetch()
                    .max_messages(1)
                    .expires(Duration::from_secs(1))
                    .messages()
                    .await
                else {
                    continue;
                };
                while let Some(Ok(msg)) = batch.next().await {
                    let Ok(t) = serde_json::from_slice::<FarmTask>(&msg.payload) else { continue };
                    let _ = farm.results.put(t.id.as_str(), &mut &result[..]).await;
                    let _ = farm
                        .set_state(
                            &t.id,
                            &TaskState::Done { seconds: 0.0, worker: format!("sim{w}") },
                        )
                        .await;
                    let _ = msg.ack().await;
                }
            }
        });
    }
    // a fresh run's tasks: seeds not used before
    let base = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH)?.as_secs() << 20;
    let tasks: Vec<FarmTask> = (0..n)
        .map(|i| {
            let shot = Shot {
                seed: Some(base + i as u64),
                width: Some(1),
                samples: Some(1),
                ..Default::default()
            };
            let spec = TaskSpec {
                kind: Kind::Scene,
                main: "s.toml".into(),
                files: Default::default(),
                shot,
            };
            FarmTask { job: "throughput".into(), id: task_id(&spec, &None), spec, band: None }
        })
        .collect();
    let start = Instant::now();
    let mut failed = 0usize;
    run_tasks(&farm, tasks, |_, r| failed += r.is_err() as usize).await?;
    assert_eq!(failed, 0, "every task's sums came back");
    let s = start.elapsed().as_secs_f64();
    println!(
        "{n} tasks, {k} simulated workers: {s:.1} s, {:.0} tasks/s ({:.2} ms a task)",
        n as f64 / s,
        1000.0 * s / n as f64
    );
    Ok(())
}

//! A task that cannot be made for a reason that will not change is terminated, not tried again,
//! and reported with its reason; a task sent twice is made once, and one delivered again after
//! it was made is not made again. A real `nats-server -js`.

use std::collections::BTreeMap;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;

use sahne_batch::farm::{
    run_tasks, task_id, work, Connect, Farm, FarmTask, WorkerOptions, CONSUMER, TASKS,
};
use sahne_batch::task::{Kind, Shot, TaskError, TaskSpec};
use sahne_testkit::nats::{available, NatsServer};

fn options() -> WorkerOptions {
    WorkerOptions {
        name: "test".into(),
        threads: 1,
        ack_wait: Duration::from_secs(2),
        max_tasks: None,
        idle_exit: Some(Duration::from_secs(3)),
    }
}

#[test]
fn a_bad_model_is_terminated_at_its_first_delivery_and_reported() {
    if !available() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("sahne-farm-fail-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let nats = NatsServer::start(&dir.join("store"));
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let farm = Farm::open(&Connect { url: nats.url(), ..Default::default() }).await.unwrap();
        let broken = br#"{"asset": {"version": "2.0"}, "meshes": [{"primitives": [{"attributes": {"POSITION": 7}}]}]}"#;
        let hash = farm.put_asset(broken).await.unwrap();
        let spec = TaskSpec {
            kind: Kind::Model,
            main: "broken.gltf".into(),
            files: BTreeMap::from([("broken.gltf".to_string(), hash)]),
            shot: Shot { width: Some(8), samples: Some(1), ..Default::default() },
        };
        let t = FarmTask { job: "j".into(), id: task_id(&spec, &None), spec, band: None };
        let worker = {
            let farm = farm.clone();
            tokio::spawn(async move { work(&farm, &options(), Arc::new(AtomicBool::new(false))).await })
        };
        let mut outcomes = Vec::new();
        // the same task twice in one job: sent once, answered for both
        run_tasks(&farm, vec![t.clone(), t.clone()], |task, r| outcomes.push((task.id.clone(), r))).await.unwrap();
        assert_eq!(outcomes.len(), 1, "one task");
        match &outcomes[0].1 {
            Err(TaskError::Input(m)) => assert!(m.contains("broken.gltf"), "{m}"),
            other => panic!("a bad input, not {other:?}"),
        }
        let done = worker.await.unwrap().unwrap();
        assert_eq!(done, 0, "nothing was made");
        let mut stream = farm.js.get_stream(TASKS).await.unwrap();
        assert_eq!(stream.info().await.unwrap().state.messages, 0, "the task left the queue");
        let mut c: async_nats::jetstream::consumer::PullConsumer = stream.get_consumer(CONSUMER).await.unwrap();
        let info = c.info().await.unwrap();
        assert_eq!((info.num_redelivered, info.num_ack_pending), (0, 0), "delivered once, not again");
    });
    drop(nats);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_task_delivered_again_after_it_was_made_is_acknowledged_as_it_stands() {
    if !available() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("sahne-farm-again-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let nats = NatsServer::start(&dir.join("store"));
    let model = dir.join("cube.gltf");
    sahne_testkit::models::write_variant_cube(&model, &[("red", [0.8, 0.1, 0.1])]).unwrap();
    let rt = tokio::runtime::Runtime::new().unwrap();
    rt.block_on(async {
        let farm = Farm::open(&Connect { url: nats.url(), ..Default::default() }).await.unwrap();
        let hash = farm.put_asset(&std::fs::read(&model).unwrap()).await.unwrap();
        let spec = TaskSpec {
            kind: Kind::Model,
            main: "cube.gltf".into(),
            files: BTreeMap::from([("cube.gltf".to_string(), hash)]),
            shot: Shot { width: Some(12), samples: Some(2), ..Default::default() },
        };
        let t = FarmTask { job: "j".into(), id: task_id(&spec, &None), spec, band: None };
        let stop = Arc::new(AtomicBool::new(false));
        let worker = {
            let (farm, stop) = (farm.clone(), stop.clone());
            tokio::spawn(async move { work(&farm, &options(), stop).await })
        };
        let mut first = None;
        run_tasks(&farm, vec![t.clone()], |_, r| first = Some(r.unwrap())).await.unwrap();
        let state = farm.state(&t.id).await.unwrap();
        let stored = sahne_batch::farm::read_object(&farm.results, &t.id).await.unwrap();
        // as if its worker had died after storing it, before the ack: the message comes again
        let payload = serde_json::to_vec(&t).unwrap();
        farm.js.publish("sahne.task.again", payload.into()).await.unwrap().await.unwrap();
        let mut stream = farm.js.get_stream(TASKS).await.unwrap();
        let start = std::time::Instant::now();
        while stream.info().await.unwrap().state.messages > 0 {
            assert!(start.elapsed() < Duration::from_secs(20), "the task was not taken");
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        stop.store(true, std::sync::atomic::Ordering::Relaxed);
        assert_eq!(worker.await.unwrap().unwrap(), 1, "made once");
        assert_eq!(farm.state(&t.id).await.unwrap(), state, "its state stands");
        let again = sahne_batch::farm::read_object(&farm.results, &t.id).await.unwrap();
        assert!(again == stored && first.unwrap().to_bytes() == stored, "one result");
    });
    drop(nats);
    let _ = std::fs::remove_dir_all(&dir);
}

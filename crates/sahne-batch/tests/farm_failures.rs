//! A task that cannot be made for a reason that will not change is terminated, not tried again,
//! and reported with its reason; a task sent twice is made once. A real `nats-server -js`.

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

//! `sahne serve --nats`: `/api/render` on a farm (a real `nats-server -js` and a worker in this
//! process) answers the picture this server renders itself, to the byte; a bad scene is still
//! refused here, before the farm sees it.

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use sahne_batch::farm::{work, Connect, Farm, WorkerOptions};
use sahne_testkit::nats::{available, NatsServer};

use crate::util::*;

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn render_on_a_farm_is_the_servers_own_render() {
    if !available() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("sahne-serve-farm-{}", std::process::id()));
    let nats = NatsServer::start(&dir.join("store"));
    let connect = Connect { url: nats.url(), ..Default::default() };
    let farmed = start_with(ServerConfig { farm: Some(connect.clone()), ..config() }).await;
    let here = start().await;
    let farm = Farm::open(&connect).await.unwrap();
    let stop = Arc::new(AtomicBool::new(false));
    let opts = WorkerOptions {
        name: "test".into(),
        threads: 1,
        ack_wait: Duration::from_secs(5),
        max_tasks: None,
        idle_exit: None,
    };
    let worker = {
        let (farm, stop) = (farm.clone(), stop.clone());
        tokio::spawn(async move { work(&farm, &opts, stop).await })
    };
    let scene = sphere_scene(40, 30, 3);
    let a = here.post_toml("/api/render?seed=7", &scene).await;
    let b = farmed.post_toml("/api/render?seed=7", &scene).await;
    assert_eq!((a.status(), b.status()), (StatusCode::OK, StatusCode::OK));
    assert_eq!(b.headers()["content-type"], "image/png");
    let (a, b) = (a.bytes().await.unwrap(), b.bytes().await.unwrap());
    assert!(a == b, "the farm's picture is the server's");
    // refused here: nothing is sent to the farm
    let res = farmed.post_toml("/api/render", "version = 1\n[render]\nwidth = -3\n").await;
    assert_eq!(res.status(), StatusCode::BAD_REQUEST);
    stop.store(true, std::sync::atomic::Ordering::Relaxed);
    assert_eq!(worker.await.unwrap().unwrap(), 1, "one task was rendered");
    drop(nats);
    let _ = std::fs::remove_dir_all(&dir);
}

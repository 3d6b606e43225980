//! The farm with a real `nats-server -js` on 127.0.0.1 (started by the tests, its store in a
//! temporary folder) and real `sahne worker` processes: the catalogue's files are those of a
//! local batch, to the byte, through a worker killed mid-job and a server restarted mid-job;
//! a large frame in bands is `sahne render`'s frame.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

use sahne_testkit::models::write_variant_cube;
use sahne_testkit::nats::{available, NatsServer};

fn sahne(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sahne")).args(args).output().expect("sahne runs")
}

fn spawn(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_sahne"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("sahne starts")
}

fn worker(url: &str) -> Child {
    spawn(&["worker", "--nats", url, "--threads", "1", "--ack-wait", "2", "--idle-exit", "60"])
}

fn folder(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sahne-farm-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn text(o: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr))
}

/// Two products of two variants in four frames (16 pictures and 4 sheets), in `dir`.
fn catalogue(dir: &Path, samples: u32) -> PathBuf {
    write_variant_cube(
        &dir.join("mug.gltf"),
        &[("red", [0.8, 0.1, 0.1]), ("blue", [0.1, 0.1, 0.8])],
    )
    .unwrap();
    write_variant_cube(
        &dir.join("box.gltf"),
        &[("oak", [0.6, 0.4, 0.2]), ("ash", [0.8, 0.8, 0.7])],
    )
    .unwrap();
    let job = dir.join("cat.toml");
    let text = format!(
        "output = \"out/{{product}}/{{variant}}/{{frame:02}}.png\"\nsheet = \"out/{{product}}/{{variant}}/sheet.png\"\n\
         [defaults]\nwidth = 32\nsamples = {samples}\nframes = 4\nvariants = \"all\"\n\
         [[product]]\nmodel = \"mug.gltf\"\n[[product]]\nmodel = \"box.gltf\"\n"
    );
    std::fs::write(&job, text).unwrap();
    job
}

/// Every file under `dir/out`, by path relative to it, with its bytes.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.join("out")];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let rel = p.strip_prefix(dir).unwrap().display().to_string();
                out.push((rel, std::fs::read(&p).unwrap()));
            }
        }
    }
    out.sort();
    out
}

/// The local batch's files of the same catalogue.
fn local(name: &str, samples: u32) -> Vec<(String, Vec<u8>)> {
    let dir = folder(name);
    let job = catalogue(&dir, samples);
    let run = sahne(&["batch", job.to_str().unwrap(), "--quiet"]);
    assert!(run.status.success(), "{}", text(&run));
    let f = files(&dir);
    std::fs::remove_dir_all(&dir).unwrap();
    f
}

fn report(dir: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir.join("cat.report.json")).unwrap()).unwrap()
}

/// Waits until `dir/out` holds at least `n` pictures.
fn wait_for_files(dir: &Path, n: usize) {
    let start = Instant::now();
    while !dir.join("out").exists()
        || files(dir).iter().filter(|(p, _)| !p.ends_with("sheet.png")).count() < n
    {
        assert!(start.elapsed() < Duration::from_secs(120), "no pictures came");
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn stop(mut c: Child) {
    let _ = c.kill();
    let _ = c.wait();
}

#[test]
fn a_catalogue_on_two_workers_is_the_local_batch_and_a_rerun_sends_nothing() {
    if !available() {
        return;
    }
    let dir = folder("two");
    let nats = NatsServer::start(&dir.join("store"));
    let url = nats.url();
    let workers = [worker(&url), worker(&url)];
    let job = catalogue(&dir, 2);
    let run = sahne(&["batch", job.to_str().unwrap(), "--nats", &url]);
    assert!(run.status.success(), "{}", text(&run));
    let r = report(&dir);
    assert_eq!(
        (r["rendered"].as_u64(), r["failed"].as_u64()),
        (Some(20), Some(0)),
        "{}",
        text(&run)
    );
    assert_eq!(r["on"], url.as_str());
    let farm = files(&dir);
    assert_eq!(farm.len(), 24, "16 pictures, 4 sheets and their layouts");
    assert!(farm == local("two-local", 2), "the farm's files are the local batch's");
    let again = sahne(&["batch", job.to_str().unwrap(), "--nats", &url]);
    assert!(again.status.success(), "{}", text(&again));
    let r = report(&dir);
    assert_eq!((r["rendered"].as_u64(), r["skipped"].as_u64()), (Some(0), Some(20)));
    workers.into_iter().for_each(stop);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_worker_killed_mid_job_loses_nothing_and_a_restarted_server_resumes() {
    if !available() {
        return;
    }
    let dir = folder("kill");
    let mut nats = NatsServer::start(&dir.join("store"));
    let url = nats.url();
    let job = catalogue(&dir, 256);
    let batch = Command::new(env!("CARGO_BIN_EXE_sahne"))
        .args(["batch", job.to_str().unwrap(), "--nats", &url])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let first = worker(&url);
    wait_for_files(&dir, 2);
    // SIGKILL: the task in its hands is delivered again once the ack wait is over
    stop(first);
    let second = worker(&url);
    wait_for_files(&dir, 6);
    // the server stops and comes back on its store; the job goes on
    nats.restart();
    // a task lost would keep the job waiting for ever
    let start = Instant::now();
    let mut batch = batch;
    while batch.try_wait().unwrap().is_none() {
        if start.elapsed() > Duration::from_secs(180) {
            let _ = batch.kill();
            panic!("the job did not end: a task was lost");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let out = batch.wait_with_output().unwrap();
    assert!(out.status.success(), "{}", text(&out));
    let r = report(&dir);
    assert_eq!(
        (r["rendered"].as_u64(), r["failed"].as_u64()),
        (Some(20), Some(0)),
        "{}",
        text(&out)
    );
    assert!(files(&dir) == local("kill-local", 256), "nothing lost, nothing changed");
    stop(second);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_frame_in_bands_is_the_local_frame_to_the_byte() {
    if !available() {
        return;
    }
    let dir = folder("bands");
    let nats = NatsServer::start(&dir.join("store"));
    let url = nats.url();
    let workers = [worker(&url), worker(&url)];
    let scene = sahne_testkit::repo_root().join("scenes/textures.toml");
    let size = ["--width", "96", "--height", "72", "--samples", "3"];
    let (here, there) = (dir.join("here.png"), dir.join("there.png"));
    let a = sahne(
        &[&["render", scene.to_str().unwrap(), "-o", here.to_str().unwrap(), "--quiet"][..], &size]
            .concat(),
    );
    assert!(a.status.success(), "{}", text(&a));
    let b = sahne(
        &[
            &[
                "render",
                scene.to_str().unwrap(),
                "-o",
                there.to_str().unwrap(),
                "--nats",
                &url,
                "--band-rows",
                "1",
            ][..],
            &size,
        ]
        .concat(),
    );
    assert!(b.status.success(), "{}", text(&b));
    assert!(
        std::fs::read(&here).unwrap() == std::fs::read(&there).unwrap(),
        "bands make the frame"
    );
    let bad = sahne(&["render", scene.to_str().unwrap(), "--nats", &url, "--noise", "0.1"]);
    assert_eq!(bad.status.code(), Some(2), "{}", text(&bad));
    workers.into_iter().for_each(stop);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_farm_with_a_password_serves_only_those_who_give_it() {
    if !available() {
        return;
    }
    let dir = folder("auth");
    let nats = NatsServer::start_with(&dir.join("store"), &["--user", "sahne", "--pass", "s3cret"]);
    let url = nats.url();
    let creds = ["--nats-user", "sahne", "--nats-password", "s3cret"];
    let w = spawn(
        &[&["worker", "--nats", &url, "--threads", "1", "--idle-exit", "60"][..], &creds].concat(),
    );
    let job = catalogue(&dir, 1);
    let wrong = sahne(&[
        "batch",
        job.to_str().unwrap(),
        "--nats",
        &url,
        "--nats-user",
        "sahne",
        "--nats-password",
        "guess",
    ]);
    assert_eq!(wrong.status.code(), Some(1), "{}", text(&wrong));
    assert!(text(&wrong).contains("authorization violation"), "{}", text(&wrong));
    let right = sahne(&[&["batch", job.to_str().unwrap(), "--nats", &url][..], &creds].concat());
    assert!(right.status.success(), "{}", text(&right));
    assert_eq!(report(&dir)["rendered"].as_u64(), Some(20));
    stop(w);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_worker_stopped_by_sigterm_gives_its_task_back_at_once() {
    if !available() {
        return;
    }
    let dir = folder("term");
    let nats = NatsServer::start(&dir.join("store"));
    let url = nats.url();
    // long tasks, and an ack wait longer than the test may take: only a task given back comes
    // back in time
    let job = catalogue(&dir, 1024);
    let long = |url: &str| {
        spawn(&[
            "worker",
            "--nats",
            url,
            "--threads",
            "1",
            "--ack-wait",
            "120",
            "--idle-exit",
            "60",
        ])
    };
    let mut first = long(&url);
    let batch = Command::new(env!("CARGO_BIN_EXE_sahne"))
        .args(["batch", job.to_str().unwrap(), "--nats", &url, "--quiet"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    wait_for_files(&dir, 1);
    let asked = Instant::now();
    let _ = Command::new("kill").args(["-TERM", &first.id().to_string()]).status();
    let status = first.wait().unwrap();
    assert!(status.success(), "a clean stop");
    assert!(
        asked.elapsed() < Duration::from_secs(5),
        "it stopped within the task: {:?}",
        asked.elapsed()
    );
    let second = long(&url);
    let mut batch = batch;
    while batch.try_wait().unwrap().is_none() {
        if asked.elapsed() > Duration::from_secs(110) {
            let _ = batch.kill();
            panic!("the task given back did not come back before its ack wait");
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let out = batch.wait_with_output().unwrap();
    assert!(out.status.success(), "{}", text(&out));
    assert_eq!(report(&dir)["rendered"].as_u64(), Some(20));
    stop(second);
    std::fs::remove_dir_all(&dir).unwrap();
}

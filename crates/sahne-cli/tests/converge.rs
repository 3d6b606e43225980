//! `sahne render --noise` and `--time`: rendering pass by pass until the estimated error is low
//! enough or the time is up, and the summary that says so.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn sahne(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sahne")).args(args).output().expect("run sahne")
}

fn scene(name: &str) -> String {
    let p: PathBuf = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes").join(name);
    p.to_string_lossy().into_owned()
}

fn tmp(name: &str) -> String {
    let d = std::env::temp_dir().join(format!("sahne-converge-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name).to_string_lossy().into_owned()
}

/// The summary line's samples per pixel and estimated error (in %).
fn summary(o: &Output) -> (String, Option<f64>, String) {
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    let line = err.lines().find(|l| l.starts_with("rendered")).unwrap_or_default().to_string();
    let spp = line.split(", ").nth(1).and_then(|p| p.split(' ').next()).unwrap_or("").to_string();
    let error = line
        .split("estimated error ")
        .nth(1)
        .and_then(|r| r.split('%').next())
        .and_then(|v| v.parse::<f64>().ok());
    (spp, error, line)
}

#[test]
fn a_noise_target_stops_early_with_the_same_bytes_at_any_thread_count() {
    let area = scene("area.toml");
    let mut outs = Vec::new();
    for threads in ["1", "2"] {
        let out = tmp(&format!("noise-{threads}.png"));
        let o = sahne(&[
            "render",
            &area,
            "-o",
            &out,
            "--width",
            "64",
            "--height",
            "48",
            "--samples",
            "256",
            "--noise",
            "0.02",
            "--threads",
            threads,
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let (spp, error, line) = summary(&o);
        let spp: u32 = spp.parse().unwrap_or_else(|_| panic!("one count for all pixels: {line}"));
        assert!(spp > 2 && spp < 256, "stopped before the cap: {line}");
        assert!(error.is_some_and(|e| e < 2.0), "under the target: {line}");
        assert!(line.contains("under the target 2.00%"), "{line}");
        outs.push(std::fs::read(&out).unwrap());
    }
    assert_eq!(outs[0], outs[1], "the same flags give the same bytes");

    // a lower target takes more samples and reaches a lower estimate
    let out = tmp("noise-low.png");
    let o = sahne(&[
        "render",
        &area,
        "-o",
        &out,
        "--width",
        "64",
        "--height",
        "48",
        "--samples",
        "256",
        "--noise",
        "0.01",
    ]);
    assert!(o.status.success());
    let (spp_low, error_low, line) = summary(&o);
    let (spp_high, error_high, _) = {
        let o = sahne(&[
            "render",
            &area,
            "-o",
            &tmp("noise-high.png"),
            "--width",
            "64",
            "--height",
            "48",
            "--samples",
            "256",
            "--noise",
            "0.02",
        ]);
        summary(&o)
    };
    assert!(spp_low.parse::<u32>().unwrap() > spp_high.parse::<u32>().unwrap(), "{line}");
    assert!(error_low.unwrap() < error_high.unwrap(), "{line}");
}

#[test]
fn an_unreachable_target_renders_every_sample_and_says_so() {
    let o = sahne(&[
        "render",
        &scene("area.toml"),
        "-o",
        &tmp("cap.png"),
        "--width",
        "32",
        "--height",
        "24",
        "--samples",
        "4",
        "--noise",
        "0.0001",
    ]);
    assert!(o.status.success());
    let (spp, error, line) = summary(&o);
    assert_eq!(spp, "4", "{line}");
    assert!(error.is_some_and(|e| e > 0.01), "{line}");
    assert!(line.contains("over the target 0.01% at the most samples, 4"), "{line}");
}

#[test]
fn a_time_limit_stops_the_render_and_the_summary_says_so() {
    let started = Instant::now();
    let o = sahne(&[
        "render",
        &scene("area.toml"),
        "-o",
        &tmp("time.png"),
        "--width",
        "160",
        "--height",
        "120",
        "--samples",
        "100000",
        "--time",
        "0.5",
        "--threads",
        "2",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(started.elapsed() < Duration::from_secs(30), "stopped: {:?}", started.elapsed());
    let (spp, _, line) = summary(&o);
    assert!(line.contains("stopped by --time after 0.5 s"), "{line}");
    assert!(!spp.is_empty() && !spp.starts_with("100000"), "{line}");
    let png = std::fs::read(tmp("time.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
}

#[test]
fn a_plain_render_prints_its_estimated_error_and_bad_targets_exit_2() {
    let o = sahne(&[
        "render",
        &scene("area.toml"),
        "-o",
        &tmp("plain.png"),
        "--width",
        "32",
        "--height",
        "24",
        "--samples",
        "4",
    ]);
    assert!(o.status.success());
    let (spp, error, line) = summary(&o);
    assert_eq!(spp, "4", "{line}");
    assert!(error.is_some_and(|e| e > 0.0), "{line}");
    let o = sahne(&[
        "render",
        &scene("area.toml"),
        "-o",
        &tmp("one.png"),
        "--width",
        "8",
        "--height",
        "6",
        "--samples",
        "1",
    ]);
    assert!(summary(&o).2.contains("estimated error unknown (1 sample)"));
    for bad in [["--noise", "0"], ["--noise", "x"], ["--time", "-1"]] {
        let o = sahne(&["render", &scene("area.toml"), "-o", &tmp("bad.png"), bad[0], bad[1]]);
        assert_eq!(o.status.code(), Some(2), "{bad:?}");
    }
}

//! `sahne batch` on this machine: a catalogue of two products in two variants and four frames,
//! written once, skipped when up to date, and a bad product reported while the rest render.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use sahne_testkit::models::write_variant_cube;

fn sahne(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sahne")).args(args).output().expect("sahne runs")
}

fn folder(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sahne-batch-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn text(o: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr))
}

/// Two cube products of two variants each, and a job of them: 2 x 2 x 4 frames at 24x24.
pub fn catalogue(dir: &Path, extra: &str) -> PathBuf {
    write_variant_cube(
        &dir.join("mug.gltf"),
        &[("red", [0.8, 0.1, 0.1]), ("blue", [0.1, 0.1, 0.8])],
    )
    .unwrap();
    std::fs::create_dir_all(dir.join("m")).unwrap();
    write_variant_cube(
        &dir.join("m/box.gltf"),
        &[("oak", [0.6, 0.4, 0.2]), ("ash", [0.8, 0.8, 0.7])],
    )
    .unwrap();
    let job = dir.join("cat.toml");
    std::fs::write(
        &job,
        format!(
            "output = \"out/{{product}}/{{variant}}/{{frame:02}}.png\"\nsheet = \"out/{{product}}/{{variant}}/sheet.png\"\n\
             [defaults]\nwidth = 24\nsamples = 2\nframes = 4\nvariants = \"all\"\n\
             [[product]]\nmodel = \"mug.gltf\"\n\
             [[product]]\nname = \"box\"\nmodel = \"m/box.gltf\"\n{extra}"
        ),
    )
    .unwrap();
    job
}

fn report(dir: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir.join("cat.report.json")).unwrap()).unwrap()
}

#[test]
fn a_catalogue_renders_once_and_a_rerun_renders_nothing_new() {
    let dir = folder("once");
    let job = catalogue(&dir, "");
    let run = sahne(&["batch", job.to_str().unwrap()]);
    assert!(run.status.success(), "{}", text(&run));
    let r = report(&dir);
    assert_eq!(
        (r["rendered"].as_u64(), r["failed"].as_u64()),
        (Some(20), Some(0)),
        "16 frames and 4 sheets"
    );
    for p in
        ["out/mug/red/00.png", "out/mug/blue/03.png", "out/box/oak/02.png", "out/box/ash/sheet.png"]
    {
        assert!(dir.join(p).is_file(), "{p}");
    }
    let sheet = image::open(dir.join("out/mug/red/sheet.png")).unwrap();
    assert_eq!((sheet.width(), sheet.height()), (48, 48), "four frames in a 2x2 grid");
    let layout: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("out/mug/red/sheet.json")).unwrap())
            .unwrap();
    assert_eq!(layout["azimuth_step"], 90.0);
    // the variants differ: red is red and blue is blue in the middle of the first frame
    let px = |p: &str| image::open(dir.join(p)).unwrap().to_rgba8().get_pixel(12, 12).0;
    let (red, blue) = (px("out/mug/red/00.png"), px("out/mug/blue/00.png"));
    assert!(red[0] > red[2] && blue[2] > blue[0], "{red:?} {blue:?}");
    let before = std::fs::metadata(dir.join("out/mug/red/00.png")).unwrap().modified().unwrap();
    let again = sahne(&["batch", job.to_str().unwrap()]);
    assert!(again.status.success(), "{}", text(&again));
    let r = report(&dir);
    assert_eq!(
        (r["rendered"].as_u64(), r["skipped"].as_u64()),
        (Some(0), Some(20)),
        "{}",
        text(&again)
    );
    assert_eq!(
        std::fs::metadata(dir.join("out/mug/red/00.png")).unwrap().modified().unwrap(),
        before
    );
    // an edit of one product's settings makes only its files again; a file deleted is made again
    let edited = std::fs::read_to_string(&job)
        .unwrap()
        .replace("model = \"m/box.gltf\"", "model = \"m/box.gltf\"\nsamples = 3");
    std::fs::write(&job, edited).unwrap();
    std::fs::remove_file(dir.join("out/mug/blue/01.png")).unwrap();
    let third = sahne(&["batch", job.to_str().unwrap()]);
    assert!(third.status.success(), "{}", text(&third));
    let r = report(&dir);
    // box: 8 frames and 2 sheets; mug: the deleted frame (made again as it was, so its sheet
    // is still up to date)
    assert_eq!(
        (r["rendered"].as_u64(), r["skipped"].as_u64()),
        (Some(11), Some(9)),
        "{}",
        text(&third)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_frame_of_a_batch_is_the_turntables_frame_to_the_bit() {
    let dir = folder("turntable");
    let job = catalogue(&dir, "");
    let run = sahne(&["batch", job.to_str().unwrap(), "--quiet"]);
    assert!(run.status.success(), "{}", text(&run));
    let spin = dir.join("spin");
    let model = dir.join("mug.gltf");
    let args =
        ["turntable", model.to_str().unwrap(), "--frames", "4", "--width", "24", "--samples", "2"];
    let t = sahne(
        &[&args[..], &["--variant", "blue", "-o", spin.to_str().unwrap(), "--quiet"]].concat(),
    );
    assert!(t.status.success(), "{}", text(&t));
    for i in 0..4 {
        let a = std::fs::read(dir.join(format!("out/mug/blue/{i:02}.png"))).unwrap();
        let b = std::fs::read(spin.join(format!("frame_{i:03}.png"))).unwrap();
        assert!(a == b, "frame {i} differs from the turntable's");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_single_picture_of_a_model_is_sahne_renders_picture() {
    let dir = folder("single");
    let job = catalogue(
        &dir,
        "frames = 1\nazimuth = 45\nelevation = 10\nvariants = [\"oak\"]\nheight = 18\n",
    );
    let run = sahne(&["batch", job.to_str().unwrap(), "--quiet"]);
    assert!(run.status.success(), "{}", text(&run));
    let one = dir.join("one.png");
    let model = dir.join("m/box.gltf");
    let r = sahne(&[
        "render",
        model.to_str().unwrap(),
        "-o",
        one.to_str().unwrap(),
        "--orbit",
        "45,10",
        "--variant",
        "oak",
        "--width",
        "24",
        "--height",
        "18",
        "--samples",
        "2",
        "--quiet",
    ]);
    assert!(r.status.success(), "{}", text(&r));
    assert!(std::fs::read(dir.join("out/box/oak/00.png")).unwrap() == std::fs::read(&one).unwrap());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_bad_product_is_reported_with_its_place_and_the_rest_render() {
    let dir = folder("bad");
    std::fs::write(
        dir.join("broken.gltf"),
        "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [oops]}",
    )
    .unwrap();
    let job = catalogue(&dir, "[[product]]\nmodel = \"broken.gltf\"\n[[product]]\nname = \"wrong\"\nmodel = \"mug.gltf\"\nvariants = [\"gren\"]\n");
    let run = sahne(&["batch", job.to_str().unwrap()]);
    let out = text(&run);
    assert_eq!(run.status.code(), Some(2), "bad input: {out}");
    assert!(out.contains("product `broken` (") && out.contains("cat.toml:13:1"), "{out}");
    assert!(out.contains("`gren` is not a variant of mug.gltf: it has `red`, `blue`"), "{out}");
    let r = report(&dir);
    assert_eq!((r["rendered"].as_u64(), r["failed"].as_u64()), (Some(20), Some(2)), "{out}");
    assert!(dir.join("out/box/ash/03.png").is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_bad_job_file_is_located_and_renders_nothing() {
    let dir = folder("badjob");
    let job = catalogue(&dir, "frams = 2\n");
    let run = sahne(&["batch", job.to_str().unwrap()]);
    let out = text(&run);
    assert_eq!(run.status.code(), Some(2), "{out}");
    assert!(out.contains("cat.toml:13:1: unknown field `frams`"), "{out}");
    assert!(!dir.join("out").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Copies the folder `from` into `to`, file by file.
fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap();
        if p.is_dir() {
            if name != "out" {
                copy_dir(&p, &to.join(name));
            }
        } else if !name.to_string_lossy().starts_with("catalogue.") || name == "catalogue.toml" {
            std::fs::copy(&p, to.join(name)).unwrap();
        }
    }
}

#[test]
fn the_repositorys_example_catalogue_renders() {
    let dir = folder("example");
    let root = sahne_testkit::repo_root();
    copy_dir(&root.join("scenes"), &dir.join("scenes"));
    copy_dir(&root.join("jobs"), &dir.join("jobs"));
    let run = sahne(&["batch", dir.join("jobs/catalogue.toml").to_str().unwrap(), "--quiet"]);
    assert!(run.status.success(), "{}", text(&run));
    let r: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("jobs/catalogue.report.json")).unwrap())
            .unwrap();
    assert_eq!((r["rendered"].as_u64(), r["failed"].as_u64()), (Some(3), Some(0)));
    let img = image::open(dir.join("jobs/out/cornell.png")).unwrap();
    assert_eq!((img.width(), img.height()), (400, 300));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_posed_models_frames_are_the_posed_turntables_and_a_bad_animation_is_named() {
    let dir = folder("anim");
    let model = dir.join("tri.gltf");
    sahne_testkit::animated::write_node_animations(&model).unwrap();
    let job = dir.join("cat.toml");
    let text =
        "output = \"out/{product}/{frame}.png\"\n[defaults]\nwidth = 24\nsamples = 2\nframes = 2\n\
                [[product]]\nmodel = \"tri.gltf\"\nanimation = \"squash\"\nanimation_time = 0.5\n\
                [[product]]\nname = \"bad\"\nmodel = \"tri.gltf\"\nanimation = \"squish\"\n";
    std::fs::write(&job, text).unwrap();
    let run = sahne(&["batch", job.to_str().unwrap()]);
    let out = text_of(&run);
    assert_eq!(run.status.code(), Some(2), "{out}");
    assert!(
        out.contains("animation: `squish` is not an animation of tri.gltf: it has `slide`"),
        "{out}"
    );
    let spin = dir.join("spin");
    let t = sahne(&[
        "turntable",
        model.to_str().unwrap(),
        "--frames",
        "2",
        "--width",
        "24",
        "--samples",
        "2",
        "--animation",
        "squash",
        "--animation-time",
        "0.5",
        "-o",
        spin.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(t.status.success(), "{}", text_of(&t));
    for i in 0..2 {
        let a = std::fs::read(dir.join(format!("out/tri/{i}.png"))).unwrap();
        let b = std::fs::read(spin.join(format!("frame_{i:03}.png"))).unwrap();
        assert!(a == b, "frame {i} differs from the posed turntable's");
    }
    // the pose is part of the picture's key: another time makes the files again
    std::fs::write(&job, text.replace("animation_time = 0.5", "animation_time = 0.25")).unwrap();
    let again = sahne(&["batch", job.to_str().unwrap()]);
    let r: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("cat.report.json")).unwrap()).unwrap();
    assert_eq!(r["rendered"].as_u64(), Some(2), "{}", text_of(&again));
    std::fs::remove_dir_all(&dir).unwrap();
}

fn text_of(o: &Output) -> String {
    text(o)
}

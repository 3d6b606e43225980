//! `sahne render`, `check` and `turntable` on glTF models, end to end. The models come from
//! `shared/gltf/` beside the repository; without it these tests print a notice and pass.

use std::path::PathBuf;
use std::process::{Command, Output};

fn sahne(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sahne")).args(args).output().expect("run sahne")
}

use sahne_testkit::gltf_samples as samples;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sahne-gltf-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn render_a_glb_in_the_studio_and_a_gltf_with_options() {
    let Some(dir) = samples() else { return };
    let out = tmp("box.png");
    let model = dir.join("Box/glTF-Binary/Box.glb");
    let o = sahne(&[
        "render",
        model.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--width",
        "40",
        "--samples",
        "1",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let img = image::open(&out).unwrap().to_rgb8();
    assert_eq!((img.width(), img.height()), (40, 30), "height from the default 4:3");
    let err = text(&o.stderr);
    assert!(err.contains("camera: fitted") && err.contains("studio environment"), "{err}");
    // the red box is in the middle, the light grey studio at the corner
    let c = img.get_pixel(20, 15);
    assert!(c[0] as u32 > 2 * c[1] as u32 && c[0] > 60, "{c:?}");
    let corner = img.get_pixel(0, 0);
    assert!(corner[0] > 150 && corner[0].abs_diff(corner[2]) < 10, "{corner:?}");

    let shoe = dir.join("MaterialsVariantsShoe/glTF/MaterialsVariantsShoe.gltf");
    let out2 = tmp("shoe.png");
    let o = sahne(&[
        "render",
        shoe.to_str().unwrap(),
        "-o",
        out2.to_str().unwrap(),
        "--width",
        "32",
        "--height",
        "24",
        "--samples",
        "1",
        "--orbit",
        "-30,15",
        "--zoom",
        "1.5",
        "--background",
        "#000000",
        "--variant",
        "street",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(o.stderr.is_empty(), "--quiet: {}", text(&o.stderr));
    let img = image::open(&out2).unwrap().to_rgb8();
    assert_eq!(img.get_pixel(0, 0).0, [0, 0, 0], "the background asked for");
}

#[test]
fn render_uses_a_files_camera_by_name_or_index_and_refuses_unknown_ones() {
    let Some(dir) = samples() else { return };
    let cams = dir.join("Cameras/glTF/Cameras.gltf");
    let out = tmp("cams.png");
    for c in ["0", "1"] {
        let o = sahne(&[
            "render",
            cams.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--width",
            "24",
            "--camera",
            c,
        ]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        assert!(text(&o.stderr).contains("the file's camera"), "{}", text(&o.stderr));
    }
    let o =
        sahne(&["render", cams.to_str().unwrap(), "-o", out.to_str().unwrap(), "--camera", "9"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("no camera `9`"), "{}", text(&o.stderr));
    let shoe = dir.join("MaterialsVariantsShoe/glTF/MaterialsVariantsShoe.gltf");
    let o = sahne(&[
        "render",
        shoe.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--variant",
        "winter",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = text(&o.stderr);
    assert!(e.contains("winter") && e.contains("`midnight`, `beach`, `street`"), "{e}");
}

#[test]
fn check_shows_triangles_bounds_materials_and_variants() {
    let Some(dir) = samples() else { return };
    let shoe = dir.join("MaterialsVariantsShoe/glTF/MaterialsVariantsShoe.gltf");
    let o = sahne(&["check", shoe.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    for want in [
        "triangles:  22700",
        "bounds:",
        "materials:  3",
        "`phong1SG`",
        "variants:   3 (`midnight`, `beach`, `street`)",
    ] {
        assert!(s.contains(want), "{want}: {s}");
    }
}

#[test]
fn broken_models_are_bad_input_with_a_message() {
    let Some(dir) = samples() else { return };
    let cut = tmp("cut.glb");
    let bytes = std::fs::read(dir.join("Duck/glTF-Binary/Duck.glb")).unwrap();
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();
    let out = tmp("cut.png");
    for cmd in ["render", "check"] {
        let mut args = vec![cmd, cut.to_str().unwrap()];
        if cmd == "render" {
            args.extend(["-o", out.to_str().unwrap()]);
        }
        let o = sahne(&args);
        assert_eq!(o.status.code(), Some(2), "{cmd}");
        let e = text(&o.stderr);
        assert!(e.starts_with("error: `cut.glb`: "), "{cmd}: {e}");
    }
    assert!(!out.exists(), "no image from a broken model");
    let o = sahne(&["render", "scene.toml", "--orbit", "1,2"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("apply to glTF models"), "{}", text(&o.stderr));
}

#[test]
fn turntable_writes_frames_a_sprite_sheet_and_its_layout() {
    let Some(dir) = samples() else { return };
    let out = tmp("spin");
    let model = dir.join("BoxTextured/glTF/BoxTextured.gltf");
    let o = sahne(&[
        "turntable",
        model.to_str().unwrap(),
        "--frames",
        "5",
        "-o",
        out.to_str().unwrap(),
        "--width",
        "20",
        "--samples",
        "1",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let frames: Vec<_> = (0..5)
        .map(|i| image::open(out.join(format!("frame_{i:03}.png"))).unwrap().to_rgb8())
        .collect();
    assert_eq!((frames[0].width(), frames[0].height()), (20, 20));
    assert_ne!(frames[0].as_raw(), frames[1].as_raw(), "the model turns");
    let sheet = image::open(out.join("sheet.png")).unwrap().to_rgb8();
    assert_eq!((sheet.width(), sheet.height()), (60, 40), "5 frames in 3 columns and 2 rows");
    // frame 4 is the second cell of the second row
    assert_eq!(sheet.get_pixel(20 + 7, 20 + 9), frames[4].get_pixel(7, 9));
    let layout: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("sheet.json")).unwrap()).unwrap();
    assert_eq!(layout["frames"], 5);
    assert_eq!(layout["columns"], 3);
    assert!(std::fs::read_to_string(out.join("turntable.html")).unwrap().contains("sheet.png"));
}

#[test]
fn orientation_and_scale_place_the_model_and_the_studio_fits_it() {
    let model = tmp("placed-cube.gltf");
    sahne_testkit::models::write_variant_cube(&model, &[("red", [0.8, 0.1, 0.1])]).unwrap();
    let render = |name: &str, extra: &[&str]| {
        let out = tmp(name);
        let mut args = vec!["render", model.to_str().unwrap(), "-o", out.to_str().unwrap(), "-q"];
        args.extend(["--width", "48", "--height", "36", "--samples", "2"]);
        args.extend(extra);
        let o = sahne(&args);
        assert!(o.status.success(), "{extra:?}: {}", text(&o.stderr));
        image::open(&out).unwrap().to_rgb8()
    };
    let plain = render("plain.png", &[]);
    // a uniform scale is fitted away: the same picture but for rounding
    let big = render("big.png", &["--scale", "2"]);
    assert_eq!(big, render("big3.png", &["--scale", "2,2,2"]), "one factor is all three");
    let mean_diff = |a: &image::RgbImage, b: &image::RgbImage| {
        let d: u64 = a.as_raw().iter().zip(b.as_raw()).map(|(x, y)| x.abs_diff(*y) as u64).sum();
        d as f64 / a.as_raw().len() as f64
    };
    assert!(mean_diff(&plain, &big) < 1.0, "scaled and fitted: {}", mean_diff(&plain, &big));
    // tipped forward by 45 degrees: another picture
    let tipped = render("tipped.png", &["--orientation", "0,45,0"]);
    assert!(mean_diff(&plain, &tipped) > 2.0, "tipped: {}", mean_diff(&plain, &tipped));
    for (flag, bad, message) in [
        ("--scale", "1,0,1", "must not be zero"),
        ("--orientation", "0,90", "expected ROLL,PITCH,YAW"),
    ] {
        let o = sahne(&["render", model.to_str().unwrap(), "-o", "x.png", flag, bad]);
        assert_eq!(o.status.code(), Some(2), "{flag} {bad}");
        assert!(text(&o.stderr).contains(message), "{}", text(&o.stderr));
    }
}

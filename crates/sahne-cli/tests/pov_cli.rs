//! `sahne render` and `sahne check` on POV-Ray scenes (`.pov`), end to end.

use std::path::PathBuf;
use std::process::{Command, Output};

fn sahne(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sahne")).args(args).output().expect("run sahne")
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sahne-pov-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const SCENE: &str = r#"// A white ball right of centre, lit from the right, over a grey floor.
#include "colours.inc"
camera { location <0, 0, -5> look_at <0, 0, 0> }
light_source { <10, 0, -5> color White }
#declare Ball = sphere { <1.2, 0, 0>, 1 }
object { Ball pigment { color White } finish { ambient 0.05 diffuse 0.9 } }
plane { y, -1 pigment { rgb 0.5 } }
background { color rgb <0.1, 0.2, 0.8> }
"#;

#[test]
fn a_pov_scene_renders_with_the_ball_where_pov_ray_puts_it() {
    let dir = tmp("inc");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("colours.inc"), "#declare White = rgb 1;\n").unwrap();
    let scene = tmp("ball.pov");
    std::fs::write(&scene, SCENE).unwrap();
    let out = tmp("ball.png");
    let o = sahne(&[
        "render",
        scene.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--width",
        "80",
        "--height",
        "60",
        "--include",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(&out).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (80, 60));
    let lum = |x: u32, y: u32| {
        let p = img.get_pixel(x, y);
        u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2])
    };
    // The ball's centre projects to x = 40 + 40 * (1.2 / 5) / (1.33 / 2) = 54, y = 30, radius
    // 12 pixels; mirrored (a wrong handedness) it would be at x = 26, where row 24 shows the sky.
    let bg = img.get_pixel(2, 2);
    // 8-bit output is sRGB-encoded: linear 0.1 and 0.8 are about 89 and 231.
    assert!(bg[2] > 200 && bg[0] < 120, "background {bg:?}");
    let centre = img.get_pixel(54, 30);
    assert!(
        centre[0] > 60 && centre[0] == centre[2],
        "the ball is white at its centre: {centre:?}"
    );
    let left_of_centre = img.get_pixel(26, 24);
    assert!(
        left_of_centre[2] > left_of_centre[0] + 50,
        "the mirror place is background: {left_of_centre:?}"
    );
    // Lit from the light's side (+x): the right of the ball is brighter than the left.
    assert!(lum(62, 30) > lum(46, 30) + 100, "{} vs {}", lum(62, 30), lum(46, 30));

    let o = sahne(&["check", scene.to_str().unwrap(), "--include", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("ok"));
}

#[test]
fn a_bad_pov_scene_exits_2_naming_file_line_and_column() {
    let scene = tmp("bad.pov");
    std::fs::write(&scene, "camera { location <0, 0, -5> }\nsphere { <0, 0, 0>, 1 / 0 }\n")
        .unwrap();
    for cmd in ["check", "render"] {
        let o = sahne(&[cmd, scene.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{cmd}");
        let want = format!("{}:2:23: division by zero", scene.display());
        assert!(stderr(&o).contains(&want), "{cmd}: {}", stderr(&o));
    }
    let scene = tmp("missing.pov");
    std::fs::write(&scene, "#include \"nowhere.inc\"\n").unwrap();
    let o = sahne(&["check", scene.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains(":1:1: include file \"nowhere.inc\" not found"), "{}", stderr(&o));
}

#[test]
fn features_not_rendered_are_warned_about_and_the_rest_renders() {
    let scene = tmp("warn.pov");
    std::fs::write(&scene, "sphere { <0, 0, 5>, 1 pigment { rgb 1 } }\ncylinder { 0, y, 1 }\nlight_source { <0, 5, 0> rgb 1 }\n").unwrap();
    let o = sahne(&["check", scene.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let want = format!("{}:2:1: warning: `cylinder` is read but not rendered yet", scene.display());
    assert!(stderr(&o).contains(&want), "{}", stderr(&o));
}

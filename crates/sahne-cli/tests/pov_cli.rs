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
    std::fs::write(&scene, "sphere { <0, 0, 5>, 1 pigment { rgb 1 } }\nsphere_sweep { linear_spline 2, <0, 0, 0>, 1, <1, 1, 1>, 1 }\nlight_source { <0, 5, 0> rgb 1 }\n").unwrap();
    let o = sahne(&["check", scene.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let want =
        format!("{}:2:1: warning: `sphere_sweep` is read but not rendered yet", scene.display());
    assert!(stderr(&o).contains(&want), "{}", stderr(&o));
}

#[test]
fn debug_texts_are_printed_as_povray_prints_them() {
    let scene = tmp("debug.pov");
    let text = "#declare N = 3;\n#debug concat(\"N is \", str(N, 0, 0), \"\\n\")\n\
                #debug \"done\"\nsphere { <0, 0, 5>, 1 }\n";
    std::fs::write(&scene, text).unwrap();
    let o = sahne(&["check", scene.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("N is 3\ndone\n"), "{}", stderr(&o));
}

const PATTERNED: &str = r#"// A gradient ball in fog, whose size follows the clock.
camera { location <0, 0, -5> look_at <0, 0, 0> }
light_source { <10, 10, -5> rgb 1 }
sphere { 0, 1 + clock pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } scale 0.5 } }
fog { rgb 0.5 distance 20 }
"#;

#[test]
fn convert_writes_a_scene_that_renders_the_same_picture() {
    let scene = tmp("patterned.pov");
    std::fs::write(&scene, PATTERNED).unwrap();
    let (toml, json) = (tmp("patterned.toml"), tmp("patterned.json"));
    for out in [&toml, &json] {
        let o = sahne(&[
            "convert",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--width",
            "64",
            "--height",
            "48",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    let text = std::fs::read_to_string(&toml).unwrap();
    assert!(text.contains("type = \"pattern\"") && text.contains("[render.fog]"), "{text}");
    let render = |input: &PathBuf, name: &str| {
        let out = tmp(name);
        let mut args =
            vec!["render", input.to_str().unwrap(), "-o", out.to_str().unwrap(), "--quiet"];
        if input.extension().is_some_and(|e| e == "pov") {
            args.extend(["--width", "64", "--height", "48"]);
        }
        let o = sahne(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        std::fs::read(out).unwrap()
    };
    let direct = render(&scene, "direct.png");
    assert_eq!(render(&toml, "from-toml.png"), direct, "the TOML renders another picture");
    assert_eq!(render(&json, "from-json.png"), direct, "the JSON renders another picture");
    // not a .pov, or an unknown output format: exit 2 with the reason
    let o = sahne(&["convert", toml.to_str().unwrap(), "-o", tmp("x.toml").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let o = sahne(&["convert", scene.to_str().unwrap(), "-o", tmp("x.yaml").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
}

#[test]
fn clock_sets_the_scenes_clock_and_strict_refuses_what_is_not_rendered() {
    let scene = tmp("clocked.pov");
    std::fs::write(&scene, PATTERNED).unwrap();
    let render = |extra: &[&str], name: &str| {
        let out = tmp(name);
        let mut args = vec![
            "render",
            scene.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--width",
            "64",
            "--height",
            "48",
            "--quiet",
        ];
        args.extend(extra);
        let o = sahne(&args);
        (o.status.code(), stderr(&o), image::open(&out).ok().map(|i| i.to_rgb8()))
    };
    let (_, _, small) = render(&[], "clock0.png");
    let (_, _, big) = render(&["--clock", "0.5"], "clock05.png");
    let (small, big) = (small.unwrap(), big.unwrap());
    // a ball of radius 1.5 covers pixels that radius 1 leaves to the fog
    let covered =
        |img: &image::RgbImage| img.pixels().filter(|p| p[0] != p[1] || p[1] != p[2]).count();
    assert!(covered(&big) > covered(&small) * 2, "{} vs {}", covered(&big), covered(&small));
    // a scene with something not rendered: a warning, or under --strict an error naming it
    let odd = tmp("odd.pov");
    std::fs::write(
        &odd,
        "camera { location <0, 0, -5> look_at 0 }\nsphere { 0, 1 pigment { bozo } }\n",
    )
    .unwrap();
    let o = sahne(&[
        "render",
        odd.to_str().unwrap(),
        "-o",
        tmp("odd.png").to_str().unwrap(),
        "--width",
        "16",
        "--height",
        "12",
        "--quiet",
    ]);
    assert!(o.status.success() && stderr(&o).contains("odd.pov:2:25: warning"), "{}", stderr(&o));
    let o = sahne(&[
        "render",
        odd.to_str().unwrap(),
        "-o",
        tmp("odd2.png").to_str().unwrap(),
        "--strict",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("(--strict)") && stderr(&o).contains("odd.pov:2:25"),
        "{}",
        stderr(&o)
    );
    assert!(!tmp("odd2.png").exists());
}

//! POV-Ray's own sample scenes (Debian's `povray-examples`), rendered by POV-Ray 3.7 and by
//! `sahne render` at 160x120 without anti-aliasing, compared by PSNR against a bar per scene
//! (issue 13's public set). The bars are a little under what Sahne reaches today, so a
//! regression fails; where a scene needs what Sahne does not draw yet the bar is low and the
//! comment says what is missing.
//!
//! Without POV-Ray and its samples on the machine the test has nothing to compare and passes,
//! unless `SAHNE_REQUIRE_POVRAY=1` (set by `./dev test`, which installs them) makes that a
//! failure.

use std::path::{Path, PathBuf};
use std::process::Command;

const EXAMPLES: &str = "/usr/share/doc/povray/examples";

/// (scene under the examples folder, PSNR bar in dB, what keeps it from matching).
const SET: &[(&str, f64, &str)] = &[
    ("camera/perspective", 75.0, ""),
    ("incdemo/debug", 60.0, ""),
    ("incdemo/metals/brasses", 24.0, "the reflections of the striped stage speckle"),
    ("incdemo/metals/coppers", 26.0, "as brasses"),
    ("incdemo/metals/silvers", 23.5, "as brasses"),
    ("interior/fog_f", 60.0, ""),
    ("interior/fog_ft", 60.0, ""),
    ("language/macros/macro2", 43.0, ""),
    ("textures/patterns/gradient", 25.0, "the bumped cylinder and box lean less than POV-Ray's"),
    ("textures/patterns/onion", 29.0, "as gradient"),
    ("textures/patterns/spiral1", 25.0, "as gradient"),
    ("textures/patterns/spiral2", 22.5, "as spiral1: the pigments match, the bumps differ"),
    ("incdemo/sundial", 47.0, ""),
    ("objects/torus1", 25.0, ""),
    ("objects/prism1", 35.5, "Brass_Metal's highlights on some faces"),
    ("objects/prism2", 39.0, "as prism1"),
    ("objects/prism3a", 65.5, ""),
    ("objects/prism3b", 66.0, ""),
    ("objects/prism3c", 68.5, ""),
    ("objects/lathe1a", 60.0, ""),
    ("objects/lathe1b", 60.0, ""),
    ("objects/lathe1c", 49.5, ""),
    ("objects/lathe2", 48.5, ""),
    ("objects/sor1", 40.0, ""),
    ("objects/ttf1", 53.0, ""),
    ("objects/blob", 56.5, ""),
    ("objects/blob1a", 60.0, ""),
    ("objects/blob1b", 60.0, ""),
    ("objects/blob1c", 60.0, ""),
    ("objects/superel1", 60.0, ""),
    ("objects/superel2", 60.0, ""),
    ("objects/superel3", 44.0, ""),
    ("objects/bezier", 30.0, ""),
    ("objects/quartic/bicube", 60.0, ""),
    ("objects/quartic/folium", 50.5, ""),
    ("objects/quartic/grafbic", 14.5, "the clips are scaled by the transform before them"),
    ("objects/quartic/helix", 60.0, ""),
    ("objects/quartic/hyptorus", 26.0, ""),
    ("objects/quartic/lemnisc2", 22.0, "thin lines in POV-Ray's picture are not drawn"),
    ("objects/quartic/lemnisca", 60.0, ""),
    ("objects/quartic/monkey", 60.0, ""),
    ("objects/quartic/partorus", 60.0, ""),
    ("objects/quartic/piriform", 60.0, ""),
    ("objects/quartic/quarcyl", 34.0, ""),
    ("objects/quartic/quarpara", 60.0, ""),
    ("objects/quartic/steiner", 60.0, ""),
    ("objects/quartic/tcubic", 48.5, ""),
    ("objects/quartic/teardrop", 60.0, ""),
    ("objects/quartic/torus", 60.0, ""),
    ("objects/quartic/trough", 25.0, ""),
    ("objects/quartic/witch", 14.5, "the radial bumps lean less than POV-Ray's"),
    ("camera/cylinder1", 60.0, ""),
    ("camera/cylinder2", 70.0, ""),
    ("camera/cylinder3", 40.0, ""),
    ("camera/cylinder4", 60.0, ""),
    ("camera/fisheye", 75.0, ""),
    ("camera/panoramic", 70.0, ""),
    ("camera/spherical", 47.0, ""),
    ("camera/ultra_wide_angle", 65.0, ""),
    ("camera/orthographic", 45.0, ""),
    ("interior/fog_std", 60.0, ""),
    ("interior/skysph1", 60.0, ""),
    ("interior/skysph2", 24.0, "noise in the sky's pigment is not drawn"),
    ("objects/chesmsh", 60.0, ""),
    ("objects/polygon", 60.0, ""),
    ("lights/parallel_lights", 35.0, ""),
    ("lights/arealit1", 38.0, ""),
    // textures
    ("incdemo/woods/wood_1", 26.5, "two layers of wood grain; Sahne's own noise"),
    ("textures/pigments/txtrmap", 16.5, "a texture map; the wood entry's noise differs"),
    ("textures/pigments/pigmap", 14.5, "a pigment map; the wood entry's noise differs"),
    ("textures/pigments/checker2", 18.5, "skies.inc's pigment maps; noise differs"),
    // lights
    ("lights/spotlite", 29.0, ""),
    ("lights/circular", 29.5, "the text's font is missing"),
    ("lights/orient", 22.5, "the jittered shadows are noisy"),
    ("lights/arealit2", 56.0, ""),
    ("lights/arealit3", 45.0, ""),
    ("lights/shadows", 25.0, "looks_like casts no shadow for any light"),
    ("lights/fillite", 38.0, ""),
    ("lights/soft", 23.0, "the O (two clipped tori) is drawn otherwise"),
    // finish
    ("textures/finishes/var_reflection", 45.0, ""),
    ("textures/finishes/var_refl", 7.0, "the sky's function pigment and the water's normal map"),
    ("textures/finishes/metallicreflection", 16.0, "the floor's crackle is Sahne's noise"),
    ("interior/atten1", 29.5, ""),
    ("interior/atten2", 32.5, ""),
    ("incdemo/metals/golds", 24.0, "as brasses"),
    ("incdemo/metals/chromes", 24.0, "as brasses"),
    // the language's questions to the geometry: `trace` places the objects on others
    ("language/trace", 54.0, ""),
    ("language/trace-wicker", 32.0, "the strands' bumps are Sahne's noise"),
];

fn povray_available() -> bool {
    let ok = Command::new("povray")
        .arg("--version")
        .output()
        .is_ok_and(|o| !o.stdout.is_empty() || !o.stderr.is_empty())
        && Path::new(EXAMPLES).is_dir();
    if !ok {
        assert!(
            std::env::var_os("SAHNE_REQUIRE_POVRAY").is_none(),
            "SAHNE_REQUIRE_POVRAY is set and POV-Ray or its examples ({EXAMPLES}) are missing"
        );
    }
    ok
}

fn rgb8(path: &Path) -> Vec<u8> {
    image::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())).to_rgb8().into_raw()
}

/// POV-Ray's picture of `scene` (run in the scene's folder, as its includes expect).
fn povray(scene: &Path, out: &Path) {
    let dir = scene.parent().unwrap();
    let o = Command::new("povray")
        .current_dir(dir)
        .args(["+W160", "+H120", "-D", "-A", "-GA"])
        .arg(format!("+L{}", dir.display()))
        .arg(format!("+O{}", out.display()))
        .arg(format!("+I{}", scene.display()))
        .output()
        .expect("run povray");
    assert!(
        o.status.success(),
        "povray {}: {}",
        scene.display(),
        String::from_utf8_lossy(&o.stderr)
    );
}

fn sahne(scene: &Path, out: &Path) {
    let o = Command::new(env!("CARGO_BIN_EXE_sahne"))
        .arg("render")
        .arg(scene)
        .args(["--width", "160", "--height", "120", "--quiet", "-o"])
        .arg(out)
        .output()
        .expect("run sahne");
    assert!(
        o.status.success(),
        "sahne {}: {}",
        scene.display(),
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn povray_sample_scenes_render_as_povray_renders_them() {
    if !povray_available() {
        eprintln!("skipped: POV-Ray or its examples are not installed");
        return;
    }
    let tmp: PathBuf =
        std::env::temp_dir().join(format!("sahne-pov-samples-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let mut report = Vec::new();
    let mut failed = Vec::new();
    for (name, bar, missing) in SET {
        let scene = Path::new(EXAMPLES).join(format!("{name}.pov"));
        let stem = name.replace('/', "_");
        let (theirs, ours) = (tmp.join(format!("{stem}.pov.png")), tmp.join(format!("{stem}.png")));
        povray(&scene, &theirs);
        sahne(&scene, &ours);
        let psnr = sahne_testkit::psnr_rgb8(&rgb8(&theirs), &rgb8(&ours));
        report.push(format!("{name}: {psnr:.1} dB (bar {bar}) {missing}"));
        if psnr < *bar {
            failed.push(format!("{name}: {psnr:.1} dB < {bar} dB"));
        }
    }
    eprintln!("{}", report.join("\n"));
    assert!(
        failed.is_empty(),
        "below their bars:\n{}\n\nall:\n{}",
        failed.join("\n"),
        report.join("\n")
    );
    std::fs::remove_dir_all(&tmp).ok();
}

//! POV-Ray scenes in the page: `sahne-pov` converts the text into a scene document (TOML),
//! which the page then treats as any other scene. Includes come only from the files the user
//! gave with the scene, by paths relative to its folder; the browser has no standard include
//! folder, so `#include "colors.inc"` fails, located, unless the user gives that file too.

use std::collections::BTreeMap;
use std::path::{Component, Path};

use serde_json::{json, Value};

use sahne_pov::{Loader, Warning};

/// A POV-Ray scene converted: the scene document as TOML text, and the reader's warnings.
#[derive(Clone, Debug, PartialEq)]
pub struct PovScene {
    /// The scene in Sahne's format, as TOML.
    pub toml: String,
    /// Features read but not rendered, and `#warning` texts, in the order they were met.
    pub warnings: Vec<Warning>,
}

impl PovScene {
    /// `{"toml": "...", "warnings": [{"message", "file", "line", "column", "text"}]}`: what
    /// `povToScene` gives the page.
    pub fn to_json(&self) -> Value {
        let warnings: Vec<Value> = self
            .warnings
            .iter()
            .map(|w| {
                json!({ "message": w.message, "file": w.loc.file.as_ref(), "line": w.loc.line,
                    "column": w.loc.col, "text": w.to_string() })
            })
            .collect();
        json!({ "toml": self.toml, "warnings": warnings })
    }
}

/// The files given with a scene, by their relative paths made plain (`a/../b` finds `b`); an
/// absolute path, or one that leaves the scene's folder, finds nothing.
struct GivenFiles(BTreeMap<String, Vec<u8>>);

impl Loader for GivenFiles {
    fn load(&self, path: &Path) -> Option<String> {
        let mut parts: Vec<&str> = Vec::new();
        for c in path.components() {
            match c {
                Component::Normal(s) => parts.push(s.to_str()?),
                Component::CurDir => {}
                Component::ParentDir => {
                    parts.pop()?;
                }
                Component::RootDir | Component::Prefix(_) => return None,
            }
        }
        let bytes = self.0.get(&parts.join("/"))?;
        // as POV-Ray's own files often are: a byte that is not UTF-8 is read as Latin-1
        Some(match std::str::from_utf8(bytes) {
            Ok(s) => s.to_string(),
            Err(_) => bytes.iter().copied().map(char::from).collect(),
        })
    }
}

/// Converts the POV-Ray scene `text` (named `file` in messages; includes from `files`, keyed by
/// paths relative to the scene's folder). `Err` is the reader's located message
/// (`file:line:column: message` and the chain of includes and macros), or, for a converted
/// scene that cannot be written as TOML (a bug), that error.
pub fn pov_to_scene(
    text: &str,
    file: &str,
    files: Vec<(String, Vec<u8>)>,
) -> Result<PovScene, String> {
    // the scene's own folder is the files' root: only its name is kept
    let name = file.rsplit(['/', '\\']).next().filter(|n| !n.is_empty()).unwrap_or("scene.pov");
    let loader = GivenFiles(files.into_iter().collect());
    let opts = sahne_pov::Options::default();
    let converted =
        sahne_pov::load(text, Path::new(name), &opts, &loader).map_err(|e| e.to_string())?;
    let toml = toml::to_string(&converted.desc)
        .map_err(|e| format!("{name}: the converted scene cannot be written as TOML: {e}"))?;
    Ok(PovScene { toml, warnings: converted.warnings })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = "#warning \"hi\"\ncamera { location <0, 1, -5> look_at 0 }\n\
        light_source { <2, 4, -3> color rgb 1 }\n\
        #include \"parts/ball.inc\"\n\
        plane { y, -1 pigment { checker color rgb 1 color rgb 0 } }\n";

    fn given() -> Vec<(String, Vec<u8>)> {
        vec![(
            "parts/ball.inc".to_string(),
            b"sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> } finish { phong 0.5 } }"
                .to_vec(),
        )]
    }

    #[test]
    fn a_pov_scene_becomes_toml_that_reads_back_as_the_same_description() {
        let scene = pov_to_scene(SCENE, "dir/balls.pov", given()).unwrap();
        let direct = sahne_pov::load(
            SCENE,
            Path::new("balls.pov"),
            &sahne_pov::Options::default(),
            &GivenFiles(given().into_iter().collect()),
        )
        .unwrap();
        let back = sahne_scene::parse(&scene.toml, sahne_scene::Format::Toml, "balls.toml")
            .unwrap_or_else(|e| panic!("{e}\n{}", scene.toml));
        // the writer leaves out values equal to the format's defaults, so the description read
        // back is compared as written: a fixed point, equal to the direct conversion's
        assert_eq!(toml::to_string(&back).unwrap(), scene.toml);
        assert_eq!(toml::to_string(&direct.desc).unwrap(), scene.toml);
        assert_eq!(back.objects.len(), 2);
        assert_eq!(back.camera, direct.desc.camera);
        assert_eq!(back.lights, direct.desc.lights);
        // and the page's renderer loads it: the red sphere in the middle of the picture
        let size = crate::Overrides { width: Some(40), height: Some(30), ..Default::default() };
        let mut r =
            crate::Renderer::load(&scene.toml, "toml", Default::default(), "balls.toml", &size)
                .unwrap();
        assert_eq!(r.pick(20.0, 15.0), 0, "the sphere under the centre");
        let sums = r.render_tile_sums(40, 30, 1, 18, 13, 22, 17, 0, 1).unwrap();
        let (red, green) = (sums[3 * 10], sums[3 * 10 + 1]);
        assert!(red > 0.2 && green < 0.05 * red.max(1.0), "red {red}, green {green}");
        let v = scene.to_json();
        assert_eq!(v["warnings"][0]["line"], 1, "{v}");
        assert_eq!(v["warnings"][0]["file"], "balls.pov", "{v}");
        assert!(v["toml"].as_str().unwrap().contains("[[objects]]"));
    }

    #[test]
    fn a_missing_include_fails_with_its_location_and_no_file_outside_is_read() {
        let err = pov_to_scene("\n  #include \"colors.inc\"\n", "a.pov", given()).unwrap_err();
        assert!(err.starts_with("a.pov:2:3:"), "{err}");
        assert!(err.contains("colors.inc"), "{err}");
        for name in ["/etc/passwd", "../parts/ball.inc", "parts/../../parts/ball.inc"] {
            let text = format!("#include \"{name}\"\n");
            assert!(pov_to_scene(&text, "a.pov", given()).is_err(), "{name} was read");
        }
        let ok = pov_to_scene("#include \"parts/x/../ball.inc\"\n", "a.pov", given()).unwrap();
        assert!(ok.toml.contains("sphere"), "{}", ok.toml);
    }
}

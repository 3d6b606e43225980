//! Every standard include file of the POV-Ray installed on the machine parses (issue 13). The
//! files are the user's (Debian's `povray-includes`), never Sahne's: without them the test has
//! nothing to read and passes, unless `SAHNE_REQUIRE_POVRAY=1` (set by `./dev test`, which
//! installs them) makes their absence a failure.

use std::path::Path;

use sahne_pov::{FsLoader, Options, SYSTEM_INCLUDE_DIR};

#[test]
fn every_standard_include_file_parses() {
    let dir = Path::new(SYSTEM_INCLUDE_DIR);
    let Ok(entries) = std::fs::read_dir(dir) else {
        assert!(
            std::env::var_os("SAHNE_REQUIRE_POVRAY").is_none(),
            "SAHNE_REQUIRE_POVRAY is set and {SYSTEM_INCLUDE_DIR} is missing"
        );
        eprintln!("skipped: no {SYSTEM_INCLUDE_DIR}");
        return;
    };
    let mut names: Vec<String> = entries
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".inc"))
        .collect();
    names.sort();
    assert!(names.len() >= 30, "only {} include files in {SYSTEM_INCLUDE_DIR}", names.len());
    let opts = Options { system_includes: true, ..Options::default() };
    let mut failed = Vec::new();
    for name in &names {
        // several files use colors.inc's names without including it, as POV-Ray's own scenes
        // always include it first
        let text = format!("#include \"colors.inc\"\n#include \"{name}\"\n");
        if let Err(e) = sahne_pov::read(&text, Path::new("includes.pov"), &opts, &FsLoader) {
            failed.push(format!("{name}: {e}"));
        }
    }
    assert!(
        failed.is_empty(),
        "{} of {} failed:\n{}",
        failed.len(),
        names.len(),
        failed.join("\n")
    );
}

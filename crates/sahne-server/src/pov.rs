//! POV-Ray scenes sent to the server: converted by `sahne-pov` into a scene description, with
//! `#include`s read from the files sent with the scene and from POV-Ray's standard include
//! folder of this machine, and from nowhere else of its file system.

use std::path::{Component, Path, PathBuf};

use serde_json::{json, Value};

use sahne_pov::{Loader, PovError, Warning};
use sahne_scene::SceneDesc;

use crate::error::ApiError;
use crate::input::SentFiles;
use crate::prepare::RenderQuery;

/// The reader's files for a sent scene: a relative path is one of the files sent (the scene's
/// folder is the request); an absolute one must lie inside `root` (POV-Ray's include folder),
/// after `..` is applied and symbolic links are followed. Everything else is not found.
pub(crate) struct ServerLoader<'a> {
    sent: &'a SentFiles,
    root: PathBuf,
    max_bytes: u64,
}

impl<'a> ServerLoader<'a> {
    /// Files sent with the scene, and those under `root`, each at most `max_bytes` long.
    pub(crate) fn new(sent: &'a SentFiles, root: &Path, max_bytes: u64) -> Self {
        ServerLoader { sent, root: root.to_path_buf(), max_bytes }
    }

    /// The file at the absolute `path` if it is inside the include folder.
    fn system_file(&self, path: &Path) -> Option<Vec<u8>> {
        let plain = lexically_plain(path)?;
        if !plain.starts_with(&self.root) {
            return None;
        }
        // a link inside the folder may point out of it: compare the real paths too
        let real = std::fs::canonicalize(&plain).ok()?;
        let real_root = std::fs::canonicalize(&self.root).ok()?;
        if !real.starts_with(&real_root) || !real.is_file() {
            return None;
        }
        if std::fs::metadata(&real).ok()?.len() > self.max_bytes {
            return None;
        }
        std::fs::read(&real).ok()
    }
}

impl Loader for ServerLoader<'_> {
    fn load(&self, path: &Path) -> Option<String> {
        let bytes = if path.is_absolute() {
            self.system_file(path)?
        } else {
            self.sent.get(path.to_str()?)?
        };
        // as POV-Ray's own files often are: a byte that is not UTF-8 is read as Latin-1
        Some(match String::from_utf8(bytes) {
            Ok(s) => s,
            Err(e) => e.into_bytes().into_iter().map(char::from).collect(),
        })
    }
}

/// `path` with `.` dropped and `..` applied, if it is absolute and never goes above `/`.
fn lexically_plain(path: &Path) -> Option<PathBuf> {
    let mut out = PathBuf::new();
    for c in path.components() {
        match c {
            Component::RootDir => out.push("/"),
            Component::CurDir => {}
            Component::ParentDir => {
                if !out.pop() || out.as_os_str().is_empty() {
                    return None;
                }
            }
            Component::Normal(s) => out.push(s),
            Component::Prefix(_) => return None,
        }
    }
    out.is_absolute().then_some(out)
}

/// A converted POV-Ray scene: its description (the query's `width`/`height` are the size
/// `image_width`/`image_height` read, as `sahne render --width` does) and the reader's warnings.
pub(crate) fn convert(
    text: &str,
    file: &str,
    sent: &SentFiles,
    query: &RenderQuery,
    max_bytes: u64,
) -> Result<(SceneDesc, Vec<Warning>), ApiError> {
    let image_size = match (query.width, query.height) {
        (Some(w), Some(h)) => Some((w, h)),
        (Some(w), None) => Some((w, (w.saturating_mul(3) / 4).max(1))),
        (None, Some(h)) => Some(((h.saturating_mul(4) / 3).max(1), h)),
        (None, None) => None,
    };
    let root = Path::new(sahne_pov::SYSTEM_INCLUDE_DIR);
    let opts = sahne_pov::Options {
        include_dirs: Vec::new(),
        system_includes: true,
        image_size,
        ..sahne_pov::Options::default()
    };
    let loader = ServerLoader::new(sent, root, max_bytes);
    let converted =
        sahne_pov::load(text, Path::new(file), &opts, &loader).map_err(|e| pov_error(&e))?;
    Ok((converted.desc, converted.warnings))
}

/// 400 for a POV-Ray scene the reader refuses: `message`, `file`, `line`, `column`, the chain
/// of includes and macros, and `text` as `sahne render` prints it.
pub(crate) fn pov_error(e: &PovError) -> ApiError {
    let problem = json!({
        "message": e.message, "path": Value::Null, "line": e.loc.line, "column": e.loc.col,
    });
    ApiError::bad_request("pov", e.to_string())
        .with("file", e.loc.file.as_ref())
        .with("line", e.loc.line)
        .with("column", e.loc.col)
        .with("chain", e.chain.clone())
        .with("text", e.to_string())
        .with_errors(vec![problem])
}

/// A reader's warning as JSON: `code: "pov"`, `message`, `file`, `line`, `column`, `text`.
pub(crate) fn warning_json(w: &Warning) -> Value {
    json!({
        "code": "pov", "message": w.message, "file": w.loc.file.as_ref(), "line": w.loc.line,
        "column": w.loc.col, "text": w.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_are_made_plain_and_never_climb_above_the_root() {
        let p = |s: &str| lexically_plain(Path::new(s));
        assert_eq!(
            p("/usr/share/./povray/a/../colors.inc"),
            Some("/usr/share/povray/colors.inc".into())
        );
        assert_eq!(p("/usr/share/povray/../../../etc/passwd"), Some("/etc/passwd".into()));
        assert_eq!(p("/../etc/passwd"), None);
        assert_eq!(p("relative/x.inc"), None);
    }

    #[test]
    fn the_loader_reads_sent_files_and_only_the_include_folder_of_the_machine() {
        let dir = std::env::temp_dir().join(format!("sahne-pov-loader-{}", std::process::id()));
        let root = dir.join("include");
        std::fs::create_dir_all(&root).unwrap();
        std::fs::write(root.join("inside.inc"), "#declare A = 1;").unwrap();
        std::fs::write(dir.join("outside.inc"), "#declare B = 2;").unwrap();
        let sent = SentFiles::default();
        let loader = ServerLoader::new(&sent, &root, 1 << 20);
        assert_eq!(loader.load(&root.join("inside.inc")).as_deref(), Some("#declare A = 1;"));
        assert_eq!(loader.load(&dir.join("outside.inc")), None);
        assert_eq!(loader.load(&root.join("../outside.inc")), None);
        assert_eq!(loader.load(Path::new("/etc/passwd")), None);
        // a relative path is a sent file, never one of the server's working folder
        assert_eq!(loader.load(Path::new("Cargo.toml")), None);
        #[cfg(unix)]
        {
            let link = root.join("link.inc");
            let _ = std::fs::remove_file(&link);
            std::os::unix::fs::symlink(dir.join("outside.inc"), &link).unwrap();
            assert_eq!(loader.load(&link), None, "a link out of the folder is refused");
        }
        // a file over the size limit is not read
        let small = ServerLoader::new(&sent, &root, 4);
        assert_eq!(small.load(&root.join("inside.inc")), None);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

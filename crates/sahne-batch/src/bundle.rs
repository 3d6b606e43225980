//! The files a picture is made from, named by the paths its scene or model uses and known by
//! their content (SHA-256): gathered from disk once, then served from memory, so that a picture
//! is built from exactly the bytes its hash names, here or on a farm's worker.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use sahne_io::{normalize_path, AssetResolver, DirResolver, IoError};
use sha2::{Digest, Sha256};

/// The folder of the job's own files (an environment image) inside a bundle: no path that a
/// scene or model names can begin with it, since those are relative paths of its own folder.
pub const JOB_FILES: &str = "@job";

/// SHA-256 of `bytes`, as 64 hex digits.
pub fn sha256_hex(bytes: &[u8]) -> String {
    hex(&Sha256::digest(bytes))
}

/// Lowercase hex digits of `bytes`.
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// A set of files held in memory, by path.
#[derive(Clone, Debug, Default)]
pub struct Bundle {
    files: BTreeMap<String, Arc<Vec<u8>>>,
}

impl Bundle {
    /// An empty bundle.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds the file at `path`.
    pub fn insert(&mut self, path: impl Into<String>, bytes: Arc<Vec<u8>>) {
        self.files.insert(path.into(), bytes);
    }

    /// Each file's path and SHA-256.
    pub fn hashes(&self) -> BTreeMap<String, String> {
        self.files.iter().map(|(p, b)| (p.clone(), sha256_hex(b))).collect()
    }

    /// The files, by path.
    pub fn files(&self) -> impl Iterator<Item = (&str, &Arc<Vec<u8>>)> {
        self.files.iter().map(|(p, b)| (p.as_str(), b))
    }
}

impl AssetResolver for Bundle {
    fn load(&self, path: &str) -> Result<Vec<u8>, IoError> {
        let key = normalize_path(path);
        match self.files.get(&key) {
            Some(b) => Ok(b.as_ref().clone()),
            None => Err(IoError::NotFound {
                path: path.to_string(),
                resolved: format!("`{key}` among the picture's files"),
                reason: "it is not one of them".into(),
            }),
        }
    }
}

/// Reads files from a product's folder (never outside it) and the job's environment image,
/// keeping each one read: after a model is imported or a scene built through it, it holds
/// exactly the files that the picture needs.
pub struct Gather {
    dir: DirResolver,
    environment: Option<(String, PathBuf)>,
    seen: Mutex<Bundle>,
}

impl Gather {
    /// Files of the folder `dir`; `environment` is the job's environment image, served as
    /// `@job/NAME`.
    pub fn new(dir: &Path, environment: Option<&Path>) -> Self {
        let environment = environment.map(|p| {
            let name =
                p.file_name().map_or("environment".into(), |n| n.to_string_lossy().into_owned());
            (format!("{JOB_FILES}/{name}"), p.to_path_buf())
        });
        Gather { dir: DirResolver::new(dir), environment, seen: Mutex::new(Bundle::new()) }
    }

    /// The bundle path of the job's environment image, if there is one.
    pub fn environment_path(&self) -> Option<&str> {
        self.environment.as_ref().map(|(k, _)| k.as_str())
    }

    /// The files read so far.
    pub fn bundle(&self) -> Bundle {
        self.seen.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }
}

impl AssetResolver for Gather {
    fn load(&self, path: &str) -> Result<Vec<u8>, IoError> {
        let key = normalize_path(path);
        if let Some(b) = self.seen.lock().unwrap_or_else(|e| e.into_inner()).files.get(&key) {
            return Ok(b.as_ref().clone());
        }
        let bytes = match &self.environment {
            Some((k, file)) if *k == key => {
                sahne_io::read_file(file).map_err(|e| IoError::NotFound {
                    path: path.to_string(),
                    resolved: file.display().to_string(),
                    reason: e.to_string(),
                })?
            }
            _ => self.dir.load(&key)?,
        };
        let mut seen = self.seen.lock().unwrap_or_else(|e| e.into_inner());
        seen.insert(key, Arc::new(bytes.clone()));
        Ok(bytes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_gather_keeps_what_was_read_and_a_bundle_serves_it() {
        let dir = std::env::temp_dir().join(format!("sahne-gather-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("tex")).unwrap();
        std::fs::write(dir.join("tex/a.png"), b"abc").unwrap();
        std::fs::write(dir.join("sky.hdr"), b"sky").unwrap();
        let g = Gather::new(&dir.join("tex"), Some(&dir.join("sky.hdr")));
        assert_eq!(g.load("./a.png").unwrap(), b"abc");
        assert_eq!(g.load("@job/sky.hdr").unwrap(), b"sky");
        assert!(g.load("../sky.hdr").is_err(), "the folder is not left");
        let b = g.bundle();
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(b.load("a.png").unwrap(), b"abc", "served from memory");
        let h = b.hashes();
        assert_eq!(h.keys().collect::<Vec<_>>(), ["@job/sky.hdr", "a.png"]);
        // SHA-256("abc"), FIPS 180-2 appendix B.1
        assert_eq!(h["a.png"], "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
        assert!(b.load("b.png").unwrap_err().to_string().contains("b.png"));
        // nothing but the files gathered: no path of the machine that builds from it
        for outside in ["/etc/passwd", "../a.png", "tex/a.png", "/a.png/.."] {
            assert!(b.load(outside).is_err(), "{outside}");
        }
    }
}

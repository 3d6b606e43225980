use std::collections::HashMap;

use crate::IoError;
#[cfg(feature = "fs")]
use crate::Limits;

/// Hands over the files a scene refers to (meshes, textures) as bytes, by the path written in
/// the scene (relative to the scene's folder, `/`-separated).
pub trait AssetResolver: Sync {
    /// The bytes of the asset at `path`.
    fn load(&self, path: &str) -> Result<Vec<u8>, IoError>;
}

/// Assets held in memory, keyed by path: for the browser and the server, where a scene's files
/// arrive with it.
#[derive(Clone, Debug, Default)]
pub struct MemoryResolver {
    files: HashMap<String, Vec<u8>>,
}

impl MemoryResolver {
    /// An empty set of assets.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds (or replaces) the file at `path`.
    pub fn insert(&mut self, path: impl Into<String>, bytes: Vec<u8>) {
        self.files.insert(normalize_path(&path.into()), bytes);
    }

    /// The paths held.
    pub fn paths(&self) -> impl Iterator<Item = &str> {
        self.files.keys().map(String::as_str)
    }
}

/// A path as a key of files held in memory: `./a//b` and `a/b` name the same file (`..` is
/// kept, for the lookup to miss).
pub fn normalize_path(p: &str) -> String {
    p.split('/').filter(|s| !s.is_empty() && *s != ".").collect::<Vec<_>>().join("/")
}

impl AssetResolver for MemoryResolver {
    fn load(&self, path: &str) -> Result<Vec<u8>, IoError> {
        let key = normalize_path(path);
        self.files.get(&key).cloned().ok_or_else(|| IoError::NotFound {
            path: path.to_string(),
            resolved: format!("`{key}` among the files sent with the scene"),
            reason: "no such file was sent".into(),
        })
    }
}

/// Assets from a folder on disk. Paths are taken relative to the folder and may not leave it:
/// `..` past the top, absolute paths and links that point outside are refused.
#[cfg(feature = "fs")]
#[derive(Clone, Debug)]
pub struct DirResolver {
    root: std::path::PathBuf,
    limits: Limits,
}

#[cfg(feature = "fs")]
impl DirResolver {
    /// Assets from the folder `root`, each at most [`Limits::DEFAULT`]'s `max_file_bytes`.
    pub fn new(root: impl Into<std::path::PathBuf>) -> Self {
        Self::with_limits(root, Limits::DEFAULT)
    }

    /// Assets from the folder `root`, each at most `limits.max_file_bytes`.
    pub fn with_limits(root: impl Into<std::path::PathBuf>, limits: Limits) -> Self {
        DirResolver { root: root.into(), limits }
    }
}

#[cfg(feature = "fs")]
impl AssetResolver for DirResolver {
    fn load(&self, path: &str) -> Result<Vec<u8>, IoError> {
        use std::path::{Component, Path};
        // resolve `.` and `..` by hand first: `..` past the top, and absolute paths, leave
        let mut rel = std::path::PathBuf::new();
        for c in Path::new(path).components() {
            match c {
                Component::Normal(s) => rel.push(s),
                Component::CurDir => {}
                Component::ParentDir => {
                    if !rel.pop() {
                        return Err(IoError::OutsideRoot { path: path.to_string() });
                    }
                }
                Component::RootDir | Component::Prefix(_) => {
                    return Err(IoError::OutsideRoot { path: path.to_string() });
                }
            }
        }
        let full = self.root.join(&rel);
        let not_found = |e: std::io::Error| IoError::NotFound {
            path: path.to_string(),
            resolved: full.display().to_string(),
            reason: e.to_string(),
        };
        // a link inside the folder may still point outside it
        let real = full.canonicalize().map_err(not_found)?;
        let root = self.root.canonicalize().map_err(not_found)?;
        if !real.starts_with(&root) {
            return Err(IoError::OutsideRoot { path: path.to_string() });
        }
        read_file_with_limits(&real, &self.limits).map_err(not_found)
    }
}

/// The whole file at `path`, as [`std::fs::read`] gives it; a large file is read in parts on
/// all threads, so that the fresh pages of the buffer are faulted in (zeroed, mapped) by
/// several cores at once rather than by one.
/// At most [`Limits::DEFAULT`]'s `max_file_bytes`.
#[cfg(feature = "fs")]
pub fn read_file(path: &std::path::Path) -> std::io::Result<Vec<u8>> {
    read_file_with_limits(path, &Limits::DEFAULT)
}

/// As [`read_file`], refusing a file of more than `limits.max_file_bytes` bytes before reading
/// it (an error of kind [`std::io::ErrorKind::FileTooLarge`]).
#[cfg(feature = "fs")]
pub fn read_file_with_limits(path: &std::path::Path, limits: &Limits) -> std::io::Result<Vec<u8>> {
    let file = std::fs::File::open(path)?;
    let len = file.metadata()?.len();
    if len > limits.max_file_bytes {
        let m = crate::limits::over(
            "the file's size in bytes",
            len,
            limits.max_file_bytes,
            "max_file_bytes",
        );
        return Err(std::io::Error::new(std::io::ErrorKind::FileTooLarge, m));
    }
    #[cfg(unix)]
    return read_in_parts(file, len, limits.max_file_bytes);
    #[cfg(not(unix))]
    {
        let mut bytes = Vec::new();
        // a file that grows while it is read stops at the limit, one byte over it to tell
        let mut capped = std::io::Read::take(file, limits.max_file_bytes.saturating_add(1));
        std::io::Read::read_to_end(&mut capped, &mut bytes)?;
        too_large(bytes, limits.max_file_bytes)
    }
}

/// `bytes`, unless they are more than `max`, which a file that grew while it was read can be.
#[cfg(feature = "fs")]
fn too_large(bytes: Vec<u8>, max: u64) -> std::io::Result<Vec<u8>> {
    if bytes.len() as u64 > max {
        let m = crate::limits::over(
            "the file's size in bytes",
            bytes.len() as u64,
            max,
            "max_file_bytes",
        );
        return Err(std::io::Error::new(std::io::ErrorKind::FileTooLarge, m));
    }
    Ok(bytes)
}

#[cfg(all(feature = "fs", unix))]
fn read_in_parts(file: std::fs::File, len: u64, max: u64) -> std::io::Result<Vec<u8>> {
    use std::io::Read;
    use std::os::unix::fs::FileExt;
    const PART: usize = 8 << 20;
    if len < 2 * PART as u64 || sahne_core::par::threads() < 2 {
        let mut bytes = Vec::new();
        // a file that grows while it is read stops at the limit, one byte over it to tell
        file.take(max.saturating_add(1)).read_to_end(&mut bytes)?;
        return too_large(bytes, max);
    }
    let mut bytes = vec![0u8; usize::try_from(len).map_err(std::io::Error::other)?];
    let failed = std::sync::Mutex::new(None);
    sahne_core::par::for_each_chunk_mut(&mut bytes, PART, |i, part| {
        if let Err(e) = file.read_exact_at(part, (i * PART) as u64) {
            failed.lock().unwrap_or_else(|p| p.into_inner()).get_or_insert(e);
        }
    });
    match failed.into_inner().unwrap_or_else(|p| p.into_inner()) {
        Some(e) => Err(e),
        None => Ok(bytes),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memory_resolver_normalizes_paths_and_names_missing_files() {
        let mut m = MemoryResolver::new();
        m.insert("./meshes//a.obj", b"x".to_vec());
        assert_eq!(m.load("meshes/a.obj").unwrap(), b"x");
        let e = m.load("b.obj").unwrap_err().to_string();
        assert!(e.contains("b.obj"), "{e}");
    }

    #[cfg(feature = "fs")]
    #[test]
    fn dir_resolver_refuses_paths_outside_its_folder() {
        let dir = std::env::temp_dir().join(format!("sahne-io-test-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("sub")).unwrap();
        std::fs::write(dir.join("sub/a.txt"), b"hello").unwrap();
        let r = DirResolver::new(dir.join("sub"));
        assert_eq!(r.load("a.txt").unwrap(), b"hello");
        assert_eq!(r.load("./x/../a.txt").unwrap(), b"hello");
        assert!(matches!(r.load("../sub/a.txt"), Err(IoError::OutsideRoot { .. })));
        assert!(matches!(r.load("/etc/passwd"), Err(IoError::OutsideRoot { .. })));
        match r.load("missing.png") {
            Err(IoError::NotFound { resolved, .. }) => assert!(resolved.contains("missing.png")),
            other => panic!("{other:?}"),
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[cfg(feature = "fs")]
    #[test]
    fn a_large_file_read_in_parts_is_the_file() {
        let path = std::env::temp_dir().join(format!("sahne-read-{}.bin", std::process::id()));
        // 8 MiB parts: two whole ones and a short last one
        let bytes: Vec<u8> = (0..(17u32 << 20) + 12345).map(|i| (i * 7 + i / 4093) as u8).collect();
        std::fs::write(&path, &bytes).unwrap();
        let read = read_file(&path);
        let small = std::fs::write(&path, b"small").and_then(|()| read_file(&path));
        std::fs::remove_file(&path).unwrap();
        assert!(read.unwrap() == bytes, "the parts make the file");
        assert_eq!(small.unwrap(), b"small");
        assert!(read_file(&path).is_err(), "a missing file is an error");
    }
}

//! Writing output files so that a failure never leaves half of one.

use std::path::Path;

/// Writes `bytes` to a temporary file beside `path` and renames it into place, so that a failure
/// never leaves a truncated file or destroys an older one (a rename within one folder is
/// atomic on POSIX file systems).
pub fn write_atomically(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = path.file_name().map_or("out".into(), |n| n.to_string_lossy().into_owned());
    let tmp = dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let written = std::fs::write(&tmp, bytes).and_then(|()| std::fs::rename(&tmp, path));
    if written.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    written
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_is_replaced_whole_or_not_at_all() {
        let dir = std::env::temp_dir().join(format!("sahne-write-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("a.png");
        write_atomically(&f, b"one").unwrap();
        write_atomically(&f, b"two").unwrap();
        let into_missing = write_atomically(&dir.join("no/such/b.png"), b"x");
        let left: Vec<_> =
            std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
        let read = std::fs::read(&f).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(read, b"two");
        assert!(into_missing.is_err());
        assert_eq!(left, ["a.png"], "no temporary file is left");
    }
}

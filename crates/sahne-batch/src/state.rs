//! What a job has made, kept beside the job file (`JOB.sahne-state`): one line per file
//! written, its key and its path. A file is up to date when it is there and its last line's key
//! is the key of what it would be made from now; a line cut short by a crash is ignored.

use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The files a job made, by path.
pub struct State {
    path: PathBuf,
    done: Mutex<HashMap<PathBuf, String>>,
    file: Mutex<Option<std::fs::File>>,
}

impl State {
    /// The state file of the job file `job`: `DIR/NAME.sahne-state`.
    pub fn path_for(job: &Path) -> PathBuf {
        let name = job.file_stem().map_or("job".into(), |s| s.to_string_lossy().into_owned());
        job.with_file_name(format!("{name}.sahne-state"))
    }

    /// Reads the state at `path` (none yet: empty).
    pub fn open(path: &Path) -> State {
        let text = std::fs::read_to_string(path).unwrap_or_default();
        let mut done = HashMap::new();
        for line in text.lines() {
            if let Some((key, file)) = line.split_once(' ') {
                if key.len() == 64 && key.bytes().all(|b| b.is_ascii_hexdigit()) {
                    done.insert(PathBuf::from(file), key.to_string());
                }
            }
        }
        State { path: path.to_path_buf(), done: Mutex::new(done), file: Mutex::new(None) }
    }

    /// Whether `file` is there and was made from `key`.
    pub fn is_current(&self, file: &Path, key: &str) -> bool {
        let done = self.done.lock().unwrap_or_else(|e| e.into_inner());
        done.get(file).is_some_and(|k| k == key) && file.is_file()
    }

    /// Notes that `file` was written from `key`.
    pub fn record(&self, file: &Path, key: &str) -> std::io::Result<()> {
        let mut guard = self.file.lock().unwrap_or_else(|e| e.into_inner());
        if guard.is_none() {
            *guard = Some(std::fs::OpenOptions::new().create(true).append(true).open(&self.path)?);
        }
        let f = guard.as_mut().ok_or_else(|| std::io::Error::other("no state file"))?;
        // one write of the whole line, so that lines of two processes never interleave
        f.write_all(format!("{key} {}\n", file.display()).as_bytes())?;
        let mut done = self.done.lock().unwrap_or_else(|e| e.into_inner());
        done.insert(file.to_path_buf(), key.to_string());
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_is_current_only_with_its_key_and_only_while_it_is_there() {
        let dir = std::env::temp_dir().join(format!("sahne-state-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let job = dir.join("cat.toml");
        let path = State::path_for(&job);
        assert_eq!(path, dir.join("cat.sahne-state"));
        let (a, b) = (dir.join("a.png"), dir.join("b.png"));
        std::fs::write(&a, b"x").unwrap();
        let (k1, k2) = ("1".repeat(64), "2".repeat(64));
        let s = State::open(&path);
        s.record(&a, &k1).unwrap();
        s.record(&b, &k1).unwrap();
        drop(s);
        // a crash mid-line leaves a line that does not count
        let mut text = std::fs::read_to_string(&path).unwrap();
        text.push_str(&format!("{} {}", &k2[..20], a.display()));
        std::fs::write(&path, text).unwrap();
        let s = State::open(&path);
        let seen = [s.is_current(&a, &k1), s.is_current(&a, &k2), s.is_current(&b, &k1)];
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(seen, [true, false, false], "b was never written");
    }
}

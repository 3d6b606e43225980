//! Scene errors: every problem of a file, each with its key path and, where the format has
//! them, its line and column.

use std::fmt;

/// Validation reports at most this many problems (sorted by position); the rest are counted in
/// [`SceneError::more`]. At most `sahne_io::Limits::max_problems` are collected to choose them
/// from, in the order they are found; a limit below this one also shows no more than it (and
/// at least one).
pub const MAX_PROBLEMS: usize = 20;

/// One segment of a key path.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Seg {
    /// A table key.
    Key(String),
    /// An array index.
    Index(usize),
}

/// A key path such as `objects[3].radius`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct KeyPath(pub Vec<Seg>);

impl KeyPath {
    /// The empty path: the document itself.
    pub fn root() -> Self {
        KeyPath(Vec::new())
    }

    /// This path with a key added.
    pub fn key(&self, k: &str) -> KeyPath {
        self.with(Seg::Key(k.to_string()))
    }

    /// This path with an index added.
    pub fn index(&self, i: usize) -> KeyPath {
        self.with(Seg::Index(i))
    }

    /// This path followed by `rest`.
    pub fn join(&self, rest: &KeyPath) -> KeyPath {
        KeyPath([self.0.as_slice(), rest.0.as_slice()].concat())
    }

    fn with(&self, last: Seg) -> KeyPath {
        let mut segs = Vec::with_capacity(self.0.len() + 1);
        segs.extend_from_slice(&self.0);
        segs.push(last);
        KeyPath(segs)
    }
}

impl fmt::Display for KeyPath {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        for (i, s) in self.0.iter().enumerate() {
            match s {
                Seg::Key(k) if i == 0 => write!(f, "{k}")?,
                Seg::Key(k) => write!(f, ".{k}")?,
                Seg::Index(n) => write!(f, "[{n}]")?,
            }
        }
        Ok(())
    }
}

/// One problem in a scene.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    /// The key path, for example `objects[3].radius`; empty for the document as a whole.
    pub path: String,
    /// What is wrong, with the valid choices or the nearest valid key where that helps.
    pub message: String,
    /// 1-based line, where the format gives one.
    pub line: Option<u32>,
    /// 1-based column (in characters), where the format gives one.
    pub column: Option<u32>,
}

/// A scene that cannot be rendered, with all its problems.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub struct SceneError {
    /// The file, as named by the caller (a path, or a label such as `<request>`).
    pub file: String,
    /// The problems, sorted by position, at most [`MAX_PROBLEMS`].
    pub problems: Vec<Problem>,
    /// How many more problems there were beyond those listed.
    pub more: usize,
}

impl SceneError {
    /// An error with a single problem.
    pub fn single(file: &str, path: impl Into<String>, message: impl Into<String>) -> Self {
        SceneError {
            file: file.to_string(),
            problems: vec![Problem {
                path: path.into(),
                message: message.into(),
                line: None,
                column: None,
            }],
            more: 0,
        }
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        if let Some(l) = self.line {
            write!(f, "{l}:")?;
            if let Some(c) = self.column {
                write!(f, "{c}:")?;
            }
            write!(f, " ")?;
        }
        if !self.path.is_empty() {
            write!(f, "{}: ", self.path)?;
        }
        write!(f, "{}", self.message)
    }
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        for (i, p) in self.problems.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{}:{p}", self.file)?;
        }
        if self.more > 0 {
            write!(f, "\n{}: ... and {} more problems", self.file, self.more)?;
        }
        Ok(())
    }
}

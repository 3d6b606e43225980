//! Located errors and warnings: every problem names `file:line:column`, and the chain of
//! macro calls and includes that led there.

use std::fmt;
use std::rc::Rc;

/// A place in a source file: the file's name as given, 1-based line and column (columns count
/// characters, not bytes).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Loc {
    /// The file name as the scene or `#include` named it.
    pub file: Rc<str>,
    /// 1-based line.
    pub line: u32,
    /// 1-based column, in characters.
    pub col: u32,
}

impl fmt::Display for Loc {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}:{}", self.file, self.line, self.col)
    }
}

/// A problem that stops the reading: where, what, and how the reader got there.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub struct PovError {
    /// Where the problem is.
    pub loc: Loc,
    /// What it is, one line.
    pub message: String,
    /// Innermost first: "in macro Foo called at scene.pov:12:3", "in file a.inc included at
    /// scene.pov:2:1".
    pub chain: Vec<String>,
}

impl PovError {
    /// An error at `loc` with no chain (the reader adds it).
    pub fn new(loc: Loc, message: impl Into<String>) -> PovError {
        PovError { loc, message: message.into(), chain: Vec::new() }
    }
}

impl fmt::Display for PovError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.loc, self.message)?;
        for c in &self.chain {
            write!(f, "\n  {c}")?;
        }
        Ok(())
    }
}

/// Something read but not rendered, or a `#warning`/`#debug` text: reading goes on.
#[derive(Clone, Debug, PartialEq)]
pub struct Warning {
    /// Where it was read.
    pub loc: Loc,
    /// What it says.
    pub message: String,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: warning: {}", self.loc, self.message)
    }
}

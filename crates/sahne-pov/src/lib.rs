//! A reader of POV-Ray's scene description language (SDL) into Sahne's scene description.
//!
//! Reading goes in three steps: [`lexer`] splits the text into located tokens; the
//! [`Reader`] runs directives (`#declare`, `#if`, `#while`, `#macro`, `#include` ...) as it
//! meets them, evaluates expressions, and keeps blocks (`sphere { .. }`) as a small tree
//! ([`Block`]); [`scene`] turns the tree into a [`sahne_scene::SceneDesc`]. Every error is
//! located as `file:line:column` with the chain of macro calls and includes; nothing in the
//! input can make the reader panic or hang (depth and step limits are errors).
//!
//! ```
//! let read = sahne_pov::read_str("#declare R = 2;\n#if (R > 1) sphere { <0, 0, 5>, R } #end",
//!     "s.pov", &sahne_pov::Options::default()).unwrap();
//! assert_eq!(read.items.len(), 1);
//! ```
#![deny(missing_docs)]

pub mod block;
mod compound;
mod directive;
pub mod error;
mod expr;
mod extent;
mod fileio;
mod functions;
pub mod lexer;
pub mod reader;
pub mod scene;
pub mod transform;
pub mod value;

use std::path::Path;

pub use block::{Block, Item};
pub use error::{Loc, PovError, Warning};
pub use reader::{FsLoader, Loader, MemoryLoader, Options, Reader, SYSTEM_INCLUDE_DIR};
pub use value::Value;

/// A scene file read: its top-level items, the warnings and the `#debug` texts.
#[derive(Clone, Debug, PartialEq)]
pub struct Read {
    /// The scene's blocks and other items, in order.
    pub items: Vec<Item>,
    /// Features read but not rendered, `#warning` texts.
    pub warnings: Vec<Warning>,
    /// `#debug` texts.
    pub messages: Vec<String>,
}

/// Reads the scene `text` (from the file `file`), its includes through `loader`.
pub fn read(
    text: &str,
    file: &Path,
    opts: &Options,
    loader: &dyn Loader,
) -> Result<Read, PovError> {
    let mut r = Reader::new(text, file, opts, loader)?;
    let items = r.scene_items()?;
    Ok(Read { items, warnings: r.warnings().to_vec(), messages: r.messages().to_vec() })
}

/// Reads a scene that includes nothing (an `#include` is an error: file not found).
pub fn read_str(text: &str, file: &str, opts: &Options) -> Result<Read, PovError> {
    read(text, Path::new(file), opts, &MemoryLoader::default())
}

/// Reads the scene `text` (from the file `file`, includes through `loader`) and converts it to
/// Sahne's scene description, with every warning of both steps.
pub fn load(
    text: &str,
    file: &Path,
    opts: &Options,
    loader: &dyn Loader,
) -> Result<scene::Converted, PovError> {
    scene::convert(&read(text, file, opts, loader)?)
}

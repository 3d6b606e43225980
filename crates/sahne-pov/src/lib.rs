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

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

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
    /// The TrueType fonts `text` objects name (`ttf "file"`), by name as written, as the
    /// loader gave them (looked up as includes are); a font it did not find is missing.
    pub fonts: BTreeMap<String, Vec<u8>>,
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
    let fonts = fonts_of(&items, file, opts, loader);
    Ok(Read { items, warnings: r.warnings().to_vec(), messages: r.messages().to_vec(), fonts })
}

/// The fonts of the `text` objects in `items` (nested blocks included), looked up beside the
/// scene, then in the include folders, then in POV-Ray's own.
pub(crate) fn fonts_of(
    items: &[Item],
    file: &Path,
    opts: &Options,
    loader: &dyn Loader,
) -> BTreeMap<String, Vec<u8>> {
    // each block once: a declared block is shared by every copy (a union doubled in a loop
    // holds 2^n copies of a few blocks)
    fn names(items: &[Item], seen: &mut BTreeSet<usize>, out: &mut BTreeSet<String>) {
        for w in items.windows(2) {
            if let (Item::Word(k, _), Item::Value(Value::Str(name), _)) = (&w[0], &w[1]) {
                if k == "ttf" {
                    out.insert(name.clone());
                }
            }
        }
        for i in items {
            let b = match i {
                Item::Block(b) | Item::Value(Value::Block(b), _) => b,
                _ => continue,
            };
            if seen.insert(std::rc::Rc::as_ptr(b) as usize) {
                names(&b.items, seen, out);
            }
        }
    }
    let mut wanted = BTreeSet::new();
    names(items, &mut BTreeSet::new(), &mut wanted);
    let mut dirs: Vec<PathBuf> = file.parent().map(Path::to_path_buf).into_iter().collect();
    dirs.extend(opts.include_dirs.iter().cloned());
    if opts.system_includes {
        dirs.push(PathBuf::from(SYSTEM_INCLUDE_DIR));
    }
    wanted
        .into_iter()
        .filter_map(|name| {
            let bytes = dirs.iter().find_map(|d| loader.load_bytes(&d.join(&name)))?;
            Some((name, bytes))
        })
        .collect()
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

//! The Sahne scene format (`scene-format.md`, version 1): parse a TOML or JSON document into a
//! [`SceneDesc`], validate it with every problem located (`file:line:col: key.path: problem`),
//! and [`build`] a renderable scene from it, loading meshes and textures through an
//! [`sahne_io::AssetResolver`].
//!
//! ```
//! use sahne_scene::{load, Format};
//! let text = r#"
//! version = 1
//! [render]
//! width = 8
//! height = 6
//! [[objects]]
//! type = "sphere"
//! center = [0, 0, -3]
//! radius = 1
//! "#;
//! let built = load(text, Format::Toml, "doc.toml", &sahne_io::MemoryResolver::new()).unwrap();
//! assert_eq!(built.settings.width, 8);
//!
//! let err = load("version = 1\n[[objects]]\ntype = \"sphere\"\ncenter = [0, 0, 0]\nradius = -2\n",
//!     Format::Toml, "bad.toml", &sahne_io::MemoryResolver::new()).unwrap_err();
//! assert_eq!(err.to_string(), "bad.toml:5:10: objects[0].radius: must be positive, found -2");
//! ```
#![deny(missing_docs)]

mod build;
pub mod desc;
mod error;
mod format;
mod locate;
mod model;
mod overrides;
mod parse;
pub mod schema;
mod split;
pub mod studio;
mod suggest;
mod summary;
mod sweeps;
mod tagged;
mod validate;
pub mod values;
mod view;

pub use build::{
    build, build_quick_with, build_with, build_with_limits, transform_of, Built, Models,
    MAX_ENVIRONMENT_PIXELS, TILE_SIZE,
};
pub use desc::SceneDesc;
pub use error::{KeyPath, Problem, SceneError, Seg, MAX_PROBLEMS};
pub use format::Format;
pub use locate::line_col;
pub use model::{material_indices, part_indices, PartChoice};
pub use overrides::{OverrideSource, Overrides};
pub use parse::{apply_overrides, parse, parse_with_limits, parse_with_overrides};
pub use summary::{build_summarized, BoundsSummary, SceneSummary};
pub use sweeps::sweep_problem;
pub use validate::{FORMAT_VERSION, MAX_IMAGE_SIDE};
pub use view::View;

/// Parses, validates and builds a scene document in one step.
pub fn load(
    text: &str,
    format: Format,
    file: &str,
    assets: &dyn sahne_io::AssetResolver,
) -> Result<Built, SceneError> {
    let desc = parse(text, format, file)?;
    build(desc, assets, file)
}

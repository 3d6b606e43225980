//! A reader of POV-Ray's scene description language (SDL) into Sahne's scene description.
#![deny(missing_docs)]

pub mod error;
pub mod lexer;

pub use error::{Loc, PovError, Warning};

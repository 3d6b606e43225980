//! Codecs for Sahne, bytes to data and back: PNG and EXR output, PNG and JPEG textures,
//! Wavefront OBJ meshes, glTF 2.0 models ([`gltf`]), and the [`AssetResolver`]s that hand a scene's files over as bytes (a
//! folder on disk behind the `fs` feature, or memory for the browser and the server).
//!
//! ```
//! use sahne_core::{film::Image, math::Rgb};
//! let img = Image::from_pixels(2, 1, vec![Rgb::new(1.0, 0.0, 0.0), Rgb::splat(0.5)]);
//! let png = sahne_io::encode_png(&img).unwrap();
//! let back = sahne_io::decode_texture(&png).unwrap();
//! assert_eq!(back.width, 2);
//! assert!((back.get(1, 0).g - 0.5).abs() < 0.01);
//! ```
#![deny(missing_docs)]

mod environment;
mod error;
pub mod gltf;
mod image_codec;
mod limits;
mod obj;
mod resolver;
#[cfg(feature = "fs")]
mod write;

mod alpha_codec;
pub use alpha_codec::{encode_exr_rgba, encode_png_rgba};

pub use environment::{decode_environment, MAX_PIXELS_PER_BYTE};
pub use error::IoError;
pub use image_codec::{
    decode_texture, decode_texture_with_limits, decode_texture_with_stats,
    decode_texture_with_stats_and_limits, encode_exr, encode_png, image_dimensions,
    texture_from_rgba8, DecodedTexture, ImageFormat,
};
pub use limits::Limits;
pub use obj::{parse_obj, parse_obj_with_limits, MeshData};
pub use resolver::{normalize_path, AssetResolver, MemoryResolver};
#[cfg(feature = "fs")]
pub use resolver::{read_file, read_file_with_limits, DirResolver};
#[cfg(feature = "fs")]
pub use write::write_atomically;

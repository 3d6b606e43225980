/// What can go wrong while reading or writing assets.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum IoError {
    /// An asset could not be found or read.
    #[error("cannot read `{path}` (resolved to {resolved}): {reason}")]
    NotFound {
        /// The path as written in the scene.
        path: String,
        /// Where it was looked for.
        resolved: String,
        /// Why it failed.
        reason: String,
    },
    /// The path leaves the folder that assets may come from.
    #[error("`{path}` is outside the scene's folder; assets must be inside it")]
    OutsideRoot {
        /// The path as written in the scene.
        path: String,
    },
    /// An image could not be decoded or encoded.
    #[error("image: {0}")]
    Image(String),
    /// A mesh file is malformed.
    #[error("mesh: {0}")]
    Mesh(String),
    /// A glTF file is malformed or asks for what Sahne cannot do.
    #[error("`{file}`: {message}")]
    Gltf {
        /// The glTF file, as the scene names it.
        file: String,
        /// What is wrong, and where in the file.
        message: String,
    },
    /// An environment image (Radiance `.hdr` or OpenEXR `.exr`) cannot be used: not such a
    /// file, truncated, malformed, or larger than allowed.
    #[error("environment image `{file}`: {message}")]
    Environment {
        /// The file, as the scene names it.
        file: String,
        /// What is wrong.
        message: String,
    },
}

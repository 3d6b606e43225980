//! The bounds every reader keeps to, so that the memory and time an input costs follow from its
//! honest size and not from counts it claims. One [`Limits`] value is shared by every front end
//! (CLI, server, wasm); `docs/limits.md` lists each bound, its default and how to change it.

/// Bounds on what one input may make Sahne allocate or compute. Each reader checks them
/// *before* it allocates for a count taken from a file, and answers with an error that names the
/// file and the limit when one is passed.
///
/// The defaults fit a desktop machine and the scenes and models Sahne is meant for (a glTF
/// model of a few million triangles, 8K textures); a server for strangers' files may lower them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// The largest image a texture (PNG or JPEG, on its own or inside a glTF file) may decode
    /// to, in pixels (width x height), checked from the file's header before decoding. A texture
    /// costs about 16 bytes per pixel while it is decoded and 12 once it is.
    pub max_image_pixels: u64,
    /// The most node instances a glTF scene may expand to: a node used by several parents is
    /// counted once per path from a root, as the importer copies it once per path.
    pub max_gltf_instances: u64,
    /// The most triangles one glTF import or one OBJ file may make, counted over every instance
    /// before any is built.
    pub max_triangles: u64,
    /// The most accessor elements one glTF import may read, summed over every accessor that a
    /// primitive instance reads (positions, normals, texture coordinates, colours, indices).
    /// An element is one vertex attribute or one index: at most 16 bytes.
    pub max_accessor_elements: u64,
    /// The most accessor elements one glTF import may read from accessors without a buffer view
    /// (sparse only: zeros, a few of them replaced), summed as `max_accessor_elements` is. No
    /// bytes of the file back them, so this is much lower: a file of a few hundred bytes may
    /// claim billions.
    pub max_unbacked_elements: u64,
    /// The largest file a reader loads from disk, in bytes (a scene, a mesh, a texture, a glTF
    /// file or its buffers).
    pub max_file_bytes: u64,
    /// The most problems a scene check collects in full (with a message and a position) before
    /// it only counts the rest; at most `sahne_scene::MAX_PROBLEMS` of them are shown.
    pub max_problems: usize,
}

impl Limits {
    /// The defaults: 2^26 pixels (an 8192 x 8192 texture), 2^20 glTF instances, 2^25 triangles,
    /// 2^27 accessor elements, 2^20 of them without a buffer view, 1 GiB files and 1000 collected
    /// problems.
    pub const DEFAULT: Limits = Limits {
        max_image_pixels: 1 << 26,
        max_gltf_instances: 1 << 20,
        max_triangles: 1 << 25,
        max_accessor_elements: 1 << 27,
        max_unbacked_elements: 1 << 20,
        max_file_bytes: 1 << 30,
        max_problems: 1000,
    };
}

impl Default for Limits {
    fn default() -> Self {
        Limits::DEFAULT
    }
}

/// The message for a count over a limit: what was counted, the count, and the field of
/// [`Limits`] that bounds it.
pub(crate) fn over(what: &str, found: u64, limit: u64, field: &str) -> String {
    format!("{what} is {found}, over the limit of {limit} (`Limits::{field}`; see docs/limits.md)")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_is_the_documented_constant() {
        assert_eq!(Limits::default(), Limits::DEFAULT);
        assert_eq!(Limits::DEFAULT.max_image_pixels, 8192 * 8192);
    }

    #[test]
    fn the_message_names_the_count_the_limit_and_the_field() {
        let m = over("the image's size in pixels", 10, 4, "max_image_pixels");
        assert!(m.contains("10") && m.contains("limit of 4") && m.contains("max_image_pixels"));
    }
}

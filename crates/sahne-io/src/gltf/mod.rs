//! glTF 2.0 import: `.gltf` (with `.bin` and image files through the [`AssetResolver`], or
//! base64 `data:` URIs) and `.glb`, into a [`Model`]: triangles in scene space, the file's
//! materials, decoded textures, punctual lights, cameras and material variants.
//!
//! Nothing in a file makes the importer panic: the document is validated, every accessor's type
//! and byte range is checked before it is read, and every index is checked against its vertex
//! count. Errors name the file and the part of it (`meshes[0].primitives[1].indices: ...`).

mod anim;
mod data;
mod expand;
mod extensions;
mod materials;
mod model;
mod nodes;
mod pbr;
mod rig;
mod rig_read;
mod tangents;

pub use anim::{slerp, AnimTarget, Animation, Channel, Interpolation};
pub use materials::texture_transform_map;
pub use model::{
    AlphaMode, LightKind, Model, ModelCamera, ModelLight, Part, PartOrigin, PbrMaterial,
    Projection, TextureRef,
};
pub use pbr::pbr_material;
pub use rig::Rig;

use std::collections::HashMap;

use crate::{AssetResolver, DecodedTexture, IoError, Limits};

/// The glTF extensions Sahne reads. A file that requires any other is refused; one that only
/// uses another gets a warning.
pub const SUPPORTED_EXTENSIONS: &[&str] = &[
    "KHR_lights_punctual",
    "KHR_materials_anisotropy",
    "KHR_materials_clearcoat",
    "KHR_materials_emissive_strength",
    "KHR_materials_ior",
    "KHR_materials_iridescence",
    "KHR_materials_sheen",
    "KHR_materials_specular",
    "KHR_materials_transmission",
    "KHR_materials_unlit",
    "KHR_materials_variants",
    "KHR_materials_volume",
    "KHR_texture_transform",
];

/// True when `path` names a glTF file (`.gltf` or `.glb`, any case).
pub fn is_gltf_path(path: &str) -> bool {
    let lower = path.to_ascii_lowercase();
    lower.ends_with(".gltf") || lower.ends_with(".glb")
}

/// Reads the glTF file `bytes`, which the resolver knows as `file` (its `.bin` and image files
/// are looked up beside it through `assets`), within [`Limits::DEFAULT`].
pub fn import_gltf(bytes: &[u8], file: &str, assets: &dyn AssetResolver) -> Result<Model, IoError> {
    import_gltf_with(bytes, file, assets, HashMap::new(), OtherImages::Decode)
}

/// As [`import_gltf`], within `limits`: the node instances, triangles and accessor elements the
/// scene expands to are counted before anything is read, and each image's size is checked
/// before it is decoded.
pub fn import_gltf_limited(
    bytes: &[u8],
    file: &str,
    assets: &dyn AssetResolver,
    limits: &Limits,
) -> Result<Model, IoError> {
    import_gltf_with_limits(bytes, file, assets, HashMap::new(), OtherImages::Decode, limits)
}

/// What an import does with the images its materials use that it is not given decoded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OtherImages {
    /// Decodes them.
    Decode,
    /// Leaves them out: their materials keep their factors alone (a quick first look).
    Skip,
}

/// As [`import_gltf`], with some images decoded already, by glTF image index (a browser decodes
/// JPEG and PNG faster than wasm can); `other` says what becomes of the rest.
pub fn import_gltf_with(
    bytes: &[u8],
    file: &str,
    assets: &dyn AssetResolver,
    decoded: HashMap<usize, DecodedTexture>,
    other: OtherImages,
) -> Result<Model, IoError> {
    import_gltf_with_limits(bytes, file, assets, decoded, other, &Limits::DEFAULT)
}

/// As [`import_gltf_with`], within `limits` (see [`import_gltf_limited`]).
pub fn import_gltf_with_limits(
    bytes: &[u8],
    file: &str,
    assets: &dyn AssetResolver,
    decoded: HashMap<usize, DecodedTexture>,
    other: OtherImages,
    limits: &Limits,
) -> Result<Model, IoError> {
    let src = data::Source { file, assets, limits };
    check_glb_header(bytes, &src)?;
    let gltf = gltf::Gltf::from_slice_without_validation(bytes)
        .map_err(|e| src.error(format!("not a valid glTF file: {e}")))?;
    let doc = &gltf.document;
    let mut model = Model::default();
    check_extensions(doc, &src, &mut model.warnings)?;
    validate(doc, &src)?;
    let roots = nodes::roots(doc);
    expand::check(doc, &roots, &src)?;
    let buffers = data::load_buffers(doc, gltf.blob.as_deref(), &src)?;
    model.materials = doc
        .materials()
        .enumerate()
        .map(|(i, m)| materials::read_material(doc, &m, i, &mut model.warnings))
        .collect();
    model.images = materials::decode_images(doc, &model.materials, &buffers, &src, decoded, other)?;
    model.variants =
        doc.variants().map_or(Vec::new(), |v| v.map(|v| v.name().to_string()).collect());
    if doc.animations().len() == 0 {
        nodes::walk(roots, &buffers, &src, &mut model, None)?;
    } else {
        // only a file with animations keeps its rest data (a second copy of its vertices)
        let mut budget = rig_read::Budget { unbacked: limits.max_unbacked_elements };
        let mut walk = nodes::RigWalk::new(&mut budget);
        nodes::walk(roots, &buffers, &src, &mut model, Some(&mut walk))?;
        let (instances, parts) = (walk.instances, walk.parts);
        let w = &mut model.warnings;
        let skins = rig_read::read_skins(doc, &buffers, &src, &mut budget, w);
        model.animations = rig_read::read_animations(doc, &buffers, &src, &mut budget, w);
        let nodes = rig_read::read_nodes(doc);
        model.rig = Some(std::sync::Arc::new(rig::Rig { nodes, instances, parts, skins }));
    }
    if model.parts.iter().all(|p| p.mesh.indices.is_empty()) {
        model.warnings.push("the scene holds no triangles".into());
    }
    Ok(model)
}

/// The GLB header's length checked before the crate reads it: the crate subtracts the header's
/// 12 bytes from it unchecked (an overflow for a shorter length).
fn check_glb_header(bytes: &[u8], src: &data::Source) -> Result<(), IoError> {
    if !bytes.starts_with(b"glTF") {
        return Ok(());
    }
    let Some(length) = bytes.get(8..12) else {
        return Err(src.error("a GLB file shorter than its 12-byte header (a truncated .glb?)"));
    };
    let length = u32::from_le_bytes([length[0], length[1], length[2], length[3]]);
    if length < 12 {
        return Err(src.error(format!(
            "the GLB header gives a length of {length} bytes, less than the header itself (a damaged .glb?)"
        )));
    }
    Ok(())
}

fn check_extensions(
    doc: &gltf::Document,
    src: &data::Source,
    warnings: &mut Vec<String>,
) -> Result<(), IoError> {
    let unsupported: Vec<&str> =
        doc.extensions_required().filter(|e| !SUPPORTED_EXTENSIONS.contains(e)).collect();
    if !unsupported.is_empty() {
        let names: Vec<String> = unsupported.iter().map(|e| format!("`{e}`")).collect();
        return Err(src.error(format!(
            "requires the glTF extension{} {}, which Sahne does not support (it supports {})",
            if names.len() > 1 { "s" } else { "" },
            names.join(", "),
            SUPPORTED_EXTENSIONS.join(", ")
        )));
    }
    for e in doc.extensions_used() {
        if !SUPPORTED_EXTENSIONS.contains(&e) {
            warnings.push(format!("uses the glTF extension `{e}`, which Sahne ignores"));
        }
    }
    Ok(())
}

/// The glTF crate's validation (references in range, required properties), less its own view
/// of which extensions may be required: [`check_extensions`] has decided that.
fn validate(doc: &gltf::Document, src: &data::Source) -> Result<(), IoError> {
    use gltf::json::validation::Validate;
    let root = doc.as_json();
    let mut problems = Vec::new();
    // the crate's own check of POSITION indexes the accessors without looking first
    for (i, mesh) in root.meshes.iter().enumerate() {
        for (j, p) in mesh.primitives.iter().enumerate() {
            let pos = gltf::json::validation::Checked::Valid(gltf::Semantic::Positions);
            if let Some(a) = p.attributes.get(&pos) {
                if a.value() >= root.accessors.len() {
                    problems.push(format!(
                        "meshes[{i}].primitives[{j}].attributes[\"POSITION\"]: accessor {} does not exist (the file has {})",
                        a.value(),
                        root.accessors.len()
                    ));
                }
            }
        }
    }
    // the crate's `Image::source` unwraps the `mimeType` of an image in a buffer view, and the
    // `uri` of any other; its validation requires neither
    for (i, image) in root.images.iter().enumerate() {
        match (&image.buffer_view, &image.uri, &image.mime_type) {
            (Some(_), _, None) => problems.push(format!(
                "images[{i}]: an image in a bufferView must give its mimeType (image/png or image/jpeg)"
            )),
            (None, None, _) => {
                problems.push(format!("images[{i}]: has neither a uri nor a bufferView"))
            }
            _ => {}
        }
    }
    if !problems.is_empty() {
        return Err(src.error(format!("invalid glTF: {}", problems.join("; "))));
    }
    root.validate(root, gltf::json::Path::new, &mut |path, error| {
        let path = path().to_string();
        if !path.starts_with("extensionsRequired") {
            problems.push(format!("{path}: {error}"));
        }
    });
    if problems.is_empty() {
        return Ok(());
    }
    let more = problems.len().saturating_sub(10);
    problems.truncate(10);
    let mut msg = format!("invalid glTF: {}", problems.join("; "));
    if more > 0 {
        msg.push_str(&format!("; and {more} more"));
    }
    Err(src.error(msg))
}

//! The bytes behind a glTF document: buffers and images from the GLB chunk, from base64 `data:`
//! URIs or from files beside the glTF file, and the byte-range checks that keep the accessor
//! reader inside them.

use gltf::accessor::{DataType, Dimensions};
use gltf::Accessor;

use crate::{AssetResolver, IoError, Limits};

/// Where a glTF file is, how to reach its neighbours, and the limits its import keeps to.
pub(crate) struct Source<'a> {
    /// The file's path as the resolver knows it (for messages and relative URIs).
    pub file: &'a str,
    /// Hands over files beside it.
    pub assets: &'a dyn AssetResolver,
    /// The bounds on what the file may make the importer allocate.
    pub limits: &'a Limits,
}

impl Source<'_> {
    /// An error about this file.
    pub fn error(&self, message: impl Into<String>) -> IoError {
        IoError::Gltf { file: self.file.to_string(), message: message.into() }
    }

    /// The bytes a URI names: a `data:` URI decoded, or a file relative to the glTF file.
    pub fn load_uri(&self, uri: &str, what: &str) -> Result<Vec<u8>, IoError> {
        if let Some(rest) = uri.strip_prefix("data:") {
            let (header, payload) = rest
                .split_once(',')
                .ok_or_else(|| self.error(format!("{what}: a data URI without a comma")))?;
            return if header.ends_with(";base64") {
                base64_decode(payload)
                    .ok_or_else(|| self.error(format!("{what}: the data URI is not valid base64")))
            } else {
                Ok(percent_decode(payload).into_bytes())
            };
        }
        if uri.contains("://") {
            return Err(self.error(format!(
                "{what}: `{uri}` is not a relative file name; Sahne reads no URLs"
            )));
        }
        let rel = percent_decode(uri);
        let path = join(self.file, &rel);
        self.assets.load(&path).map_err(|e| self.error(format!("{what} (`{uri}`): {e}")))
    }
}

/// `rel` relative to the folder of `file`, `/`-separated, with `.` and `..` resolved where they
/// stay inside (a `..` past the top is left for the resolver to refuse).
pub(crate) fn join(file: &str, rel: &str) -> String {
    let mut parts: Vec<&str> = file.split('/').collect();
    parts.pop();
    for seg in rel.split('/') {
        match seg {
            "" | "." => {}
            ".." if parts.last().is_some_and(|p| *p != ".." && !p.is_empty()) => {
                parts.pop();
            }
            s => parts.push(s),
        }
    }
    parts.retain(|p| !p.is_empty());
    parts.join("/")
}

/// `%20` and friends decoded (URIs in glTF files are percent-encoded); malformed escapes are kept
/// as they are.
pub(crate) fn percent_decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() {
            let hex = std::str::from_utf8(&b[i + 1..i + 3]).ok();
            if let Some(v) = hex.and_then(|h| u8::from_str_radix(h, 16).ok()) {
                out.push(v);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Standard base64 (RFC 4648, with or without padding); `None` when it is not.
pub(crate) fn base64_decode(s: &str) -> Option<Vec<u8>> {
    fn value(c: u8) -> Option<u32> {
        Some(match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' | b'-' => 62,
            b'/' | b'_' => 63,
            _ => return None,
        } as u32)
    }
    let clean: Vec<u8> = s.bytes().filter(|c| !c.is_ascii_whitespace()).collect();
    let body = clean.strip_suffix(b"==").or_else(|| clean.strip_suffix(b"=")).unwrap_or(&clean);
    let mut out = Vec::with_capacity(body.len() * 3 / 4);
    for chunk in body.chunks(4) {
        if chunk.len() == 1 {
            return None;
        }
        let mut acc = 0u32;
        for (k, &c) in chunk.iter().enumerate() {
            acc |= value(c)? << (18 - 6 * k);
        }
        let bytes = [(acc >> 16) as u8, (acc >> 8) as u8, acc as u8];
        out.extend_from_slice(&bytes[..chunk.len() - 1]);
    }
    Some(out)
}

/// Loads every buffer of the document: the GLB chunk, a data URI or a file.
pub(crate) fn load_buffers(
    doc: &gltf::Document,
    blob: Option<&[u8]>,
    src: &Source,
) -> Result<Vec<Vec<u8>>, IoError> {
    let mut out = Vec::new();
    for b in doc.buffers() {
        let what = format!("buffers[{}]", b.index());
        let data = match b.source() {
            gltf::buffer::Source::Bin => blob.map(<[u8]>::to_vec).ok_or_else(|| {
                src.error(format!(
                    "{what} is the GLB binary chunk, but the file has none (a truncated .glb?)"
                ))
            })?,
            gltf::buffer::Source::Uri(uri) => src.load_uri(uri, &what)?,
        };
        if data.len() < b.length() {
            return Err(src.error(format!(
                "{what} holds {} bytes, fewer than its byteLength {} (a truncated file?)",
                data.len(),
                b.length()
            )));
        }
        out.push(data);
    }
    Ok(out)
}

/// Checks that a buffer view lies inside its buffer.
fn check_view(view: &gltf::buffer::View, buffers: &[Vec<u8>], src: &Source) -> Result<(), IoError> {
    let len = buffers.get(view.buffer().index()).map_or(0, Vec::len);
    let end = view.offset().checked_add(view.length());
    if end.is_none_or(|e| e > len) {
        return Err(src.error(format!(
            "bufferViews[{}] (bytes {}..{}) runs past the end of buffers[{}] ({len} bytes)",
            view.index(),
            view.offset(),
            view.offset().saturating_add(view.length()),
            view.buffer().index()
        )));
    }
    Ok(())
}

/// Checks that `count` elements of `size` bytes, `stride` apart from `offset`, fit in `view`.
fn check_range(
    what: &str,
    view: &gltf::buffer::View,
    offset: usize,
    count: usize,
    size: usize,
    buffers: &[Vec<u8>],
    src: &Source,
) -> Result<(), IoError> {
    check_view(view, buffers, src)?;
    let stride = view.stride().unwrap_or(size);
    if stride < size {
        return Err(src.error(format!(
            "{what}: bufferViews[{}] has byteStride {stride}, less than the element size {size}",
            view.index()
        )));
    }
    let end = count
        .checked_sub(1)
        .and_then(|n| n.checked_mul(stride))
        .and_then(|n| n.checked_add(offset))
        .and_then(|n| n.checked_add(size));
    if end.is_none_or(|e| e > view.length()) {
        return Err(src.error(format!(
            "{what}: {count} elements from byte {offset} do not fit in bufferViews[{}] ({} bytes)",
            view.index(),
            view.length()
        )));
    }
    Ok(())
}

/// Checks an accessor before the reader touches it: a type the attribute allows (`types`, as
/// pairs of component type and dimensions), at least one element, and every byte in range.
pub(crate) fn check_accessor(
    what: &str,
    a: &Accessor,
    types: &[(DataType, Dimensions)],
    buffers: &[Vec<u8>],
    src: &Source,
) -> Result<(), IoError> {
    let what = format!("{what} (accessors[{}])", a.index());
    if !types.contains(&(a.data_type(), a.dimensions())) {
        return Err(src.error(format!(
            "{what} is {:?} {:?}, which this attribute does not allow",
            a.dimensions(),
            a.data_type()
        )));
    }
    if a.count() == 0 {
        return Err(src.error(format!("{what} has no elements")));
    }
    if let Some(view) = a.view() {
        check_range(&what, &view, a.offset(), a.count(), a.size(), buffers, src)?;
    } else if a.sparse().is_none() {
        return Err(src.error(format!("{what} has neither a bufferView nor sparse values")));
    }
    if let Some(sparse) = a.sparse() {
        let n = sparse.count();
        if n == 0 {
            return Err(src.error(format!("{what}: its sparse part has no elements")));
        }
        let idx = sparse.indices();
        let isize = idx.index_type().size();
        check_range(&what, &idx.view(), idx.offset(), n, isize, buffers, src)?;
        let vals = sparse.values();
        check_range(&what, &vals.view(), vals.offset(), n, a.size(), buffers, src)?;
    }
    Ok(())
}

/// The bytes of a buffer view (its range checked).
pub(crate) fn view_bytes<'b>(
    view: &gltf::buffer::View,
    buffers: &'b [Vec<u8>],
    src: &Source,
) -> Result<&'b [u8], IoError> {
    check_view(view, buffers, src)?;
    Ok(&buffers[view.buffer().index()][view.offset()..view.offset() + view.length()])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_decodes_with_and_without_padding() {
        assert_eq!(base64_decode("aGVsbG8=").unwrap(), b"hello");
        assert_eq!(base64_decode("aGVsbG8").unwrap(), b"hello");
        assert_eq!(base64_decode("aGk=").unwrap(), b"hi");
        assert_eq!(base64_decode("").unwrap(), b"");
        assert!(base64_decode("a").is_none());
        assert!(base64_decode("a$==").is_none());
    }

    #[test]
    fn uris_join_the_gltf_files_folder() {
        assert_eq!(join("models/shoe.gltf", "shoe.bin"), "models/shoe.bin");
        assert_eq!(join("models/shoe.gltf", "./tex/a.png"), "models/tex/a.png");
        assert_eq!(join("models/shoe.gltf", "../tex/a.png"), "tex/a.png");
        assert_eq!(join("shoe.gltf", "../a.bin"), "../a.bin");
        assert_eq!(percent_decode("a%20b%2"), "a b%2");
        assert_eq!(percent_decode("%E2%9D%A4.png"), "❤.png");
    }
}

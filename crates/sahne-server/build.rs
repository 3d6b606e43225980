//! Builds the web app (`web/`) and the example scenes (`scenes/`) into the binary: writes
//! `$OUT_DIR/embedded.rs` with one `include_bytes!` per file. A folder that does not exist (or
//! a `web/pkg` that `web/build.sh` has not made yet) simply contributes no files, so the server
//! always compiles and serves what there is.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Files of these kinds are served; anything else in `web/` (sources of tests, build scripts,
/// lock files) stays out of the binary.
const WEB_EXTENSIONS: &[&str] = &[
    "html",
    "htm",
    "js",
    "mjs",
    "css",
    "wasm",
    "json",
    "svg",
    "png",
    "jpg",
    "jpeg",
    "gif",
    "ico",
    "webp",
    "txt",
    "webmanifest",
    "woff",
    "woff2",
    "map",
    "toml",
    "obj",
    // glTF models of the product viewer's demo (web/viewer/models), with their licences
    "gltf",
    "glb",
    "bin",
    "md",
];
/// Folders of `web/` that belong to development, not to the page.
const WEB_SKIP_DIRS: &[&str] =
    &["node_modules", "tests", "tools", "test-results", "playwright-report"];
/// Files of `web/` that belong to development, not to the page.
const WEB_SKIP_FILES: &[&str] = &["package.json", "package-lock.json", "tsconfig.json"];
/// What an example scene folder may hold: scenes and the assets they refer to.
const SCENE_EXTENSIONS: &[&str] = &["toml", "json", "obj", "png", "jpg", "jpeg"];

fn main() {
    let manifest = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let root = manifest.join("../..");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("set by cargo"));
    let mut code = String::new();
    for (name, dir, exts, skip_dirs, skip_files) in [
        ("WEB_FILES", root.join("web"), WEB_EXTENSIONS, WEB_SKIP_DIRS, WEB_SKIP_FILES),
        ("SCENE_FILES", root.join("scenes"), SCENE_EXTENSIONS, &[][..], &[][..]),
    ] {
        // a folder given to rerun-if-changed is scanned whole by cargo
        println!("cargo:rerun-if-changed={}", dir.display());
        let mut files = Vec::new();
        collect(&dir, &dir, exts, skip_dirs, skip_files, &mut files);
        files.sort();
        writeln!(code, "pub(crate) static {name}: &[EmbeddedFile] = &[").unwrap();
        for (rel, abs) in files {
            let bytes = std::fs::read(&abs).expect("a file just listed can be read");
            writeln!(
                code,
                "    EmbeddedFile {{ path: {rel:?}, bytes: include_bytes!({abs:?}), \
                 etag: \"\\\"{:016x}\\\"\" }},",
                fnv1a(&bytes),
                abs = abs.display().to_string(),
            )
            .unwrap();
        }
        writeln!(code, "];").unwrap();
    }
    std::fs::write(out.join("embedded.rs"), code).expect("OUT_DIR is writable");
}

/// Every servable file under `dir`, as (`/`-separated path relative to `base`, absolute path).
fn collect(
    base: &Path,
    dir: &Path,
    exts: &[&str],
    skip_dirs: &[&str],
    skip_files: &[&str],
    out: &mut Vec<(String, PathBuf)>,
) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name().to_string_lossy().into_owned();
        // dot-files, and the half-built folders of a web build in progress (`pkg.tmp`)
        if name.starts_with('.') || name.ends_with(".tmp") {
            continue;
        }
        // follows links, so a linked `pkg/` is served like a copied one
        let Ok(meta) = std::fs::metadata(&path) else { continue };
        if meta.is_dir() {
            if !skip_dirs.contains(&name.as_str()) {
                collect(base, &path, exts, skip_dirs, skip_files, out);
            }
            continue;
        }
        let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
        let servable = ext.is_some_and(|e| exts.contains(&e.as_str()));
        if !servable || skip_files.contains(&name.as_str()) {
            continue;
        }
        let Ok(rel) = path.strip_prefix(base) else { continue };
        let rel: Vec<String> =
            rel.components().map(|c| c.as_os_str().to_string_lossy().into()).collect();
        let abs = std::fs::canonicalize(&path).unwrap_or(path);
        out.push((rel.join("/"), abs));
    }
}

/// FNV-1a, 64 bits: a content hash for ETags (not for security).
fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

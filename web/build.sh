#!/usr/bin/env bash
# Builds the browser viewer/editor into web/: the wasm module (web/pkg), the product viewer's
# demo models (web/viewer/models, made by web/tools/make-models.mjs) and a copy of the example
# scenes (web/scenes, with index.json) so that web/ also works from any static file server.
# Installs only what is missing: the wasm32 target, wasm-bindgen-cli 0.2.130 (pinned: it must
# match the wasm-bindgen crate), and the npm dev tools (binaryen's wasm-opt).
#   web/build.sh            release build, wasm-opt -O3
#   web/build.sh --dev      no wasm-opt (faster while iterating)
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$ROOT/target/web}
WASM_BINDGEN_VERSION=0.2.130
OPT=1
[ "${1:-}" = "--dev" ] && OPT=0

step() { printf '\n== %s  [%s]\n' "$*" "$(date -u +%H:%M:%S)" >&2; }

if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
  step "rustup target add wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi
if ! wasm-bindgen --version 2>/dev/null | grep -q " ${WASM_BINDGEN_VERSION}\$"; then
  step "cargo install wasm-bindgen-cli ${WASM_BINDGEN_VERSION} (about 3 minutes, once)"
  # no --locked: the CLI's lock file names crates the registry mirror may not carry yet
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION"
fi
if [ "$OPT" = 1 ] && [ ! -x node_modules/.bin/wasm-opt ]; then
  step "npm ci (playwright-core, binaryen)"
  if [ -f package-lock.json ]; then npm ci --no-audit --no-fund; else npm install --no-audit --no-fund; fi
fi

step "cargo build -p sahne-wasm (wasm32 with 128-bit SIMD, release)"
# simd128 (in every current browser) makes glam's Vec4 lanes real vector instructions: the
# BVH tests four boxes at once, as natively
CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="-C target-feature=+simd128" \
  cargo build --release --target wasm32-unknown-unknown -p sahne-wasm
WASM="$CARGO_TARGET_DIR/wasm32-unknown-unknown/release/sahne_wasm.wasm"

step "wasm-bindgen --target web"
rm -rf web/pkg.tmp
wasm-bindgen --target web --no-typescript --out-dir web/pkg.tmp "$WASM"
if [ "$OPT" = 1 ]; then
  step "wasm-opt -O3 (npm binaryen; never Debian's, which breaks wasm-bindgen output)"
  # -ocimfs: a function with one caller is inlined into it only up to 4000 bytes (binaryen's
  # default has no limit): unlimited, the scene reader became one function of 200 KB, which
  # the browser optimizes as a whole (0.6 s of a core) once a few scenes have been loaded
  npx --no-install wasm-opt -O3 --one-caller-inline-max-function-size 4000 --enable-bulk-memory --enable-nontrapping-float-to-int \
    --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue --enable-simd \
    web/pkg.tmp/sahne_wasm_bg.wasm -o web/pkg.tmp/sahne_wasm_bg.opt.wasm
  mv web/pkg.tmp/sahne_wasm_bg.opt.wasm web/pkg.tmp/sahne_wasm_bg.wasm
fi
rm -rf web/pkg
mv web/pkg.tmp web/pkg

step "web/tools/make-models.mjs (the viewer's demo models, into web/viewer/models)"
node web/tools/make-models.mjs web/viewer/models

step "copy scenes/ to web/scenes/ with index.json"
rm -rf web/scenes
mkdir -p web/scenes
if [ -d scenes ]; then cp -R scenes/. web/scenes/; fi
node web/tools/scene-index.mjs web/scenes

ls -l web/pkg >&2

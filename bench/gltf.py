#!/usr/bin/env python3
"""Import against render for glTF product models, and the viewer's first preview.

For the largest sample models of shared/gltf/ (the largest files, and the model with the most
triangles), runs `sahne render MODEL --width 1280 --height 720 --samples 4` as fresh processes
and reads the CLI's summary line: the import (reading and decoding the model, the studio, the
BVH: the line's parse + build) against the render (4 samples per pixel, so a quarter of it is one
sample per pixel). Importing must take less than rendering one sample per pixel. Then, when web/
is built and Chromium is there, `node web/tools/viewer-timing.mjs` gives <sahne-viewer>'s first
coarse preview after the model's bytes have arrived.

    python3 bench/gltf.py [--runs 3] [--models Name,Name] [--no-viewer]

Prints a Markdown table (medians of --runs) ready for docs/benchmarks.md.
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.environ.get("SAHNE_SHARED", os.path.join(os.path.dirname(REPO), "shared"))
SAHNE = os.path.join(REPO, "target", "release", "sahne")
SUMMARY = re.compile(
    r"rendered (\d+)x(\d+), (\d+) spp in ([\d.]+) s \(parse ([\d.]+) s, build ([\d.]+) s, "
    r"total ([\d.]+) s\), ([\d.]+) Mrays traced")
MODEL_FILES = (".gltf", ".glb", ".bin", ".png", ".jpg", ".jpeg")


def models(root):
    """(name, path of its .gltf/.glb, bytes of its model files) for every sample model."""
    out = []
    for name in sorted(os.listdir(root)):
        folder = os.path.join(root, name)
        if not os.path.isdir(folder) or name == "LICENSES":
            continue
        main, size = None, 0
        for dirpath, _, files in os.walk(folder):
            for f in files:
                if f.lower().endswith(MODEL_FILES):
                    size += os.path.getsize(os.path.join(dirpath, f))
                if f.lower().endswith((".gltf", ".glb")) and main is None:
                    main = os.path.join(dirpath, f)
        if main:
            out.append((name, main, size))
    return out


def triangles(path):
    r = subprocess.run([SAHNE, "check", path], capture_output=True, text=True)
    m = re.search(r"triangles:\s+(\d+)", r.stdout)
    return int(m.group(1)) if m else 0


def render(path, out):
    r = subprocess.run([SAHNE, "render", path, "--width", "1280", "--height", "720",
                        "--samples", "4", "-o", out], capture_output=True, text=True)
    m = SUMMARY.search(r.stderr)
    if r.returncode != 0 or not m:
        sys.exit("gltf.py: %s failed:\n%s" % (path, r.stderr[-2000:]))
    return {"import_s": float(m.group(5)) + float(m.group(6)), "render_s": float(m.group(4)),
            "mrays": float(m.group(8))}


def viewer_timing(runs):
    script = os.path.join(REPO, "web", "tools", "viewer-timing.mjs")
    if not os.path.isfile(os.path.join(REPO, "web", "pkg", "sahne_wasm_bg.wasm")):
        return None, "web/ is not built (web/build.sh)"
    r = subprocess.run(["node", script, "--runs", str(runs)], capture_output=True, text=True,
                       cwd=REPO, timeout=600)
    for line in reversed(r.stdout.splitlines()):
        if line.startswith("{"):
            return json.loads(line), None
    return None, (r.stderr or r.stdout)[-500:]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--models", help="model folder names, comma separated (default: the two "
                    "largest files and the model with the most triangles)")
    ap.add_argument("--no-viewer", action="store_true")
    a = ap.parse_args()
    if not os.access(SAHNE, os.X_OK):
        subprocess.run(["cargo", "build", "--release", "-q", "-p", "sahne-cli"], cwd=REPO, check=True)
    root = os.path.join(SHARED, "gltf")
    found = models(root)
    if not found:
        sys.exit("gltf.py: no models under %s" % root)
    if a.models:
        wanted = a.models.split(",")
        chosen = [m for m in found if m[0] in wanted]
    else:
        by_size = sorted(found, key=lambda m: -m[2])[:2]
        most = max(found, key=lambda m: triangles(m[1]))
        chosen = by_size + ([most] if most not in by_size else [])
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, path, size in chosen:
            runs = [render(path, os.path.join(tmp, name + ".png")) for _ in range(a.runs)]
            med = {k: statistics.median(r[k] for r in runs) for k in runs[0]}
            per_spp = med["render_s"] / 4
            rows.append((name, size / 2**20, triangles(path), med["import_s"], med["render_s"],
                         per_spp, med["import_s"] / per_spp))
            print("%s: import %.2f s, render %.2f s (4 spp)" % (name, med["import_s"], med["render_s"]),
                  file=sys.stderr)
    print("| model | files MiB | triangles | import s | render s (4 spp) | render s per spp | import / 1 spp |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        print("| %s | %.1f | %d | %.2f | %.2f | %.2f | %.2f |" % r)
    if not a.no_viewer:
        t, err = viewer_timing(max(a.runs, 3))
        if t:
            print("\n<sahne-viewer> (%s, %dx%d, headless Chromium, %d runs): first coarse preview "
                  "%d ms after the model's files arrived (runs %s); fetch %d ms, import in a "
                  "worker %d ms, whole picture %d ms." % (
                      os.path.basename(t["src"]), t["width"], t["height"], t["runs"],
                      t["first_preview_ms"], t["first_preview_all_ms"], t["fetch_ms"],
                      t["import_ms"], t["render_ms"]))
        else:
            print("\n<sahne-viewer>: not measured (%s)" % err)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""S4 (the Cornell box) rendered by Mitsuba 3, and the image statistics of the S4 benchmark.

Mitsuba 3 is optional (PyPI `mitsuba`, with numpy; its `llvm_ad_rgb` variant needs an LLVM that
Dr.Jit accepts, Debian's `libllvm19`). The scene comes from bench/scenes.py (the same description
as Sahne's S4), so nothing outside the checkout is needed.

As a worker of bench/peers.py (one process per timed run):

    python3 bench/mitsuba_s4.py --variant llvm_ad_rgb --spp 64 --threads 2 --out bench/work/out/x.exr

prints `PEERBENCH {json}` with the in-process timings: `load_s` (scene load), `render1_s` (the
first render; for llvm it includes tracing the Python code and compiling the kernel, or loading
it from Dr.Jit's cache) and, for the llvm variants, `render2_s`, a second render in the same
process with the kernel compiled; `render_s` is the last of them. The written image is the last
render, linear (OpenEXR).

As a tool: `python3 bench/mitsuba_s4.py --relmse IMAGE.exr REFERENCE.exr` prints relMSE.
"""
import argparse
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import scenes as S  # noqa: E402

SCN = os.path.join(HERE, "work", "scenes")


def set_variant(variant):
    import mitsuba as mi
    mi.set_variant(variant)
    return mi


def load_s4(mi, width=None, height=None, spp=None, scene=None):
    """The S4 scene as a Mitsuba scene; its .obj parts are written to bench/work/scenes/S4_parts
    when missing. `scene` may be a modified copy of scenes.scene_s4()."""
    s = scene or S.scene_s4()
    d = os.path.join(SCN, "S4_parts")
    os.makedirs(d, exist_ok=True)
    for name, _, v, t in S.s4_parts(s):
        p = os.path.join(d, name + ".obj")
        if not os.path.exists(p):
            S.write_s4_obj(p, name, v, t)
    xml = S.mitsuba_s4_xml(s, d, spp=spp, width=width, height=height)
    return mi.load_string(xml)


def render_mean(mi, scene, spp, seeds):
    """The mean of renders with the given seeds, each of `spp` samples per pixel (numpy H x W x 3)."""
    import drjit as dr
    acc = None
    for seed in seeds:
        img = mi.render(scene, spp=spp, seed=seed)
        dr.eval(img)
        a = img.numpy().astype("float64")[:, :, :3]
        acc = a if acc is None else acc + a
    return acc / len(seeds)


def read_exr(path):
    """A linear image file (OpenEXR) as a numpy H x W x 3 float64 array, read by Mitsuba."""
    import numpy as np
    mi = sys.modules.get("mitsuba")
    if mi is None or not hasattr(mi, "Bitmap"):
        mi = set_variant("scalar_rgb")
    b = mi.Bitmap(path).convert(mi.Bitmap.PixelFormat.RGB, mi.Struct.Type.Float32, srgb_gamma=False)
    return np.array(b, dtype=np.float64)[:, :, :3]


def write_exr(mi, path, arr):
    mi.Bitmap(arr.astype("float32")).write(path)


def relmse(x, r):
    """Relative mean squared error, mean over pixels and channels of (x - r)^2 / (r^2 + 0.01)
    (the 0.01 keeps black pixels from dominating; as in the denoising literature, e.g. Rousselle,
    Knaus and Zwicker, "Adaptive rendering with non-local means filtering", 2012)."""
    import numpy as np
    if x.shape != r.shape:
        raise ValueError("image %s and reference %s differ in size" % (x.shape, r.shape))
    return float(np.mean((x - r) ** 2 / (r * r + 0.01)))


def worker(a):
    import drjit as dr
    mi = set_variant(a.variant)
    if a.threads > 0:
        dr.set_thread_count(a.threads)
    t0 = time.perf_counter()
    scene = load_s4(mi, a.width, a.height, a.spp)
    out = {"load_s": time.perf_counter() - t0, "threads": int(dr.thread_count()),
           "mitsuba": mi.__version__, "variant": a.variant}
    reps = 2 if a.variant.startswith(("llvm", "cuda")) else 1
    img = None
    for k in range(reps):
        t0 = time.perf_counter()
        img = mi.render(scene, spp=a.spp, seed=a.seed + k)
        dr.eval(img)
        arr = img.numpy()
        out["render%d_s" % (k + 1)] = time.perf_counter() - t0
    out["render_s"] = out["render%d_s" % reps]
    out["mean_value"] = float(arr.mean())
    if a.out:
        mi.util.write_bitmap(a.out, img)
    print("PEERBENCH " + json.dumps(out))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--variant", default="scalar_rgb")
    ap.add_argument("--spp", type=int, default=64)
    ap.add_argument("--threads", type=int, default=2, help="Dr.Jit threads (0 = its default, all cores)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--width", type=int)
    ap.add_argument("--height", type=int)
    ap.add_argument("--out", help="write the image (.exr: linear)")
    ap.add_argument("--relmse", nargs=2, metavar=("IMAGE", "REFERENCE"),
                    help="print the relMSE of IMAGE against REFERENCE (both linear .exr) and exit")
    a = ap.parse_args()
    if a.relmse:
        print("%.6g" % relmse(read_exr(a.relmse[0]), read_exr(a.relmse[1])))
        return 0
    worker(a)
    return 0


if __name__ == "__main__":
    sys.exit(main())

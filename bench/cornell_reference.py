#!/usr/bin/env python3
"""Converged Mitsuba 3 references of S4 (the Cornell box), for the benchmark and for the test.

    python3 bench/cornell_reference.py full   [--spp 4096]    # 512x512 -> bench/work/reference/
    python3 bench/cornell_reference.py small  [--spp 65536]   # 64x64 region means ->
                                                              #   crates/sahne-testkit/reference/cornell_64.json
    python3 bench/cornell_reference.py check                  # the test's comparison, run on Mitsuba

Needs Mitsuba 3 and numpy (`python3 -m pip install mitsuba numpy`) and, for the default
`llvm_ad_rgb` variant (much faster than `scalar_rgb`), Debian's `libllvm19`.

`full` renders the benchmark's converged reference: 512x512, the sum of chunks of 256 samples
per pixel with seeds 1000, 1001, ..., written as bench/work/reference/S4_reference_512.exr (linear)
with a .json of how it was made. bench/peers.py --only S4 computes relMSE against it.

`small` renders the test's reference at 64x64 and stores it small: the mean colour of the whole
image and of fixed pixel rectangles, each lying fully inside one surface (a wall, or a visible
face of one of the boxes), with the standard error of each mean (from the spread of the
independent chunks). The rectangles come from the geometry (see `regions()`), not from the image.

`check` runs the Rust test's statistics (crates/sahne-testkit/tests/cornell.rs) on Mitsuba
images of the test's budget: the same comparison must accept an independent Mitsuba render, and
must reject it when the light's radiance, or every reflectance, is 5% lower or higher.
"""
import argparse
import datetime
import json
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import scenes as S  # noqa: E402
import mitsuba_s4 as M  # noqa: E402

REF_DIR = os.path.join(HERE, "work", "reference")
SMALL_JSON = os.path.join(REPO, "crates", "sahne-testkit", "reference", "cornell_64.json")

# The Rust test's statistics (keep in step with crates/sahne-testkit/tests/cornell.rs).
TEST_RUNS, TEST_SPP, K_SIGMA, MODEL_TOL = 8, 16, 4.0, 0.01


# ------------------------------------------------------------ regions ----
def pixel_labels(width, height, sub=5):
    """For each pixel, the surface that all of `sub` x `sub` rays through the pixel (its corners
    and edges included) hit first, as an index into the label list; -1 where they disagree or
    miss. Labels: the walls by name, the light, and each box face as "tallbox/+z" etc."""
    s = S.scene_s4()
    cam = s["camera"]
    eye = np.array(cam["eye"], float)
    fwd = np.array(cam["look_at"], float) - eye
    fwd /= np.linalg.norm(fwd)
    right = np.cross(fwd, np.array(cam["up"], float))
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    hw = math.tan(math.radians(cam["hfov"]) / 2)
    hh = hw * height / width
    tris = S.s4_triangles(s)
    names = []
    tri_label = []
    for name, face, _, _ in tris:
        lab = name + ("/" + face if face else "")
        if lab not in names:
            names.append(lab)
        tri_label.append(names.index(lab))
    A = np.array([t[3][0] for t in tris], float)
    E1 = np.array([t[3][1] for t in tris], float) - A
    E2 = np.array([t[3][2] for t in tris], float) - A
    offs = np.linspace(0.0, 1.0, sub)
    labels = np.full((height, width), -1, int)
    for j in range(height):
        for i in range(width):
            seen = set()
            for oy in offs:
                for ox in offs:
                    x = ((i + ox) / width * 2 - 1) * hw
                    y = (1 - (j + oy) / height * 2) * hh
                    d = fwd + x * right + y * up
                    # Moller-Trumbore against every triangle at once
                    p = np.cross(d, E2)
                    det = np.einsum("ij,ij->i", E1, p)
                    ok = np.abs(det) > 1e-12
                    inv = np.where(ok, 1 / np.where(ok, det, 1), 0)
                    tv = eye - A
                    u = np.einsum("ij,ij->i", tv, p) * inv
                    q = np.cross(tv, E1)
                    v = (q @ d) * inv
                    t = np.einsum("ij,ij->i", E2, q) * inv
                    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 1e-9)
                    if not hit.any():
                        seen.add(-1)
                    else:
                        seen.add(tri_label[int(np.argmin(np.where(hit, t, np.inf)))])
            labels[j, i] = seen.pop() if len(seen) == 1 else -1
    return labels, names


def largest_rectangle(mask):
    """The largest axis-aligned rectangle of True pixels, as (x0, y0, x1, y1), half-open."""
    h, w = mask.shape
    heights = np.zeros(w, int)
    best = (0, None)
    for y in range(h):
        heights = np.where(mask[y], heights + 1, 0)
        stack = []  # (start x, height)
        for x in range(w + 1):
            hx = heights[x] if x < w else 0
            start = x
            while stack and stack[-1][1] >= hx:
                sx, sh = stack.pop()
                if sh * (x - sx) > best[0]:
                    best = (sh * (x - sx), (sx, y - sh + 1, x, y + 1))
                start = sx
            stack.append((start, hx))
    return best[1]


def regions(width, height, min_pixels=12):
    """Pixel rectangles that lie fully inside one surface: the pixels whose rays all hit that
    surface, shrunk by one pixel on every side (so an edge or a corner of a box that pokes between
    the rays cannot reach into them), and of those the largest rectangle; surfaces whose
    rectangle has fewer than `min_pixels` pixels are left out. The light is left out (it is seen
    directly: it tests nothing of the integrator)."""
    labels, names = pixel_labels(width, height)
    out = []
    for k, name in enumerate(names):
        if name == "light":
            continue
        m = labels == k
        er = m.copy()
        er[1:, :] &= m[:-1, :]
        er[:-1, :] &= m[1:, :]
        er[:, 1:] &= m[:, :-1]
        er[:, :-1] &= m[:, 1:]
        er[0, :] = er[-1, :] = False
        er[:, 0] = er[:, -1] = False
        rect = largest_rectangle(er)
        if rect and (rect[2] - rect[0]) * (rect[3] - rect[1]) >= min_pixels:
            out.append({"name": name, "rect": [int(v) for v in rect]})
    return out


def region_means(img, regs):
    """Mean RGB of the whole image and of each rectangle."""
    out = {"all": img.reshape(-1, 3).mean(0)}
    for r in regs:
        x0, y0, x1, y1 = r["rect"]
        out[r["name"]] = img[y0:y1, x0:x1].reshape(-1, 3).mean(0)
    return out


# ----------------------------------------------------------- commands ----
def provenance(mi, variant, argv):
    return {"command": "python3 bench/cornell_reference.py " + " ".join(argv),
            "renderer": "Mitsuba %s %s" % (mi.__version__, variant),
            "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}


def cmd_full(a, argv):
    import drjit as dr
    mi = M.set_variant(a.variant)
    if a.threads:
        dr.set_thread_count(a.threads)
    chunk = min(a.chunk, a.spp)
    n = a.spp // chunk
    scene = M.load_s4(mi, 512, 512, chunk)
    t0 = time.perf_counter()
    img = M.render_mean(mi, scene, chunk, [1000 + k for k in range(n)])
    secs = time.perf_counter() - t0
    os.makedirs(REF_DIR, exist_ok=True)
    path = os.path.join(REF_DIR, "S4_reference_512.exr")
    M.write_exr(mi, path, img)
    meta = provenance(mi, a.variant, argv)
    meta.update({"width": 512, "height": 512, "spp": n * chunk, "chunk_spp": chunk,
                 "seeds": "1000..%d" % (1000 + n - 1), "render_s": round(secs, 1),
                 "mean": [float(x) for x in img.reshape(-1, 3).mean(0)]})
    with open(path[:-4] + ".json", "w") as f:
        json.dump(meta, f, indent=1)
    print("written %s (%d spp in %.0f s)" % (os.path.relpath(path), n * chunk, secs))


def cmd_small(a, argv):
    import drjit as dr
    mi = M.set_variant(a.variant)
    if a.threads:
        dr.set_thread_count(a.threads)
    regs = regions(64, 64)
    chunk = min(a.chunk, a.spp)
    n = a.spp // chunk
    if n < 8:
        sys.exit("cornell_reference.py: small needs at least 8 chunks (for the standard errors)")
    scene = M.load_s4(mi, 64, 64, chunk)
    t0 = time.perf_counter()
    per = []
    for k in range(n):
        per.append(region_means(M.render_mean(mi, scene, chunk, [2000 + k]), regs))
    secs = time.perf_counter() - t0
    keys = ["all"] + [r["name"] for r in regs]
    out = provenance(mi, a.variant, argv)
    out.update({
        "what": "Mean linear RGB of S4 (scenes/cornell.toml) at 64x64 over the whole image and "
                "over pixel rectangles [x0, y0, x1) x [y0, y1) (x = column, y = row from the top) "
                "that lie fully inside one surface; stderr is the standard error of each mean, "
                "from %d independent chunks of %d spp (seeds 2000..%d)." % (n, chunk, 2000 + n - 1),
        "width": 64, "height": 64, "spp": n * chunk, "max_depth_mitsuba": 8, "render_s": round(secs, 1),
        "regions": []})
    for key in keys:
        vals = np.array([p[key] for p in per])
        rect = [0, 0, 64, 64] if key == "all" else next(r["rect"] for r in regs if r["name"] == key)
        out["regions"].append({"name": key, "rect": rect,
                               "mean": [round(float(x), 7) for x in vals.mean(0)],
                               "stderr": [float("%.3g" % x) for x in vals.std(0, ddof=1) / math.sqrt(n)]})
    os.makedirs(os.path.dirname(SMALL_JSON), exist_ok=True)
    with open(SMALL_JSON, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print("written %s (%d spp in %.0f s, %d regions)" % (os.path.relpath(SMALL_JSON, REPO), n * chunk, secs,
                                                        len(keys)))


def region_stats(imgs, rect):
    """The test's estimate: the mean of a rectangle over independent renders, and its standard
    error from each pixel's variance across the renders (pixels are independent, so
    Var(mean) = sum of the pixels' variances / n^2)."""
    x0, y0, x1, y1 = rect
    v = np.array([im[y0:y1, x0:x1].reshape(-1, 3) for im in imgs])  # runs x pixels x 3
    k, n = v.shape[0], v.shape[1]
    var = v.var(0, ddof=1).sum(0) / k
    return v.mean((0, 1)), np.sqrt(var) / n


def compare(imgs, ref, scale=1.0):
    """The test's comparison of independent renders `imgs` (each H x W x 3) with the reference;
    returns the failing channels as text (empty: every region agrees)."""
    fails = []
    for r in ref["regions"]:
        mean, se = region_stats(imgs, r["rect"])
        for c in range(3):
            m, s = mean[c] * scale, se[c] * scale
            sigma = math.hypot(s, r["stderr"][c])
            tol = K_SIGMA * sigma + MODEL_TOL * abs(r["mean"][c])
            if abs(m - r["mean"][c]) > tol:
                fails.append("%s[%d]: %.5f vs %.5f (tolerance %.5f, off by %.1f sigma)"
                             % (r["name"], c, m, r["mean"][c], tol, abs(m - r["mean"][c]) / max(sigma, 1e-12)))
    return fails


def cmd_check(a, argv):
    mi = M.set_variant(a.variant)
    with open(SMALL_JSON) as f:
        ref = json.load(f)
    cases = [("as it is", S.scene_s4())]
    for f in (0.95, 1.05):
        s = S.scene_s4()
        s["light"]["radiance"] = [x * f for x in s["light"]["radiance"]]
        cases.append(("light x %.2f" % f, s))
        s = S.scene_s4()
        s["materials"] = {k: [x * f for x in v] for k, v in s["materials"].items()}
        cases.append(("reflectances x %.2f" % f, s))
    ok = True
    for label, s in cases:
        scene = M.load_s4(mi, 64, 64, TEST_SPP, scene=s)
        imgs = [M.render_mean(mi, scene, TEST_SPP, [7000 + k]) for k in range(TEST_RUNS)]
        fails = compare(imgs, ref)
        want_pass = label == "as it is"
        good = (not fails) == want_pass
        if want_pass:
            # the test's own check of its power: the image scaled by 0.95 and 1.05 must fail
            for scale in (0.95, 1.05):
                seen = any(x.startswith("all[") for x in compare(imgs, ref, scale))
                print("  scaled by %.2f: %s" % (scale, "rejected" if seen else "ACCEPTED"))
                good &= seen
            for r in ref["regions"]:
                mean, se = region_stats(imgs, r["rect"])
                print("  %-12s rel. stderr %s, off by %s sigma" % (
                    r["name"], " ".join("%.4f" % (x / max(m, 1e-12)) for x, m in zip(se, mean)),
                    " ".join("%.1f" % (abs(m - q) / math.hypot(x, e)) for m, q, x, e in
                             zip(mean, r["mean"], se, r["stderr"]))))
        ok &= good
        print("%-22s %s (%d failing channels)%s" % (label, "accepted" if not fails else "rejected", len(fails),
                                                    "" if good else "   <-- WRONG"))
        for line in fails[:4]:
            print("    " + line)
    return 0 if ok else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("what", choices=["full", "small", "check"])
    ap.add_argument("--spp", type=int, help="total samples per pixel (full: 4096, small: 65536)")
    ap.add_argument("--chunk", type=int, default=None, help="samples per pixel of one render")
    ap.add_argument("--variant", default="llvm_ad_rgb")
    ap.add_argument("--threads", type=int, default=0, help="Dr.Jit threads (0: all cores)")
    argv = sys.argv[1:]
    a = ap.parse_args()
    if a.what == "full":
        a.spp, a.chunk = a.spp or 4096, a.chunk or 256
        return cmd_full(a, argv)
    if a.what == "small":
        a.spp, a.chunk = a.spp or 65536, a.chunk or 4096
        return cmd_small(a, argv)
    return cmd_check(a, argv)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Sahne against its peers on the reference scenes, side by side in one run.

Usage (from anywhere; paths are resolved from this file):

    python3 bench/peers.py                 # S1, S2 1e6 spheres, S3 1m triangles, 3 runs each
    python3 bench/peers.py --quick         # smoke test: S1, S2 1e4, S3 10k, 1 run
    python3 bench/peers.py --all           # also S2 1e3..1e5 and S3 1k..100k
    python3 bench/peers.py --only S2 --s2 1e5,1e6 --runs 5 --no-build
    python3 bench/peers.py --only S4       # the Cornell box: Sahne's path tracer, Mitsuba 3, Cycles

What it does (see bench/README.md):
  1. writes the scenes in Sahne's format with bench/scenes.py into bench/work/scenes (the
     repository's own generator: nothing outside the checkout is needed for Sahne's rows); the
     peers' own files (POV-Ray .pov, Blender .py) come from shared/peers/scenes.py when it is
     beside the checkout, into bench/work/peer-scenes; Mitsuba's S4 comes from bench/scenes.py;
  2. builds target/release/sahne (cargo build --release -p sahne-cli) unless --no-build;
  3. for every scene, times Sahne and then the peers that are installed (S1-S3: POV-Ray, with
     the command lines of shared/peers/povray/bench_povray.py; S4: Mitsuba 3 scalar_rgb and
     llvm_ad_rgb, Blender Cycles) through bench/timing.measure(): one fresh process per run
     under /usr/bin/time -v, medians of --runs runs; for S4 also relMSE against the converged
     reference of bench/cornell_reference.py;
  4. prints a table and writes it as Markdown to bench/work/results.md
     (raw per-run records: bench/work/results/results.json, logs: bench/work/results/raw/).

Only the standard library is used here; the peers' helpers need numpy (shared/peers/scenes.py,
and Mitsuba for S4's images).
"""
import argparse
import json
import os
import re
import shlex
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
WORK = os.path.join(HERE, "work")
SCN = os.path.join(WORK, "scenes")
OUT = os.path.join(WORK, "out")
RESULTS_MD = os.path.join(WORK, "results.md")
PEER_SCN = os.path.join(WORK, "peer-scenes")  # the peers' own files, from shared/peers/scenes.py
REFERENCE = os.path.join(WORK, "reference", "S4_reference_512.exr")  # bench/cornell_reference.py full
SAHNE_BIN = os.path.join(os.environ.get("CARGO_TARGET_DIR") or os.path.join(REPO, "target"), "release", "sahne")

# shared/ sits beside the checkout (CI copies it there); SAHNE_SHARED overrides. Optional: it only
# adds the peers' own scene files.
SHARED = os.path.abspath(os.environ.get("SAHNE_SHARED") or os.path.join(REPO, "..", "shared"))
PEERS = os.path.join(SHARED, "peers")

# shared/peers' scripts read PEERS_WORK when imported: their files must go to bench/work.
os.environ["PEERS_WORK"] = WORK
sys.path.insert(0, HERE)
import scenes as SC  # noqa: E402  (bench/scenes.py)
import timing as B  # noqa: E402  (bench/timing.py)

S2_ALL = [1000, 10000, 100000, 1000000]
S3_ALL = ["1k", "10k", "100k", "1m", "4m"]  # scenes.S3_SIZES: 1024, 10000, 99856, 1e6, 4e6 triangles
S3_TRIS = {"1k": 1024, "10k": 10000, "100k": 99856, "1m": 1000000, "4m": 4000000}

P = None  # shared/peers/povray/bench_povray.py, imported by load_povray()


def log(msg):
    print(msg, flush=True)


# ------------------------------------------------------------------ set-up ----
def load_povray():
    """Imports shared/peers/povray/bench_povray.py (its command lines and its parser of POV-Ray's
    statistics); returns a reason when it cannot (no shared/ beside the checkout, no numpy)."""
    global P
    if not os.path.isfile(os.path.join(PEERS, "povray", "bench_povray.py")):
        return "%s/povray/bench_povray.py not found (put shared/ beside the checkout or set SAHNE_SHARED)" % PEERS
    try:
        import numpy  # noqa: F401  (needed by shared/peers/scenes.py)
    except ImportError:
        return "numpy is missing (python3 -m pip install numpy), needed by shared/peers/scenes.py"
    for d in (PEERS, os.path.join(PEERS, "povray")):
        if d not in sys.path:
            sys.path.append(d)
    import bench_povray
    P = bench_povray
    # bench_povray computes the output path relative to *its* scenes folder: ours
    P.SCN = PEER_SCN
    P.OUT = OUT
    return None


def ensure_gnu_time():
    if os.access("/usr/bin/time", os.X_OK):
        return
    if os.geteuid() == 0 and shutil.which("apt-get"):
        log("installing GNU time (Debian package `time`) for peak-memory figures")
        env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
        subprocess.run(["apt-get", "install", "-y", "--no-install-recommends", "time"], env=env)
        if not os.access("/usr/bin/time", os.X_OK):
            subprocess.run(["apt-get", "update"], env=env)
            subprocess.run(["apt-get", "install", "-y", "--no-install-recommends", "time"], env=env)
    if not os.access("/usr/bin/time", os.X_OK):
        sys.exit("peers.py: /usr/bin/time is missing: apt-get install time")


def gen_scenes(only, s2_sizes, s3_sizes):
    """Sahne's scenes from bench/scenes.py; it skips the big S2/S3 files that already exist."""
    t0 = time.perf_counter()
    max_spheres = max(s2_sizes or [0]) if "S2" in only else 0
    max_tris = max([S3_TRIS[s] for s in s3_sizes] or [0]) if "S3" in only else 0
    log("$ python3 bench/scenes.py --out %s --only %s" % (os.path.relpath(SCN, REPO), ",".join(sorted(only))))
    SC.generate(SCN, only, max_spheres, max_tris, log=lambda m: None)
    log("  scenes ready in %.1f s" % (time.perf_counter() - t0))


def gen_peer_scenes(only, s2_sizes, s3_sizes):
    """The peers' own files (POV-Ray .pov, Blender .py) from shared/peers/scenes.py."""
    cmd = [sys.executable, os.path.join(PEERS, "scenes.py"), "--out", PEER_SCN, "--only", ",".join(sorted(only))]
    if "S2" in only:
        cmd += ["--max-spheres", "%d" % max(s2_sizes or [0])]
    if "S3" in only:
        cmd += ["--max-tris", "%d" % max([S3_TRIS[s] for s in s3_sizes] or [0])]
    log("$ " + " ".join(shlex.quote(c) for c in cmd))
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True)
    log("  peer scenes ready in %.1f s" % (time.perf_counter() - t0))


def build_sahne():
    cmd = ["cargo", "build", "--release", "-p", "sahne-cli"]
    log("$ " + " ".join(cmd))
    t0 = time.perf_counter()
    p = subprocess.run(cmd, cwd=REPO)
    if p.returncode != 0:
        sys.exit("peers.py: `%s` failed (exit %d)" % (" ".join(cmd), p.returncode))
    log("  built in %.1f s" % (time.perf_counter() - t0))


def sahne_version():
    try:
        p = subprocess.run([SAHNE_BIN, "--version"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True, timeout=30)
        v = p.stdout.strip().splitlines()[0] if p.returncode == 0 and p.stdout.strip() else ""
    except (OSError, subprocess.TimeoutExpired, IndexError):
        v = ""
    return v or "sahne"


def sh(cmd, cwd=REPO):
    try:
        return subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              text=True).stdout.strip()
    except OSError:
        return ""


def git_commit():
    c = sh(["git", "rev-parse", "--short", "HEAD"]) or "?"
    # the renderer may be work in progress: say so when the tree differs from HEAD
    dirty = sh(["git", "status", "--porcelain", "--untracked-files=no"])
    return c + (" (+ uncommitted changes)" if dirty else "")


def machine():
    model = "?"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    nproc = sh(["nproc"]) or str(os.cpu_count())
    return "%s logical cores (nproc), %s" % (nproc, model)


def loadavg():
    return float(open("/proc/loadavg").read().split()[0])


# --------------------------------------------------------------- parsing ----
RE_TRACED = re.compile(r"([\d.]+) Mrays traced")
RE_RATE = re.compile(r"([\d.]+) Mrays/s")
RE_RENDER = re.compile(r"\bin ([\d.]+) ?s\b")
RE_SCENE = re.compile(r"\bscene ([\d.]+) ?s\b")


def parse_sahne(text):
    """Loose parse of the CLI's summary line, e.g.
    `rendered 1920x1080, 1 spp in 0.52 s, 15.3 Mrays traced, 29.4 Mrays/s` (stderr).
    Missing pieces are simply absent; wall/CPU/RSS come from /usr/bin/time."""
    r = {}
    lines = [ln for ln in text.splitlines() if "Mrays" in ln or ln.startswith("rendered")]
    line = lines[-1] if lines else ""
    m = RE_TRACED.search(line)
    if m:
        r["mrays_traced"] = float(m.group(1))
    m = RE_RATE.search(line)
    if m:
        r["mrays"] = float(m.group(1))
    m = RE_RENDER.search(line)
    if m:
        r["render_s"] = float(m.group(1))
    m = RE_SCENE.search(line)
    if m:
        r["scene_s"] = float(m.group(1))
    return r


def parse_pov(text):
    r = P.parse_stats(text)
    if "rays" in r:
        r["mrays_traced"] = (r.get("rays", 0) + r.get("shadow_rays", 0)) / 1e6
    if "trace_s" in r:
        r["render_s"] = r["trace_s"]
    return r


# ------------------------------------------------------------- scenes ----
def scene_list(only, s2_sizes, s3_sizes, s1_format):
    """(key, label, sahne scene file, pov file, width, height) per scene, in run order."""
    out = []
    if "S1" in only:
        ext = ".toml" if s1_format == "toml" else ".sahne.json"
        out.append(("S1", "S1 paper 1920x1080 1 spp", "S1_paper" + ext, "S1_paper.pov", 1920, 1080,
                    {"pov_png": "S1_povray_1spp.png", "pov_key": "S1/povray/1spp"}))
    if "S2" in only:
        for n in s2_sizes:
            name = "S2_spheres_%d" % n
            out.append(("S2/n%07d" % n, "S2 %s spheres 1280x720" % fmt_n(n), name + ".sahne.json",
                        name + ".pov", 1280, 720,
                        {"pov_png": name + ".png", "pov_key": "S2/povray/n%07d" % n, "n": n}))
    if "S3" in only:
        for s in s3_sizes:
            name = "S3_mesh_%s" % s
            out.append(("S3/%s" % s, "S3 mesh %s tris 1920x1080" % fmt_n(S3_TRIS[s]), name + ".toml",
                        name + ".pov", 1920, 1080,
                        {"pov_png": name + "_povray.png", "pov_key": "S3/povray/%s" % s,
                         "triangles": S3_TRIS[s]}))
    return out


def fmt_n(n):
    e = len(str(n)) - 1
    return "1e%d" % e if n == 10 ** e else "{:,}".format(n)


def parse_sizes(text, allowed, conv):
    vals = []
    for t in text.split(","):
        t = t.strip().lower()
        if not t:
            continue
        v = conv(t)
        if v not in allowed:
            sys.exit("peers.py: size %r not one of %s" % (t, ", ".join(str(a) for a in allowed)))
        vals.append(v)
    return vals


# -------------------------------------------------------------- running ----
SAHNE_QUIET = True  # --summary turns it off


def sahne_cmd(scene_file, out_png, threads=2, extra=()):
    cmd = [SAHNE_BIN, "render", scene_file, "-o", os.path.relpath(out_png, SCN), "--threads", str(threads)]
    return cmd + (["--quiet"] if SAHNE_QUIET else []) + list(extra)


def with_timeout(cmd, timeout):
    # `timeout` forwards SIGTERM to the renderer; /usr/bin/time then still reports the
    # renderer's CPU time and peak RSS (wait4 rusage includes the reaped child).
    return (["timeout", "--kill-after=10", str(int(timeout))] + cmd) if timeout > 0 else cmd


def row_from(rec, label, renderer, cmd_text):
    med = rec["median"]
    runs = rec["runs"]
    return {"scene": label, "renderer": renderer, "wall": med.get("wall_s"),
            "cpu": (med.get("user_s", 0) + med.get("sys_s", 0)) if "user_s" in med else None,
            "rss": med.get("maxrss_mb"), "mrays": med.get("mrays"), "mrays_traced": med.get("mrays_traced"),
            "render_s": med.get("render_s"), "n_runs": len(runs),
            "loads": [r.get("loadavg_before") for r in runs], "cmd": cmd_text, "error": None}


def error_row(label, renderer, cmd_text, err):
    return {"scene": label, "renderer": renderer, "wall": None, "cpu": None, "rss": None, "mrays": None,
            "mrays_traced": None, "render_s": None, "n_runs": 0, "loads": [], "cmd": cmd_text,
            "error": str(err)}


def measure_row(key, scene, peer, config, cmd, runs, parse, label, renderer, extra=None, cwd=None):
    cwd = cwd or SCN
    shown = cmd[3:] if cmd[:1] == ["timeout"] else cmd  # the safety `timeout` prefix is noted once
    cmd_text = "(cwd %s) " % (os.path.relpath(cwd, REPO) if cwd != REPO else "repo root") + \
        " ".join(shlex.quote(shorten(c)) for c in shown)
    log("\n== %s: %s\n$ %s" % (label, renderer, cmd_text))
    try:
        rec = B.measure(key, scene, peer, config, cmd, cwd, runs=runs, parse=parse, extra=extra)
        return row_from(rec, label, renderer, cmd_text)
    except Exception as e:  # noqa: BLE001 -- record the failure and keep benchmarking the others
        msg = str(e)
        if msg.startswith("command failed (124)") and cmd[:1] == ["timeout"]:
            msg = "stopped after --timeout %s s\n" % cmd[2] + msg
        log("  FAILED: " + msg[-2000:])
        return error_row(label, renderer, cmd_text, msg)


def shorten(c):
    """For display: the checkout's absolute path becomes <repo>."""
    return "<repo>/" + os.path.relpath(c, REPO) if os.path.isabs(c) and c.startswith(REPO + os.sep) else c


def run_scene(sc, a, povray_ok, peer_pov, peer_sahne):
    key, label, sfile, pov, w, h, meta = sc
    rows = []
    extra = {k: v for k, v in meta.items() if k in ("n", "triangles")}
    for f in [os.path.join(SCN, sfile)] + ([os.path.join(PEER_SCN, pov)] if povray_ok else []):
        if not os.path.exists(f):
            log("  missing scene file %s" % f)
    if not a.no_sahne:
        stem = os.path.splitext(pov)[0]
        out_png = os.path.join(OUT, stem + "_sahne.png")
        cmd = with_timeout(sahne_cmd(sfile, out_png, threads=a.threads), a.timeout)
        rows.append(measure_row("%s/sahne" % key, key.split("/")[0], peer_sahne,
                                "%dx%d, scene file %s, --threads %d" % (w, h, sfile, a.threads), cmd,
                                a.runs, parse_sahne, label, "Sahne", extra=extra))
    if povray_ok:
        cmd = P.pov_cmd(pov, os.path.join(OUT, meta["pov_png"]), w, h, ["-A", "+Q9"], threads=a.threads)
        rows.append(measure_row(meta["pov_key"], key.split("/")[0], peer_pov,
                                "%dx%d, 1 spp (-A), +Q9, %d threads" % (w, h, a.threads), cmd, a.runs,
                                parse_pov, label, peer_pov, extra=extra, cwd=PEER_SCN))
    return rows



# ------------------------------------------------------------------ S4 ----
S4_LABEL = "S4 cornell 512x512 64 spp"


def mitsuba_version():
    """Mitsuba 3's version when it (and numpy) import, else None."""
    p = subprocess.run([sys.executable, "-c", "import numpy, mitsuba; print(mitsuba.__version__)"],
                       stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    return p.stdout.strip() if p.returncode == 0 else None


def blender_version():
    if not shutil.which("blender"):
        return None
    v = sh(["blender", "--version"])
    return v.split()[1] if v.startswith("Blender") else "?"


def relmse_of(image):
    """relMSE of a rendered image against the converged reference (bench/mitsuba_s4.py reads
    both with Mitsuba's image reader), or (None, why not)."""
    if not os.path.exists(REFERENCE):
        return None, "no reference: python3 bench/cornell_reference.py full"
    if not os.path.exists(image):
        return None, "no image %s" % os.path.relpath(image, REPO)
    p = subprocess.run([sys.executable, os.path.join(HERE, "mitsuba_s4.py"), "--relmse", image, REFERENCE],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        return None, p.stdout.strip().splitlines()[-1] if p.stdout.strip() else "relMSE failed"
    return float(p.stdout.split()[-1]), None


def run_s4(a, peer_sahne, mitsuba, blender, cycles_ok):
    """S4 with Sahne's path tracer, Mitsuba 3 (scalar_rgb, llvm_ad_rgb) and Blender Cycles, each
    with --threads threads, at the scene's 512x512 and 64 samples per pixel; then relMSE."""
    s = SC.scene_s4()
    spp, depth = s["spp"], s["max_bounces"]
    rows = []
    if not a.no_sahne:
        img = os.path.join(OUT, "S4_sahne.exr")
        cmd = with_timeout(sahne_cmd("S4_cornell.toml", img, threads=a.threads), a.timeout)
        row = measure_row("S4/sahne", "S4", peer_sahne, "512x512, %d spp, integrator path, max_depth %d, "
                          "--threads %d" % (spp, depth + 1, a.threads), cmd, a.runs, parse_sahne, S4_LABEL, "Sahne")
        row["image"] = img
        rows.append(row)
    if mitsuba:
        for v in a.mitsuba_variants.split(","):
            img = os.path.join(OUT, "S4_mitsuba_%s.exr" % v)
            cmd = [sys.executable, os.path.join("bench", "mitsuba_s4.py"), "--variant", v, "--spp", str(spp),
                   "--threads", str(a.threads), "--out", img]
            name = "Mitsuba %s %s" % (mitsuba, v)
            row = measure_row("S4/mitsuba/%s" % v, "S4", name, "512x512, %d spp, path max_depth %d, box filter, "
                              "independent sampler, %d threads" % (spp, depth + 2, a.threads), cmd, a.runs, None,
                              S4_LABEL, name, cwd=REPO)
            row["image"] = img
            rows.append(row)
    if cycles_ok:
        img = os.path.join(OUT, "S4_cycles.png")
        name = "Blender %s Cycles CPU" % blender
        cmd = ["blender", "-b", "--factory-startup", "-noaudio", "-P", "S4_cornell_cycles.py", "--",
               os.path.relpath(img, PEER_SCN), str(a.threads)]
        row = measure_row("S4/blender/cycles_cpu", "S4", name, "512x512, %d spp, max_bounces %d, box filter, "
                          "no adaptive sampling, no denoiser, %d threads" % (spp, depth, a.threads), cmd, a.runs,
                          None, S4_LABEL, name, cwd=PEER_SCN)
        row["image"] = img
        row["note"] = "relMSE of its 8-bit PNG (Standard view), decoded to linear: clamped at 1"
        rows.append(row)
    for row in rows:
        row["relmse"] = None
        if not row["error"]:
            row["relmse"], why = relmse_of(row["image"])
            if why:
                row["relmse_why"] = why
                log("  relMSE of %s: %s" % (row["renderer"], why))
            else:
                log("  relMSE of %s: %.5g" % (row["renderer"], row["relmse"]))
    return rows


# ------------------------------------------------- S4 in the page; a product ----
RE_SPP = re.compile(r"rendered \d+x\d+, ([\d-]+) spp")
RE_ERROR = re.compile(r"estimated error ([\d.]+)%")
PRODUCT = ("gltf", "MaterialsVariantsShoe", "glTF", "MaterialsVariantsShoe.gltf")


def parse_sahne_converged(text):
    """parse_sahne, and the samples per pixel reached and the estimated error (for --noise)."""
    r = parse_sahne(text)
    lines = [ln for ln in text.splitlines() if ln.startswith("rendered")]
    if lines:
        m = RE_SPP.search(lines[-1])
        if m:
            r["spp"] = float(m.group(1).split("-")[-1])
        m = RE_ERROR.search(lines[-1])
        if m:
            r["error_pct"] = float(m.group(1))
    return r


def parse_page(text):
    """web/bench.mjs's JSON line: the page's wall and render seconds."""
    for line in reversed(text.splitlines()):
        line = line.strip()
        if line.startswith("{") and line.endswith("}"):
            try:
                d = json.loads(line)
            except ValueError:
                continue
            r = {"browser_" + k: float(d[k]) for k in ("wall_s", "render_s") if isinstance(d.get(k), (int, float))}
            if "browser_render_s" in r:
                r["render_s"] = r["browser_render_s"]
            return r
    return {}


def extra_rows(a, peer_sahne):
    """Issue 12's other two figures: S4 at 256x256 and 64 spp in the page (headless Chromium, 2
    workers, web/bench.mjs) against native Sahne, and a glTF product in the studio at 800x600
    rendered to an estimated error of 2% (`--noise 0.02`; MaterialsVariantsShoe from
    shared/gltf when it is beside the checkout)."""
    rows = []
    scene = os.path.join(SCN, "S4_cornell.toml")
    size = ["--width", "256", "--height", "256", "--samples", "64"]
    if not a.no_sahne:
        cmd = with_timeout(sahne_cmd("S4_cornell.toml", os.path.join(OUT, "S4_256_sahne.png"),
                                     threads=a.threads, extra=size), a.timeout)
        rows.append(measure_row("S4/sahne/256", "S4", peer_sahne, "256x256, 64 spp, --threads %d" % a.threads,
                                cmd, a.runs, parse_sahne, "S4 256x256 64 spp", "Sahne native"))
    if not a.no_browser and os.path.isfile(os.path.join(REPO, "web", "bench.mjs")):
        cmd = ["node", os.path.join("web", "bench.mjs"), "--scene", scene] + size
        row = measure_row("S4/browser/256", "S4", "Sahne wasm (headless Chromium)", "256x256, 64 spp, 2 workers",
                          cmd, a.runs, parse_page, "S4 256x256 64 spp", "Sahne browser (2 workers)", cwd=REPO)
        rec = B.load_results().get("S4/browser/256")
        if rec and not row["error"]:
            row["browser_wall"] = rec["median"].get("browser_wall_s")
        rows.append(row)
    model = os.path.join(SHARED, *PRODUCT)
    if a.no_sahne or a.no_product:
        pass
    elif not os.path.isfile(model):
        log("no product row: %s not found (shared/ beside the checkout)" % model)
    else:
        # --summary's line carries the samples reached and the estimated error
        cmd = [SAHNE_BIN, "render", model, "-o", os.path.join(OUT, "product_800x600.png"), "--threads",
               str(a.threads), "--width", "800", "--height", "600", "--noise", "0.02", "--samples", "4096"]
        row = measure_row("P/sahne/shoe-2pct", "P", peer_sahne, "800x600, --noise 0.02, studio, path",
                          with_timeout(cmd, a.timeout), a.runs, parse_sahne_converged,
                          "MaterialsVariantsShoe 800x600 to 2%", "Sahne native", cwd=REPO)
        rec = B.load_results().get("P/sahne/shoe-2pct")
        if rec and not row["error"]:
            row["spp"] = rec["median"].get("spp")
            row["error_pct"] = rec["median"].get("error_pct")
        rows.append(row)
    return rows


def extra_md(rows):
    if not rows:
        return ""
    out = ["", "### S4 at 256x256 in the page, and a product to 2%", "",
           "| scene | renderer | wall s (process) | wall s (page, reported) | render s | CPU-s | spp | est. error |",
           "|---|---|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        if r["error"]:
            out.append("| %s | %s | FAILED | - | - | - | - | - |" % (r["scene"], r["renderer"]))
            continue
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["scene"], r["renderer"], f(r["wall"]), f(r.get("browser_wall")), f(r["render_s"]), f(r["cpu"]),
            f(r.get("spp"), 0), "%.2f%%" % r["error_pct"] if r.get("error_pct") else "-"))
    nat = [r for r in rows if r["scene"].startswith("S4") and r["renderer"] == "Sahne native" and r["wall"]]
    web = [r for r in rows if r["renderer"].startswith("Sahne browser") and r["wall"]]
    if nat and web:
        w = web[0].get("browser_wall") or web[0]["wall"]
        out += ["", "Page / native wall at 256x256: %.2fx (the page's own wall when reported: loadScene() "
                "to the complete picture; native: the whole process)." % (w / nat[0]["wall"])]
    return "\n".join(out) + "\n"


S4_HEAD = ["renderer", "wall s", "CPU-s", "peak MB", "render s", "relMSE", "peer/Sahne wall",
           "peer/Sahne CPU", "peer/Sahne render", "Sahne/peer relMSE"]


def s4_table(rows):
    sahne = next((r for r in rows if r["renderer"] == "Sahne" and not r["error"]), None)

    def ratio(x, y, fmt="%.2fx"):
        return fmt % (x / y) if x and y else "-"

    out = []
    for r in rows:
        if r["error"]:
            out.append([r["renderer"], "FAILED"] + ["-"] * (len(S4_HEAD) - 2))
            continue
        peer = sahne is not None and r is not sahne
        rel = "%.4g" % r["relmse"] if r.get("relmse") is not None else "-"
        out.append([r["renderer"], f(r["wall"]), f(r["cpu"]), f(r["rss"], 1), f(r["render_s"]), rel,
                    ratio(r["wall"], sahne["wall"]) if peer else "-",
                    ratio(r["cpu"], sahne["cpu"]) if peer else "-",
                    ratio(r["render_s"], sahne["render_s"]) if peer else "-",
                    ratio(sahne.get("relmse"), r.get("relmse")) if peer else "-"])
    return out


def s4_md(rows):
    if not rows:
        return ""
    lines = ["", "### %s (path tracing, max_depth 7 = Mitsuba's 8 = Cycles' max_bounces 6)" % S4_LABEL, "",
             "| " + " | ".join(S4_HEAD) + " |", "|---|" + "---:|" * (len(S4_HEAD) - 1)]
    lines += ["| " + " | ".join(c) + " |" for c in s4_table(rows)]
    ref = REFERENCE[:-4] + ".json"
    if os.path.exists(ref):
        with open(ref) as fh:
            m = json.load(fh)
        lines += ["", "relMSE = mean over pixels and channels of (x - r)^2 / (r^2 + 0.01) against %s, %d spp "
                  "(`%s`, %s)." % (m.get("renderer", "?"), m.get("spp", 0), m.get("command", "?"), m.get("date", "?"))]
    else:
        lines += ["", "No relMSE: the converged reference is missing (`python3 bench/cornell_reference.py full`)."]
    lines += ["", "*render s* is each renderer's own timer: Sahne's summary line (run with `--summary`), "
              "Mitsuba's `mi.render` in the process (for llvm_ad_rgb the second render, its kernel compiled; "
              "*wall* includes the first, with the JIT), Cycles' `bpy.ops.render.render`. *peer/Sahne* above 1: "
              "Sahne is faster; *Sahne/peer relMSE* below 1: Sahne's image is closer to the reference."]
    for r in rows:
        if r.get("note") and not r["error"]:
            lines += ["", "%s: %s." % (r["renderer"], r["note"])]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------- browser ----
def browser_rows(a, peer_sahne):
    """Issue 3 hook: S1 at 960x540 in headless Chromium (2 workers) vs native Sahne at 960x540:
    the page timed 1 s after it is ready, and timed at once.

    Returns [] unless web/bench.mjs exists.  That script (written elsewhere) is run as
    `node web/bench.mjs --scene PATH` and must print one JSON line {"wall_s": ..., "render_s": ...}
    (wall_s: page load to last tile, render_s: the render alone).  Both rows are timed with
    benchlib.measure() like everything else; the browser row's "in-process s" is render_s and its
    wall is node's whole process (browser start-up included)."""
    script = os.path.join(REPO, "web", "bench.mjs")
    if not os.path.isfile(script):
        return []
    scene = os.path.join(SCN, "S1_paper.toml")
    label = "S1 paper 960x540 (browser vs native)"
    rows = []

    if not a.no_sahne:
        cmd = with_timeout(sahne_cmd("S1_paper.toml", os.path.join(OUT, "S1_960x540_sahne.png"),
                                     threads=a.threads, extra=["--width", "960", "--height", "540"]),
                           a.timeout)
        rows.append(measure_row("S1/sahne/960x540", "S1", peer_sahne, "960x540, --threads %d" % a.threads,
                                cmd, a.runs, parse_sahne, label, "Sahne native"))
    # timed 1 s after the page is ready (web/bench.mjs's default --settle), and at once: the
    # browser's own start-up work then still takes a core (see docs/benchmarks.md)
    for key, settle, renderer in (("S1/browser/960x540", "1000", "Sahne browser (2 workers)"),
                                  ("S1/browser/960x540/no-settle", "0",
                                   "Sahne browser (2 workers, timed at once)")):
        cmd = ["node", os.path.join("web", "bench.mjs"), "--scene", scene, "--settle", settle]
        row = measure_row(key, "S1", "Sahne wasm (headless Chromium)", "960x540, 2 workers, settle %s ms" % settle,
                          cmd, a.runs, parse_page, label, renderer, cwd=REPO)
        rec = B.load_results().get(key)
        if rec and not row["error"]:
            # the page's own wall time, when reported, is the fairer figure (no browser start-up)
            row["browser_wall"] = rec["median"].get("browser_wall_s")
        rows.append(row)
    return rows


# ----------------------------------------------------------------- tables ----
def f(x, nd=2):
    if x is None:
        return "-"
    if abs(x) >= 100:
        return "%.0f" % x
    if abs(x) >= 10:
        return "%.1f" % x
    return ("%." + str(nd) + "f") % x


HEAD = ["scene", "renderer", "wall s", "CPU-s", "peak MB", "Mrays/s", "Mrays traced", "in-process s",
        "POV/Sahne wall", "POV/Sahne CPU"]


def table_rows(rows):
    """Ratios go on each Sahne row: POV-Ray median / Sahne median of the same scene (>1 = Sahne faster)."""
    pov = {}
    for r in rows:
        if r["renderer"].startswith("POV-Ray") and r["wall"]:
            pov[r["scene"]] = r
    out = []
    for r in rows:
        ratio_w = ratio_c = "-"
        p = pov.get(r["scene"])
        if r["renderer"] == "Sahne" and p and r["wall"]:
            ratio_w = "%.2fx" % (p["wall"] / r["wall"])
            if p["cpu"] and r["cpu"]:
                ratio_c = "%.2fx" % (p["cpu"] / r["cpu"])
        if r["error"]:
            cells = [r["scene"], r["renderer"], "FAILED"] + ["-"] * (len(HEAD) - 3)
        else:
            cells = [r["scene"], r["renderer"], f(r["wall"]), f(r["cpu"]), f(r["rss"], 1), f(r["mrays"]),
                     f(r["mrays_traced"], 1), f(r["render_s"]), ratio_w, ratio_c]
        out.append(cells)
    return out


def text_table(rows):
    body = table_rows(rows)
    widths = [max(len(HEAD[i]), *(len(c[i]) for c in body)) if body else len(HEAD[i]) for i in range(len(HEAD))]
    line = lambda cells: "  ".join(c.ljust(widths[i]) if i < 2 else c.rjust(widths[i])  # noqa: E731
                                   for i, c in enumerate(cells))
    return "\n".join([line(HEAD), "  ".join("-" * w for w in widths)] + [line(c) for c in body])


def md_table(rows):
    out = ["| " + " | ".join(HEAD) + " |", "|" + "|".join(["---"] * 2 + ["---:"] * (len(HEAD) - 2)) + "|"]
    out += ["| " + " | ".join(c) + " |" for c in table_rows(rows)]
    return "\n".join(out)


def browser_md(rows):
    if not rows:
        return ""
    out = ["", "### S1 at 960x540: browser vs native", "",
           "| renderer | wall s (process) | wall s (page, reported) | render s | CPU-s (process) | peak MB |",
           "|---|---:|---:|---:|---:|---:|"]
    for r in rows:
        if r["error"]:
            out.append("| %s | FAILED | - | - | - | - |" % r["renderer"])
        else:
            out.append("| %s | %s | %s | %s | %s | %s |" % (
                r["renderer"], f(r["wall"]), f(r.get("browser_wall")), f(r["render_s"]), f(r["cpu"]),
                f(r["rss"], 1)))
    nat = [r for r in rows if r["renderer"] == "Sahne native" and r["wall"]]
    web = [r for r in rows if r["renderer"].startswith("Sahne browser") and r["wall"]]
    if nat and web:
        out.append("")
        for r in web:
            w = r.get("browser_wall") or r["wall"]
            out.append("%s / native wall: %.2fx (page wall when reported, else node's process wall)."
                       % (r["renderer"], w / nat[0]["wall"]))
    return "\n".join(out) + "\n"


def write_markdown(rows, brows, meta, args_text, s4rows=()):
    s4rows = list(s4rows)
    loads = [x for r in rows + brows + s4rows for x in r["loads"] if x is not None]
    lines = [
        "## Sahne and its peers (bench/peers.py)", "",
        "* Date: %s" % meta["date"],
        "* Commit: `%s`" % meta["commit"],
        "* Machine: %s" % meta["machine"],
        "* 1-min load average: %.2f at start%s" % (
            meta["load_start"],
            "; %.2f / %.2f / %.2f (min / median / max) just before each run" % (
                min(loads), statistics.median(loads), max(loads)) if loads else ""),
        "* Renderers: %s; %s. Each gets %d threads (`--threads %d`, `+WT%d`, Dr.Jit's and Cycles' "
        "thread count)." % (meta["sahne"], meta["peers"], meta["threads"], meta["threads"], meta["threads"]),
        "* Invocation: `python3 bench/peers.py %s`; medians of %s fresh processes per row, each timed with "
        "`/usr/bin/time -v` (wall, CPU-s = user+sys, peak RSS)." % (args_text, meta["runs"]),
    ]
    if rows:
        lines += ["", md_table(rows), "",
                  "*Mrays/s* and *in-process s* are each renderer's own figures: Sahne's summary line (its render "
        "timer and ray count), POV-Ray's trace phase (`Trace Time`, camera + reflected + refracted rays "
        "plus shadow ray tests). *Wall* covers the whole process: start-up, scene parsing, BVH build, "
        "render and PNG encoding. *POV/Sahne* = POV-Ray median / Sahne median of the same scene "
        "(above 1 = Sahne is faster). On this shared 2-core machine CPU-s is the steadier figure."]
    if s4rows:
        lines += [s4_md(s4rows).rstrip()]
    if meta["timeout"] > 0:
        lines += ["", "Sahne runs are wrapped in `timeout --kill-after=10 %d` (a safety net, `--timeout`); "
                  "/usr/bin/time still reports the renderer's own CPU time and peak RSS." % meta["timeout"]]
    errs = [r for r in rows + brows + s4rows if r["error"]]
    if errs:
        lines += ["", "### Failures", ""]
        for r in errs:
            lines += ["* %s / %s: `%s`" % (r["scene"], r["renderer"], r["cmd"]), "", "  ```",
                      *("  " + ln for ln in r["error"].strip().splitlines()[-25:]), "  ```"]
    b = browser_md([r for r in brows if r["scene"].startswith("S1")])
    if b:
        lines += [b.rstrip()]
    x = extra_md([r for r in brows if not r["scene"].startswith("S1")])
    if x:
        lines += [x.rstrip()]
    lines += ["", "Command lines:", ""]
    lines += ["* %s / %s: `%s`" % (r["scene"], r["renderer"], r["cmd"]) for r in rows + brows + s4rows]
    os.makedirs(WORK, exist_ok=True)
    with open(RESULTS_MD, "w") as fh:
        fh.write("\n".join(lines) + "\n")


# ------------------------------------------------------------------- main ----
def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="Scenes: S1 paper (1920x1080, 1 spp, Whitted), S2 N spheres "
                                        "(1280x720), S3 displaced-torus mesh (1920x1080), S4 Cornell box "
                                        "(512x512, 64 spp, path tracing; only with --only).")
    ap.add_argument("--runs", type=int, default=None, help="runs per renderer and scene (default 3; 1 with --quick)")
    ap.add_argument("--only", default="S1,S2,S3", help="scenes to run, e.g. S1,S3 or S4 (default S1,S2,S3)")
    ap.add_argument("--quick", action="store_true", help="smoke test: S2 1e4, S3 10k, 1 run")
    ap.add_argument("--all", action="store_true", help="S2 1e3..1e6 and S3 1k..1m")
    ap.add_argument("--s2", help="S2 sphere counts, comma separated (1e3,1e4,1e5,1e6)")
    ap.add_argument("--s3", help="S3 mesh sizes, comma separated (1k,10k,100k,1m,4m)")
    ap.add_argument("--s1-format", choices=["toml", "json"], default="toml",
                    help="which Sahne file to render for S1 (default S1_paper.toml)")
    ap.add_argument("--threads", type=int, default=2, help="threads for both renderers (default 2)")
    ap.add_argument("--no-build", action="store_true", help="do not run cargo build first")
    ap.add_argument("--sahne", metavar="PATH", help="use this sahne binary instead of target/release/sahne "
                    "(implies --no-build)")
    ap.add_argument("--no-povray", action="store_true", help="no POV-Ray rows")
    ap.add_argument("--no-mitsuba", action="store_true", help="no Mitsuba rows (S4)")
    ap.add_argument("--no-blender", action="store_true", help="no Cycles row (S4)")
    ap.add_argument("--mitsuba-variants", default="scalar_rgb,llvm_ad_rgb",
                    help="Mitsuba 3 variants for S4 (default scalar_rgb,llvm_ad_rgb)")
    ap.add_argument("--no-sahne", action="store_true", help="the peers only (e.g. before the CLI exists)")
    ap.add_argument("--no-browser", action="store_true", help="skip browser_rows() even if web/bench.mjs exists")
    ap.add_argument("--no-product", action="store_true", help="skip the product-to-2%% row (S4)")
    ap.add_argument("--summary", action="store_true",
                    help="run Sahne without --quiet, so that it prints its summary line (Mrays/s)")
    ap.add_argument("--no-gen", action="store_true", help="do not (re)generate the scenes")
    ap.add_argument("--timeout", type=float, default=900,
                    help="seconds per Sahne run before `timeout` stops it (0 = none; default 900)")
    a = ap.parse_args()

    only = {s.strip().upper() for s in a.only.split(",") if s.strip()}
    bad = only - {"S1", "S2", "S3", "S4"}
    if bad:
        sys.exit("peers.py: unknown scene(s) %s (S1, S2, S3, S4)" % ", ".join(sorted(bad)))
    if a.runs is None:
        a.runs = 1 if a.quick else 3
    if a.runs < 1:
        sys.exit("peers.py: --runs must be >= 1")
    if a.quick:
        s2_sizes, s3_sizes = [10000], ["10k"]
    elif a.all:
        s2_sizes, s3_sizes = list(S2_ALL), ["1k", "10k", "100k", "1m"]
    else:
        s2_sizes, s3_sizes = [1000000], ["1m"]
    if a.s2:
        s2_sizes = parse_sizes(a.s2, S2_ALL, lambda t: int(float(t)))
    if a.s3:
        s3_sizes = parse_sizes(a.s3, S3_ALL, lambda t: t)

    global SAHNE_BIN, SAHNE_QUIET
    SAHNE_QUIET = not a.summary
    if a.sahne:
        SAHNE_BIN = os.path.abspath(a.sahne)
        a.no_build = True
    ensure_gnu_time()
    os.makedirs(OUT, exist_ok=True)
    if not a.no_gen:
        gen_scenes(only, s2_sizes, s3_sizes)
    # the peers are optional: each runs where it is installed (and, for POV-Ray and Cycles, where
    # shared/peers provides its scene files)
    classic = only & {"S1", "S2", "S3"}
    povray_ok = bool(classic) and not a.no_povray and shutil.which("povray") is not None
    if classic and not a.no_povray and not povray_ok:
        log("povray is not installed: no POV-Ray rows (apt-get install povray)")
    blender = None if a.no_blender or "S4" not in only else blender_version()
    if povray_ok or blender:
        why = load_povray()
        if why:
            log("no POV-Ray or Cycles rows: " + why)
            povray_ok, blender = False, None
        elif not a.no_gen:
            gen_peer_scenes((classic if povray_ok else set()) | ({"S4"} if blender else set()), s2_sizes, s3_sizes)
    mitsuba = None if a.no_mitsuba or "S4" not in only else mitsuba_version()
    if "S4" in only and not a.no_mitsuba and not mitsuba:
        log("Mitsuba 3 is not installed: no Mitsuba rows (python3 -m pip install mitsuba numpy; "
            "apt-get install libllvm19 for llvm_ad_rgb)")
    if not a.no_sahne:
        if not a.no_build:
            build_sahne()
        if not os.access(SAHNE_BIN, os.X_OK):
            sys.exit("peers.py: %s not found (cargo build --release -p sahne-cli, or --no-sahne)" % SAHNE_BIN)

    meta = {"date": time.strftime("%Y-%m-%d %H:%M %Z"), "commit": git_commit(), "machine": machine(),
            "load_start": loadavg(), "threads": a.threads, "runs": a.runs, "timeout": a.timeout,
            "sahne": "Sahne not run" if a.no_sahne else sahne_version(),
            "povray": P.pov_version() if povray_ok else "POV-Ray not run"}
    peers = [meta["povray"]] if classic else []
    if "S4" in only:
        peers += ["Mitsuba %s" % mitsuba if mitsuba else "Mitsuba not run",
                  "Blender %s Cycles" % blender if blender else "Cycles not run"]
    meta["peers"] = ", ".join(peers)
    log("commit %s | %s | load %.2f" % (meta["commit"], meta["machine"], meta["load_start"]))

    rows = []
    for sc in scene_list(only, s2_sizes, s3_sizes, a.s1_format):
        rows += run_scene(sc, a, povray_ok, meta["povray"], meta["sahne"])
    brows = [] if a.no_browser or "S1" not in only else browser_rows(a, meta["sahne"])
    s4rows = run_s4(a, meta["sahne"], mitsuba, blender, bool(blender)) if "S4" in only else []
    xrows = extra_rows(a, meta["sahne"]) if "S4" in only else []

    if not rows and not brows and not s4rows:
        log("nothing measured (--no-sahne and --no-povray?): %s left as it was" % os.path.relpath(RESULTS_MD, REPO))
        return 0
    if rows:
        print("\n" + text_table(rows))
    if s4rows:
        print(s4_md(s4rows))
    if brows:
        print("\n" + browser_md(brows))
    if xrows:
        print(extra_md(xrows))
    argv = " ".join(shlex.quote(x) for x in sys.argv[1:])
    write_markdown(rows, brows + xrows, meta, argv, s4rows)
    log("\nwritten %s (raw runs: %s)" % (os.path.relpath(RESULTS_MD, REPO), os.path.relpath(B.RESULTS, REPO)))
    return 1 if any(r["error"] for r in rows + brows + s4rows + xrows) else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The farm's overhead and throughput (docs/farm.md, docs/benchmarks.md).

1. Overhead: one catalogue (2 products x 2 variants x FRAMES frames, one frame a task, the
   default task size) rendered by `sahne batch` here and by `sahne batch --nats` with one
   `sahne worker` of the same threads, each run on a fresh NATS store (so that no result is
   taken from an earlier run); medians of --runs, and their ratio.
2. Throughput: `examples/farm_throughput` sends --tasks tiny tasks through the same server to
   --sim simulated workers (the worker's protocol without a render): tasks a second and the cost
   of a task; from it and the measured render time of a frame, the time of a 360,000-picture
   catalogue on N machines.

    python3 bench/farm.py [--runs 3] [--frames 8] [--threads 2] [--tasks 100000] [--sim 16]

Needs `nats-server` (Debian's package) and release builds of the CLI and the example:
    cargo build --release -p sahne-cli && cargo build --release -p sahne-batch --example farm_throughput
"""

import argparse
import base64
import json
import os
import shutil
import socket
import statistics
import struct
import subprocess
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SAHNE = os.path.join(REPO, "target", "release", "sahne")
THROUGHPUT = os.path.join(REPO, "target", "release", "examples", "farm_throughput")


def cube(path, variants):
    """A unit cube with one material a variant (KHR_materials_variants), as the tests' writer."""
    pos, nrm, idx = [], [], []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            u, v = (axis + 1) % 3, (axis + 2) % 3
            base = len(pos) // 3
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = [0.0, 0.0, 0.0]
                p[axis], p[u], p[v] = 0.5 * sign, 0.5 * a * sign, 0.5 * b
                n = [0.0, 0.0, 0.0]
                n[axis] = sign
                pos += p
                nrm += n
            idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    buf = struct.pack(f"<{len(pos)}f", *pos) + struct.pack(f"<{len(nrm)}f", *nrm) + struct.pack(f"<{len(idx)}H", *idx)
    n = len(pos) * 4
    doc = {
        "asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_materials_variants"],
        "extensions": {"KHR_materials_variants": {"variants": [{"name": k} for k, _ in variants]}},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{
            "attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0,
            "extensions": {"KHR_materials_variants": {"mappings": [
                {"material": i, "variants": [i]} for i in range(len(variants))]}}}]}],
        "materials": [{"name": k, "pbrMetallicRoughness": {"baseColorFactor": c + [1], "metallicFactor": 0}}
                      for k, c in variants],
        "buffers": [{"byteLength": len(buf), "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": n},
                        {"buffer": 0, "byteOffset": n, "byteLength": n},
                        {"buffer": 0, "byteOffset": 2 * n, "byteLength": len(idx) * 2}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 24, "type": "VEC3",
                       "min": [-0.5] * 3, "max": [0.5] * 3},
                      {"bufferView": 1, "componentType": 5126, "count": 24, "type": "VEC3"},
                      {"bufferView": 2, "componentType": 5123, "count": 36, "type": "SCALAR"}],
    }
    with open(path, "w") as f:
        json.dump(doc, f)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def nats(store):
    port = free_port()
    p = subprocess.Popen(["nats-server", "-js", "-a", "127.0.0.1", "-p", str(port), "-sd", store],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(400):
        try:
            socket.create_connection(("127.0.0.1", port), 0.1).close()
            break
        except OSError:
            time.sleep(0.05)
    return p, f"nats://127.0.0.1:{port}"


def timed(args):
    t = time.perf_counter()
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--width", type=int, default=200)
    ap.add_argument("--samples", type=int, default=64)
    ap.add_argument("--tasks", type=int, default=100000)
    ap.add_argument("--sim", type=int, default=16)
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="sahne-farm-bench-")
    cube(os.path.join(work, "mug.gltf"), [("red", [0.8, 0.1, 0.1]), ("blue", [0.1, 0.1, 0.8])])
    cube(os.path.join(work, "box.gltf"), [("oak", [0.6, 0.4, 0.2]), ("ash", [0.8, 0.8, 0.7])])
    job = os.path.join(work, "cat.toml")
    with open(job, "w") as f:
        f.write(f'output = "out/{{product}}/{{variant}}/{{frame:03}}.png"\n[defaults]\nwidth = {a.width}\n'
                f'samples = {a.samples}\nframes = {a.frames}\nvariants = "all"\n'
                '[[product]]\nmodel = "mug.gltf"\n[[product]]\nmodel = "box.gltf"\n')
    pictures = 4 * a.frames
    local, farm = [], []
    for r in range(a.runs):
        local.append(timed([SAHNE, "batch", job, "--force", "--quiet", "--threads", str(a.threads)]))
        store = os.path.join(work, f"store{r}")
        server, url = nats(store)
        worker = subprocess.Popen([SAHNE, "worker", "--nats", url, "--threads", str(a.threads)],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            farm.append(timed([SAHNE, "batch", job, "--force", "--quiet", "--nats", url]))
        finally:
            worker.terminate()
            worker.wait()
            server.terminate()
            server.wait()
    lm, fm = statistics.median(local), statistics.median(farm)
    print(f"catalogue: {pictures} pictures of {a.width}x{a.width} at {a.samples} spp, {a.threads} threads, medians of {a.runs}")
    print("| | wall s | s a picture |")
    print("|---|---:|---:|")
    print(f"| `sahne batch` (local) | {lm:.2f} | {lm / pictures:.3f} |")
    print(f"| `sahne batch --nats`, one worker | {fm:.2f} | {fm / pictures:.3f} |")
    print(f"farm / local: {fm / lm:.3f} (each run: local {', '.join(f'{x:.2f}' for x in local)}; farm {', '.join(f'{x:.2f}' for x in farm)})")
    if a.tasks > 0 and os.path.exists(THROUGHPUT):
        server, url = nats(os.path.join(work, "store-throughput"))
        try:
            out = subprocess.run([THROUGHPUT, url, str(a.tasks), str(a.sim)], check=True, capture_output=True, text=True).stdout
        finally:
            server.terminate()
            server.wait()
        print(out.strip())
        rate = float(out.split(" tasks/s")[0].split()[-1])
        frame = lm / pictures * a.threads  # CPU-seconds of a picture
        print(f"a 360,000-picture catalogue at {frame:.2f} CPU-s a picture, machines of {a.threads} cores:")
        print("| machines | render-bound hours | submitter-bound hours | hours |")
        print("|---:|---:|---:|---:|")
        for n in (1, 10, 100, 1000):
            render_h = 360000 * frame / (n * a.threads) / 3600
            submit_h = 360000 / rate / 3600
            print(f"| {n} | {render_h:.2f} | {submit_h:.2f} | {max(render_h, submit_h):.2f} |")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()

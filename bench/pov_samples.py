#!/usr/bin/env python3
"""POV-Ray's own sample scenes (issue 13's public set): Sahne against POV-Ray 3.7 in one run.

Usage:

    python3 bench/pov_samples.py                  # the set at 320x240, 3 runs each, 2 threads
    python3 bench/pov_samples.py --size 640x480 --runs 5 --no-build
    python3 bench/pov_samples.py --only superel,quartic/helix --sahne /tmp/a/sahne --sahne /tmp/b/sahne

`--only` keeps the scenes whose name contains one of the comma-separated words. `--sahne`
(repeatable) names the binaries to time (default: the release build of the workspace, in
$CARGO_TARGET_DIR or target/); with two or more, each scene's runs alternate between them,
so that a noisy shared machine weighs on all alike, and the table gets a column per binary.

The set is the one of crates/sahne-cli/tests/pov_samples.rs (read from that file, so the two
never disagree), from Debian's povray-examples (/usr/share/doc/povray/examples). Each scene is
rendered by `povray +W.. +H.. -D -A +WT2` and by `sahne render SCENE --width .. --height ..
--threads 2`, both without anti-aliasing, as fresh processes (parsing included) under
bench/timing.measure(); the table gives the median wall time of each and their ratio per
scene, and the totals over the set. Results: bench/work/pov-samples.md.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import timing  # noqa: E402

EXAMPLES = "/usr/share/doc/povray/examples"
SET_FILE = os.path.join(ROOT, "crates", "sahne-cli", "tests", "pov_samples.rs")


def scenes():
    text = open(SET_FILE).read()
    block = text[text.index("const SET"):]
    block = block[:block.index("];")]
    return re.findall(r'\(\s*"([^"]+)"', block)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--no-build", action="store_true")
    ap.add_argument("--only", default="", help="comma-separated words; keep scenes naming one")
    ap.add_argument("--sahne", action="append", default=[], help="a sahne binary (repeatable)")
    ap.add_argument("--no-povray", action="store_true", help="time Sahne alone")
    a = ap.parse_args()
    w, h = a.size.split("x")
    if not shutil.which("povray") or not os.path.isdir(EXAMPLES):
        sys.exit("POV-Ray and its examples are needed: apt-get install povray povray-examples")
    if not a.no_build:
        subprocess.run(["cargo", "build", "--release", "-q", "-p", "sahne-cli"], cwd=ROOT, check=True)
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
    binaries = a.sahne or [os.path.join(target, "release", "sahne")]
    words = [x for x in a.only.split(",") if x]
    if len(binaries) > 1:
        return compare(binaries, [n for n in scenes() if not words or any(x in n for x in words)], a, w, h)
    sahne = binaries[0]
    out_dir = os.path.join(HERE, "work", "pov-samples")
    os.makedirs(out_dir, exist_ok=True)
    rows = []
    for name in scenes():
        if words and not any(x in name for x in words):
            continue
        scene = os.path.join(EXAMPLES, name + ".pov")
        cwd = os.path.dirname(scene)
        slug = name.replace("/", "_")
        pov = timing.measure("pov-samples/%s/povray" % name, name, "povray", a.size, [
            "povray", "+W" + w, "+H" + h, "-D", "-A", "-GA", "+WT%d" % a.threads, "+L" + cwd,
            "+O" + os.path.join(out_dir, slug + ".pov.png"), "+I" + scene], cwd, runs=a.runs)
        ours = timing.measure("pov-samples/%s/sahne" % name, name, "sahne", a.size, [
            sahne, "render", scene, "--width", w, "--height", h, "--threads", str(a.threads),
            "--quiet", "-o", os.path.join(out_dir, slug + ".png")], cwd, runs=a.runs)
        med = lambda r, k: r["median"].get(k, float("nan"))
        rows.append((name, med(pov, "wall_s"), med(ours, "wall_s"), med(pov, "user_s"), med(ours, "user_s")))
    lines = ["| scene | POV-Ray 3.7 wall (s) | Sahne wall (s) | ratio | POV-Ray user (s) | Sahne user (s) |",
             "| --- | --- | --- | --- | --- | --- |"]
    for name, pw, sw, pu, su in rows:
        lines.append("| %s | %.3f | %.3f | %.1fx | %.3f | %.3f |" % (name, pw, sw, pw / sw if sw else float("nan"), pu, su))
    tot = [sum(r[i] for r in rows) for i in range(1, 5)]
    lines.append("| **total** | %.3f | %.3f | **%.1fx** | %.3f | %.3f (%.1fx) |"
                 % (tot[0], tot[1], tot[0] / tot[1], tot[2], tot[3], tot[2] / tot[3] if tot[3] else float("nan")))
    table = "\n".join(lines)
    print(table)
    with open(os.path.join(HERE, "work", "pov-samples.md"), "w") as f:
        f.write("%s, %d threads, no anti-aliasing, medians of %d runs (wall time per process)\n\n%s\n"
                % (a.size, a.threads, a.runs, table))


def compare(binaries, names, a, w, h):
    """Times each binary on each scene, alternating them run by run; prints medians of user
    (CPU) and wall time per binary, and their ratios to the first."""
    out_dir = os.path.join(HERE, "work", "pov-samples")
    os.makedirs(out_dir, exist_ok=True)
    head = "| scene | " + " | ".join("%s user (s) | wall (s)" % os.path.basename(b) for b in binaries)
    head += " | user ratio |"
    lines = [head, "|" + " --- |" * (2 * len(binaries) + 2)]
    totals = [[0.0, 0.0] for _ in binaries]
    for name in names:
        scene = os.path.join(EXAMPLES, name + ".pov")
        cwd = os.path.dirname(scene)
        runs = [[] for _ in binaries]
        for _ in range(a.runs):
            for i, b in enumerate(binaries):
                out = os.path.join(out_dir, "%s.%d.png" % (name.replace("/", "_"), i))
                r = timing.measure("pov-samples/%s/bin%d" % (name, i), name, "sahne%d" % i, a.size, [
                    b, "render", scene, "--width", w, "--height", h, "--threads", str(a.threads),
                    "--quiet", "-o", out], cwd, runs=1)
                runs[i].append((r["median"].get("user_s", float("nan")), r["median"].get("wall_s", float("nan"))))
        med = [(sorted(x[0] for x in r)[len(r) // 2], sorted(x[1] for x in r)[len(r) // 2]) for r in runs]
        for t, m in zip(totals, med):
            t[0] += m[0]
            t[1] += m[1]
        ratio = med[0][0] / med[-1][0] if med[-1][0] else float("nan")
        lines.append("| %s | %s | %.2fx |" % (name, " | ".join("%.3f | %.3f" % m for m in med), ratio))
    ratio = totals[0][0] / totals[-1][0] if totals[-1][0] else float("nan")
    lines.append("| **total** | %s | %.2fx |" % (" | ".join("%.3f | %.3f" % tuple(t) for t in totals), ratio))
    print("\n".join(lines))


if __name__ == "__main__":
    main()

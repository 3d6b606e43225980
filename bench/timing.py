"""The benchmark's timing harness: fresh processes under GNU time, medians, one results file.

measure() runs a command line `runs` times, each as a fresh process under `/usr/bin/time -v`,
and keeps each run's wall, user and system time and peak resident memory, the 1-min load average
just before it, and whatever the command itself reports on a line `PEERBENCH {json}` (in-process
timings). The medians of the runs go into bench/work/results/results.json, one record per key
(running a key again replaces it); each run's output is kept in bench/work/results/raw/.

Standard library only. The record format is the one of shared/peers/benchlib.py, so the files
of the two can be read alike.
"""
import json
import os
import re
import shlex
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
WORK = os.path.join(HERE, "work")
RESULTS = os.path.join(WORK, "results", "results.json")
RAW = os.path.join(WORK, "results", "raw")


def sanitize(text):
    """This machine's absolute paths stay out of the files left behind."""
    text = text.replace(os.path.realpath(sys.executable), "python3").replace(sys.executable, "python3")
    return text.replace(os.path.dirname(HERE), "<repo>").replace(os.path.expanduser("~"), "~")


def load_results():
    if os.path.exists(RESULTS):
        with open(RESULTS) as f:
            return json.load(f)
    return {}


def save_record(key, rec):
    res = load_results()
    res[key] = rec
    os.makedirs(os.path.dirname(RESULTS), exist_ok=True)
    tmp = RESULTS + ".tmp"
    with open(tmp, "w") as f:
        json.dump(res, f, indent=1, sort_keys=True)
    os.replace(tmp, RESULTS)


def parse_time_v(text):
    """The figures of GNU time's -v report: wall_s, user_s, sys_s, maxrss_mb, exit."""
    out = {}
    for line in text.splitlines():
        line = line.strip()
        key, _, val = line.rpartition(":")
        if line.startswith("User time (seconds):"):
            out["user_s"] = float(val)
        elif line.startswith("System time (seconds):"):
            out["sys_s"] = float(val)
        elif line.startswith("Maximum resident set size (kbytes):"):
            out["maxrss_mb"] = int(val) / 1024.0
        elif line.startswith("Elapsed (wall clock) time"):
            secs = 0.0
            for part in line.split("):", 1)[1].strip().split(":"):
                secs = secs * 60 + float(part)
            out["wall_s"] = secs
        elif line.startswith("Exit status:"):
            out["exit"] = int(val)
    return out


def loadavg():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def run_once(cmd, cwd, env=None, log_name="run", timeout=None):
    """One fresh process under /usr/bin/time -v; returns (figures, output). A failing command
    raises RuntimeError("command failed (STATUS): ...") with the tail of its output."""
    os.makedirs(RAW, exist_ok=True)
    tfile = os.path.join(RAW, log_name + ".time")
    load = loadavg()
    t0 = time.perf_counter()
    p = subprocess.run(["/usr/bin/time", "-v", "-o", tfile] + cmd, cwd=cwd, env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=timeout)
    wall = time.perf_counter() - t0
    with open(tfile) as f:
        ttext = sanitize(f.read())
    with open(tfile, "w") as f:
        f.write(ttext)
    with open(os.path.join(RAW, log_name + ".log"), "w") as f:
        f.write(sanitize(p.stdout))
    r = parse_time_v(ttext)
    r["wall_py_s"] = wall
    r["loadavg_before"] = load
    if p.returncode != 0:
        raise RuntimeError("command failed (%d): %s\n%s" % (p.returncode, " ".join(cmd), p.stdout[-3000:]))
    for line in p.stdout.splitlines():
        if line.startswith("PEERBENCH "):
            r.update(json.loads(line[len("PEERBENCH "):]))
    return r, p.stdout


def median_of(runs):
    """The median of every numeric figure that all runs have."""
    med = {}
    for k in runs[0]:
        vals = [r[k] for r in runs if isinstance(r.get(k), (int, float)) and not isinstance(r.get(k), bool)]
        if len(vals) == len(runs):
            med[k] = statistics.median(vals)
    return med


def measure(key, scene, peer, config, cmd, cwd, runs=3, parse=None, env=None, note="", extra=None):
    """Runs `cmd` (a list) `runs` times in `cwd`; parse(output) -> dict of more figures. Returns
    the record it stores under `key`: every run's figures and their medians."""
    results = []
    slug = re.sub(r"[^A-Za-z0-9_.-]+", "_", key)
    for i in range(runs):
        r, out = run_once(cmd, cwd, env=env, log_name="%s.run%d" % (slug, i))
        if parse:
            r.update(parse(out))
        results.append(r)
        print("  [%s] run %d: wall %.2fs user %.2fs rss %.0f MB%s" % (
            key, i + 1, r.get("wall_s", -1), r.get("user_s", -1), r.get("maxrss_mb", -1),
            "".join(" %s=%.4g" % (k, v) for k, v in r.items()
                    if k.endswith(("render_s", "render1_s", "render2_s", "mrays")) and isinstance(v, (int, float)))),
              flush=True)
    rec = {"scene": scene, "peer": peer, "config": config,
           "cmd": sanitize(" ".join(shlex.quote(c) for c in cmd)), "cwd": sanitize(cwd), "runs": results,
           "median": median_of(results), "n_runs": len(results), "note": note,
           "when": time.strftime("%Y-%m-%d %H:%M")}
    if extra:
        rec.update(extra)
    save_record(key, rec)
    return rec

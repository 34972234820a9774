#!/usr/bin/env python3
"""Simulator speed against a software builder (issue 4's benchmark).

Builds one scene (default: the original Stanford Dragon from ../shared/scenes)
with Embree's one-thread binned-SAH builder, bvhsim's plain-C++ reference
builder, and the hardware model (--builder hw) at each fidelity level, each in
its own process, and prints host seconds, peak host memory and the ratios to
Embree as a markdown table, with the issue's targets (transaction level within
5x of Embree, detailed within 100x, every run under 1 GiB).

Usage: scripts/bench_speed.py [SCENE] [--build DIR] [--repeats N]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd):
    """Runs cmd; returns (stdout, peak RSS in bytes) of that process alone."""
    with tempfile.TemporaryFile() as out:
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.PIPE)
        _, status, usage = os.wait4(proc.pid, 0)
        err = proc.stderr.read().decode()
        proc.returncode = os.waitstatus_to_exitcode(status)
        if proc.returncode != 0:
            sys.exit(f"bench_speed: {' '.join(cmd)} failed ({proc.returncode}):\n{err}")
        out.seek(0)
        return out.read().decode(), usage.ru_maxrss * 1024  # ru_maxrss is in KiB on Linux


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene", nargs="?", default=os.path.join(ROOT, "..", "shared", "scenes", "stanford_dragon_871k.glb"))
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--repeats", type=int, default=1, help="runs of each builder; the fastest counts")
    a = ap.parse_args()
    if not os.path.exists(a.scene):
        sys.exit(f"bench_speed: {a.scene}: no such scene")
    bvhsim = os.path.join(a.build, "platform", "bvhsim")
    embree = os.path.join(a.build, "tests", "bench", "bench_embree")
    for exe in (bvhsim, embree):
        if not os.path.exists(exe):
            sys.exit(f"bench_speed: {exe} not built (run scripts/build.sh)")

    rows = []
    best = None
    for _ in range(a.repeats):
        out, rss = run([embree, a.scene, "1"])
        secs = float(out.split("embree_seconds")[1].split()[0])
        best = (secs, rss) if best is None or secs < best[0] else best
    rows.append(("Embree rtcBuildBVH, 1 thread", best[0], best[1], None))
    for label, args in (("bvhsim reference builder", ["--builder", "reference"]),
                        ("hardware model, transaction level", ["--builder", "hw", "--fidelity", "transaction"]),
                        ("hardware model, detailed level", ["--builder", "hw", "--fidelity", "detailed"])):
        best = None
        for _ in range(a.repeats):
            with tempfile.NamedTemporaryFile(suffix=".json") as js:
                _, rss = run([bvhsim, a.scene, "--no-sweep", "--json", js.name] + args)
                rep = json.load(open(js.name))
            secs = rep["host_build_seconds"]
            cycles = rep["hardware"][0]["cycles"] if "hardware" in rep else None
            best = (secs, rss, cycles) if best is None or secs < best[0] else best
        rows.append((label, best[0], best[1], best[2]))

    base = rows[0][1]
    print(f"Scene: {os.path.basename(a.scene)}\n")
    print("| builder | host s | x Embree | peak host MiB | simulated cycles |")
    print("|---|---:|---:|---:|---:|")
    for label, secs, rss, cycles in rows:
        print(f"| {label} | {secs:.2f} | {secs / base:.1f} | {rss / 2**20:.0f} | {cycles if cycles else ''} |")
    tx, det = rows[2], rows[3]
    print()
    print(f"transaction level within 5x of Embree: {'yes' if tx[1] <= 5 * base else 'no'} ({tx[1] / base:.1f}x)")
    print(f"detailed level within 100x of Embree: {'yes' if det[1] <= 100 * base else 'no'} ({det[1] / base:.1f}x)")
    print(f"every run under 1 GiB: {'yes' if max(r[2] for r in rows) < 2**30 else 'no'}")
    if tx[3] and det[3]:
        print(f"transaction-level cycle error vs detailed: {100.0 * (tx[3] - det[3]) / det[3]:+.2f} %")


if __name__ == "__main__":
    main()

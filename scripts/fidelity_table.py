#!/usr/bin/env python3
"""The transaction level's cycle error against the detailed level, per scene.

Runs `bvhsim SCENE --fidelity both --no-sweep --no-traversal --json` for every
scene given (default: every built-in scene and the small shared scenes), with
the whole builder (--builder hw) and, where the scene fits one subtree builder
(with --buffer-capacity raised to hold it, up to 65536), the subtree builder
alone (--builder subtree). Prints a markdown table of both levels' cycles and
the error, and the range over the scenes; the README's fidelity paragraph
quotes it.

Usage: scripts/fidelity_table.py [SCENE ...] [--build DIR] [--frames N]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import bvhsim_common  # noqa: E402

SHARED = bvhsim_common.SCENES_DIR
# Small shared scenes (a detailed-level run of each takes seconds, not minutes).
SMALL_SHARED = ["legocar_tinybvh.glb", "suzanne_tinybvh.glb", "head_tinybvh.glb", "unity_bvharticle.glb",
                "dragon_lowres_bvharticle.glb", "bigben_bvharticle.glb", "armadillo_bvharticle_30k.glb"]
MAX_BUFFER = 65536  # subtree.buffer_capacity's upper bound (README "Ranges")
PU = 4              # the standard instantiation's partitioning units


def bvhsim(build, scene, args):
    """Runs bvhsim; returns its JSON report."""
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "r.json")
        cmd = [os.path.join(build, "platform", "bvhsim"), scene, "--fidelity", "both", "--no-sweep",
               "--json", path] + args
        p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if p.returncode != 0:
            sys.exit(f"fidelity_table: {' '.join(cmd)} failed ({p.returncode}): {p.stderr.strip()}")
        with open(path) as f:
            return json.load(f)


def levels(report):
    """(transaction cycles, detailed cycles) of a --fidelity both report."""
    by = {h["fidelity"]: h["cycles"] for h in report["hardware"]}
    return by["transaction"], by["detailed"]


def error(t, d):
    return 100.0 * (t - d) / d if d else 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenes", nargs="*")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--frames", type=int, default=1, help="frames of the whole builder (every frame is compared)")
    a = ap.parse_args()
    scenes = [bvhsim_common.scene_argument(x) for x in a.scenes]  # names as in every script
    for x in scenes:
        if bvhsim_common.missing_scene(x):
            sys.exit(f"fidelity_table: scene {x}: {bvhsim_common.missing_scene(x)}")
    if not scenes:
        out = subprocess.run([os.path.join(a.build, "platform", "bvhsim"), "--list-scenes"], capture_output=True,
                             text=True, check=True).stdout
        # A parametrised generator (`scan:N`) is not one scene; its fixed sizes are listed on their own.
        scenes = [line.split()[0] for line in out.splitlines() if line.strip() and ":" not in line.split()[0]]
        scenes += [os.path.join(SHARED, s) for s in SMALL_SHARED if os.path.exists(os.path.join(SHARED, s))]
    print("| scene | triangles | hw transaction | hw detailed | hw error | subtree transaction | subtree detailed |"
          " subtree error |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    hw_errors, sub_errors = [], []
    for s in scenes:
        name = os.path.basename(s)
        print(f"fidelity_table: {name}", file=sys.stderr, flush=True)
        hw_args = ["--no-traversal"] if a.frames == 1 else ["--frames", str(a.frames)]
        r = bvhsim(a.build, s, hw_args)
        tris = r["triangles"]
        t, d = levels(r)
        frame_errors = [f["error_percent"] for f in r["hardware"][0]["frames"] if "error_percent" in f]
        hw_errors += frame_errors or [error(t, d)]
        hw = f"{t} | {d} | {error(t, d):+.2f} %"
        if len(frame_errors) > 1:
            hw += " (frames " + ", ".join(f"{e:+.2f}" for e in frame_errors) + ")"
        sub = "| | "
        buffer = max(2048, -(-tris // PU))
        if buffer <= MAX_BUFFER:
            st, sd = levels(bvhsim(a.build, s, ["--builder", "subtree", "--buffer-capacity", str(buffer)]))
            sub_errors.append(error(st, sd))
            sub = f"{st} | {sd} | {error(st, sd):+.2f} %"
        print(f"| {name} | {tris} | {hw} | {sub} |", flush=True)
    if hw_errors:
        print(f"\nwhole builder: {min(hw_errors):+.2f} % to {max(hw_errors):+.2f} % over {len(hw_errors)} builds")
    if sub_errors:
        print(f"subtree builder alone: {min(sub_errors):+.2f} % to {max(sub_errors):+.2f} % over {len(sub_errors)} scenes")


if __name__ == "__main__":
    main()

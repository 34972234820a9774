#!/usr/bin/env python3
"""The two DRAM timing models side by side (issue 8, item 1).

Runs `bvhsim --fidelity transaction` on the standard configuration for each
scene with dram.model "simple" and "ddr", each in its own process, and prints
a markdown table: cycles, ms, MB, the process's CPU seconds, and per
channel the bus busy share (DRAM cycles) and, for the DDR model, the row-hit
rate and the refreshes.

A SCENE is named as in every script (scripts/bvhsim_common.py): a built-in
name, a .glb/.gltf name in --scenes DIR (../shared/scenes), or a path.

Usage: scripts/bench_dram.py [SCENE ...] [--build DIR] [--scenes DIR]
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

DEFAULT = ["legocar_tinybvh.glb", "cloth", "stk_ravenbridge_mansion.glb", "stanford_dragon_871k.glb"]


def run(bvhsim, scene, model, tmp):
    cfg = os.path.join(tmp, model + ".json")
    with open(cfg, "w") as f:
        json.dump({"dram": {"model": model}}, f)
    out = os.path.join(tmp, "report.json")
    cmd = [bvhsim, scene, "--config", cfg, "--fidelity", "transaction", "--no-sweep", "--no-traversal", "--json", out]
    # The process's own CPU time, which a busy machine distorts less than wall time.
    with tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err)
        _, status, usage = os.wait4(proc.pid, 0)
        if os.waitstatus_to_exitcode(status) != 0:
            err.seek(0)
            sys.exit(f"bench_dram: {' '.join(cmd)} failed:\n{err.read().decode()}")
    with open(out) as f:
        return json.load(f), usage.ru_utime + usage.ru_stime


def level(report):
    """The first (reported) level of the hardware model."""
    return report["hardware"][0]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenes_list", nargs="*", default=DEFAULT, metavar="SCENE")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--scenes", default=bvhsim_common.SCENES_DIR, help="where .glb/.gltf names are found")
    a = ap.parse_args()
    bvhsim = os.path.join(a.build, "platform", "bvhsim")
    scenes = []
    for scene in a.scenes_list:
        arg = bvhsim_common.scene_argument(scene, a.scenes)
        problem = bvhsim_common.missing_scene(arg)
        if problem:
            sys.exit(f"bench_dram: scene {scene}: {problem}")
        scenes.append(arg)
    print("| scene | dram.model | cycles | ms | MB | host CPU s | busy % per channel | row hits % per channel | refreshes |")
    print("|---|---|---:|---:|---:|---:|---|---|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for scene in scenes:
            for model in ("simple", "ddr"):
                report, cpu = run(bvhsim, scene, model, tmp)
                r = level(report)
                chans = r["dram"]["channels"]
                busy = " / ".join(f"{100 * c['utilisation']:.1f}" for c in chans)
                hits, refreshes = "-", "-"
                if model == "ddr":
                    def rate(k):
                        n = k["row_hits"] + k["row_misses"] + k["row_conflicts"]
                        return f"{100 * k['row_hits'] / n:.1f}" if n else "-"
                    hits = " / ".join(rate(c["commands"]) for c in chans)
                    refreshes = str(sum(c["commands"]["refreshes"] for c in chans))
                mb = (r["dram"]["bytes_read"] + r["dram"]["bytes_written"]) / 1e6
                print(f"| {os.path.basename(scene)} | {model} | {r['cycles']} | {r['milliseconds']:.2f} | {mb:.1f} | "
                      f"{cpu:.2f} | {busy} | {hits} | {refreshes} |", flush=True)


if __name__ == "__main__":
    main()

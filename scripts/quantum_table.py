#!/usr/bin/python3
"""The transaction level's error against the detailed level, and its host time,
against the builder's quantum (issue 20).

The detailed level is the reference: its DRAM channels serve requests in
simulated-time order (models/memory/time_order.h), so no quantum moves it. The
transaction level serves them in arrival order and lets the upper builder's
partitioning units run up to `upper.quantum_cycles` ahead of simulation time:
its error is measured here, not assumed.

Prints two markdown tables (and writes them to OUT/quantum_table.md):
  1. every shared and built-in scene at the default quantum: both levels'
     cycles, the error, and the worst scene (`--fidelity both`, one run per
     scene);
  2. the ladder: for each --ladder scene, the transaction level at
     upper.quantum_cycles 1, 16, 128, 1024 and 4096 (error and host seconds of
     the level's build) beside the detailed level's host seconds.

Usage: scripts/quantum_table.py [--scenes DIR] [--build DIR] [--out DIR]
                                [--ladder SCENE ...] [--no-all] [--jobs N]
Scenes are shared .glb names (found in --scenes) or built-in names.
"""
import argparse
import concurrent.futures as cf
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
QUANTA = [1, 16, 128, 1024, 4096]
DEFAULT_LADDER = ["legocar_tinybvh.glb", "nefertiti_ajc.glb", "cloth", "stk_ravenbridge_mansion.glb"]


def bvhsim(build, scene, fidelity, quantum=None):
    """One run without traversal or sweep; returns the report's hardware levels by name."""
    with tempfile.TemporaryDirectory(prefix="quantum_table.") as d:
        out = os.path.join(d, "r.json")
        cmd = [os.path.join(build, "platform", "bvhsim"), scene, "--fidelity", fidelity, "--no-sweep",
               "--no-traversal", "--json", out]
        if quantum is not None:
            cfg = os.path.join(d, "c.json")
            with open(cfg, "w") as f:
                json.dump({"upper": {"quantum_cycles": quantum}}, f)
            cmd += ["--config", cfg]
        p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                           env=dict(os.environ, BVHSIM_PROGRESS="0"))
        if p.returncode != 0:
            sys.exit(f"quantum_table: {' '.join(cmd)} failed ({p.returncode}): {p.stderr.strip()[-400:]}")
        with open(out) as f:
            return {h["fidelity"]: h for h in json.load(f)["hardware"]}


def builtins(build):
    """The built-in scenes (`--list-scenes`), less the parametrised `scan:N`."""
    out = subprocess.run([os.path.join(build, "platform", "bvhsim"), "--list-scenes"], check=True,
                         capture_output=True, text=True).stdout
    return [line.split()[0] for line in out.splitlines() if line.strip() and ":" not in line.split()[0]]


def err(tl, detailed):
    return 100.0 * (tl - detailed) / detailed


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenes", default=os.path.join(ROOT, "..", "shared", "scenes"))
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "quantum_table"))
    ap.add_argument("--ladder", nargs="*", default=DEFAULT_LADDER)
    ap.add_argument("--no-all", action="store_true", help="only the ladder, not every shared scene")
    ap.add_argument("--jobs", type=int, default=1,
                    help="runs at once (1 by default: host seconds are part of the result)")
    a = ap.parse_args()
    if not os.path.isdir(a.scenes):
        sys.exit(f"quantum_table: {a.scenes}: no such scene folder")

    def path(scene):
        return os.path.join(a.scenes, scene) if scene.endswith(".glb") else scene

    pool = cf.ThreadPoolExecutor(max_workers=a.jobs)
    every = [] if a.no_all else sorted(n for n in os.listdir(a.scenes) if n.endswith(".glb")) + builtins(a.build)
    ladder = [s for s in a.ladder if not s.endswith(".glb") or os.path.exists(path(s))]
    jobs = {("all", s): pool.submit(bvhsim, a.build, path(s), "both") for s in every}
    for s in ladder:
        jobs[("detailed", s)] = pool.submit(bvhsim, a.build, path(s), "detailed")
        for q in QUANTA:
            jobs[("tl", s, q)] = pool.submit(bvhsim, a.build, path(s), "transaction", q)
    done = 0
    for _ in cf.as_completed(jobs.values()):
        done += 1
        print(f"quantum_table: {done}/{len(jobs)} runs", file=sys.stderr, flush=True)

    out = []
    if every:
        out += ["## The transaction level against the detailed level, every scene (the default upper.quantum_cycles)",
                "", "| scene | transaction cycles | detailed cycles | error |", "|---|---:|---:|---:|"]
        worst = None
        for s in every:
            r = jobs[("all", s)].result()
            t, d = r["transaction"]["cycles"], r["detailed"]["cycles"]
            e = err(t, d)
            if worst is None or abs(e) > abs(worst[1]):
                worst = (s, e)
            out.append(f"| {s} | {t} | {d} | {e:+.3f} % |")
        out += ["", f"Worst: {worst[0]}, {worst[1]:+.3f} % ({len(every)} scenes).", ""]
        print(f"quantum_table: worst {worst[0]} {worst[1]:+.3f} %", file=sys.stderr)
    if ladder:
        out += ["## Error and host time against upper.quantum_cycles (transaction level; the detailed level beside)",
                "", "| scene | detailed cycles | detailed host s | " +
                " | ".join(f"q {q}: error, host s" for q in QUANTA) + " |",
                "|---|---:|---:|" + "---:|" * len(QUANTA)]
        for s in ladder:
            d = jobs[("detailed", s)].result()["detailed"]
            cells = []
            for q in QUANTA:
                t = jobs[("tl", s, q)].result()["transaction"]
                cells.append(f"{err(t['cycles'], d['cycles']):+.2f} %, {t['host_seconds']:.2f}")
            out.append(f"| {s} | {d['cycles']} | {d['host_seconds']:.2f} | " + " | ".join(cells) + " |")
    md = "\n".join(out) + "\n"
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "quantum_table.md"), "w") as f:
        f.write(md)
    print(md)


if __name__ == "__main__":
    main()

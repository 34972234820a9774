#!/usr/bin/python3
"""Reproduce the paper's Table 1, Table 2 and Fig. 3 on our scenes.

Runs bvhsim (hardware model, standard instantiation, transaction level) on the
scenes that stand in for the paper's (../shared/scenes/README.md) and prints
markdown tables with the paper's figures beside ours, and writes a PNG of the
Fig. 3 scaling and of Table 1.

Usage: scripts/paper_tables.py [--scenes DIR] [--build DIR] [--out DIR]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Paper Table 1 (ms, MB) and Table 2 (% of sweep); our stand-in for each scene.
TABLE1 = [("Toasters (11k)", "legocar_tinybvh.glb", 1.0, 2.0),
          ("Cloth (92k)", "cloth", 3.0, 25.0),
          ("Conference (282k)", "stk_ravenbridge_mansion.glb", 11.0, 120.0),
          ("Dragon (871k)", "stanford_dragon_871k.glb", 30.0, 380.0)]
TABLE2 = [("Toasters", "legocar_tinybvh.glb", 99), ("Cloth", "cloth", 101),
          ("Conference", "stk_ravenbridge_mansion.glb", 114), ("Armadillo", "cgal_armadillo.glb", 101),
          ("Dragon", "stanford_dragon_871k.glb", 101)]
FIG3_SCALES = [1, 2, 4]  # subtree builders = RAM pairs, as in the paper's Fig. 3


def bvhsim(build, scene, *args):
    with tempfile.NamedTemporaryFile(suffix=".json") as js:
        cmd = [os.path.join(build, "platform", "bvhsim"), scene, "--fidelity", "transaction", "--no-traversal",
               "--json", js.name, *args]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"paper_tables: {' '.join(cmd)} failed:\n{r.stderr}")
        return json.load(open(js.name))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", default=os.path.join(ROOT, "..", "shared", "scenes"))
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "paper"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)

    def path(s):
        return os.path.join(a.scenes, s) if s.endswith(".glb") else s

    runs = {}
    for _, s, *_ in TABLE1 + TABLE2:
        if s in runs:
            continue
        if s.endswith(".glb") and not os.path.exists(path(s)):
            print(f"(skipping {s}: not in {a.scenes})", file=sys.stderr)
            continue
        runs[s] = bvhsim(a.build, path(s))

    lines = ["## Table 1: build time and DRAM traffic (standard instantiation, 500 MHz)", "",
             "| paper scene | our scene | triangles | paper ms | our ms | diff | paper MB | our MB | diff |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    t1 = []
    for name, s, ms, mb in TABLE1:
        if s not in runs:
            continue
        h = runs[s]["hardware"][0]
        our_ms, our_mb = h["milliseconds"], (h["dram"]["bytes_read"] + h["dram"]["bytes_written"]) / 1e6
        t1.append((name, ms, our_ms, mb, our_mb))
        lines.append(f"| {name} | {s} | {runs[s]['triangles']} | {ms:g} | {our_ms:.2f} | {100 * (our_ms - ms) / ms:+.0f} % "
                     f"| {mb:g} | {our_mb:.1f} | {100 * (our_mb - mb) / mb:+.0f} % |")
    lines += ["", "## Table 2: SAH cost as % of a full sweep build", "",
              "| paper scene | our scene | paper | ours |", "|---|---|---:|---:|"]
    for name, s, pct in TABLE2:
        if s in runs and "sah_percent_of_sweep" in runs[s]:
            lines.append(f"| {name} | {s} | {pct} % | {runs[s]['sah_percent_of_sweep']:.1f} % |")

    # Fig. 3: Cloth build time with 1, 2, 4 subtree builders and RAM pairs.
    fig3 = []
    for k in FIG3_SCALES:
        h = bvhsim(a.build, "cloth", "--builders", str(k), "--pairs", str(k), "--no-sweep")["hardware"][0]
        fig3.append((k, h["milliseconds"]))
    lines += ["", "## Fig. 3: scaling on the Cloth (subtree builders = RAM pairs)", "",
              "| builders and pairs | ms | speed-up |", "|---:|---:|---:|"]
    for k, ms in fig3:
        lines.append(f"| {k} | {ms:.3f} | {fig3[0][1] / ms:.2f}x |")
    md = "\n".join(lines) + "\n"
    open(os.path.join(a.out, "paper_tables.md"), "w").write(md)
    print(md)

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4))
    xs = range(len(t1))
    ax1.bar([x - 0.2 for x in xs], [r[1] for r in t1], 0.4, label="paper")
    ax1.bar([x + 0.2 for x in xs], [r[2] for r in t1], 0.4, label="bvhsim")
    ax1.set_xticks(list(xs), [r[0] for r in t1], rotation=15)
    ax1.set_ylabel("build time (ms)")
    ax1.set_title("Table 1: build time")
    ax1.legend()
    ax2.plot([k for k, _ in fig3], [fig3[0][1] / ms for _, ms in fig3], "o-", label="bvhsim")
    ax2.plot(FIG3_SCALES, FIG3_SCALES, "--", color="grey", label="linear")
    ax2.set_xlabel("subtree builders = RAM pairs")
    ax2.set_ylabel("speed-up over 1")
    ax2.set_title("Fig. 3: scaling on the Cloth")
    ax2.legend()
    fig.tight_layout()
    png = os.path.join(a.out, "paper_tables.png")
    fig.savefig(png, dpi=100)
    print(png)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Reproduce the paper's Table 1, Table 2 and Fig. 3 on our scenes.

Runs bvhsim (hardware model, standard instantiation, transaction level) on the
scenes that stand in for the paper's (../shared/scenes/README.md) and prints
markdown tables with the paper's figures beside ours, and writes a PNG of
Table 1 (build time and DRAM traffic, log scales), Table 2 (SAH cost) and the
Fig. 3 scaling (the paper states only "very close to linear": the linear ideal
is drawn as its reference). A progress line on stderr names each run.

Usage: scripts/paper_tables.py [--scenes DIR] [--build DIR] [--out DIR]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import bvhsim_common  # noqa: E402

MIB = 1024 * 1024  # the paper's MB read as binary (platform/report/paper_comparison.h)

TABLE_ORDER = ["Toasters", "Cloth", "Conference", "Armadillo", "Dragon"]


def paper_tables():
    """Table 1 [(label, our scene, ms, MB)] and Table 2 [(name, our scene, %)]
    from ../shared/paper/paper_figures.json and the one stand-in map."""
    paper, standin = bvhsim_common.load_paper(), bvhsim_common.standin_map()
    t1s, t2s = paper["table1_build"]["scenes"], paper["table2_sah_percent_of_sweep"]["ours"]
    t1 = [(bvhsim_common.paper_label(n, paper), standin[n], t1s[n]["hardware_ms"], t1s[n]["hardware_mb"])
          for n in TABLE_ORDER if n in t1s and n in standin]
    t2 = [(n, standin[n], t2s[n]) for n in TABLE_ORDER if n in t2s and n in standin]
    return t1, t2


FIG3_SCALES = [1, 2, 4]  # subtree builders = RAM pairs, as in the paper's Fig. 3


class ProgressLine:
    """One line on stderr, redrawn per run: which run of how many, and the time so far."""

    def __init__(self, total):
        self.total, self.done, self.t0 = total, 0, time.monotonic()
        self.tty = sys.stderr.isatty()

    def start(self, what):
        self.done += 1
        msg = f"paper_tables: run {self.done} of {self.total}: {what} ({time.monotonic() - self.t0:.0f} s so far)"
        # On a terminal the line is redrawn in place; in a log, one line per run.
        print(("\r\033[K" if self.tty else "") + msg, end="" if self.tty else "\n", file=sys.stderr, flush=True)

    def finish(self):
        if self.tty:
            print("\r\033[K", end="", file=sys.stderr, flush=True)
        print(f"paper_tables: {self.done} runs in {time.monotonic() - self.t0:.0f} s", file=sys.stderr)


def bvhsim(build, scene, *args):
    with tempfile.NamedTemporaryFile(suffix=".json") as js:
        cmd = [os.path.join(build, "platform", "bvhsim"), scene, "--fidelity", "transaction", "--no-traversal",
               "--json", js.name, *args]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"paper_tables: {' '.join(cmd)} failed:\n{r.stderr}")
        return json.load(open(js.name))


def paired_bars(ax, labels, paper, ours, ylabel, title, log):
    xs = range(len(labels))
    ax.bar([x - 0.2 for x in xs], paper, 0.4, label="paper")
    ax.bar([x + 0.2 for x in xs], ours, 0.4, label="bvhsim")
    ax.set_xticks(list(xs), labels, rotation=15)
    if log:  # the scenes span 80x: on a linear axis the small ones vanish
        ax.set_yscale("log")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend()


def plot(t1, t2, fig3):
    """Table 1 (time and DRAM traffic, log scale), Table 2 (SAH) and Fig. 3 in one PNG."""
    fig, ((ax1, ax2), (ax3, ax4)) = plt.subplots(2, 2, figsize=(12, 8))
    names = [r[0] for r in t1]
    paired_bars(ax1, names, [r[1] for r in t1], [r[2] for r in t1], "build time (ms, log scale)",
                "Table 1: build time", log=True)
    paired_bars(ax2, names, [r[3] for r in t1], [r[4] for r in t1], "DRAM traffic (MiB, log scale)",
                "Table 1: DRAM traffic", log=True)
    paired_bars(ax3, [r[0] for r in t2], [r[1] for r in t2], [r[2] for r in t2], "SAH cost (% of sweep)",
                "Table 2: SAH cost vs a full sweep build", log=False)
    lows = [min(r[1], r[2]) for r in t2] or [100]
    ax3.set_ylim(min(90, min(lows) - 5), max(120, max(max(r[1], r[2]) for r in t2) + 5) if t2 else 120)
    ax3.axhline(100, color="grey", lw=0.8)
    # Fig. 3: the paper gives no numbers, only "very close to linear within this
    # range" (§4.3); its reference is the linear ideal, drawn as the paper's points.
    ax4.plot(FIG3_SCALES, FIG3_SCALES, "s--", color="tab:blue", label="paper: \"very close to linear\" (ideal)")
    ax4.plot([k for k, _ in fig3], [fig3[0][1] / ms for _, ms in fig3], "o-", color="tab:orange", label="bvhsim")
    ax4.set_xticks(FIG3_SCALES)
    ax4.set_xlabel("subtree builders = RAM pairs")
    ax4.set_ylabel("speed-up over 1")
    ax4.set_title("Fig. 3: scaling on the Cloth")
    ax4.legend()
    fig.tight_layout()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", default=os.path.join(ROOT, "..", "shared", "scenes"))
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "paper"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    TABLE1, TABLE2 = paper_tables()

    def path(s):
        return bvhsim_common.scene_argument(s, a.scenes)

    scenes = []
    for _, s, *_ in TABLE1 + TABLE2:
        if s in scenes:
            continue
        if bvhsim_common.missing_scene(path(s)):
            print(f"(skipping {s}: not in {a.scenes})", file=sys.stderr)
            continue
        scenes.append(s)
    progress = ProgressLine(len(scenes) + len(FIG3_SCALES))
    runs = {}
    for s in scenes:
        progress.start(s)
        runs[s] = bvhsim(a.build, path(s))

    lines = ["## Table 1: build time and DRAM traffic (standard instantiation, 500 MHz)", "",
             "MB: the paper's figure read as MiB (2^20 bytes), the one unit of every comparison with it "
             "(platform/report/paper_comparison.h says why); ours in MiB.", "",
             "| paper scene | our scene | triangles | paper ms | our ms | diff | paper MB | our MiB | diff |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    t1 = []
    for name, s, ms, mb in TABLE1:
        if s not in runs:
            continue
        h = runs[s]["hardware"][0]
        our_ms, our_mb = h["milliseconds"], (h["dram"]["bytes_read"] + h["dram"]["bytes_written"]) / MIB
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
        progress.start(f"cloth, S = R = {k}")
        h = bvhsim(a.build, "cloth", "--builders", str(k), "--pairs", str(k), "--no-sweep")["hardware"][0]
        fig3.append((k, h["milliseconds"]))
    lines += ["", "## Fig. 3: scaling on the Cloth (subtree builders = RAM pairs)", "",
              "| builders and pairs | ms | speed-up |", "|---:|---:|---:|"]
    for k, ms in fig3:
        lines.append(f"| {k} | {ms:.3f} | {fig3[0][1] / ms:.2f}x |")
    progress.finish()
    md = "\n".join(lines) + "\n"
    open(os.path.join(a.out, "paper_tables.md"), "w").write(md)
    print(md)

    t2 = [(name, pct, runs[s]["sah_percent_of_sweep"]) for name, s, pct in TABLE2
          if s in runs and "sah_percent_of_sweep" in runs[s]]
    plot(t1, t2, fig3)
    png = os.path.join(a.out, "paper_tables.png")
    plt.savefig(png, dpi=100)
    print(png)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Plot an animation's per-frame figures from a bvhsim run.

Reads the frame series of `bvhsim SCENE --animation A ... --json FILE` (the
"frames" block) or the frames.csv of `--trace DIR`, and writes a PNG of two
panels against the frame: the build's milliseconds (START to interrupt), and
the SAH cost of the rebuilt tree beside frame 1's tree refitted to the frame
(frames are numbered from 1, as bvhsim numbers them).

Usage: scripts/plot_frames.py (RUN.json | DIR/frames.csv) [-o OUT.png] [--title T]
"""
import argparse
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402


def read_series(path):
    """[{frame, ms, sah, refit_sah, ...}] from a run's JSON or a frames.csv."""
    try:
        if path.endswith(".csv"):
            with open(path, newline="") as f:
                rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
        else:
            with open(path) as f:
                rows = json.load(f)["frames"]["series"]
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"plot_frames.py: {path}: cannot read a frame series ({e.__class__.__name__}: {e})")
    for key in ("frame", "ms", "sah", "refit_sah"):
        if not rows or key not in rows[0]:
            sys.exit(f"plot_frames.py: {path}: no '{key}' column in the frame series")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("series", help="bvhsim --json output or a --trace folder's frames.csv")
    ap.add_argument("-o", "--out", default="frames.png")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    rows = read_series(a.series)
    frames = [r["frame"] for r in rows]
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    top.plot(frames, [r["ms"] for r in rows], marker=".", label="rebuild on the unit")
    top.set_ylabel("build ms (START to interrupt)")
    top.set_ylim(bottom=0)
    top.legend(loc="lower right")
    bottom.plot(frames, [r["sah"] for r in rows], marker=".", label="rebuilt every frame")
    bottom.plot(frames, [r["refit_sah"] for r in rows], marker=".", label="frame 1's tree refitted")
    bottom.set_ylabel("SAH cost")
    bottom.set_xlabel("frame")
    bottom.legend(loc="upper left")
    if a.title:
        top.set_title(a.title)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(a.out)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Print the README's cost tables: area, energy and power from bvhsim's JSON.

Runs bvhsim (hardware model, transaction level, no sweep, no traversal) and
prints markdown: the Dragon's energy breakdown for the standard and the
scaled-down (platform/configs/scaled_down.json) instantiations, area and
energy as P, T, S and R change (on the Cloth), and the measured ratio of
off-chip to on-chip energy per byte beside the paper's claim (§4.6.3).

Scenes are named as in every script (scripts/bvhsim_common.py): the Dragon is
stanford_dragon_871k.glb in --scenes DIR (../shared/scenes); --scaling-scene
is a built-in name, a .glb name in that folder or a path. A progress line on
stderr counts the runs. The markdown printed is also written to
OUT/cost_tables.md (--out, default build/cost_tables; `--out docs/generated`
puts it where scripts/readme_sections.py reads the README's generated
sections from).

Usage: scripts/cost_tables.py [--scenes DIR] [--build DIR] [--scaling-scene SCENE] [--out DIR]
"""
import argparse
import contextlib
import io
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import bvhsim_common  # noqa: E402

DRAGON = "stanford_dragon_871k.glb"
# (option, values; the standard value first)
SCALING = [("--pu", "P", [4, 2, 8]), ("--threads", "T", [8, 4, 16]), ("--builders", "S", [2, 1, 4]),
           ("--pairs", "R", [2, 1, 4])]


_RUNS = {}
# A line on stderr per run (redrawn on a terminal): the runs take 80 s or more.
# Two Dragon runs, then the scaling scene: the standard run once, every other value once.
PROGRESS = bvhsim_common.ProgressLine("cost_tables", total=2 + 1 + sum(len(v) - 1 for _, _, v in SCALING))


def bvhsim(build, scene, *args):
    key = (scene, *args)
    if key not in _RUNS:
        _RUNS[key] = _run(build, scene, *args)
        PROGRESS.step(f"runs done (last: {' '.join([os.path.basename(scene), *args])})")
    return _RUNS[key]


def _run(build, scene, *args):
    with tempfile.NamedTemporaryFile(suffix=".json") as js:
        cmd = [os.path.join(build, "platform", "bvhsim"), scene, "--fidelity", "transaction", "--no-sweep",
               "--no-traversal", "--json", js.name, *args]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"cost_tables: {' '.join(cmd)} failed:\n{r.stderr}")
        return json.load(open(js.name))


def cost(doc):
    return doc["hardware"][0]["cost"]


def breakdown(name, doc):
    c, h = cost(doc), doc["hardware"][0]
    e = c["energy_mj"]
    rows = [("partitioning units", e["units"]["partitioning_unit"]), ("binning units", e["units"]["binning_units"]),
            ("SAH calculators", e["units"]["sah_calculator"]),
            ("upper builder's units", e["units"]["upper_partitioning_unit"] + e["units"]["upper_binning_units"]
             + e["units"]["upper_sah_calculator"]),
            ("primitive buffers", e["primitive_buffers"]), ("DRAM activates", e["dram"]["activate"]),
            ("DRAM read bursts", e["dram"]["read"]), ("DRAM write bursts", e["dram"]["write"]),
            ("DRAM refresh", e["dram"]["refresh"]), ("DRAM background", e["dram"]["background"]),
            ("leakage", e["leakage"])]
    print(f"{name}: {h['milliseconds']:.2f} ms, area {c['area_mm2']['total']:.2f} mm2, "
          f"{e['total']:.2f} mJ, {c['average_power_w']:.2f} W, {c['nj_per_triangle']:.1f} nJ per triangle\n")
    print("| part | mJ | % |")
    print("|---|---:|---:|")
    for label, mj in rows:
        print(f"| {label} | {mj:.3f} | {100.0 * mj / e['total']:.1f} |")
    print(f"| total | {e['total']:.3f} | 100.0 |\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", default=bvhsim_common.SCENES_DIR)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--scaling-scene", default="cloth")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "cost_tables"),
                    help="folder for cost_tables.md (the markdown printed)")
    a = ap.parse_args()
    dragon = bvhsim_common.scene_argument(DRAGON, a.scenes)
    scaling = bvhsim_common.scene_argument(a.scaling_scene, a.scenes)
    for scene in (dragon, scaling):
        problem = bvhsim_common.missing_scene(scene)
        if problem:
            sys.exit(f"cost_tables: {problem} (--scenes DIR, --scaling-scene)")

    md = io.StringIO()
    with contextlib.redirect_stdout(md):
        tables(a, dragon, scaling)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "cost_tables.md"), "w") as f:
        f.write(md.getvalue())
    sys.stdout.write(md.getvalue())


def tables(a, dragon, scaling):
    """The tables, printed."""
    std = bvhsim(a.build, dragon)
    small = bvhsim(a.build, dragon, "--config", os.path.join(ROOT, "platform", "configs", "scaled_down.json"))
    print("### Energy of one Dragon build (871,414 triangles)\n")
    breakdown("Standard instantiation (R 2, S 2, P 4, T 8, 500 MHz)", std)
    breakdown("Scaled-down instantiation of §4.6.3 (R 1, S 1, 250 MHz)", small)

    print(f"### Area and energy as the instantiation changes ({a.scaling_scene}; one parameter at a time)\n")
    print("| parameter | area mm2 | ms | energy mJ | of it DRAM mJ | W | nJ per triangle |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for opt, label, values in SCALING:
        for v in values:
            d = bvhsim(a.build, scaling, *([] if v == values[0] else [opt, str(v)]))
            c, h = cost(d), d["hardware"][0]
            print(f"| {label} = {v}{' (standard)' if v == values[0] else ''} | {c['area_mm2']['total']:.2f} | "
                  f"{h['milliseconds']:.2f} | {c['energy_mj']['total']:.3f} | {c['energy_mj']['dram']['total']:.3f} | "
                  f"{c['average_power_w']:.2f} | {c['nj_per_triangle']:.1f} |")

    p = cost(std)["pj_per_byte"]
    print("\n### Off-chip against on-chip access energy (Dragon, standard)\n")
    print("| per byte | pJ | x a primitive-buffer byte |")
    print("|---|---:|---:|")
    print(f"| primitive buffer (216-bit word of a 54 KB SRAM) | {p['primitive_buffer']:.1f} | 1 |")
    print(f"| DRAM, activates and bursts only | {p['dram_accesses_only']:.1f} | "
          f"{p['dram_accesses_only'] / p['primitive_buffer']:.0f} |")
    print(f"| DRAM, with refresh and background over the build | {p['dram']:.1f} | "
          f"{p['dram'] / p['primitive_buffer']:.0f} |")
    PROGRESS.finish()
    print("\nThe paper (§4.6.3, after Dally 2011): DRAM access is \"around two orders of magnitude more expensive "
          "than accessing a local buffer\".")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""The model beside the paper's cycle-accurate RTL, and how its timing depends
on each parameter.

For the standard instantiation (platform/configs/standard.json) at the
detailed level (the reference: its DRAM serves requests in simulated-time
order, so no simulation knob moves it; `--fidelity transaction` for the
faster level), prints in markdown:
  - Table 1 (build ms and DRAM MB per scene), Table 2 (SAH % of sweep) and
    Fig. 3 (Cloth speed-up with S = R = 1, 2, 4) beside the model's figures,
    with the signed error and the units;
  - every parameter of the configuration that can change the build, each
    with its kind (stated by the paper, from a standard, fitted, our
    assumption, or a simulation knob) and source, as the program describes
    them (bvhsim --print-parameters, from models/parameters/parameters.def;
    `--parameters` prints that table alone, running no simulation);
  - a sensitivity table: each parameter at half and one and a half times its
    value (other values for enumerations and tied DDR3 timings), and the
    change in ms on the cloth (--sensitivity-scenes Cloth,Dragon adds the Dragon);
and writes build/calibration/calibration.png (paper against model).

--fit redoes the fit of the fitted parameters on the Dragon and the cloth only
(the other scenes are held out) and prints every candidate's error.

The paper's MB are taken as binary (MiB): the paper calls 192 bits x 500 MHz =
12.0e9 B/s "just over 11 GB/s" (11.18 GiB/s), and its Dragon footprint of
"about 40MB" for 2x the scene is 41.8e6 B = 39.9 MiB with 24-byte records.
MiB is the one unit of every comparison with the paper's MB (the summary,
the JSON's paper_comparison, paper_tables.py, this script, the README).

A progress line on stderr counts the runs (redrawn on a terminal, a line per
run otherwise).

Usage: scripts/calibrate.py [--scenes DIR] [--build DIR] [--out DIR] [--jobs N]
                            [--no-sensitivity] [--sensitivity-scenes A,B] [--fit] [--parameters]
"""
import argparse
import concurrent.futures as cf
import copy
import itertools
import json
import os
import subprocess
import sys
import tempfile
import threading

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import bvhsim_common  # noqa: E402

MIB = 1024 * 1024

# The paper's scenes and our stand-ins: the one map (platform/report/paper_standins.json).
STANDIN = bvhsim_common.standin_map()
FIT_SCENES = ["Dragon", "Cloth"]  # the fit set; the others are held out

# Every parameter of the configuration that can change the build, each with
# its kind and source: read from the program (bvhsim --print-parameters, made
# from models/parameters/parameters.def, the one place they are described), in its
# order, less EXCLUDED. Kinds (parameters/parameter_table.h):
#   paper       stated by the paper (section given)
#   standard    from a named standard or data sheet (JESD79-3F DDR3-1066F at tCK 2 ns)
#   fitted      fitted by --fit on the Dragon and the cloth
#   assumption  ours: the paper gives no value; the reason is next to the default
#   simulation  a simulation-accuracy knob, not hardware
#   knob        a choice of the run (what runs, what is written): all EXCLUDED
# The test scripts.calibrate_lists_every_parameter_with_its_kind holds the
# kinds to the comments next to each default.


def parameters(build):
    """[(key, kind, source)] of every parameter that can change the build, as
    the program describes them (bvhsim --print-parameters)."""
    rows = bvhsim_common.print_parameters(build, "calibrate")
    knobs = [p["key"] for p in rows if p["kind"] == "knob" and p["key"] not in EXCLUDED]
    if knobs:
        sys.exit(f"calibrate: {', '.join(knobs)}: of kind knob but not in EXCLUDED (say why it is not swept)")
    return [(p["key"], p["kind"], p["source"]) for p in rows if p["key"] not in EXCLUDED]


# The configuration's keys that do not change the build, and why.
EXCLUDED = {
    "builder": "which builder runs (calibration runs the whole hardware model)",
    "fidelity": "the simulation level (calibration runs the detailed level, --fidelity to choose)",
    "scene.max_triangles": "an input guard",
    "trace.window_cycles": "a trace dump's window",
    "cost.tech_nm": "the cost model's technology node (area and energy; no cycle or byte depends on it)",
    "traversal.enabled": "the traversal stub after the build (calibration runs without it)",
    "traversal.camera_rays": "as above", "traversal.random_rays": "as above",
    "traversal.check_every": "as above", "traversal.seed": "as above", "traversal.quantum_cycles": "as above",
    "platform.cpu": "what drives the builder (calibration runs the host stub; the CPU's timing is in riscv_core.h)",
}
# Sensitivity variants where half and one and a half times the value are not
# both valid or meaningful: enumerations, a choice of channel, timings that
# the DDR3 rules tie to others (dram_timing.cpp: tRAS <= tRC - tRP, tCCD >= BL/2).
VARIANTS = {
    "subtree.spawn_policy": ["refill"],
    "upper.pair_split": ["contiguous"],
    "dram.model": ["simple"],
    "upper.prim_record_bytes": [28],
    "upper.tree_channel": [0, 3],
    "upper.handoff_threshold": [4096, 2048],
    "dram.ddr.tras": [10],
    "dram.ddr.trc": [39],
    "dram.ddr.trp": [4],
    "dram.ddr.tccd": [5, 6],
    "dram.ddr.burst_length": [4],
    "dram.ddr.columns": [512, 2048],
    "dram.ddr.banks": [4, 16],
}
FITTED = {"subtree.control_datapath_bits": [16, 32, 64, 128, 256], "upper.read_ahead_bursts": [1, 2, 4, 8]}
SENSITIVITY_SCENES = ["Cloth"]  # --sensitivity-scenes Cloth,Dragon adds the Dragon (about 35 min more)


def variants(key, value):
    """The values a sensitivity row tries for `key`: VARIANTS, or half and one
    and a half times the value (whole numbers stay whole and move by at least 1)."""
    if key in VARIANTS:
        return VARIANTS[key]
    if isinstance(value, float):
        return [value * 0.5, value * 1.5]
    out = []
    for f in (0.5, 1.5):
        nv = max(1, round(value * f))
        if nv == value:
            nv = value + (1 if f > 1 else -1)
        if nv >= 1 and nv != value and nv not in out:
            out.append(nv)
    return out


def load_paper():
    return bvhsim_common.load_paper()


def get(cfg, key):
    node = cfg
    for k in key.split("."):
        node = node[k]
    return node


def put(cfg, key, value):
    node = cfg
    *head, last = key.split(".")
    for k in head:
        node = node[k]
    node[last] = value


def bvhsim(build, scene, cfg, sweep=False, fidelity="detailed"):
    """One run at `fidelity`; returns the JSON report."""
    with tempfile.TemporaryDirectory() as d:
        cpath, jpath = os.path.join(d, "config.json"), os.path.join(d, "out.json")
        json.dump(cfg, open(cpath, "w"))
        cmd = [os.path.join(build, "platform", "bvhsim"), scene, "--config", cpath, "--fidelity", fidelity,
               "--no-traversal", "--json", jpath] + ([] if sweep else ["--no-sweep"])
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stderr}")
        return json.load(open(jpath))


def figures(report):
    h = report["hardware"][0]
    total = h["dram"]["bytes_read"] + h["dram"]["bytes_written"]
    return {"ms": h["milliseconds"], "bytes": total, "sah": report.get("sah_percent_of_sweep")}


def err(ours, paper):
    return 100.0 * (ours - paper) / paper


class Runner:
    def __init__(self, build, scenes, jobs, fidelity="detailed"):
        self.build, self.scenes_dir, self.pool = build, scenes, cf.ThreadPoolExecutor(max_workers=jobs)
        self.fidelity = fidelity
        self.progress = bvhsim_common.ProgressLine("calibrate")
        self.lock = threading.Lock()

    def path(self, scene):
        return bvhsim_common.scene_argument(scene, self.scenes_dir)

    def have(self, scene):
        return bvhsim_common.missing_scene(self.path(scene)) is None

    def submit(self, scene, cfg, sweep=False, what=""):
        self.progress.total = (self.progress.total or 0) + 1

        def job():
            out = bvhsim(self.build, self.path(scene), cfg, sweep, self.fidelity)
            with self.lock:
                self.progress.step(f"runs done (last: {scene}{', ' + what if what else ''})")
            return out

        return self.pool.submit(job)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", default=os.path.join(ROOT, "..", "shared", "scenes"))
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "calibration"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--no-sensitivity", action="store_true", help="skip the sensitivity table")
    ap.add_argument("--fit", action="store_true", help="redo the fit of the fitted parameters")
    ap.add_argument("--fidelity", choices=["detailed", "transaction"], default="detailed",
                    help="the simulation level of every run (detailed: the reference, by default)")
    ap.add_argument("--sensitivity-scenes", default=",".join(SENSITIVITY_SCENES),
                    help="paper scenes of the sensitivity table (default Cloth; Cloth,Dragon for both)")
    ap.add_argument("--parameters", action="store_true",
                    help="print the parameter table (key, value, kind, source, sensitivity values) and exit")
    a = ap.parse_args()
    std = json.load(open(os.path.join(ROOT, "platform", "configs", "standard.json")))
    params = parameters(a.build)
    if a.parameters:
        print("\n".join(parameter_table(params, std, with_variants=True)))
        return
    sens_scenes = [x.strip() for x in a.sensitivity_scenes.split(",") if x.strip()]
    for x in sens_scenes:
        if x not in STANDIN:
            sys.exit(f"calibrate: --sensitivity-scenes {x}: not one of the paper's scenes ({', '.join(STANDIN)})")
    paper = load_paper()
    run = Runner(a.build, a.scenes, a.jobs, a.fidelity)
    t1 = paper["table1_build"]["scenes"]
    out = []

    # Table 1 and Table 2 on the standard instantiation.
    table_scenes = [s for s in ["Toasters", "Cloth", "Conference", "Dragon", "Armadillo"] if run.have(STANDIN[s])]
    base = {s: run.submit(STANDIN[s], std, sweep=True) for s in table_scenes}
    fig3 = {}
    for k in (1, 2, 4):
        c = copy.deepcopy(std)
        put(c, "upper.subtree_builders", k)
        put(c, "upper.ram_pairs", k)
        fig3[k] = run.submit("cloth", c)
    sens = {}
    if not a.no_sensitivity:
        for key, _, _ in params:
            for nv in variants(key, get(std, key)):
                c = copy.deepcopy(std)
                put(c, key, nv)
                for s in sens_scenes:
                    if run.have(STANDIN[s]):
                        sens[(key, nv, s)] = run.submit(STANDIN[s], c, what=f"{key} {nv}")
    fits = {}
    if a.fit:
        keys = list(FITTED)
        for values in itertools.product(*(FITTED[k] for k in keys)):
            c = copy.deepcopy(std)
            for k, v in zip(keys, values):
                put(c, k, v)
            for s in table_scenes:
                if s in t1:
                    fits[(values, s)] = run.submit(STANDIN[s], c)

    base = {s: figures(f.result()) for s, f in base.items()}
    out += [f"## Table 1: build time and DRAM traffic (standard instantiation, {a.fidelity} level)", "",
            "MB: the paper's figure read as MiB (2^20 bytes), the one unit of every comparison with it "
            "(see the docstring); ours in MiB. Toasters is the paper's outlier, held out and never fitted: "
            "an independent traffic model of this builder (Viitanen et al., MergeTree, ACM TOG 36(5) 2017, "
            "Table II) also gets about 1 MB where the paper prints 2, and 379 MB for the Dragon.", "",
            "| paper scene | our scene | paper ms | our ms | error | paper MB | our MiB | error |",
            "|---|---|---:|---:|---:|---:|---:|---:|"]
    rows = []
    for s in table_scenes:
        if s not in t1:
            continue
        p, m = t1[s], base[s]
        mib = m["bytes"] / MIB
        held = "" if s in FIT_SCENES else " (held out, the paper's outlier)" if s == "Toasters" else " (held out)"
        rows.append((s, p["hardware_ms"], m["ms"], p["hardware_mb"], mib))
        out.append(f"| {s}{held} | {STANDIN[s]} | {p['hardware_ms']:g} | {m['ms']:.2f} | {err(m['ms'], p['hardware_ms']):+.1f} % "
                   f"| {p['hardware_mb']:g} | {mib:.1f} | {err(mib, p['hardware_mb']):+.1f} % |")
    t2 = paper["table2_sah_percent_of_sweep"]["ours"]
    out += ["", "## Table 2: SAH cost as % of a full sweep build", "",
            "| paper scene | our scene | paper % | our % | difference (points) |", "|---|---|---:|---:|---:|"]
    for s in table_scenes:
        if s in t2 and base[s]["sah"] is not None:
            out.append(f"| {s} | {STANDIN[s]} | {t2[s]} | {base[s]['sah']:.1f} | {base[s]['sah'] - t2[s]:+.1f} |")
    f3 = {k: f.result()["hardware"][0]["milliseconds"] for k, f in fig3.items()}
    out += ["", "## Fig. 3: Cloth, S = R = 1, 2, 4", "",
            "The paper gives no numbers, only \"very close to linear\": its reference is the linear speed-up.", "",
            "| S = R | our ms | speed-up | linear | error vs linear |", "|---:|---:|---:|---:|---:|"]
    for k, ms in f3.items():
        sp = f3[1] / ms
        out.append(f"| {k} | {ms:.3f} | {sp:.2f}x | {k}x | {err(sp, k):+.1f} % |")
    out += ["", "## Parameters", ""] + parameter_table(params, std)
    if sens:
        out += ["", "## Sensitivity: each parameter at other values (change in ms against the standard run)", "",
                "Numbers at half and one and a half times the default; enumerations and values the DDR3 rules "
                "tie to others at the values given (`VARIANTS` in scripts/calibrate.py).", "",
                "| key | standard | " + " | ".join(f"{s}: value, change in ms" for s in sens_scenes) + " |",
                "|---|---:|" + "---|" * len(sens_scenes)]
        for key, _, _ in params:
            cells = []
            for s in sens_scenes:
                parts = []
                for nv in variants(key, get(std, key)):
                    fut = sens.get((key, nv, s))
                    if fut is None or s not in base:
                        continue
                    try:
                        d = figures(fut.result())["ms"] - base[s]["ms"]
                        parts.append(f"{nv}: {d:+.3f}")
                    except RuntimeError as e:
                        last = str(e).strip().splitlines()[-1] if str(e).strip() else "failed"
                        parts.append(f"{nv}: refused ({last[:80]})")
                cells.append("; ".join(parts))
            out.append(f"| `{key}` | {get(std, key)} | " + " | ".join(cells) + " |")
    if fits:
        keys = list(FITTED)
        out += ["", "## Fit of " + ", ".join(f"`{k}`" for k in keys) + " (time error; fitted on " +
                " and ".join(FIT_SCENES) + ", the others held out)", "",
                "| " + " | ".join(keys) + " | " + " | ".join(f"{s} ms error" for s in table_scenes if s in t1) +
                " | fit score (RMS of the fit scenes) |",
                "|" + "---:|" * (len(keys) + len([s for s in table_scenes if s in t1]) + 1)]
        best = None
        for values in itertools.product(*(FITTED[k] for k in keys)):
            errs = {s: err(figures(fits[(values, s)].result())["ms"], t1[s]["hardware_ms"])
                    for s in table_scenes if (values, s) in fits}
            score = (sum(errs[s] ** 2 for s in FIT_SCENES if s in errs) / len(FIT_SCENES)) ** 0.5
            if best is None or score < best[0]:
                best = (score, values)
            out.append("| " + " | ".join(str(v) for v in values) + " | " +
                       " | ".join(f"{errs[s]:+.1f} %" for s in table_scenes if s in errs) + f" | {score:.1f} |")
        out += ["", "Best: " + ", ".join(f"`{k}` = {v}" for k, v in zip(keys, best[1])) + f" (RMS {best[0]:.1f} %)"]
    run.progress.finish()
    md = "\n".join(out) + "\n"
    os.makedirs(a.out, exist_ok=True)
    open(os.path.join(a.out, "calibration.md"), "w").write(md)
    print(md)
    plot(os.path.join(a.out, "calibration.png"), rows, f3)


def parameter_table(params, std, with_variants=False):
    """The parameters in markdown: key, standard value, kind, source (and the sensitivity values)."""
    head = "| key | value | kind | source |" + (" sensitivity values |" if with_variants else "")
    rows = [head, "|---|---:|---|---|" + ("---|" if with_variants else "")]
    for key, kind, src in params:
        extra = (" " + ", ".join(str(v) for v in variants(key, get(std, key))) + " |") if with_variants else ""
        rows.append(f"| `{key}` | {get(std, key)} | {kind} | {src} |" + extra)
    return rows


def flatten(cfg, prefix=""):
    for k, v in cfg.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            yield from flatten(v, key + ".")
        else:
            yield key


def plot(png, rows, f3):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(14, 4))
    xs = range(len(rows))
    for ax, (pi, mi, label) in ((ax1, (1, 2, "build time (ms)")), (ax2, (3, 4, "DRAM traffic (MiB)"))):
        ax.bar([x - 0.2 for x in xs], [r[pi] for r in rows], 0.4, label="paper (RTL)")
        ax.bar([x + 0.2 for x in xs], [r[mi] for r in rows], 0.4, label="bvhsim")
        ax.set_xticks(list(xs), [r[0] for r in rows])
        ax.set_yscale("log")
        ax.set_ylabel(label)
        ax.legend()
    ax1.set_title("Table 1: time")
    ax2.set_title("Table 1: traffic")
    ks = sorted(f3)
    ax3.plot(ks, [f3[1] / f3[k] for k in ks], "o-", label="bvhsim")
    ax3.plot(ks, ks, "--", color="grey", label="linear (the paper: 'very close to linear')")
    ax3.set_xlabel("subtree builders = RAM pairs")
    ax3.set_ylabel("speed-up over 1")
    ax3.set_title("Fig. 3: Cloth")
    ax3.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    print(png)


if __name__ == "__main__":
    main()

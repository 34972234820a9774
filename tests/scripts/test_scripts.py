#!/usr/bin/python3
"""The scripts of scripts/ other than the sweep, against the real bvhsim.

Run by ctest (tests/scripts/CMakeLists.txt), one test case per ctest test:
    BVHSIM_BUILD=build /usr/bin/python3 tests/scripts/test_scripts.py Scripts.test_...
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.abspath(os.environ.get("BVHSIM_BUILD", os.path.join(ROOT, "build")))
BVHSIM = os.path.join(BUILD, "platform", "bvhsim")
PYTHON = "/usr/bin/python3"
SCRIPTS = os.path.join(ROOT, "scripts")
DEFAULT_GLB = os.path.join(ROOT, "scenes", "data", "default.glb")

sys.path.insert(0, SCRIPTS)
import bvhsim_common  # noqa: E402
import calibrate  # noqa: E402
import plot_bandwidth  # noqa: E402
from sweep import flatten  # noqa: E402  (the grid's own: {"a": {"b": 1}} -> {"a.b": 1})




def nest(key, value):
    out = {}
    d = out
    *head, last = key.split(".")
    for k in head:
        d = d.setdefault(k, {})
    d[last] = value
    return out


class Scripts(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="test-scripts-")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def run_script(self, name, *args, cwd=None, timeout=300):
        return subprocess.run([PYTHON, os.path.join(SCRIPTS, name), *args], capture_output=True, text=True,
                              cwd=cwd or self.dir, timeout=timeout,
                              env=dict(os.environ, SC_COPYRIGHT_MESSAGE="DISABLE"))

    def bvhsim(self, *args):
        p = subprocess.run([BVHSIM, *args], capture_output=True, text=True, timeout=300)
        self.assertEqual(p.returncode, 0, p.stderr)
        return p

    def print_config(self):
        return flatten(json.loads(self.bvhsim("--print-config").stdout))

    # --- issue 21, item 6: calibrate.py's parameters ------------------------------------

    def test_calibrate_lists_every_parameter_with_its_kind(self):
        keys = self.print_config()
        params = calibrate.parameters(BUILD)
        listed = [k for k, _, _ in params]
        self.assertEqual(len(listed), len(set(listed)), "a parameter listed twice")
        self.assertFalse(set(listed) & set(calibrate.EXCLUDED))
        # Every key of the configuration is a parameter or excluded with a reason, and no other.
        self.assertEqual(set(listed) | set(calibrate.EXCLUDED), set(keys))
        kinds = {"paper", "standard", "fitted", "assumption", "simulation"}
        for key, kind, source in params:
            self.assertIn(kind, kinds, key)
            self.assertTrue(source, key)
        # The kind is the one the comment next to the default gives.
        for key, kind, _ in params:
            said = self.comment_kind(key)
            if said:
                self.assertEqual(kind, said, f"{key}: its default's comment says {said}")
        self.assertEqual(set(calibrate.FITTED), {k for k, kind, _ in params if kind == "fitted"})
        # --parameters prints a row for each, with bvhsim's own default.
        p = self.run_script("calibrate.py", "--parameters", "--build", BUILD)
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = {m.group(1): m.group(2) for m in re.finditer(r"^\| `([^`]+)` \| ([^|]+) \|", p.stdout, re.M)}
        self.assertEqual(set(rows), set(listed))
        for k in listed:
            self.assertEqual(rows[k].strip(), str(keys[k]), k)

    def test_calibrate_table_is_the_programs(self):
        # Issue 23 item 2: calibrate.py's kinds and sources are the program's
        # (bvhsim --print-parameters), row for row, in its order; the printed
        # table quotes them as they are.
        rows = json.loads(self.bvhsim("--print-parameters").stdout)
        self.assertEqual([r["key"] for r in rows], list(dict.fromkeys(r["key"] for r in rows)), "a key twice")
        self.assertEqual({r["key"] for r in rows}, set(self.print_config()))
        ours = [(r["key"], r["kind"], r["source"]) for r in rows if r["key"] not in calibrate.EXCLUDED]
        self.assertEqual(calibrate.parameters(BUILD), ours)
        p = self.run_script("calibrate.py", "--parameters", "--build", BUILD)
        self.assertEqual(p.returncode, 0, p.stderr)
        printed = re.findall(r"^\| `([^`]+)` \| [^|]+ \| ([^|]+) \| (.+?) \| [^|]* \|$", p.stdout, re.M)
        self.assertEqual([(k, kind.strip(), src.strip()) for k, kind, src in printed], ours)
        # Every excluded key says why; a knob (a choice of the run) is never swept.
        self.assertTrue(all(calibrate.EXCLUDED.values()))
        self.assertFalse([r["key"] for r in rows if r["kind"] == "knob" and r["key"] not in calibrate.EXCLUDED])
        # Without the program, calibrate.py says so and stops (no table of its own to fall back on).
        p = self.run_script("calibrate.py", "--parameters", "--build", os.path.join(self.dir, "nothing"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("cannot run", p.stderr)
        self.assertEqual(p.stdout, "")

    def test_calibrate_sensitivity_values_are_valid_configurations(self):
        # A sensitivity row for every parameter: each value is one bvhsim accepts
        # for that key (and takes as given), and not the default.
        keys = self.print_config()
        for key, _, _ in calibrate.parameters(BUILD):
            values = calibrate.variants(key, keys[key])
            self.assertTrue(values, key)
            for v in values:
                self.assertNotEqual(v, keys[key], key)
                cfg = os.path.join(self.dir, "v.json")
                with open(cfg, "w") as f:
                    json.dump(nest(key, v), f)
                p = subprocess.run([BVHSIM, "--config", cfg, "--print-config"], capture_output=True, text=True,
                                   timeout=60)
                self.assertEqual(p.returncode, 0, f"{key} = {v}: {p.stderr}")
                self.assertEqual(flatten(json.loads(p.stdout))[key], v, key)

    HEADERS = {"build": "models/core/build_params.h", "subtree": "models/params/subtree_config.h",
               "upper": "models/params/hw_config.h", "dram": "models/memory/dram_timing.h"}

    def comment_kind(self, key):
        """What the comment block at a key's default says it is: Assumption,
        FITTED, a simulation knob; None when it says none of these."""
        header = os.path.join(ROOT, self.HEADERS[key.split(".")[0]])
        field = key.split(".")[-1]
        with open(header) as f:
            lines = f.read().splitlines()
        for i, line in enumerate(lines):
            if re.search(rf"^\s*[\w:<>]+\s+{field}\s*=", line):
                block = [line]
                j = i - 1
                while j >= 0 and lines[j].strip().startswith("//"):
                    block.insert(0, lines[j])
                    j -= 1
                k = i
                while ";" not in lines[k]:
                    k += 1
                    block.append(lines[k])
                text = " ".join(x.strip().lstrip("/").strip() for x in block)
                if "FITTED" in text:
                    return "fitted"
                if "simulation-accuracy knob" in text:
                    return "simulation"
                if "Assumption" in text:
                    return "assumption"
                return None
        self.fail(f"{key}: no default for {field} in {header}")

    # --- issue 21, item 21: scenes by name, progress lines -------------------------------

    def test_bench_dram_finds_scenes_by_name(self):
        if not os.path.exists(os.path.join(bvhsim_common.SCENES_DIR, "legocar_tinybvh.glb")):
            self.skipTest("no ../shared/scenes/legocar_tinybvh.glb")
        p = self.run_script("bench_dram.py", "legocar_tinybvh.glb", "--build", BUILD)
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = [r for r in p.stdout.splitlines() if r.startswith("| legocar_tinybvh.glb |")]
        self.assertEqual([r.split("|")[2].strip() for r in rows], ["simple", "ddr"])
        out = os.path.join(self.dir, "r.json")
        self.bvhsim(os.path.join(bvhsim_common.SCENES_DIR, "legocar_tinybvh.glb"), "--fidelity", "transaction",
                    "--no-sweep", "--no-traversal", "--json", out)
        with open(out) as f:
            cycles = json.load(f)["hardware"][0]["cycles"]
        self.assertEqual(int(rows[1].split("|")[3]), cycles)
        p = self.run_script("bench_dram.py", "no_such_scene.glb", "--build", BUILD)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("scene no_such_scene.glb: " + os.path.join(os.path.abspath(bvhsim_common.SCENES_DIR),
                                                                  "no_such_scene.glb") + " does not exist", p.stderr)
        self.assertNotIn("Traceback", p.stderr)

    def test_scene_names_are_found_one_way(self):
        d = bvhsim_common.SCENES_DIR
        self.assertEqual(bvhsim_common.scene_argument("cloth"), "cloth")
        self.assertEqual(bvhsim_common.scene_argument("scan:10k"), "scan:10k")
        self.assertEqual(bvhsim_common.scene_argument("x.glb"), os.path.abspath(os.path.join(d, "x.glb")))
        self.assertEqual(bvhsim_common.scene_argument("x.gltf", "/s"), "/s/x.gltf")
        self.assertEqual(bvhsim_common.scene_argument("a/x.glb", "/s", "/g"), "/g/a/x.glb")
        self.assertEqual(bvhsim_common.scene_argument("/abs/x.glb", "/s", "/g"), "/abs/x.glb")
        with self.assertRaises(ValueError):
            bvhsim_common.scene_argument(123)

    def test_cost_tables_shows_progress_on_stderr(self):
        # Small stand-ins for the Dragon and the scaling scene: the runs are what is counted.
        scenes = os.path.join(self.dir, "scenes")
        os.makedirs(scenes)
        os.symlink(DEFAULT_GLB, os.path.join(scenes, "stanford_dragon_871k.glb"))
        out = os.path.join(self.dir, "cost_out")
        p = self.run_script("cost_tables.py", "--build", BUILD, "--scenes", scenes, "--scaling-scene", "default",
                            "--out", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        # The markdown printed is the file written (what a README generated section copies).
        with open(os.path.join(out, "cost_tables.md")) as f:
            self.assertEqual(f.read(), p.stdout)
        steps = re.findall(r"^cost_tables: (\d+)/(\d+) runs done \(last: ([^)]*)\)", p.stderr, re.M)
        self.assertEqual([int(k) for k, _, _ in steps], list(range(1, 12)))
        self.assertEqual({int(n) for _, n, _ in steps}, {11})
        self.assertIn("stanford_dragon_871k.glb", steps[0][2])
        self.assertIn("default --pu 2", [w for _, _, w in steps][3])
        self.assertIn("cost_tables: 11 run(s) in", p.stderr)
        self.assertIn("| P = 4 (standard) |", p.stdout)

    def test_calibrate_shows_progress_on_stderr(self):
        # No shared scenes and no sensitivity table: the cloth's four runs.
        empty = os.path.join(self.dir, "none")
        os.makedirs(empty)
        p = self.run_script("calibrate.py", "--build", BUILD, "--scenes", empty, "--no-sensitivity",
                            "--fidelity", "transaction", "--out", os.path.join(self.dir, "cal"), "--jobs", "2")
        self.assertEqual(p.returncode, 0, p.stderr)
        steps = re.findall(r"^calibrate: (\d+)/(\d+) runs done", p.stderr, re.M)
        self.assertEqual(sorted(int(k) for k, _ in steps), [1, 2, 3, 4])
        self.assertEqual({int(n) for _, n in steps}, {4})
        self.assertIn("| Cloth | cloth |", p.stdout)

    # --- issue 21, item 7: the paper's figures once ---------------------------------------

    def test_paper_figures_are_read_from_the_shared_file(self):
        with open(bvhsim_common.PAPER_FIGURES) as f:
            paper = json.load(f)
        import paper_tables
        t1, t2 = paper_tables.paper_tables()
        standin = bvhsim_common.standin_map()
        self.assertEqual({r[0].split(" (")[0] for r in t1}, set(paper["table1_build"]["scenes"]))
        for label, scene, ms, mb in t1:
            name = label.split(" (")[0]
            self.assertEqual(scene, standin[name])
            self.assertEqual(ms, paper["table1_build"]["scenes"][name]["hardware_ms"])
            self.assertEqual(mb, paper["table1_build"]["scenes"][name]["hardware_mb"])
        for name, scene, pct in t2:
            self.assertEqual(pct, paper["table2_sah_percent_of_sweep"]["ours"][name])
        self.assertEqual(calibrate.STANDIN, standin)
        # bvhsim's own comparison line: the same figures for the same stand-in.
        lego = os.path.join(bvhsim_common.SCENES_DIR, standin["Toasters"])
        if os.path.exists(lego):
            out = os.path.join(self.dir, "r.json")
            self.bvhsim(lego, "--fidelity", "transaction", "--no-sweep", "--no-traversal", "--json", out)
            with open(out) as f:
                report = json.load(f)
            pc = report["paper_comparison"]
            row = paper["table1_build"]["scenes"]["Toasters"]
            self.assertEqual((pc["paper_ms"], pc["paper_megabytes"]), (row["hardware_ms"], row["hardware_mb"]))
            # One unit for the paper's MB (issue 20 item 6): MiB, labelled, as calibrate.py and paper_tables.py.
            dram = report["hardware"][0]["dram"]
            self.assertAlmostEqual(pc["megabytes"], (dram["bytes_read"] + dram["bytes_written"]) / 2**20)
            self.assertIn("MiB", pc["megabytes_unit"])
            self.assertEqual(calibrate.MIB, 2**20)
            self.assertEqual(paper_tables.MIB, 2**20)
        # No script keeps a copy of the figures or of the map.
        for name in ("calibrate.py", "paper_tables.py", "cost_tables.py", "bench_dram.py"):
            with open(os.path.join(SCRIPTS, name)) as f:
                text = f.read()
            self.assertNotIn('"Conference": "stk_ravenbridge_mansion.glb"', text, name)
            self.assertNotIn("380.0", text, name)

    # --- issue 21, item 22: the bandwidth plot ---------------------------------------------

    def trace(self, *args):
        d = os.path.join(self.dir, "trace")
        self.bvhsim("--fidelity", "transaction", "--no-sweep", "--frames", "3", "--trace", d, "--trace-window", "500",
                    "--json", os.path.join(self.dir, "t.json"), *args)
        with open(os.path.join(self.dir, "t.json")) as f:
            return d, json.load(f)

    def test_bandwidth_plot_leaves_out_an_initiator_and_crops_to_the_builds(self):
        d, report = self.trace()
        series, window, ns = plot_bandwidth.read_bandwidth(os.path.join(d, "bandwidth.csv"))
        self.assertEqual(window, 500)
        channels = len(series)
        tx = os.path.join(d, "transactions.csv")
        # Summed anew from transactions.csv, the windows are bvhsim's bandwidth.csv exactly.
        mine = plot_bandwidth.windows_from_transactions(tx, window, channels)
        with open(os.path.join(d, "bandwidth.csv")) as f:
            theirs = {}
            for r in csv.DictReader(f):
                theirs.setdefault(int(r["window_start_cycle"]) // window, [[0, 0] for _ in range(channels)])[
                    int(r["channel"])] = [int(r["read_bytes"]), int(r["write_bytes"])]
        self.assertEqual(mine, theirs)
        # Without the traversal: its bytes (as the report counts them) are gone, nothing else.
        without = plot_bandwidth.windows_from_transactions(tx, window, channels, ["traversal"])
        total = sum(b for v in mine.values() for ch in v for b in ch)
        left = sum(b for v in without.values() for ch in v for b in ch)
        trav = [i for i in report["hardware"][0]["dram"]["platform_initiators"] if i["name"] == "traversal_stub"][0]
        self.assertGreater(trav["bytes_read"], 0)
        self.assertEqual(total - left, trav["bytes_read"] + trav["bytes_written"])
        # Cropped to the builds: only windows within a build, builds one after another.
        spans = plot_bandwidth.build_spans(d)
        frames = [f for f, _, _ in spans]
        self.assertEqual(len(frames), 3)  # --frames 3: three builds, in order
        self.assertEqual(frames, sorted(frames))
        w_us = window * ns * 1e-3
        cropped, markers, length = plot_bandwidth.crop_to_builds(series, spans, w_us)
        self.assertEqual([f for f, _ in markers], frames)
        self.assertAlmostEqual(length, sum(t1 - t0 + w_us for _, t0, t1 in spans), places=6)
        for ch, (t, _, _) in cropped.items():
            self.assertTrue(all(0 <= x < length for x in t))
            kept = sum(1 for x in series[ch][0] if any(x < t1 and x + w_us > t0 for _, t0, t1 in spans))
            self.assertEqual(len(t), kept)
        # The command with both options, and names refused by name.
        png = os.path.join(self.dir, "bw.png")
        p = self.run_script("plot_bandwidth.py", d, "-o", png, "--crop", "builds", "--leave-out", "traversal")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("3 build(s)", p.stdout)
        with open(png, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        p = self.run_script("plot_bandwidth.py", d, "-o", png, "--leave-out", "nobody")
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("--leave-out nobody: no such initiator", p.stderr)
        self.assertIn("traversal_stub", p.stderr)

    # --- issue 25, item 4: the power per window and its panel --------------------------------

    def test_bandwidth_plot_power_panel(self):
        d, _ = self.trace()
        src = os.path.join(d, "bandwidth.csv")
        t, dram, logic = plot_bandwidth.read_power(src)
        with open(src) as f:
            rows = list(csv.DictReader(f))
        # One point per window, the channels' DRAM power summed, the logic's once.
        starts = sorted({float(r["window_start_ns"]) * 1e-3 for r in rows})
        self.assertEqual(t, starts)
        for ti, di, li in zip(t, dram, logic):
            mine = [r for r in rows if float(r["window_start_ns"]) * 1e-3 == ti]
            self.assertAlmostEqual(di, sum(float(r["dram_power_W"]) for r in mine), places=9)
            self.assertEqual({float(r["logic_power_W"]) for r in mine}, {li})
        self.assertGreater(max(logic), min(logic))  # inside a build above its leakage
        png = os.path.join(self.dir, "bw.png")
        p = self.run_script("plot_bandwidth.py", d, "-o", png, "--crop", "builds")
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(png, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        # A bandwidth.csv without the columns (an older run) has no power panel, and still plots.
        with open(src) as f:
            lines = f.read().splitlines()
        old = os.path.join(self.dir, "old")
        os.makedirs(old)
        with open(os.path.join(old, "bandwidth.csv"), "w") as f:
            for line in lines:
                f.write(",".join(line.split(",")[:7]) + "\n")
        self.assertIsNone(plot_bandwidth.read_power(os.path.join(old, "bandwidth.csv")))
        p = self.run_script("plot_bandwidth.py", old, "-o", png)
        self.assertEqual(p.returncode, 0, p.stderr)

    # --- issue 25, item 2 (fallback): the DDR controller against the JEDEC timings -----------

    def test_validate_dram_against_the_jedec_timings(self):
        p = self.run_script("validate_dram.py", "--build", BUILD, "--out", self.dir, "--requests", "20000")
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(self.dir, "validate_dram.md")) as f:
            self.assertEqual(f.read(), p.stdout)
        cfg = json.loads(self.bvhsim("--print-config").stdout)["dram"]
        t, ns = cfg["ddr"], cfg["clock_period_ns"]
        burst = t["burst_length"] * cfg["bytes_per_cycle"] // 2
        with open(os.path.join(self.dir, "sequential.json")) as f:
            seq = json.load(f)
        with open(os.path.join(self.dir, "random.json")) as f:
            rnd = json.load(f)
        for r in (seq, rnd):
            self.assertEqual((r["requests"], r["reads"], r["bytes"]), (20000, 20000, 20000 * burst))
        # Sequential: the peak less each refresh's gap (tRTP + tRP + tRFC + tRCD - tBURST per tREFI).
        gap = t["trtp"] + t["trp"] + t["trfc"] + t["trcd"] - t["burst_length"] // 2
        want = cfg["bytes_per_cycle"] / ns * (1 - gap / t["trefi"])
        self.assertLess(abs(seq["bandwidth_GBps"] / want - 1), 2e-3, (seq["bandwidth_GBps"], want))
        # Every burst a row hit but the first of each row and those after a refresh closed the banks.
        rows = 20000 // (t["columns"] // t["burst_length"]) + 1
        self.assertGreaterEqual(seq["row_hits"], 20000 - rows - seq["refreshes"] * t["banks"])
        self.assertEqual(seq["row_hits"] + seq["row_misses"] + seq["row_conflicts"], 20000)
        self.assertEqual(seq["refreshes"], seq["last_data_cycle"] // t["trefi"])
        # Random: between one burst per tRC and four per tFAW; almost no row hits.
        self.assertGreater(rnd["bandwidth_GBps"], burst / (t["trc"] * ns))
        self.assertLess(rnd["bandwidth_GBps"], 4 * burst / (t["tfaw"] * ns))
        self.assertLess(rnd["row_hit_rate"], 0.01)
        self.assertRegex(p.stdout, r"\| sequential \| 20000 \| [0-9.]+ \(peak 12\.000 less 94 cycles per tREFI 3900\)")

    def test_dram_replay_refuses_bad_traces(self):
        tool = os.path.join(BUILD, "platform", "dram_replay")
        bad = os.path.join(self.dir, "bad.stl")
        for text, why in (("# only a comment\n", "no requests"), ("0: read 0x0\n5: fetch 0x40\n", ":2: not an STL request"),
                          ("0: (96) write 0xffffffffffff\n", ":1: a request outside the channel's")):
            with open(bad, "w") as f:
                f.write(text)
            p = subprocess.run([tool, bad], capture_output=True, text=True)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn(why, p.stderr)
        p = subprocess.run([tool], capture_output=True, text=True)
        self.assertEqual(p.returncode, 1)
        self.assertIn("usage: dram_replay TRACE.stl", p.stderr)
        p = subprocess.run([tool, os.path.join(self.dir, "none.stl")], capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("none.stl: cannot open", p.stderr)


if __name__ == "__main__":
    unittest.main()

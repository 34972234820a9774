#!/usr/bin/python3
"""scripts/sweep.py and scripts/plot_sweep.py on small grids of a small scene.

Run by ctest (tests/scripts/CMakeLists.txt), one test case per ctest test:
    BVHSIM=build/platform/bvhsim /usr/bin/python3 tests/scripts/test_sweep.py Sweep.test_...
"""
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SWEEP = os.path.join(ROOT, "scripts", "sweep.py")
PLOT = os.path.join(ROOT, "scripts", "plot_sweep.py")
BVHSIM = os.path.abspath(os.environ.get("BVHSIM", os.path.join(ROOT, "build", "platform", "bvhsim")))
PYTHON = "/usr/bin/python3"
# 10k triangles: a point takes a fraction of a second, enough for a sweep to be
# interrupted between points.
SCENE = "random-soup"
FAST = {"traversal.enabled": False}

sys.path.insert(0, os.path.join(ROOT, "scripts"))
import plot_sweep  # noqa: E402
from sweep import flatten  # noqa: E402  (the grid's own: {"a": {"b": 1}} -> {"a.b": 1})


def read_table(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_records(path):
    with open(path) as f:
        return [json.loads(line) for line in f]




class Sweep(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="test-sweep-")
        self.table = os.path.join(self.dir, "table.csv")
        self.records = os.path.join(self.dir, "table.records.jsonl")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def grid(self, **grid):
        path = os.path.join(self.dir, "grid.json")
        doc = {"scenes": [SCENE], "fidelity": "transaction", "sweep_reference": False, "base": FAST}
        doc.update(grid)
        with open(path, "w") as f:
            json.dump(doc, f)
        return path

    def sweep_command(self, grid, *args):
        return [PYTHON, SWEEP, grid, "--out", self.table, "--bvhsim", BVHSIM, *args]

    def env(self):
        # The sweep's and its workers' temporary files inside the test's folder:
        # a SIGKILL leaves them behind, and tearDown removes them.
        return dict(os.environ, TMPDIR=self.dir)

    def run_sweep(self, grid, *args, log=None):
        env = self.env()
        if log:
            env["BVHSIM_SWEEP_RUN_LOG"] = log
        return subprocess.run(self.sweep_command(grid, *args), capture_output=True, text=True, env=env, timeout=300)

    def bvhsim(self, *args):
        p = subprocess.run([BVHSIM, *args], capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        return p

    def started(self, log):
        if not os.path.exists(log):
            return []
        with open(log) as f:
            return [line.split()[1] for line in f if line.startswith("start ")]

    def test_refine_reruns_the_front_at_the_transaction_level(self):
        # A 2 x 3 screen at the estimate level; --refine 2 reruns the 2 points
        # nearest the (ms, area) front at the transaction level, and its
        # errors file holds each one's estimate and transaction figures as
        # bvhsim gives them for that point.
        grid = self.grid(fidelity="estimate", grid={"subtree.partitioning_units": [2, 4],
                                                    "upper.subtree_builders": [1, 2, 4]})
        p = self.run_sweep(grid, "--workers", "2", "--refine", "2")
        self.assertEqual(p.returncode, 0, p.stderr)
        screen = read_table(self.table)
        self.assertEqual(len(screen), 6)
        self.assertTrue(all(r["fidelity"] == "estimate" and r["status"] == "ok" for r in screen))
        refined = read_table(os.path.join(self.dir, "table.refine.csv"))
        self.assertEqual(len(refined), 2)
        self.assertTrue(all(r["fidelity"] == "transaction" and r["status"] == "ok" for r in refined))
        errors = read_table(os.path.join(self.dir, "table.refine-errors.csv"))
        self.assertEqual(len(errors), 2)
        # The two chosen are the Pareto front's (or the next layer's) first: no
        # screened point is faster and smaller than a chosen one.
        key = lambda r: (float(r["ms"]), float(r["area_total_mm2"]))
        by_point = {r["point"]: r for r in screen}
        for e in errors:
            chosen = key(by_point[e["point"]])
            dominated_by = [r for r in screen if key(r) != chosen and key(r)[0] <= chosen[0] and key(r)[1] <= chosen[1]]
            self.assertLessEqual(len(dominated_by), 1, e)
        front = [r for r in screen if not any(key(q) != key(r) and key(q)[0] <= key(r)[0] and key(q)[1] <= key(r)[1]
                                              for q in screen)]
        fastest = sorted(front, key=key)[:2]
        if len(front) >= 2:
            self.assertEqual({r["point"] for r in fastest}, {e["point"] for e in errors})
        else:
            self.assertLessEqual({r["point"] for r in front}, {e["point"] for e in errors})
        for e in errors:
            s = by_point[e["point"]]
            opts = ["--pu", s["subtree.partitioning_units"], "--builders", s["upper.subtree_builders"],
                    "--no-traversal", "--no-sweep"]
            out = os.path.join(self.dir, "direct.json")
            self.bvhsim(SCENE, *opts, "--fidelity", "transaction", "--json", out)
            with open(out) as f:
                t = json.load(f)["hardware"][0]
            self.bvhsim(SCENE, *opts, "--fidelity", "estimate", "--json", out)
            with open(out) as f:
                est = json.load(f)["hardware"][0]
            self.assertEqual(int(e["transaction_cycles"]), t["cycles"])
            self.assertEqual(int(e["estimate_cycles"]), est["cycles"])
            self.assertAlmostEqual(float(e["cycle_error_percent"]),
                                   100.0 * (est["cycles"] - t["cycles"]) / t["cycles"], places=2)
        self.assertIn("the estimate on 2 refined point(s)", p.stderr)
        # A screen at another level cannot be refined (exit 2, nothing run).
        p = self.run_sweep(self.grid(), "--refine", "2")
        self.assertEqual(p.returncode, 2)
        self.assertIn("--refine 2: needs a screen at the estimate level", p.stderr)

    def test_grid_matches_direct_runs(self):
        # A 2 x 2 grid on a LocalCluster of two workers; every row equal to
        # running bvhsim by hand with the same options.
        grid = self.grid(grid={"subtree.partitioning_units": [2, 4], "upper.ram_pairs": [1, 2]})
        p = self.run_sweep(grid, "--workers", "2")
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = read_table(self.table)
        self.assertEqual(len(rows), 4)
        self.assertEqual(len({r["point"] for r in rows}), 4)
        self.assertEqual({(r["subtree.partitioning_units"], r["upper.ram_pairs"]) for r in rows},
                         {("2", "1"), ("2", "2"), ("4", "1"), ("4", "2")})
        for r in rows:
            self.assertEqual(r["status"], "ok")
            self.assertEqual(r["scene"], SCENE)
            opts = ["--pu", r["subtree.partitioning_units"], "--pairs", r["upper.ram_pairs"],
                    "--fidelity", "transaction", "--no-traversal"]
            out = os.path.join(self.dir, "direct.json")
            self.bvhsim(SCENE, *opts, "--no-sweep", "--json", out)
            with open(out) as f:
                h = json.load(f)["hardware"][0]
            self.assertEqual(int(r["cycles"]), h["cycles"])
            self.assertEqual(float(r["ms"]), h["milliseconds"])
            self.assertEqual(float(r["mb_read"]), h["dram"]["bytes_read"] / 1e6)
            self.assertEqual(float(r["mb_written"]), h["dram"]["bytes_written"] / 1e6)
            self.assertEqual(float(r["footprint_mb"]), h["dram"]["footprint_bytes"] / 1e6)
            self.assertGreater(float(r["host_seconds"]), 0.0)
            # Every configuration key, as bvhsim itself reports it for these options.
            cfg = flatten(json.loads(self.bvhsim(*opts, "--print-config").stdout))
            for k, v in cfg.items():
                self.assertEqual(r[k], json.dumps(v) if isinstance(v, bool) else str(v), k)
        # The plots of that table.
        plots = os.path.join(self.dir, "plots")
        p = subprocess.run([PYTHON, PLOT, self.table, "--out", plots], capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        for png in ("pareto_ms_mb.png", "pareto_ms_pxs.png", "speedup_P.png", "speedup_R.png"):
            with open(os.path.join(plots, png), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", png)

    def test_interrupted_sweeps_complete_without_running_a_point_twice(self):
        # Ctrl-C (SIGINT to the process group, as a terminal sends it), then
        # SIGKILL, each after some rows; a third run completes the table. No
        # run starts a point that was already recorded.
        grid = self.grid(grid={"subtree.threads": [1, 2, 4, 8], "subtree.partitioning_units": [1, 2, 4]})
        recorded_before = []
        for run, sig in enumerate((signal.SIGINT, signal.SIGKILL, None)):
            log = os.path.join(self.dir, f"run{run}.log")
            before = {r["key"] for r in read_records(self.records)} if os.path.exists(self.records) else set()
            recorded_before.append(before)
            env = dict(self.env(), BVHSIM_SWEEP_RUN_LOG=log)
            proc = subprocess.Popen(self.sweep_command(grid, "--workers", "2"), env=env, start_new_session=True,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            try:
                if sig is not None:
                    deadline = time.monotonic() + 120
                    while time.monotonic() < deadline and proc.poll() is None:
                        n = len(read_records(self.records)) if os.path.exists(self.records) else 0
                        if n >= len(before) + 2:
                            break
                        time.sleep(0.02)
                    self.assertIsNone(proc.poll(), "the sweep ended before it could be interrupted")
                    os.killpg(proc.pid, sig)
                _, err = proc.communicate(timeout=120)
            finally:
                self.wait_for_group(proc.pid)
            if sig == signal.SIGINT:
                self.assertEqual(proc.returncode, 130, err)
                self.assertIn("run the same command again", err)
                said = int(re.search(r"interrupted; (\d+) of 12 points are in", err).group(1))
                self.assertEqual(said, len({r["key"] for r in read_records(self.records)}), err)
            elif sig == signal.SIGKILL:
                self.assertEqual(proc.returncode, -signal.SIGKILL)
            else:
                self.assertEqual(proc.returncode, 0, err)
            # What an interrupted run said is in is what the next run finds.
            found = int(re.search(r"12 points, (\d+) already in", err).group(1))
            self.assertEqual(found, len(before), err)
            # The table is whole after every run, all rows complete, a row for every
            # record; a SIGKILL can leave the CSV behind the records (a running sweep
            # rewrites it at most every TABLE_EVERY_S; the next run rewrites it first),
            # never ahead of them.
            recs = read_records(self.records)
            rows = read_table(self.table)
            keys = {r["key"] for r in recs}
            self.assertLessEqual({r["point"] for r in rows}, keys)
            if sig != signal.SIGKILL:
                self.assertEqual(len(rows), len(keys))
            for r in rows:
                self.assertEqual(r["status"], "ok")
                self.assertGreater(int(r["cycles"]), 0)
            if sig is not None:
                self.assertLess(len(rows), 12, "interrupted, but every point is done")
            self.assertFalse(set(self.started(log)) & before, f"run {run} started a recorded point again")
        recs = read_records(self.records)
        self.assertEqual(len(recs), 12)
        self.assertEqual(len({r["key"] for r in recs}), 12)
        self.assertEqual(len(read_table(self.table)), 12)
        self.assertLess(len(recorded_before[1]), 12)
        self.assertGreater(len(recorded_before[1]), 0)

    def test_failed_point_gets_a_row_and_is_not_rerun(self):
        grid = self.grid(grid={"upper.ram_pairs": [1, 17]})
        log = os.path.join(self.dir, "runs.log")
        p = self.run_sweep(grid, "--workers", "1", log=log)
        self.assertEqual(p.returncode, 1, p.stderr)
        rows = {r["upper.ram_pairs"]: r for r in read_table(self.table)}
        self.assertEqual(set(rows), {"1", "17"})
        self.assertEqual(rows["1"]["status"], "ok")
        self.assertEqual(rows["17"]["status"], "failed")
        self.assertEqual(rows["17"]["exit_code"], "2")
        self.assertIn("ram_pairs = 17", rows["17"]["message"])
        self.assertEqual(rows["17"]["cycles"], "")
        # A rerun runs nothing; --retry-failed runs the failed point only.
        os.unlink(log)
        p = self.run_sweep(grid, "--workers", "1", log=log)
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertEqual(self.started(log), [])
        p = self.run_sweep(grid, "--workers", "1", "--retry-failed", log=log)
        self.assertEqual(self.started(log), [rows["17"]["point"]])
        self.assertEqual(len(read_table(self.table)), 2)

    def test_bad_grids_are_refused_by_name(self):
        cases = [({"grid": {"upper.ram_pairz": [1]}}, "grid.upper.ram_pairz: not a bvhsim configuration key"),
                 ({"grid": {"upper.ram_pairs": []}}, "grid.upper.ram_pairs: an empty list"),
                 ({"zip": {"upper.ram_pairs": [1, 2], "upper.subtree_builders": [1]}}, "as long as each other"),
                 ({"colour": "red"}, "colour: unknown grid key"),
                 ({"scenes": ["no_such_scene.glb"]}, "no_such_scene.glb"),
                 ({"scenes": [123]}, "scenes[0]: 123: expected a scene name or path"),
                 ({"scenes": ["cloth", None]}, "scenes[1]: null: expected a scene name or path"),
                 ({"out": 5}, "out: 5: expected a path"),
                 ]
        for doc, message in cases:
            p = self.run_sweep(self.grid(**doc))
            self.assertEqual(p.returncode, 2, doc)
            self.assertIn(message, p.stderr, doc)
            self.assertFalse(os.path.exists(self.table), doc)
        os.makedirs(os.path.join(self.dir, "adir"))
        p = subprocess.run([PYTHON, SWEEP, self.grid(), "--out", os.path.join(self.dir, "adir"), "--bvhsim", BVHSIM],
                           capture_output=True, text=True, env=self.env(), timeout=300)
        self.assertEqual(p.returncode, 2, p.stderr)
        self.assertIn("adir: is a folder; give the table's file name", p.stderr)
        self.assertNotIn("Traceback", p.stderr)
        p = self.run_sweep(self.grid(), "--set", "nonsense")
        self.assertEqual(p.returncode, 2)
        self.assertIn("--set nonsense: expected KEY=V1,V2", p.stderr)
        with open(os.path.join(self.dir, "broken.json"), "w") as f:
            f.write("{")
        p = self.run_sweep(os.path.join(self.dir, "broken.json"))
        self.assertEqual(p.returncode, 2)
        self.assertIn("broken.json: not JSON", p.stderr)

    def test_pareto_front(self):
        # (x, y) both minimised: (3, 3) is beaten by (2, 2); (4, 1) and (1, 5) are not.
        pts = [(3, 3, "a"), (1, 5, "b"), (2, 2, "c"), (4, 1, "d"), (4, 2, "e"), (2, 2, "f")]
        self.assertEqual(plot_sweep.pareto_front(pts), [(1, 5, "b"), (2, 2, "c"), (4, 1, "d")])
        # S and R varied together are one axis; T apart.
        rows = [{"S": s, "R": s, "T": t} for s in ("1", "2") for t in ("2", "8")]
        self.assertEqual(plot_sweep.axes_of(rows, ["S", "R", "T"]), [["R", "S"], ["T"]])

    def test_area_and_energy_become_columns_and_plots(self):
        # bvhsim's own report (hardware[0].cost) gives the area and energy
        # columns, and the table then gets the mm2/mJ fronts.
        grid = self.grid(grid={"subtree.threads": [2, 8]})
        p = self.run_sweep(grid, "--workers", "1")
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = read_table(self.table)
        self.assertEqual(len(rows), 2)
        for r in rows:
            out = os.path.join(self.dir, "direct.json")
            self.bvhsim(SCENE, "--threads", r["subtree.threads"], "--fidelity", "transaction", "--no-traversal",
                        "--no-sweep", "--json", out)
            with open(out) as f:
                cost = json.load(f)["hardware"][0]["cost"]
            self.assertEqual(float(r["area_total_mm2"]), cost["area_mm2"]["total"])
            self.assertEqual(float(r["area_subtree_builder_mm2"]), cost["area_mm2"]["subtree_builder"]["total"])
            self.assertEqual(float(r["energy_total_mj"]), cost["energy_mj"]["total"])
            self.assertEqual(float(r["energy_dram_mj"]), cost["energy_mj"]["dram"]["total"])
            self.assertEqual(float(r["energy_dram_background_mj"]), cost["energy_mj"]["dram"]["background"])
        self.assertNotEqual(rows[0]["area_total_mm2"], rows[1]["area_total_mm2"])  # T changes the registers
        plots = os.path.join(self.dir, "plots")
        p = subprocess.run([PYTHON, PLOT, self.table, "--out", plots], capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        for png in ("pareto_ms_mm2.png", "pareto_ms_mj.png", "pareto_mb_ms.png"):
            with open(os.path.join(plots, png), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", png)
        self.assertIn("## Pareto front, ms against mm2", p.stdout)
        self.assertIn("## Pareto front, ms against mJ", p.stdout)

    def test_statistics_become_columns(self):
        # Every counter bvhsim's report describes (its "hardware_statistics"
        # block) is a column, with the value a direct run gives; ratios are not.
        grid = self.grid(grid={"subtree.threads": [4]})
        p = self.run_sweep(grid, "--workers", "1")
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = read_table(self.table)
        self.assertEqual(len(rows), 1)
        out = os.path.join(self.dir, "direct.json")
        self.bvhsim(SCENE, "--threads", "4", "--fidelity", "transaction", "--no-traversal", "--no-sweep",
                    "--json", out)
        with open(out) as f:
            report = json.load(f)
        level, described = report["hardware"][0], report["hardware_statistics"]
        counters = [path for path, about in described.items() if about["kind"] == "counter"]
        self.assertIn("dram.tree_writes", counters)
        for path in counters:
            value = level
            for k in path.split("."):
                value = value[k]
            self.assertEqual(int(rows[0]["stat." + path]), value, path)
        self.assertGreater(int(rows[0]["stat.dram.tree_writes"]), 0)
        self.assertEqual(sorted(c for c in rows[0] if c.startswith("stat.")), sorted("stat." + c for c in counters))

    def test_incomplete_records_are_dropped_by_name(self):
        # A whole JSON line that is not a whole record (no report, or an unknown
        # field) is dropped with a message, as a cut line is; its point runs again.
        grid = self.grid(grid={"subtree.threads": [2, 8]})
        p = self.run_sweep(grid, "--workers", "1")
        self.assertEqual(p.returncode, 0, p.stderr)
        recs = read_records(self.records)
        self.assertEqual(len(recs), 2)
        bad = dict(recs[1], colour="red")
        with open(self.records, "w") as f:
            f.write(json.dumps(recs[0]) + "\n")
            f.write(json.dumps({"key": recs[1]["key"]}) + "\n")
            f.write(json.dumps(bad) + "\n")
            f.write("[1, 2]\n")
        log = os.path.join(self.dir, "runs.log")
        p = self.run_sweep(grid, "--workers", "1", log=log)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("dropped 3 unreadable or incomplete line(s)", p.stderr)
        self.assertIn("line 2: no scene, config", p.stderr)
        self.assertIn("line 3: unknown field(s) colour", p.stderr)
        self.assertIn("line 4: not a JSON object", p.stderr)
        self.assertEqual(self.started(log), [recs[1]["key"]])
        self.assertEqual(len(read_records(self.records)), 2)
        self.assertEqual({r["status"] for r in read_table(self.table)}, {"ok"})

    def test_grid_paths_are_relative_to_the_grid_file(self):
        # out, scenes_dir and a scene path in a grid resolve against the grid's
        # folder, whatever the working directory.
        gdir = os.path.join(self.dir, "grids")
        os.makedirs(os.path.join(gdir, "sc"))
        shutil.copy(os.path.join(ROOT, "scenes", "data", "default.glb"), os.path.join(gdir, "sc", "mine.glb"))
        grid = os.path.join(gdir, "g.json")
        with open(grid, "w") as f:
            json.dump({"scenes": ["mine.glb", "sc/mine.glb"], "scenes_dir": "sc", "out": "res/t.csv",
                       "fidelity": "transaction", "sweep_reference": False, "base": FAST}, f)
        elsewhere = os.path.join(self.dir, "elsewhere")
        os.makedirs(elsewhere)
        p = subprocess.run([PYTHON, SWEEP, grid, "--bvhsim", BVHSIM, "--workers", "1"], cwd=elsewhere,
                           capture_output=True, text=True, env=self.env(), timeout=300)
        self.assertEqual(p.returncode, 0, p.stderr)
        rows = read_table(os.path.join(gdir, "res", "t.csv"))
        self.assertEqual([r["scene"] for r in rows], ["mine.glb", "sc/mine.glb"])
        self.assertEqual(rows[0]["cycles"], rows[1]["cycles"])
        self.assertEqual(os.listdir(elsewhere), [])

    def test_a_killed_worker_takes_its_bvhsim_and_leaves_no_folder(self):
        # SIGKILL to the worker that runs a point: its bvhsim dies with it (no
        # orphan running to the end). Then SIGKILL to the whole sweep: the
        # temporary folders it leaves are removed by the next sweep.
        # A point that runs for minutes: a million camera rays after the build.
        grid = self.grid(base={"traversal.enabled": True, "traversal.camera_rays": 1024})
        log = os.path.join(self.dir, "runs.log")
        env = dict(self.env(), BVHSIM_SWEEP_RUN_LOG=log)
        proc = subprocess.Popen(self.sweep_command(grid, "--workers", "1"), env=env, start_new_session=True,
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        try:
            sim = self.wait_for_bvhsim(proc)
            worker = self.parent_of(sim)
            self.assertNotEqual(worker, proc.pid, "the point's bvhsim is a worker's child, not the sweep's")
            os.kill(worker, signal.SIGKILL)
            deadline = time.monotonic() + 5
            while time.monotonic() < deadline and self.state(sim) not in ("gone", "Z"):
                time.sleep(0.05)
            self.assertIn(self.state(sim), ("gone", "Z"), "the killed worker's bvhsim still runs")
            self.wait_for_bvhsim(proc, other_than=sim)  # Dask runs the point again on a new worker
        finally:
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except ProcessLookupError:  # the sweep and all it started have ended already
                pass
            proc.communicate(timeout=60)
            self.wait_for_group(proc.pid)
        left = sorted(d.split("-")[1] for d in os.listdir(self.dir) if d.startswith(("bvhsim-point-", "bvhsim-sweep-dask-")))
        self.assertEqual(set(left), {"point", "sweep"}, "a SIGKILLed sweep leaves its folders (the case cleaned)")
        p = self.run_sweep(self.grid(), "--workers", "1")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn(f"removed {len(left)} temporary folder(s) left by a killed sweep or worker", p.stderr)
        self.assertEqual([d for d in os.listdir(self.dir) if d.startswith(("bvhsim-point-", "bvhsim-sweep-dask-"))], [])

    def wait_for_bvhsim(self, proc, other_than=None):
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            sim = self.point_bvhsim_of_group(proc.pid)
            if sim is not None and sim != other_than:
                return sim
            time.sleep(0.05)
        self.fail("no bvhsim of the sweep seen running")

    def point_bvhsim_of_group(self, pgid):
        """A bvhsim that runs a point: a worker's, with the point's folder in
        its command line (`--config .../bvhsim-point-*/point.json`). The sweep
        itself runs `bvhsim --print-config` in the same group first; taken for
        the point's, its parent would be the sweep, not a worker."""
        for pid in os.listdir("/proc"):
            if not pid.isdigit():
                continue
            try:
                with open(f"/proc/{pid}/cmdline", "rb") as f:
                    argv = f.read().split(b"\0")
                if argv[0] != os.fsencode(BVHSIM) or b"--config" not in argv:
                    continue
                folder = os.path.basename(os.path.dirname(argv[argv.index(b"--config") + 1]))
                if folder.startswith(b"bvhsim-point-") and os.getpgid(int(pid)) == pgid:
                    return int(pid)
            except (OSError, IndexError):
                continue
        return None

    def parent_of(self, pid):
        with open(f"/proc/{pid}/stat") as f:
            return int(f.read().rsplit(")", 1)[1].split()[1])

    def state(self, pid):
        try:
            with open(f"/proc/{pid}/stat") as f:
                return f.read().rsplit(")", 1)[1].split()[0]
        except OSError:
            return "gone"

    def wait_for_group(self, pgid):
        """Nothing the sweep started may outlive it for long; what does is killed."""
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            try:
                os.killpg(pgid, 0)
            except ProcessLookupError:
                return
            time.sleep(0.1)
        os.killpg(pgid, signal.SIGKILL)
        self.fail(f"processes of the sweep (group {pgid}) still ran 30 s after it ended")


if __name__ == "__main__":
    unittest.main()

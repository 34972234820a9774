"""The same answer however bvhsim is run (issue 20): nothing that is not
hardware changes a result. Runs the real bvhsim (env BVHSIM) and compares
every integer of the report (cycles, DRAM bytes per channel and initiator,
DDR commands, unit counters, the traversal's counts) between runs that differ
only in how they are run:
- the progress display on (BVHSIM_PROGRESS=1), off, and stdout a terminal;
- the output options --json alone, with --tree-out, with --trace;
  these at both levels;
- upper.quantum_cycles 1, 128, 1024 and traversal.quantum_cycles 1 and 512:
  the detailed level (the reference) must not move at all.
"""
import json
import os
import pty
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "scripts"))
from check_unchanged import integer_leaves  # noqa: E402

BVHSIM = os.environ.get("BVHSIM", os.path.join(REPO, "build", "platform", "bvhsim"))
SHARED = os.environ.get("BVHSIM_SHARED_SCENES", os.path.join(REPO, "..", "shared", "scenes"))


def scene(name, fallback="default"):
    path = os.path.join(SHARED, name)
    return path if os.path.exists(path) else fallback


def statistics(report, levels):
    """Every integer of the chosen levels and of the traversal, but the configuration."""
    flat = {}
    for level in report["hardware"]:
        if level["fidelity"] in levels:
            for key, value in integer_leaves(level, "", {}).items():
                if not key.startswith("config."):
                    flat[f"{level['fidelity']}.{key}"] = value
    if "detailed" in levels or len(levels) > 1:
        for key, value in integer_leaves(report.get("traversal") or {}, "", {}).items():
            flat[f"traversal.{key}"] = value
    return flat


class SameAnswer(unittest.TestCase):
    def run_bvhsim(self, args, progress="0", terminal=False, config=None):
        with tempfile.TemporaryDirectory(prefix="same_answer.") as d:
            out = os.path.join(d, "run.json")
            cmd = [BVHSIM] + args + ["--no-sweep", "--json", out]
            if config:
                path = os.path.join(d, "config.json")
                with open(path, "w") as f:
                    json.dump(config, f)
                cmd += ["--config", path]
            cmd = [c.replace("@DIR@", d) for c in cmd]
            env = dict(os.environ, BVHSIM_PROGRESS=progress, SC_COPYRIGHT_MESSAGE="DISABLE")
            if progress is None:
                env.pop("BVHSIM_PROGRESS")
            if terminal:
                # stdout and stderr on a pseudo-terminal, as a user's shell has them.
                pid, fd = pty.fork()
                if pid == 0:
                    os.execve(cmd[0], cmd, env)
                while True:
                    try:
                        if not os.read(fd, 65536):
                            break
                    except OSError:
                        break
                _, status = os.waitpid(pid, 0)
                self.assertEqual(os.waitstatus_to_exitcode(status), 0, cmd)
            else:
                run = subprocess.run(cmd, capture_output=True, text=True, env=env)
                self.assertEqual(run.returncode, 0, run.stderr[-2000:])
            with open(out) as f:
                return json.load(f)

    def assertSameStatistics(self, base, other, levels, what):
        a, b = statistics(base, levels), statistics(other, levels)
        self.assertGreater(len(a), 100)
        differ = [f"{k}: {a.get(k)} -> {b.get(k)}" for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k)]
        self.assertEqual(differ, [], what)

    def test_progress_and_outputs_change_neither_level(self):
        args = [scene("legocar_tinybvh.glb")]
        both = {"transaction", "detailed"}
        base = self.run_bvhsim(args)
        self.assertSameStatistics(base, self.run_bvhsim(args, progress="1"), both, "BVHSIM_PROGRESS=1")
        self.assertSameStatistics(base, self.run_bvhsim(args, progress=None, terminal=True), both, "a terminal")
        self.assertSameStatistics(base, self.run_bvhsim(args + ["--tree-out", "@DIR@/tree.json"]), both,
                                  "--tree-out")
        self.assertSameStatistics(base, self.run_bvhsim(args + ["--trace", "@DIR@/trace"]), both, "--trace")

    def test_progress_changes_nothing_on_a_big_scene(self):
        args = ["room", "--no-traversal"]
        both = {"transaction", "detailed"}
        self.assertSameStatistics(self.run_bvhsim(args), self.run_bvhsim(args, progress="1"), both,
                                  "BVHSIM_PROGRESS=1 on room")

    def test_no_quantum_moves_the_detailed_level(self):
        args = [scene("legocar_tinybvh.glb"), "--fidelity", "detailed"]
        base = self.run_bvhsim(args, config={"upper": {"quantum_cycles": 128}})
        for upper, stub in ((1, 1), (1024, 1), (128, 512), (1024, 512)):
            other = self.run_bvhsim(args, config={"upper": {"quantum_cycles": upper},
                                                  "traversal": {"quantum_cycles": stub}})
            self.assertSameStatistics(base, other, {"detailed"}, f"upper {upper}, traversal {stub}")

    def test_no_quantum_moves_the_next_frames_detailed_build(self):
        # Frames 2 and 3 build while the traversal stub reads frame 1's tree.
        soldier = os.path.join(SHARED, "animated", "Soldier_skinned.glb")
        if not os.path.exists(soldier):
            self.skipTest(f"{soldier} is absent")
        args = [soldier, "--animation", "0", "--frames", "3", "--fidelity", "detailed"]
        base = self.run_bvhsim(args, config={"traversal": {"quantum_cycles": 1}})
        other = self.run_bvhsim(args, config={"traversal": {"quantum_cycles": 512}, "upper": {"quantum_cycles": 1}})
        self.assertSameStatistics(base, other, {"detailed"}, "traversal quantum 512")
        frames = [f["cycles"] for f in other["hardware"][0]["frames"]]
        self.assertEqual(frames, [f["cycles"] for f in base["hardware"][0]["frames"]])


if __name__ == "__main__":
    unittest.main()

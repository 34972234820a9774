"""scripts/quantum_table.py against the real bvhsim (env BVHSIM): its ladder's
detailed cycles and its transaction-level errors are those of direct runs."""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
BVHSIM = os.environ.get("BVHSIM", os.path.join(REPO, "build", "platform", "bvhsim"))
BUILD = os.path.dirname(os.path.dirname(BVHSIM))


def direct(fidelity, quantum):
    with tempfile.TemporaryDirectory() as d:
        cfg, out = os.path.join(d, "c.json"), os.path.join(d, "r.json")
        with open(cfg, "w") as f:
            json.dump({"upper": {"quantum_cycles": quantum}}, f)
        subprocess.run([BVHSIM, "default", "--fidelity", fidelity, "--no-sweep", "--no-traversal", "--config", cfg,
                        "--json", out], check=True, capture_output=True)
        with open(out) as f:
            return json.load(f)["hardware"][0]["cycles"]


class QuantumTable(unittest.TestCase):
    def test_ladder_is_that_of_direct_runs(self):
        with tempfile.TemporaryDirectory() as d:
            run = subprocess.run([sys.executable, os.path.join(REPO, "scripts", "quantum_table.py"), "--build", BUILD,
                                  "--no-all", "--ladder", "default", "--out", d, "--scenes", d],
                                 capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stderr)
            with open(os.path.join(d, "quantum_table.md")) as f:
                md = f.read()
        row = next(line for line in md.splitlines() if line.startswith("| default |"))
        cells = [c.strip() for c in row.strip("|").split("|")]
        detailed = direct("detailed", 16)
        self.assertEqual(int(cells[1]), detailed)
        errors = [float(re.match(r"([+-][0-9.]+) %", c).group(1)) for c in cells[3:]]
        self.assertEqual(len(errors), 5)  # quanta 1, 16, 128, 1024, 4096
        for quantum, shown in zip((1, 16, 128, 1024, 4096), errors):
            want = 100.0 * (direct("transaction", quantum) - detailed) / detailed
            self.assertAlmostEqual(shown, want, places=2)


if __name__ == "__main__":
    unittest.main()

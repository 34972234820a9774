#!/usr/bin/python3
"""scripts/parameter_table.py: docs/generated/parameters.md (and so the
README's configuration table, through docs.readme_sections) is the table the
real bvhsim prints (--print-parameters, from models/parameters/parameters.def);
a changed program output fails the check."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.abspath(os.environ.get("BVHSIM_BUILD", os.path.join(ROOT, "build")))
SCRIPT = os.path.join(ROOT, "scripts", "parameter_table.py")


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, "--build", BUILD, *args], capture_output=True, text=True,
                          env=dict(os.environ, SC_COPYRIGHT_MESSAGE="DISABLE"))


class ParameterTable(unittest.TestCase):
    def test_the_generated_file_is_the_programs(self):
        r = run("--check")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        with open(os.path.join(ROOT, "docs", "generated", "parameters.md")) as f:
            text = f.read()
        self.assertIn("| `subtree.partitioning_units` | `--pu` | 1 to 16 | paper | §4: P = 4 |", text)
        self.assertIn("| `dram.ddr.cl` |  | 1 to 64 | standard |", text)
        rows = json.loads(subprocess.run([os.path.join(BUILD, "platform", "bvhsim"), "--print-parameters"],
                                         capture_output=True, text=True, check=True).stdout)
        self.assertEqual(text.count("\n| `"), len(rows))  # a row for every key
        with open(os.path.join(ROOT, "README.md")) as f:
            self.assertIn(text, f.read())

    def test_a_changed_program_fails_the_check(self):
        rows = json.loads(subprocess.run([os.path.join(BUILD, "platform", "bvhsim"), "--print-parameters"],
                                         capture_output=True, text=True, check=True).stdout)
        rows[0]["range"][1] += 1
        with tempfile.TemporaryDirectory() as d:
            changed = os.path.join(d, "p.json")
            with open(changed, "w") as f:
                json.dump(rows, f)
            r = run("--from", changed, "--check")
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            self.assertIn("parameters.md is not the program's table", r.stdout)
            with open(changed, "w") as f:
                json.dump([{"key": "x"}], f)
            r = run("--from", changed)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("a row without", r.stderr)
            self.assertEqual(r.stdout, "")


if __name__ == "__main__":
    unittest.main()

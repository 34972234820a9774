"""scripts/check_include_stack.py on a made-up tree of two folders, a and b,
with include roots as models/CMakeLists.txt makes them and a compile_commands.json."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "check_include_stack.py")


def make_tree(root, a_sees_b, b_sees_a, a_text='#include "a/a.h"\n'):
    for f in ("a", "b"):
        os.makedirs(os.path.join(root, "models", f))
        os.makedirs(os.path.join(root, "roots", f))
        os.symlink(os.path.join(root, "models", f), os.path.join(root, "roots", f, f))
        open(os.path.join(root, "models", f, f + ".h"), "w").write("#pragma once\n")
    open(os.path.join(root, "models", "a", "a.cpp"), "w").write(a_text)
    open(os.path.join(root, "models", "b", "b.cpp"), "w").write('#include "b/b.h"\n')
    def flags(f, other, sees):
        return ["c++", "-I" + os.path.join(root, "roots", f)] + (["-I" + os.path.join(root, "roots", other)] if sees else [])
    entries = [{"directory": root, "file": os.path.join(root, "models", "a", "a.cpp"),
                "arguments": flags("a", "b", a_sees_b) + ["-c", "models/a/a.cpp", "-o", "a.o"]},
               {"directory": root, "file": os.path.join(root, "models", "b", "b.cpp"),
                "arguments": flags("b", "a", b_sees_a) + ["-c", "models/b/b.cpp", "-o", "b.o"]}]
    os.makedirs(os.path.join(root, "build"))
    json.dump(entries, open(os.path.join(root, "build", "compile_commands.json"), "w"))


def run(root):
    return subprocess.run([sys.executable, SCRIPT, "--source", root, "--build", os.path.join(root, "build")],
                          capture_output=True, text=True)


class IncludeStack(unittest.TestCase):
    def test_a_clean_stack_passes(self):
        with tempfile.TemporaryDirectory() as root:
            make_tree(root, a_sees_b=True, b_sees_a=False)
            r = run(root)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("bottom up: b, a", r.stdout)

    def test_folders_that_see_each_other_are_a_cycle(self):
        with tempfile.TemporaryDirectory() as root:
            make_tree(root, a_sees_b=True, b_sees_a=True)
            r = run(root)
            self.assertEqual(r.returncode, 1)
            self.assertIn("models/a/ and models/b/ see each other's headers: a cycle", r.stderr)

    def test_parent_includes_are_refused(self):
        with tempfile.TemporaryDirectory() as root:
            make_tree(root, a_sees_b=False, b_sees_a=False, a_text='#include "../b/b.h"\n')
            r = run(root)
            self.assertEqual(r.returncode, 1)
            self.assertIn('models/a/a.cpp: includes a header by "../"', r.stderr)


if __name__ == "__main__":
    unittest.main()

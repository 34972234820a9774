#!/usr/bin/python3
"""scripts/check_source_size.py (issue 23): lists the files over 600 lines and
the functions over 80, in the folders asked for and no others.

Run by ctest (tests/scripts/CMakeLists.txt), one test case per ctest test:
    /usr/bin/python3 tests/scripts/test_check_source_size.py SourceSize.test_...
The checks of the real tree are the ctest tests source.file_length and
source.function_length themselves.
"""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(ROOT, "scripts", "check_source_size.py")


def run(*args):
    return subprocess.run(["/usr/bin/python3", SCRIPT, *args], capture_output=True, text=True)


def function(name, statements):
    """A function of `statements` body lines: clang-tidy counts statements + 2 (its braces' lines apart)."""
    return f"int {name}(int x) {{\n" + "".join(f"    x += {i};\n" for i in range(statements)) + "    return x;\n}\n"


class SourceSize(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="source_size.")
        self.addCleanup(shutil.rmtree, self.dir)

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)

    def git_add(self, *names):
        subprocess.run(["git", "-C", self.dir, "init", "-q"], check=True)
        subprocess.run(["git", "-C", self.dir, "add", *names], check=True)

    def test_files_over_the_limit_are_listed_in_the_folders_asked_for(self):
        """601 lines fails, 600 passes; a folder not asked for and untracked files are not looked at."""
        self.write("a/long.cpp", "x\n" * 601)
        self.write("a/limit.h", "x\n" * 600)
        self.write("a/notes.txt", "x\n" * 900)  # not C++
        self.write("b/longer.cpp", "x\n" * 700)
        self.git_add("a/long.cpp", "a/limit.h", "a/notes.txt", "b/longer.cpp")
        self.write("a/untracked.cpp", "x\n" * 900)
        only_a = run("--root", self.dir, "a")
        self.assertEqual(only_a.returncode, 1, only_a.stdout + only_a.stderr)
        self.assertEqual(only_a.stdout.splitlines(), [
            "a/long.cpp: 601 lines (limit 600)",
            "source size: 1 file(s) over 600 lines in a",
        ])
        both = run("--root", self.dir, "a", "b/")
        self.assertEqual(both.returncode, 1)
        self.assertEqual(both.stdout.splitlines()[:2],
                         ["a/long.cpp: 601 lines (limit 600)", "b/longer.cpp: 700 lines (limit 600)"])
        raised = run("--root", self.dir, "--max-lines", "700", "a", "b")
        self.assertEqual(raised.returncode, 0, raised.stdout)
        self.assertEqual(raised.stdout.strip(), "source size: no file over 700 lines in a, b")

    def test_bad_input_is_refused_by_name(self):
        """A folder that does not exist and a build without a compilation database: exit 2, named."""
        self.write("a/f.cpp", "int f() { return 0; }\n")
        self.git_add("a/f.cpp")
        missing = run("--root", self.dir, "a", "nosuch")
        self.assertEqual(missing.returncode, 2)
        self.assertIn("nosuch: no such folder", missing.stderr)
        if shutil.which("clang-tidy"):
            no_db = run("--root", self.dir, "--functions", "--build", os.path.join(self.dir, "a"), "a")
            self.assertEqual(no_db.returncode, 2)
            self.assertIn("compile_commands.json: not found", no_db.stderr)
        no_build = run("--root", self.dir, "--functions", "a")
        self.assertEqual(no_build.returncode, 2)
        self.assertIn("--functions needs --build", no_build.stderr)

    def test_functions_over_the_limit_are_listed_with_their_headers(self):
        """clang-tidy on a two-file project: the 81-line function and the folder's header are listed, the
        80-line one and a long function in a header outside the folders are not."""
        if not shutil.which("clang-tidy"):
            self.skipTest("no clang-tidy (scripts/setup_deps.sh installs it)")
        self.write("a/g.h", "#pragma once\ninline " + function("header_long", 85))
        self.write("other/h.h", "#pragma once\ninline " + function("outside_long", 90))
        self.write("a/f.cpp", '#include "a/g.h"\n#include "other/h.h"\n' + function("short_one", 20) +
                   function("at_limit", 78) + function("over_limit", 79))
        with open(os.path.join(self.dir, "compile_commands.json"), "w", encoding="utf-8") as f:
            json.dump([{"directory": self.dir, "file": "a/f.cpp",
                        "command": f"c++ -std=c++17 -I{self.dir} -c a/f.cpp"}], f)
        res = run("--root", self.dir, "--functions", "--build", self.dir, "a")
        self.assertEqual(res.returncode, 1, res.stdout + res.stderr)
        over_at = 3 + (20 + 3) + (78 + 3)  # f.cpp's line of over_limit's signature
        self.assertEqual(res.stdout.splitlines(), [
            f"a/f.cpp:{over_at}: function 'over_limit' 81 lines (limit 80)",
            "a/g.h:2: function 'header_long' 87 lines (limit 80)",
            "source size: 2 function(s) over 80 lines in a",
        ])
        raised = run("--root", self.dir, "--functions", "--build", self.dir, "--max-function-lines", "87", "a")
        self.assertEqual(raised.returncode, 0, raised.stdout + raised.stderr)
        self.assertEqual(raised.stdout.strip(), "source size: no function over 87 lines in a")

    def test_tables_on_the_list_are_allowed_and_checked(self):
        """A function named by --table is listed as an allowed table up to --max-table-lines and an
        offender over it; an entry whose function is short, or gone, is an offender ("remove it");
        an entry outside the folders checked is not looked at."""
        if not shutil.which("clang-tidy"):
            self.skipTest("no clang-tidy (scripts/setup_deps.sh installs it)")
        self.write("a/f.cpp", function("table_like", 98) + function("plain_long", 79) + function("short_one", 20))
        with open(os.path.join(self.dir, "compile_commands.json"), "w", encoding="utf-8") as f:
            json.dump([{"directory": self.dir, "file": "a/f.cpp",
                        "command": f"c++ -std=c++17 -I{self.dir} -c a/f.cpp"}], f)
        os.makedirs(os.path.join(self.dir, "b"))
        base = ["--root", self.dir, "--functions", "--build", self.dir]
        plain_at = 1 + (98 + 3)
        allowed = run(*base, "--table", "a/f.cpp:table_like", "--table", "b/g.cpp:elsewhere", "a")
        self.assertEqual(allowed.returncode, 1, allowed.stdout + allowed.stderr)
        self.assertEqual(allowed.stdout.splitlines(), [
            "a/f.cpp:1: function 'table_like' 100 lines: a table, allowed (named by --table)",
            f"a/f.cpp:{plain_at}: function 'plain_long' 81 lines (limit 80)",
            "source size: 1 function(s) over 80 lines in a",
        ])
        capped = run(*base, "--table", "a/f.cpp:table_like", "--table", "a/f.cpp:plain_long",
                     "--max-table-lines", "99", "a")
        self.assertEqual(capped.returncode, 1, capped.stdout + capped.stderr)
        self.assertEqual(capped.stdout.splitlines()[:2], [
            "a/f.cpp:1: table 'table_like' 100 lines (limit 99 for a table)",
            f"a/f.cpp:{plain_at}: function 'plain_long' 81 lines: a table, allowed (named by --table)",
        ])
        stale = run(*base, "--table", "a/f.cpp:table_like", "--table", "a/f.cpp:plain_long",
                    "--table", "a/f.cpp:short_one", "--table", "a/f.cpp:gone", "a")
        self.assertEqual(stale.returncode, 1, stale.stdout + stale.stderr)
        self.assertEqual(stale.stdout.splitlines()[2:4], [
            "a/f.cpp:gone: on the table list but not over 80 lines (gone, renamed or short now): remove it",
            "a/f.cpp:short_one: on the table list but not over 80 lines (gone, renamed or short now): remove it",
        ])
        clean = run(*base, "--table", "a/f.cpp:table_like", "--table", "a/f.cpp:plain_long", "a")
        self.assertEqual(clean.returncode, 0, clean.stdout + clean.stderr)
        self.assertEqual(clean.stdout.splitlines()[-1], "source size: no function over 80 lines in a")
        bad = run(*base, "--table", "no_colon", "a")
        self.assertEqual(bad.returncode, 2)
        self.assertIn("--table no_colon: not PATH:NAME", bad.stderr)


if __name__ == "__main__":
    unittest.main()

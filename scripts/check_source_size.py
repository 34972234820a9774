#!/usr/bin/python3
"""Source size limits (issue 23): no C++ file over 600 lines, no function over 80.

Usage: scripts/check_source_size.py [--root DIR] [--max-lines N] FOLDER...
       scripts/check_source_size.py --functions --build BUILD [--max-function-lines N] [-j N] FOLDER...

The FOLDERs (relative to the clone) are the ctest tests' list,
BVHSIM_SIZE_CHECKED_FOLDERS in tests/scripts/CMakeLists.txt.

Files: every .cpp and .h that git tracks under the FOLDERs with more than
--max-lines lines (600) is listed, "path: N lines (limit 600)".

--functions: every function in the FOLDERs' translation units (the .cpp files
of BUILD/compile_commands.json, so generated and untracked ones too) and in
their headers longer than --max-function-lines (80) is listed, as clang-tidy's
readability-function-size counts it (from the line of the opening brace to
that of the closing one, blank lines and comments included),
"path:line: function 'name' N lines (limit 80)".

Tables are exempt from the function limit: a function that is one table
(a row per entry, nothing else) is named in TABLES below with the reason, or
with --table PATH:NAME (which replaces that list; for tests). Each is still
checked: it is listed as "a table, allowed" while under --max-table-lines
(200) and an offender over it, and an entry under the checked folders whose
function is no longer over --max-function-lines (gone, renamed or short now)
is an offender too, "remove it", so the list cannot outlive its tables.

Exit: 0 nothing over a limit, 1 offenders listed, 2 bad usage or input (no such
folder, no compile_commands.json), 77 skipped (not a git checkout, or no
clang-tidy for --functions), as ctest's SKIP_RETURN_CODE reads it.
"""
import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SKIP = 77

# clang-tidy: "<file>:<line>:<col>: warning: function '<name>' exceeds ..." then
# "<file>:<line>:<col>: note: <N> lines including whitespace and comments (threshold <T>)".
WARNING = re.compile(r"^(.+?):(\d+):\d+: warning: function '(.+?)' exceeds recommended size")
LINES_NOTE = re.compile(r"^(.+?):(\d+):\d+: note: (\d+) lines including whitespace and comments")


# The functions that are tables, "path:name": why each is one long function.
# Empty since the configuration's keys became models/parameters/parameters.def
# (run_config.cpp's fields() is now short); an entry here needs its reason.
TABLES = {}


class InputError(Exception):
    pass


def tracked_sources(root, folders):
    """The .cpp and .h files git tracks under `folders`, relative to `root`."""
    for folder in folders:
        if not os.path.isdir(os.path.join(root, folder)):
            raise InputError(f"{folder}: no such folder under {root}")
    out = subprocess.run(["git", "-C", root, "ls-files", "-z", "--", *folders], capture_output=True)
    if out.returncode != 0:
        return None
    names = [n for n in out.stdout.decode().split("\0") if n.endswith((".cpp", ".h"))]
    return sorted(n for n in names if os.path.isfile(os.path.join(root, n)))  # deleted, not yet committed


def long_files(root, folders, max_lines):
    """(path, lines) of every tracked source file over max_lines, or None outside git."""
    names = tracked_sources(root, folders)
    if names is None:
        return None
    offenders = []
    for name in names:
        with open(os.path.join(root, name), "rb") as f:
            lines = f.read().count(b"\n")
        if lines > max_lines:
            offenders.append((name, lines))
    return offenders


def under(path, dirs):
    return any(path == d or path.startswith(d + os.sep) for d in dirs)


def translation_units(build, dirs):
    db = os.path.join(build, "compile_commands.json")
    if not os.path.isfile(db):
        raise InputError(f"{db}: not found (configure with CMAKE_EXPORT_COMPILE_COMMANDS=ON)")
    try:
        with open(db, encoding="utf-8") as f:
            entries = json.load(f)
    except (OSError, ValueError) as e:
        raise InputError(f"{db}: not a compilation database ({e})") from e
    files = {}  # unit -> the directory its command runs in (clang-tidy names files relative to it)
    for e in entries:
        directory = e.get("directory", "")
        path = os.path.realpath(os.path.join(directory, e.get("file", "")))
        if under(path, dirs) and path.endswith(".cpp"):
            files[path] = directory
    return sorted(files.items())


def long_functions(root, build, folders, max_lines, jobs, clang_tidy):
    """(path, line, name, lines) of every function over max_lines in the folders' code."""
    dirs = [os.path.realpath(os.path.join(root, f)) for f in folders]
    for folder, d in zip(folders, dirs):
        if not os.path.isdir(d):
            raise InputError(f"{folder}: no such folder under {root}")
    units = translation_units(build, dirs)
    config = ("{Checks: '-*,readability-function-size', CheckOptions: "
              f"[{{key: readability-function-size.LineThreshold, value: {max_lines}}}]}}")
    header_filter = "^(" + "|".join(re.escape(d + os.sep) for d in dirs) + ")"

    def tidy(unit_dir):
        unit, directory = unit_dir
        run = subprocess.run([clang_tidy, "-p", build, "--quiet", f"--config={config}",
                              f"--header-filter={header_filter}", unit], capture_output=True, text=True)
        return unit, directory, run

    found = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        for unit, directory, run in pool.map(tidy, units):
            lines = (run.stdout + run.stderr).splitlines()
            if run.returncode != 0 and not any(WARNING.match(l) for l in lines):
                raise InputError(f"{unit}: clang-tidy failed (exit {run.returncode}): " +
                                 " ".join(lines[-3:]))
            pending = None
            for l in lines:
                w = WARNING.match(l)
                if w:
                    pending = (os.path.realpath(os.path.join(directory, w.group(1))), int(w.group(2)), w.group(3))
                    continue
                n = LINES_NOTE.match(l)
                note_at = (os.path.realpath(os.path.join(directory, n.group(1))), int(n.group(2))) if n else None
                if pending and note_at == pending[:2]:
                    path, line, name = pending
                    if under(path, dirs):  # a header seen from several units counts once
                        found[(path, line)] = (os.path.relpath(path, root), line, name, int(n.group(3)))
                    pending = None
    return [found[k] for k in sorted(found)]


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("folders", nargs="+", help="folders relative to --root")
    p.add_argument("--root", default=ROOT, help="the clone (default: this script's)")
    p.add_argument("--max-lines", type=int, default=600)
    p.add_argument("--functions", action="store_true", help="check function lengths with clang-tidy")
    p.add_argument("--build", help="the build folder with compile_commands.json (--functions)")
    p.add_argument("--max-function-lines", type=int, default=80)
    p.add_argument("--max-table-lines", type=int, default=200, help="the limit of a function on the table list")
    p.add_argument("--table", action="append", metavar="PATH:NAME",
                   help="a function that is a table (replaces the script's list; repeatable)")
    p.add_argument("-j", "--jobs", type=int, default=2)
    p.add_argument("--clang-tidy", default="clang-tidy")
    args = p.parse_args(argv)
    if args.max_lines < 1 or args.max_function_lines < 1 or args.max_table_lines < 1:
        p.error("--max-lines, --max-function-lines and --max-table-lines must be at least 1")
    root = os.path.realpath(args.root)
    folders = [f.rstrip("/") for f in args.folders]
    try:
        if args.functions:
            if not args.build:
                p.error("--functions needs --build BUILD (its compile_commands.json)")
            if not shutil.which(args.clang_tidy):
                print(f"source size: {args.clang_tidy} not found: function lengths not checked")
                return SKIP
            tables = TABLES if args.table is None else {t: "named by --table" for t in args.table}
            for t in tables:
                if ":" not in t:
                    p.error(f"--table {t}: not PATH:NAME")
            found = long_functions(root, os.path.realpath(args.build), folders, args.max_function_lines,
                                   args.jobs, args.clang_tidy)
            offenders = []
            for path, line, name, lines in found:
                why = tables.get(f"{path}:{name}")
                if why is None:
                    offenders.append(path)
                    print(f"{path}:{line}: function '{name}' {lines} lines (limit {args.max_function_lines})")
                elif lines > args.max_table_lines:
                    offenders.append(path)
                    print(f"{path}:{line}: table '{name}' {lines} lines (limit {args.max_table_lines} for a table)")
                else:
                    print(f"{path}:{line}: function '{name}' {lines} lines: a table, allowed ({why})")
            listed = {f"{path}:{name}" for path, _, name, _ in found}
            for t in sorted(tables):
                if t not in listed and under(os.path.join(root, t.rsplit(":", 1)[0]),
                                             [os.path.join(root, f) for f in folders]):
                    offenders.append(t)
                    print(f"{t}: on the table list but not over {args.max_function_lines} lines "
                          "(gone, renamed or short now): remove it")
            noun, limit = "function", args.max_function_lines
        else:
            offenders = long_files(root, folders, args.max_lines)
            if offenders is None:
                print(f"source size: {root} is not a git checkout: file lengths not checked")
                return SKIP
            for path, lines in offenders:
                print(f"{path}: {lines} lines (limit {args.max_lines})")
            noun, limit = "file", args.max_lines
    except InputError as e:
        print(f"check_source_size: {e}", file=sys.stderr)
        return 2
    if offenders:
        print(f"source size: {len(offenders)} {noun}(s) over {limit} lines in {', '.join(folders)}")
        return 1
    print(f"source size: no {noun} over {limit} lines in {', '.join(folders)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
